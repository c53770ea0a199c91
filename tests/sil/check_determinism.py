#!/usr/bin/env python3
"""The same scenario and seed give a bit-identical summary.json apart from the wall_* fields
(wall_time_s, realtime_factor), whatever the pacing (DESIGN.md section 5):

  check_determinism.py --oa-sil EXE --scenario FILE --out DIR

Runs the scenario twice flat out, then once paced with --realtime at 0.8 times the speed the
first run reached (so the pacing really sleeps) and with --log (an observer attached), and
compares the summary files byte for byte without the wall_* lines. Exit 0 identical, 1 not.
"""
import argparse
import json
import os
import subprocess
import sys

WALL = ("wall_time_s", "realtime_factor")


def run(exe, scenario, out, extra):
    cmd = [exe, "run", scenario, "--out", out] + extra
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 1):
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()}")
    print(p.stdout.strip())
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        text = f.read()
    kept = [ln for ln in text.splitlines() if not any(f'"{w}"' in ln for w in WALL)]
    return "\n".join(kept), json.loads(text)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    first, s1 = run(a.oa_sil, a.scenario, os.path.join(a.out, "flat1"), [])
    second, _ = run(a.oa_sil, a.scenario, os.path.join(a.out, "flat2"), [])
    factor = max(0.5, 0.8 * s1["realtime_factor"])
    extra = ["--realtime", f"{factor:.3f}", "--log", os.path.join(a.out, "paced.lcmlog")]
    paced, s3 = run(a.oa_sil, a.scenario, os.path.join(a.out, "paced"), extra)
    print(f"flat out {s1['realtime_factor']}x, paced at {factor:.3f}x -> {s3['realtime_factor']}x")
    ok = True
    if first != second:
        print("FAIL: two flat-out runs differ")
        ok = False
    if first != paced:
        print("FAIL: the paced run (with --log) differs from the flat-out run")
        ok = False
    if s3["realtime_factor"] > factor * 1.1:
        print(f"FAIL: --realtime {factor:.3f} did not pace the run ({s3['realtime_factor']}x)")
        ok = False
    if ok:
        print(f"identical: {len(first)} bytes of summary.json without wall_* fields")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
