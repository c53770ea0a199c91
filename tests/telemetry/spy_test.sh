#!/usr/bin/env bash
# A real lcm-spy (tools/oa-spy) under Xvfb, in a private network namespace with a loopback
# multicast route, watching a udpm publisher; passes when lcm-spy reports the project's types
# and an lcm-logger beside it records every oa channel of the run, decodable.
#
#   spy_test.sh OA_SPY TYPES_JAR OUT_DIR NTYPES PYTHON OA_PLOT -- PUBLISHER ARGS...
#
# $OA_SPY_DECODE_CP is the class path of SpyDecodeLog (lcm.jar, the type jar, its class dir):
# the recorded traffic is decoded once more with lcm-spy's own type database, so a stale or
# missing type (a row lcm-spy would show as undecodable) fails the test.
# PUBLISHER is started with --lcm URL appended. $OA_SPY_CHANNELS (default: every oa channel
# but SIM_FRAME) lists the channels the recorded traffic must hold, decodable. Exit 77 (ctest: skipped) with the reason when
# unshare, Xvfb, java or root is missing.
set -euo pipefail
spy=$1 jar=$2 out=$3 ntypes=$4 python=$5 plot=$6
shift 6
[ "${1:-}" = "--" ] && shift
skip() { echo "SKIPPED: $*"; exit 77; }

if [ -z "${OA_SPY_IN_NETNS:-}" ]; then
	command -v unshare >/dev/null || skip "unshare (util-linux) is not installed"
	command -v ip >/dev/null || skip "ip (iproute2) is not installed"
	command -v xvfb-run >/dev/null || skip "xvfb-run (xvfb) is not installed"
	command -v java >/dev/null || skip "java is not installed"
	command -v lcm-logger >/dev/null || skip "lcm-logger (liblcm-bin) is not installed"
	[ -f /usr/share/java/jchart2d.jar ] || skip "jchart2d.jar (libjchart2d-java) is not installed"
	[ "$(id -u)" -eq 0 ] || skip "needs root for unshare -n and the multicast route"
	unshare -n true 2>/dev/null || skip "unshare -n is not permitted here"
	rm -rf "$out"
	mkdir -p "$out"
	exec env OA_SPY_IN_NETNS=1 OA_SPY_CHANNELS="${OA_SPY_CHANNELS:-}" OA_SPY_DECODE_CP="${OA_SPY_DECODE_CP:-}" unshare -n "$0" "$spy" "$jar" "$out" "$ntypes" "$python" "$plot" -- "$@"
fi

# Inside the private namespace: only lo, which now carries the multicast group.
ip link set lo up
ip route add 224.0.0.0/4 dev lo
url='udpm://239.255.76.67:7667?ttl=0'

xvfb-run -a -s "-screen 0 1024x700x24" bash -c '
	set -u
	spy=$1 jar=$2 out=$3 url=$4; shift 4
	"$spy" --jar "$jar" --lcm-url "$url" >"$out/spy.log" 2>&1 &
	spy_pid=$!
	lcm-logger -q --lcm-url="$url" "$out/run.lcmlog" >"$out/logger.log" 2>&1 &
	logger_pid=$!
	for _ in $(seq 1 100); do
		grep -q "Found [0-9]* LCM types" "$out/spy.log" && break
		sleep 0.1
	done
	sleep 1
	"$@" --lcm "$url" >"$out/publisher.log" 2>&1
	rc=$?
	sleep 1
	import -window root "$out/spy.png" 2>"$out/import.log" || true
	# double-click the first row: lcm-spy opens its decoded-field viewer of that channel
	xdotool mousemove 80 27 click --repeat 2 --delay 80 1 2>/dev/null || true
	sleep 1
	import -window root "$out/spy_fields.png" 2>>"$out/import.log" || true
	xdotool search --name "LCM Spy" >"$out/windows.txt" 2>/dev/null || true
	kill -INT "$logger_pid" 2>/dev/null
	kill "$spy_pid" 2>/dev/null
	wait "$logger_pid" 2>/dev/null
	wait "$spy_pid" 2>/dev/null
	exit $rc
' spy-run "$spy" "$jar" "$out" "$url" "$@" || { echo "FAIL: publisher failed:"; cat "$out/publisher.log"; exit 1; }

echo "lcm-spy said: $(grep -o 'Found [0-9]* LCM types' "$out/spy.log" || echo nothing)"
if ! grep -q "Found $ntypes LCM types" "$out/spy.log"; then
	echo "FAIL: lcm-spy did not report $ntypes LCM types; its output:"
	cat "$out/spy.log"
	exit 1
fi
if [ ! -s "$out/windows.txt" ]; then
	echo "FAIL: no 'LCM Spy' window on the virtual display"
	exit 1
fi
# The same multicast traffic, recorded by lcm-logger, decodes with the project's types.
"$python" "$plot" "$out/run.lcmlog" --summary >"$out/summary.txt"
cat "$out/summary.txt"
for ch in ${OA_SPY_CHANNELS:-OA_SCAN OA_AVOID OA_MOTOR OA_EVENT OA_FW_IO SIM_TRUTH}; do
	if ! grep -Eq "^$ch +[1-9][0-9]* +oa\." "$out/summary.txt"; then
		echo "FAIL: channel $ch missing or undecodable in the udpm log"
		exit 1
	fi
done
if [ -n "${OA_SPY_DECODE_CP:-}" ]; then
	drc=0
	java -cp "$OA_SPY_DECODE_CP" SpyDecodeLog "$out/run.lcmlog" >"$out/spy_decode.txt" || drc=$?
	echo "lcm-spy's type database:"
	cat "$out/spy_decode.txt"
	if [ "$drc" -ne 0 ]; then
		echo "FAIL: lcm-spy's type database cannot decode every message (stale type jar?)"
		exit 1
	fi
fi
echo "PASS: lcm-spy decoded the oa types; screenshot $out/spy.png"
