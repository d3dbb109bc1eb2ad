#pragma once
// Exact range sensing of obstacles of every shape: for each obstacle, the
// point of its outline closest to the robot's CM (src/geometry), reported when
// that point lies within the sensor's range (SensorSettings::range_m,
// measured from the CM).

#include <vector>

#include "geometry/obstacle_geometry.hpp"
#include "model/obstacle_sensor.hpp"
#include "scene/scene.hpp"

namespace trike {

// Closest surface point B of one circle to the CM M at `position_m`, with
// range |M - B| (obstacle_index left at -1). When M lies on or inside the
// circle there is no outside point to repel from: B = M and range 0.
SensedPoint closest_point_on_circle(const Obstacle& obstacle, const Vec2& position_m);

// The same for any shape: the nearest point of its outline; B = M and range 0
// when M lies on or inside it. Circles take closest_point_on_circle.
SensedPoint closest_point_on_shape(const Obstacle& obstacle, const geometry::PlanarObstacle& shape,
                                   const Vec2& position_m);

class ExactSensor : public ObstacleSensor {
 public:
  ExactSensor(std::vector<Obstacle> obstacles, double range_m);
  std::vector<SensedPoint> sense(const PlanarState& state) override;

 private:
  std::vector<Obstacle> obstacles_;
  std::vector<geometry::PlanarObstacle> shapes_;  // one per obstacle, built once
  double range_m_;
};

}  // namespace trike
