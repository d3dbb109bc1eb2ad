#pragma once
// Settings of the Bullet plant (bullet_plant.hpp) and its world
// (bullet_world.hpp): the scene's [bullet] table. Header-only, without
// Bullet's headers, so that the scene can hold them in any build.

namespace trike {

enum class WheelShape { Sphere, Cylinder };

struct BulletSettings {
  double physics_step_s = 0.001;
  int solver_iterations = 50;
  double friction = 1.0;           // Coulomb coefficient, wheels on ground
  WheelShape wheel_shape = WheelShape::Sphere;
  double cm_height_m = 0.15;       // frame CM above the ground
  double obstacle_height_m = 0.5;  // default for obstacles without height_m
};

}  // namespace trike
