#!/usr/bin/env bash
# DESIGN.md section 5: the same scenario and seed give an identical telemetry log at any
# speed-up. Runs the scenario flat out and paced (--realtime X) and compares the logs byte for
# byte (event timestamps are simulated time, so nothing of the wall clock may show).
#   pacing_test.sh OA_SIL SCENARIO OUT_DIR X
set -euo pipefail
oa_sil=$1 scenario=$2 out=$3 x=$4
rm -rf "$out"
mkdir -p "$out"
for run in flat paced; do
	pace=()
	[ "$run" = paced ] && pace=(--realtime "$x")
	rc=0
	"$oa_sil" run "$scenario" --out "$out/$run" --log "$out/$run.lcmlog" "${pace[@]}" || rc=$?
	[ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || { echo "FAIL: oa-sil run ($run) exited $rc"; exit 1; }
done
if ! cmp "$out/flat.lcmlog" "$out/paced.lcmlog"; then
	echo "FAIL: the log of the run paced at ${x}x differs from the flat-out one"
	exit 1
fi
echo "PASS: $(stat -c %s "$out/flat.lcmlog") bytes, identical flat out and at ${x}x"
