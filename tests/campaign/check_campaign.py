#!/usr/bin/python3
"""Tests of tools/oa-campaign (label campaign). Each is short: small counts, geometric camera.

  check_campaign.py MODE --tool tools/oa-campaign --oa-sil EXE --out DIR

MODE:
  repeat   a 20-run campaign on the local cluster, twice with the same spec into two folders:
           results.csv identical apart from the wall-time column; every generated file valid
           against sil/scenario/schema.json (python3-jsonschema, an independent validator)
  cluster  10 runs through a real cluster (dask-scheduler and two dask-worker processes
           started here on 127.0.0.1, a free port, always stopped) and the same 10 on the local
           default: identical tables
  resume   a campaign interrupted with SIGINT after some runs, started again: the finished
           runs are not run again (their folders untouched), the rest is, nothing half-written
  badspec  specs with a bad key, family, count, seed, camera, timeout: exit 2, one line
           naming the key, no campaign folder content
  report   index.html of the repeat campaign in headless Chromium: the per-family table and
           every image render (DOM dump after load), screenshot kept in DIR as an artefact
"""
import argparse
import csv
import io
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "harness"))
import chromium_page  # noqa: E402

WALL = ("wall_time_s",)
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def campaign(a, spec, out, extra=(), check=True, timeout=900):
    sp = out + ".spec.json"
    os.makedirs(os.path.dirname(sp), exist_ok=True)
    with open(sp, "w", encoding="utf-8") as f:
        json.dump(spec, f)
    cmd = [a.tool, sp, "--out", out, "--oa-sil", a.oa_sil] + list(extra)
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if check and p.returncode != 0:
        fail(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[-2000:]}")
    return p


