#pragma once
// Range sensing of obstacles: the closest surface point of each obstacle the
// robot can see. Two kinds: exact geometry (src/runner/exact_sensor) and the
// Bullet raycast ring (bullet_world/range_ring).

#include <vector>

#include "controller/repulsion.hpp"
#include "model/planar_state.hpp"

namespace trike {

class ObstacleSensor {
 public:
  virtual ~ObstacleSensor() = default;
  // Closest sensed surface point per obstacle (at most one per obstacle),
  // within the sensor's range. Order: by obstacle index.
  virtual std::vector<SensedPoint> sense(const PlanarState& state) = 0;
};

}  // namespace trike
