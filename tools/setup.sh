#!/usr/bin/env bash
# Install every Debian 12 package the project needs. Idempotent: when everything is already
# present it prints nothing and returns at once. Run as root, or with sudo available.
set -euo pipefail

PACKAGES=(
	# build
	cmake ninja-build gcc g++ clang clang-format libclang-rt-14-dev pkg-config
	# harness libraries
	libbox2d-dev libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libpng-dev
	nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev
	# telemetry: LCM 1.3.1 (pkg-config needs glib's .pc), lcm-spy's chart library, Java
	liblcm-dev liblcm-bin liblcm-java libglib2.0-dev libjchart2d-java default-jdk-headless
	# lcm-spy is a Swing GUI: it needs the full JRE (libawt_xawt), not only the headless one
	default-jre
	# lcm-spy under a virtual display, screenshots, a private network namespace
	xvfb x11-apps imagemagick xdotool iproute2 util-linux
	# docs
	doxygen graphviz
	# target: Cortex-M4 under QEMU, and the 8031 with SDCC + uCsim
	gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm sdcc sdcc-ucsim
	# benchmarks: instructions per scan on x86-64 (tools/bench/scan_cost.sh)
	valgrind
	# tools and Python references
	python3 python3-matplotlib python3-numpy python3-jsonschema
	# campaigns: Dask (LocalCluster or a scheduler address); headless checks of the HTML reports
	python3-distributed chromium
)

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
