#!/usr/bin/env bash
# The speed figures of issue 15, each beside its goal and beside the same figure of the code as
# it was before the issue (the baseline), measured in the same run so that machine load
# affects both alike. A benchmark, not a test: it prints numbers and fails only when a build
# or a run fails.
#
#   SIL geometric / rendered: simulated seconds per CPU second (user + system, /usr/bin/time)
#               of `oa-sil run sil/scenarios/default.json` (rendered: the same scenario with
#               "camera": "rendered"); best of --reps runs. Per-frame render cost: the rendered
#               run's CPU time minus the geometric run's, per frame (40 frames per second).
#   start-up:   wall and CPU time of `oa-sil run sil/scenarios/no_obstacle.json`, best of --reps.
#   sweep:      wall time of `oa-sil sweep sil/scenarios --jobs 2`.
#   campaign:   wall time of `tools/oa-campaign` (this tree's) over a 100-run spec of the eight
#               generated families, --workers 2, with each tree's oa-sil.
#   per scan:   x86-64: callgrind inside oa_framestore_scan() of tests/target/scan built with
#               gcc -O2 (the goal's) and -O3 (as tools/bench/scan_cost.sh); Cortex-M4: that tree's
#               scan_cost.sh (QEMU count) when its cortex-m4 build exists (--m4 builds both).
#   8031:       machine cycles of one scan on uCsim (tests/target/mcs51), with --mcs51.
#
# The baseline is the commit given by --base (default: the commit before issue 15), unpacked by
# `git archive` and built once (Release, oa-sil only) under build/bench-base/<commit>/; later
# runs reuse it. The current tree is the release preset's build/release (built here).
#
# Usage: tools/bench/speed.sh [--base REV] [--reps N] [--m4] [--mcs51]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
base_rev=b5aa67a
reps=3
m4=0
mcs51=0
while [ $# -gt 0 ]; do
	case $1 in
	--base) base_rev=$2; shift 2 ;;
	--reps) reps=$2; shift 2 ;;
	--m4) m4=1; shift ;;
	--mcs51) mcs51=1; shift ;;
	*) echo "speed.sh: unknown argument '$1' (--base REV, --reps N, --m4, --mcs51)" >&2; exit 2 ;;
	esac
done
py=/usr/bin/python3
base_commit=$(git -C "$root" rev-parse --verify "$base_rev^{commit}" 2>/dev/null) || {
	echo "speed.sh: --base: '$base_rev' is not a commit" >&2; exit 2; }
export CMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER:-$(command -v ccache || true)}
export CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER:-$CMAKE_C_COMPILER_LAUNCHER}

# ---- builds
base=$root/build/bench-base/$base_commit
if [ ! -x "$base/build/sil/app/oa-sil" ]; then
	echo "speed.sh: building the baseline $base_commit (once) in $base" >&2
	if [ ! -f "$base/src/CMakeLists.txt" ]; then
		mkdir -p "$base/src"
		git -C "$root" archive "$base_commit" | tar -x -C "$base/src"
	fi
	(cd "$base/src" && cmake --preset release -B "$base/build" >/dev/null &&
		cmake --build "$base/build" -j2 --target oa-sil >"$base/build.log" 2>&1) || {
		echo "speed.sh: baseline build failed, see $base/build.log" >&2; exit 1; }
fi
(cd "$root" && cmake --preset release >/dev/null &&
	cmake --build --preset release -j2 --target oa-sil >/dev/null) || {
	echo "speed.sh: build of the current tree failed" >&2; exit 1; }
cur_sil=$root/build/release/sil/app/oa-sil
base_sil=$base/build/sil/app/oa-sil

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$py" - "$root/sil/scenarios/default.json" "$work/rendered.json" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
s["camera"] = "rendered"
s["name"] = "default_rendered"
json.dump(s, open(sys.argv[2], "w"))
EOF

# cpu SIL SCENARIO OUT: prints "cpu_s wall_s sim_s" of one run
cpu() {
	/usr/bin/time -f '%U %S %e' -o "$work/time" "$1" run "$2" --out "$3" >/dev/null
	read -r u s e <"$work/time"
	sim=$("$py" -c 'import json,sys; print(json.load(open(sys.argv[1]))["sim_time_s"])' \
		"$3/summary.json")
	echo "$u $s $e $sim" | awk '{printf "%.3f %.3f %s\n", $1 + $2, $3, $4}'
}
# best SIL SCENARIO: best (least CPU) of $reps runs, "cpu_s wall_s sim_s"
best() {
	local b="" line
	for _ in $(seq "$reps"); do
		line=$(cpu "$1" "$2" "$work/out")
		if [ -z "$b" ] || awk -v a="${line%% *}" -v c="${b%% *}" 'BEGIN{exit !(a < c)}'; then
			b=$line
		fi
	done
	echo "$b"
}
row() { printf '%-44s %14s %14s %10s %14s\n' "$@"; }
row "figure" "goal" "now" "ratio" "before"
row "--------------------------------------------" "--------------" "--------------" \
	"----------" "--------------"
