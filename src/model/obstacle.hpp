#pragma once
// An obstacle of the world: an upright cylinder standing on the ground. The
// scene lists them; the sensors, the Bullet world and the renderer use them.

#include "model/planar_state.hpp"

namespace trike {

struct Obstacle {
  Vec2 center_m = Vec2::Zero();  // world frame
  double radius_m = 1.0;
  double height_m = 0.5;         // used by Bullet and the renderer
};

}  // namespace trike