def table(out):
    with open(os.path.join(out, "results.csv"), encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for w in WALL:
            r.pop(w)
    return rows


def validate_files(out):
    import jsonschema
    with open(os.path.join(ROOT, "sil", "scenario", "schema.json"), encoding="utf-8") as f:
        schema = json.load(f)
    n = 0
    for dirpath, _, files in os.walk(os.path.join(out, "scenarios")):
        for fn in files:
            with open(os.path.join(dirpath, fn), encoding="utf-8") as f:
                jsonschema.validate(json.load(f), schema)
            n += 1
    return n


SPEC20 = {"name": "repeat", "seed": 5, "camera": "geometric", "noise": "realistic",
          "timeout_s": 600,
          "families": {"single_clear": 3, "wall_one_side": 2, "staggered": 2, "narrow_gap": 3,
                       "blocked": 3, "moving_into": 2, "moving_away": 2, "thin": 3}}


def mode_repeat(a):
    for d in ("r1", "r2"):
        shutil.rmtree(os.path.join(a.out, d), ignore_errors=True)
    p1 = campaign(a, SPEC20, os.path.join(a.out, "r1"))
    print(p1.stdout.strip())
    p2 = campaign(a, SPEC20, os.path.join(a.out, "r2"))
    t1, t2 = table(os.path.join(a.out, "r1")), table(os.path.join(a.out, "r2"))
    if len(t1) != 20:
        fail(f"expected 20 rows, got {len(t1)}")
    if t1 != t2:
        diff = [(x["id"], k, x[k], y[k]) for x, y in zip(t1, t2) for k in x if x[k] != y[k]]
        fail(f"the two campaigns differ: {diff[:5]}")
    if len({r["final_deviation_m"] for r in t1 if r["outcome"] == "rejoined"}) < 2:
        fail("all rejoined runs have the same final deviation: the seed does not matter")
    with open(os.path.join(a.out, "r1", "summary.json"), encoding="utf-8") as f:
        s = json.load(f)
    if s["runs"] != 20 or sorted(s["families"]) != sorted(SPEC20["families"]):
        fail(f"summary.json: {s['runs']} runs, families {sorted(s['families'])}")
    n = validate_files(os.path.join(a.out, "r1"))
    print(f"PASS: 20 runs twice, identical tables; {n} generated files valid")


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def dask_cmd(name):
    """dask-scheduler / dask-worker (Debian 12's python3-distributed), else `dask NAME`."""
    exe = shutil.which(f"dask-{name}") or (f"/usr/bin/dask-{name}"
                                           if os.path.exists(f"/usr/bin/dask-{name}") else None)
    if exe:
        return [exe]
    if shutil.which("dask"):
        return [shutil.which("dask"), name]
    fail(f"neither dask-{name} nor dask found")
    return None


def stop(procs):
    for p in procs:
        if p.poll() is None:
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
    for p in procs:
        try:
            p.wait(timeout=15)
        except subprocess.TimeoutExpired:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            p.wait(timeout=5)


def mode_cluster(a):
    spec = {"name": "cluster", "seed": 9, "timeout_s": 600,
            "families": {"single_clear": 2, "narrow_gap": 2, "blocked": 2, "thin": 2,
                         "moving_away": 2}}
    for d in ("local", "cluster"):
        shutil.rmtree(os.path.join(a.out, d), ignore_errors=True)
    campaign(a, spec, os.path.join(a.out, "local"))
    port = free_port()
    addr = f"tcp://127.0.0.1:{port}"
    procs = []
    logs = tempfile.mkdtemp(prefix="oa-campaign-test-")
    try:
        def start(cmd, name):
            log = open(os.path.join(logs, name), "w", encoding="utf-8")
            procs.append(subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT,
                                          start_new_session=True, cwd=logs))
        start(dask_cmd("scheduler") + ["--host", "127.0.0.1", "--port", str(port),
                                       "--no-dashboard"], "scheduler.log")
        for k in range(2):
            start(dask_cmd("worker") + [addr, "--nworkers", "1", "--nthreads", "1",
                                        "--no-dashboard", "--host", "127.0.0.1",
                                        "--name", f"w{k}", "--local-directory", logs],
                  f"worker{k}.log")
        # wait (bounded) for both workers to register
        from dask.distributed import Client
        deadline = time.monotonic() + 120
        with Client(addr, timeout=60) as c:
            while len(c.scheduler_info()["workers"]) < 2:
                if time.monotonic() > deadline:
                    fail("the two workers did not register within 120 s")
                time.sleep(0.5)
        p = campaign(a, spec, os.path.join(a.out, "cluster"), ["--scheduler", addr])
        print(p.stdout.strip())
        workers = set()
        for rid in os.listdir(os.path.join(a.out, "cluster", "runs")):
            with open(os.path.join(a.out, "cluster", "runs", rid, "record.json"),
                      encoding="utf-8") as f:
                workers.add(json.load(f)["worker"])
    finally:
        stop(procs)
        shutil.rmtree(logs, ignore_errors=True)
    tl, tc = table(os.path.join(a.out, "local")), table(os.path.join(a.out, "cluster"))
    if len(tl) != 10 or tl != tc:
        fail(f"cluster table differs from the local one ({len(tl)} vs {len(tc)} rows)")
    print(f"PASS: 10 runs on a two-worker cluster at {addr} = the local table")


def mode_resume(a):
    out = os.path.join(a.out, "resume")
    shutil.rmtree(out, ignore_errors=True)
    spec = {"name": "resume", "seed": 2, "timeout_s": 600,
            "families": {"narrow_gap": 4, "blocked": 4}}
    sp = out + ".spec.json"
    with open(sp, "w", encoding="utf-8") as f:
        json.dump(spec, f)
    cmd = [a.tool, sp, "--out", out, "--oa-sil", a.oa_sil, "--workers", "1"]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    runs = os.path.join(out, "runs")
    deadline = time.monotonic() + 300
    finished = []
    while time.monotonic() < deadline and p.poll() is None:
        if os.path.isdir(runs):
            finished = [d for d in os.listdir(runs) if not d.startswith(".")]
            if len(finished) >= 2:
                break
        time.sleep(0.2)
    if p.poll() is not None:
        fail(f"the campaign ended before it could be interrupted: {p.communicate()}")
    p.send_signal(signal.SIGINT)
    try:
        _, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        fail("the campaign did not stop within 60 s of SIGINT")
    if p.returncode != 130:
        fail(f"interrupted campaign exited {p.returncode}, not 130: {err.strip()[-500:]}")
    before = {}
    for d in os.listdir(runs):
        if not d.startswith("."):
            st = os.stat(os.path.join(runs, d, "record.json"))
            before[d] = (st.st_ino, st.st_mtime_ns)
    if not 2 <= len(before) < 8:
        fail(f"{len(before)} runs finished before the interrupt (wanted 2..7)")
    p2 = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if p2.returncode != 0:
        fail(f"resumed campaign exited {p2.returncode}: {p2.stderr.strip()[-1000:]}")
    expect = f"8 runs: {len(before)} already done, {8 - len(before)} to run"
    if expect not in p2.stdout:
        fail(f"resumed campaign did not say '{expect}': {p2.stdout.strip()}")
    for d, sig in before.items():
        st = os.stat(os.path.join(runs, d, "record.json"))
        if (st.st_ino, st.st_mtime_ns) != sig:
            fail(f"{d} was run again")
    left = [d for d in os.listdir(runs) if d.startswith(".")]
    if left or len(os.listdir(runs)) != 8 or len(table(out)) != 8:
        fail(f"after the resume: {sorted(os.listdir(runs))}")
    print(f"PASS: interrupted after {len(before)} runs; the resume ran the other "
          f"{8 - len(before)} only")


