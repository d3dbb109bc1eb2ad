#pragma once
// A scene: everything one run needs, loaded from a TOML file (scenes/*.toml).
// Keys are documented in scenes/README.md; unknown keys are an error.

#include <optional>
#include <string>
#include <vector>

#include "bullet_world/bullet_settings.hpp"
#include "controller/control_law.hpp"
#include "controller/impedance.hpp"
#include "controller/repulsion.hpp"
#include "model/actuator_limits.hpp"
#include "model/exact_plant_options.hpp"
#include "model/obstacle.hpp"
#include "model/planar_state.hpp"
#include "model/steering_servo.hpp"
#include "model/thesis_plant_options.hpp"
#include "model/tricycle_params.hpp"

namespace trike {

enum class SensorKind { Exact, Raycast };
struct SensorSettings {
  SensorKind kind = SensorKind::Exact;
  int rays = 24;
  double range_m = 6.0;
  double noise_std_m = 0.0;  // Gaussian range noise (raycast)
  double beam_width_deg = 0.0;       // cone width of each ring direction (raycast)
  int beam_rays = 1;                 // odd sub-rays sampling the cone (raycast)
  double dropout_probability = 0.0;  // chance a return is lost (raycast)
  unsigned seed = 1;
};

// Expected outcome of a run ([expect]); checked by tests and by batch runs.
struct Range {
  double lo = 0.0, hi = 0.0;
  bool contains(double v) const { return v >= lo && v <= hi; }
};
struct Expectations {
  std::optional<std::string> plant;  // the plant they are for ("thesis", ...); unset: every plant
  std::optional<std::string> outcome;
  std::optional<Range> reach_time_s;
  std::optional<Range> min_clearance_m;
};

struct Scene {
  std::string name;
  std::string description;
  std::string source_path;  // file it was loaded from ("" when built in code)

  double duration_s = 120.0;
  double control_period_s = 0.01;

  Vec2 start_position_m = Vec2(1.0, 1.0);
  double start_heading_deg = 0.0;
  Vec2 goal_position_m = Vec2(10.0, 10.0);
  double goal_tolerance_m = 0.1;

  ImpedanceGains attraction;
  SteeringServoParams steering;
  ControlLawParams law;  // controller.law and its settings
  RepulsionParams repulsion;
  std::vector<Obstacle> obstacles;
  TricycleParams robot;
  ActuatorLimits actuator_limits;  // robot.max_drive_torque_Nm, max_steer_torque_Nm, max_steer_rate_radps

  // Each plant's options, declared beside the plant.
  ThesisLoopOptions thesis;  // [thesis]
  ExactPlantOptions exact;   // [exact]
  BulletSettings bullet;     // [bullet]
  SensorSettings sensor;

  Expectations expect;
};

}  // namespace trike
