#include "runner/plant_factory.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "model/exact_plant.hpp"
#include "model/thesis_plant.hpp"
#include "runner/exact_sensor.hpp"
#include "scene/input_error.hpp"
// PLANT HEADERS: each plant area adds its include here.
#if TRIKE_HAVE_BULLET  // TRIKE_WITH_BULLET
#include "bullet_world/bullet_plant.hpp"
#include "bullet_world/range_ring.hpp"
#endif

namespace trike {

namespace {
double heading_rad(const Scene& scene) { return scene.start_heading_deg * std::numbers::pi / 180.0; }

std::string joined_plant_names() {
  std::string s;
  for (const auto& n : plant_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

const std::vector<std::string>& plant_names() {
  // PLANT NAMES: each plant area adds its name here ("exact", "bullet").
#if TRIKE_HAVE_BULLET
  static const std::vector<std::string> names = {"thesis", "exact", "bullet"};
#else
  static const std::vector<std::string> names = {"thesis", "exact"};
#endif
  return names;
}

std::unique_ptr<Plant> make_plant(const std::string& name, const Scene& scene) {
  // Every plant applies the scene's actuator limits (model/actuator_limits.hpp).
  auto limited = [&](auto plant) {
    plant->set_actuator_limits(scene.actuator_limits);
    return std::unique_ptr<Plant>(std::move(plant));
  };
  if (name == "thesis")
    return limited(std::make_unique<ThesisPlant>(scene.robot, scene.steering, scene.thesis, scene.start_position_m,
                                                 heading_rad(scene)));
  // PLANT "exact": the exact analytic plant's area adds its branch here.
  if (name == "exact")
    return limited(std::make_unique<ExactPlant>(scene.robot, scene.steering, scene.exact, scene.start_position_m,
                                                heading_rad(scene)));
  // PLANT "bullet": the Bullet area adds its branch here.
#if TRIKE_HAVE_BULLET
  if (name == "bullet") return limited(std::make_unique<BulletPlant>(scene));
#endif
  throw InputError("--plant: unknown plant '" + name + "' (valid: " + joined_plant_names() + ")");
}

std::unique_ptr<ObstacleSensor> make_sensor(const Scene& scene) {
  switch (scene.sensor.kind) {
    case SensorKind::Exact:
      return std::make_unique<ExactSensor>(scene.obstacles, scene.sensor.range_m);
    case SensorKind::Raycast:
      // SENSOR "raycast": the Bullet area adds its branch here.
#if TRIKE_HAVE_BULLET
      return make_raycast_sensor(scene);
#else
      break;
#endif
  }
  throw InputError((scene.source_path.empty() ? std::string("scene") : scene.source_path) +
                   ": sensor.kind: the raycast sensor is not available in this build (valid: exact)");
}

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
    j["sensor"]["seed"] = scene.sensor.seed;
  }
  if (name == "thesis") {
    j["thesis"] = {{"position_integration",
                    scene.thesis.position == ThesisPositionIntegration::World ? "world" : "literal_body"}};
  }
  if (name == "exact") {
    const ReferenceDynamicsOptions dyn;  // what make_plant builds
    j["exact"] = {{"substep_s", scene.exact.substep_s},
                  {"steer_inertia_coupled", dyn.steer_inertia_coupled},
                  {"rear_wheel_yaw_inertia_kgm2", dyn.rear_wheel_yaw_inertia_kgm2},
                  {"rear_lateral_split",
                   dyn.rear_split == RearLateralSplit::EqualReaction ? "equal_reaction" : "equal_friction"},
                  {"ideal_steering", "linear ramp between commands"}};
  }
  if (name == "bullet") {
    j["bullet"] = {{"physics_step_s", scene.bullet.physics_step_s},
                   {"solver", bullet_solver_name(scene.bullet.solver)},
                   {"solver_iterations", scene.bullet.solver_iterations},
                   {"residual_threshold_m2ps2", scene.bullet.residual_threshold_m2ps2},
                   {"friction", scene.bullet.friction},
                   {"wheel_shape", scene.bullet.wheel_shape == WheelShape::Sphere ? "sphere" : "cylinder"},
                   {"cm_height_m", scene.bullet.cm_height_m},
                   {"obstacle_height_m", scene.bullet.obstacle_height_m}};
  }
  // PLANT SETTINGS: a plant area adds further settings of its plant here.
#if TRIKE_HAVE_BULLET
  if (name == "bullet") j["bullet"].update(bullet_settings_json(scene));
  if (scene.sensor.kind == SensorKind::Raycast) j["sensor"].update(raycast_sensor_settings_json(scene));
#endif
  return j;
}

}  // namespace trike
