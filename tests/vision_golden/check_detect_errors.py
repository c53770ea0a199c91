#!/usr/bin/python3
"""`oa-sil detect` on bad input: every case must exit 2 with exactly one line on stderr that
names the problem (a word we look for), print nothing on stdout, and never crash.

    check_detect_errors.py OA_SIL GOOD_FRAME.pgm SCRATCH_DIR
"""

import os
import subprocess
import sys

HEADER = b"P5\n256 256\n255\n"
PIXELS = bytes(range(256)) * 256


def main():
    oa_sil, good, scratch = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(scratch, exist_ok=True)
    files = {
        "text.pgm": b"hello, not an image\n",
        "empty.pgm": b"",
        "p2.pgm": b"P2\n256 256\n255\n0 0 0\n",
        "p6.pgm": b"P6\n256 256\n255\n" + PIXELS * 3,
        "small.pgm": b"P5\n128 256\n255\n" + PIXELS[:128 * 256],
        "huge_dims.pgm": b"P5\n99999999999 256\n255\n",
        "maxval16.pgm": b"P5\n256 256\n65535\n" + PIXELS * 2,
        "truncated.pgm": HEADER + PIXELS[:1000],
        "header_only.pgm": b"P5\n256 256\n",
        "trailing.pgm": HEADER + PIXELS + b"extra",
        "bad_number.pgm": b"P5\n256 abc\n255\n" + PIXELS,
    }
    for name, data in files.items():
        with open(os.path.join(scratch, name), "wb") as fp:
            fp.write(data)
    s = lambda n: os.path.join(scratch, n)  # noqa: E731
    cases = [
        ([s("text.pgm")], "not a PGM"),
        ([s("empty.pgm")], "not a PGM"),
        ([s("p2.pgm")], "P2"),
        ([s("p6.pgm")], "P5"),
        ([s("small.pgm")], "128x256"),
        ([s("huge_dims.pgm")], "too large"),
        ([s("maxval16.pgm")], "maxval"),
        ([s("truncated.pgm")], "truncated"),
        ([s("header_only.pgm")], "truncated"),
        ([s("trailing.pgm")], "trailing"),
        ([s("bad_number.pgm")], "height"),
        ([s("missing.pgm")], "cannot open"),
        ([scratch], "directory"),
        ([good, "--template", "6,2,2,6,4,24"], "T1MIN"),
        ([good, "--template", "2,6,2,6,25,24"], "T3MIN"),
        ([good, "--template", "2,6,2,6,4"], "6 values"),
        ([good, "--template", "2,6,2,6,4,300"], "T3MAX"),
        ([good, "--template", "a,b,c,d,e,f"], "--template"),
        ([good, "--rows", "3"], "power of two"),
        ([good, "--rows", "512"], "power of two"),
        ([good, "--row0", "250"], "outside the frame"),
        ([good, "--row0", "-1"], "outside the frame"),
        ([good, "--row0", "0", "--rows", "256"], None),
        ([good, "--grouping", "diagonal"], "--grouping"),
        ([good, "--min-contrast", "256"], "--min-contrast"),
        ([], "frame"),
    ]
    failures = []
    for args, word in cases:
        p = subprocess.run([oa_sil, "detect"] + args, capture_output=True, text=True)
        label = " ".join(args) or "(no arguments)"
        if word is None:
            if p.returncode != 0:
                failures.append("%s: exit %d, want 0: %s" % (label, p.returncode, p.stderr))
            continue
        lines = p.stderr.splitlines()
        if p.returncode != 2:
            failures.append("%s: exit %d, want 2 (stderr %r)" % (label, p.returncode,
                                                                p.stderr))
        elif len(lines) != 1:
            failures.append("%s: %d lines on stderr, want 1: %r" % (label, len(lines),
                                                                   p.stderr))
        elif word.lower() not in lines[0].lower():
            failures.append("%s: message %r does not name %r" % (label, lines[0], word))
        elif p.stdout:
            failures.append("%s: printed on stdout: %r" % (label, p.stdout[:80]))
    for f in failures:
        print(f)
    print("%d bad-input cases, %d failures" % (len(cases), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
