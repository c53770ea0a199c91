#!/usr/bin/env python3
"""oa-sil sweep's report and its robustness (issues 17 and 14), on the quick scenarios here:

  test_sweep_report.py --oa-sil EXE --scenarios DIR --out DIR

- expect.known_failure: a known failure alone does not fail the sweep (exit 0), is counted
  apart on the totals line, in results.csv and results.json; a real failure still exits 1;
- the totals line (met / not met / known failures / errors); results.csv parses with one row
  per run; index.html lists the failed first, links each run's files and shows every
  trajectory picture;
- --seeds A-B runs each file once per seed (summary seed = the seed); --set, repeatable,
  changes a key (duration_s shows in sim_time_s) and a bad key is exit 2 naming it;
- run names '.', '..', 'results', 'index.html' are exit 2 and write nothing outside --out;
- Ctrl-C (SIGINT) on a sweep into the folder of an earlier sweep: exit 130, the run folder of
  the long run exists while it runs, the table so far is written and marked interrupted, the
  runs not made again leave no old result behind, and no temporary file is left.
"""
import argparse
import csv
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time

from harness_util import bad, check, run


def sweep(exe, args, timeout=300):
    return run(exe, "sweep", *args, timeout=timeout)


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f) if path.endswith(".json") else f.read()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--scenarios", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    exe, sc = a.oa_sil, a.scenarios
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    met, known, notmet, long_ = (os.path.join(sc, n + ".json") for n in
                                 ("quick_met", "quick_known", "quick_not_met", "long_empty"))

    # Known failure only: exit 0, counted apart.
    o = os.path.join(a.out, "known")
    p = sweep(exe, [met, known, "--jobs", "2", "--out", o])
    check(p.returncode == 0, f"met + known failure: exit {p.returncode}, expected 0")
    check("sweep: 2 runs: 1 met, 0 not met, 1 known failures, 0 errors" in p.stdout,
          "totals line of met + known failure")
    check("known failure: test: an empty aisle never rejoins" in p.stderr,
          "stderr names the known failure's reason")
    res = load(os.path.join(o, "results.json"))
    check([r["status"] for r in res] == ["met", "known_failure"], "results.json statuses")
    check(res[1]["known_failure"] == "test: an empty aisle never rejoins",
          "results.json known_failure reason")
    with open(os.path.join(o, "results.csv"), newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    check([r["scenario"] for r in rows] == ["quick_met", "quick_known"], "results.csv rows")
    check([r["status"] for r in rows] == ["met", "known_failure"], "results.csv statuses")
    check(all(r["outcome"] == "no_obstacle" for r in rows), "results.csv outcomes")

    # A real failure: exit 1; index.html failed first, links and pictures.
    o = os.path.join(a.out, "mixed")
    p = sweep(exe, [met, known, notmet, "--jobs", "2", "--out", o])
    check(p.returncode == 1, f"with a failure: exit {p.returncode}, expected 1")
    check("sweep: 3 runs: 1 met, 1 not met, 1 known failures, 0 errors" in p.stdout,
          "totals line with a failure")
    html = load(os.path.join(o, "index.html"))
    rows = [l for l in html.splitlines() if l.startswith("<tr class=")]
    order = [l.split("<td>")[1].split("</td>")[0] for l in rows]
    check(order == ["quick_not_met", "quick_known", "quick_met"],
          f"index.html table order {order}, expected failed first")
    for n in ("quick_met", "quick_known", "quick_not_met"):
        check(f'href="{n}/summary.json"' in html, f"index.html links {n}/summary.json")
        check(f'<img src="{n}/trajectory.png"' in html, f"index.html shows {n}'s trajectory")

    # --seeds and --set.
    o = os.path.join(a.out, "seeds")
    p = sweep(exe, [met, "--seeds", "3-5", "--set", "duration_s=1.5", "--set",
                    "host.speed_m_s=0.2", "--jobs", "2", "--out", o])
    check(p.returncode == 0, f"--seeds 3-5: exit {p.returncode}")
    res = load(os.path.join(o, "results.json"))
    check([r["run"] for r in res] == ["quick_met_seed3", "quick_met_seed4", "quick_met_seed5"],
          "--seeds run names")
    check([r["summary"]["seed"] for r in res] == [3, 4, 5], "--seeds: the summaries' seeds")
    check(all(abs(r["summary"]["sim_time_s"] - 1.5) < 1e-6 for r in res),
          "--set duration_s=1.5: sim_time_s")
    p = sweep(exe, [met, "--set", "host.warp=1", "--out", os.path.join(a.out, "badset")])
    check(p.returncode == 2 and "host" in p.stderr and "warp" in p.stderr,
          "--set of an unknown key: exit 2 naming it")
    p = sweep(exe, [met, "--seeds", "5-3", "--out", os.path.join(a.out, "badseeds")])
    check(p.returncode == 2 and "--seeds" in p.stderr, "--seeds 5-3: exit 2")

    # Names that would leave the output folder or overwrite the sweep's own files.
    for name in (".", "..", "results", "index.html"):
        o = os.path.join(a.out, "names", "x")
        os.makedirs(o, exist_ok=True)
        before = sorted(os.listdir(os.path.join(a.out, "names")))
        p = sweep(exe, [met, "--set", "name=" + name, "--out", o])
        check(p.returncode == 2 and f"name '{name}'" in p.stderr,
              f"name {name!r}: exit {p.returncode}, expected 2 naming it")
        check(sorted(os.listdir(os.path.join(a.out, "names"))) == before and not os.listdir(o),
              f"name {name!r}: something was written")

    # Interrupt a sweep into the folder of an earlier, complete one.
    o = os.path.join(a.out, "interrupted")
    p = sweep(exe, [met, notmet, "--jobs", "1", "--out", o])
    check(p.returncode == 1, "the earlier sweep")
    cmd = [exe, "sweep", met, long_, notmet, "--jobs", "1", "--out", o]
    print("$", " ".join(cmd))
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    while not os.path.isdir(os.path.join(o, "long_empty")) and time.monotonic() - t0 < 60:
        time.sleep(0.05)
    check(os.path.isdir(os.path.join(o, "long_empty")), "the long run's folder while it runs")
    check(not os.path.exists(os.path.join(o, "quick_not_met")),
          "the earlier sweep's quick_not_met folder is still there while the new sweep runs")
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    try:
        out, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        check(False, "the interrupted sweep did not end within 60 s")
    print(out + err + f"exit {proc.returncode}")
    check(proc.returncode == 130, f"interrupted sweep: exit {proc.returncode}, expected 130")
    res = load(os.path.join(o, "results.json"))
    check([r["status"] for r in res] == ["met", "interrupted", "not_run"],
          f"interrupted results.json statuses {[r['status'] for r in res]}")
    check(res[1]["summary"] and res[1]["summary"]["outcome"] == "interrupted",
          "the stopped run's summary says interrupted")
    check(load(os.path.join(o, "long_empty", "summary.json"))["outcome"] == "interrupted",
          "long_empty/summary.json says interrupted")
    check(not os.path.exists(os.path.join(o, "quick_not_met")),
          "the earlier sweep's quick_not_met result is left beside the new ones")
    check("INTERRUPTED" in out and "1 stopped, 1 not run" in out, "totals line: interrupted")
    check("Interrupted" in load(os.path.join(o, "results.md")), "results.md marked interrupted")
    check('id="interrupted"' in load(os.path.join(o, "index.html")),
          "index.html marked interrupted")
    check(not glob.glob(os.path.join(o, "**", ".*tmp*"), recursive=True),
          "temporary files left behind")
    print(f"{len(bad)} failed checks")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
