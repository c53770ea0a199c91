#!/usr/bin/env python3
"""Scenario authoring (issue 17): `oa-sil check` and `oa-sil params`, and the "$schema" key.

  test_check_params.py --oa-sil EXE --source DIR

- `oa-sil check` on every file of sil/scenarios and tests/harness/scenarios (which carry a
  "$schema" key): exit 0, one "FILE: ok" line each; with bad files among good ones: exit 2, one
  error line per bad file naming it and the key, the good ones still reported ok;
- `oa-sil params G --json` for fw, vehicle, optics, render, noise: every field of the table the
  run applies (read here from the sources: fw/app/app_cfg.c FIELD(...), member_field(...) in
  sil/world/vehicle.cpp, sil/render/scenario_scene.cpp, sil/world/noise.cpp) with a range, a
  default and a doc line; the defaults equal the initialisers in the headers
  (sil/world/vehicle.hpp, sil/camera/camera.hpp, sil/render/render.hpp, sil/world/noise.hpp)
  and, for fw, the listing value each doc line states in parentheses;
  an unknown group is exit 2.
"""
import argparse
import glob
import json
import os
import re
import sys

import harness_util
from harness_util import bad, check


def run(*args):
    return harness_util.run(*args, timeout=300, tail=2000)


def src(a, rel):
    with open(os.path.join(a.source, rel), encoding="utf-8") as f:
        return f.read()


def initialisers(text, struct):
    body = text.split("struct " + struct + " {", 1)[1].split("\n};", 1)[0]
    return {m.group(2): m.group(3) for m in
            re.finditer(r"^\s*(double|int|bool)\s+(\w+)\s*=\s*([^;]+);", body, re.M)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--source", required=True)
    a = ap.parse_args()
    exe = a.oa_sil
    good = sorted(glob.glob(os.path.join(a.source, "sil", "scenarios", "*.json")) +
                  glob.glob(os.path.join(a.source, "tests", "harness", "scenarios", "*.json")))
    p = run(exe, "check", *good)
    check(p.returncode == 0, f"check of the good files: exit {p.returncode}")
    check(len([l for l in p.stdout.splitlines() if l.endswith(")") and ": ok (" in l]) == len(good),
          "one ok line per good file")
    inv = os.path.join(a.source, "tests", "sil", "invalid")
    bads = [os.path.join(inv, "unknown_fw_override.json"), os.path.join(inv, "bad_enum.json")]
    p = run(exe, "check", good[0], *bads)
    check(p.returncode == 2, f"check with bad files: exit {p.returncode}, expected 2")
    err = p.stderr.splitlines()
    check(len(err) == 2 and "unknown_fw_override.json: overrides.fw.no_such_field" in err[0]
          and "bad_enum.json: camera" in err[1], "one line per bad file naming the key")
    check(f"{good[0]}: ok" in p.stdout, "the good file is still reported ok")

    tables = {
        "fw": re.findall(r'FIELD\("(\w+)"', src(a, "fw/app/app_cfg.c")),
        "vehicle": re.findall(r'member_field\(\s*"(\w+)",\s*&V::', src(a, "sil/world/vehicle.cpp")),
        "optics": re.findall(r'member_field\(\s*"(\w+)",\s*&O::', src(a, "sil/render/scenario_scene.cpp")),
        "render": re.findall(r'member_field\(\s*"(\w+)",\s*&R::', src(a, "sil/render/scenario_scene.cpp")),
        "noise": re.findall(r'member_field\(\s*"(\w+)",\s*&P::', src(a, "sil/world/noise.cpp")),
    }
    inits = {
        "vehicle": initialisers(src(a, "sil/world/vehicle.hpp"), "vehicle_params"),
        "optics": initialisers(src(a, "sil/camera/camera.hpp"), "optics"),
        "render": initialisers(src(a, "sil/render/render.hpp"), "render_params"),
        "noise": initialisers(src(a, "sil/world/noise.hpp"), "noise_params"),
    }
    for group, names in tables.items():
        p = run(exe, "params", group, "--json")
        check(p.returncode == 0, f"params {group}: exit {p.returncode}")
        rows = json.loads(p.stdout) if p.returncode == 0 else []
        check([r["name"] for r in rows] == names, f"params {group}: the fields of its table")
        for r in rows:
            check(r["doc"].strip() != "" and r["min"] <= r["default"] <= r["max"],
                  f"params {group} {r['name']}: doc and range")
            if group in inits and r["name"] in inits[group]:
                v = inits[group][r["name"]]
                want = {"true": 1.0, "false": 0.0}.get(v)
                if want is None:
                    want = eval(v, {"__builtins__": {}})  # literal arithmetic, e.g. 80.0 * ...
                check(abs(r["default"] - want) <= 1e-9 * max(1.0, abs(want)),
                      f"params {group} {r['name']}: default {r['default']}, header says {v}")
            if group == "fw":
                m = re.search(r"\((\d+)\)$", r["doc"])
                if m:
                    check(r["default"] == int(m.group(1)),
                          f"params fw {r['name']}: default {r['default']}, doc says {m.group(1)}")
        if group == "vehicle":
            check(all("," in r["doc"] for r in rows), "params vehicle: a meaning beside each unit")
        p = run(exe, "params", group)
        check(p.returncode == 0 and all(n in p.stdout for n in names), f"params {group} table")
    p = run(exe, "params", "nosuch")
    check(p.returncode == 2 and "nosuch" in p.stderr, "params nosuch: exit 2")
    print(f"{len(bad)} failed checks")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
