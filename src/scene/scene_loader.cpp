#include "scene/scene_loader.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <toml++/toml.h>

#include "geometry/obstacle_geometry.hpp"
#include "scene/bounded_input.hpp"

namespace trike {

namespace {

// ---------------------------------------------------------------------------
// Spelling suggestions: optimal string alignment distance (Levenshtein plus
// adjacent transpositions), so "raduis_m" suggests "radius_m".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = (std::tolower(a[i - 1]) == std::tolower(b[j - 1])) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string nearest_name(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const auto& n : names) {
    const std::size_t dist = edit_distance(word, n);
    if (dist < best_distance) {
      best_distance = dist;
      best = n;
    }
  }
  return best;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string format_point(const Vec2& p) { return "(" + format_number(p.x()) + ", " + format_number(p.y()) + ")"; }

const char* type_name(toml::node_type t) {
  switch (t) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

// ---------------------------------------------------------------------------
// Semantic checks, shared by the loader and validate_scene(): the first
// problem found, with the dotted key it belongs to.
struct SceneIssue {
  std::string key;
  std::string message;
};

bool finite(double v) { return std::isfinite(v); }

std::optional<SceneIssue> find_issue(const Scene& s) {
  auto issue = [](std::string key, std::string message) { return std::optional<SceneIssue>(SceneIssue{key, message}); };
  auto positive = [](double v) { return finite(v) && v > 0.0; };
  auto non_negative = [](double v) { return finite(v) && v >= 0.0; };
  auto in_range = [](const Vec2& p) { return std::abs(p.x()) <= kMaxCoordinate_m && std::abs(p.y()) <= kMaxCoordinate_m; };
  auto too_long = [](double v) -> std::optional<std::string> {
    if (v <= kMaxCoordinate_m) return std::nullopt;
    return "expected a length <= " + format_number(kMaxCoordinate_m) + " m (the scene limit), got " + format_number(v);
  };

  if (s.name.empty()) return issue("name", "expected a non-empty string");
  if (!positive(s.duration_s))
    return issue("simulation.duration_s", "expected a finite number > 0, got " + format_number(s.duration_s));
  if (!positive(s.control_period_s) || s.control_period_s > s.duration_s)
    return issue("simulation.control_period_s", "expected a time step > 0 and <= duration_s (" +
                                                    format_number(s.duration_s) + "), got " +
                                                    format_number(s.control_period_s));
  // Compared in floating point: the quotient may exceed every integer type.
  if (s.duration_s / s.control_period_s > static_cast<double>(kMaxControlPeriods))
    return issue("simulation.duration_s", "asks for " + format_number(s.duration_s / s.control_period_s) +
                                              " control periods (duration_s / control_period_s); the limit is " +
                                              std::to_string(kMaxControlPeriods));
  const auto bad_point = [&](const Vec2& p) -> std::optional<std::string> {
    if (!p.allFinite()) return std::string("expected finite coordinates");
    if (!in_range(p))
      return "expected coordinates within +-" + format_number(kMaxCoordinate_m) + " m (the scene limit), got " +
             format_point(p);
    return std::nullopt;
  };
  if (auto m = bad_point(s.start_position_m)) return issue("start.position_m", *m);
  if (!finite(s.start_heading_deg)) return issue("start.heading_deg", "expected a finite number");
  if (auto m = bad_point(s.goal_position_m)) return issue("goal.position_m", *m);
  if (!positive(s.goal_tolerance_m))
    return issue("goal.tolerance_m", "expected a number > 0, got " + format_number(s.goal_tolerance_m));
  if (auto m = too_long(s.goal_tolerance_m)) return issue("goal.tolerance_m", *m);

  if (!non_negative(s.attraction.stiffness_N_per_m))
    return issue("controller.stiffness_N_per_m",
                 "expected a finite gain >= 0, got " + format_number(s.attraction.stiffness_N_per_m));
  if (!non_negative(s.attraction.damping_Ns_per_m))
    return issue("controller.damping_Ns_per_m",
                 "expected a finite gain >= 0, got " + format_number(s.attraction.damping_Ns_per_m));
  // The realistic servo needs a spring to move the wheel at all.
  if (!non_negative(s.steering.stiffness_Nm_per_rad) ||
      (s.steering.mode == SteeringMode::Realistic && !(s.steering.stiffness_Nm_per_rad > 0.0)))
    return issue("controller.steering_stiffness_Nm_per_rad",
                 "expected a finite gain > 0 (the realistic servo's spring k_s), got " +
                     format_number(s.steering.stiffness_Nm_per_rad));
  if (!non_negative(s.steering.damping_factor))
    return issue("controller.steering_damping_factor",
                 "expected a finite number >= 0, got " + format_number(s.steering.damping_factor));
  if (!positive(s.law.speed_floor_mps))
    return issue("controller.speed_floor_mps",
                 "expected a finite speed > 0 (v_min of the curvature law), got " + format_number(s.law.speed_floor_mps));
  if (!(finite(s.law.steer_limit_rad) && s.law.steer_limit_rad > 0.0 && s.law.steer_limit_rad < 0.5 * std::numbers::pi))
    return issue("controller.steer_limit_rad",
                 "expected an angle in (0, pi/2) rad (delta_max of the curvature law), got " +
                     format_number(s.law.steer_limit_rad));
  if (!non_negative(s.law.creep_accel_mps2))
    return issue("controller.creep_accel_mps2",
                 "expected a finite acceleration >= 0, got " + format_number(s.law.creep_accel_mps2));
  if (s.law.law == ControlLaw::Curvature && s.law.block_b_accel != BlockBAccel::Command)
    return issue("controller.block_b_accel",
                 "applies to the thesis law only (the curvature law always feeds Block B the feasible acceleration); "
                 "remove it or set controller.law = \"thesis\"");

  if (!non_negative(s.repulsion.stiffness_N_per_m2))
    return issue("repulsion.stiffness",
                 "expected a finite gain >= 0, got " + format_number(s.repulsion.stiffness_N_per_m2));
  if (!non_negative(s.repulsion.damping_Ns_per_m))
    return issue("repulsion.damping", "expected a finite gain >= 0, got " + format_number(s.repulsion.damping_Ns_per_m));
  if (!positive(s.repulsion.influence_radius_m))
    return issue("repulsion.influence_radius_m",
                 "expected a number > 0, got " + format_number(s.repulsion.influence_radius_m));
  if (auto m = too_long(s.repulsion.influence_radius_m)) return issue("repulsion.influence_radius_m", *m);

  if (s.obstacles.size() > kMaxObstacles)
    return issue("obstacles", "has " + std::to_string(s.obstacles.size()) + " entries; the limit is " +
                                  std::to_string(kMaxObstacles));
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    const std::string key = obstacle_key(s.obstacles, i);
    switch (o.shape) {
      case ObstacleKind::Circle:
        if (auto m = bad_point(o.center_m)) return issue(key + ".center_m", *m);
        if (!positive(o.radius_m))
          return issue(key + ".radius_m", "expected a radius > 0, got " + format_number(o.radius_m));
        if (auto m = too_long(o.radius_m)) return issue(key + ".radius_m", *m);
        break;
      case ObstacleKind::Box:
        if (auto m = bad_point(o.center_m)) return issue(key + ".center_m", *m);
        if (auto m = too_long(std::max(o.length_m, o.width_m))) return issue(key + ".size_m", *m);
        break;
      case ObstacleKind::Polygon:
        for (const Vec2& v : o.vertices_m)
          if (auto m = bad_point(v)) return issue(key + ".vertices_m", *m);
        break;
      case ObstacleKind::Wall:
        if (auto m = bad_point(o.from_m)) return issue(key + ".from_m", *m);
        if (auto m = bad_point(o.to_m)) return issue(key + ".to_m", *m);
        if (auto m = too_long(o.thickness_m)) return issue(key + ".thickness_m", *m);
        break;
    }
    if (auto d = geometry::obstacle_defect(o)) return issue(key + d->key_suffix, d->message);
    if (!positive(o.height_m)) return issue(key + ".height_m", "expected a height > 0, got " + format_number(o.height_m));
    if (auto m = too_long(o.height_m)) return issue(key + ".height_m", *m);
  }
  // The start: the body footprint at the start pose must be clear of every
  // shape (touching it is a collision at t = 0). The goal: its point must lie
  // outside every shape by at least the footprint's half width, or the robot
  // could not stand there. Circles keep the test they always had (the point
  // inside the circle), so that no circle scene that loaded before fails now.
  const geometry::Footprint footprint{-s.robot.rear_axle_to_cm_m - s.robot.rear_wheel_radius_m,
                                      s.robot.cm_to_front_m() + s.robot.front_wheel_radius_m, s.robot.half_track_m()};
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    if (o.shape == ObstacleKind::Circle) {
      const std::string where = obstacle_key(s.obstacles, i) + " (center " + format_point(o.center_m) + ", radius " +
                                format_number(o.radius_m) + ")";
      if ((s.start_position_m - o.center_m).norm() <= o.radius_m)
        return issue("start.position_m", "the start " + format_point(s.start_position_m) + " lies inside " + where);
      if ((s.goal_position_m - o.center_m).norm() <= o.radius_m)
        return issue("goal.position_m", "the goal " + format_point(s.goal_position_m) + " lies inside " + where);
      continue;
    }
    const geometry::Polygon polygon = *geometry::obstacle_polygon(o);
    const std::string where = obstacle_key(s.obstacles, i);
    const double start_clearance_m = geometry::footprint_clearance_m(
        footprint, s.start_position_m, s.start_heading_deg * std::numbers::pi / 180.0, polygon);
    if (start_clearance_m <= 0.0)
      return issue("start.position_m", "the robot's footprint at the start " + format_point(s.start_position_m) +
                                           " (heading " + format_number(s.start_heading_deg) + " deg) touches " +
                                           where);
    const double goal_distance_m = geometry::nearest_surface_point(polygon, s.goal_position_m).signed_distance_m;
    if (goal_distance_m < footprint.half_width_m)
      return issue("goal.position_m", "the goal " + format_point(s.goal_position_m) + " lies " +
                                          (goal_distance_m <= 0.0 ? "inside " + where
                                                                  : format_number(goal_distance_m) + " m from " +
                                                                        where + ", closer than the footprint's half "
                                                                        "width " + format_number(footprint.half_width_m) +
                                                                        " m"));
  }

