#pragma once
// Range sensing of obstacles: the closest surface point of each obstacle the
// robot can see. Two kinds: exact geometry (src/runner/exact_sensor) and the
// Bullet raycast ring (bullet_world/range_ring). The repulsion of the
// controller (controller/repulsion.hpp) consumes the points.

#include <vector>

#include "model/planar_state.hpp"

namespace trike {

// A point on an obstacle's surface seen by the robot's range sensing.
struct SensedPoint {
  Vec2 point_m = Vec2::Zero();  // B(T_b, Q_b), world frame
  double range_m = 0.0;         // |M - B|
  int obstacle_index = -1;      // which scene obstacle, -1 if unknown
};

// The sensed point with the smallest range (the first of equals; nullptr when
// there is none).
inline const SensedPoint* nearest_point(const std::vector<SensedPoint>& points) {
  const SensedPoint* nearest = nullptr;
  for (const auto& pt : points)
    if (!nearest || pt.range_m < nearest->range_m) nearest = &pt;
  return nearest;
}

class ObstacleSensor {
 public:
  virtual ~ObstacleSensor() = default;
  // Closest sensed surface point per obstacle (at most one per obstacle),
  // within the sensor's range. Order: by obstacle index.
  virtual std::vector<SensedPoint> sense(const PlanarState& state) = 0;
};

}  // namespace trike
