#!/usr/bin/env bash
# Records a run with oa-sil run --log and replays it with oa-sil replay: the replay must be
# identical (exit 0); a copy of the log with one PIA write changed, and one with one pixel of a
# frame-store line changed, must each be reported as different (exit 1).
#   replay_test.sh OA_SIL SCENARIO OUT_DIR PYTHON TAMPER_PY
set -euo pipefail
oa_sil=$1 scenario=$2 out=$3 python=$4 tamper=$5
rm -rf "$out"
mkdir -p "$out"
rc=0
"$oa_sil" run "$scenario" --out "$out/run" --log "$out/run.lcmlog" || rc=$?
if [ "$rc" -ne 0 ] && [ "$rc" -ne 1 ]; then
	echo "FAIL: oa-sil run exited $rc"
	exit 1
fi
"$oa_sil" replay "$out/run.lcmlog" | tee "$out/replay.txt"
grep -q '^replay: identical' "$out/replay.txt"

tampered=0
for what in pia_write line; do
	trc=0
	"$python" "$tamper" "$out/run.lcmlog" "$out/$what.lcmlog" "$what" || trc=$?
	if [ "$trc" -eq 3 ]; then
		continue # no such record in this log (the build has no firmware app yet)
	fi
	[ "$trc" -eq 0 ] || { echo "FAIL: tamper_log.py exited $trc"; exit 1; }
	rrc=0
	"$oa_sil" replay "$out/$what.lcmlog" | tee "$out/replay_$what.txt" || rrc=$?
	if [ "$rrc" -ne 1 ] || ! grep -q '^replay: DIFFERENT' "$out/replay_$what.txt"; then
		echo "FAIL: the replay of a log with a changed $what exited $rrc, not 1"
		exit 1
	fi
	tampered=$((tampered + 1))
done
if [ "$tampered" -eq 0 ]; then
	echo "note: the log holds no firmware HAL records (no firmware app in this build): only the identity of the replay was checked"
fi
echo "PASS"