  // Actuator limits (model/actuator_limits.hpp): leave a key out for no limit.
  const auto bad_limit = [&](double v) { return !(v > 0.0); };  // NaN too; +inf (the default) is no limit
  if (bad_limit(s.actuator_limits.max_drive_torque_Nm))
    return issue("robot.max_drive_torque_Nm", "expected a torque > 0 (leave the key out for no limit), got " +
                                                  format_number(s.actuator_limits.max_drive_torque_Nm));
  if (bad_limit(s.actuator_limits.max_steer_torque_Nm))
    return issue("robot.max_steer_torque_Nm", "expected a torque > 0 (leave the key out for no limit), got " +
                                                  format_number(s.actuator_limits.max_steer_torque_Nm));
  if (bad_limit(s.actuator_limits.max_steer_rate_radps))
    return issue("robot.max_steer_rate_radps", "expected a rate > 0 (leave the key out for no limit), got " +
                                                   format_number(s.actuator_limits.max_steer_rate_radps));
  if (s.actuator_limits.steer_torque_limited() && s.steering.mode == SteeringMode::Ideal)
    return issue("robot.max_steer_torque_Nm",
                 "limits the realistic servo's torque; the ideal servo (controller.steering = \"ideal\") is a "
                 "kinematic constraint with no torque of its own (J_w1 = 0); set controller.steering = "
                 "\"realistic\" or remove the key");
  if (s.law.saturation != ForceSaturation::Clip && !s.actuator_limits.drive_limited())
    return issue("controller.saturation",
                 "rescaling needs a drive limit to rescale to; set robot.max_drive_torque_Nm or use \"clip\"");

