import os
import subprocess

import numpy as np
import pytest

import trike

SOURCE_DIR = os.environ.get("TRIKE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TRIKE = os.environ.get("TRIKE_EXECUTABLE", os.path.join(SOURCE_DIR, "build", "src", "cli", "trike"))


def scene_path(name):
    return os.path.join(SOURCE_DIR, "scenes", name)


# The smallest scene the loader takes: a name, a start and a goal.
MINIMAL_SCENE = 'name = "minimal"\n[start]\nposition_m = [0.0, 0.0]\n[goal]\nposition_m = [10.0, 0.0]\n'


def run_cli(*args, check=True):
    """The trike binary; returns the CompletedProcess."""
    p = subprocess.run([TRIKE, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"trike {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def read_trajectory_csv(path):
    """trajectory.csv as column name -> array, empty cells NaN. Python's float()
    is correctly rounded, so the shortest round-trip decimals read back as the
    doubles that were written."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in f]
    return {name: np.array([float(r[i]) if r[i] != "" else np.nan for r in rows]) for i, name in enumerate(header)}


def assert_bit_identical(a, b, name=""):
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    assert a.shape == b.shape, name
    # Same bits, NaN where both are empty: compare the IEEE representations.
    same = (a.view(np.int64) == b.view(np.int64)) | (np.isnan(a) & np.isnan(b))
    assert same.all(), f"{name}: first difference at row {np.argmin(same)}: {a[~same][:3]} vs {b[~same][:3]}"


@pytest.fixture
def short_scene_file(tmp_path):
    """Fig. 5.4b (one obstacle, realistic steering) cut to 6 s, written as a
    file that both the binary and the module load, so that the two runs
    share their scene down to its source path."""
    scene = trike.Scene.load(scene_path("fig5_4b.toml"))
    scene.set("simulation.duration_s", 6.0)
    path = tmp_path / "short.toml"
    path.write_text(scene.to_toml())
    return str(path)
