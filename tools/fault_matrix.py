#!/usr/bin/env python3
"""The fault matrix of issue 14: every fault kind of the scenario format injected at three
phases of an avoidance (host following, turning, returning) into one short scenario, each run
by `oa-sil run` and its summary.json checked:

  latch   the unit must latch FAULT within the kind's bound (detection_s <= bound), with no
          collision, both drives stopped and not restarted (no wheel turning again, the drives
          not handed to the host) until the end of the run (no operator sequence is sent), and
          the fault's start and its detection in the summary's events (OA_EVENT carries the same);
  ignore  noise the unit must shrug off (serial line): no latch caused, no collision, the
          drives not handed back by the noise;
  host    the fault is on the host's side of the HOST/8031 mux while the host drives (the unit
          has no access to the chips then): reported, not checked;
  resume  a power loss while the host drives: the unit must come back scanning, not latched
          (nothing was in progress), and no collision.

A case the firmware does not meet yet is a known failure, listed in KNOWN with its reason: it
is printed as such and does not fail the run; any other failing case does (exit 1). A known
failure that passes is printed as "passes (listed as known)" so that the list gets updated.

  tools/fault_matrix.py --oa-sil build/release/sil/app/oa-sil --out /tmp/fm [--camera
      geometric|rendered] [--phase following|turning|returning]... [--kind KIND]...
      [--jobs N] [--markdown]

--markdown prints the table pasted into tests/README.md.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys

# The scenario: a box on the wire 2.6 m ahead, the host at 0.2 m/s; the unit takes the drives
# at about 2.8 s, turns from 2.9 s and is in RECOVER from about 29.3 s (geometric camera; the
# firmware's default configuration; without faults it rejoins the wire). The camera has a CCD's
# sensor noise (the noise model's camera_noise_grey of its realistic preset, 2 grey levels rms,
# and nothing else of the preset): a real camera never delivers one frame twice, so the
# harness turns the firmware's identical-frame rule on (sil/sim/firmware.hpp); a noiseless
# camera shows a bare floor as the same frame stuck or not.
BASE = {
    "seed": 1,
    "host": {"speed_m_s": 0.2},
    "world": {"noise": "none", "noise_overrides": {"camera_noise_grey": 2.0}},
    "obstacles": [{"shape": "box", "x_m": 2.6, "y_m": 0.0, "length_m": 0.3, "width_m": 0.4,
                   "height_m": 0.5, "material": "cardboard"}],
}

# Phase -> where the fault starts (t_s from the start of the run, or from the firmware's first
# entry into an avoidance phase) and where the run ends (duration_s): about 6 s after the
# fault's start, so a detection later than that shows as "not detected". A detected fault ends
# the run 2 s after the latch (the referee's halt confirmation).
PHASES = {
    "following": {"t_s": 1.0, "duration_s": 7.0},
    "turning": {"t_s": 0.3, "after_phase": "turn", "duration_s": 9.5},
    "returning": {"t_s": 0.3, "after_phase": "recover", "duration_s": 36.0},
}

# Detection bounds, s from the fault's start: when the fault first becomes detectable, plus
# 100 ms (issue 14). While the host drives the firmware scans every frame (25 ms). While it
# manoeuvres it reads a frame only between moves (the listing's settling frame and poll after
# each TURN or ADVANCE), so a camera fault becomes detectable only after the move running at
# its start: the longest move, an ADVANCE of 800h counts at the listing's profile, takes 2304
# chip samples (0.61 s), then the settling and the poll frame (50 ms). The implausible-frame
# check wants two bad scans in a row (oa_detect_cfg implausible_frames 2): two moves then.
_CAM_ONE = {"following": 0.15, "turning": 0.76, "returning": 0.76}
_CAM_TWO = {"following": 0.15, "turning": 1.42, "returning": 1.42}
_CAM_ONE_WHY = ("a frame late (25 ms) + 100 ms while following; while manoeuvring after the "
                "move running (up to 0.61 s) and its settling and poll frames (50 ms)")
_CAM_TWO_WHY = ("two bad scans in a row: 2 frames + 100 ms while following; while manoeuvring "
                "two moves with their frames (2 x 0.66 s) + 100 ms")
# camera_slow (factor 4): a frame every 100 ms. The firmware's frame-rate check
# (oa_detect_cfg slow_frame_us 40 ms, slow_frames 2) faults at the second slow frame in a row;
# the first frame after the fault's start may still come in time (25 ms). While manoeuvring,
# after the move running (0.61 s) the first frame may itself be late (up to 100 ms).
_CAM_SLOW = {"following": 0.325, "turning": 1.01, "returning": 1.01}
_CAM_SLOW_WHY = ("two slow frames in a row (2 x 100 ms) after the first frame of the fault, "
                 "which may come in time (25 ms), + 100 ms while following; while manoeuvring "
                 "the move running (up to 0.61 s), a first late frame (100 ms), two slow ones "
                 "(200 ms) + 100 ms")
_BUS = 0.101
_BUS_WHY = "read at the next firmware step (1 ms) + 100 ms"
_STALL = 0.201
_STALL_WHY = ("the count unchanged for the stall time (100 ms, oa_detect_cfg stall_us) "
              "from the next step + 100 ms")

# kind -> (parameters, detection bound (s, or per phase), why that bound).
KINDS = {
    "camera_off": ({"duration_s": 3.0}, _CAM_ONE, _CAM_ONE_WHY),
    "camera_stuck": ({"duration_s": 3.0}, _CAM_ONE, _CAM_ONE_WHY),
    "camera_garbage": ({"duration_s": 3.0}, _CAM_TWO, _CAM_TWO_WHY),
    "camera_slow": ({"duration_s": 3.0, "factor": 4}, _CAM_SLOW, _CAM_SLOW_WHY),
    "camera_dark": ({"duration_s": 3.0}, _CAM_TWO, _CAM_TWO_WHY),
    "camera_saturated": ({"duration_s": 3.0}, _CAM_TWO, _CAM_TWO_WHY),
    "encoder_stop": ({"duration_s": 3.0}, _STALL, _STALL_WHY),
    "encoder_jump": ({"counts": 4096}, _BUS, _BUS_WHY),
    "encoder_noisy": ({"duration_s": 3.0, "amplitude_counts": 50}, _BUS, _BUS_WHY),
    "hctl_no_ack": ({"duration_s": 3.0}, _STALL, _STALL_WHY + " (the reads float to FFh)"),
    "hctl_readback": ({"duration_s": 3.0}, _BUS, _BUS_WHY),
    "hctl_reset": ({}, _STALL, _STALL_WHY + " (the chip idles, its wheel stops)"),
    "wheel_blocked": ({"duration_s": 3.0}, _STALL, _STALL_WHY),
    "serial_garbage": ({"duration_s": 3.0, "rate_bytes_s": 200}, None, "noise: must not act"),
    "serial_burst": ({"bytes": 256}, None, "noise: must not act"),
    "serial_break": ({"duration_s": 1.0}, None, "noise: must not act"),
    "bumper": ({"duration_s": 1.0}, 0.002, "one firmware step (1 ms) + 1 ms"),
    "power_reset": ({"duration_s": 0.1}, 0.11, "power back after 0.1 s: its first step"),
    "brown_out": ({"duration_s": 0.1}, 0.11, "power back after 0.1 s: its first step"),
}


def bound_of(kind, phase):
    b = KINDS[kind][1]
    return b.get(phase) if isinstance(b, dict) else b


HOST_SIDE = {"encoder_stop", "encoder_jump", "encoder_noisy", "hctl_no_ack", "hctl_readback",
             "hctl_reset", "wheel_blocked"}

# (kind, phase) -> why the firmware does not meet the case yet. Phase "*": every phase.
# None today: camera_stuck while following and returning is the identical-frame rule's (a
# camera with sensor noise), camera_slow the frame-rate check's, and hctl_no_ack returning the
# drive-power relay's (opened at once when a chip does not take the stop).
KNOWN = {}


def expectation(kind, phase):
    if kind.startswith("serial_"):
        return "ignore"
    if phase == "following" and kind in HOST_SIDE:
        return "host"
    if phase == "following" and kind in ("power_reset", "brown_out"):
        return "resume"
    return "latch"


def known(kind, phase):
    return KNOWN.get((kind, phase)) or KNOWN.get((kind, "*"))


def scenario(kind, phase, camera):
    params, _, _ = KINDS[kind]
    sc = json.loads(json.dumps(BASE))
    sc["name"] = f"fault_{kind}_{phase}_{camera}"
    sc["camera"] = camera
    ph = dict(PHASES[phase])
    sc["duration_s"] = ph.pop("duration_s")
    f = {"kind": kind}
    f.update(ph)
    f.update(params)
    sc["faults"] = [f]
    return sc


def run_case(oa_sil, out, kind, phase, camera):
    sc = scenario(kind, phase, camera)
    d = os.path.join(out, sc["name"])
    os.makedirs(d, exist_ok=True)
    path = os.path.join(d, "scenario.json")
    with open(path, "w") as fh:
        json.dump(sc, fh, indent=1)
    r = subprocess.run([oa_sil, "run", path, "--out", d], capture_output=True, text=True)
    if r.returncode not in (0, 1):
        return kind, phase, None, f"oa-sil run exit {r.returncode}: {r.stderr.strip()}"
    with open(os.path.join(d, "summary.json")) as fh:
        return kind, phase, json.load(fh), None


def judge(kind, phase, s):
    """Returns (ok, detection text, outcome text)."""
    exp = expectation(kind, phase)
    f = s["faults"][0]
    kinds = [e["kind"] for e in s["events"]]
    det = f["detection_s"]
    dtext = "-" if det is None else f"{det * 1000:.0f} ms"
    problems = []
    if f["start_s"] is None:
        return False, dtext, "the fault never started (phase not reached)"
    if "fault_start" not in kinds:
        problems.append("no fault_start event")
    if s["collision"]:
        problems.append("collision")
    if exp == "latch":
        bound = bound_of(kind, phase)
        if det is None:
            problems.append(f"not detected ({s['outcome']})")
        else:
            if det > bound + 1e-9:
                problems.append(f"detected after {det:.3f} s > {bound} s")
            if "fault_detected" not in kinds:
                problems.append("no fault_detected event")
            if f["stopped_s"] is None:
                problems.append("drives never stopped")
            if f["restarted"]:
                problems.append("restarted without the operator sequence")
    elif exp == "ignore":
        if det is not None:
            problems.append(f"latched ({f['cause']}) on line noise")
        if "drives_given" in kinds and phase != "following" and s["outcome"] != "rejoined":
            problems.append("drives handed back by the noise")
    elif exp == "resume":
        if det is not None:
            problems.append(f"latched ({f['cause']}) with nothing in progress")
    outcome = s["outcome"]
    if exp == "host":
        return True, dtext, f"{outcome} (host's drive: not checked)"
    if problems:
        return False, dtext, "; ".join(problems)
    if exp == "latch":
        return True, dtext, f"latched {f['cause']}, stopped, not restarted"
    if exp == "ignore":
        return True, dtext, "ignored: no latch"
    return True, dtext, "resumed scanning, not latched"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--camera", default="geometric", choices=["geometric", "rendered"])
    ap.add_argument("--phase", action="append", choices=list(PHASES))
    ap.add_argument("--kind", action="append", choices=list(KINDS))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--camera-kinds", action="store_true",
                    help="only the kinds a camera change matters to (camera_*, bumper, power_*)")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    phases = a.phase or list(PHASES)
    kinds = a.kind or list(KINDS)
    if a.camera_kinds:
        kinds = [k for k in kinds if k.startswith("camera_") or k in ("bumper", "power_reset")]
    cases = [(k, p) for k in kinds for p in phases]
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as ex:
        for kind, phase, s, err in ex.map(lambda c: run_case(a.oa_sil, a.out, c[0], c[1],
                                                            a.camera), cases):
            results[(kind, phase)] = (s, err)
    failed = 0
    cells = {}
    notes = []
    for kind, phase in cases:
        s, err = results[(kind, phase)]
        if err:
            ok, dtext, otext = False, "-", err
        else:
            ok, dtext, otext = judge(kind, phase, s)
        k = known(kind, phase) if expectation(kind, phase) != "host" else None
        if k and a.markdown:
            if k not in notes:
                notes.append(k)
            ref = f"[{notes.index(k) + 1}]"
        else:
            ref = f"({k})"
        if not ok and k:
            otext = f"KNOWN FAILURE {ref}: {otext}"
        elif not ok:
            otext = f"FAIL: {otext}"
            failed += 1
        elif k:
            otext = f"passes (listed as known {ref}): {otext}"
        cells[(kind, phase)] = (dtext, otext)
    if a.markdown:
        print(f"| kind ({a.camera} camera) | " + " | ".join(phases) + " |")
        print("|---|" + "---|" * len(phases))
        for kind in kinds:
            row = []
            for p in phases:
                b = bound_of(kind, p)
                btext = "" if b is None or expectation(kind, p) != "latch" else \
                    f" (bound {b * 1000:.0f} ms)"
                row.append(f"{cells[(kind, p)][0]}{btext}: {cells[(kind, p)][1]}")
            print(f"| `{kind}` | " + " | ".join(row) + " |")
        print()
        for i, n in enumerate(notes):
            print(f"[{i + 1}] {n}.  ")
    else:
        for kind, phase in cases:
            dtext, otext = cells[(kind, phase)]
            print(f"{kind:18s} {phase:10s} {dtext:>8s}  {otext}")
    print(f"{len(cases)} cases, {failed} failed", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
