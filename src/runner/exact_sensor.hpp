#pragma once
// Exact range sensing of circular obstacles: for each obstacle, the point of
// its circle closest to the robot's CM, reported when that point lies within
// the sensor's range (SensorSettings::range_m, measured from the CM).

#include <vector>

#include "model/obstacle_sensor.hpp"
#include "scene/scene.hpp"

namespace trike {

// Closest surface point B of one circle to the CM M at `position_m`, with
// range |M - B| (obstacle_index left at -1). When M lies on or inside the
// circle there is no outside point to repel from: B = M and range 0.
SensedPoint closest_point_on_circle(const Obstacle& obstacle, const Vec2& position_m);

class ExactSensor : public ObstacleSensor {
 public:
  ExactSensor(std::vector<Obstacle> obstacles, double range_m);
  std::vector<SensedPoint> sense(const PlanarState& state) override;

 private:
  std::vector<Obstacle> obstacles_;
  double range_m_;
};

}  // namespace trike
