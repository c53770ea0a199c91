#!/usr/bin/env python3
"""The world's noise model makes the seed matter (sil/README.md, "Noise model"):

  check_noise.py --oa-sil EXE --scenario FILE --out DIR

Writes FILE with "world": {"noise": "realistic"} added, runs it with seeds 1, 2, 3 and seed 1
again: the three seeds must give three different final deviations, and the two seed-1 runs
byte-identical summaries apart from the wall_* lines. The same file without the world block
must give the same final deviation for seeds 1 and 2 (no noise: the seed changes nothing in a
geometric-camera run). Exit 0 pass, 1 fail.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_determinism import run as run_with  # noqa: E402  (one runner for both checks)


def run(exe, scenario, out, seed):
    """oa-sil run with --seed: (summary.json without its wall-clock lines, the summary)."""
    return run_with(exe, scenario, out, ["--seed", str(seed)])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    with open(a.scenario, encoding="utf-8") as f:
        doc = json.load(f)
    doc.pop("world", None)
    doc.pop("expect", None)
    plain = os.path.join(a.out, "plain.json")
    noisy = os.path.join(a.out, "noisy.json")
    with open(plain, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)
    doc["world"] = {"noise": "realistic"}
    with open(noisy, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)
    fails = []
    texts, devs = {}, {}
    for seed in (1, 2, 3):
        texts[seed], s = run(a.oa_sil, noisy, os.path.join(a.out, f"noisy{seed}"), seed)
        devs[seed] = s["final_deviation_m"]
    again, _ = run(a.oa_sil, noisy, os.path.join(a.out, "noisy1b"), 1)
    if len(set(devs.values())) != 3:
        fails.append(f"noise on: seeds 1, 2, 3 gave final deviations {devs}, not all different")
    if again != texts[1]:
        fails.append("noise on: seed 1 twice gave different summaries")
    _, p1 = run(a.oa_sil, plain, os.path.join(a.out, "plain1"), 1)
    _, p2 = run(a.oa_sil, plain, os.path.join(a.out, "plain2"), 2)
    if p1["final_deviation_m"] != p2["final_deviation_m"]:
        fails.append("noise off: seeds 1 and 2 differ "
                     f"({p1['final_deviation_m']} vs {p2['final_deviation_m']})")
    for f in fails:
        print("FAIL:", f)
    if not fails:
        print(f"PASS: final deviations with noise {devs}; seed 1 repeats byte for byte")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
