#pragma once
// The front wheel's steering servo (Section 5.1 and TRAJ.C).
//
// ideal:     delta = delta_r at every instant (the thesis's J_w1 = 0,
//            "K_s = 1 and B_s = 0" case of Fig. 5.1a).
// realistic: a PD servo on the steering inertia J_w1,
//              J_w1 delta-ddot = k_s (delta_r - delta) - b_s delta-dot,
//            with b_s = 5 sqrt(k_s J_w1) as in TRAJ.C (damping ratio 2.5).

#include <cmath>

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

}  // namespace trike
