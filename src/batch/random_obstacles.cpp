#include "batch/random_obstacles.hpp"

#include <random>
#include <stdexcept>
#include <string>

namespace trike::batch {

namespace {
// Uniform in [0, 1) from the top 53 bits of one 64-bit draw.
double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double uniform_in(std::mt19937_64& rng, const Range& r) { return r.lo + (r.hi - r.lo) * unit_uniform(rng); }
}  // namespace

std::vector<Obstacle> generate_obstacle_field(const RandomObstacleField& field, const Vec2& start_m,
                                              const Vec2& goal_m, int max_draws_per_obstacle) {
  std::mt19937_64 rng(field.seed);
  std::vector<Obstacle> obstacles;
  obstacles.reserve(static_cast<std::size_t>(field.count));
  for (int k = 0; k < field.count; ++k) {
    bool placed = false;
    for (int draw = 0; draw < max_draws_per_obstacle && !placed; ++draw) {
      Obstacle o;
      const double x = uniform_in(rng, field.area_x_m);
      const double y = uniform_in(rng, field.area_y_m);
      o.center_m = Vec2(x, y);
      o.radius_m = uniform_in(rng, field.radius_m);
      const double clear_m = o.radius_m + field.keep_out_m;
      if ((o.center_m - start_m).norm() > clear_m && (o.center_m - goal_m).norm() > clear_m) {
        obstacles.push_back(o);
        placed = true;
      }
    }
    if (!placed)
      throw std::runtime_error("random_obstacles: could not place circle " + std::to_string(k + 1) + " of " +
                               std::to_string(field.count) + " in " + std::to_string(max_draws_per_obstacle) +
                               " draws (seed " + std::to_string(field.seed) +
                               "): the keep-out areas around start and goal cover too much of the area");
  }
  return obstacles;
}

}  // namespace trike::batch
