#include "rolling_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "bullet_world/bullet_plant.hpp"
#include "runner/plant_registry.hpp"
#include "scene/scene.hpp"
#include "mujoco_tricycle.hpp"
#include "runner/plant_factory.hpp"
#include "../controller_drive.hpp"

namespace trike {
namespace {

double turn_radius_of(const PlanarState& s, const TricycleParams& p) {
  const Vec2 y_body = body_to_world(s.heading_rad).col(1);
  // Rear axle midpoint velocity: v_cm + theta-dot k x (-c x_body).
  const Vec2 v_axle = s.velocity_mps - s.yaw_rate_radps * p.rear_axle_to_cm_m * y_body;
  if (s.yaw_rate_radps == 0.0) return std::numeric_limits<double>::infinity();
  return v_axle.norm() / std::abs(s.yaw_rate_radps);
}

}  // namespace

const std::vector<RollingScenario>& rolling_scenarios() {
  static const std::vector<RollingScenario> list = {
      {"straight", "straight_commands.csv", SteeringMode::Ideal, 0.5, 0.0},
      {"turn", "turn_commands.csv", SteeringMode::Ideal, 0.0, 0.2},
      {"turn_realistic", "turn_commands.csv", SteeringMode::Realistic, 0.0, 0.2},
  };
  return list;
}

Scene rolling_check_scene(const RollingScenario& scenario, double physics_step_s) {
  Scene s;
  s.name = "rolling_check_" + scenario.name;
  s.start_position_m = Vec2(0.0, 0.0);
  s.start_heading_deg = 0.0;
  s.goal_position_m = Vec2(100.0, 100.0);  // never reached: the runs are open loop
  s.steering.mode = scenario.steering;
  s.steering.stiffness_Nm_per_rad = 0.5;   // the thesis scenes' k_s (realistic servo)
  s.duration_s = kRollingCheckDuration_s;
  s.obstacles.clear();
  if (physics_step_s > 0.0) s.bullet.physics_step_s = physics_step_s;
  return s;
}

double straight_speed_closed_form_mps(const TricycleParams& p, double total_mass_kg, double torque_Nm, double t_s) {
  const double r1 = p.front_wheel_radius_m, r2 = p.rear_wheel_radius_m;
  const double M_eff = total_mass_kg + p.I_w1() / (r1 * r1) + 2.0 * p.I_w2() / (r2 * r2);
  return torque_Nm * t_s / (r1 * M_eff);
}

double turn_radius_closed_form_m(const TricycleParams& p, double steer_rad) {
  return p.wheelbase_m / std::tan(std::abs(steer_rad));
}

RollingRun run_rolling_check(const std::string& plant, const Scene& scene, const RollingScenario& scenario,
                             const MjcfContact& contact) {
  const CommandSchedule commands =
      read_command_file(std::string(TRIKE_SOURCE_DIR) + "/tests/mujoco/" + scenario.commands_file);
  const double dt = scene.control_period_s;
  const int periods = static_cast<int>(std::lround(kRollingCheckDuration_s / dt));
  RollingRun run;
  run.plant = plant;
  const int second_row_period =
      commands.rows().size() > 1 ? static_cast<int>(std::lround(commands.rows()[1].t_s / dt)) : -1;
  auto track_slip = [&run](const Vec2& slip, bool last) {
    run.max_rolling_slip_mps = std::max(run.max_rolling_slip_mps, std::abs(slip.x()));
    run.max_lateral_slip_mps = std::max(run.max_lateral_slip_mps, std::abs(slip.y()));
    if (!last) return;
    run.final_rolling_slip_mps = std::max(run.final_rolling_slip_mps, std::abs(slip.x()));
    run.final_lateral_slip_mps = std::max(run.final_lateral_slip_mps, std::abs(slip.y()));
  };
  if (plant == "mujoco") {
    MujocoTricycle mj(export_mjcf(scene, contact), scene.steering.mode);
    run.total_mass_kg = mj.total_mass_kg();
    const double z0 = mj.frame_height_m();
    for (int k = 0; k < periods; ++k) {
      mj.advance(commands.at(k * dt), dt);
      if (k + 1 == second_row_period) run.speed_at_second_row_mps = mj.state().velocity_mps.norm();
      for (int w = 0; w < 3; ++w) track_slip(mj.contact_slip_mps(w), k + 1 == periods);
    }
    run.final_state = mj.state();
    run.cm_height_change_m = mj.frame_height_m() - z0;
  } else if (plant == "bullet") {
    BulletPlant bullet(bullet_plant_setup(scene));
    run.total_mass_kg = bullet.tricycle().total_mass_kg();
    const double z0 = bullet.tricycle().cm_position_m().z();
    for (int k = 0; k < periods; ++k) {
      ControlOutput c;
      c.actuation = commands.at(k * dt);
      advance_with(bullet, c, dt);
      if (k + 1 == second_row_period) run.speed_at_second_row_mps = bullet.state().velocity_mps.norm();
      for (int w = 0; w < 3; ++w) track_slip(bullet.tricycle().contact_slip_mps(w), k + 1 == periods);
    }
    run.final_state = bullet.state();
    run.cm_height_change_m = bullet.tricycle().cm_position_m().z() - z0;
  } else if (plant == "exact") {
    std::unique_ptr<Plant> exact = make_plant("exact", scene);
    run.total_mass_kg = scene.robot.total_mass_kg();
    for (int k = 0; k < periods; ++k) {
      ControlOutput c;
      c.actuation = commands.at(k * dt);
      advance_with(*exact, c, dt);
      if (k + 1 == second_row_period) run.speed_at_second_row_mps = exact->state().velocity_mps.norm();
    }
    run.final_state = exact->state();
  } else {
    throw std::invalid_argument("run_rolling_check: unknown plant " + plant);
  }
  run.final_speed_mps = run.final_state.velocity_mps.norm();
  run.turn_radius_m = turn_radius_of(run.final_state, scene.robot);
  return run;
}

}  // namespace trike
