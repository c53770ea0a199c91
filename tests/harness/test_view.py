#!/usr/bin/env python3
"""`oa-sil run --view` under Xvfb (issue 17): the live window shows the top view, the camera
frame and the letterbox signals, and watching changes nothing.

  test_view.py --oa-sil EXE --scenario quick_box.json --out DIR

Runs itself again inside `xvfb-run` (a 1400 x 1100 virtual screen); there it starts `oa-sil
run --view --realtime 1 --view-hold 6`, waits for the window (xdotool), and takes two
screenshots of the root window with ImageMagick's `import`: one while the run goes on and one
after its end. The pixels are checked against what the picture must hold, by colour (values
of sil/report/trajectory.cpp and sil/render/plot.cpp): the window is the composed size
(1162 x 952); its top view is mostly the aisle's near-white; the scenario's obstacles show in
their material colours (cardboard, steel) and the wall in dark grey; the trail in a phase
colour; the camera panel (bottom left) has the red letterbox lines at rows 2 x 246 - 1 and
2 x 254 and bright code bars above them; the letterbox plot (bottom right) is white with
black curves; the two screenshots differ (the view is live). Then summary.json of the viewed
run equals an unviewed run's but for the wall-clock fields, and bad input is exit 2 with one
line: --view with no display, an unknown video extension, a GIF step of 0.
Exit 77 (skipped) without xvfb-run, import, xdotool or the oa-sil-view executable.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

import harness_util

W, H = 1162, 952


def run(args, **kw):
    return harness_util.run(*args, timeout=300, tail=1500, **kw)


def summary(path):
    with open(path) as f:
        d = json.load(f)
    return {k: v for k, v in d.items() if not k.startswith("wall_") and k != "realtime_factor"}


def near(img, rgb, tol=12):
    import numpy as np
    return (np.abs(img.astype(int) - np.array(rgb)).max(axis=2) <= tol)


def painted(path, geom):
    """Whether the window region shows the view's near-white aisle (not yet painted: black)."""
    import numpy as np
    from PIL import Image
    x, y, w, h = geom
    img = np.asarray(Image.open(path).convert("RGB"))[y:y + h, x:x + w]
    return near(img[:440], (252, 252, 252), 2).mean() >= 0.25


def check_shot(path, geom, live, bad):
    import numpy as np
    from PIL import Image
    x, y, w, h = geom
    img = np.asarray(Image.open(path).convert("RGB"))[y:y + h, x:x + w]
    tag = "live" if live else "final"
    if (w, h) != (W, H):
        bad.append(f"{tag}: window is {w} x {h}, not {W} x {H}")
        return img
    top, cam, plot = img[:440], img[440:, :512], img[440:, 512:]
    checks = [
        ("aisle near-white in the top view", near(top, (252, 252, 252), 2).mean(), 0.25, None),
        ("cardboard box (RGB 205,160,100)", near(top, (205, 160, 100)).sum(), 100, None),
        ("steel cylinder (RGB 145,155,165)", near(top, (145, 155, 165)).sum(), 100, None),
        ("wall (RGB 70,70,70)", near(top, (70, 70, 70), 4).sum(), 500, None),
        ("trail in a phase colour", sum(near(top, c, 20).sum() for c in
                                        ((30, 120, 200), (255, 150, 0), (220, 50, 50),
                                         (60, 160, 60))), 100, None),
        ("red letterbox lines in the camera panel",
         near(cam[2 * 246 - 1:2 * 246 + 1], (220, 40, 40), 40).sum(), 400, None),
        ("white letterbox plot", near(plot, (255, 255, 255), 3).mean(), 0.6, None),
        ("black curves in the letterbox plot", near(plot, (0, 0, 0), 60).sum(), 500, None),
    ]
    if not live:
        checks.append(("bright code bars above the letterbox (the box ahead at the end)",
                       (cam[:2 * 246 - 1].min(axis=2) > 150).sum(), 200, None))
    for name, value, least, _ in checks:
        print(f"{tag}: {name}: {value:.3f} (at least {least})")
        if value < least:
            bad.append(f"{tag}: {name}: {value:.3f} < {least}")
    return img


