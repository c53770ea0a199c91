#!/usr/bin/env bash
# Telemetry never commands the firmware: a run that publishes live on udpm while another
# process floods the same group with oa messages on every OA_* channel (scans, avoidance
# states, events, I/O records) must log exactly what the same run logs with no network.
# Runs inside unshare -n with a loopback multicast route; exit 77 (skipped, with the reason)
# without root or unshare.
#   one_way_test.sh OA_SIL SCENARIO DEMO OUT_DIR
set -euo pipefail
oa_sil=$1 scenario=$2 demo=$3 out=$4
skip() { echo "SKIPPED: $*"; exit 77; }
if [ -z "${OA_ONE_WAY_IN_NETNS:-}" ]; then
	command -v unshare >/dev/null || skip "unshare (util-linux) is not installed"
	command -v ip >/dev/null || skip "ip (iproute2) is not installed"
	[ "$(id -u)" -eq 0 ] || skip "needs root for unshare -n and the multicast route"
	unshare -n true 2>/dev/null || skip "unshare -n is not permitted here"
	rm -rf "$out"
	mkdir -p "$out"
	rc=0
	"$oa_sil" run "$scenario" --out "$out/quiet" --log "$out/quiet.lcmlog" || rc=$?
	[ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || { echo "FAIL: the quiet run exited $rc"; exit 1; }
	exec env OA_ONE_WAY_IN_NETNS=1 unshare -n "$0" "$@"
fi
ip link set lo up
ip route add 224.0.0.0/4 dev lo
url='udpm://239.255.76.67:7667?ttl=0'
"$demo" --lcm "$url" --duration-s 8 --realtime 1 --frames &
noise=$!
rc=0
"$oa_sil" run "$scenario" --out "$out/live" --log "$out/live.lcmlog" --lcm "$url" \
	--realtime 2 || rc=$?
kill "$noise" 2>/dev/null || true
wait "$noise" 2>/dev/null || true
[ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || { echo "FAIL: the live run exited $rc"; exit 1; }
if ! cmp "$out/quiet.lcmlog" "$out/live.lcmlog"; then
	echo "FAIL: the run published on a busy udpm group logged something else than alone"
	exit 1
fi
echo "PASS: identical logs ($(stat -c %s "$out/live.lcmlog") bytes) with and without LCM traffic"
