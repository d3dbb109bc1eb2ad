#!/usr/bin/env bash
# Installs trike's build and run dependencies from Debian packages.
# Idempotent: packages already present are left alone, and apt is not touched
# at all when nothing is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev          # linear algebra of the analytic model
  libbullet-dev          # Bullet, double-precision build (bullet-float64.pc)
  libosmesa6-dev         # offscreen OpenGL without a display
  libegl-dev libgl-dev libgles-dev  # EGL surfaceless backend
  libcli11-dev           # command line
  libtomlplusplus-dev    # scene files
  nlohmann-json3-dev     # JSON outputs
  libgtest-dev libgmock-dev  # unit tests
  libbenchmark-dev       # benchmarks
  liburdfdom-tools       # check_urdf: the exported URDF is checked in the tests
  libmujoco-dev          # MuJoCo: the exported MJCF is loaded and driven in the tests (test-only)
  libpng-dev libstb-dev  # PNG output, glyph rasterisation
  fonts-dejavu-core      # font for figure labels
  ffmpeg                 # MP4/GIF encoding, ffprobe in tests
  python3 python3-matplotlib python3-numpy  # time-series figures
  pybind11-dev python3-pybind11 python3-dev  # the Python module, import trike (NumPy above)
  python3-pytest         # its tests (tests/python)
  time                   # GNU time: tools/bench.sh, tools/sweep_bench.sh (CPU time, max RSS)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
