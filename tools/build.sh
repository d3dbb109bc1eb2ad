#!/usr/bin/env bash
# Configures and builds trike into build/ (or $TRIKE_BUILD_DIR). Extra
# arguments go to CMake's configure step, e.g. -DTRIKE_SANITIZE=ON.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TRIKE_BUILD_DIR:-$root/build}"
jobs="${TRIKE_JOBS:-$(nproc)}"
# The Python module's tests need NumPy and pytest, which install-deps.sh
# installs as Debian packages for Debian's interpreter; a python3 earlier on
# PATH (pyenv, a venv) may lack them. Then build for Debian's, unless the
# arguments name an interpreter.
python_args=()
if ! python3 -c "import numpy, pytest" 2>/dev/null && /usr/bin/python3 -c "import numpy, pytest" 2>/dev/null; then
  python_args=(-DPython3_EXECUTABLE=/usr/bin/python3)
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${python_args[@]}" "$@" >/dev/null
cmake --build "$build" -j "$jobs"