  const std::vector<std::string> robot_errors = s.robot.validate();
  if (!robot_errors.empty()) {
    const std::string& m = robot_errors.front();
    return issue("robot." + m.substr(0, m.find(' ')), m);
  }

  const auto check_range = [&](const std::optional<Range>& r, const std::string& key) -> std::optional<SceneIssue> {
    if (r && !(finite(r->lo) && finite(r->hi) && r->lo <= r->hi))
      return issue(key, "expected [lo, hi] with lo <= hi, got [" + format_number(r->lo) + ", " +
                            format_number(r->hi) + "]");
    return std::nullopt;
  };
  if (auto i = check_range(s.expect.reach_time_s, "expect.reach_time_s")) return i;
  if (auto i = check_range(s.expect.min_clearance_m, "expect.min_clearance_m")) return i;

  if (!positive(s.exact.substep_s) || s.exact.substep_s > s.control_period_s)
    return issue("exact.substep_s", "expected a time step > 0 and <= control_period_s (" +
                                        format_number(s.control_period_s) + "), got " + format_number(s.exact.substep_s));
  if (!positive(s.bullet.physics_step_s) || s.bullet.physics_step_s > s.control_period_s)
    return issue("bullet.physics_step_s", "expected a time step > 0 and <= control_period_s (" +
                                              format_number(s.control_period_s) + "), got " +
                                              format_number(s.bullet.physics_step_s));
  const auto substep_limits = [&](double substep_s, const std::string& key) -> std::optional<SceneIssue> {
    if (s.control_period_s / substep_s > static_cast<double>(kMaxSubstepsPerPeriod))
      return issue(key, "asks for " + format_number(s.control_period_s / substep_s) +
                            " substeps per control period; the limit is " + std::to_string(kMaxSubstepsPerPeriod));
    if (s.duration_s / substep_s > static_cast<double>(kMaxSubsteps))
      return issue(key, "asks for " + format_number(s.duration_s / substep_s) +
                            " substeps over duration_s; the limit is " + std::to_string(kMaxSubsteps));
    return std::nullopt;
  };
  if (auto i = substep_limits(s.exact.substep_s, "exact.substep_s")) return i;
  if (auto i = substep_limits(s.bullet.physics_step_s, "bullet.physics_step_s")) return i;
  if (s.bullet.solver_iterations < 1 || s.bullet.solver_iterations > kMaxSolverIterations)
    return issue("bullet.solver_iterations", "expected an integer in [1, " + std::to_string(kMaxSolverIterations) +
                                                 "], got " + std::to_string(s.bullet.solver_iterations));
  if (!non_negative(s.bullet.residual_threshold_m2ps2))
    return issue("bullet.residual_threshold_m2ps2",
                 "expected a squared velocity >= 0, got " + format_number(s.bullet.residual_threshold_m2ps2));
  if (!non_negative(s.bullet.friction))
    return issue("bullet.friction", "expected a coefficient >= 0, got " + format_number(s.bullet.friction));
  if (!positive(s.bullet.cm_height_m))
    return issue("bullet.cm_height_m", "expected a height > 0, got " + format_number(s.bullet.cm_height_m));
  if (!positive(s.bullet.obstacle_height_m))
    return issue("bullet.obstacle_height_m", "expected a height > 0, got " + format_number(s.bullet.obstacle_height_m));
  if (auto m = too_long(s.bullet.cm_height_m)) return issue("bullet.cm_height_m", *m);
  if (auto m = too_long(s.bullet.obstacle_height_m)) return issue("bullet.obstacle_height_m", *m);
  if (s.sensor.rays < 1 || s.sensor.rays > kMaxRays)
    return issue("sensor.rays", "expected an integer in [1, " + std::to_string(kMaxRays) + "], got " +
                                    std::to_string(s.sensor.rays));
  if (!positive(s.sensor.range_m))
    return issue("sensor.range_m", "expected a range > 0, got " + format_number(s.sensor.range_m));
  if (auto m = too_long(s.sensor.range_m)) return issue("sensor.range_m", *m);
  if (!non_negative(s.sensor.noise_std_m))
    return issue("sensor.noise_std_m", "expected a number >= 0, got " + format_number(s.sensor.noise_std_m));
  // Cones wider than the ring's spacing would overlap their neighbours, so
  // one obstacle would answer for two directions.
  if (!(s.sensor.beam_width_deg >= 0.0 && s.sensor.beam_width_deg <= 360.0 / s.sensor.rays))
    return issue("sensor.beam_width_deg", "expected a width in [0, 360 / rays = " +
                                              format_number(360.0 / s.sensor.rays) + "] degrees, got " +
                                              format_number(s.sensor.beam_width_deg));
  if (s.sensor.beam_rays % 2 == 0 || s.sensor.beam_rays > kMaxBeamRays)
    return issue("sensor.beam_rays", "expected an odd integer in [1, " + std::to_string(kMaxBeamRays) + "], got " +
                                         std::to_string(s.sensor.beam_rays));
  if (s.sensor.beam_width_deg > 0.0 && s.sensor.beam_rays == 1)
    return issue("sensor.beam_width_deg", "a cone of " + format_number(s.sensor.beam_width_deg) +
                                              " degrees needs sensor.beam_rays >= 3 to sample it, got 1");
  if (!(s.sensor.dropout_probability >= 0.0 && s.sensor.dropout_probability < 1.0))
    return issue("sensor.dropout_probability",
                 "expected a probability in [0, 1), got " + format_number(s.sensor.dropout_probability));
  return std::nullopt;
}

