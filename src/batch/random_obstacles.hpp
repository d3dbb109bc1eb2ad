#pragma once
// Random obstacle fields for sweeps ([random_obstacles] in a sweep file):
// `count` circles with radii drawn uniformly in radius_m = [lo, hi] and
// centres drawn uniformly in the rectangle `area`, each kept at least
// keep_out_m (surface to point) away from the start and the goal.
//
// The draws are reproducible everywhere: std::mt19937_64's output sequence is
// fixed by the C++ standard, and the uniform numbers are formed from its bits
// here (std::uniform_real_distribution is not specified bit for bit).

#include <cstdint>
#include <vector>

#include "model/planar_state.hpp"
#include "scene/scene.hpp"

namespace trike::batch {

struct RandomObstacleField {
  int count = 0;                   // number of circles
  Range radius_m{0.3, 0.8};        // radii drawn in [lo, hi], m
  double keep_out_m = 1.0;         // clear distance from each circle's surface to start and goal, m
  Range area_x_m{0.0, 0.0};        // centres drawn in [lo, hi] x [lo, hi], m
  Range area_y_m{0.0, 0.0};
  std::uint64_t seed = 1;          // one field per seed
};

// Draws the field: per circle, (x, y, r) triples until one keeps out of the
// start and goal areas (at most `max_draws_per_obstacle`). Throws
// std::runtime_error naming the circle when that budget runs out (the keep-out
// areas cover too much of `area`).
std::vector<Obstacle> generate_obstacle_field(const RandomObstacleField& field, const Vec2& start_m,
                                              const Vec2& goal_m, int max_draws_per_obstacle = 10000);

}  // namespace trike::batch
