#!/usr/bin/env python3
"""Benchmark: the realtime factor (simulated seconds per wall second, one core) of a scenario,
sil/scenarios/default.json by default. Not a test: it prints numbers (sil/README.md reports
them). Build the release preset first for meaningful figures:

  cmake --preset release && cmake --build --preset release --target oa-sil
  tests/sil/bench_realtime.py --oa-sil build/release/sil/app/oa-sil [--runs 3] [SCENARIO]

Each run is pinned to one CPU (taskset) when taskset exists, and the median is reported. The
wall-clock factor suffers when other work shares the machine; the simulated seconds per CPU
second of the process (getrusage, including the whole oa-sil run: loading, picture) does not.
"""
import argparse
import json
import os
import resource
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
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            p = subprocess.run(pin + [a.oa_sil, "run", a.scenario, "--out", out],
                               capture_output=True, text=True)
            if p.returncode not in (0, 1):
                sys.exit(f"oa-sil run failed ({p.returncode}): {p.stderr.strip()}")
            with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
                s = json.load(f)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            s["cpu_s"] = cpu
            rows.append(s)
            print(f"run {i + 1}: sim {s['sim_time_s']:.1f} s, wall {s['wall_time_s']:.3f} s, "
                  f"{s['realtime_factor']:.0f}x real time; process CPU {cpu:.3f} s, "
                  f"{s['sim_time_s'] / cpu:.0f} sim s per CPU s ({s['outcome']})")
    rtf = statistics.median(r["realtime_factor"] for r in rows)
    per_cpu = statistics.median(r["sim_time_s"] / r["cpu_s"] for r in rows)
    print(f"{rows[0]['scenario']}: median realtime factor {rtf:.0f}x, {per_cpu:.0f} simulated "
          f"seconds per CPU second, over {a.runs} runs (sim {rows[0]['sim_time_s']:.1f} s"
          f"{', one core' if pin else ''}; os.getloadavg {os.getloadavg()[0]:.1f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
