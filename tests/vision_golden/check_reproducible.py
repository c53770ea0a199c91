#!/usr/bin/python3
"""Regenerate the golden vectors into OUTDIR and fail if any file differs from, is missing
from, or is extra to the committed VECTOR_DIR.

    check_reproducible.py GENERATOR VECTOR_DIR OUTDIR
"""

import filecmp
import os
import shutil
import subprocess
import sys


def main():
    gen, vdir, out = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([sys.executable, gen, out], check=True)
    made = set(os.listdir(out))
    committed = {f for f in os.listdir(vdir) if f.endswith((".pgm", ".json"))}
    problems = [] if made else ["the generator wrote no files"]
    problems += ["missing from the committed vectors: %s" % f for f in sorted(made - committed)]
    problems += ["committed but no longer generated: %s" % f for f in sorted(committed - made)]
    for f in sorted(made & committed):
        if not filecmp.cmp(os.path.join(out, f), os.path.join(vdir, f), shallow=False):
            problems.append("differs from the committed file: %s" % f)
    for p in problems:
        print(p)
    print("%d files regenerated, %d problems" % (len(made), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