def mode_badspec(a):
    good = {"families": {"thin": 2}}
    cases = [
        ({**good, "colour": "red"}, r"unknown key 'colour'"),
        ({"families": {"flying_saucer": 2}}, r"families\.flying_saucer: unknown family"),
        ({"families": {"thin": 0}}, r"families\.thin: count must be an integer in 1\.\.100000"),
        ({"families": {"thin": "many"}}, r"families\.thin: count must be an integer"),
        ({**good, "seed": -1}, r"seed: must be an integer"),
        ({**good, "camera": "fisheye"}, r"camera: must be geometric or rendered"),
        ({**good, "noise": "loud"}, r"noise: must be none or realistic"),
        ({**good, "timeout_s": 0}, r"timeout_s: must be a number in"),
        ({"seed": 1}, r"missing required key 'families'"),
    ]
    import re
    for k, (spec, rx) in enumerate(cases):
        out = os.path.join(a.out, "bad", str(k))
        shutil.rmtree(out, ignore_errors=True)
        p = campaign(a, spec, out, check=False, timeout=120)
        lines = p.stderr.strip().splitlines()
        if p.returncode != 2 or len(lines) != 1 or not re.search(rx, lines[0]):
            fail(f"spec {spec}: exit {p.returncode}, stderr {p.stderr!r}; wanted exit 2 and "
                 f"one line matching {rx}")
        if os.path.exists(out):
            fail(f"spec {spec}: {out} was created")
    print(f"PASS: {len(cases)} bad specs rejected with exit 2 naming the key")


def mode_report(a):
    out = os.path.join(a.out, "r1")
    index = os.path.join(out, "index.html")
    if not os.path.isfile(index):
        fail(f"{index} missing (the repeat test makes it)")
    exe = chromium_page.executable()
    if not exe:
        fail("chromium not found (tools/setup.sh installs it)")
    html, dom = chromium_page.dump_dom(exe, index)
    if dom.returncode != 0 or "</html>" not in html:
        fail(f"chromium --dump-dom exited {dom.returncode}: {dom.stderr[-1000:]}")
    rows = html.count("<tr class=\"family\">")
    if rows != len(SPEC20["families"]) + 1:
        fail(f"the family table has {rows} rows, wanted {len(SPEC20['families']) + 1}")
    for fam in SPEC20["families"]:
        if f"<td>{fam}</td>" not in html:
            fail(f"family {fam} not in the rendered table")
    import re
    m = re.search(r"images rendered: (\d+) of (\d+)", html)
    if not m:
        fail("the page's image check did not run (no 'images rendered' line in the DOM)")
    n, total = int(m.group(1)), int(m.group(2))
    if total < 2 or n != total:
        fail(f"images rendered: {n} of {total}")
    shot = os.path.join(a.out, "index_screenshot.png")
    img = chromium_page.screenshot(exe, index, shot, 1280, 2000)
    if img is None:
        fail(f"chromium wrote no screenshot {shot}")
    if img.shape[0] < 1000 or float(img.std()) < 0.02:
        fail(f"screenshot {shot} looks blank ({img.shape}, std {img.std():.3f})")
    print(f"PASS: table of {rows} rows and {n} of {total} images rendered; screenshot {shot}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=["repeat", "cluster", "resume", "badspec", "report"])
    ap.add_argument("--tool", required=True)
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    globals()["mode_" + a.mode](a)
    return 0


if __name__ == "__main__":
    sys.exit(main())
