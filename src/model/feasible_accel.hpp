#pragma once
// The accelerations of the CM that the rolling constraints allow, and the
// split of a commanded CM acceleration into its feasible part and the rest.
//
// Derivation (from the constrained model of reference_dynamics.hpp, which
// follows eqs. 3.25, 3.30, 3.31): with the front rolling speed u = r_w1 omega_1
// and the steering angle delta, the CM velocity in body axes and the yaw rate are
//   v_body = u e(delta),  e = (cos delta, (c/b) sin delta),  theta-dot = u sin(delta) / b.
// The CM acceleration a (inertial, expressed in body axes: the sense in which
// Blocks B and C, eqs. 3.39-3.40, and the exact plant read a; see ERRATA.md
// R4) is the derivative of the body components plus the frame's rotation:
//   a = d/dt v_body + theta-dot k x v_body
//     = u-dot e + a0,
//   a0 = (-u delta-dot sin delta - (c/b^2) u^2 sin^2 delta,
//          (c/b) u delta-dot cos delta + u^2 sin delta cos delta / b).
// With delta-dot given (realistic steering: the servo's state, not a control
// input over one instant), u-dot is the only free quantity, so the feasible
// accelerations form the line a0 + u-dot e. This is the matrix of
// reference_inverse_dynamics_from_accel (a in terms of u-dot, delta-dot) read
// column by column.
//
// The feasible part of a command a_cmd is its least-squares projection onto
// the line: u-dot* = e . (a_cmd - a0) / |e|^2, a_feasible = a0 + u-dot* e; the
// infeasible remainder a_cmd - a_feasible is normal to e. |e|^2 =
// cos^2 delta + (c/b)^2 sin^2 delta >= (c/b)^2 > 0, so the projection always exists.

#include "model/planar_state.hpp"
#include "model/sin_cos.hpp"
#include "model/tricycle_params.hpp"

namespace trike {

struct FeasibleAccelLine {
  Vec2 offset_mps2 = Vec2::Zero();  // a0, body axes, m/s^2
  Vec2 direction = Vec2(1.0, 0.0);  // e, body axes: CM acceleration per unit u-dot (dimensionless)
};

// The line at steering angle delta, steering rate delta-dot and rolling speed u.
FeasibleAccelLine feasible_accel_line(const TricycleParams& p, double steer_rad, double steer_rate_radps,
                                      double rolling_speed_mps);

// The rolling speed u that best explains a measured body-frame CM velocity at
// steering angle delta: the least-squares u of v_body = u e(delta). Equals
// r_w1 omega_1 when the velocity satisfies the rolling constraints (exact and
// thesis plants); on an engine it discards the small slip velocity normal to e.
double rolling_speed_from_velocity(const TricycleParams& p, double steer_rad, const Vec2& body_velocity_mps);

// The same two with delta's sine and cosine taken once by the caller (the
// controller evaluates both, and Block B, at the measured delta).
FeasibleAccelLine feasible_accel_line(const TricycleParams& p, const SinCos& steer, double steer_rate_radps,
                                      double rolling_speed_mps);
double rolling_speed_from_velocity(const TricycleParams& p, const SinCos& steer, const Vec2& body_velocity_mps);

// The line at a measured planar state (u from its velocity, as above).
FeasibleAccelLine feasible_accel_line(const TricycleParams& p, const PlanarState& measured);

struct AccelSplit {
  double rolling_accel_mps2 = 0.0;         // u-dot* of the projection
  Vec2 feasible_body_mps2 = Vec2::Zero();  // a0 + u-dot* e
  Vec2 infeasible_body_mps2 = Vec2::Zero();  // a_cmd - feasible, normal to e
};
AccelSplit split_accel(const FeasibleAccelLine& line, const Vec2& accel_cmd_body_mps2);

}  // namespace trike
