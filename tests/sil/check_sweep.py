#!/usr/bin/env python3
"""oa-sil sweep on the quick scenarios of tests/sil/sweep/:

  check_sweep.py --oa-sil EXE --dir tests/sil/sweep --out DIR

- the directory (2 files, one whose expect cannot be met) with --jobs 2: exit 1, results.json
  lists both in sorted order with the right verdicts, results.md has the table, each run has
  its summary.json and trajectory.png, stderr names the failed expectation;
- the passing file alone: exit 0;
- the same directory with --jobs 1 gives the same summaries (apart from wall_*) as --jobs 2.
"""
import argparse
import json
import os
import subprocess
import sys

WALL = ("wall_time_s", "realtime_factor")


def sweep(exe, paths, out, jobs):
    cmd = [exe, "sweep", *paths, "--out", out, "--jobs", str(jobs)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    print(f"$ {' '.join(cmd)}\n{p.stdout}{p.stderr}exit {p.returncode}")
    return p


def stripped(results):
    return [{k: v for k, v in r["summary"].items() if k not in WALL} for r in results]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--dir", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    bad = []
    p = sweep(a.oa_sil, [a.dir], os.path.join(a.out, "j2"), 2)
    if p.returncode != 1:
        bad.append(f"sweep of {a.dir}: exit {p.returncode}, expected 1 (one expect not met)")
    with open(os.path.join(a.out, "j2", "results.json"), encoding="utf-8") as f:
        res = json.load(f)
    names = [r["scenario"] for r in res]
    if names != ["quick_fails", "quick_passes"]:
        bad.append(f"results.json order {names}, expected sorted file order")
    else:
        if res[0]["expect_met"] is not False or not res[0]["expect_failures"]:
            bad.append("quick_fails should not meet its expect")
        if res[1]["expect_met"] is not True:
            bad.append("quick_passes should meet its expect")
    if "expect not met: outcome" not in p.stderr:
        bad.append("stderr does not name the failed expectation")
    with open(os.path.join(a.out, "j2", "results.md"), encoding="utf-8") as f:
        md = f.read()
    if "| quick_passes |" not in md or "NOT MET" not in md:
        bad.append("results.md lacks the table rows")
    for n in names:
        for f in ("summary.json", "trajectory.png"):
            if not os.path.exists(os.path.join(a.out, "j2", n, f)):
                bad.append(f"{n}/{f} missing")
    p1 = sweep(a.oa_sil, [a.dir], os.path.join(a.out, "j1"), 1)
    with open(os.path.join(a.out, "j1", "results.json"), encoding="utf-8") as f:
        res1 = json.load(f)
    if stripped(res1) != stripped(res):
        bad.append("--jobs 1 and --jobs 2 give different summaries")
    p0 = sweep(a.oa_sil, [os.path.join(a.dir, "quick_passes.json")], os.path.join(a.out, "one"), 2)
    if p0.returncode != 0:
        bad.append(f"sweep of the passing file: exit {p0.returncode}, expected 0")
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
