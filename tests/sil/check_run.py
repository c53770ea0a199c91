#!/usr/bin/env python3
"""Runs `oa-sil run` on one scenario and checks its outputs against expectations given here on
the command line (independent of the scenario's own expect block):

  check_run.py --oa-sil EXE --scenario FILE --out DIR [--seed N] [--outcome O]
               [--collision true|false]
               [--host-reacquired true|false] [--detected true|false]
               [--max-final-dev M] [--max-abs-dev M] [--side left|right] [--max-false N]
               [--event KIND=DETAIL]... [--no-event KIND]...

Also checks the contract of DESIGN.md section 5: every summary.json field present with its
type, one summary line on stdout, a PNG picture. Exit 0 when all hold, 1 otherwise.
"""
import argparse
import json
import os
import subprocess
import sys

FIELDS = {  # name: allowed types (None: null allowed)
    "scenario": (str,), "seed": (int,), "outcome": (str,), "collision": (bool,),
    "host_reacquired": (bool,), "first_detection_s": (float, int, None),
    "detection_response_s": (float, int, None), "avoidance_response_s": (float, int, None),
    "final_deviation_m": (float, int, None), "max_deviation_m": (float, int, None),
    "rejoin_time_s": (float, int, None), "turns": (int,), "advances": (int,), "scans": (int,),
    "false_detections": (int,), "sim_time_s": (float, int), "wall_time_s": (float, int),
    "realtime_factor": (float, int), "events": (list,),
}
OUTCOMES = {"no_obstacle", "rejoined", "halted_cannot_pass", "halted_fault", "collision",
            "timeout"}


def boolean(s):
    if s not in ("true", "false"):
        raise argparse.ArgumentTypeError("true or false")
    return s == "true"


def type_ok(v, types):
    for t in types:
        if t is None and v is None:
            return True
        if t is not None and type(v) is t:  # bool is not an int here
            return True
    return False


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--outcome", choices=sorted(OUTCOMES))
    ap.add_argument("--collision", type=boolean)
    ap.add_argument("--host-reacquired", type=boolean)
    ap.add_argument("--detected", type=boolean)
    ap.add_argument("--seed", type=int, help="passed to oa-sil run --seed")
    ap.add_argument("--max-final-dev", type=float)
    ap.add_argument("--max-abs-dev", type=float)
    ap.add_argument("--side", choices=["left", "right"])
    ap.add_argument("--max-false", type=int)
    ap.add_argument("--event", action="append", default=[],
                    help="KIND=DETAIL: an event of that kind and detail must be in summary.json")
    ap.add_argument("--no-event", action="append", default=[],
                    help="KIND: no event of that kind may be in summary.json")
    a = ap.parse_args()

    cmd = [a.oa_sil, "run", a.scenario, "--out", a.out]
    if a.seed is not None:
        cmd += ["--seed", str(a.seed)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    sys.stderr.write(proc.stderr)
    print(proc.stdout, end="")
    bad = []
    if proc.returncode not in (0, 1):
        print(f"FAIL: oa-sil run exited {proc.returncode} (expected 0 or 1: the run completed)")
        return 1
    lines = proc.stdout.splitlines()
    if len(lines) != 1:
        bad.append(f"stdout has {len(lines)} lines, expected one summary line")
    path = os.path.join(a.out, "summary.json")
    with open(path, encoding="utf-8") as f:
        s = json.load(f)
    for k, types in FIELDS.items():
        if k not in s:
            bad.append(f"summary.json lacks '{k}'")
        elif not type_ok(s[k], types):
            bad.append(f"summary.json '{k}' has the wrong type: {s[k]!r}")
    if s.get("outcome") not in OUTCOMES:
        bad.append(f"outcome {s.get('outcome')!r} is not one of DESIGN.md's")
    for e in s.get("events", []):
        if set(e) != {"t_s", "kind", "detail"}:
            bad.append(f"event {e!r} does not have exactly t_s, kind, detail")
            break
    if lines and not lines[0].startswith(f"{s.get('scenario')}: {s.get('outcome')}"):
        bad.append(f"summary line {lines[0]!r} does not start with '<scenario>: <outcome>'")
    with open(os.path.join(a.out, "trajectory.png"), "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            bad.append("trajectory.png is not a PNG")

    def want(name, got, ok, what):
        if not ok:
            bad.append(f"{name}: expected {what}, got {got!r}")

    if a.outcome is not None:
        want("outcome", s["outcome"], s["outcome"] == a.outcome, a.outcome)
    if a.collision is not None:
        want("collision", s["collision"], s["collision"] == a.collision, a.collision)
    if a.host_reacquired is not None:
        want("host_reacquired", s["host_reacquired"],
             s["host_reacquired"] == a.host_reacquired, a.host_reacquired)
    if a.detected is not None:
        det = s["first_detection_s"] is not None
        want("first_detection_s", s["first_detection_s"], det == a.detected,
             "a time" if a.detected else "null")
    if a.max_final_dev is not None:
        v = s["final_deviation_m"]
        want("final_deviation_m", v, v is not None and abs(v) < a.max_final_dev,
             f"|value| < {a.max_final_dev} m")
    if a.max_abs_dev is not None:
        v = s["max_deviation_m"]
        want("max_deviation_m", v, v is not None and abs(v) <= a.max_abs_dev,
             f"|value| <= {a.max_abs_dev} m")
    if a.side is not None:
        v = s["max_deviation_m"] or 0.0
        want("max_deviation_m", v, (v > 0) if a.side == "left" else (v < 0),
             f"avoidance to the {a.side} ({'> 0' if a.side == 'left' else '< 0'})")
    if a.max_false is not None:
        want("false_detections", s["false_detections"], s["false_detections"] <= a.max_false,
             f"<= {a.max_false}")
    events = s.get("events", [])
    for ev in a.event:
        kind, _, detail = ev.partition("=")
        want("events", [e for e in events if e.get("kind") == kind],
             any(e.get("kind") == kind and e.get("detail") == detail for e in events),
             f"an event {kind} '{detail}'")
    for kind in a.no_event:
        got = [e for e in events if e.get("kind") == kind]
        want("events", got, not got, f"no event {kind}")
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
