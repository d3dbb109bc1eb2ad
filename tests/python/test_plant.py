"""Stepping a plant from Python, period by period."""

import numpy as np
import pytest

import trike
from conftest import MINIMAL_SCENE, assert_bit_identical


@pytest.mark.parametrize("plant", ["thesis", "exact", "bullet"])
def test_trikes_controller_stepped_from_python_is_trike_run(plant, short_scene_file):
    # The runner's loop written in Python (state, sense, controller, advance)
    # gives the run's states bit for bit: the plugin path is the same code.
    scene = trike.Scene.load(short_scene_file)
    reference = trike.run(scene, plant).trajectory
    p = trike.Plant(scene, plant)
    controller = trike.Controller(scene)
    xs, steer = [], []
    for _ in range(100):
        state = p.state()
        xs.append(state.position_m[0])
        steer.append(state.steer_rad)
        p.advance(controller.update(state, p.sense()))
    assert_bit_identical(xs, reference["x_m"][:100])
    assert_bit_identical(steer, reference["steer_rad"][:100])
    assert p.steps == 100 and p.t_s == pytest.approx(1.0)


def test_own_controller_open_loop():
    # A researcher's own law: constant torque, wheel straight. On the exact
    # plant the speed after t is tau t / (r_w1 M_eff) (README's closed form),
    # so it grows linearly: check linearity rather than the constant.
    scene = trike.Scene.from_toml(MINIMAL_SCENE)
    p = trike.Plant(scene, "exact")
    speeds = []
    for _ in range(200):
        report = p.advance(drive_torque_Nm=0.5, steer_cmd_rad=0.0)
        speeds.append(np.hypot(*p.state().velocity_mps))
    assert report.applied_drive_torque_Nm == 0.5
    v = np.array(speeds)
    # Uniform acceleration from rest: v(2 s) = 2 v(1 s), to the RK4 step's round-off.
    assert v[199] == pytest.approx(2 * v[99], rel=1e-9)


def test_bullet_step_reports_contact():
    scene = trike.Scene.from_toml(MINIMAL_SCENE)
    p = trike.Plant(scene, "bullet")
    report = p.advance(0.2, 0.1)
    assert report.forces is not None and report.contact is not None and report.energy is None
    # The wheels carry the weight: every normal force is positive.
    assert all(n > 0 for n in report.contact.normal_force_N)


@pytest.mark.parametrize("plant", ["thesis", "exact", "bullet"])
def test_non_finite_actuation_raises_numerical_fault(plant):
    # A plant refuses to go on from a non-finite state or input: the run's
    # "diverged" outcome is, when stepping by hand, trike.NumericalFault.
    p = trike.Plant(trike.Scene.from_toml(MINIMAL_SCENE), plant)
    with pytest.raises(trike.NumericalFault, match=plant if plant != "thesis" else "thesis loop"):
        for _ in range(5):
            p.advance(float("nan"), 0.0)
    assert issubclass(trike.NumericalFault, RuntimeError)
