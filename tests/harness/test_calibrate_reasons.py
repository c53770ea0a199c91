#!/usr/bin/env python3
"""`oa-sil calibrate` says why it rejects a board (issue 17): each reason, named.

  test_calibrate_reasons.py --oa-sil EXE --default default.json --scenarios DIR

Every case must exit 1 with the line "rejected because REASON: ..." (and `--json` the same
"reason"), and the defaults kept; the reasons come from the board's place against the band
where the light meets the letterbox rows (from `oa-sil render --report`, read here
independently) and from the frames the firmware learned from:
  too_near      --distance 0.5 (the band starts at 0.67 m)
  too_far       --distance 2.0 (it ends at 1.41 m)
  not_lit       calibrate_level_projector.json: a level 2 degree beam, no band at all
  no_code       calibrate_clear_slide.json: the slide's dark parts clear, the board evenly lit
  out_of_phase  calibrate_even_code.json: bars and gaps of a quarter period each
and the default board (1.0 m, painted) is learned (exit 0, no reason).
"""
import argparse
import json
import os
import re
import sys

import harness_util


def run(*args):
    return harness_util.run(*args, timeout=300, tail=700)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--default", required=True)
    ap.add_argument("--scenarios", required=True)
    a = ap.parse_args()
    s = lambda n: os.path.join(a.scenarios, n)
    bad = []
    rep = run(a.oa_sil, "render", "--report", a.default).stdout
    m = re.search(r"at least one row from ([0-9.]+) to ([0-9.]+) m", rep)
    band = (float(m.group(1)), float(m.group(2))) if m else None
    print("band where a face lights a letterbox row:", band)
    cases = [
        ("too_near", [a.default, "--distance", "0.5"]),
        ("too_far", [a.default, "--distance", "2.0"]),
        ("not_lit", [s("calibrate_level_projector.json")]),
        ("no_code", [s("calibrate_clear_slide.json")]),
        ("out_of_phase", [s("calibrate_even_code.json")]),
    ]
    for reason, args in cases:
        p = run(a.oa_sil, "calibrate", *args, "--no-dialogue")
        first = p.stdout.splitlines()[0] if p.stdout else ""
        if p.returncode != 1 or not first.startswith("rejected because " + reason + ": "):
            bad.append(f"{reason}: exit {p.returncode}, first line {first!r}")
        if "rejected (defaults kept) template 2,6,2,6,4,24" not in p.stdout:
            bad.append(f"{reason}: the defaults are not reported kept")
        if reason in ("too_near", "too_far") and band and (
                f"{band[0]:.2f} .. {band[1]:.2f} m" not in first):
            bad.append(f"{reason}: the band {band} is not named in {first!r}")
        j = run(a.oa_sil, "calibrate", *args, "--json")
        try:
            d = json.loads(j.stdout)
        except ValueError:
            d = {}
        if j.returncode != 1 or d.get("learned") is not False or d.get("reason") != reason:
            bad.append(f"{reason}: --json exit {j.returncode}, {d.get('reason')!r}")
    p = run(a.oa_sil, "calibrate", a.default, "--no-dialogue")
    if p.returncode != 0 or "rejected" in p.stdout or not p.stdout.startswith("learned"):
        bad.append(f"the default board: exit {p.returncode}: {p.stdout!r}")
    for b in bad:
        print("FAIL:", b)
    print("PASS" if not bad else "")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
