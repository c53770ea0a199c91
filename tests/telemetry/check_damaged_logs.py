#!/usr/bin/python3
"""check_damaged_logs.py --oa-sil EXE --scenario F --damage damage_log.py --out DIR

Records a run with `oa-sil run --log`, checks that `oa-sil replay` finds it identical (exit 0),
then replays damaged copies (damage_log.py, every kind) and a log left by a killed run: each
must exit 2 with one line "... log damaged/incomplete at record N: ..." on stderr, promptly,
within bounded memory, never crash and never report "identical" or a firmware difference (exit
1). A log cut at its end is replayed with --allow-incomplete with a warning.
"""
import argparse
import os
import re
import resource
import signal
import subprocess
import sys
import time

KINDS = ["cut_half", "cut_one_byte", "zero_100k", "drop_step", "dup_step",
         "drop_step_renumbered", "dup_step_renumbered", "drop_motor_renumbered",
         "no_end_of_run", "line_len_8000", "line_len_ffff", "nbytes_7fffffff",
         "nbytes_negative", "scan_ncodes_negative", "event_string_negative"]
DAMAGED = re.compile(r"^oa-sil: .*: log damaged/incomplete at record \d+: ")


def replay(exe, log, *extra):
    t0 = time.monotonic()
    p = subprocess.run([exe, "replay", log, *extra], capture_output=True, text=True, timeout=300)
    return p, time.monotonic() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oa-sil", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--damage", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--max-rss-mb", type=int, default=1024)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    log = os.path.join(a.out, "run.lcmlog")
    p = subprocess.run([a.oa_sil, "run", a.scenario, "--out", os.path.join(a.out, "run"),
                        "--log", log], capture_output=True, text=True)
    if p.returncode not in (0, 1):
        print("FAIL: oa-sil run exited", p.returncode, p.stderr)
        return 1
    bad = []
    p, _ = replay(a.oa_sil, log)
    print("whole log:", p.returncode, p.stdout.strip())
    if p.returncode != 0 or not p.stdout.startswith("replay: identical"):
        bad.append("the whole log does not replay as identical: " + p.stdout + p.stderr)

    for kind in KINDS:
        out = os.path.join(a.out, kind + ".lcmlog")
        subprocess.run([sys.executable, a.damage, log, out, kind], check=True)
        p, secs = replay(a.oa_sil, out)
        err = p.stderr.strip()
        print(f"{kind}: exit {p.returncode} in {secs:.1f} s: {err or p.stdout.strip()}")
        if p.returncode != 2 or len(err.splitlines()) != 1 or not DAMAGED.match(err):
            bad.append(f"{kind}: exit {p.returncode}, expected 2 with 'log damaged/incomplete "
                       f"at record N' ({err or p.stdout.strip()})")

    # a log cut at its end (a killed run): rejected, replayed only with --allow-incomplete
    p, _ = replay(a.oa_sil, os.path.join(a.out, "cut_one_byte.lcmlog"), "--allow-incomplete")
    print("cut_one_byte --allow-incomplete:", p.returncode, p.stdout.strip(), p.stderr.strip())
    if p.returncode != 0 or "warning" not in p.stderr or "identical" not in p.stdout:
        bad.append("cut_one_byte with --allow-incomplete: exit %d, expected 0 with a warning"
                   % p.returncode)
    # damage inside the log stays an error with --allow-incomplete
    p, _ = replay(a.oa_sil, os.path.join(a.out, "zero_100k.lcmlog"), "--allow-incomplete")
    if p.returncode != 2:
        bad.append("zero_100k with --allow-incomplete: exit %d, expected 2" % p.returncode)

    # a run killed while it writes its log
    killed = os.path.join(a.out, "killed.lcmlog")
    run = subprocess.Popen([a.oa_sil, "run", a.scenario, "--out", os.path.join(a.out, "k"),
                            "--log", killed, "--realtime", "2"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and (not os.path.exists(killed) or
                                           os.path.getsize(killed) < 200000):
        time.sleep(0.05)
    run.send_signal(signal.SIGKILL)
    run.wait()
    p, _ = replay(a.oa_sil, killed)
    err = p.stderr.strip()
    print(f"killed run ({os.path.getsize(killed)} bytes): exit {p.returncode}: {err}")
    if p.returncode != 2 or not DAMAGED.match(err):
        bad.append(f"killed run: exit {p.returncode}, expected 2 ({err or p.stdout.strip()})")

    rss_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    print(f"largest child: {rss_mb:.0f} MB")
    if rss_mb > a.max_rss_mb:
        bad.append(f"a replay used {rss_mb:.0f} MB (bound {a.max_rss_mb} MB)")
    for b in bad:
        print("FAIL:", b)
    if not bad:
        print("PASS")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
