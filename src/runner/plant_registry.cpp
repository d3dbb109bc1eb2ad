#include "runner/plant_registry.hpp"

#include <numbers>

#include "model/exact_plant.hpp"
#include "model/thesis_plant.hpp"
#if TRIKE_HAVE_BULLET  // TRIKE_WITH_BULLET
#include "bullet_world/bullet_plant.hpp"
#endif

namespace trike {

namespace {

double start_heading_rad(const Scene& scene) { return scene.start_heading_deg * std::numbers::pi / 180.0; }

std::string scene_context(const Scene& scene) {
  return scene.source_path.empty() ? std::string("scene ") + scene.name : scene.source_path;
}

PlantDescriptor thesis_descriptor() {
  PlantDescriptor d;
  d.name = "thesis";
  d.make = [](const Scene& s) -> std::unique_ptr<Plant> {
    auto plant = std::make_unique<ThesisPlant>(s.robot, s.steering, s.thesis, s.start_position_m, start_heading_rad(s));
    plant->set_actuator_limits(s.actuator_limits);  // every plant applies them (model/actuator_limits.hpp)
    return plant;
  };
  d.settings_json = [](const Scene& s) {
    return nlohmann::json{{"position_integration",
                           s.thesis.position == ThesisPositionIntegration::World ? "world" : "literal_body"}};
  };
  d.toml_table = [](const Scene& s) {
    return TomlTable{
        {"position_integration", s.thesis.position == ThesisPositionIntegration::World ? "world" : "literal_body"}};
  };
  // Measured on the thesis scenes with their recording: 5 us per control period.
  d.relative_cost_per_period = 1.0;
  d.runs_every_law = false;
  return d;
}

// The reference dynamics the exact plant runs: the defaults (no scene key
// sets them yet); make and settings_json both take them from here.
ReferenceDynamicsOptions exact_dynamics(const Scene&) { return ReferenceDynamicsOptions{}; }

PlantDescriptor exact_descriptor() {
  PlantDescriptor d;
  d.name = "exact";
  d.make = [](const Scene& s) -> std::unique_ptr<Plant> {
    auto plant = std::make_unique<ExactPlant>(s.robot, s.steering, s.exact, s.start_position_m, start_heading_rad(s),
                                              exact_dynamics(s));
    plant->set_actuator_limits(s.actuator_limits);
    return plant;
  };
  d.settings_json = [](const Scene& s) {
    const ReferenceDynamicsOptions dyn = exact_dynamics(s);  // what make builds with
    return nlohmann::json{{"substep_s", s.exact.substep_s},
                          {"steer_inertia_coupled", dyn.steer_inertia_coupled},
                          {"rear_wheel_yaw_inertia_kgm2", dyn.rear_wheel_yaw_inertia_kgm2},
                          {"rear_lateral_split",
                           dyn.rear_split == RearLateralSplit::EqualReaction ? "equal_reaction" : "equal_friction"},
                          {"ideal_steering", "linear ramp between commands"}};
  };
  d.toml_table = [](const Scene& s) { return TomlTable{{"substep_s", s.exact.substep_s}}; };
  d.relative_cost_per_period = 2.0;  // 11 us per control period
  return d;
}

// Without Bullet (TRIKE_WITH_BULLET off) the entry stays for its scene table,
// which scenes may hold in any build, but it builds nothing.
PlantDescriptor bullet_descriptor() {
  PlantDescriptor d;
  d.name = "bullet";
#if TRIKE_HAVE_BULLET
  d.make = [](const Scene& s) -> std::unique_ptr<Plant> {
    auto plant = std::make_unique<BulletPlant>(bullet_plant_setup(s));
    plant->set_actuator_limits(s.actuator_limits);
    return plant;
  };
#endif
  d.settings_json = [](const Scene& s) {
    nlohmann::json j = {{"physics_step_s", s.bullet.physics_step_s},
                        {"solver", bullet_solver_name(s.bullet.solver)},
                        {"solver_iterations", s.bullet.solver_iterations},
                        {"residual_threshold_m2ps2", s.bullet.residual_threshold_m2ps2},
                        {"friction", s.bullet.friction},
                        {"wheel_shape", s.bullet.wheel_shape == WheelShape::Sphere ? "sphere" : "cylinder"},
                        {"cm_height_m", s.bullet.cm_height_m},
                        {"obstacle_height_m", s.bullet.obstacle_height_m}};
#if TRIKE_HAVE_BULLET
    j.update(bullet_settings_json(s.robot, s.steering, s.bullet));
#endif
    return j;
  };
  d.toml_table = [](const Scene& s) {
    return TomlTable{{"physics_step_s", s.bullet.physics_step_s},
                     {"solver", bullet_solver_name(s.bullet.solver)},
                     {"solver_iterations", static_cast<long long>(s.bullet.solver_iterations)},
                     {"residual_threshold_m2ps2", s.bullet.residual_threshold_m2ps2},
                     {"friction", s.bullet.friction},
                     {"wheel_shape", s.bullet.wheel_shape == WheelShape::Sphere ? "sphere" : "cylinder"},
                     {"cm_height_m", s.bullet.cm_height_m},
                     {"obstacle_height_m", s.bullet.obstacle_height_m}};
  };
  d.relative_cost_per_period = 40.0;  // about 200 us per control period
  return d;
}

}  // namespace

#if TRIKE_HAVE_BULLET
BulletPlantSetup bullet_plant_setup(const Scene& s) {
  BulletPlantSetup setup;
  setup.robot = s.robot;
  setup.servo = s.steering;
  setup.settings = s.bullet;
  setup.obstacles = s.obstacles;
  setup.start_position_m = s.start_position_m;
  setup.start_heading_rad = start_heading_rad(s);
  setup.control_period_s = s.control_period_s;
  setup.context = scene_context(s);
  return setup;
}
#endif

const std::vector<PlantDescriptor>& plant_registry() {
  // PLANTS: one line per plant, in the order they are listed and run.
  static const std::vector<PlantDescriptor> registry = {thesis_descriptor(), exact_descriptor(), bullet_descriptor()};
  return registry;
}

const PlantDescriptor* find_plant_descriptor(const std::string& name) {
  for (const PlantDescriptor& d : plant_registry())
    if (d.name == name) return &d;
  return nullptr;
}

}  // namespace trike
