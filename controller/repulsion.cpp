#include "controller/repulsion.hpp"

namespace trike {

Vec2 repulsive_force(const RepulsionParams& p, const Vec2& robot_position_m, const Vec2& robot_velocity_mps,
                     const SensedPoint& obstacle_point) {
  const Vec2 away = robot_position_m - obstacle_point.point_m;  // from B to M (OBSK.C: xm - xb)
  const double distance = away.norm();                          // R_mb
  if (!(distance < p.influence_radius_m)) return Vec2::Zero();  // eq. 4.2, second line
  const double intrusion = p.influence_radius_m - distance;
  // Eqs. 4.3/4.4 (spring) and 4.6/4.7 (damper). At distance 0 the direction
  // is undefined; the spring term is then dropped (the robot is on the surface).
  const Vec2 spring = distance > 0.0 ? Vec2(p.stiffness_N_per_m2 * intrusion * intrusion * away / distance) : Vec2::Zero();
  return spring - p.damping_Ns_per_m * robot_velocity_mps;
}

Vec2 total_repulsive_force(const RepulsionParams& p, const Vec2& robot_position_m, const Vec2& robot_velocity_mps,
                           const std::vector<SensedPoint>& points) {
  if (points.empty()) return Vec2::Zero();
  if (p.mode == RepulsionMode::Sum) {
    Vec2 total = Vec2::Zero();
    for (const auto& pt : points) total += repulsive_force(p, robot_position_m, robot_velocity_mps, pt);
    return total;
  }
  return repulsive_force(p, robot_position_m, robot_velocity_mps, *nearest_point(points));
}

}  // namespace trike
