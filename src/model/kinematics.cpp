#include "model/kinematics.hpp"

#include <cmath>

namespace trike {

WheelKinematics inverse_kinematics(const TricycleParams& p, const Vec2& v) {
  const double b = p.wheelbase_m, c = p.rear_axle_to_cm_m, half_l = p.half_track_m();
  WheelKinematics k;
  k.yaw_rate_radps = v.y() / c;                                               // eq. 3.37
  k.omega2_radps = (v.x() - half_l * k.yaw_rate_radps) / p.rear_wheel_radius_m;  // eq. 3.35
  k.omega3_radps = (v.x() + half_l * k.yaw_rate_radps) / p.rear_wheel_radius_m;  // eq. 3.36
  const double front_lateral = v.y() + p.cm_to_front_m() * k.yaw_rate_radps;  // = v_y b / c
  k.omega1_radps = std::hypot(v.x(), front_lateral) / p.front_wheel_radius_m;  // eq. 3.38
  // eq. 3.34 in TRAJ.C's four-quadrant form; delta = 0 at standstill as TRAJ.C.
  k.steer_rad = (v.x() == 0.0 && v.y() == 0.0) ? 0.0 : std::atan2(v.y() * b, v.x() * c);
  return k;
}

BodyTwist forward_kinematics_front(const TricycleParams& p, double omega1_radps, double steer_rad) {
  const double rolling_mps = p.front_wheel_radius_m * omega1_radps;
  BodyTwist t;
  t.yaw_rate_radps = rolling_mps * std::sin(steer_rad) / p.wheelbase_m;  // eq. 3.30
  t.velocity_mps = Vec2(rolling_mps * std::cos(steer_rad),                // eq. 3.25
                        p.rear_axle_to_cm_m * t.yaw_rate_radps);          // eqs. 3.28, 3.31
  return t;
}

BodyTwist forward_kinematics_block_d(const TricycleParams& p, double omega1_radps, double omega2_radps,
                                     double omega3_radps, double steer_rad) {
  return forward_kinematics_block_d_sincos(p, omega1_radps, omega2_radps, omega3_radps, SinCos(steer_rad));
}

BodyTwist forward_kinematics_block_d_sincos(const TricycleParams& p, double omega1_radps, double omega2_radps,
                                            double omega3_radps, const SinCos& steer) {
  const double r1 = p.front_wheel_radius_m, r = p.rear_wheel_radius_m;
  BodyTwist t;
  t.yaw_rate_radps = (r * omega3_radps - r * omega2_radps) / p.track_width_m;  // Block D
  t.velocity_mps = Vec2(r1 * omega1_radps * steer.cos,                         // eq. 3.25
                        r1 * omega1_radps * steer.sin - p.cm_to_front_m() * t.yaw_rate_radps);  // eq. 3.26
  return t;
}

std::array<double, 2> rear_wheel_rates(const TricycleParams& p, const BodyTwist& t) {
  const double half_l = p.half_track_m(), r = p.rear_wheel_radius_m;
  return {(t.velocity_mps.x() - half_l * t.yaw_rate_radps) / r,   // eq. 3.32
          (t.velocity_mps.x() + half_l * t.yaw_rate_radps) / r};  // eq. 3.33
}

}  // namespace trike
