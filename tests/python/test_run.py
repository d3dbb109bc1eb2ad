"""trike.run against the trike binary on the same scene: the same trajectory
bit for bit, the same summary, the same files."""

import concurrent.futures
import json
import os

import numpy as np
import pytest

import trike
from conftest import assert_bit_identical, read_trajectory_csv, run_cli, scene_path


def test_import_and_plants():
    assert trike.plant_names() == ["thesis", "exact", "bullet"]
    assert issubclass(trike.InputError, ValueError)


@pytest.mark.parametrize("plant", ["thesis", "exact", "bullet"])
def test_run_matches_the_binary(plant, short_scene_file, tmp_path):
    out = tmp_path / "cli"
    run_cli("run", short_scene_file, "--plant", plant, "--out", str(out))
    csv = read_trajectory_csv(out / "trajectory.csv")

    run = trike.run(trike.Scene.load(short_scene_file), plant=plant)
    assert list(run.trajectory) == list(csv)  # same names, same order
    for name, column in csv.items():
        assert_bit_identical(run.trajectory[name], column, name)
    with open(out / "summary.json") as f:
        assert run.summary == json.load(f)

    # Run.write gives the binary's files byte for byte.
    mine = tmp_path / "py"
    run.write(str(mine))
    for f in ("trajectory.csv", "summary.json", "scene.toml"):
        assert (mine / f).read_bytes() == (out / f).read_bytes(), f


def test_run_after_set_matches_the_binary_on_the_set_scene(tmp_path):
    scene = trike.Scene.load(scene_path("fig5_1a.toml"))
    scene.set("controller.stiffness_N_per_m", 2.0)
    scene.set("simulation.duration_s", 4.0)
    assert scene.get("controller.stiffness_N_per_m") == 2.0
    path = tmp_path / "k2.toml"
    path.write_text(scene.to_toml())
    run_cli("run", str(path), "--plant", "exact", "--out", str(tmp_path / "cli"))
    csv = read_trajectory_csv(tmp_path / "cli" / "trajectory.csv")
    run = trike.run(scene, plant="exact")
    for name, column in csv.items():
        assert_bit_identical(run.trajectory[name], column, name)
    assert run.summary["settings"]["controller"]["stiffness_N_per_m"] == 2.0


def test_set_as_a_sweep_sets_it(tmp_path):
    # The same key and value through a one-run sweep and through Scene.set
    # resolve to the same scene (the batch renames its run, so names aside).
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f'base = "{scene_path("fig5_4b.toml")}"\n[axes]\n"obstacles[0].radius_m" = [1.25]\n'
                     '"controller.steering" = ["ideal"]\n')
    run_cli("batch", "--sweep", str(sweep), "--plants", "thesis", "--out", str(tmp_path / "b"), "--quiet",
            check=False)
    (run_dir,) = (tmp_path / "b" / "runs").iterdir()
    swept = trike.Scene.load(str(run_dir / "scene.toml"))
    scene = trike.Scene.load(scene_path("fig5_4b.toml"))
    scene.set("obstacles[0].radius_m", 1.25)
    scene.set("controller.steering", "ideal")

    def strip(text):  # names and comments aside, and [expect], which a sweep drops from its base
        lines, keep = [], True
        for line in text.splitlines():
            if line.startswith("["):
                keep = line != "[expect]"
            if keep and not line.startswith(("name", "#")):
                lines.append(line)
        return lines
    assert strip(scene.to_toml()) == strip(swept.to_toml())


def test_scene_get_copy_and_numpy_values():
    scene = trike.Scene.load(scene_path("fig5_4b.toml"))
    other = scene.copy()
    other.set("start.position_m", np.array([1.5, 1.0]))
    other.set("controller.stiffness_N_per_m", np.float64(1.75))
    assert other.get("start.position_m") == [1.5, 1.0]
    assert scene.get("start.position_m") != [1.5, 1.0]
    assert scene.get("robot.frame_mass_kg") == 20.0
    assert scene.get("robot.frame_yaw_inertia_kgm2") == pytest.approx(0.5 * 20.0 * (0.4 / 3.0) ** 2)  # derived, Appendix D
    assert isinstance(scene.robot, trike.Robot)


def test_actuator_limits_by_name(short_scene_file):
    scene = trike.Scene.load(short_scene_file)
    assert scene.get("robot.max_drive_torque_Nm") == float("inf")  # no key: no limit
    free = trike.run(scene, "exact").trajectory
    limit = 0.25 * float(np.max(np.abs(free["drive_torque_Nm"])))
    scene.set("robot.max_drive_torque_Nm", limit)
    assert scene.get("robot.max_drive_torque_Nm") == limit
    t = trike.run(scene, "exact").trajectory
    applied, asked = t["drive_torque_Nm"][:-1], t["drive_torque_cmd_Nm"][:-1]  # the last row is not applied
    assert np.all(np.abs(applied) <= limit)
    assert np.any(np.abs(asked) > limit)
    with pytest.raises(trike.InputError, match="robot.max_drive_torque_Nm"):
        scene.set("robot.max_drive_torque_Nm", -1.0)


def test_runs_in_threads_give_the_same_results(short_scene_file):
    # The GIL is released during a run: runs from a thread pool are
    # independent and give what a run alone gives.
    scene = trike.Scene.load(short_scene_file)
    alone = trike.run(scene, "exact").trajectory["x_m"]
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        runs = list(pool.map(lambda p: trike.run(scene, p), ["exact", "bullet", "exact"]))
    assert_bit_identical(runs[0].trajectory["x_m"], alone)
    assert_bit_identical(runs[2].trajectory["x_m"], alone)
    assert runs[1].plant == "bullet"


def test_compare_is_compare_json(short_scene_file, tmp_path):
    out = tmp_path / "cmp"
    run_cli("compare", short_scene_file, "--plants", "exact,bullet", "--no-figure", "--out", str(out))
    with open(out / "compare.json") as f:
        expected = json.load(f)
    assert trike.compare(trike.Scene.load(short_scene_file), ["exact", "bullet"]) == expected
    with pytest.raises(trike.InputError, match="listed twice"):
        trike.compare(trike.Scene.load(short_scene_file), ["exact", "exact"])


def test_example_sweep_stiffness(tmp_path):
    # The README's example script, on a small sweep: it runs, prints its table
    # and writes the PNG when matplotlib is there.
    import subprocess
    import sys
    from conftest import SOURCE_DIR
    out = tmp_path / "sweep.png"
    p = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "examples", "sweep_stiffness.py"),
                        "--scene", scene_path("fig5_1a.toml"), "--plants", "thesis", "--count", "3",
                        "--jobs", "2", "--out", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert p.stdout.count("reached") == 3
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        pytest.skip("matplotlib not installed: the example writes no figure")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_scene_pickles_for_process_pools():
    import pickle
    scene = trike.Scene.load(scene_path("fig5_4b.toml"))
    scene.set("controller.stiffness_N_per_m", 2.5)
    back = pickle.loads(pickle.dumps(scene))
    assert back.to_toml() == scene.to_toml()
    assert back.source_path == scene.source_path
    back.set("obstacles[0].radius_m", 1.5)  # still settable as a sweep axis
    assert back.get("obstacles[0].radius_m") == 1.5
