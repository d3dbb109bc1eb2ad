#pragma once
// Repulsive virtual spring and damper from an obstacle point, eqs. 4.2-4.7.
//
//   F_r = K_r (r_b - R_mb)^2 n - B_r R-dot_m     for R_mb < r_b
//   F_r = 0                                      for R_mb >= r_b
//
// with B the sensed obstacle surface point, n the unit vector from B to the
// robot's CM M, R_mb = |M - B|. The printed eqs. 4.3/4.4 take T_mb = T_b - T_m
// (toward the obstacle); OBSK.C uses M - B, which repels: see ERRATA.md. The
// spring term is zero and has zero slope at R_mb = r_b; the damping term of
// eq. 4.6 switches on at r_b as in the thesis.

#include <vector>

#include "model/obstacle_sensor.hpp"
#include "model/planar_state.hpp"

namespace trike {

enum class RepulsionMode { Nearest, Sum };

struct RepulsionParams {
  double stiffness_N_per_m2 = 10.0;   // K_r: force per squared intrusion
  double damping_Ns_per_m = 0.0;      // B_r
  double influence_radius_m = 2.0;    // r_b, measured from the obstacle surface
  RepulsionMode mode = RepulsionMode::Nearest;
};

// Repulsive force on the CM, N, world frame (eq. 4.6 form).
Vec2 repulsive_force(const RepulsionParams& p, const Vec2& robot_position_m, const Vec2& robot_velocity_mps,
                     const SensedPoint& obstacle_point);

// Total repulsive force from a set of sensed points: the nearest one only
// (MULobskb.C) or the sum over all of them.
Vec2 total_repulsive_force(const RepulsionParams& p, const Vec2& robot_position_m, const Vec2& robot_velocity_mps,
                           const std::vector<SensedPoint>& points);

}  // namespace trike
