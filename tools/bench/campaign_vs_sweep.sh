#!/usr/bin/env bash
# Runs per minute of the same N generated scenarios (all eight families, round robin) through
# tools/oa-campaign on its LocalCluster and through `oa-sil sweep --jobs` on the same files.
# A benchmark, not a test: it prints the two rates (recorded in tools/README.md, "Benchmark").
#
#   tools/bench/campaign_vs_sweep.sh [N=200] [OA_SIL=build/release/sil/app/oa-sil] [WORK=out/bench]
set -euo pipefail
n=${1:-200}
here=$(cd "$(dirname "$0")/../.." && pwd)
oa_sil=$(realpath "${2:-$here/build/release/sil/app/oa-sil}")
work=${3:-out/bench}
jobs=$(nproc)
rm -rf "$work/campaign" "$work/sweep"
mkdir -p "$work"
per=$(( (n + 7) / 8 ))
fams=(single_clear wall_one_side staggered narrow_gap blocked moving_into moving_away thin)
spec="{\"name\": \"bench\", \"seed\": 4, \"camera\": \"geometric\", \"noise\": \"realistic\", \"families\": {"
for i in "${!fams[@]}"; do
	spec+="\"${fams[$i]}\": $per"
	[ "$i" -lt 7 ] && spec+=", "
done
spec+="}}"
echo "$spec" > "$work/spec.json"
t0=$(date +%s.%N)
/usr/bin/python3 "$here/tools/oa-campaign" "$work/spec.json" --out "$work/campaign" --oa-sil "$oa_sil" \
	--workers "$jobs" > /dev/null 2>&1
t1=$(date +%s.%N)
"$oa_sil" sweep "$work"/campaign/scenarios/* --jobs "$jobs" --out "$work/sweep" > /dev/null 2>&1 || true
t2=$(date +%s.%N)
runs=$(( per * 8 ))
awk -v r="$runs" -v a="$t0" -v b="$t1" -v c="$t2" -v j="$jobs" 'BEGIN {
	printf "%d runs, %d workers/jobs: oa-campaign %.1f runs/min (%.0f s, generation and report included), oa-sil sweep %.1f runs/min (%.0f s)\n",
	       r, j, r * 60 / (b - a), b - a, r * 60 / (c - b), c - b }'