// ---------------------------------------------------------------------------
// Reading TOML into a Scene, with the source position of every key kept so
// that semantic problems found afterwards point at the right line.
class SceneReader {
 public:
  SceneReader(std::string file, const std::string& text) : file_(std::move(file)), text_(text) {}

  std::string where(const toml::source_region& r) const {
    if (r.begin.line == 0) return file_;
    return file_ + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
  }

  [[noreturn]] void fail(const toml::source_region& r, const std::string& key, const std::string& what) const {
    throw InputError(where(r) + ": " + key + ": " + what);
  }

  // Position of a key (or of its table, or the file) for semantic errors.
  std::string where_key(const std::string& key) const {
    for (std::string k = key;;) {
      if (auto it = regions_.find(k); it != regions_.end()) return where(it->second);
      const auto cut = k.find_last_of(".[");
      if (cut == std::string::npos || cut == 0) break;
      k = k.substr(0, cut);
    }
    return file_;
  }
  bool given(const std::string& key) const { return regions_.count(key) != 0; }

  void note(const std::string& key, const toml::source_region& r) { regions_[key] = r; }

  // Every key of `table` must be one of `allowed`.
  void check_keys(const toml::table& table, const std::string& path, const std::vector<std::string>& allowed) {
    for (const auto& [k, node] : table) {
      const std::string key(k.str());
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      const std::string full = path.empty() ? key : path + "." + key;
      const std::string in = path.empty() ? "at the top level" : "in [" + path + "]";
      fail(k.source().begin.line ? k.source() : node.source(), full,
           "unknown key " + in + "; did you mean '" + nearest_name(key, allowed) + "'? (valid keys: " +
               join(allowed) + ")");
    }
  }

  const toml::table* table(const toml::table& parent, const std::string& path, const std::string& key) {
    const toml::node* n = parent.get(key);
    if (!n) return nullptr;
    const std::string full = path.empty() ? key : path + "." + key;
    if (!n->is_table()) fail(n->source(), full, std::string("expected a table, got ") + type_name(n->type()));
    note(full, n->source());
    return n->as_table();
  }

