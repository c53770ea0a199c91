#!/usr/bin/env python3
"""The thesis' experiments (oa-sil thesis, sil/README.md "oa-sil thesis").

  check_thesis.py run --oa-sil EXE --scenarios sil/scenarios --out DIR
      runs `oa-sil thesis --out DIR` (the ctest fixture): exit 0, DIR/thesis.json and
      DIR/index.html written, every experiment of the table with a verdict (reproduced or
      differs) and a reason, every run's summary.json and trajectory.png present, a second
      command line with a bad option exits 2
  check_thesis.py ID --out DIR
      one experiment, from the summaries the fixture wrote: checks the thesis' qualitative
      result with this file's own rules (not the command's judge) and prints the numbers; an
      experiment the harness cannot reproduce (KNOWN below) must give the documented
      difference. Also checks that the command's verdict agrees.

Exit 0 when all hold, 1 otherwise.
"""
import argparse
import glob
import json
import os
import subprocess
import sys

# The experiments and what the thesis reports (chapter 8.3, 9.2-9.4); the ones the harness'
# optics (the thesis set, sil/README.md "Optics sets") cannot reproduce are in KNOWN with the
# difference they must show instead.
EXPERIMENTS = ["fig832a", "fig832b", "fig832c", "fig832_listing", "t92_card", "t92_matt_black", "t92_gloss_white",
               "t92_markings", "t92_spill", "t92_bars_default", "t92_bars_learned",
               "t93_timing", "t936", "t938", "t939", "t94_accuracy", "t94_nowall", "t944",
               "t945"]
KNOWN = {"t92_bars_default", "t94_accuracy", "t94_nowall"}
POLICIES = ["thesis", "default"]


def summaries(out, exp, policy):
    files = sorted(glob.glob(os.path.join(out, exp, policy, "*", "summary.json")))
    return [json.load(open(f)) for f in files]


def by_name(runs, name):
    return [r for r in runs if r["scenario"] == name]


def numbers(r):
    return ("%s: %s, detected %s, false %d, max dev %s mm, final %s mm, %d turns, %d advances"
            % (r["scenario"] + " seed %d" % r["seed"], r["outcome"], r["first_detection_s"],
               r["false_detections"],
               None if r["max_deviation_m"] is None else round(r["max_deviation_m"] * 1000),
               None if r["final_deviation_m"] is None else round(r["final_deviation_m"] * 1000, 1),
               r["turns"], r["advances"]))


def rejoined(r):
    return r["outcome"] == "rejoined" and not r["collision"] and r["host_reacquired"]


def halt_reason(r):
    return next((e["detail"] for e in r["events"] if e["kind"] == "cannot_pass"), None)


def judge(exp, runs, out, pol):
    """(holds, why) for the thesis' qualitative result on one policy's runs."""
    if not runs:
        return False, "no runs"
    if exp in ("fig832a", "fig832b", "fig832c", "t939"):
        bad = [r["scenario"] for r in runs if not rejoined(r)]
        return not bad, "not avoided and back on the path: %s" % bad
    if exp == "fig832_listing":
        # the three set-ups of figure 8.3.2 in the listing's order: each avoided, and the
        # order makes a difference against the Pascal order's rows fig832a-c
        bad = [r["scenario"] for r in runs if not rejoined(r)]
        if bad or len(runs) != 3:
            return False, "not avoided and back on the path: %s" % bad
        pascal = [summaries(out, e, pol)[0] for e in ("fig832a", "fig832b", "fig832c")]
        for r, q in zip(runs, pascal):
            print("%-8s %s: listing order %d turns, %d advances, max dev %.0f mm; Pascal "
                  "order %d turns, %d advances, max dev %.0f mm"
                  % (pol, r["scenario"], r["turns"], r["advances"], r["max_deviation_m"] * 1e3,
                     q["turns"], q["advances"], q["max_deviation_m"] * 1e3))
        same = all(r["turns"] == q["turns"] and r["advances"] == q["advances"]
                   for r, q in zip(runs, pascal))
        return not same, "the listing's order changes nothing"
    if exp in ("t92_card", "t92_matt_black", "t92_gloss_white"):
        return all(r["first_detection_s"] is not None for r in runs), "not detected"
    if exp in ("t92_markings", "t92_spill"):
        return (all(r["first_detection_s"] is None and r["false_detections"] == 0
                    for r in runs), "detected (a false alarm)")
    if exp in ("t92_bars_default", "t92_bars_learned"):
        # the thesis: not taken for an obstacle; a single scan that takes the drives and the
        # 2-of-3 poll that gives them back at once leaves the vehicle on its wire
        return (all(r["turns"] == 0 and r["advances"] == 0 and not r["collision"]
                    and abs(r["max_deviation_m"] or 0.0) <= 0.02 for r in runs),
                "avoidance moves (a false alarm)")
    if exp == "t93_timing":
        t = runs[0].get("timing") or {}
        det, av = t.get("detection_scan_s"), t.get("avoidance_scan_s")
        ok = (det is not None and abs(det - 0.8) <= 0.12 and av is not None
              and abs(av - 2.48) <= 0.15 * 2.48)
        return ok, "detection %s s, first move %s s" % (det, av)
    if exp == "t936":
        r = runs[0]
        ok = (r["outcome"] == "halted_cannot_pass" and not r["collision"]
              and halt_reason(r) == "turn_limit")
        return ok, "outcome %s, halt %s" % (r["outcome"], halt_reason(r))
    if exp == "t938":
        st = by_name(runs, "thesis938_static")
        mv = by_name(runs, "thesis938_moved_away")
        if len(st) != 1 or len(mv) != 1:
            return False, "runs missing"
        st, mv = st[0], mv[0]
        ok = (not st["collision"] and not mv["collision"]
              and mv["first_detection_s"] is not None
              and abs(mv["max_deviation_m"]) < abs(st["max_deviation_m"]))
        return ok, "max dev moved %s against static %s" % (mv["max_deviation_m"],
                                                           st["max_deviation_m"])
    if exp in ("t94_accuracy", "t94_nowall"):
        bad = [(r["seed"], r["outcome"], r["final_deviation_m"]) for r in runs
               if not rejoined(r) or abs(r["final_deviation_m"]) > 0.02]
        return not bad and len(runs) == 5, "runs not back within 0.02 m: %s" % bad
    if exp == "t944":
        a = by_name(runs, "thesis944_near")
        b = by_name(runs, "thesis944_further")
        if len(a) != 1 or len(b) != 1:
            return False, "runs missing"
        a, b = a[0], b[0]
        ok = (rejoined(a) and rejoined(b) and abs(a["final_deviation_m"]) <= 0.02
              and abs(b["final_deviation_m"]) <= 0.02
              and abs(a["max_deviation_m"] - b["max_deviation_m"]) >= 0.05)
        return ok, "max devs %s and %s" % (a["max_deviation_m"], b["max_deviation_m"])
    if exp == "t945":
        if len(runs) != 2:
            return False, "two runs expected"
        a, b = runs
        ok = (rejoined(a) and rejoined(b)
              and abs(a["max_deviation_m"] - b["max_deviation_m"]) <= 0.05
              and abs(a["final_deviation_m"] - b["final_deviation_m"]) <= 0.05)
        return ok, "max devs %s and %s" % (a["max_deviation_m"], b["max_deviation_m"])
    return False, "unknown experiment"


