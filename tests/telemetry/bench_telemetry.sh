#!/usr/bin/env bash
# Benchmark (prints numbers, checks nothing): what logging costs a run, how large the log is,
# and how fast oa-sil replay runs it back.
#   bench_telemetry.sh OA_SIL SCENARIO OUT_DIR
set -euo pipefail
oa_sil=$1 scenario=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
now() { date +%s.%N; }
t0=$(now)
"$oa_sil" run "$scenario" --out "$out/plain" >/dev/null || true
t1=$(now)
"$oa_sil" run "$scenario" --out "$out/logged" --log "$out/run.lcmlog" >/dev/null || true
t2=$(now)
"$oa_sil" replay "$out/run.lcmlog" >"$out/replay.txt"
t3=$(now)
sim_s=$(sed -n 's/.*"sim_time_s": *\([0-9.]*\).*/\1/p' "$out/plain/summary.json" | head -n 1)
size=$(stat -c %s "$out/run.lcmlog")
awk -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" -v sim="$sim_s" -v size="$size" 'BEGIN {
	printf "scenario run, no telemetry : %7.2f s wall (%.1fx real time)\n", b - a, sim / (b - a)
	printf "scenario run, --log        : %7.2f s wall (%.1fx real time, logging +%.0f%%)\n", c - b, sim / (c - b), 100 * ((c - b) / (b - a) - 1)
	printf "log size                   : %7.2f MB (%.3f MB per simulated second)\n", size / 1e6, size / 1e6 / sim
	printf "oa-sil replay              : %7.2f s wall (%.1fx real time)\n", d - c, sim / (d - c)
}'
cat "$out/replay.txt"
