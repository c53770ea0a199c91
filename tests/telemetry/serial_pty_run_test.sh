#!/usr/bin/env bash
# The host terminal through a real run: oa-sil run --serial-pty --realtime R, tools/oa-term on
# the pty it prints, the learning sequence of thesis section 6.2 typed as an installer would
# (any key but Q to learn, C with the board in place, C to run; the listing ends each message
# with a 0 byte, so a number follows its label after a NUL), until the unit, running on the
# template it learned, sees the board as an obstacle; then the run's log must
# replay identically (the typed bytes are firmware inputs in OA_FW_IO).
#   serial_pty_run_test.sh OA_SIL SCENARIO OA_TERM PYTHON OUT_DIR
set -euo pipefail
oa_sil=$1 scenario=$2 term=$3 python=$4 out=$5
rm -rf "$out"
mkdir -p "$out"
"$oa_sil" run "$scenario" --serial-pty --realtime 1 --out "$out/run" --log "$out/run.lcmlog" \
	>"$out/run.txt" 2>"$out/run.err" &
sim=$!
trap 'kill $sim 2>/dev/null || true' EXIT
pty=""
for _ in $(seq 1 200); do
	pty=$(sed -n 's/^oa-sil: serial port on \(.*\)$/\1/p' "$out/run.err")
	[ -n "$pty" ] && break
	kill -0 $sim 2>/dev/null || break
	sleep 0.05
done
if [ -z "$pty" ]; then
	echo "FAIL: oa-sil run printed no pty:"
	cat "$out/run.err"
	exit 1
fi
echo "pty: $pty"
"$python" "$term" "$pty" --timeout 20 \
	--expect "If Not Required Press 'Q' Now" --send "L" \
	--expect "Position Calibration Object and Press 'C'" --send "C" \
	--expect "Learned Feature Parameters Are:" \
	--expect 'T1min = \x00?\$[0-9A-F]{2} ' --expect 'T3max = \x00?\$[0-9A-F]{2} ' \
	--expect "System is Now Running" \
	--expect "Press 'C' to continue" --send "C" \
	--expect "Now Doing Obstacle Avoidance" | tee "$out/term.txt"
echo
rc=0
wait $sim || rc=$?
trap - EXIT
if [ "$rc" -ne 0 ] && [ "$rc" -ne 1 ]; then
	echo "FAIL: oa-sil run exited $rc"
	cat "$out/run.err"
	exit 1
fi
"$oa_sil" replay "$out/run.lcmlog" | tee "$out/replay.txt"
grep -q '^replay: identical' "$out/replay.txt"
echo PASS
