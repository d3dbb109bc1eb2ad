#include "recording/scene_toml.hpp"

#include <sstream>

#include "recording/text_format.hpp"
#include "runner/plant_registry.hpp"

namespace trike {

namespace {
std::string f(double v) { return format_toml_float(v); }
std::string point(const Vec2& p) { return "[" + f(p.x()) + ", " + f(p.y()) + "]"; }
std::string range(const Range& r) { return "[" + f(r.lo) + ", " + f(r.hi) + "]"; }
std::string scalar(const TomlScalar& v) {
  if (const double* d = std::get_if<double>(&v)) return f(*d);
  if (const long long* i = std::get_if<long long>(&v)) return std::to_string(*i);
  return toml_quoted(std::get<std::string>(v));
}
}  // namespace

std::string scene_to_toml(const Scene& s) {
  std::ostringstream o;
  o << "# Resolved scene: every key, defaults included.\n";
  if (!s.source_path.empty()) o << "# Loaded from " << s.source_path << "\n";
  o << "name = " << toml_quoted(s.name) << "\n";
  o << "description = " << toml_quoted(s.description) << "\n";

  o << "\n[simulation]\n";
  o << "duration_s = " << f(s.duration_s) << "\n";
  o << "control_period_s = " << f(s.control_period_s) << "\n";

  o << "\n[start]\n";
  o << "position_m = " << point(s.start_position_m) << "\n";
  o << "heading_deg = " << f(s.start_heading_deg) << "\n";

  o << "\n[goal]\n";
  o << "position_m = " << point(s.goal_position_m) << "\n";
  o << "tolerance_m = " << f(s.goal_tolerance_m) << "\n";

  o << "\n[controller]\n";
  o << "stiffness_N_per_m = " << f(s.attraction.stiffness_N_per_m) << "\n";
  o << "damping_Ns_per_m = " << f(s.attraction.damping_Ns_per_m) << "\n";
  o << "steering = " << (s.steering.mode == SteeringMode::Ideal ? "\"ideal\"" : "\"realistic\"") << "\n";
  o << "steering_stiffness_Nm_per_rad = " << f(s.steering.stiffness_Nm_per_rad) << "\n";
  o << "steering_damping_factor = " << f(s.steering.damping_factor) << "\n";
  o << "law = " << (s.law.law == ControlLaw::Thesis ? "\"thesis\"" : "\"curvature\"") << "\n";
  o << "speed_floor_mps = " << f(s.law.speed_floor_mps) << "\n";
  o << "steer_limit_rad = " << f(s.law.steer_limit_rad) << "\n";
  o << "creep_accel_mps2 = " << f(s.law.creep_accel_mps2) << "\n";
  o << "block_b_accel = " << (s.law.block_b_accel == BlockBAccel::Command ? "\"command\"" : "\"feasible\"") << "\n";
  o << "saturation = " << toml_quoted(to_string(s.law.saturation)) << "\n";

  o << "\n[repulsion]\n";
  o << "stiffness = " << f(s.repulsion.stiffness_N_per_m2) << "\n";
  o << "damping = " << f(s.repulsion.damping_Ns_per_m) << "\n";
  o << "influence_radius_m = " << f(s.repulsion.influence_radius_m) << "\n";
  o << "mode = " << (s.repulsion.mode == RepulsionMode::Nearest ? "\"nearest\"" : "\"sum\"") << "\n";

  // [[obstacles]] in list order, then [[walls]]: the loader reads them back
  // into the same list (walls last) when the walls come last in it.
  for (const Obstacle& ob : s.obstacles) {
    if (ob.shape == ObstacleKind::Wall) continue;
    o << "\n[[obstacles]]\n";
    switch (ob.shape) {
      case ObstacleKind::Circle:
        // No shape key: the default, so that circle scenes read as before.
        o << "center_m = " << point(ob.center_m) << "\n";
        o << "radius_m = " << f(ob.radius_m) << "\n";
        break;
      case ObstacleKind::Box:
        o << "shape = \"box\"\n";
        o << "center_m = " << point(ob.center_m) << "\n";
        o << "size_m = [" << f(ob.length_m) << ", " << f(ob.width_m) << "]\n";
        o << "yaw_deg = " << f(ob.yaw_deg) << "\n";
        break;
      case ObstacleKind::Polygon: {
        o << "shape = \"polygon\"\n";
        o << "vertices_m = [";
        for (std::size_t k = 0; k < ob.vertices_m.size(); ++k) o << (k ? ", " : "") << point(ob.vertices_m[k]);
        o << "]\n";
        break;
      }
      case ObstacleKind::Wall:
        break;
    }
    o << "height_m = " << f(ob.height_m) << "\n";
  }
  for (const Obstacle& ob : s.obstacles) {
    if (ob.shape != ObstacleKind::Wall) continue;
    o << "\n[[walls]]\n";
    o << "from_m = " << point(ob.from_m) << "\n";
    o << "to_m = " << point(ob.to_m) << "\n";
    o << "thickness_m = " << f(ob.thickness_m) << "\n";
    o << "height_m = " << f(ob.height_m) << "\n";
  }

  o << "\n[robot]\n";
  TricycleParams robot = s.robot;
  for (const auto& name : tricycle_param_names()) {
    const double v = *tricycle_param_field(robot, name);
    // A negative inertia means "derived from the masses and lengths as in
    // Appendix D": leave it derived, so that editing a mass here still works.
    if (v < 0.0)
      o << "# " << name << " derived from the masses and lengths\n";
    else
      o << name << " = " << f(v) << "\n";
  }
  // No limit is the absence of the key (TOML's inf would do, but a reader need not know it).
  const auto limit = [&](const char* name, double v) {
    if (v == ActuatorLimits::kUnlimited) o << "# " << name << " unlimited\n";
    else o << name << " = " << f(v) << "\n";
  };
  limit("max_drive_torque_Nm", s.actuator_limits.max_drive_torque_Nm);
  limit("max_steer_torque_Nm", s.actuator_limits.max_steer_torque_Nm);
  limit("max_steer_rate_radps", s.actuator_limits.max_steer_rate_radps);

  if (s.expect.outcome || s.expect.reach_time_s || s.expect.min_clearance_m) {
    o << "\n[expect]\n";
    if (s.expect.plant) o << "plant = " << toml_quoted(*s.expect.plant) << "\n";
    if (s.expect.outcome) o << "outcome = " << toml_quoted(*s.expect.outcome) << "\n";
    if (s.expect.reach_time_s) o << "reach_time_s = " << range(*s.expect.reach_time_s) << "\n";
    if (s.expect.min_clearance_m) o << "min_clearance_m = " << range(*s.expect.min_clearance_m) << "\n";
  }

  // Each plant's table, in registration order.
  for (const PlantDescriptor& plant : plant_registry()) {
    o << "\n[" << plant.name << "]\n";
    for (const auto& [key, value] : plant.toml_table(s)) o << key << " = " << scalar(value) << "\n";
  }

  o << "\n[sensor]\n";
  o << "kind = " << (s.sensor.kind == SensorKind::Exact ? "\"exact\"" : "\"raycast\"") << "\n";
  o << "rays = " << s.sensor.rays << "\n";
  o << "range_m = " << f(s.sensor.range_m) << "\n";
  o << "noise_std_m = " << f(s.sensor.noise_std_m) << "\n";
  o << "beam_width_deg = " << f(s.sensor.beam_width_deg) << "\n";
  o << "beam_rays = " << s.sensor.beam_rays << "\n";
  o << "dropout_probability = " << f(s.sensor.dropout_probability) << "\n";
  o << "seed = " << s.sensor.seed << "\n";
  return o.str();
}

}  // namespace trike
