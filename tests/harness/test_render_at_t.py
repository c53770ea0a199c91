#!/usr/bin/env python3
"""`oa-sil render --t T` shows the frame the camera saw at T in the run (issue 17), not the
frame of a host that never met the obstacle:

  test_render_at_t.py --oa-sil EXE --oa-plot TOOL --scenario default.json --out DIR [--t 12]

The reference is independent of render's own run: the vehicle's true pose at T read from the
SIM_TRUTH channel of an `oa-sil run --log` (exported by oa-plot --csv), rendered with
`--pose X,Y,HEADING`. The frame `render --t T` writes must equal it (mean |difference| under
1 grey level; the pose goes through degrees and back) and differ clearly from the frame at
the host-drive pose (`--host-drive`), since by T the unit has taken the vehicle off its wire.
A T after the run's end is exit 2.
"""
import argparse
import csv
import io
import os
import sys

import harness_util


def run(*args, **kw):
    return harness_util.run(*args, timeout=600, tail=1500, **kw)


def pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    head = data.split(b"\n", 3)
    return list(head[3])


def mad(a, b):
    return sum(abs(x - y) for x, y in zip(a, b)) / len(a)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--oa-plot", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--t", type=float, default=12.0)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    o = lambda n: os.path.join(a.out, n)
    bad = []
    if run(a.oa_sil, "run", a.scenario, "--log", o("run.lcmlog"), "--out", o("run")).returncode:
        bad.append("the logged run failed")
    p = run(sys.executable, a.oa_plot, o("run.lcmlog"), "--csv", "SIM_TRUTH")
    rows = list(csv.DictReader(io.StringIO(p.stdout)))
    at = [r for r in rows if abs(float(r["t_s"]) - a.t) < 1e-9]
    if len(at) != 1:
        print(f"FAIL: no SIM_TRUTH sample at {a.t} s")
        return 1
    pose = f"{at[0]['x_m']},{at[0]['y_m']},{at[0]['heading_deg']}"
    print("true pose at", a.t, "s:", pose)
    t = str(a.t)
    if run(a.oa_sil, "render", a.scenario, "--t", t, "--out", o("run.png"), "--pgm",
           o("run.pgm")).returncode:
        bad.append("render --t failed")
    run(a.oa_sil, "render", a.scenario, "--t", t, "--pose", pose, "--out", o("ref.png"),
        "--pgm", o("ref.pgm"))
    run(a.oa_sil, "render", a.scenario, "--t", t, "--host-drive", "--out", o("host.png"),
        "--pgm", o("host.pgm"))
    try:
        got, ref, host = pgm(o("run.pgm")), pgm(o("ref.pgm")), pgm(o("host.pgm"))
        d_ref, d_host = mad(got, ref), mad(got, host)
        print(f"mean |render --t - true pose| = {d_ref:.3f}, |render --t - host drive| = {d_host:.3f}")
        if d_ref >= 1.0:
            bad.append("render --t is not the frame at the run's true pose")
        if d_host < 5.0:
            bad.append("render --t is the host-drive frame (or T shows no difference)")
    except OSError as e:
        bad.append(f"a frame is missing: {e}")
    p = run(a.oa_sil, "render", a.scenario, "--t", "239", "--out", o("late.png"))
    if p.returncode != 2 or "the run ended at" not in p.stderr:
        bad.append("a T after the run's end: not exit 2 with the reason")
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
