"""Independent Python reference of the vision pipeline (DESIGN.md section 3; thesis 5.2,
5.3, 6.2, 6.3 and the appendix 3 routines average, lpf, locatepeaks, extfeat, testfeat and
contaction).

Written from the design text, not from the C: it works on a list of turning points rather
than scanning the column array, so the two implementations share no structure. Used by
gen_vectors.py to produce the expected JSON of tests/vectors/.
"""

import numpy as np

WIDTH = 256
HEIGHT = 256
NONE, MIN, MAX = 0, 1, 2

DEFAULT_TEMPLATE = (2, 6, 2, 6, 4, 24)  # T1min, T1max, T2min, T2max, T3min, T3max
LEFT_COL = 85    # 55h: leftmost code column below this -> obstacle from the left
RIGHT_COL = 170  # AAh: rightmost code column at or above this -> from the right


def letterbox(frame, row0=246, rows=8):
    """Column mean of `rows` rows starting at row0, truncated (sum >> log2(rows))."""
    assert rows & (rows - 1) == 0 and 1 <= rows <= 256
    assert 0 <= row0 and row0 + rows <= HEIGHT
    block = np.asarray(frame, dtype=np.int64)[row0:row0 + rows, :]
    return [int(v) // rows for v in block.sum(axis=0)]


def lowpass(x, shift=2):
    """y[n] = (x[n] + (2^k - 1) y[n-1]) / 2^k, floored, y[-1] = 0."""
    out = []
    prev = 0
    den = 2 ** shift
    for v in x:
        prev = (v + (den - 1) * prev) // den
        out.append(prev)
    return out


def turning_points(y):
    """Thesis rule, strict both ways, for i = 2 .. 253 (0 none, 1 min, 2 max)."""
    a = np.asarray(y, dtype=np.int64)
    t = np.zeros(WIDTH, dtype=np.int64)
    mid, left, right = a[2:254], a[0:252], a[4:256]
    is_min = (mid < left) & (mid < right)
    is_max = (mid > left) & (mid > right) & ~is_min
    t[2:254][is_min] = MIN
    t[2:254][is_max] = MAX
    return [int(v) for v in t]


def groups(turning, filtered, grouping="sliding"):
    """All groups (max1, min1, max2, min2) the detector examines, in order.

    The turning points are taken as a sequence of (column, kind). A group is: a maximum, the
    next minimum after it, the next maximum after that, the next minimum after that. SLIDING
    starts a group at every maximum; LISTING starts the next group at the first maximum
    after the previous group's second maximum. A group the line cuts off ends the search.
    """
    seq = [(c, k) for c, k in enumerate(turning) if k != NONE]

    def next_of(kind, after_col):
        for c, k in seq:
            if c > after_col and k == kind:
                return c
        return None

    result = []
    starts = [c for c, k in seq if k == MAX]
    if grouping == "sliding":
        candidates = iter(starts)
        for m1 in candidates:
            g = _complete(m1, next_of)
            if g is None:
                break
            result.append(g)
    elif grouping == "listing":
        after = -1
        while True:
            m1 = next_of(MAX, after)
            if m1 is None:
                break
            g = _complete(m1, next_of)
            if g is None:
                break
            result.append(g)
            after = g[2]
    else:
        raise ValueError(grouping)
    return result


def _complete(m1, next_of):
    n1 = next_of(MIN, m1)
    if n1 is None:
        return None
    m2 = next_of(MAX, n1)
    if m2 is None:
        return None
    n2 = next_of(MIN, m2)
    if n2 is None:
        return None
    return (m1, n1, m2, n2)


def features(g):
    m1, n1, m2, n2 = g
    return (n1 - m1, m2 - n1, n2 - m2)


def contrast(g, filtered):
    m1, n1, m2, n2 = g
    return min(filtered[m1], filtered[m2]) - max(filtered[n1], filtered[n2])


def is_code(g, filtered, template, min_contrast):
    t1, t2, t3 = features(g)
    lo1, hi1, lo2, hi2, lo3, hi3 = template
    if not (lo1 <= t1 <= hi1 and lo2 <= t2 <= hi2 and lo3 <= t3 <= hi3):
        return False
    # beyond the thesis; 0 means no test
    return min_contrast == 0 or contrast(g, filtered) >= min_contrast


def detect(frame, template=DEFAULT_TEMPLATE, grouping="sliding", row0=246, rows=8,
           min_contrast=0, shift=2, centre_side="left"):
    """The `oa-sil detect` JSON of one frame (a 256 x 256 array of 0..255)."""
    avg = letterbox(frame, row0, rows)
    filt = lowpass(avg, shift)
    turn = turning_points(filt)
    codes = sorted({g[2] for g in groups(turn, filt, grouping)
                    if is_code(g, filt, template, min_contrast)})
    left = centre = right = False
    if codes:
        left = codes[0] < LEFT_COL
        right = codes[-1] >= RIGHT_COL
        if not left and not right:
            centre = True
            if centre_side == "left":
                left = True
            elif centre_side == "right":
                right = True
    return {
        "average": avg,
        "filtered": filt,
        "turning": turn,
        "codes": codes,
        "left": left,
        "centre": centre,
        "right": right,
        "detected": bool(codes),
    }


def learn(frames, grouping="sliding", row0=246, rows=8, min_contrast=0, last_col=239,
          shift=2):
    """The learn sequence's arithmetic (thesis 6.2, listing `learn`) over 8 frames.

    Per frame: min and max of T1, T2, T3 over the groups with T1 < T3 and T2 < T3 whose last
    point lies at or before `last_col` (and, if min_contrast > 0, with enough contrast).
    Then each of the six values is the truncated mean of the 8 frames' values. Returns the
    template (T1min, T1max, T2min, T2max, T3min, T3max), or None when rejected: a frame in
    which no group qualified, or a mean min above its mean max.
    """
    assert len(frames) == 8
    lows, highs = [], []
    for fr in frames:
        filt = lowpass(letterbox(fr, row0, rows), shift)
        turn = turning_points(filt)
        ts = []
        for g in groups(turn, filt, grouping):
            t1, t2, t3 = features(g)
            if g[3] > last_col or not (t1 < t3 and t2 < t3):
                continue
            if min_contrast and contrast(g, filt) < min_contrast:
                continue
            ts.append((t1, t2, t3))
        if not ts:
            return None
        lows.append([min(t[i] for t in ts) for i in range(3)])
        highs.append([max(t[i] for t in ts) for i in range(3)])
    lo = [sum(f[i] for f in lows) // 8 for i in range(3)]
    hi = [sum(f[i] for f in highs) // 8 for i in range(3)]
    if any(lo[i] > hi[i] for i in range(3)):
        return None
    return (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
