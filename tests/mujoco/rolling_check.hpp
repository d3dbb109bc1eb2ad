#pragma once
// The open-loop checks of tests/bullet_test.cpp (constant drive torque,
// constant steering) replayed from command files on the exact plant, on
// Bullet and on the exported MJCF in MuJoCo, against the closed forms of
// rolling without slip (scenarios below). Each run lasts 10 s from (0, 0),
// heading 0, on open ground.

#include <string>
#include <vector>

#include "export/mjcf_export.hpp"
#include "model/planar_state.hpp"
#include "runner/command_file.hpp"
#include "scene/scene.hpp"

namespace trike {

inline constexpr double kRollingCheckDuration_s = 10.0;

struct RollingScenario {
  std::string name;
  std::string commands_file;  // in tests/mujoco/
  SteeringMode steering = SteeringMode::Ideal;
  double drive_torque_Nm = 0.0;  // straight: held for the whole run
  double steer_rad = 0.0;        // turn: the constant steering command
};

// straight  straight_commands.csv: tau_1 = 0.5 N m from rest, delta = 0;
//           v(t) = tau_1 t / (r_w1 M_eff), M_eff = M + I_w1/r_w1^2 + 2 I_w2/r_w2^2
//           (power balance, tests/bullet_test.cpp).
// turn      turn_commands.csv: delta = 0.2 rad steered at rest, tau_1 = 0.3 N m
//           for 2 s, then coasting: the rear axle's midpoint turns on a
//           circle of radius b / tan(delta). Ideal servo.
// turn_realistic  the same commands through the realistic servo (k_s = 0.5
//           N m/rad, TRAJ.C's b_s): the exported servo law in MuJoCo.
const std::vector<RollingScenario>& rolling_scenarios();

// Open ground, start (0, 0) heading 0, 10 s, every other setting at its
// default (the scene of tests/bullet_test.cpp), with the scenario's servo.
// physics_step_s > 0 replaces [bullet] physics_step_s (Bullet's and the MJCF's step).
Scene rolling_check_scene(const RollingScenario& scenario, double physics_step_s = 0.0);

// What one plant did over one scenario.
struct RollingRun {
  std::string plant;                    // "exact", "bullet", "mujoco"
  PlanarState final_state;              // at kRollingCheckDuration_s
  double final_speed_mps = 0.0;         // |CM velocity| at the end
  double speed_at_second_row_mps = 0.0; // |CM velocity| when the command file's second row starts (turns:
                                        // after steering at rest); 0 for a one-row file
  double turn_radius_m = 0.0;           // rear-axle midpoint speed / |yaw rate| at the end (inf when straight)
  // Wheel slip (engines; zero on the exact plant), sampled at the end of
  // every control period: velocity of each wheel's material point at its
  // contact, along its rolling direction and its axle.
  double max_lateral_slip_mps = 0.0;    // largest |lateral slip| of any wheel over the run
  double max_rolling_slip_mps = 0.0;    // largest |rolling slip| of any wheel over the run
  double final_lateral_slip_mps = 0.0;  // largest |lateral slip| of any wheel at the end
  double final_rolling_slip_mps = 0.0;  // largest |rolling slip| of any wheel at the end
  double cm_height_change_m = 0.0;      // frame CM height at the end minus at the start (contact penetration)
  double total_mass_kg = 0.0;           // the plant's vehicle mass (the engines add the token fork)
};

// Runs the scenario's command file on the named plant ("exact", "bullet" or
// "mujoco") for kRollingCheckDuration_s in control periods of the scene.
// MuJoCo runs export_mjcf(scene, contact).
RollingRun run_rolling_check(const std::string& plant, const Scene& scene, const RollingScenario& scenario,
                             const MjcfContact& contact = {});

// The closed forms, for the scene's robot and a vehicle mass.
double straight_speed_closed_form_mps(const TricycleParams& p, double total_mass_kg, double torque_Nm, double t_s);
double turn_radius_closed_form_m(const TricycleParams& p, double steer_rad);

}  // namespace trike
