#!/usr/bin/env python3
"""oa-sil's command line as a user meets it (issue 17, "Commands that work as written"):

  test_cli.py --oa-sil EXE --source DIR

- `oa-sil --version` and `oa-sil version` print "oa-sil X.Y.Z (commit C)" with C the source's
  `git rev-parse --short=12 HEAD` (or "unknown" when the source is not a git checkout);
- `oa-sil help` lists the commands; `oa-sil help CMD` prints CMD's help, and for every command
  listed it names its exit codes and one example; `oa-sil help nosuch` is exit 2;
- `--seed` is an unsigned integer everywhere it is taken (run, render): a negative or
  fractional seed is exit 2 naming --seed.
"""
import argparse
import re
import subprocess
import sys

from harness_util import bad, check, run


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--source", required=True)
    a = ap.parse_args()
    exe = a.oa_sil
    g = subprocess.run(["git", "-C", a.source, "rev-parse", "--short=12", "HEAD"],
                       capture_output=True, text=True)
    commit = g.stdout.strip() if g.returncode == 0 else "unknown"
    for args in (["--version"], ["version"]):
        p = run(exe, *args)
        m = re.fullmatch(r"oa-sil (\d+\.\d+\.\d+) \(commit ([0-9a-f]{12}|unknown)\)\n", p.stdout)
        check(p.returncode == 0 and m is not None, f"oa-sil {args[0]}: '{p.stdout.strip()}'")
        if m:
            check(m.group(2) == commit, f"oa-sil {args[0]}: commit {m.group(2)}, expected {commit}")
    p = run(exe, "help")
    check(p.returncode == 0, "oa-sil help: exit 0")
    listed = re.findall(r"^  ([a-z][a-z0-9-]*)\s", p.stdout.split("SUBCOMMANDS:")[-1], re.M)
    check({"run", "sweep", "render", "replay", "version", "help"} <= set(listed),
          f"oa-sil help lists the commands ({listed})")
    for c in listed:
        p = run(exe, "help", c)
        check(p.returncode == 0 and f"oa-sil {c}" in p.stdout or c in p.stdout.split("\n")[0],
              f"oa-sil help {c}: its help")
        check("Exit codes:" in p.stdout, f"oa-sil help {c}: no exit codes")
        check(re.search(r"^Example: oa-sil " + re.escape(c), p.stdout, re.M) is not None,
              f"oa-sil help {c}: no example")
    p = run(exe, "help", "nosuch")
    check(p.returncode == 2 and "nosuch" in p.stderr, "oa-sil help nosuch: exit 2 naming it")
    for c in ("run", "render"):
        p = run(exe, "help", c)
        line = [l for l in p.stdout.splitlines() if "--seed" in l]
        check(line and "UINT" in line[0], f"oa-sil {c} --seed is not shown as an unsigned integer")
        for v in ("-1", "1.5", "x"):
            q = run(exe, c, f"{a.source}/sil/scenarios/no_obstacle.json", f"--seed={v}",
                    "--out", "/nonexistent/never")
            check(q.returncode == 2 and "--seed" in q.stderr, f"oa-sil {c} --seed={v}: exit 2")
    print(f"{len(bad)} failed checks")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
