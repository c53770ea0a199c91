#!/usr/bin/python3
"""Generate the golden vectors of the vision pipeline: synthetic camera frames (binary PGM)
and the `oa-sil detect` JSON the independent reference (vision_ref.py) expects for them.

    /usr/bin/python3 tests/ref/gen_vectors.py tests/vectors

writes <name>.pgm frames, <name>.json expectations, vectors.json (the manifest: frame,
oa-sil detect arguments, expectation, what the vector is about) and sample_frame.pgm.
Everything is deterministic (own LCG for noise, no numpy RNG), so a rerun reproduces the
committed files byte for byte (ctest vision_golden_vectors_are_reproducible).

Each vector may carry an `intent` (a subset of the expected fields, or a code-count range)
that the generator asserts, so a vector cannot silently stop showing what it was made for.
"""

import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vision_ref as ref  # noqa: E402

W = H = 256


class Lcg:
    """32-bit LCG (Numerical Recipes constants): portable, reproducible noise."""

    def __init__(self, seed):
        self.s = seed & 0xFFFFFFFF

    def next(self):
        self.s = (1664525 * self.s + 1013904223) & 0xFFFFFFFF
        return self.s >> 8

    def uniform(self, n):
        """integer in [-n, n]"""
        return (self.next() % (2 * n + 1)) - n if n > 0 else 0


def code_row(bar, gap, long_gap, phase=0, lo=30, hi=200, x0=0, x1=W, bg=None):
    """One line with the thesis-style code: two bars of `bar` px separated by `gap` px,
    then a dark run of `long_gap` px, repeated; drawn on columns x0..x1-1 (the lit face),
    background `bg` (default lo) elsewhere."""
    period = 2 * bar + gap + long_gap
    row = np.full(W, lo if bg is None else bg, dtype=np.int64)
    for c in range(x0, x1):
        u = (c - phase) % period
        row[c] = hi if (u < bar or bar + gap <= u < 2 * bar + gap) else lo
    return row