def inner(a):
    """Inside xvfb-run: the viewed run and its screenshots."""
    bad = []
    os.makedirs(a.out, exist_ok=True)
    o = lambda n: os.path.join(a.out, n)
    name = json.load(open(a.scenario))["name"]
    p = subprocess.Popen([a.oa_sil, "run", a.scenario, "--out", o("viewed"), "--view",
                          "--realtime", "1", "--view-hold", "6"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wid = None
    t0 = time.time()
    while time.time() - t0 < 60 and wid is None:
        s = subprocess.run(["xdotool", "search", "--name", f"oa-sil: {name}"],
                           capture_output=True, text=True)
        wid = s.stdout.split()[0] if s.returncode == 0 and s.stdout.split() else None
        time.sleep(0.1)
    if wid is None:
        p.kill()
        print("FAIL: no window appeared in 60 s", p.communicate())
        return 1
    time.sleep(1.5)
    g = subprocess.run(["xdotool", "getwindowgeometry", "--shell", wid],
                       capture_output=True, text=True).stdout
    geo = dict(line.split("=", 1) for line in g.split())
    geom = (int(geo["X"]), int(geo["Y"]), int(geo["WIDTH"]), int(geo["HEIGHT"]))
    print("window", wid, geom)
    # the live screenshot once the window has painted its first picture (on a loaded
    # machine the first paint can come seconds after the window is mapped: a shot taken at a
    # fixed time was all black), while the run is still going
    t1 = time.time()
    while True:
        subprocess.run(["import", "-window", "root", o("view_live.png")], check=True)
        if painted(o("view_live.png"), geom) or time.time() - t1 > 30 or p.poll() is not None:
            break
        time.sleep(0.3)
    print(f"live screenshot {time.time() - t1:.1f} s after the first try")
    # the run is 3 s of simulated time at real time; then the window holds for 6 s
    time.sleep(4.0)
    subprocess.run(["import", "-window", "root", o("view_final.png")], check=True)
    out, err = p.communicate(timeout=120)
    print(out, err[-2000:], "exit", p.returncode)
    if p.returncode != 0:
        bad.append(f"the viewed run exited {p.returncode}")
    a1 = check_shot(o("view_live.png"), geom, True, bad)
    a2 = check_shot(o("view_final.png"), geom, False, bad)
    import numpy as np
    if a1.shape == a2.shape and (a1 != a2).any(axis=2).mean() < 0.001:
        bad.append("the live and the final screenshot are the same: the view is not live")
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--inner", action="store_true")
    a = ap.parse_args()
    if a.inner:
        return inner(a)
    viewer = os.path.join(os.path.dirname(os.path.abspath(a.oa_sil)), "oa-sil-view")
    missing = [t for t in ("xvfb-run", "import", "xdotool") if shutil.which(t) is None]
    if missing or not os.access(viewer, os.X_OK):
        print("SKIP: missing", missing or [viewer])
        return 77
    os.makedirs(a.out, exist_ok=True)
    o = lambda n: os.path.join(a.out, n)
    bad = []
    p = run(["xvfb-run", "-a", "-s", "-screen 0 1400x1100x24", sys.executable,
             os.path.abspath(__file__), "--inner", "--oa-sil", a.oa_sil, "--scenario",
             a.scenario, "--out", a.out])
    if p.returncode != 0:
        bad.append("the run under Xvfb failed its checks (above)")
    # watching changes nothing
    if run([a.oa_sil, "run", a.scenario, "--out", o("plain")]).returncode != 0:
        bad.append("the plain run failed")
    elif p.returncode == 0 and summary(o("viewed/summary.json")) != summary(o("plain/summary.json")):
        bad.append("summary.json differs with --view")
    # bad input: exit 2, one line, before the run
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    for args, word in ((["--view"], "display"), (["--video", o("v.xyz")], "--video"),
                       (["--gif", o("g.gif"), "--gif-step", "0"], "--gif-step")):
        q = run([a.oa_sil, "run", a.scenario, "--out", o("bad")] + args, env=env)
        lines = q.stderr.strip().splitlines()
        if q.returncode != 2 or len(lines) != 1 or word not in lines[0]:
            bad.append(f"{args}: expected exit 2 and one line naming {word}, got "
                       f"{q.returncode}: {q.stderr.strip()!r}")
    for b in bad:
        print("FAIL:", b)
    print("PASS" if not bad else "")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