def check_run(a):
    bad = []
    cmd = [a.oa_sil, "thesis", "--out", a.out, "--scenarios", a.scenarios, "--jobs", "2"]
    print("$", " ".join(cmd), flush=True)
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=3000)
    print(p.stdout)
    print(p.stderr[-3000:])
    if p.returncode != 0:
        bad.append("oa-sil thesis exit %d" % p.returncode)
    try:
        doc = json.load(open(os.path.join(a.out, "thesis.json")))
    except (OSError, ValueError) as e:
        print("FAIL: thesis.json:", e)
        return 1
    ids = [e["id"] for e in doc["experiments"]]
    if ids != EXPERIMENTS:
        bad.append("experiments %s, expected %s" % (ids, EXPERIMENTS))
    for e in doc["experiments"]:
        if e["verdict"] not in ("reproduced", "differs") or not e["reason"]:
            bad.append("%s: verdict %r, reason %r" % (e["id"], e["verdict"], e["reason"]))
        for pol in POLICIES:
            for r in e[pol]["runs"]:
                for f in ("summary.json", "trajectory.png"):
                    if not os.path.isfile(os.path.join(a.out, r["dir"], f)):
                        bad.append("%s: no %s/%s" % (e["id"], r["dir"], f))
    html = open(os.path.join(a.out, "index.html")).read()
    for i in ids:
        if 'id="row-%s"' % i not in html:
            bad.append("index.html: no row for %s" % i)
    q = subprocess.run([a.oa_sil, "thesis", "--only", "no_such", "--out", a.out + "_bad"],
                       capture_output=True, text=True, timeout=60)
    if q.returncode != 2 or "--only: no experiment 'no_such'" not in q.stderr:
        bad.append("--only no_such: exit %d, %r" % (q.returncode, q.stderr))
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


def check_one(a):
    doc = json.load(open(os.path.join(a.out, "thesis.json")))
    row = next((e for e in doc["experiments"] if e["id"] == a.mode), None)
    if row is None:
        print("FAIL: %s not in thesis.json" % a.mode)
        return 1
    bad = []
    for pol in POLICIES:
        runs = summaries(a.out, a.mode, pol)
        for r in runs:
            print("%-8s %s" % (pol, numbers(r)))
        holds, why = judge(a.mode, runs, a.out, pol)
        print("%-8s thesis' result %s%s" % (pol, "holds" if holds else "does not hold",
                                            "" if holds else ": " + why))
        if pol == "thesis":
            want = a.mode not in KNOWN
            if holds != want:
                bad.append("THESIS policy: the thesis' result %s, expected it %s (%s)"
                           % ("holds" if holds else "does not hold",
                              "to hold" if want else "to differ as documented", why))
            verdict = "reproduced" if holds else "differs"
            if row["verdict"] != verdict:
                bad.append("oa-sil thesis says %s, this check %s" % (row["verdict"], verdict))
        if row[pol]["holds"] != holds:
            bad.append("%s policy: oa-sil thesis judged holds=%s, this check %s"
                       % (pol, row[pol]["holds"], holds))
    print("verdict:", row["verdict"], "-", row["reason"])
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", help="run, or an experiment id")
    ap.add_argument("--oa-sil")
    ap.add_argument("--scenarios")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.mode == "run":
        return check_run(a)
    if a.mode not in EXPERIMENTS:
        sys.exit("unknown experiment %s" % a.mode)
    return check_one(a)


if __name__ == "__main__":
    sys.exit(main())
