#!/usr/bin/env python3
"""Differential test of fw/core/avoid against an independent model.

The model below is a fresh transcription of the listing's obstav (thesis appendix 3) with the
scan-after-move order of the Pascal model (appendix 6), written as straight-line code that
blocks on each move (a Python generator), the way the 8031 program is written, rather than as
the firmware's explicit state machine. Tables are computed here from their definitions.
Random configurations and scan streams (seeded, reproducible) go through both; every command
must agree.

    avoid_model.py --exe path/to/avoid_trace [--runs N] [--seed S]
"""
import argparse
import math
import os
import random
import subprocess
import sys

SIN = [min(255, int(math.floor(256 * math.sin(math.radians(5 * k)) + 0.5))) for k in range(19)]


def _listing_destheta():
    """ltdestheta as transcribed from appendix 3 (tests/vectors/ltdestheta_appendix3.txt)."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "vectors",
                        "ltdestheta_appendix3.txt")
    with open(path) as f:
        rows = [ln for ln in f.read().splitlines() if ln.strip() and not ln.startswith("#")]
    return [int(v) for ln in rows for v in ln.split(",")]


LTDESTHETA_DEG = _listing_destheta()


def thesis_steps(u):
    hi, lo = u >> 8, u & 0xFF
    if hi == 0:
        return LTDESTHETA_DEG[lo] // 5
    return 4 if hi < 12 else 8


def hyperbola_steps(u, c=0.05, cap=8):
    if u == 0:
        return 0
    y = u * 0.05 / 256
    return max(1, min(cap, int(math.floor(math.degrees(math.atan(y * y / c)) / 5 + 0.5))))


class Scan:
    def __init__(self, d, l, c, r):
        self.d, self.l, self.c, self.r = d, l, c, r

    def from_left(self):
        return self.d and self.l and not self.c and not self.r

    def from_right(self):
        return self.d and self.r and not self.c and not self.l


def obstav(cfg, scan):
    """Generator: yields 'L', 'R', 'A', 'D' or 'F reason'; is sent the scan after each move."""
    enough, aisle, allowable, max_turn, margin, pass_check, apriori, hold, hyper = cfg
    st = {"t": 0, "dev": 0, "scan": scan, "n": 0}
    table = hyperbola_steps if hyper else thesis_steps

    def move(cmd):
        s = yield cmd
        if cmd == "L":
            st["t"] += 1
        elif cmd == "R":
            st["t"] -= 1
        else:
            t = st["t"]
            st["dev"] += SIN[abs(t)] if t >= 0 else -SIN[abs(t)]
            st["n"] += 1
            if not -32768 <= st["dev"] <= 32767:
                st["dev"] = max(-32768, min(32767, st["dev"]))
                st["range"] = True
        st["scan"] = s

    def turn(lor, toward):
        right = (lor == 1) == toward
        return move("R" if right else "L")

    while True:  # REPEAT
        s = st["scan"]
        lor = 1 if s.from_left() else -1 if s.from_right() else apriori
        # TURNAGV
        if st["scan"].d:
            while True:
                if abs(st["t"]) >= max_turn:
                    yield "F turn_limit"
                    return
                yield from turn(lor, True)
                if st.get("range"):
                    yield "F range"
                    return
                s = st["scan"]
                if (lor == -1 and s.from_left()) or (lor == 1 and s.from_right()):
                    yield "F turn_blocked"
                    return
                if not s.d:
                    break
        for _ in range(margin):
            if abs(st["t"]) >= max_turn:
                break
            yield from turn(lor, True)
        # ADVANCEAGV
        st["n"] = 0
        passed = False
        while not st["scan"].d and not passed:
            yield from move("A")
            if st.get("range"):
                yield "F range"
                return
            passed = st["n"] >= enough
            if abs(st["dev"]) > aisle:
                yield "F aisle_limit"
                return
        s = st["scan"]
        if s.d and not passed and st["n"] >= pass_check and \
                ((lor == -1 and s.from_left()) or (lor == 1 and s.from_right())):
            yield "F advance_blocked"
            return
        if s.d:
            continue  # start again at TURNAGV
        # RECOVER
        while not st["scan"].d:
            dev, t = st["dev"], st["t"]
            if abs(dev) < allowable and t == 0:
                yield "D"
                return
            des = table(min(abs(dev), 32767)) * 5
            if dev >= 0:
                des = -des
            err = lor * (des - 5 * t)
            if err >= 5:
                yield from turn(lor, False)
            elif err == 0 and hold:
                pass
            else:
                yield from turn(lor, True)
            if err != 0 or not hold:
                if st["scan"].d:
                    break
            yield from move("A")
            if st.get("range"):
                yield "F range"
                return
        # an obstacle: REPEAT


def random_cfg(rng):
    return (rng.randint(1, 40), rng.choice([200, 600, 1500, 4095, 8000]), rng.randint(5, 200),
            rng.randint(2, 18), rng.randint(0, 3), rng.randint(0, 6), rng.choice([-1, 1]),
            rng.randint(0, 1), rng.randint(0, 1))


PATTERNS = [(1, 1, 0, 0), (1, 0, 0, 1), (1, 0, 1, 0), (1, 1, 1, 0), (1, 1, 0, 1), (1, 0, 1, 1),
            (1, 1, 1, 1)]


def random_scans(rng, n):
    out, det = [], True
    cur = PATTERNS[rng.randrange(len(PATTERNS))]
    for _ in range(n):
        if rng.random() < (0.25 if det else 0.04):
            det = not det
            cur = PATTERNS[rng.randrange(len(PATTERNS))]
        elif det and rng.random() < 0.2:
            cur = PATTERNS[rng.randrange(len(PATTERNS))]
        out.append(Scan(*cur) if det else Scan(0, 0, 0, 0))
    return out


def model_run(cfg, scans):
    cmds = []
    gen = obstav(cfg, scans[0])
    cmd = next(gen)
    i = 1
    while True:
        cmds.append(cmd)
        if cmd == "D" or cmd.startswith("F") or i >= len(scans):
            return cmds
        try:
            cmd = gen.send(scans[i])
        except StopIteration:
            return cmds
        i += 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", required=True)
    ap.add_argument("--runs", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=1992)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    runs, lines = [], []
    for _ in range(a.runs):
        cfg = random_cfg(rng)
        scans = random_scans(rng, rng.randint(1, 600))
        want = model_run(cfg, scans)
        runs.append((cfg, want))
        lines.append("C " + " ".join(str(v) for v in cfg))
        for s in scans[:len(want)]:
            lines.append("S %d%d%d%d" % (s.d, s.l, s.c, s.r))
    res = subprocess.run([a.exe], input="\n".join(lines) + "\n", capture_output=True,
                         text=True, check=True)
    got = res.stdout.splitlines()
    pos, bad, ends = 0, 0, {}
    for k, (cfg, want) in enumerate(runs):
        if got[pos] != "C 0":
            print("run %d: firmware rejected configuration %s" % (k, cfg))
            return 1
        pos += 1
        have = got[pos:pos + len(want)]
        pos += len(want)
        if have != want:
            bad += 1
            if bad <= 3:
                i = next(j for j in range(len(want)) if j >= len(have) or have[j] != want[j])
                print("run %d cfg %s: step %d firmware %s, model %s" %
                      (k, cfg, i, have[i] if i < len(have) else "-", want[i]))
        end = want[-1] if want[-1] in ("D",) or want[-1].startswith("F") else "open"
        ends[end] = ends.get(end, 0) + 1
    total = sum(len(w) for _, w in runs)
    print("avoid_model: %d runs, %d steps compared, %d differ; endings %s" %
          (len(runs), total, bad, dict(sorted(ends.items()))))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
