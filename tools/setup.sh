#!/usr/bin/env bash
# Install the Debian 12 packages the project needs. Idempotent: when everything is already
# present it prints nothing and returns at once. Run as root, or with sudo available.
#
#   tools/setup.sh          everything: the run set and the test set (tools/run-tests, CI)
#   tools/setup.sh --run    only the run set: what builds, installs and runs oa-sil and the
#                           Python tools (tools/run-default)
#   tools/setup.sh --view   the run set and the view set: oa-sil run --view, --video, --gif
#                           (the oa-sil-view process: OpenCV highgui on Qt, videoio on FFmpeg,
#                           giflib; about 90 packages, so not in the run set)
set -euo pipefail

# The run set: build the harness and run it, plot its logs.
RUN_PACKAGES=(
	# build
	cmake ninja-build gcc g++ pkg-config git
	# harness libraries
	libbox2d-dev libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libpng-dev
	nlohmann-json3-dev libcli11-dev
	# telemetry: LCM 1.3.1 (pkg-config needs glib's .pc) and lcm-gen
	liblcm-dev liblcm-bin libglib2.0-dev
	# tools (oa-plot; oa-campaign runs on Dask)
	python3 python3-matplotlib python3-numpy python3-distributed
)

# The view set: the window, video and GIF of oa-sil run --view / --video / --gif (sil/view).
VIEW_PACKAGES=(
	libopencv-highgui-dev libopencv-videoio-dev libgif-dev
)

# The test set: test frameworks, the Cortex-M4 and 8031 targets, lcm-spy, docs, fuzzing.
TEST_PACKAGES=(
	clang clang-format libclang-rt-14-dev libgtest-dev libgmock-dev
	# lcm-spy's chart library, Java (the type jar); lcm-spy is a Swing GUI: it needs the full
	# JRE (libawt_xawt), not only the headless one
	liblcm-java libjchart2d-java default-jdk-headless default-jre
	# lcm-spy and oa-sil run --view under a virtual display, screenshots, a private network
	# namespace
	xvfb x11-apps imagemagick xdotool iproute2 util-linux
	# docs
	doxygen graphviz
	# target: Cortex-M4 under QEMU, and the 8031 with SDCC + uCsim
	gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm sdcc sdcc-ucsim
	# benchmarks: instructions per scan on x86-64 (tools/bench/scan_cost.sh)
	valgrind
	# Python references
	python3-jsonschema
	# headless checks of the HTML reports (campaign, sweep)
	chromium
)

case "${1:-}" in
--run) PACKAGES=("${RUN_PACKAGES[@]}") ;;
--view) PACKAGES=("${RUN_PACKAGES[@]}" "${VIEW_PACKAGES[@]}") ;;
"") PACKAGES=("${RUN_PACKAGES[@]}" "${VIEW_PACKAGES[@]}" "${TEST_PACKAGES[@]}") ;;
*) echo "setup: unknown argument '$1' (use --run, --view, or nothing for everything)" >&2; exit 2 ;;
esac

missing=()
for p in "${PACKAGES[@]}"; do
	if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
		missing+=("$p")
	fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
	command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 2; }
	SUDO=sudo
fi
echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done" >&2
