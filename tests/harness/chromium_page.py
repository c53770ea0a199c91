"""Headless Chromium for the report-page tests (sweep index, campaign report, thesis page).

One place for how the tests drive the browser: which executable, which flags (no network, no
GPU, a throw-away profile per call), --dump-dom and --screenshot, and counting the pixels of
a row background on the screenshot. The callers decide what the page must show.
"""
import os
import shutil
import subprocess
import tempfile

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--allow-file-access-from-files", "--hide-scrollbars", "--virtual-time-budget=10000"]


def executable():
    """The chromium executable, or None when it is not installed (tools/setup.sh installs it)."""
    return shutil.which("chromium") or shutil.which("chromium-browser")


def run(exe, args, timeout=120):
    """Chromium with the common flags and a fresh profile; the CompletedProcess (text)."""
    with tempfile.TemporaryDirectory(prefix="oa-chromium-") as profile:
        cmd = [exe, *FLAGS, f"--user-data-dir={profile}", *args]
        print("$", " ".join(cmd))
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def url_of(path):
    """A file:// URL of a page on disk."""
    return "file://" + os.path.abspath(path)


def dump_dom(exe, index):
    """The DOM of the page as the browser built it (--dump-dom), and the process."""
    p = run(exe, ["--dump-dom", url_of(index)])
    return p.stdout, p


def screenshot(exe, index, shot, width, height):
    """A width x height screenshot of the page written to shot (removed first); the pixels as
    an array of (height, width, 3) floats in 0..1, or None when chromium wrote no picture."""
    if os.path.exists(shot):
        os.remove(shot)
    run(exe, [f"--screenshot={shot}", f"--window-size={width},{height}", url_of(index)])
    if not os.path.isfile(shot):
        return None
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image
    img = matplotlib.image.imread(shot)
    print("screenshot", shot, img.shape)
    return img[:, :, :3]


def count_rgb(img, rgb):
    """How many pixels of img (floats 0..1) are exactly the colour rgb (0..255 each)."""
    px = (img * 255).round().astype(int).reshape(-1, 3)
    return int(((px[:, 0] == rgb[0]) & (px[:, 1] == rgb[1]) & (px[:, 2] == rgb[2])).sum())
