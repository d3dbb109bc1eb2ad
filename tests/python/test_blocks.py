"""The model blocks A-D on single states and vectorised over arrays."""

import numpy as np
import pytest

import trike
from conftest import assert_bit_identical, scene_path

FORCES = ("Fx1_N", "Fy1_N", "Fx2_N", "Fy2_N", "Fx3_N", "Fy3_N", "Gx1_N", "Gy1_N", "Gx2_N", "Gy2_N", "Gx3_N", "Gy3_N")


@pytest.fixture
def robot():
    return trike.Scene.load(scene_path("fig5_4b.toml")).robot


@pytest.fixture
def states():
    rng = np.random.default_rng(7)
    n = 200
    return dict(accel_x_mps2=rng.uniform(-1, 1, n), accel_y_mps2=rng.uniform(-1, 1, n),
                omega2_radps=rng.uniform(-5, 5, n), yaw_rate_radps=rng.uniform(-1, 1, n),
                steer_rad=rng.uniform(-1.2, 1.2, n))


def test_block_b_vectorised_equals_scalar(robot, states):
    many = trike.block_b(robot, **states)
    for k in range(len(states["steer_rad"])):
        one = trike.block_b(robot, *(float(v[k]) for v in states.values()))
        assert isinstance(one, trike.BlockBResult)
        assert many["solved"][k] == one.solved
        assert_bit_identical(many["drive_torque_Nm"][k], one.drive_torque_Nm)
        f = one.forces
        scalar = [c for w in range(3) for c in f.reaction_N[w]] + [c for w in range(3) for c in f.friction_N[w]]
        assert_bit_identical([many[n][k] for n in FORCES], scalar)


def test_block_b_broadcasts(robot):
    out = trike.block_b(robot, np.linspace(0, 1, 6).reshape(2, 3), 0.0, 1.0, 0.0, 0.1)
    assert out["drive_torque_Nm"].shape == (2, 3) and out["Gy3_N"].shape == (2, 3)
    one = trike.block_b(robot, 0.4, 0.0, 1.0, 0.0, 0.1)
    assert_bit_identical(out["drive_torque_Nm"][0, 2], trike.block_b(robot, 0.4, 0.0, 1.0, 0.0, 0.1).drive_torque_Nm)
    assert one.solved


def test_block_c_undoes_block_b(robot, states):
    # Block B solves eq. 3.56 for F so that eqs. 3.46-3.47 (Block C's frame
    # part) give the commanded a_x, a_y back: a second formulation of the same
    # equations. 1e-9 m/s^2 allows the 5x5 solve's round-off at accelerations
    # of order 1 m/s^2 and forces of order 10 N.
    b = trike.block_b(robot, **states)
    ok = b["solved"]
    c = trike.block_c(robot, b["drive_torque_Nm"], b, states["steer_rad"])
    np.testing.assert_allclose(c["accel_x_mps2"][ok], states["accel_x_mps2"][ok], atol=1e-9)
    np.testing.assert_allclose(c["accel_y_mps2"][ok], states["accel_y_mps2"][ok], atol=1e-9)
    # Scalar Block C on one state, against the vectorised one.
    one_b = trike.block_b(robot, *(float(v[3]) for v in states.values()))
    one_c = trike.block_c(robot, one_b.drive_torque_Nm, one_b.forces, float(states["steer_rad"][3]))
    assert_bit_identical(one_c.accel_body_mps2, [c["accel_x_mps2"][3], c["accel_y_mps2"][3]])
    assert_bit_identical(one_c.yaw_accel_radps2, c["yaw_accel_radps2"][3])


def test_block_d_undoes_block_a(robot):
    # Block A's wheel rates and steering angle for a body velocity, fed to
    # Block D, give the velocity back where the rolling constraints allow it
    # (v_x > 0); 1e-12 m/s is round-off of the trigonometry at 1 m/s.
    v_x = np.linspace(0.1, 1.0, 10)
    v_y = np.linspace(-0.3, 0.3, 10)
    a = trike.block_a(robot, v_x, v_y)
    d = trike.block_d(robot, a["omega1_radps"], a["omega2_radps"], a["omega3_radps"], a["steer_rad"])
    np.testing.assert_allclose(d["v_x_mps"], v_x, atol=1e-12)
    np.testing.assert_allclose(d["v_y_mps"], v_y, atol=1e-12)
    one = trike.block_a(robot, 0.5, 0.1)
    assert isinstance(one, trike.WheelKinematics)
    twist = trike.block_d(robot, one.omega1_radps, one.omega2_radps, one.omega3_radps, one.steer_rad)
    assert twist.velocity_mps == pytest.approx([0.5, 0.1], abs=1e-12)


def test_blocks_b_and_c_with_a_contact_force(robot, states):
    # Appendix B's F_ext at the frame's tip: Block C, given the same force,
    # still undoes Block B (same 1e-9 m/s^2 as above), and the vectorised
    # Block B equals the scalar one under contact too.
    n = len(states["steer_rad"])
    f_ext = np.linspace(0.0, 5.0, n)
    alpha = np.linspace(-1.0, 1.0, n)
    b = trike.block_b(robot, **states, external_force_N=f_ext, external_angle_rad=alpha)
    ok = b["solved"]
    c = trike.block_c(robot, b["drive_torque_Nm"], b, states["steer_rad"], f_ext, alpha)
    np.testing.assert_allclose(c["accel_x_mps2"][ok], states["accel_x_mps2"][ok], atol=1e-9)
    np.testing.assert_allclose(c["accel_y_mps2"][ok], states["accel_y_mps2"][ok], atol=1e-9)
    free = trike.block_b(robot, **states)
    assert not np.array_equal(free["drive_torque_Nm"][ok], b["drive_torque_Nm"][ok])  # the force matters
    k = n - 1
    one = trike.block_b(robot, *(float(v[k]) for v in states.values()), float(f_ext[k]), float(alpha[k]))
    assert_bit_identical(b["drive_torque_Nm"][k], one.drive_torque_Nm)
