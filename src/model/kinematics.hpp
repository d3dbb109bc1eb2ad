#pragma once
// Blocks A (inverse kinematics) and D (forward kinematics) of Appendix B,
// from the no-slip velocity equations 3.22-3.38.

#include "model/planar_state.hpp"
#include "model/sin_cos.hpp"
#include "model/tricycle_params.hpp"

namespace trike {

// Block A output: wheel rates and steering angle that realise a CM velocity.
struct WheelKinematics {
  double omega1_radps = 0.0;    // front wheel rolling rate, eq. 3.38
  double omega2_radps = 0.0;    // left rear wheel, eq. 3.35
  double omega3_radps = 0.0;    // right rear wheel, eq. 3.36
  double yaw_rate_radps = 0.0;  // eq. 3.37: theta-dot = v_y / c
  double steer_rad = 0.0;       // eq. 3.34: delta = atan((v_y b)/(v_x c))
};

// Block A. `body_velocity_mps` is the CM velocity in the body frame. As in
// TRAJ.C's invkin(), delta uses the four-quadrant atan2(v_y b, v_x c), so a
// backward velocity turns the wheel round rather than reversing omega_1
// (omega_1 >= 0 from eq. 3.38); at standstill delta = 0 (see ERRATA.md).
WheelKinematics inverse_kinematics(const TricycleParams& p, const Vec2& body_velocity_mps);

// Body velocity and yaw rate of the rigid frame.
struct BodyTwist {
  Vec2 velocity_mps = Vec2::Zero();  // CM velocity, body frame
  double yaw_rate_radps = 0.0;
};

// Forward kinematics from the front wheel: eqs. 3.25, 3.30, 3.31 (v_y = c theta-dot).
BodyTwist forward_kinematics_front(const TricycleParams& p, double omega1_radps, double steer_rad);

// Block D as printed: theta-dot from the rear wheels (Block D, first line),
// then v_x, v_y from the front wheel (eqs. 3.25, 3.26), as TRAJ.C's forkin().
BodyTwist forward_kinematics_block_d(const TricycleParams& p, double omega1_radps, double omega2_radps,
                                     double omega3_radps, double steer_rad);
// The same with delta's sine and cosine taken once by the caller (the thesis
// loop evaluates Blocks B, C and D at one delta).
BodyTwist forward_kinematics_block_d_sincos(const TricycleParams& p, double omega1_radps, double omega2_radps,
                                            double omega3_radps, const SinCos& steer);

// Rear wheel rates implied by a twist (eqs. 3.32, 3.33).
std::array<double, 2> rear_wheel_rates(const TricycleParams& p, const BodyTwist& twist);

}  // namespace trike
