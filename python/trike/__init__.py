"""trike: B. Kim's 1992 tricycle controller and model, on the thesis loop, an
exact plant and Bullet.

    import trike
    scene = trike.Scene.load("scenes/fig5_4b.toml")
    scene.set("controller.stiffness_N_per_m", 2.0)
    run = trike.run(scene, plant="exact")
    print(run.summary["outcome"], run.trajectory["x_m"][-1])

Scenes, runs, their trajectories (trajectory.csv's columns as NumPy arrays)
and summaries (summary.json as a dict) come from the same C++ code as the
``trike`` command. Bad input raises :class:`InputError` (a ``ValueError``)
with the command's ``file:line:col: key: what was expected`` message.
"""

import numpy as _np

from ._trike import (  # noqa: F401
    Actuation,
    BlockBResult,
    BlockCResult,
    BodyTwist,
    Controller,
    ControlOutput,
    InputError,
    NumericalFault,
    Plant,
    Robot,
    Run,
    Scene,
    SensedPoint,
    State,
    StepReport,
    WheelForces,
    WheelKinematics,
    compare,
    plant_names,
    run,
)
from . import _trike

__all__ = [
    "Actuation", "BlockBResult", "BlockCResult", "BodyTwist", "Controller", "ControlOutput", "InputError",
    "NumericalFault", "Plant", "Robot", "Run", "Scene", "SensedPoint", "State", "StepReport", "WheelForces",
    "WheelKinematics", "block_a", "block_b", "block_c", "block_d", "compare", "plant_names", "run",
]


def _scalars(args):
    return all(_np.ndim(a) == 0 for a in args)


def _many(function, robot, args):
    arrays = _np.broadcast_arrays(*[_np.asarray(a, dtype=_np.float64) for a in args])
    shape = arrays[0].shape
    out = function(robot, *[_np.ascontiguousarray(a).reshape(-1) for a in arrays])
    return {k: v.reshape(shape) for k, v in out.items()}


def block_a(robot, v_x_mps, v_y_mps):
    """Block A, inverse kinematics (eqs. 3.34-3.38): body-frame CM velocity ->
    wheel rates, yaw rate and steering angle.

    Scalars give a :class:`WheelKinematics`; arrays (broadcast together) give a
    dict of arrays ``omega1_radps, omega2_radps, omega3_radps, yaw_rate_radps,
    steer_rad``.
    """
    if _scalars((v_x_mps, v_y_mps)):
        return _trike._block_a(robot, float(v_x_mps), float(v_y_mps))
    return _many(_trike._block_a_many, robot, (v_x_mps, v_y_mps))


def block_b(robot, accel_x_mps2, accel_y_mps2, omega2_radps, yaw_rate_radps, steer_rad,
            external_force_N=0.0, external_angle_rad=0.0):
    """Block B, the thesis's inverse dynamics (eqs. 3.56-3.58 with the row
    corrections of src/model/ERRATA.md): commanded body-frame CM acceleration
    a_x, a_y, left rear wheel rate, yaw rate and steering angle -> drive torque
    tau_1 and the wheel forces F, G. ``external_force_N`` and
    ``external_angle_rad`` are Appendix B's contact force F_ext at the frame's
    tip and its angle alpha from body x (ERRATA E13); zero is free motion.

    Scalars give a :class:`BlockBResult`; arrays (broadcast together) give a
    dict of arrays ``drive_torque_Nm``, ``Fx1_N`` ... ``Gy3_N`` (trajectory.csv's
    names) and ``solved`` (bool).
    """
    args = (accel_x_mps2, accel_y_mps2, omega2_radps, yaw_rate_radps, steer_rad, external_force_N,
            external_angle_rad)
    if _scalars(args):
        return _trike._block_b(robot, *map(float, args))
    return _many(_trike._block_b_many, robot, args)


_FORCE_NAMES = ("Fx1_N", "Fy1_N", "Fx2_N", "Fy2_N", "Fx3_N", "Fy3_N",
                "Gx1_N", "Gy1_N", "Gx2_N", "Gy2_N", "Gx3_N", "Gy3_N")


def block_c(robot, drive_torque_Nm, forces, steer_rad, external_force_N=0.0, external_angle_rad=0.0):
    """Block C, the thesis's forward dynamics (eqs. 3.46-3.54): drive torque,
    wheel forces, steering angle and contact force (as block_b) -> frame and
    wheel accelerations.

    With a :class:`WheelForces` and scalars it gives a :class:`BlockCResult`;
    with ``forces`` a dict of arrays named ``Fx1_N`` ... ``Gy3_N`` (block_b's
    output) it gives a dict of arrays ``accel_x_mps2, accel_y_mps2,
    yaw_accel_radps2, omega1_dot_radps2, omega2_dot_radps2, omega3_dot_radps2``.
    """
    if isinstance(forces, WheelForces):
        return _trike._block_c(robot, float(drive_torque_Nm), forces, float(steer_rad), float(external_force_N),
                               float(external_angle_rad))
    columns = [forces[n] for n in _FORCE_NAMES]
    inputs = [drive_torque_Nm, steer_rad, external_force_N, external_angle_rad] + columns
    arrays = _np.broadcast_arrays(*[_np.asarray(a, dtype=_np.float64) for a in inputs])
    shape = arrays[0].shape
    flat = [_np.ascontiguousarray(a).reshape(-1) for a in arrays]
    out = _trike._block_c_many(robot, flat[0], dict(zip(_FORCE_NAMES, flat[4:])), flat[1], flat[2], flat[3])
    return {k: v.reshape(shape) for k, v in out.items()}


def block_d(robot, omega1_radps, omega2_radps, omega3_radps, steer_rad):
    """Block D, forward kinematics as printed (yaw rate from the rear wheels,
    v_x, v_y from the front wheel; eqs. 3.25, 3.26).

    Scalars give a :class:`BodyTwist`; arrays give a dict of arrays
    ``v_x_mps, v_y_mps, yaw_rate_radps`` (body frame).
    """
    args = (omega1_radps, omega2_radps, omega3_radps, steer_rad)
    if _scalars(args):
        return _trike._block_d(robot, *map(float, args))
    return _many(_trike._block_d_many, robot, args)
