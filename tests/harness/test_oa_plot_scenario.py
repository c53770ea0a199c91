#!/usr/bin/env python3
"""oa-plot on a log of oa-sil run (issue 17, "Logs you can trust"):

  test_oa_plot_scenario.py --oa-sil EXE --oa-plot TOOL --scenario quick_box.json --out DIR

- the log starts with OA_EVENT "harness" (oa-sil's version line) then "scenario", and ends
  with OA_EVENT "outcome" and the "end_of_run" record (oa-plot --csv OA_EVENT);
- the trajectory draws the obstacles of the logged scenario as footprints (their fill colour
  covers about the area the scenario gives them at the plot's scale), not as a dot;
- --frames DIR writes one 256 x 256 PNG per SIM_FRAME message of the log (oa-plot --summary
  counts them), the pixels equal to the message's (first frame, via --csv SIM_FRAME);
- --frames on a log without frames: exit 1 with the reason.
"""
import argparse
import csv
import glob
import io
import json
import os
import shutil
import sys

import harness_util

csv.field_size_limit(sys.maxsize)  # a SIM_FRAME row holds 65536 pixels


def run(*args):
    return harness_util.run(*args, timeout=600, tail=1500)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--oa-plot", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    o = lambda n: os.path.join(a.out, n)
    plot = [sys.executable, a.oa_plot]
    bad = []
    run(a.oa_sil, "run", a.scenario, "--log", o("f.lcmlog"), "--frames", "--out", o("run"))
    run(a.oa_sil, "run", a.scenario, "--log", o("nf.lcmlog"), "--out", o("run2"))

    p = run(*plot, o("f.lcmlog"), "--csv", "OA_EVENT")
    ev = list(csv.DictReader(io.StringIO(p.stdout)))
    kinds = [e["kind"] for e in ev]
    version = run(a.oa_sil, "--version").stdout.strip()
    if kinds[:2] != ["harness", "scenario"] or ev[0]["detail"] != version:
        bad.append(f"the log does not start with harness ({version}) and scenario: {kinds[:2]}")
    # the outcome, then the end-of-run record that oa-sil replay checks the log against
    with open(o("run/summary.json")) as f:
        outcome = json.load(f)["outcome"]
    if kinds[-2:] != ["outcome", "end_of_run"] or \
            not ev[-2]["detail"].startswith(f"quick_box: {outcome},"):
        bad.append(f"the log does not end with the outcome and end_of_run: {kinds[-2:]}")

    p = run(*plot, o("f.lcmlog"), "--out", o("plots"))
    import matplotlib.image
    import numpy as np
    img = matplotlib.image.imread(o("plots/trajectory.png"))[:, :, :3]
    fill = np.all(np.abs(img - np.array([0xc0, 0x80, 0x60]) / 255.0) < 0.08, axis=2)
    # blended at alpha 0.8 over white: accept that shade too
    fill |= np.all(np.abs(img - (0.8 * np.array([0xc0, 0x80, 0x60]) / 255.0 + 0.2)) < 0.08, axis=2)
    print("obstacle fill pixels:", int(fill.sum()))
    if fill.sum() < 200:
        bad.append("the trajectory does not draw the obstacles' footprints")

    p = run(*plot, o("f.lcmlog"), "--summary")
    n = [int(l.split()[1]) for l in p.stdout.splitlines() if l.startswith("SIM_FRAME")]
    p = run(*plot, o("f.lcmlog"), "--frames", o("frames"))
    pngs = sorted(glob.glob(o("frames/*.png")))
    if p.returncode != 0 or not n or len(pngs) != n[0] or n[0] < 50:
        bad.append(f"--frames: {len(pngs)} PNGs for {n} SIM_FRAME messages")
    else:
        first = matplotlib.image.imread(pngs[0])
        q = run(*plot, o("f.lcmlog"), "--csv", "SIM_FRAME")
        row = next(csv.DictReader(io.StringIO(q.stdout)))
        want = np.array([int(v) for v in row["pixels_grey"].split()], dtype=float).reshape(256, 256)
        got = np.round(first[:, :, 0] * 255.0) if first.ndim == 3 else np.round(first * 255.0)
        if first.shape[:2] != (256, 256) or np.abs(got - want).max() > 0:
            bad.append("--frames: the first PNG is not the first frame's pixels")
    p = run(*plot, o("nf.lcmlog"), "--frames", o("none"))
    if p.returncode != 1 or "--frames" not in p.stderr:
        bad.append("--frames on a log without frames: not exit 1 with the reason")
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