def frame_with(letterbox_row, rows=range(246, 254), filler=None, noise=0, seed=1):
    """A frame: `letterbox_row` on the given rows, `filler` (default: a clutter pattern that
    is not a code) elsewhere, plus uniform noise of +-noise on every pixel."""
    f = np.zeros((H, W), dtype=np.int64)
    if filler is None:
        # rows outside the letterbox: an equal-bar texture with a vertical gradient, so a
        # pipeline that read the wrong rows would see something else
        for r in range(H):
            f[r, :] = [(60 + r // 2) if (c // 8) % 2 else 20 for c in range(W)]
    else:
        f[:, :] = filler
    for r in rows:
        f[r, :] = letterbox_row
    if noise:
        rng = Lcg(seed)
        for r in range(H):
            for c in range(W):
                f[r, c] += rng.uniform(noise)
    return np.clip(f, 0, 255).astype(np.uint8)


def write_pgm(path, frame):
    with open(path, "wb") as fp:
        fp.write(b"P5\n256 256\n255\n")
        fp.write(frame.astype(np.uint8).tobytes())


def dump_expected(result):
    """One field per line: valid JSON, readable diffs."""
    keys = ["average", "filtered", "turning", "codes", "left", "centre", "right", "detected"]
    body = ",\n".join('  "%s": %s' % (k, json.dumps(result[k], separators=(",", ":")))
                      for k in keys)
    return "{\n" + body + "\n}\n"


def parse_args(args):
    """oa-sil detect options -> vision_ref.detect keyword arguments."""
    kw = {}
    it = iter(args)
    for a in it:
        v = next(it)
        if a == "--template":
            kw["template"] = tuple(int(x) for x in v.split(","))
        elif a == "--grouping":
            kw["grouping"] = v
        elif a == "--row0":
            kw["row0"] = int(v)
        elif a == "--rows":
            kw["rows"] = int(v)
        elif a == "--min-contrast":
            kw["min_contrast"] = int(v)
        else:
            raise ValueError(a)
    return kw


def find_x0(bar, gap, long_gap, want_leftmost, span=60):
    """Left edge of a lit face whose leftmost detected code lands on want_leftmost."""
    for x0 in range(0, 200):
        fr = frame_with(code_row(bar, gap, long_gap, phase=x0, x0=x0, x1=x0 + span))
        codes = ref.detect(fr)["codes"]
        if codes and codes[0] == want_leftmost:
            return x0
    raise RuntimeError("no face edge gives leftmost %d" % want_leftmost)


def find_x1(bar, gap, long_gap, want_rightmost, span=60):
    """Right edge of a lit face whose rightmost detected code lands on want_rightmost."""
    for x1 in range(60, 257):
        fr = frame_with(code_row(bar, gap, long_gap, phase=x1, x0=x1 - span, x1=x1))
        codes = ref.detect(fr)["codes"]
        if codes and codes[-1] == want_rightmost:
            return x1
    raise RuntimeError("no face edge gives rightmost %d" % want_rightmost)


def build():
    """(name, frame, args, about, intent) for every vector."""
    v = []
    flat = np.full(W, 128)

    # no code at all
    v.append(("none_flat_grey", frame_with(flat, filler=128), [], "plain grey: no turning point",
              {"detected": False, "codes": []}))
    v.append(("none_all_zero", np.zeros((H, W), dtype=np.uint8), [], "black frame, no overflow",
              {"detected": False}))
    v.append(("none_all_255", np.full((H, W), 255, dtype=np.uint8), [],
              "white frame, no overflow", {"detected": False}))
    v.append(("none_uniform_bars_p16",
              frame_with(np.array([200 if (c // 8) % 2 == 0 else 30 for c in range(W)])), [],
              "equal 8 px bars (a wall texture): T1 = T2 = T3 = 8, outside the template",
              {"detected": False}))
    v.append(("none_gradient", frame_with(np.arange(W) * 255 // (W - 1)), [],
              "a monotone ramp has no turning points", {"detected": False}))
    v.append(("none_noise_8", frame_with(flat, filler=128, noise=8, seed=11), [],
              "noise alone (+-8 on 128): whatever the thesis rule makes of it", None))

    # the thesis code, period 16 (bars 3, gap 3, dark 7), at different places
    b, g, L = 3, 3, 7
    v.append(("code_p16_full_view", frame_with(code_row(b, g, L)), [],
              "code across the whole line: left and right", {"left": True, "right": True,
                                                             "centre": False}))
    v.append(("code_p16_centre", frame_with(code_row(b, g, L, x0=100, x1=160)), [],
              "code on a face in mid view: centre, a-priori side left",
              {"left": True, "centre": True, "right": False}))
    v.append(("code_p16_from_left", frame_with(code_row(b, g, L, x0=0, x1=70)), [],
              "code on the left of the view", {"left": True, "centre": False, "right": False}))
    v.append(("code_p16_from_right", frame_with(code_row(b, g, L, x0=180, x1=W)), [],
              "code on the right of the view", {"left": False, "centre": False,
                                                "right": True}))
    v.append(("code_p16_narrow_face", frame_with(code_row(b, g, L, x0=120, x1=140)), [],
              "a face only 20 px wide (partial coverage)", None))

    # other periods and bar widths
    for (bb, gg, ll) in [(2, 3, 7), (4, 3, 9), (4, 4, 8), (3, 3, 12), (5, 5, 14), (2, 2, 8)]:
        p = 2 * bb + gg + ll
        v.append(("code_b%dg%dl%d_p%d" % (bb, gg, ll, p),
                  frame_with(code_row(bb, gg, ll, x0=40, x1=220)), [],
                  "bars %d px, gap %d px, dark %d px (period %d)" % (bb, gg, ll, p), None))
    v.append(("code_b5g5l14_own_template",
              frame_with(code_row(5, 5, 14, x0=40, x1=220)), ["--template", "4,6,4,6,10,16"],
              "a wider code with a template that fits it", {"detected": True}))

    # phases
    for ph in (0, 3, 6, 9, 12, 15):
        v.append(("code_p16_phase%02d" % ph, frame_with(code_row(b, g, L, phase=ph, x0=60,
                                                                 x1=200)), [],
                  "period 16 code shifted by %d px" % ph, {"detected": True}))

    # contrast
    for lo, hi in ((40, 60), (100, 120), (5, 250)):
        v.append(("code_p16_contrast_%d_%d" % (lo, hi),
                  frame_with(code_row(b, g, L, lo=lo, hi=hi, x0=40, x1=220)), [],
                  "bars %d on %d grey" % (hi, lo), None))

    # noise
    for n in (4, 12, 24):
        v.append(("code_p16_noise%d" % n,
                  frame_with(code_row(b, g, L, x0=40, x1=220), noise=n, seed=100 + n), [],
                  "period 16 code with +-%d noise on every pixel" % n, None))

    # grouping modes: the same frame, LISTING misses what SLIDING finds
    ph = frame_with(code_row(3, 2, 11))
    v.append(("grouping_sliding", ph, ["--grouping", "sliding"],
              "bars 3, gap 2, dark 11: every maximum starts a group",
              {"detected": True, "min_codes": 10}))
    v.append(("grouping_listing", ph, ["--grouping", "listing"],
              "same frame with the 8031's grouping: after the first group the groups start "
              "at the second bar, out of the code's phase", {"max_codes": 2}))

    fb = frame_with(code_row(3, 2, 11, phase=24 - 5, x0=24, x1=230))
    v.append(("grouping_first_max_b_sliding", fb, ["--grouping", "sliding"],
              "the lit face begins with the second bar of a code: SLIDING finds the code",
              {"detected": True, "min_codes": 8}))
    v.append(("grouping_first_max_b_listing", fb, ["--grouping", "listing"],
              "the same frame with LISTING: the line's first maximum is a second bar, so every "
              "group starts out of phase and no code is found", {"detected": False,
                                                                   "max_codes": 0}))

    # least contrast (beyond the thesis)
    nz = frame_with(code_row(b, g, L, x0=150, x1=230), filler=None, noise=6, seed=7)
    rng = Lcg(4242)
    for r in range(246, 254):
        for c in range(0, 140):
            nz[r, c] = 128 + rng.uniform(10)
    v.append(("contrast_off_noise_left", nz, [],
              "noise (+-10) on the left, a code on the right, no contrast test", None))
    v.append(("contrast_40_noise_left", nz, ["--min-contrast", "40"],
              "the same with --min-contrast 40: only the real code's groups pass",
              {"detected": True, "right": True}))

    # letterbox rows
    rw = frame_with(code_row(b, g, L, x0=60, x1=200), rows=range(100, 104))
    v.append(("rows_100_4", rw, ["--row0", "100", "--rows", "4"],
              "code on rows 100..103 only, letterbox there", {"detected": True}))
    v.append(("rows_default_miss", rw, [],
              "the same frame with the default rows 246..253: the code is not there",
              {"detected": False}))
    v.append(("rows_0_1", frame_with(code_row(b, g, L), rows=[0]), ["--row0", "0", "--rows",
                                                                     "1"],
              "a single line, the top one", {"detected": True}))

    # code map boundaries: faces placed so the leftmost / rightmost code is on either side
    for want in (84, 85):
        x0 = find_x0(b, g, L, want)
        v.append(("edge_leftmost_%d" % want,
                  frame_with(code_row(b, g, L, phase=x0, x0=x0, x1=x0 + 60)), [],
                  "leftmost code at column %d (threshold 85)" % want,
                  {"left": True, "centre": want >= 85}))
    for want in (169, 170):
        x1 = find_x1(b, g, L, want)
        v.append(("edge_rightmost_%d" % want,
                  frame_with(code_row(b, g, L, phase=x1, x0=x1 - 60, x1=x1)), [],
                  "rightmost code at column %d (threshold 170)" % want,
                  {"right": want >= 170, "centre": want < 170}))

    # the bundled sample (README quick start)
    v.append(("sample_frame", frame_with(code_row(b, g, L, x0=96, x1=176), noise=3, seed=2026),
              [], "the sample frame of the quick start: a face in mid view",
              {"detected": True, "centre": True}))
    return v


def build_calibrations():
    """(name, frames, grouping, about, want_ok) for the calibration vectors: 8 frames of a
    plain board filling the view, each with its own noise."""
    cal = []
    for (bb, gg, ll) in [(3, 3, 7), (4, 3, 9)]:
        frames = [frame_with(code_row(bb, gg, ll, phase=k), noise=6, seed=500 + k)
                  for k in range(8)]
        cal.append(("calib_b%dg%dl%d" % (bb, gg, ll), frames, "sliding",
                    "plain board, bars %d, gap %d, dark %d, 8 frames with their own noise and "
                    "phase" % (bb, gg, ll), True))
    frames = [frame_with(code_row(3, 3, 7, phase=k), noise=6, seed=500 + k) for k in range(7)]
    frames.append(frame_with(np.full(W, 128), filler=128))
    cal.append(("calib_one_frame_without_code", frames, "sliding",
                "the board left the view in the last frame: rejected", False))
    return cal


def check_intent(name, result, intent):
    if not intent:
        return
    for k, want in intent.items():
        if k == "min_codes":
            ok = len(result["codes"]) >= want
        elif k == "max_codes":
            ok = len(result["codes"]) <= want
        else:
            ok = result[k] == want
        if not ok:
            raise SystemExit("vector %s: reference gives %s = %r, the vector wants %r"
                             % (name, k, result.get(k, result["codes"]), want))


def main():
    if len(sys.argv) != 2:
        raise SystemExit("usage: gen_vectors.py OUTDIR")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    manifest = []
    frames_written = {}
    for name, fr, args, about, intent in build():
        key = fr.tobytes()
        frame_name = frames_written.get(key)
        if frame_name is None:
            frame_name = name + ".pgm"
            write_pgm(os.path.join(out, frame_name), fr)
            frames_written[key] = frame_name
        result = ref.detect(fr, **parse_args(args))
        check_intent(name, result, intent)
        with open(os.path.join(out, name + ".json"), "w") as fp:
            fp.write(dump_expected(result))
        manifest.append({"name": name, "frame": frame_name, "args": args,
                         "expected": name + ".json", "about": about})
    calibrations = []
    for name, frames, grouping, about, want_ok in build_calibrations():
        names = []
        for fr in frames:
            key = fr.tobytes()
            frame_name = frames_written.get(key)
            if frame_name is None:
                frame_name = "%s_%d.pgm" % (name, len(names))
                write_pgm(os.path.join(out, frame_name), fr)
                frames_written[key] = frame_name
            names.append(frame_name)
        tmpl = ref.learn(frames, grouping=grouping)
        if (tmpl is not None) != want_ok:
            raise SystemExit("calibration %s: reference gives %r" % (name, tmpl))
        calibrations.append({"name": name, "frames": names, "grouping": grouping,
                             "about": about,
                             "template": list(tmpl) if tmpl is not None else None})
    with open(os.path.join(out, "vectors.json"), "w") as fp:
        json.dump({"vectors": manifest, "calibrations": calibrations}, fp, indent=1)
        fp.write("\n")


if __name__ == "__main__":
    main()
