#!/usr/bin/env python3
"""oa-plot on damaged logs (issue 17): it says "the log has gaps at ..." with the times of the
holes and leaves them empty in the plots, rather than plotting across them as data.

  test_oa_plot_gaps.py --oa-sil EXE --oa-plot TOOL --scenario quick_box.json --out DIR

A 3 s run is logged; this script damages copies of the log with its own reader and writer of
the event-log format (28-byte big-endian header): records of 1.0-1.2 s dropped (their event
numbers gone too, as a cut-out piece of file), SIM_TRUTH of 2.0-2.2 s dropped and the rest
renumbered (a UDP capture that lost them), 3000 bytes overwritten with zeros from the record
nearest 1.5 s, and the file cut at 70 % (no end-of-run record). For each, `oa-plot --check`
exits 1 naming a gap whose times bracket the damage (within 50 ms) or the missing end, the
plotting run exits 0 with the same line on stderr and its PNGs, and `oa-sil replay` calls the
log damaged too (exit 2: the same rules, sil/telemetry/replay.cpp). The intact log: --check
exit 0, no gap line. Last, oa-plot's break_at() puts a NaN in a series where a gap lies
between two samples and nowhere else.
"""
import argparse
import importlib.machinery
import importlib.util
import os
import re
import struct
import sys

import harness_util

HEAD = struct.Struct(">IqqII")


def run(*args):
    return harness_util.run(*args, timeout=600, tail=1500)


def records(path):
    data = open(path, "rb").read()
    out, at = [], 0
    while at + HEAD.size <= len(data):
        sync, num, ts, clen, dlen = HEAD.unpack_from(data, at)
        end = at + HEAD.size + clen + dlen
        chan = data[at + HEAD.size:at + HEAD.size + clen].decode()
        out.append({"num": num, "ts": ts, "chan": chan, "at": at, "raw": data[at:end]})
        at = end
    return out, data


def write(path, recs, renumber=False):
    with open(path, "wb") as f:
        for i, r in enumerate(recs):
            raw = r["raw"]
            if renumber:
                raw = raw[:4] + struct.pack(">q", i) + raw[12:]
            f.write(raw)


def gaps_of(line):
    return [(float(a), float(b)) for a, b in re.findall(r"(\d+\.\d+)-(\d+\.\d+) s", line)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--oa-plot", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    o = lambda n: os.path.join(a.out, n)
    bad = []
    if run(a.oa_sil, "run", a.scenario, "--log", o("run.lcmlog"), "--out", o("run")).returncode:
        print("FAIL: the logged run failed")
        return 1
    recs, data = records(o("run.lcmlog"))
    print(len(recs), "records")

    write(o("dropped.lcmlog"), [r for r in recs if not 1.0e6 <= r["ts"] < 1.2e6])
    write(o("udp.lcmlog"), [r for r in recs if not (r["chan"] == "SIM_TRUTH"
                                                    and 2.0e6 <= r["ts"] < 2.2e6)], True)
    mid = min(recs, key=lambda r: abs(r["ts"] - 1.5e6))
    spoilt = bytearray(data)
    spoilt[mid["at"]:mid["at"] + 3000] = bytes(3000)
    open(o("overwritten.lcmlog"), "wb").write(spoilt)
    open(o("cut.lcmlog"), "wb").write(data[:int(len(data) * 0.7)])
    cut_t = max(r["ts"] for r in recs if r["at"] + len(r["raw"]) <= int(len(data) * 0.7)) / 1e6

    cases = {"dropped": (1.0, 1.2), "udp": (2.0, 2.2), "overwritten": (1.5, 1.5), "cut": None}
    for name, span in cases.items():
        log = o(name + ".lcmlog")
        c = run(sys.executable, a.oa_plot, log, "--check")
        line = c.stdout.strip()
        if c.returncode != 1:
            bad.append(f"{name}: --check exit {c.returncode}, expected 1")
        if span is not None:
            found = gaps_of(line)
            ok = "the log has gaps at" in line and any(
                g0 <= span[0] + 1e-6 and g1 >= span[1] - 1e-6 and g0 >= span[0] - 0.05
                and g1 <= span[1] + 0.05 for g0, g1 in found)
            if not ok:
                bad.append(f"{name}: no gap bracketing {span} s in {line!r}")
        elif "no end-of-run record" not in line or f"{cut_t:.3f} s" not in line:
            bad.append(f"{name}: expected 'no end-of-run record ... {cut_t:.3f} s' in {line!r}")
        if name == "udp" and "SIM_TRUTH messages, the log holds" not in line:
            bad.append(f"udp: the lost SIM_TRUTH count is not named: {line!r}")
        pl = run(sys.executable, a.oa_plot, log, "--out", o("plots_" + name))
        if pl.returncode != 0 or line not in pl.stderr or not os.path.exists(
                o("plots_" + name + "/deviation_heading.png")):
            bad.append(f"{name}: plotting exit {pl.returncode}, or no gap line, or no plots")
        if run(a.oa_sil, "replay", log).returncode != 2:
            bad.append(f"{name}: oa-sil replay does not call it damaged (exit 2)")
    c = run(sys.executable, a.oa_plot, o("run.lcmlog"), "--check")
    if c.returncode != 0 or "complete" not in c.stdout:
        bad.append(f"the intact log: --check exit {c.returncode}: {c.stdout!r}")
    pl = run(sys.executable, a.oa_plot, o("run.lcmlog"), "--out", o("plots_intact"))
    if pl.returncode != 0 or "gaps" in pl.stderr:
        bad.append("the intact log's plots report gaps")

    loader = importlib.machinery.SourceFileLoader("oa_plot", a.oa_plot)
    spec = importlib.util.spec_from_loader("oa_plot", loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    t, y = mod.break_at([(0.2, 0.4, "x")], [0.0, 0.1, 0.2, 0.4, 0.5], [1, 2, 3, 4, 5])
    nans = [i for i, v in enumerate(y) if v != v]
    if nans != [3] or [v for v in y if v == v] != [1, 2, 3, 4, 5]:
        bad.append(f"break_at: {y}")
    for b in bad:
        print("FAIL:", b)
    print("PASS" if not bad else "")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
