#!/usr/bin/env python3
"""An independent reference for the scenario validator: Debian's python3-jsonschema (draft
2020-12) must accept every scenario file the project ships (and oa-sil must load each) and
reject each schema-level invalid file, and the JSON path oa-sil names must be one that
jsonschema reports too.

  check_schema_agrees.py --oa-sil EXE --schema sil/scenario/schema.json --valid F... \
                         --invalid F...
"""
import argparse
import json
import os
import re
import subprocess
import sys

import jsonschema


def dotted(path):
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (("." if out else "") + str(p))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--schema", required=True)
    ap.add_argument("--valid", nargs="*", default=[])
    ap.add_argument("--invalid", nargs="*", default=[])
    a = ap.parse_args()
    with open(a.schema, encoding="utf-8") as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    v = jsonschema.Draft202012Validator(schema)
    bad = []
    no_dir = os.path.join(a.schema, "never")
    for path in a.valid:
        with open(path, encoding="utf-8") as f:
            errs = list(v.iter_errors(json.load(f)))
        if errs:
            bad.append(f"{path}: jsonschema rejects a shipped file: {errs[0].message}")
        # oa-sil loads it too: with an output folder it cannot create (under a plain file,
        # which not even root can do), a file that loads fails at --out and nothing runs
        p = subprocess.run([a.oa_sil, "run", path, "--out", no_dir],
                           capture_output=True, text=True)
        if p.returncode != 2 or f"--out {no_dir}" not in p.stderr:
            bad.append(f"{path}: oa-sil does not load a shipped file: {p.stderr.strip()}")
    for path in a.invalid:
        with open(path, encoding="utf-8") as f:
            errs = list(v.iter_errors(json.load(f)))
        if not errs:
            bad.append(f"{path}: jsonschema accepts a file meant to be invalid")
            continue
        # every path jsonschema names, including those inside oneOf branches
        paths = set()
        stack = list(errs)
        while stack:
            e = stack.pop()
            paths.add(dotted(e.absolute_path))
            stack.extend(e.context or [])
        p = subprocess.run([a.oa_sil, "run", path, "--out", no_dir],
                           capture_output=True, text=True)
        m = re.match(r"oa-sil: [^:]*: (?:unknown key '([^']*)' at (\S+)|([^:]*):|must be)",
                     p.stderr)
        if p.returncode != 2 or not m:
            bad.append(f"{path}: oa-sil did not reject it with a path ({p.stderr.strip()})")
            continue
        if m.group(1):
            ours = m.group(2) + "." + m.group(1) if m.group(2) != "top" else m.group(1)
            ours_parent = "" if m.group(2) == "top" else m.group(2)
            ok = ours_parent in paths or ours in paths
        else:
            ours = "" if m.group(3) in (None, "top level") else m.group(3)
            ok = ours in paths or any(q.startswith(ours) for q in paths)
        print(f"{path}: oa-sil names '{ours}', jsonschema {sorted(paths)}")
        if not ok:
            bad.append(f"{path}: oa-sil names '{ours}', jsonschema names {sorted(paths)}")
    for b in bad:
        print("FAIL:", b)
    print(f"{len(a.valid)} valid and {len(a.invalid)} invalid files checked")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
