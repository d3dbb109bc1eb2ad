#pragma once
// An obstacle of the world: a planar shape extruded upright from the ground
// to its height. The scene lists them ([[obstacles]] and [[walls]]); the
// sensors, the clearance, the Bullet world and the renderer use them. Which
// fields apply depends on the shape; src/geometry turns every shape but the
// circle into a polygon (obstacle_polygon).

#include <string>
#include <vector>

#include "model/planar_state.hpp"

namespace trike {

enum class ObstacleKind {
  Circle,   // center_m, radius_m: an upright cylinder
  Box,      // center_m, length_m x width_m, turned by yaw_deg
  Polygon,  // vertices_m, a simple polygon in either winding
  Wall,     // a box of thickness_m whose centre line runs from_m -> to_m ([[walls]])
};

struct Obstacle {
  // The first three fields are a circle's, so that {center, radius, height}
  // still makes one.
  Vec2 center_m = Vec2::Zero();  // world frame (circle, box)
  double radius_m = 1.0;         // circle
  double height_m = 0.5;         // used by Bullet and the renderer
  ObstacleKind shape = ObstacleKind::Circle;
  double length_m = 0.0;           // box: size_m[0], along its yaw
  double width_m = 0.0;            // box: size_m[1]
  double yaw_deg = 0.0;            // box: counter-clockwise from the world x axis
  std::vector<Vec2> vertices_m{};  // polygon, world frame, as written
  Vec2 from_m = Vec2::Zero();      // wall centre line, world frame
  Vec2 to_m = Vec2::Zero();
  double thickness_m = 0.0;  // wall
};

// The scene key of obstacle i of a list holding the [[obstacles]] entries in
// file order and then the [[walls]]: "obstacles[i]" or "walls[j]".
inline std::string obstacle_key(const std::vector<Obstacle>& obstacles, std::size_t i) {
  if (obstacles[i].shape != ObstacleKind::Wall) {
    std::size_t k = 0;
    for (std::size_t j = 0; j < i; ++j) k += obstacles[j].shape != ObstacleKind::Wall;
    return "obstacles[" + std::to_string(k) + "]";
  }
  std::size_t k = 0;
  for (std::size_t j = 0; j < i; ++j) k += obstacles[j].shape == ObstacleKind::Wall;
  return "walls[" + std::to_string(k) + "]";
}

}  // namespace trike
