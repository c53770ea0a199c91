#!/usr/bin/python3
"""Write the seed corpora of the fuzz targets from the golden vectors (run once; the seeds
are committed).  /usr/bin/python3 tests/fuzz/make_seeds.py"""

import os

HERE = os.path.dirname(os.path.abspath(__file__))
VEC = os.path.join(HERE, "..", "vectors")


def rows_of(pgm, row0=246, n=8):
    data = open(os.path.join(VEC, pgm), "rb").read()
    px = data[len(b"P5\n256 256\n255\n"):]
    return px[row0 * 256:(row0 + n) * 256]


def cfg(grouping=0, side=0, shift=2, rows_log2=3, contrast=0, tmpl=(2, 6, 2, 6, 4, 24),
        left=85, right=170, row0=0):
    return bytes([grouping | (side << 1) | (shift << 4), rows_log2, contrast, *tmpl, left,
                  right, row0])


def main():
    vdir = os.path.join(HERE, "corpus", "vision")
    pdir = os.path.join(HERE, "corpus", "pgm")
    os.makedirs(vdir, exist_ok=True)
    os.makedirs(pdir, exist_ok=True)
    seeds = {
        "sample_sliding": cfg() + rows_of("sample_frame.pgm"),
        "full_view_listing": cfg(grouping=1) + rows_of("code_p16_full_view.pgm"),
        "phase_b_listing": cfg(grouping=1) + rows_of("grouping_first_max_b_sliding.pgm"),
        "noise_contrast": cfg(contrast=40) + rows_of("contrast_off_noise_left.pgm"),
        "one_row": cfg(rows_log2=0) + rows_of("code_p16_centre.pgm", n=1),
        "flat": cfg() + bytes([128]) * 256,
    }
    for name, data in seeds.items():
        open(os.path.join(vdir, name), "wb").write(data)
    header = b"P5\n256 256\n255\n"
    pgms = {
        "sample_frame.pgm": open(os.path.join(VEC, "sample_frame.pgm"), "rb").read(),
        "comment.pgm": b"P5\n# made by hand\n256 256\n# maxval next\n255\n" + bytes(65536),
        "truncated.pgm": header + bytes(100),
        "p2.pgm": b"P2\n256 256\n255\n0 1 2\n",
        "small.pgm": b"P5 4 4 255\n" + bytes(16),
    }
    for name, data in pgms.items():
        open(os.path.join(pdir, name), "wb").write(data)


if __name__ == "__main__":
    main()
