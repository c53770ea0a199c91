"""Shared by the tests of tests/harness: the list of failed checks, check(), and run(), which
runs a command and prints it with its output (the last `tail` characters of each stream, or
all) and its exit code, so a failing test's log shows what was run."""
import subprocess

bad = []


def check(cond, what):
    if not cond:
        bad.append(what)
        print("FAIL:", what)


def run(*args, timeout=120, tail=None, **kw):
    p = subprocess.run(list(args), capture_output=True, text=True, timeout=timeout, **kw)
    out, err = (p.stdout, p.stderr) if tail is None else (p.stdout[-tail:], p.stderr[-tail:])
    print(f"$ {' '.join(args)}\n{out}{err}exit {p.returncode}")
    return p
