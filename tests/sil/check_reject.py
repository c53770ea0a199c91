#!/usr/bin/env python3
"""Bad input is rejected with exit code 2 and a one-line message that matches a regex:

  check_reject.py --regex RE -- EXE ARGS...

Also checks that nothing was written for a rejected run (no summary.json in the --out given).
"""
import argparse
import os
import re
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--regex", required=True)
    ap.add_argument("cmd", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    cmd = a.cmd[1:] if a.cmd and a.cmd[0] == "--" else a.cmd
    p = subprocess.run(cmd, capture_output=True, text=True)
    err = p.stderr.strip()
    print(f"exit {p.returncode}; stderr: {err}")
    bad = []
    if p.returncode != 2:
        bad.append(f"exit code {p.returncode}, expected 2")
    if len(err.splitlines()) != 1:
        bad.append(f"stderr has {len(err.splitlines())} lines, expected one")
    if not re.search(a.regex, err):
        bad.append(f"stderr does not match {a.regex!r}")
    if "--out" in cmd:
        out = cmd[cmd.index("--out") + 1]
        for f in ("summary.json", "results.json"):
            if os.path.exists(os.path.join(out, f)):
                bad.append(f"{f} was written for rejected input")
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
