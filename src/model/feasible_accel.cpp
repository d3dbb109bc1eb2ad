#include "model/feasible_accel.hpp"

#include <cmath>

namespace trike {

namespace {
Vec2 rolling_direction(const TricycleParams& p, const SinCos& steer) {
  const double c_over_b = p.rear_axle_to_cm_m / p.wheelbase_m;
  return Vec2(steer.cos, c_over_b * steer.sin);
}
}  // namespace

FeasibleAccelLine feasible_accel_line(const TricycleParams& p, const SinCos& steer, double steer_rate_radps,
                                      double rolling_speed_mps) {
  const double b = p.wheelbase_m, c = p.rear_axle_to_cm_m;
  const double sd = steer.sin, cd = steer.cos;
  const double u = rolling_speed_mps, dd = steer_rate_radps;
  FeasibleAccelLine line;
  line.direction = rolling_direction(p, steer);
  line.offset_mps2 = Vec2(-u * dd * sd - (c / (b * b)) * u * u * sd * sd, (c / b) * u * dd * cd + u * u * sd * cd / b);
  return line;
}

FeasibleAccelLine feasible_accel_line(const TricycleParams& p, double steer_rad, double steer_rate_radps,
                                      double rolling_speed_mps) {
  return feasible_accel_line(p, SinCos(steer_rad), steer_rate_radps, rolling_speed_mps);
}

double rolling_speed_from_velocity(const TricycleParams& p, const SinCos& steer, const Vec2& body_velocity_mps) {
  const Vec2 e = rolling_direction(p, steer);
  return e.dot(body_velocity_mps) / e.squaredNorm();
}

double rolling_speed_from_velocity(const TricycleParams& p, double steer_rad, const Vec2& body_velocity_mps) {
  return rolling_speed_from_velocity(p, SinCos(steer_rad), body_velocity_mps);
}

FeasibleAccelLine feasible_accel_line(const TricycleParams& p, const PlanarState& measured) {
  const double u = rolling_speed_from_velocity(p, measured.steer_rad, measured.body_velocity_mps());
  return feasible_accel_line(p, measured.steer_rad, measured.steer_rate_radps, u);
}

AccelSplit split_accel(const FeasibleAccelLine& line, const Vec2& accel_cmd_body_mps2) {
  AccelSplit s;
  const Vec2& e = line.direction;
  s.rolling_accel_mps2 = e.dot(accel_cmd_body_mps2 - line.offset_mps2) / e.squaredNorm();
  s.feasible_body_mps2 = line.offset_mps2 + s.rolling_accel_mps2 * e;
  s.infeasible_body_mps2 = accel_cmd_body_mps2 - s.feasible_body_mps2;
  return s;
}

}  // namespace trike