  // A number (integer or floating point), finite.
  std::optional<double> number(const toml::table& t, const std::string& path, const std::string& key) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const std::string full = path + "." + key;
    note(full, n->source());
    return number_of(*n, full);
  }
  double number_of(const toml::node& n, const std::string& full) {
    double v = 0.0;
    if (auto i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (auto f = n.as_floating_point()) {
      v = f->get();
    } else {
      fail(n.source(), full, std::string("expected a number, got ") + type_name(n.type()));
    }
    if (!std::isfinite(v)) fail(n.source(), full, "expected a finite number, got " + format_number(v));
    if (v == 0.0 && n.is_floating_point() && underflowed(n.source()))
      fail(n.source(), full, "'" + token(n.source()) + "' underflows a double (below about 4.9e-324 it becomes 0)");
    return v;
  }

  // The text of a value as written (one line), for messages.
  std::string token(const toml::source_region& r) const {
    if (r.begin.line == 0 || r.begin.line != r.end.line) return "";
    std::size_t at = 0;
    for (toml::source_index line = 1; line < r.begin.line && at != std::string::npos; ++line) {
      at = text_.find('\n', at);
      if (at != std::string::npos) ++at;
    }
    if (at == std::string::npos) return "";
    const std::size_t from = at + r.begin.column - 1;
    if (r.end.column < r.begin.column || from > text_.size()) return "";
    return text_.substr(from, r.end.column - r.begin.column);
  }
  // A float written with a non-zero digit before its exponent that parsed as
  // 0: 1e-400 underflowed (toml++ gives 0 without a word).
  bool underflowed(const toml::source_region& r) const {
    const std::string t = token(r);
    const std::size_t e = t.find_first_of("eE");
    const std::string mantissa = t.substr(0, e);
    return e != std::string::npos && mantissa.find_first_of("123456789") != std::string::npos;
  }

  std::optional<long long> integer(const toml::table& t, const std::string& path, const std::string& key,
                                   long long min_value) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const std::string full = path + "." + key;
    note(full, n->source());
    auto i = n->as_integer();
    if (!i) fail(n->source(), full, std::string("expected an integer, got ") + type_name(n->type()));
    if (i->get() < min_value)
      fail(n->source(), full, "expected an integer >= " + std::to_string(min_value) + ", got " + std::to_string(i->get()));
    if (i->get() > 2147483647LL) fail(n->source(), full, "expected an integer < 2^31, got " + std::to_string(i->get()));
    return i->get();
  }

  std::optional<std::string> string(const toml::table& t, const std::string& path, const std::string& key) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const std::string full = path.empty() ? key : path + "." + key;
    note(full, n->source());
    auto s = n->as_string();
    if (!s) fail(n->source(), full, std::string("expected a string, got ") + type_name(n->type()));
    return s->get();
  }

  // One of `choices`; returns its index.
  std::optional<std::size_t> choice(const toml::table& t, const std::string& path, const std::string& key,
                                    const std::vector<std::string>& choices) {
    auto s = string(t, path, key);
    if (!s) return std::nullopt;
    for (std::size_t i = 0; i < choices.size(); ++i)
      if (*s == choices[i]) return i;
    const toml::node* n = t.get(key);
    fail(n->source(), path + "." + key,
         "expected one of " + join(choices) + ", got \"" + *s + "\"; did you mean \"" + nearest_name(*s, choices) +
             "\"?");
  }

  // An array of exactly two numbers.
  std::optional<std::array<double, 2>> pair(const toml::table& t, const std::string& path, const std::string& key,
                                            const char* what) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const std::string full = path + "." + key;
    note(full, n->source());
    auto a = n->as_array();
    if (!a || a->size() != 2)
      fail(n->source(), full,
           std::string("expected ") + what + ", got " +
               (a ? "an array of " + std::to_string(a->size()) + " elements" : std::string(type_name(n->type()))));
    return std::array<double, 2>{number_of(*a->get(0), full + "[0]"), number_of(*a->get(1), full + "[1]")};
  }
  std::optional<Vec2> point(const toml::table& t, const std::string& path, const std::string& key) {
    auto p = pair(t, path, key, "a point [x, y] in metres");
    if (!p) return std::nullopt;
    return Vec2((*p)[0], (*p)[1]);
  }

  // An array of points [[x, y], ...] (at most kMaxPolygonVertices).
  std::optional<std::vector<Vec2>> points(const toml::table& t, const std::string& path, const std::string& key) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const std::string full = path + "." + key;
    note(full, n->source());
    auto a = n->as_array();
    if (!a) fail(n->source(), full, std::string("expected an array of points [[x, y], ...], got ") + type_name(n->type()));
    if (a->size() > kMaxPolygonVertices)
      fail(n->source(), full, "has " + std::to_string(a->size()) + " vertices; the limit is " +
                                  std::to_string(kMaxPolygonVertices));
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string at = full + "[" + std::to_string(i) + "]";
      auto q = e.as_array();
      if (!q || q->size() != 2)
        fail(e.source(), at, std::string("expected a point [x, y] in metres, got ") +
                                 (q ? "an array of " + std::to_string(q->size()) + " elements"
                                    : std::string(type_name(e.type()))));
      out.emplace_back(number_of(*q->get(0), at + "[0]"), number_of(*q->get(1), at + "[1]"));
    }
    return out;
  }

  template <class T>
  T required(std::optional<T> value, const toml::source_region& table_region, const std::string& key,
             const char* what) const {
    if (!value) fail(table_region, key, std::string("missing; expected ") + what);
    return *value;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  const std::string& text_;
  std::map<std::string, toml::source_region> regions_;
};

