#pragma once
// The front wheel's steering servo (Section 5.1 and TRAJ.C).
//
// ideal:     delta = delta_r at every instant (the thesis's J_w1 = 0,
//            "K_s = 1 and B_s = 0" case of Fig. 5.1a).
// realistic: a PD servo on the steering inertia J_w1,
//              J_w1 delta-ddot = k_s (delta_r - delta) - b_s delta-dot,
//            with b_s = 5 sqrt(k_s J_w1) as in TRAJ.C (damping ratio 2.5).

#include <cmath>

#include "model/angle.hpp"

namespace trike {

enum class SteeringMode { Ideal, Realistic };

struct SteeringServoParams {
  SteeringMode mode = SteeringMode::Realistic;
  double stiffness_Nm_per_rad = 1.0;  // k_s
  double damping_factor = 5.0;        // b_s = damping_factor * sqrt(k_s J_w1), TRAJ.C: 5

  double damping_Nms_per_rad(double steer_inertia_kgm2) const {
    return damping_factor * std::sqrt(stiffness_Nm_per_rad * steer_inertia_kgm2);
  }
  // Steering torque tau_s of the realistic servo about the steering axis, N m.
  double torque_Nm(double steer_cmd_rad, double steer_rad, double steer_rate_radps, double steer_inertia_kgm2) const {
    return stiffness_Nm_per_rad * (steer_cmd_rad - steer_rad) - damping_Nms_per_rad(steer_inertia_kgm2) * steer_rate_radps;
  }
};

// The ideal servo's set point over one control period: a linear ramp from the
// previous set point to the new command, taken the short way round (a command
// 2 pi away is the same wheel direction; Block A's atan2 jumps by 2 pi where
// the velocity points straight back, ERRATA L10). The exact plant prescribes
// delta(t) along it; the Bullet plant's joint motor tracks it step by step.
struct IdealSteerRamp {
  double from_rad = 0.0;
  double to_rad = 0.0;  // from_rad + the short-way difference to the command

  static IdealSteerRamp toward(double from_rad, double steer_cmd_rad) {
    return {from_rad, from_rad + wrap_to_pi(steer_cmd_rad - from_rad)};
  }
  double rate_radps(double dt_s) const { return (to_rad - from_rad) / dt_s; }
  // The set point after `step` of `steps` equal sub-steps of the period.
  double at_step(int step, int steps) const { return from_rad + (to_rad - from_rad) * step / steps; }
};

}  // namespace trike
