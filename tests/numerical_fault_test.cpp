// Numerical faults handled, not hidden: the standstill singularity of Block A,
// steering at +-90 deg, a singular (or ill-conditioned) 5x5 system of Block B,
// and a Bullet state that explodes. Each either degrades as documented or ends
// the run as "diverged" with a reason at the step it happened; no NaN ever
// reaches trajectory.csv or summary.json.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "model/kinematics.hpp"
#include "model/thesis_dynamics.hpp"
#include "recording/run_dir.hpp"
#include "runner/command_file.hpp"
#include "runner/plant_factory.hpp"
#include "runner/runner.hpp"
#include "scene/scene_loader.hpp"

namespace trike {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scene from TOML text: start (1, 1) heading 0, goal (10, 10), no obstacles
// unless `extra` adds them.
Scene scene_with(const std::string& extra) {
  return load_scene_from_string("name = \"fault\"\n"
                                "simulation = { duration_s = 20.0, control_period_s = 0.01 }\n"
                                "start = { position_m = [1.0, 1.0] }\n"
                                "goal = { position_m = [10.0, 10.0] }\n" +
                                    extra,
                                "fault.toml");
}

// Writes the run and checks the files carry no non-finite number as data:
// no "nan"/"inf" cell in trajectory.csv, and summary.json parses (JSON has
// no NaN) with every numeric field finite.
nlohmann::json written_summary(const Scene& scene, const RunResult& result, const std::string& plant) {
  const fs::path dir = fs::temp_directory_path() / ("trike_numerical_fault_" + plant + "_" + scene.name);
  fs::remove_all(dir);
  write_run_dir(dir.string(), scene, result, plant_settings_json(plant, scene));
  const std::string csv = read_file(dir / "trajectory.csv");
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "summary.json"));
  for (const char* key : {"min_clearance_m", "path_length_m", "final_position_error_m", "max_abs_drive_torque_Nm"})
    if (summary[key].is_number()) {
      EXPECT_TRUE(std::isfinite(summary[key].get<double>())) << key;
    }
  fs::remove_all(dir);
  return summary;
}

RunResult run_closed(const Scene& scene, const std::string& plant_name) {
  auto plant = make_plant(plant_name, scene);
  auto sensor = make_sensor(scene);
  ThesisController controller = make_controller(scene);
  return run_closed_loop(scene, *plant, *sensor, controller);
}

// ------------------------------------------------------------------ Block A
TEST(BlockAStandstill, VanishingForwardSpeedWithSideSpeedSteersToNinetyDegreesFinitely) {
  // Eq. 3.34 delta = atan(v_y b / (v_x c)) is 0/0 only at v = 0; with v_x -> 0
  // and v_y != 0 the four-quadrant form tends to +-pi/2 without dividing by
  // v_x. By hand (b = 0.4, c = 0.2667, r_w1 = 0.07): v_y = 0.5 gives
  // theta-dot = v_y / c = 1.875 rad/s and omega_1 = (v_y b / c) / r_w1
  // = 0.75 / 0.07 = 10.714 rad/s (eq. 3.38). Tolerances: 1e-12 relative,
  // the round-off of three operations.
  const TricycleParams p;
  for (double vx : {0.0, 1e-300, 4.9e-324, 1e-12}) {
    const WheelKinematics k = inverse_kinematics(p, Vec2(vx, 0.5));
    EXPECT_NEAR(k.steer_rad, kPi / 2, 1e-11) << vx;
    EXPECT_NEAR(k.yaw_rate_radps, 0.5 / p.rear_axle_to_cm_m, 1e-12) << vx;
    EXPECT_NEAR(k.omega1_radps, 0.5 * p.wheelbase_m / p.rear_axle_to_cm_m / p.front_wheel_radius_m, 1e-11) << vx;
    const WheelKinematics m = inverse_kinematics(p, Vec2(vx, -0.5));
    EXPECT_NEAR(m.steer_rad, -kPi / 2, 1e-11) << vx;
  }
  // v = 0 exactly: delta = 0 by convention (ERRATA.md), every output finite and zero.
  const WheelKinematics z = inverse_kinematics(p, Vec2(0.0, 0.0));
  EXPECT_EQ(z.steer_rad, 0.0);
  EXPECT_EQ(z.omega1_radps, 0.0);
  EXPECT_EQ(z.yaw_rate_radps, 0.0);
  // Subnormal speeds: finite outputs, no overflow in hypot or the atan2 ratio.
  for (const Vec2& v : {Vec2(4.9e-324, 4.9e-324), Vec2(-4.9e-324, 0.0), Vec2(1e-310, -1e-310)}) {
    const WheelKinematics k = inverse_kinematics(p, v);
    EXPECT_TRUE(std::isfinite(k.steer_rad) && std::isfinite(k.omega1_radps) && std::isfinite(k.omega2_radps) &&
                std::isfinite(k.omega3_radps) && std::isfinite(k.yaw_rate_radps));
  }
}

