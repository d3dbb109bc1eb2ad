#include "runner/plant_factory.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "runner/exact_sensor.hpp"
#include "runner/plant_registry.hpp"
#include "scene/input_error.hpp"
#if TRIKE_HAVE_BULLET  // TRIKE_WITH_BULLET
#include "bullet_world/range_ring.hpp"
#endif

namespace trike {

#if TRIKE_HAVE_BULLET
RangeRingSettings range_ring_settings(const Scene& scene) {
  RangeRingSettings s;
  s.rays = scene.sensor.rays;
  s.range_m = scene.sensor.range_m;
  s.noise_std_m = scene.sensor.noise_std_m;
  s.beam_width_deg = scene.sensor.beam_width_deg;
  s.beam_rays = scene.sensor.beam_rays;
  s.dropout_probability = scene.sensor.dropout_probability;
  s.seed = scene.sensor.seed;
  s.sensor_height_m = scene.bullet.cm_height_m;
  return s;
}
#endif

namespace {
std::string joined_plant_names() {
  std::string s;
  for (const auto& n : plant_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

const std::vector<std::string>& plant_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const PlantDescriptor& d : plant_registry())
      if (d.make) n.push_back(d.name);
    return n;
  }();
  return names;
}

std::unique_ptr<Plant> make_plant(const std::string& name, const Scene& scene) {
  if (const PlantDescriptor* d = find_plant_descriptor(name); d && d->make) return d->make(scene);
  throw InputError("--plant: unknown plant '" + name + "' (valid: " + joined_plant_names() + ")");
}

std::unique_ptr<ObstacleSensor> make_sensor(const Scene& scene) {
  switch (scene.sensor.kind) {
    case SensorKind::Exact:
      return std::make_unique<ExactSensor>(scene.obstacles, scene.sensor.range_m);
    case SensorKind::Raycast:
#if TRIKE_HAVE_BULLET
      return make_raycast_sensor(scene);
#else
      break;
#endif
  }
  throw InputError((scene.source_path.empty() ? std::string("scene") : scene.source_path) +
                   ": sensor.kind: the raycast sensor is not available in this build (valid: exact)");
}

#if TRIKE_HAVE_BULLET
std::unique_ptr<ObstacleSensor> make_raycast_sensor(const Scene& scene) {
  return make_raycast_sensor(scene.obstacles, scene.bullet.obstacle_height_m, range_ring_settings(scene));
}

nlohmann::json raycast_sensor_settings_json(const Scene& scene) {
  return raycast_sensor_settings_json(range_ring_settings(scene));
}
#endif

ThesisController make_controller(const Scene& scene) {
  ControllerParams params;
  params.attraction = scene.attraction;
  params.repulsion = scene.repulsion;
  params.goal_m = scene.goal_position_m;
  params.control_period_s = scene.control_period_s;
  params.law = scene.law;
  params.law.max_drive_torque_Nm = scene.actuator_limits.max_drive_torque_Nm;  // what rescaling fits tau_1 to
  return ThesisController(scene.robot, params);
}

nlohmann::json plant_settings_json(const std::string& name, const Scene& scene) {
  nlohmann::json j;
  j["plant"] = name;
  j["controller"] = {{"stiffness_N_per_m", scene.attraction.stiffness_N_per_m},
                     {"damping_Ns_per_m", scene.attraction.damping_Ns_per_m},
                     {"steering", scene.steering.mode == SteeringMode::Ideal ? "ideal" : "realistic"},
                     {"steering_stiffness_Nm_per_rad", scene.steering.stiffness_Nm_per_rad},
                     {"steering_damping_factor", scene.steering.damping_factor},
                     {"law", scene.law.law == ControlLaw::Thesis ? "thesis" : "curvature"},
                     {"speed_floor_mps", scene.law.speed_floor_mps},
                     {"steer_limit_rad", scene.law.steer_limit_rad},
                     {"creep_accel_mps2", scene.law.creep_accel_mps2},
                     {"block_b_accel", scene.law.block_b_accel == BlockBAccel::Command ? "command" : "feasible"},
                     {"saturation", to_string(scene.law.saturation)}};
  const auto limit = [](double v) { return v < ActuatorLimits::kUnlimited ? nlohmann::json(v) : nlohmann::json(nullptr); };
  j["actuator_limits"] = {{"max_drive_torque_Nm", limit(scene.actuator_limits.max_drive_torque_Nm)},
                          {"max_steer_torque_Nm", limit(scene.actuator_limits.max_steer_torque_Nm)},
                          {"max_steer_rate_radps", limit(scene.actuator_limits.max_steer_rate_radps)}};
  j["repulsion"] = {{"stiffness", scene.repulsion.stiffness_N_per_m2},
                    {"damping", scene.repulsion.damping_Ns_per_m},
                    {"influence_radius_m", scene.repulsion.influence_radius_m},
                    {"mode", scene.repulsion.mode == RepulsionMode::Nearest ? "nearest" : "sum"}};
  j["sensor"] = {{"kind", scene.sensor.kind == SensorKind::Exact ? "exact" : "raycast"},
                 {"range_m", scene.sensor.range_m}};
  if (scene.sensor.kind == SensorKind::Raycast) {
    j["sensor"]["rays"] = scene.sensor.rays;
    j["sensor"]["noise_std_m"] = scene.sensor.noise_std_m;
    j["sensor"]["beam_width_deg"] = scene.sensor.beam_width_deg;
    j["sensor"]["beam_rays"] = scene.sensor.beam_rays;
    j["sensor"]["dropout_probability"] = scene.sensor.dropout_probability;
    j["sensor"]["seed"] = scene.sensor.seed;
  }
  if (const PlantDescriptor* d = find_plant_descriptor(name)) j[name] = d->settings_json(scene);
#if TRIKE_HAVE_BULLET
  if (scene.sensor.kind == SensorKind::Raycast) j["sensor"].update(raycast_sensor_settings_json(scene));
#endif
  return j;
}

}  // namespace trike
