"""Runs the Python tests (ctest's python_tests): skipped (exit 77, the reason
printed) when the interpreter lacks pytest or NumPy, never a silent pass."""

import os
import sys

missing = []
for name in ("pytest", "numpy"):
    try:
        __import__(name)
    except ImportError:
        missing.append(name)
if missing:
    print(f"python_tests skipped: {sys.executable} cannot import {', '.join(missing)} "
          "(tools/install-deps.sh installs python3-pytest and python3-numpy; "
          "configure with -DPython3_EXECUTABLE=... to pick another interpreter)")
    sys.exit(77)

import pytest  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", here] + sys.argv[1:]))