ratio() { awk -v a="$1" -v b="$2" -v inv="${3:-0}" \
	'BEGIN{ if (a !~ /^[0-9.]+$/ || b !~ /^[0-9.]+$/ || a == 0 || b == 0) print "-";
		else printf "%.2fx\n", inv ? b / a : a / b }'; }

# ---- SIL geometric and rendered
for which in geometric rendered; do
	sc=$root/sil/scenarios/default.json
	[ $which = rendered ] && sc=$work/rendered.json
	read -r cc cw cs <<<"$(best "$cur_sil" "$sc")"
	read -r bc bw bs <<<"$(best "$base_sil" "$sc")"
	fc=$(awk -v s="$cs" -v c="$cc" 'BEGIN{printf "%.0f", s / c}')
	fb=$(awk -v s="$bs" -v c="$bc" 'BEGIN{printf "%.0f", s / c}')
	goal=">= 500x"
	[ $which = rendered ] && goal=">= 150x"
	row "SIL $which, default.json (sim s / CPU s)" "$goal" "${fc}x" "$(ratio "$fc" "$fb")" "${fb}x"
	eval "${which}_c=$cc ${which}_b=$bc ${which}_cs=$cs ${which}_bs=$bs"
done
# per-frame render cost: the extra CPU of the rendered camera, per frame (25 ms frames)
frc=$(awk -v r="$rendered_c" -v g="$geometric_c" -v s="$rendered_cs" \
	'BEGIN{printf "%.2f", (r - g) / (s * 40) * 1000}')
frb=$(awk -v r="$rendered_b" -v g="$geometric_b" -v s="$rendered_bs" \
	'BEGIN{printf "%.2f", (r - g) / (s * 40) * 1000}')
row "rendered camera: CPU per frame (ms)" "(report)" "$frc" "$(ratio "$frc" "$frb" 1)" "$frb"

# ---- start-up
read -r sc_ sw_ _ <<<"$(best "$cur_sil" "$root/sil/scenarios/no_obstacle.json")"
read -r sb_ bw_ _ <<<"$(best "$base_sil" "$root/sil/scenarios/no_obstacle.json")"
row "start-up: run no_obstacle.json, wall (s)" "< 0.3 s" "$sw_" "$(ratio "$sw_" "$bw_" 1)" "$bw_"
row "start-up: run no_obstacle.json, CPU (s)" "" "$sc_" "$(ratio "$sc_" "$sb_" 1)" "$sb_"
nc=$(ldd "$cur_sil" | wc -l)
nb=$(ldd "$base_sil" | wc -l)
row "shared libraries loaded by oa-sil" "" "$nc" "" "$nb"

# ---- sweep
sweep() {
	local t0 t1
	t0=$(date +%s.%N)
	"$1" sweep "$root/sil/scenarios" --jobs 2 --out "$work/sweep" >/dev/null 2>&1 || true
	t1=$(date +%s.%N)
	awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.2f", b - a}'
}
swc=$(sweep "$cur_sil")
swb=$(sweep "$base_sil")
row "sweep sil/scenarios, 2 jobs, wall (s)" "<= 15 s" "$swc" "$(ratio "$swc" "$swb" 1)" "$swb"
# ---- 100-run campaign: tools/oa-campaign (this tree's) with each oa-sil, 2 workers; wall time
# of the whole command (generation, cluster start, runs and report)
cat >"$work/campaign.json" <<'EOF'
{"name": "speed.sh: 100 runs over the eight families", "seed": 1, "camera": "geometric",
 "noise": "realistic", "timeout_s": 600,
 "families": {"single_clear": 13, "narrow_gap": 13, "blocked": 12, "moving_into": 12,
              "moving_away": 12, "staggered": 13, "thin": 13, "wall_one_side": 12}}
