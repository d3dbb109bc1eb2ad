#pragma once
// How a run ends and what it measured: the robot's body footprint and its
// clearance to the obstacles, the "trapped" detector, and the check of a
// scene's [expect] block.

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "geometry/planar_shapes.hpp"
#include "model/planar_state.hpp"
#include "model/tricycle_params.hpp"
#include "scene/scene.hpp"

namespace trike {

enum class Outcome { Reached, Collided, Trapped, Timeout, Diverged };
// "reached", "collided", "trapped", "timeout", "diverged".
inline std::string to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::Reached: return "reached";
    case Outcome::Collided: return "collided";
    case Outcome::Trapped: return "trapped";
    case Outcome::Timeout: return "timeout";
    case Outcome::Diverged: return "diverged";
  }
  return "unknown";
}
inline std::optional<Outcome> outcome_from_string(const std::string& name) {
  for (Outcome o : {Outcome::Reached, Outcome::Collided, Outcome::Trapped, Outcome::Timeout, Outcome::Diverged})
    if (to_string(o) == name) return o;
  return std::nullopt;
}

// The body footprint: a rectangle in the body frame spanning the track width
// l (y in [-l/2, l/2]) and from the back of the rear wheels
// (x = -c - r_w2) to the front of the front wheel (x = b - c + r_w1).
using BodyFootprint = geometry::Footprint;
BodyFootprint body_footprint(const TricycleParams& robot);

// Signed distance from the obstacle's surface to the footprint placed at the
// CM position and heading: > 0 apart, <= 0 touching or overlapping (then it is
// minus the radius when the circle's centre lies inside the rectangle, else
// the distance from the centre to the rectangle minus the radius). Exact.
double footprint_clearance_m(const BodyFootprint& footprint, const Vec2& position_m, double heading_rad,
                             const Obstacle& obstacle);
// Minimum over the obstacles; nullopt when there are none.
std::optional<double> footprint_clearance_m(const BodyFootprint& footprint, const Vec2& position_m,
                                            double heading_rad, const std::vector<Obstacle>& obstacles);
// The same minimum and the obstacle it is attained at (the last of equals,
// which the "collided" reason names); nullopt when there are none.
struct ObstacleClearance {
  std::size_t index = 0;
  double clearance_m = 0.0;
};
std::optional<ObstacleClearance> nearest_obstacle_clearance(const BodyFootprint& footprint, const Vec2& position_m,
                                                            double heading_rad, const std::vector<Obstacle>& obstacles);

// "Trapped": not at the goal, and the distance from the CM to the goal has
// not decreased by more than `progress_m` over the last `window_s` seconds,
// i.e. trapped at time t when t >= window_s and
//   d(t - window_s) - d(t) <= progress_m.
// (Fig. 5.13 of the thesis is the trapped case: the robot oscillates in front
// of two obstacles and never gets closer.)
struct TrappedCriterion {
  double window_s = 20.0;
  double progress_m = 0.05;
};

class TrappedDetector {
 public:
  TrappedDetector(const TrappedCriterion& criterion, double control_period_s);
  // Feed the distance to the goal at each control period, in order from t = 0.
  // Returns true when the criterion above holds at this sample.
  bool push(double distance_to_goal_m);

 private:
  TrappedCriterion criterion_;
  std::size_t window_samples_;
  std::deque<double> history_m_;
};

// Outcome of checking a scene's [expect] block against a run.
struct ExpectationCheck {
  bool held = true;
  std::vector<std::string> failures;  // one line per failed expectation
};
struct RunSummary;
// nullopt when the scene has no [expect] entries.
std::optional<ExpectationCheck> check_expectations(const Expectations& expect, const RunSummary& summary);

}  // namespace trike
