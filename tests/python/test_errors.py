"""Bad input raises trike.InputError (a ValueError) with the binary's message."""

import pytest

import trike
from conftest import MINIMAL_SCENE, run_cli, scene_path


def cli_message(path):
    p = run_cli("run", str(path), "--plant", "thesis", "--out", "/nonexistent-never-written", check=False)
    assert p.returncode == 2
    return p.stderr.strip()


@pytest.mark.parametrize("text", [
    "[controller]\nstiffness_N_per_m = -1.0\n",       # out of range
    "[controler]\nstiffness_N_per_m = 1.0\n",         # misspelt table: did you mean
    "[[obstacles]]\ncenter_m = [3.0]\nradius_m = 1\n",  # wrong shape
    "name = \n",                                      # TOML syntax
])
def test_load_errors_carry_the_binary_message(tmp_path, text):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(trike.InputError) as e:
        trike.Scene.load(str(path))
    assert str(path) + ":" in str(e.value)  # file:line:col
    assert str(e.value) in cli_message(path)


def test_from_toml_names_the_source():
    with pytest.raises(ValueError, match=r"^mine\.toml:7:21: controller\.stiffness_N_per_m: "):
        trike.Scene.from_toml(MINIMAL_SCENE + "[controller]\nstiffness_N_per_m = -1.0\n", "mine.toml")


def test_set_errors_name_the_scene_and_key_and_leave_it_unchanged():
    path = scene_path("fig5_4b.toml")
    scene = trike.Scene.load(path)
    before = scene.to_toml()
    with pytest.raises(trike.InputError, match=r"controller\.stiffness_N_per_m: expected a finite gain >= 0, got -1"):
        scene.set("controller.stiffness_N_per_m", -1.0)
    with pytest.raises(trike.InputError, match="did you mean 'stiffness_N_per_m'"):
        scene.set("controller.stifness_N_per_m", 1.0)
    with pytest.raises(trike.InputError, match=r"obstacles\[3\]"):
        scene.set("obstacles[3].radius_m", 1.0)
    with pytest.raises(trike.InputError) as e:
        scene.set("goal.position_m", "far")
    assert str(e.value).startswith(path + ": goal.position_m")
    with pytest.raises(TypeError):
        scene.set("goal.tolerance_m", object())
    with pytest.raises(trike.InputError, match=r"bullet\.solver: expected one of pgs, mlcp_dantzig, mlcp_lemke"):
        scene.set("bullet.solver", "lemke")
    assert scene.to_toml() == before
    scene.set("bullet.solver", "mlcp_dantzig")
    assert scene.get("bullet.solver") == "mlcp_dantzig"


def test_unknown_plant_and_key():
    scene = trike.Scene.load(scene_path("fig5_1a.toml"))
    with pytest.raises(trike.InputError, match="unknown plant 'mujoco'"):
        trike.run(scene, "mujoco")
    with pytest.raises(trike.InputError, match="not a key"):
        scene.get("controller.nope")
