#!/usr/bin/env python3
"""`oa-sil run --video` and `--gif` (issue 17): what was written, read back by readers that
share no code with the writers.

  test_video_gif.py --oa-sil EXE --scenario quick_box.json --out DIR

One run writes FILE.mp4 and FILE.gif, another FILE.avi. Expected from the run's own summary:
a video frame every 0.1 s of simulated time plus the last one with the outcome, so
floor(sim_time_s / 0.1) + 1 frames of 1162 x 952; a GIF frame every --gif-step (0.5 s) plus
the last, at half size (581 x 476). The MP4 is read with a box parser written here (tkhd
width and height, stsz sample count, the avc1 sample entry), the AVI by walking its RIFF
chunks (avih size and frame count, one 00dc JPEG chunk per frame; the first and last frames
decoded with Pillow: the aisle's near-white fills much of the top view, and they differ), the
GIF with Pillow (frame count, size, 100 ms per frame, looping; frames differ). The runs'
summaries equal a plain run's but for the wall-clock fields.
Exit 77 (skipped) without the oa-sil-view executable.
"""
import argparse
import io
import json
import math
import os
import struct
import sys

import harness_util

W, H = 1162, 952


def run(args):
    return harness_util.run(*args, timeout=600, tail=1500)


def summary(path):
    with open(path) as f:
        d = json.load(f)
    return {k: v for k, v in d.items() if not k.startswith("wall_") and k != "realtime_factor"}


def mp4_boxes(data, start, end):
    at = start
    while at + 8 <= end:
        size, kind = struct.unpack(">I4s", data[at:at + 8])
        head = 8
        if size == 1:
            size = struct.unpack(">Q", data[at + 8:at + 16])[0]
            head = 16
        elif size == 0:
            size = end - at
        if size < head or at + size > end:
            raise ValueError(f"bad box at {at}")
        yield kind.decode("latin-1"), at + head, at + size
        at += size


def mp4_info(path):
    data = open(path, "rb").read()
    info = {"samples": None, "size": None, "codec": None}

    def walk(start, end):
        for kind, b, e in mp4_boxes(data, start, end):
            if kind in ("moov", "trak", "mdia", "minf", "stbl"):
                walk(b, e)
            elif kind == "tkhd":
                w, h = struct.unpack(">II", data[e - 8:e])
                if w:
                    info["size"] = (w >> 16, h >> 16)
            elif kind == "stsz":
                info["samples"] = struct.unpack(">I", data[b + 8:b + 12])[0]
            elif kind == "stsd":
                info["codec"] = data[b + 12:b + 16].decode("latin-1")
    walk(0, len(data))
    return info


def avi_info(path):
    data = open(path, "rb").read()
    if data[:4] != b"RIFF" or data[8:12] != b"AVI ":
        raise ValueError("not a RIFF AVI")
    info = {"frames": [], "size": None, "total": None}

    def walk(start, end):
        at = start
        while at + 8 <= end:
            cid, size = struct.unpack("<4sI", data[at:at + 8])
            body = at + 8
            if cid == b"LIST":
                walk(body + 4, body + size)
            elif cid == b"avih":
                f = struct.unpack("<10I", data[body:body + 40])
                info["total"], info["size"] = f[4], (f[8], f[9])
            elif cid[2:] == b"dc":
                info["frames"].append(data[body:body + size])
            at = body + size + (size & 1)
    walk(12, len(data))
    return info


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if not os.access(os.path.join(os.path.dirname(os.path.abspath(a.oa_sil)), "oa-sil-view"),
                     os.X_OK):
        print("SKIP: no oa-sil-view beside", a.oa_sil)
        return 77
    from PIL import Image
    import numpy as np
    os.makedirs(a.out, exist_ok=True)
    o = lambda n: os.path.join(a.out, n)
    for f in ("run.mp4", "run.gif", "run.avi"):
        if os.path.exists(o(f)):
            os.remove(o(f))
    bad = []
    if run([a.oa_sil, "run", a.scenario, "--out", o("plain")]).returncode:
        print("FAIL: the plain run failed")
        return 1
    plain = summary(o("plain/summary.json"))
    if run([a.oa_sil, "run", a.scenario, "--out", o("mp4"), "--video", o("run.mp4"),
            "--gif", o("run.gif")]).returncode:
        bad.append("the --video .mp4 --gif run failed")
    if run([a.oa_sil, "run", a.scenario, "--out", o("avi"), "--video", o("run.avi")]).returncode:
        bad.append("the --video .avi run failed")
    for d in ("mp4", "avi"):
        if os.path.exists(o(d + "/summary.json")) and summary(o(d + "/summary.json")) != plain:
            bad.append(f"summary.json of the {d} run differs from the plain run's")
    sim = plain["sim_time_s"]
    want_video = math.floor(sim / 0.1 + 1e-9) + 1
    want_gif = math.floor(sim / 0.5 + 1e-9) + 1
    print(f"sim {sim} s: expect {want_video} video frames, {want_gif} GIF frames")

    if os.path.exists(o("run.mp4")):
        m = mp4_info(o("run.mp4"))
        print("mp4:", m)
        if m["samples"] != want_video or m["size"] != (W, H) or m["codec"] not in ("avc1", "mp4v"):
            bad.append(f"mp4: {m}, expected {want_video} samples of {W} x {H}, avc1 or mp4v")
    else:
        bad.append("no run.mp4")

    if os.path.exists(o("run.avi")):
        v = avi_info(o("run.avi"))
        print("avi:", {k: (len(x) if k == "frames" else x) for k, x in v.items()})
        if len(v["frames"]) != want_video or v["size"] != (W, H):
            bad.append(f"avi: {len(v['frames'])} frames of {v['size']}, expected {want_video} "
                       f"of {(W, H)}")
        if v["frames"]:
            first = np.asarray(Image.open(io.BytesIO(v["frames"][0])).convert("RGB"))
            last = np.asarray(Image.open(io.BytesIO(v["frames"][-1])).convert("RGB"))
            white = (np.abs(first[:440].astype(int) - 252).max(axis=2) <= 6).mean()
            print(f"avi: first frame {first.shape}, aisle near-white {white:.2f}")
            if first.shape != (H, W, 3) or white < 0.25:
                bad.append(f"avi: first frame {first.shape}, aisle fraction {white:.2f}")
            if first.shape == last.shape and np.abs(first.astype(int) - last).mean() < 0.5:
                bad.append("avi: the first and the last frame are the same")
    else:
        bad.append("no run.avi")

    if os.path.exists(o("run.gif")):
        g = Image.open(o("run.gif"))
        n, size = g.n_frames, g.size
        durations, frames = [], []
        for i in range(n):
            g.seek(i)
            durations.append(g.info.get("duration"))
            frames.append(np.asarray(g.convert("RGB")))
        print(f"gif: {n} frames of {size}, durations {set(durations)}, loop {g.info.get('loop')}")
        if n != want_gif or size != (W // 2, H // 2):
            bad.append(f"gif: {n} frames of {size}, expected {want_gif} of {(W // 2, H // 2)}")
        if set(durations) != {100} or g.info.get("loop") != 0:
            bad.append(f"gif: durations {set(durations)}, loop {g.info.get('loop')}")
        if n > 1 and np.abs(frames[0].astype(int) - frames[-1]).mean() < 0.5:
            bad.append("gif: the first and the last frame are the same")
    else:
        bad.append("no run.gif")
    for b in bad:
        print("FAIL:", b)
    print("PASS" if not bad else "")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
