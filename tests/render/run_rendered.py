#!/usr/bin/env python3
"""Run a harness scenario with the rendered camera and check it like tests/sil does.

Writes a copy of the scenario with "camera": "rendered" (and the name suffixed "_rendered") in
the output folder, then runs tests/sil/check_run.py on the copy with the remaining arguments,
so the rendered camera meets exactly the expectations the geometric one is held to.

usage: run_rendered.py --check CHECK_RUN.py --oa-sil OA_SIL --scenario S.json --out DIR
                       [check_run options...]
"""
import argparse
import json
import os
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--check", required=True)
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    args, rest = ap.parse_known_args()
    with open(args.scenario, encoding="utf-8") as f:
        doc = json.load(f)
    doc["camera"] = "rendered"
    doc["name"] = doc["name"] + "_rendered"
    os.makedirs(args.out, exist_ok=True)
    copy = os.path.join(args.out, doc["name"] + ".json")
    with open(copy, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=2)
    cmd = [sys.executable, args.check, "--oa-sil", args.oa_sil, "--scenario", copy,
           "--out", os.path.join(args.out, "run")] + rest
    return subprocess.call(cmd)


if __name__ == "__main__":
    sys.exit(main())
