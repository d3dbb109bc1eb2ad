#pragma once
// Exact range sensing of circular obstacles: for each obstacle, the point of
// its circle closest to the robot's CM, reported when that point lies within
// the sensor's range (SensorSettings::range_m, measured from the CM).

#include <vector>

#include "runner/obstacle_sensor.hpp"
#include "scene/scene.hpp"

namespace trike {

// Closest surface point of one circle to `position_m` (range = |M - B|; when
// the CM is inside the circle the range is 0 and B = M; when the CM is at the
// centre, the point straight ahead along the heading is reported).
SensedPoint closest_point_on_circle(const Obstacle& obstacle, const Vec2& position_m, double heading_rad);

class ExactSensor : public ObstacleSensor {
 public:
  ExactSensor(std::vector<Obstacle> obstacles, double range_m);
  std::vector<SensedPoint> sense(const PlanarState& state) override;

 private:
  std::vector<Obstacle> obstacles_;
  double range_m_;
};

}  // namespace trike
