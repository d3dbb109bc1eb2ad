#pragma once
// Which law turns the resolved CM acceleration into the actuators, and its
// settings (scene keys controller.law, speed_floor_mps, steer_limit_rad,
// creep_accel_mps2, block_b_accel; scenes/README.md).
//
// thesis     Fig. 3.5 as the thesis ports it (thesis_controller.hpp): Block A
//            steers from v + a dt_c, Block B drives with the command a.
// curvature  the same impedance and repulsion at the CM, from the measured
//            velocity (no a dt_c carry), reaching the actuators through the
//            accelerations the rolling constraints allow
//            (model/feasible_accel.hpp): the lateral part of a becomes the
//            curvature delta_r = atan(b a_y / v_x^2) (steady turning: a_y =
//            theta-dot v_x = v_x^2 tan(delta) / b, from eqs. 3.25 and 3.30),
//            the part along the rolling direction e becomes u-dot, and Block B
//            is fed the feasible acceleration a0 + u-dot e. This is the
//            "Cartesian force rescaling" the thesis proposes for motion
//            constraints (Ch. VI) in its simplest form: only omega and delta
//            are controlled (Ch. IV), so the command is split between them.

#include <limits>

namespace trike {

enum class ControlLaw { Thesis, Curvature };

// What the thesis law's Block B is given.
enum class BlockBAccel {
  Command,   // the impedance command a (the thesis; default)
  Feasible,  // its projection onto the feasible line at the measured state
};

// What the controller does when the drive's torque limit
// (robot.max_drive_torque_Nm) is below Block B's tau_1 (controller.saturation;
// controller/force_rescaling.hpp).
enum class ForceSaturation {
  Clip,            // the plant clips; the controller does not know (default)
  Rescale,                // shrink the whole command by one factor
  RescaleRepulsionFirst,  // shrink the attraction first, the repulsion only if it alone does not fit
};

inline const char* to_string(ForceSaturation s) {
  return s == ForceSaturation::Clip ? "clip" : s == ForceSaturation::Rescale ? "rescale" : "rescale_repulsion_first";
}

struct ControlLawParams {
  ControlLaw law = ControlLaw::Thesis;
  double speed_floor_mps = 0.1;     // v_min: floor of v_x^2 in delta_r; below it the creep acts
  double steer_limit_rad = 1.0;     // delta_max: |delta_r| <= delta_max, in (0, pi/2)
  double creep_accel_mps2 = 0.05;   // least u-dot below v_min while the command is not negligible
  BlockBAccel block_b_accel = BlockBAccel::Command;  // thesis law only
  ForceSaturation saturation = ForceSaturation::Clip;
  // The drive limit the rescaling fits tau_1 to (the scene's
  // robot.max_drive_torque_Nm; the plant applies the same limit), N m.
  double max_drive_torque_Nm = std::numeric_limits<double>::infinity();
};

// A command below this is "negligible" for the creep (the goal tolerance of
// 0.1 m alone gives K/m 0.1 = 7.5e-3 m/s^2 at the thesis's gains), m/s^2.
inline constexpr double kNegligibleAccel_mps2 = 1e-4;

}  // namespace trike