EOF
campaign() {
	local t0 t1
	rm -rf "$work/campaign"
	t0=$(date +%s.%N)
	"$py" "$root/tools/oa-campaign" "$work/campaign.json" --out "$work/campaign" --workers 2 \
		--oa-sil "$1" >/dev/null 2>&1 || { echo "-"; return; }
	t1=$(date +%s.%N)
	awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.1f", b - a}'
}
cac=$(campaign "$cur_sil")
cab=$(campaign "$base_sil")
row "100-run campaign, 2 workers, wall (s)" "<= 60 s" "$cac" "$(ratio "$cac" "$cab" 1)" "$cab"

# ---- instructions per scan
x86_cost() { # TREE OPT: callgrind instructions inside oa_framestore_scan(), per scan
	local r=$1 total
	gcc -std=c99 -"$2" -g -I"$r/fw/include/core" -I"$r/fw/include/drivers" \
		-I"$r/tests/target/scan" "$r/tests/target/scan/scan_main.c" \
		"$r/tests/target/scan/scan_run.c" "$r/fw/core/vision/vision.c" \
		"$r/fw/drivers/framestore.c" -o "$work/scan_x86" 2>/dev/null || { echo "-"; return; }
	"$work/scan_x86" 1 | grep -q "matches the reference" || { echo "-"; return; }
	total=$(valgrind --tool=callgrind --toggle-collect=oa_framestore_scan \
		--callgrind-out-file="$work/cg.out" "$work/scan_x86" 10 2>&1 |
		sed -n 's/.*Collected : \([0-9]*\).*/\1/p')
	echo $((total / 10))
}
m4_cost() { # TREE M4DIR: the tree's scan_cost.sh Cortex-M4 figure, "-" without the image
	[ -f "$2/tests/target/target_scan" ] || { echo "-"; return; }
	bash "$1/tools/bench/scan_cost.sh" "$2" 2>/dev/null | awk '/Cortex-M4/{c=$NF} END{print c ? c : "-"}'
}
if [ $m4 = 1 ]; then
	for t in "$root:$root/build/cortex-m4" "$base/src:$base/build-m4"; do
		src=${t%%:*}
		dir=${t#*:}
		(cd "$src" && cmake --preset cortex-m4 -B "$dir" >/dev/null &&
			cmake --build "$dir" -j2 --target target_scan >/dev/null) ||
			echo "speed.sh: cortex-m4 build of $src failed" >&2
	done
fi
xc=$(x86_cost "$root" O2)
xb=$(x86_cost "$base/src" O2)
x3c=$(x86_cost "$root" O3)
x3b=$(x86_cost "$base/src" O3)
mc=$(m4_cost "$root" "$root/build/cortex-m4")
mb=$(m4_cost "$base/src" "$base/build-m4")
row "instructions per scan, x86-64 gcc -O2" "<= 10000" "$xc" "$(ratio "$xc" "$xb" 1)" "$xb"
row "instructions per scan, x86-64 gcc -O3" "" "$x3c" "$(ratio "$x3c" "$x3b" 1)" "$x3b"
row "instructions per scan, Cortex-M4 -Os" "<= 20000" "$mc" "$(ratio "$mc" "$mb" 1)" "$mb"

# ---- 8031
if [ $mcs51 = 1 ]; then
	m51() { # TREE DIR: machine cycles of one scan
		(cmake -S "$1/tests/target/mcs51" -B "$2" \
			--toolchain "$1/tools/cmake/sdcc-mcs51.cmake" -DCMAKE_C_COMPILER="$(command -v sdcc)" \
			>/dev/null &&
			cmake --build "$2" --target scan51 >/dev/null 2>&1) || { echo "-"; return; }
		cmake -DS51="$(command -v s51)" -DIHX="$2/scan51.ihx" -DMEM="$2/scan51.mem" \
			-DWORK="$2" -P "$1/tests/target/mcs51/run_s51.cmake" 2>&1 |
			sed -n 's/.*one scan: [0-9]* oscillator clocks = \([0-9]*\) machine.*/\1/p'
	}
	c51=$(m51 "$root" "$root/build/bench-mcs51")
	b51=$(m51 "$base/src" "$base/build-mcs51")
	row "8031 machine cycles per scan (uCsim)" "<= 200000" "$c51" "$(ratio "$c51" "$b51" 1)" "$b51"
else
	row "8031 machine cycles per scan (uCsim)" "<= 200000" "(--mcs51)" "" ""
fi
echo "(baseline: $base_commit; ratio: how many times better now than before; $reps runs each," \
	"the least CPU kept)"