Scene read_scene(const toml::table& root, const std::string& file, const std::string& text) {
  SceneReader r(file, text);
  Scene s;
  s.source_path = file;

  r.check_keys(root, "", {"name", "description", "simulation", "start", "goal", "controller", "repulsion", "obstacles",
                          "walls", "robot", "expect", "thesis", "exact", "bullet", "sensor"});
  const toml::source_region file_region{};
  s.name = r.required(r.string(root, "", "name"), file_region, "name", "a string naming the scene");
  if (auto d = r.string(root, "", "description")) s.description = *d;

  if (auto t = r.table(root, "", "simulation")) {
    r.check_keys(*t, "simulation", {"duration_s", "control_period_s"});
    if (auto v = r.number(*t, "simulation", "duration_s")) s.duration_s = *v;
    if (auto v = r.number(*t, "simulation", "control_period_s")) s.control_period_s = *v;
  }

  {
    auto t = r.table(root, "", "start");
    if (!t) r.fail(file_region, "start", "missing; expected a [start] table with position_m = [x, y]");
    r.check_keys(*t, "start", {"position_m", "heading_deg"});
    s.start_position_m = r.required(r.point(*t, "start", "position_m"), t->source(), "start.position_m", "[x, y]");
    if (auto v = r.number(*t, "start", "heading_deg")) s.start_heading_deg = *v;
  }
  {
    auto t = r.table(root, "", "goal");
    if (!t) r.fail(file_region, "goal", "missing; expected a [goal] table with position_m = [x, y]");
    r.check_keys(*t, "goal", {"position_m", "tolerance_m"});
    s.goal_position_m = r.required(r.point(*t, "goal", "position_m"), t->source(), "goal.position_m", "[x, y]");
    if (auto v = r.number(*t, "goal", "tolerance_m")) s.goal_tolerance_m = *v;
  }

  if (auto t = r.table(root, "", "controller")) {
    r.check_keys(*t, "controller", {"stiffness_N_per_m", "damping_Ns_per_m", "steering",
                                    "steering_stiffness_Nm_per_rad", "steering_damping_factor", "law",
                                    "speed_floor_mps", "steer_limit_rad", "creep_accel_mps2", "block_b_accel",
                                    "saturation"});
    if (auto v = r.number(*t, "controller", "stiffness_N_per_m")) s.attraction.stiffness_N_per_m = *v;
    if (auto v = r.number(*t, "controller", "damping_Ns_per_m")) s.attraction.damping_Ns_per_m = *v;
    if (auto c = r.choice(*t, "controller", "steering", {"ideal", "realistic"}))
      s.steering.mode = *c == 0 ? SteeringMode::Ideal : SteeringMode::Realistic;
    if (auto v = r.number(*t, "controller", "steering_stiffness_Nm_per_rad")) s.steering.stiffness_Nm_per_rad = *v;
    if (auto v = r.number(*t, "controller", "steering_damping_factor")) s.steering.damping_factor = *v;
    if (auto c = r.choice(*t, "controller", "law", {"thesis", "curvature"}))
      s.law.law = *c == 0 ? ControlLaw::Thesis : ControlLaw::Curvature;
    if (auto v = r.number(*t, "controller", "speed_floor_mps")) s.law.speed_floor_mps = *v;
    if (auto v = r.number(*t, "controller", "steer_limit_rad")) s.law.steer_limit_rad = *v;
    if (auto v = r.number(*t, "controller", "creep_accel_mps2")) s.law.creep_accel_mps2 = *v;
    if (auto c = r.choice(*t, "controller", "saturation", {"clip", "rescale", "rescale_repulsion_first"}))
      s.law.saturation = static_cast<ForceSaturation>(*c);
    if (auto c = r.choice(*t, "controller", "block_b_accel", {"command", "feasible"}))
      s.law.block_b_accel = *c == 0 ? BlockBAccel::Command : BlockBAccel::Feasible;
  }

  if (auto t = r.table(root, "", "repulsion")) {
    r.check_keys(*t, "repulsion", {"stiffness", "damping", "influence_radius_m", "mode"});
    if (auto v = r.number(*t, "repulsion", "stiffness")) s.repulsion.stiffness_N_per_m2 = *v;
    if (auto v = r.number(*t, "repulsion", "damping")) s.repulsion.damping_Ns_per_m = *v;
    if (auto v = r.number(*t, "repulsion", "influence_radius_m")) s.repulsion.influence_radius_m = *v;
    if (auto c = r.choice(*t, "repulsion", "mode", {"nearest", "sum"}))
      s.repulsion.mode = *c == 0 ? RepulsionMode::Nearest : RepulsionMode::Sum;
  }

  // [bullet] before [[obstacles]]: obstacles without height_m take
  // bullet.obstacle_height_m.
  if (auto t = r.table(root, "", "bullet")) {
    r.check_keys(*t, "bullet",
                 {"physics_step_s", "solver", "solver_iterations", "residual_threshold_m2ps2", "friction",
                  "wheel_shape", "cm_height_m", "obstacle_height_m"});
    if (auto v = r.number(*t, "bullet", "physics_step_s")) s.bullet.physics_step_s = *v;
    if (auto c = r.choice(*t, "bullet", "solver", {"pgs", "mlcp_dantzig", "mlcp_lemke"}))
      s.bullet.solver = std::array{BulletSolver::Pgs, BulletSolver::MlcpDantzig, BulletSolver::MlcpLemke}[*c];
    if (auto v = r.integer(*t, "bullet", "solver_iterations", 1)) s.bullet.solver_iterations = static_cast<int>(*v);
    if (auto v = r.number(*t, "bullet", "residual_threshold_m2ps2")) s.bullet.residual_threshold_m2ps2 = *v;
    if (auto v = r.number(*t, "bullet", "friction")) s.bullet.friction = *v;
    if (auto c = r.choice(*t, "bullet", "wheel_shape", {"sphere", "cylinder"}))
      s.bullet.wheel_shape = *c == 0 ? WheelShape::Sphere : WheelShape::Cylinder;
    if (auto v = r.number(*t, "bullet", "cm_height_m")) s.bullet.cm_height_m = *v;
    if (auto v = r.number(*t, "bullet", "obstacle_height_m")) s.bullet.obstacle_height_m = *v;
  }

  if (const toml::node* n = root.get("obstacles")) {
    r.note("obstacles", n->source());
    const toml::array* a = n->as_array();
    if (!a) r.fail(n->source(), "obstacles", std::string("expected an array of tables [[obstacles]], got ") +
                                                 type_name(n->type()));
    if (a->size() > kMaxObstacles)
      r.fail(n->source(), "obstacles", "has " + std::to_string(a->size()) + " entries; the limit is " +
                                           std::to_string(kMaxObstacles));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string path = "obstacles[" + std::to_string(i) + "]";
      const toml::table* t = e.as_table();
      if (!t) r.fail(e.source(), path, std::string("expected a table, got ") + type_name(e.type()));
      r.note(path, t->source());
      Obstacle o;
      if (auto c = r.choice(*t, path, "shape", {"circle", "box", "polygon"}))
        o.shape = *c == 0 ? ObstacleKind::Circle : (*c == 1 ? ObstacleKind::Box : ObstacleKind::Polygon);
      switch (o.shape) {
        case ObstacleKind::Circle:
          r.check_keys(*t, path, {"shape", "center_m", "radius_m", "height_m"});
          o.center_m = r.required(r.point(*t, path, "center_m"), t->source(), path + ".center_m", "[x, y]");
          o.radius_m =
              r.required(r.number(*t, path, "radius_m"), t->source(), path + ".radius_m", "a radius in metres");
          break;
        case ObstacleKind::Box: {
          r.check_keys(*t, path, {"shape", "center_m", "size_m", "yaw_deg", "height_m"});
          o.center_m = r.required(r.point(*t, path, "center_m"), t->source(), path + ".center_m", "[x, y]");
          const auto size = r.required(r.pair(*t, path, "size_m", "[length, width] in metres"), t->source(),
                                       path + ".size_m", "[length, width] in metres");
          o.length_m = size[0];
          o.width_m = size[1];
          o.yaw_deg = r.number(*t, path, "yaw_deg").value_or(0.0);
          break;
        }
        case ObstacleKind::Polygon:
          r.check_keys(*t, path, {"shape", "vertices_m", "height_m"});
          o.vertices_m = r.required(r.points(*t, path, "vertices_m"), t->source(), path + ".vertices_m",
                                    "[[x, y], ...], at least 3 vertices");
          break;
        case ObstacleKind::Wall:
          break;
      }
      o.height_m = r.number(*t, path, "height_m").value_or(s.bullet.obstacle_height_m);
      s.obstacles.push_back(o);
    }
  }

  // [[walls]] after [[obstacles]]: the scene's list holds the walls last
  // (obstacle_key names them walls[j]).
  if (const toml::node* n = root.get("walls")) {
    r.note("walls", n->source());
    const toml::array* a = n->as_array();
    if (!a) r.fail(n->source(), "walls", std::string("expected an array of tables [[walls]], got ") +
                                             type_name(n->type()));
    if (a->size() + s.obstacles.size() > kMaxObstacles)
      r.fail(n->source(), "walls", "has " + std::to_string(a->size()) + " entries beside " +
                                       std::to_string(s.obstacles.size()) + " obstacles; the limit of both is " +
                                       std::to_string(kMaxObstacles));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string path = "walls[" + std::to_string(i) + "]";
      const toml::table* t = e.as_table();
      if (!t) r.fail(e.source(), path, std::string("expected a table, got ") + type_name(e.type()));
      r.note(path, t->source());
      r.check_keys(*t, path, {"from_m", "to_m", "thickness_m", "height_m"});
      Obstacle o;
      o.shape = ObstacleKind::Wall;
      o.from_m = r.required(r.point(*t, path, "from_m"), t->source(), path + ".from_m", "[x, y]");
      o.to_m = r.required(r.point(*t, path, "to_m"), t->source(), path + ".to_m", "[x, y]");
      o.thickness_m =
          r.required(r.number(*t, path, "thickness_m"), t->source(), path + ".thickness_m", "a thickness in metres");
      o.height_m = r.number(*t, path, "height_m").value_or(s.bullet.obstacle_height_m);
      s.obstacles.push_back(o);
    }
  }

  if (auto t = r.table(root, "", "robot")) {
    std::vector<std::string> robot_keys = tricycle_param_names();
    robot_keys.insert(robot_keys.end(), {"max_drive_torque_Nm", "max_steer_torque_Nm", "max_steer_rate_radps"});
    r.check_keys(*t, "robot", robot_keys);
    if (auto v = r.number(*t, "robot", "max_drive_torque_Nm")) s.actuator_limits.max_drive_torque_Nm = *v;
    if (auto v = r.number(*t, "robot", "max_steer_torque_Nm")) s.actuator_limits.max_steer_torque_Nm = *v;
    if (auto v = r.number(*t, "robot", "max_steer_rate_radps")) s.actuator_limits.max_steer_rate_radps = *v;
    for (const auto& name : tricycle_param_names())
      if (auto v = r.number(*t, "robot", name)) {
        // A negative inertia is the struct's "derive it" sentinel, never a
        // value to accept from a file: leaving the key out derives it.
        if (*v < 0.0 && name.ends_with("_kgm2"))
          r.fail(t->get(name)->source(), "robot." + name,
                 "expected an inertia >= 0, got " + format_number(*v) +
                     " (leave the key out to derive it from the masses and lengths)");
        *tricycle_param_field(s.robot, name) = *v;
      }
  }

  if (auto t = r.table(root, "", "expect")) {
    r.check_keys(*t, "expect", {"plant", "outcome", "reach_time_s", "min_clearance_m"});
    if (auto c = r.choice(*t, "expect", "plant", {"thesis", "exact", "bullet"}))
      s.expect.plant = std::vector<std::string>{"thesis", "exact", "bullet"}[*c];
    if (auto c = r.choice(*t, "expect", "outcome", {"reached", "collided", "trapped", "timeout", "diverged"}))
      s.expect.outcome = std::vector<std::string>{"reached", "collided", "trapped", "timeout", "diverged"}[*c];
    if (auto p = r.pair(*t, "expect", "reach_time_s", "a range [lo, hi] in seconds"))
      s.expect.reach_time_s = Range{(*p)[0], (*p)[1]};
    if (auto p = r.pair(*t, "expect", "min_clearance_m", "a range [lo, hi] in metres"))
      s.expect.min_clearance_m = Range{(*p)[0], (*p)[1]};
  }

  if (auto t = r.table(root, "", "thesis")) {
    r.check_keys(*t, "thesis", {"position_integration"});
    if (auto c = r.choice(*t, "thesis", "position_integration", {"world", "literal_body"}))
      s.thesis.position = *c == 0 ? ThesisPositionIntegration::World : ThesisPositionIntegration::LiteralBody;
  }
  if (auto t = r.table(root, "", "exact")) {
    r.check_keys(*t, "exact", {"substep_s"});
    if (auto v = r.number(*t, "exact", "substep_s")) s.exact.substep_s = *v;
  }
  if (auto t = r.table(root, "", "sensor")) {
    r.check_keys(*t, "sensor", {"kind", "rays", "range_m", "noise_std_m", "beam_width_deg", "beam_rays",
                                   "dropout_probability", "seed"});
    if (auto c = r.choice(*t, "sensor", "kind", {"exact", "raycast"}))
      s.sensor.kind = *c == 0 ? SensorKind::Exact : SensorKind::Raycast;
    if (auto v = r.integer(*t, "sensor", "rays", 1)) s.sensor.rays = static_cast<int>(*v);
    if (auto v = r.number(*t, "sensor", "range_m")) s.sensor.range_m = *v;
    if (auto v = r.number(*t, "sensor", "noise_std_m")) s.sensor.noise_std_m = *v;
    if (auto v = r.number(*t, "sensor", "beam_width_deg")) s.sensor.beam_width_deg = *v;
    if (auto v = r.integer(*t, "sensor", "beam_rays", 1)) s.sensor.beam_rays = static_cast<int>(*v);
    if (auto v = r.number(*t, "sensor", "dropout_probability")) s.sensor.dropout_probability = *v;
    if (auto v = r.integer(*t, "sensor", "seed", 0)) s.sensor.seed = static_cast<unsigned>(*v);
  }

  if (auto issue = find_issue(s)) {
    const std::string note = r.given(issue->key) ? "" : " (this is the default value; set the key to change it)";
    throw InputError(r.where_key(issue->key) + ": " + issue->key + ": " + issue->message + note);
  }
  return s;
}

}  // namespace

std::string nearest_valid_name(const std::string& word, const std::vector<std::string>& names) {
  return nearest_name(word, names);
}

Scene load_scene_from_string(const std::string& toml_text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source_name + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
  return read_scene(root, source_name, toml_text);
}

Scene load_scene(const std::string& path) {
  // A regular file of bounded size: a device or a FIFO named by mistake
  // would otherwise be read without end.
  return load_scene_from_string(read_bounded_text_file(path, kMaxInputFileBytes, "scene file"), path);
}

void validate_scene(const Scene& scene) {
  if (auto issue = find_issue(scene)) {
    const std::string file = scene.source_path.empty() ? std::string("scene '" + scene.name + "'") : scene.source_path;
    throw InputError(file + ": " + issue->key + ": " + issue->message);
  }
}

}  // namespace trike