// ---------------------------------------------------------- steering +-90 deg
TEST(SteeringAtNinetyDegrees, BlockBStaysSolvedAndContinuous) {
  // At delta = +-pi/2 the front wheel rolls across the frame: eq. 3.56 stays
  // regular (|det| is >= 0.35 of Hadamard's bound over every delta for the
  // shipped robot, src/model/thesis_dynamics.cpp), so tau_1 is finite and continuous through pi/2. 1e-6 N m:
  // the change of tau over 1e-9 rad, with |d tau / d delta| below 1e3 N m/rad.
  const TricycleParams p;
  for (double centre : {kPi / 2, -kPi / 2}) {
    const ThesisInverseDynamicsInput at{Vec2(0.1, 0.05), 1.0, 0.2, centre};
    ThesisInverseDynamicsInput before = at, after = at;
    before.steer_rad -= 1e-9;
    after.steer_rad += 1e-9;
    const auto a = thesis_inverse_dynamics(p, at), b = thesis_inverse_dynamics(p, before),
               c = thesis_inverse_dynamics(p, after);
    ASSERT_TRUE(a.solved && b.solved && c.solved);
    EXPECT_TRUE(std::isfinite(a.drive_torque_Nm));
    EXPECT_NEAR(b.drive_torque_Nm, a.drive_torque_Nm, 1e-6);
    EXPECT_NEAR(c.drive_torque_Nm, a.drive_torque_Nm, 1e-6);
  }
  // Forward kinematics at pi/2: v_x = r omega cos(pi/2) ~ 1e-17, no blow-up.
  const BodyTwist t = forward_kinematics_front(p, 10.0, kPi / 2);
  EXPECT_NEAR(t.velocity_mps.x(), 0.0, 1e-15);
  EXPECT_NEAR(t.yaw_rate_radps, 0.07 * 10.0 / p.wheelbase_m, 1e-12);
}

TEST(SteeringAtNinetyDegrees, GoalBesideTheRobotIsRunWithFiniteRowsOnEveryPlant) {
  // The goal straight to the left of the robot (heading 0): the first
  // velocity is pure v_y, so Block A commands delta = +90 deg at once.
  for (const std::string plant : {"thesis", "exact", "bullet"}) {
    const Scene scene = load_scene_from_string(
        "name = \"beside_" + plant + "\"\nsimulation = { duration_s = 20.0, control_period_s = 0.01 }\n"
        "start = { position_m = [1.0, 1.0] }\ngoal = { position_m = [1.0, 4.0] }\n"
        "controller = { stiffness_N_per_m = 1.5, damping_Ns_per_m = 10.954451150103322 }\n",
        "beside.toml");
    const RunResult r = run_closed(scene, plant);
    ASSERT_GE(r.rows.size(), 2u) << plant;
    EXPECT_NEAR(std::abs(r.rows[1].command.steer_cmd_rad), kPi / 2, 0.2) << plant;  // it did steer sideways
    const nlohmann::json summary = written_summary(scene, r, plant);
    // Whatever the outcome, a diverged run must say why.
    if (r.summary.outcome == Outcome::Diverged) {
      EXPECT_TRUE(summary["reason"].is_string()) << plant;
    }
  }
}

