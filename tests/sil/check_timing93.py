#!/usr/bin/env python3
"""Chapter 9.3's response times with the 8031 timing model (scenario "timing": "8031").

  check_timing93.py --oa-sil EXE --scenario sil/scenarios/thesis93_timing.json --out DIR

Runs the scenario four times: as it is (8031, with the listing's triple scan,
timing_triplescan 1), with every scan of a poll charged (timing_triplescan 0), with half the
scan cycles (the model takes the scan cost from timing_scan_cycles, not from a constant), and
with "timing": "modern" (the modern unit: no processor time). Checks, against the thesis'
figures (section 9.3):
  - detection response (first frame showing the obstacle -> drives taken): 0.8 s, within 15 %;
  - avoidance response (the same frame -> first avoidance move): 2.4 s (predicted) and
    2.48 s (measured, fig. 9.3.2), within 15 % of both;
  - one ADVANCE every 2 s (fig. 9.3.5), within 15 %, with the triple scan (the view is clear
    after an ADVANCE: one scan and the report);
  - one TURN every 2 s (fig. 9.3.4): a known difference, recorded: the obstacle is still in
    view after most turns, so the triple scan makes its second and third scans; the period
    must lie between one scan and the report, and three scans, the report and the turn;
  - with every scan charged, each period is at least three scans and the report;
and that the modern unit's figures stay those of a 40 frames/s unit with no processor time.
Prints a table of the figures. Exit 0 when all hold, 1 otherwise.
"""
import argparse
import json
import os
import subprocess
import sys

THESIS = {"detection": 0.8, "avoidance_predicted": 2.4, "avoidance_measured": 2.48,
          "turn_period": 2.0, "advance_period": 2.0}
TOL = 0.15


def run(exe, doc, out):
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "scenario.json")
    with open(path, "w") as f:
        json.dump(doc, f, indent=2)
    p = subprocess.run([exe, "run", path, "--out", out], capture_output=True, text=True,
                       timeout=900)
    if p.returncode != 0:
        sys.exit(f"oa-sil run {path}: exit {p.returncode}: {p.stderr.strip()}")
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.scenario) as f:
        doc = json.load(f)
    fails = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            fails.append(what)

    if doc.get("timing") != "8031":
        sys.exit(f"{a.scenario}: timing must be \"8031\"")
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "sil",
                           "scenario", "schema.json")) as f:
        cycles = json.load(f)["properties"]["timing_scan_cycles"]["default"]
    cycles = doc.get("timing_scan_cycles", cycles)
    scan_s = cycles * 12 / doc.get("timing_clock_hz", 12000000)

    if doc.get("timing_triplescan") != 1:
        sys.exit(f"{a.scenario}: timing_triplescan must be 1")
    s8 = run(a.oa_sil, doc, os.path.join(a.out, "8031"))
    every = dict(doc, timing_triplescan=0)
    s3 = run(a.oa_sil, every, os.path.join(a.out, "8031_every_scan"))
    half = dict(doc, timing_scan_cycles=cycles // 2)
    sh = run(a.oa_sil, half, os.path.join(a.out, "8031_half"))
    modern = dict(doc, timing="modern")
    sm = run(a.oa_sil, modern, os.path.join(a.out, "modern"))
    t8, th, tm, t3 = s8["timing"], sh["timing"], sm["timing"], s3["timing"]

    rows = [("detection (frame -> drives)", THESIS["detection"], t8["detection_scan_s"],
             tm["detection_scan_s"]),
            ("detection (in the light -> drives)", THESIS["detection"],
             s8["detection_response_s"], sm["detection_response_s"]),
            ("first avoidance move (frame -> move)", THESIS["avoidance_measured"],
             t8["avoidance_scan_s"], tm["avoidance_scan_s"]),
            ("TURN period", THESIS["turn_period"], t8["turn_period_s"], tm["turn_period_s"]),
            ("ADVANCE period", THESIS["advance_period"], t8["advance_period_s"],
             tm["advance_period_s"]),
            ("TURN period, every scan charged", THESIS["turn_period"], t3["turn_period_s"],
             None),
            ("ADVANCE period, every scan charged", THESIS["advance_period"],
             t3["advance_period_s"], None)]
    print(f"{'figure':40} {'thesis s':>9} {'8031 s':>8} {'modern s':>9}")
    for name, th_s, v8, vm in rows:
        print(f"{name:40} {th_s:9.2f} {v8 if v8 is not None else float('nan'):8.3f} "
              f"{vm if vm is not None else float('nan'):9.3f}")

    def within(v, ref):
        return v is not None and abs(v - ref) <= TOL * ref

    check(within(t8["detection_scan_s"], THESIS["detection"]),
          f"8031 detection {t8['detection_scan_s']} s within 15 % of 0.8 s")
    check(t8["detection_scan_s"] is not None and t8["detection_scan_s"] >= scan_s,
          f"8031 detection pays the scan ({scan_s:.3f} s from timing_scan_cycles)")
    for key in ("avoidance_predicted", "avoidance_measured"):
        check(within(t8["avoidance_scan_s"], THESIS[key]),
              f"8031 first move {t8['avoidance_scan_s']} s within 15 % of {THESIS[key]} s")
    dr = s8["detection_response_s"]
    check(dr is not None and scan_s <= dr <= 2 * scan_s + 0.2,
          f"8031 detection from the light {dr} s: one scan, plus the scan under way")
    # half the cycles: half the scan (the model reads the field, no constant)
    check(th["detection_scan_s"] is not None and
          abs(th["detection_scan_s"] - scan_s / 2) <= 0.03,
          f"half timing_scan_cycles: detection {th['detection_scan_s']} s = {scan_s / 2:.3f} s")
    report_s = doc.get("timing_report_bytes", 254) * 10 / doc.get("timing_baud", 4800)
    # the triple scan: an ADVANCE every 2 s; a TURN between one and three scans + report
    check(within(t8["advance_period_s"], THESIS["advance_period"]),
          f"8031 advance_period_s {t8['advance_period_s']} s within 15 % of 2 s")
    v = t8["turn_period_s"]
    lo, hi = scan_s + report_s, 3 * scan_s + report_s + 0.5
    check(v is not None and lo <= v <= hi,
          f"8031 turn_period_s {v} s: between one scan and the report ({lo:.2f} s) and three "
          f"scans, the report and the turn ({hi:.2f} s); thesis 2 s (known difference)")
    # every scan charged: the poll's three scans and the report between moves
    for key in ("turn_period_s", "advance_period_s"):
        v = t3[key]
        check(v is not None and v >= 3 * scan_s + report_s,
              f"8031, every scan charged: {key} {v} s: at least three scans and the report "
              f"({3 * scan_s + report_s:.2f} s)")
    # the modern unit: a frame or two of latency, moves back to back
    check(tm["model"] == "modern" and tm["detection_scan_s"] is not None and
          tm["detection_scan_s"] <= 0.05, f"modern detection {tm['detection_scan_s']} s <= 0.05 s")
    check(tm["avoidance_scan_s"] is not None and tm["avoidance_scan_s"] <= 0.2,
          f"modern first move {tm['avoidance_scan_s']} s <= 0.2 s")
    check(s8["collision"] is False and sm["collision"] is False and s3["collision"] is False,
          "no collision in any")
    if fails:
        print(f"{len(fails)} check(s) failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
