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

namespace trike {

enum class ControlLaw { Thesis, Curvature };

// What the thesis law's Block B is given.
enum class BlockBAccel {
  Command,   // the impedance command a (the thesis; default)
  Feasible,  // its projection onto the feasible line at the measured state
};

struct ControlLawParams {
  ControlLaw law = ControlLaw::Thesis;
  double speed_floor_mps = 0.1;     // v_min: floor of v_x^2 in delta_r; below it the creep acts
  double steer_limit_rad = 1.0;     // delta_max: |delta_r| <= delta_max, in (0, pi/2)
  double creep_accel_mps2 = 0.05;   // least u-dot below v_min while the command is not negligible
  BlockBAccel block_b_accel = BlockBAccel::Command;  // thesis law only
};

// A command below this is "negligible" for the creep (the goal tolerance of
// 0.1 m alone gives K/m 0.1 = 7.5e-3 m/s^2 at the thesis's gains), m/s^2.
inline constexpr double kNegligibleAccel_mps2 = 1e-4;

}  // namespace trike