// ------------------------------------------------------------------ Block B
TEST(BlockBSingular, IllConditionedSystemIsReportedUnsolvedNotAsHugeTorques) {
  // With c -> 0 (CM on the rear axle) or I_cm -> inf, q2 = q5 = q6 = q9 -> 0
  // and q10 -> q1, so row 4 of eq. 3.56 tends to q1 times row 2: singular.
  // Before the conditioning check, c = 1e-12 m "solved" to tau_1 = 2e9 N m.
  const ThesisInverseDynamicsInput in{Vec2(0.1, 0.05), 1.0, 0.2, 0.3};
  TricycleParams on_the_axle;
  on_the_axle.rear_axle_to_cm_m = 1e-12;
  EXPECT_TRUE(on_the_axle.validate().empty());  // a legal, if absurd, robot
  EXPECT_FALSE(thesis_inverse_dynamics(on_the_axle, in).solved);
  TricycleParams unturnable;
  unturnable.frame_yaw_inertia_kgm2 = 1e15;
  EXPECT_FALSE(thesis_inverse_dynamics(unturnable, in).solved);
  // The shipped robot and a moderately odd one stay solved.
  EXPECT_TRUE(thesis_inverse_dynamics(TricycleParams{}, in).solved);
  TricycleParams light;
  light.frame_mass_kg = 0.01;
  EXPECT_TRUE(thesis_inverse_dynamics(light, in).solved);
}

TEST(BlockBSingular, EndsTheRunAsDivergedAtTheFirstStepOnEveryPlant) {
  // The controller's Block B is unsolvable from t = 0, so each plant's run
  // ends there with a reason, instead of driving on with tau_1 = 0.
  for (const std::string plant : {"thesis", "exact", "bullet"}) {
    Scene scene = scene_with("[robot]\nframe_yaw_inertia_kgm2 = 1.0e15\n");
    scene.name = "singular_" + plant;
    const RunResult r = run_closed(scene, plant);
    EXPECT_EQ(r.summary.outcome, Outcome::Diverged) << plant;
    ASSERT_TRUE(r.summary.reason.has_value()) << plant;
    EXPECT_NE(r.summary.reason->find("at t = 0 s"), std::string::npos) << *r.summary.reason;
    EXPECT_NE(r.summary.reason->find("eq. 3.56"), std::string::npos) << *r.summary.reason;
    EXPECT_EQ(r.summary.steps, 0) << plant;
    const nlohmann::json summary = written_summary(scene, r, plant);
    EXPECT_EQ(summary["outcome"], "diverged");
    EXPECT_EQ(summary["reason"], *r.summary.reason);
  }
}

// ------------------------------------------------------------------- Bullet
TEST(BulletExplodes, HugeTorqueOnAGrippyFloorEndsAsDivergedWithTheSpeed) {
  // 1e5 N m on a 0.07 m wheel with friction coefficient 1000: the engine
  // accelerates the frame far beyond any plausible speed within a second.
  Scene scene = scene_with("[bullet]\nfriction = 1000.0\n");
  scene.name = "exploding";
  // Held to the end of the scene (open loop ends at the schedule's last row).
  const CommandSchedule schedule({CommandRow{0.0, Actuation{1e5, 0.0}}, CommandRow{20.0, Actuation{1e5, 0.0}}},
                                 "huge torque");
  auto plant = make_plant("bullet", scene);
  auto sensor = make_sensor(scene);
  const RunResult r = run_open_loop(scene, *plant, *sensor, schedule);
  EXPECT_EQ(r.summary.outcome, Outcome::Diverged);
  ASSERT_TRUE(r.summary.reason.has_value());
  EXPECT_NE(r.summary.reason->find("exceeds"), std::string::npos) << *r.summary.reason;
  EXPECT_LT(r.rows.back().t_s, scene.duration_s);
  const nlohmann::json summary = written_summary(scene, r, "bullet");
  EXPECT_EQ(summary["outcome"], "diverged");
}

}  // namespace
}  // namespace trike
