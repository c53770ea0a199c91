#!/usr/bin/env python3
"""Benchmark: the realtime factor (simulated seconds per wall second, one core) of a scenario,
sil/scenarios/default.json by default. Not a test: it prints numbers (sil/README.md reports
them). Build the release preset first for meaningful figures:

  cmake --preset release && cmake --build --preset release --target oa-sil
  tests/sil/bench_realtime.py --oa-sil build/release/sil/app/oa-sil [--runs 3] [SCENARIO]

Each run is pinned to one CPU (taskset) when taskset exists, and the median is reported.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("scenario", nargs="?",
                    default=os.path.join(HERE, "..", "..", "sil", "scenarios", "default.json"))
    a = ap.parse_args()
    pin = ["taskset", "-c", "0"] if shutil.which("taskset") else []
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.runs):
            out = os.path.join(tmp, str(i))
            p = subprocess.run(pin + [a.oa_sil, "run", a.scenario, "--out", out],
                               capture_output=True, text=True)
            if p.returncode not in (0, 1):
                sys.exit(f"oa-sil run failed ({p.returncode}): {p.stderr.strip()}")
            with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
                s = json.load(f)
            rows.append(s)
            print(f"run {i + 1}: sim {s['sim_time_s']:.1f} s, wall {s['wall_time_s']:.3f} s, "
                  f"{s['realtime_factor']:.0f}x real time ({s['outcome']})")
    rtf = statistics.median(r["realtime_factor"] for r in rows)
    print(f"{rows[0]['scenario']}: median realtime factor {rtf:.0f}x over {a.runs} runs "
          f"(sim {rows[0]['sim_time_s']:.1f} s{', one core' if pin else ''})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
