#!/usr/bin/env python3
"""A run you can watch and stop (issue 17): a paced `oa-sil run --realtime` with stderr not a
terminal prints a plain line per event; SIGINT (Ctrl-C) ends it with exit 130, summary.json
and trajectory.png written with outcome "interrupted" at the simulated time reached, and the
LCM log closed cleanly (every event complete: the file ends exactly after its last event).

  test_run_interrupt.py --oa-sil EXE --scenario default.json --out DIR
"""
import argparse
import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import time

HEADER = struct.Struct(">IqqII")


def log_events(path):
    """(number of events, whether the file ends exactly after the last complete event)."""
    with open(path, "rb") as f:
        data = f.read()
    at, n = 0, 0
    while at + HEADER.size <= len(data):
        sync, _, _, clen, dlen = HEADER.unpack_from(data, at)
        if sync != 0xEDA1DA01 or at + HEADER.size + clen + dlen > len(data):
            return n, False
        at += HEADER.size + clen + dlen
        n += 1
    return n, at == len(data)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    log = os.path.join(a.out, "run.lcmlog")
    cmd = [a.oa_sil, "run", a.scenario, "--realtime", "4", "--log", log, "--out",
           os.path.join(a.out, "run")]
    print("$", " ".join(cmd))
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(6.0)  # 24 s of simulated time: the obstacle is seen and avoidance under way
    p.send_signal(signal.SIGINT)
    try:
        out, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
        print("FAIL: the run did not end within 60 s of SIGINT")
        return 1
    print(out + err + f"exit {p.returncode}")
    bad = []
    if p.returncode != 130:
        bad.append(f"exit {p.returncode}, expected 130")
    summary_path = os.path.join(a.out, "run", "summary.json")
    if not os.path.isfile(summary_path):
        bad.append("no summary.json")
    else:
        with open(summary_path, encoding="utf-8") as f:
            s = json.load(f)
        if s.get("outcome") != "interrupted":
            bad.append(f"summary outcome {s.get('outcome')}, expected interrupted")
        if not 5.0 < s.get("sim_time_s", 0) < 60.0:
            bad.append(f"sim_time_s {s.get('sim_time_s')}: not where the run was stopped")
    if not os.path.isfile(os.path.join(a.out, "run", "trajectory.png")):
        bad.append("no trajectory.png")
    n, clean = log_events(log)
    print(f"log: {n} events, ends cleanly: {clean}")
    if n < 100 or not clean:
        bad.append("the log is not closed cleanly after its last event")
    events = [l for l in err.splitlines() if l.startswith("oa-sil: ") and " s  " in l]
    if not events or "\r" in err:
        bad.append("no plain per-event lines on stderr (or terminal control on a pipe)")
    if "interrupted at" not in err:
        bad.append("stderr does not say the run was interrupted")
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
