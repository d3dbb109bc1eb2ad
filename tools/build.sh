#!/usr/bin/env bash
# Configures and builds trike into build/ (or $TRIKE_BUILD_DIR). Extra
# arguments go to CMake's configure step, e.g. -DTRIKE_SANITIZE=ON.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRIKE_BUILD_DIR:-$root/build}"
jobs="${TRIKE_JOBS:-$(nproc)}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
cmake --build "$build" -j "$jobs"
