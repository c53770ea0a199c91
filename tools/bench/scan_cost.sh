#!/usr/bin/env bash
# Instructions for one scan of the benchmark frame (tests/target/scan) on x86-64 and on the
# Cortex-M4. A benchmark, not a test: it prints numbers (recorded in fw/README.md, "Cost per
# scan") and fails only when a tool is missing or a result differs from the reference.
#
#   x86-64:     valgrind callgrind, instructions inside oa_framestore_scan() (--toggle-collect),
#               over 10 scans, divided by 10; gcc -O3 (the release preset) and -Os.
#   Cortex-M4:  QEMU mps2-an386 run one instruction per translation block (-singlestep) with
#               every executed block logged (-d exec,nochain): the log's line count is the
#               number of instructions executed. Runs of 1 and 11 scans; the difference / 10
#               is one scan (start-up, checks and printing cancel out). The image is the
#               cortex-m4 preset's (MinSizeRel, -Os). QEMU is not cycle-accurate, so this is
#               instructions, not cycles. The script first checks the method on a loop of
#               known length (qemu_count_check.c) and stops if the count is not exact.
#
# Usage: tools/bench/scan_cost.sh [cortex-m4 build dir, default build/cortex-m4]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
m4_build=${1:-$root/build/cortex-m4}
m4_elf=$m4_build/tests/target/target_scan
for tool in gcc valgrind qemu-system-arm; do
	command -v $tool >/dev/null || { echo "scan_cost: $tool not found (tools/setup.sh)" >&2; exit 2; }
done
[ -x "$m4_elf" ] || [ -f "$m4_elf" ] || {
	echo "scan_cost: $m4_elf missing: cmake --workflow --preset cortex-m4 first" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

src=("$root/tests/target/scan/scan_main.c" "$root/tests/target/scan/scan_run.c"
     "$root/fw/core/vision/vision.c" "$root/fw/drivers/framestore.c")
printf '%-34s %12s\n' "target (compiler flags)" "instr/scan"
for opt in O3 Os; do
	gcc -std=c99 -$opt -g -I"$root/fw/include/core" -I"$root/fw/include/drivers" \
		-I"$root/tests/target/scan" "${src[@]}" \
		-o "$work/scan_$opt"
	"$work/scan_$opt" 1 | grep -q "matches the reference" || {
		echo "scan_cost: x86-64 -$opt result differs from the reference" >&2; exit 1; }
	total=$(valgrind --tool=callgrind --toggle-collect=oa_framestore_scan \
		--callgrind-out-file="$work/cg.out" "$work/scan_$opt" 10 2>&1 |
		sed -n 's/.*Collected : \([0-9]*\).*/\1/p')
	printf '%-34s %12d\n' "x86-64 (gcc $(gcc -dumpversion) -$opt)" $((total / 10))
done

qemu=(qemu-system-arm -M mps2-an386 -nographic -monitor none
      -semihosting-config enable=on,target=native -singlestep -d exec,nochain)
count() {
	"${qemu[@]}" -D "$work/q$1.log" -kernel "$m4_elf" -append "$1" >"$work/q$1.out"
	grep -q "matches the reference" "$work/q$1.out" || {
		echo "scan_cost: Cortex-M4 result differs from the reference" >&2; exit 1; }
	grep -c '^Trace' "$work/q$1.log"
}
# The method itself: 1000 more passes of a 4-instruction loop must count as 4000 more.
board=$root/fw/boards/mps2-an386
arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -Os -std=gnu99 -I"$board/startup" \
	"$root/tools/bench/qemu_count_check.c" "$board/startup/vectors.c" \
	"$board/startup/semihost.c" "$board/startup/reset_rdimon.c" -o "$work/check.elf" \
	--specs=nano.specs --specs=rdimon.specs -Wl,--gc-sections -L"$board/ld" \
	-T"$board/ld/mps2_an386_test.ld"
loop() {
	"${qemu[@]}" -D "$work/l$1.log" -kernel "$work/check.elf" -append "$1" >/dev/null
	grep -c '^Trace' "$work/l$1.log"
}
l1=$(loop 1000)
l2=$(loop 2000)
if [ $((l2 - l1)) -ne 4000 ]; then
	echo "scan_cost: QEMU counted $((l2 - l1)) instructions for 4000: method broken" >&2
	exit 1
fi
n1=$(count 1)
n11=$(count 11)
printf '%-34s %12d\n' "Cortex-M4 (arm-none-eabi-gcc -Os)" $(((n11 - n1) / 10))
echo "(QEMU count check: 1000 passes of a 4-instruction loop counted as $((l2 - l1)))"
