#!/usr/bin/python3
"""Run `oa-sil detect` on every golden vector and compare its JSON with the reference's.

    compare_detect.py OA_SIL VECTOR_DIR

Every field must match; arrays are compared column by column and the first differing
columns are named. Exit 0 when every vector agrees (and there is at least one), 1 otherwise.
"""

import json
import os
import subprocess
import sys

FIELDS = ["average", "filtered", "turning", "codes", "left", "centre", "right", "detected"]


def compare(name, got, want):
    errors = []
    extra = sorted(set(got) - set(FIELDS))
    if extra:
        errors.append("unexpected fields %s" % extra)
    for f in FIELDS:
        if f not in got:
            errors.append("field %s missing" % f)
            continue
        g, w = got[f], want[f]
        if isinstance(w, list):
            if len(g) != len(w):
                errors.append("%s: %d entries, want %d (got %s, want %s)"
                              % (f, len(g), len(w), g[:20], w[:20]))
                continue
            bad = [i for i in range(len(w)) if g[i] != w[i]]
            if bad:
                errors.append("%s differs at %d columns, first %s: got %s want %s"
                              % (f, len(bad), bad[:5], [g[i] for i in bad[:5]],
                                 [w[i] for i in bad[:5]]))
        elif g != w or type(g) is not type(w):
            errors.append("%s: got %r want %r" % (f, g, w))
    return ["%s: %s" % (name, e) for e in errors]


def main():
    oa_sil, vdir = sys.argv[1], sys.argv[2]
    with open(os.path.join(vdir, "vectors.json")) as fp:
        vectors = json.load(fp)["vectors"]
    failures = [] if vectors else ["no vectors in the manifest: nothing was compared"]
    columns = 0
    for v in vectors:
        cmd = [oa_sil, "detect", os.path.join(vdir, v["frame"])] + v["args"]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            failures.append("%s: exit %d: %s" % (v["name"], p.returncode, p.stderr.strip()))
            continue
        try:
            got = json.loads(p.stdout)
        except ValueError as e:
            failures.append("%s: output is not JSON (%s)" % (v["name"], e))
            continue
        with open(os.path.join(vdir, v["expected"])) as fp:
            want = json.load(fp)
        failures += compare(v["name"], got, want)
        columns += 3 * 256
    for f in failures:
        print(f)
    print("%d vectors, %d columns compared, %d failures" % (len(vectors), columns,
                                                            len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
