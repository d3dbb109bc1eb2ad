#include "runner/outcome.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runner/runner.hpp"

namespace trike {

BodyFootprint body_footprint(const TricycleParams& robot) {
  BodyFootprint f;
  // Body frame: rear axle at x = -c, front wheel axle at x = b - c; the
  // wheels reach one radius beyond their axles.
  f.rear_x_m = -robot.rear_axle_to_cm_m - robot.rear_wheel_radius_m;
  f.front_x_m = robot.cm_to_front_m() + robot.front_wheel_radius_m;
  f.half_width_m = robot.half_track_m();
  return f;
}

double footprint_clearance_m(const BodyFootprint& f, const Vec2& position_m, double heading_rad,
                             const Obstacle& obstacle) {
  return geometry::footprint_clearance_m(f, position_m, heading_rad,
                                         geometry::Circle{obstacle.center_m, obstacle.radius_m});
}

std::optional<ObstacleClearance> nearest_obstacle_clearance(const BodyFootprint& f, const Vec2& position_m,
                                                            double heading_rad, const std::vector<Obstacle>& obstacles) {
  std::optional<ObstacleClearance> nearest;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const double d = footprint_clearance_m(f, position_m, heading_rad, obstacles[i]);
    if (!nearest || d <= nearest->clearance_m) nearest = ObstacleClearance{i, d};
  }
  return nearest;
}

std::optional<double> footprint_clearance_m(const BodyFootprint& f, const Vec2& position_m, double heading_rad,
                                            const std::vector<Obstacle>& obstacles) {
  const std::optional<ObstacleClearance> nearest = nearest_obstacle_clearance(f, position_m, heading_rad, obstacles);
  if (!nearest) return std::nullopt;
  return nearest->clearance_m;
}

namespace {
// Samples spanning at least window_s: the nearest whole number of periods,
// raised until it covers the window (relative slack 1e-9 for round-off, so
// that 20 s at 0.01 s stays 2000 samples), and never fewer than one. A period
// longer than the window (say 40 s against 20 s) then needs two samples, i.e.
// t >= 40 s, where rounding to zero samples declared a trap at t = 0.
std::size_t samples_spanning(double window_s, double control_period_s) {
  const double ratio = window_s / control_period_s;
  if (!(ratio < 1e15)) return static_cast<std::size_t>(1e15);  // a degenerate period: never trapped
  auto n = static_cast<std::size_t>(std::max(1LL, std::llround(ratio)));
  while (static_cast<double>(n) * control_period_s < window_s * (1.0 - 1e-9)) ++n;
  return n;
}
}  // namespace

TrappedDetector::TrappedDetector(const TrappedCriterion& criterion, double control_period_s)
    : criterion_(criterion), window_samples_(samples_spanning(criterion.window_s, control_period_s)) {}

bool TrappedDetector::push(double distance_to_goal_m) {
  history_m_.push_back(distance_to_goal_m);
  // Keep d(t - window) .. d(t): window_samples + 1 samples.
  if (history_m_.size() > window_samples_ + 1) history_m_.pop_front();
  if (history_m_.size() < window_samples_ + 1) return false;
  return history_m_.front() - distance_to_goal_m <= criterion_.progress_m;
}

std::optional<ExpectationCheck> check_expectations(const Expectations& expect, const RunSummary& summary) {
  if (!expect.outcome && !expect.reach_time_s && !expect.min_clearance_m) return std::nullopt;
  if (expect.plant && *expect.plant != summary.plant) return std::nullopt;  // meant for another plant
  ExpectationCheck check;
  auto fail = [&](const std::string& what) {
    check.held = false;
    check.failures.push_back(what);
  };
  auto num = [](double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
  };
  if (expect.outcome && *expect.outcome != to_string(summary.outcome))
    fail("outcome: expected " + *expect.outcome + ", got " + to_string(summary.outcome));
  if (expect.reach_time_s) {
    const Range& r = *expect.reach_time_s;
    if (!summary.reach_time_s)
      fail("reach_time_s: expected in [" + num(r.lo) + ", " + num(r.hi) + "], but the goal was not reached");
    else if (!r.contains(*summary.reach_time_s))
      fail("reach_time_s: expected in [" + num(r.lo) + ", " + num(r.hi) + "], got " + num(*summary.reach_time_s));
  }
  if (expect.min_clearance_m) {
    const Range& r = *expect.min_clearance_m;
    if (!summary.min_clearance_m)
      fail("min_clearance_m: expected in [" + num(r.lo) + ", " + num(r.hi) + "], but the scene has no obstacles");
    else if (!r.contains(*summary.min_clearance_m))
      fail("min_clearance_m: expected in [" + num(r.lo) + ", " + num(r.hi) + "], got " +
           num(*summary.min_clearance_m));
  }
  return check;
}

}  // namespace trike
