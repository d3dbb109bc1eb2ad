#include "runner/exact_sensor.hpp"

namespace trike {

SensedPoint closest_point_on_circle(const Obstacle& obstacle, const Vec2& position_m) {
  SensedPoint p;
  const Vec2 from_center = position_m - obstacle.center_m;
  const double distance_m = from_center.norm();
  if (distance_m <= obstacle.radius_m) {
    p.point_m = position_m;
    p.range_m = 0.0;
    return p;
  }
  // The nearest point of a circle to an outside point lies on the ray from
  // the centre through that point.
  p.point_m = obstacle.center_m + (obstacle.radius_m / distance_m) * from_center;
  p.range_m = distance_m - obstacle.radius_m;
  return p;
}

SensedPoint closest_point_on_shape(const Obstacle& obstacle, const geometry::PlanarObstacle& shape,
                                   const Vec2& position_m) {
  if (obstacle.shape == ObstacleKind::Circle) return closest_point_on_circle(obstacle, position_m);
  const geometry::SurfacePoint s = geometry::nearest_surface_point(shape, position_m);
  SensedPoint p;
  if (s.signed_distance_m <= 0.0) {
    p.point_m = position_m;
    p.range_m = 0.0;
    return p;
  }
  p.point_m = s.point_m;
  p.range_m = s.signed_distance_m;
  return p;
}

ExactSensor::ExactSensor(std::vector<Obstacle> obstacles, double range_m)
    : obstacles_(std::move(obstacles)), range_m_(range_m) {
  shapes_.reserve(obstacles_.size());
  for (const Obstacle& o : obstacles_) shapes_.push_back(geometry::planar_obstacle(o));
}

std::vector<SensedPoint> ExactSensor::sense(const PlanarState& state) {
  std::vector<SensedPoint> points;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    SensedPoint p = closest_point_on_shape(obstacles_[i], shapes_[i], state.position_m);
    if (p.range_m > range_m_) continue;
    p.obstacle_index = static_cast<int>(i);
    points.push_back(p);
  }
  return points;
}

}  // namespace trike
