#!/usr/bin/env bash
# The Python package installed into a fresh virtual environment:
#   install_check.sh PYTHON BUILD_DIR SCENE
# creates a venv (with the system site-packages, for Debian's NumPy), runs
# `cmake --install BUILD_DIR --prefix VENV --component python`, and imports
# trike from the venv's interpreter outside the build tree. Exit 77 (skipped)
# when the interpreter cannot make a venv or lacks NumPy.
set -euo pipefail
python="$1" build="$2" scene="$3"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
if ! "$python" -c "import numpy" 2>/dev/null; then
  echo "install check skipped: $python cannot import numpy (python3-numpy)"; exit 77
fi
if ! "$python" -m venv --without-pip --system-site-packages "$tmp/venv" 2>"$tmp/venv.err"; then
  echo "install check skipped: $python -m venv failed (python3-venv): $(cat "$tmp/venv.err")"; exit 77
fi
cmake --install "$build" --prefix "$tmp/venv" --component python >/dev/null
cd "$tmp"
env -u PYTHONPATH "$tmp/venv/bin/python" - "$scene" <<'PY'
import sys, trike
assert trike.__file__.startswith(sys.prefix), (trike.__file__, sys.prefix)
run = trike.run(trike.Scene.load(sys.argv[1]), "thesis")
print("installed:", trike.__file__, "-", repr(run))
PY
