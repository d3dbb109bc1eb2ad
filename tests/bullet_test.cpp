// The Bullet plant against closed forms: statics, straight rolling, steady
// turn, and the contact readout's sign and magnitude. Real engine, no mocks.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bullet_world/bullet_plant.hpp"
#include "runner/plant_registry.hpp"
#include "scene/scene.hpp"
#include "model/numerical_fault.hpp"
#include "scene/input_error.hpp"
#include "controller_drive.hpp"

namespace trike {
namespace {

Scene open_ground_scene(SteeringMode mode) {
  Scene s;
  s.name = "bullet_test";
  s.start_position_m = Vec2(0.0, 0.0);
  s.start_heading_deg = 0.0;
  s.steering.mode = mode;
  s.obstacles.clear();
  return s;
}

ControlOutput actuation(double drive_torque_Nm, double steer_cmd_rad) {
  ControlOutput c;
  c.actuation.drive_torque_Nm = drive_torque_Nm;
  c.actuation.steer_cmd_rad = steer_cmd_rad;
  return c;
}

// Run for duration_s in control periods of 10 ms; returns the last report.
StepReport run(BulletPlant& plant, const ControlOutput& c, double duration_s) {
  StepReport last;
  const int periods = static_cast<int>(std::lround(duration_s / 0.01));
  for (int k = 0; k < periods; ++k) last = advance_with(plant, c, 0.01);
  return last;
}

TEST(BulletPlant, StaticNormalForcesBalanceTheWeightAsTheLeverRuleSays) {
  const Scene scene = open_ground_scene(SteeringMode::Ideal);
  BulletPlant plant(bullet_plant_setup(scene));
  const StepReport r = run(plant, actuation(0.0, 0.0), 1.0);
  const TricycleParams& p = scene.robot;
  const double g = kGravity_mps2;
  // Moments about the rear axle: the frame's weight acts c ahead of it, the
  // front wheel (and the token fork) sits b ahead: N1 b = m g c + m_w1 g b.
  const double N1 = g * (p.frame_mass_kg * p.rear_axle_to_cm_m / p.wheelbase_m + p.front_wheel_mass_kg + kForkMass_kg);
  const double N_rear = 0.5 * (plant.tricycle().total_mass_kg() * g - N1);
  // At rest the solver's warm-started impulses converge to the static
  // solution; 1e-4 relative leaves room for the residual settling motion
  // (contact compliance) after 1 s.
  EXPECT_NEAR(r.contact->normal_force_N[0], N1, 1e-4 * N1);
  EXPECT_NEAR(r.contact->normal_force_N[1], N_rear, 1e-4 * N_rear);
  EXPECT_NEAR(r.contact->normal_force_N[2], N_rear, 1e-4 * N_rear);
  // Nothing pushes it sideways or forward: friction (N) near zero.
  for (int w = 0; w < 3; ++w) EXPECT_LT(r.forces->friction_N[static_cast<size_t>(w)].norm(), 1e-3);
  EXPECT_LT(plant.state().velocity_mps.norm(), 1e-5);
}

// Straight run, delta = 0, constant tau_1 from rest. With rolling without
// slip the speed v of every point of the frame is shared; the wheels spin at
// v/r_i. Power balance, tau_1 omega_1 = d/dt(kinetic energy), with
//   T = 1/2 M v^2 + 1/2 I_w1 (v/r_1)^2 + 2 (1/2 I_w2 (v/r_2)^2)
// gives tau_1 v / r_1 = M_eff v v-dot with
//   M_eff = M + I_w1 / r_1^2 + 2 I_w2 / r_2^2,
// M the engine's total mass (frame, three wheels, token fork). So
// v(t) = tau_1 t / (r_1 M_eff).
TEST(BulletPlant, StraightRunSpeedMatchesTheEffectiveMass) {
  const Scene scene = open_ground_scene(SteeringMode::Ideal);
  BulletPlant plant(bullet_plant_setup(scene));
  const TricycleParams& p = scene.robot;
  const double tau_Nm = 0.5, t_s = 5.0;
  const StepReport r = run(plant, actuation(tau_Nm, 0.0), t_s);
  const double r1 = p.front_wheel_radius_m, r2 = p.rear_wheel_radius_m;
  const double M_eff = plant.tricycle().total_mass_kg() + p.I_w1() / (r1 * r1) + 2.0 * p.I_w2() / (r2 * r2);
  const double v_expected = tau_Nm * t_s / (r1 * M_eff);
  const PlanarState s = plant.state();
  ASSERT_GT(v_expected, 1.0);  // the run is not trivially at rest
  EXPECT_NEAR(s.velocity_mps.x(), v_expected, 0.01 * v_expected);  // the 1%
  EXPECT_NEAR(s.velocity_mps.y(), 0.0, 1e-6);
  // Rolling: omega_i r_i = v for each wheel, to the slip level (1e-3 m/s).
  EXPECT_NEAR(s.wheel_rate_radps[0] * r1, s.velocity_mps.x(), 1e-3);
  EXPECT_NEAR(s.wheel_rate_radps[1] * r2, s.velocity_mps.x(), 1e-3);
  EXPECT_NEAR(s.wheel_rate_radps[2] * r2, s.velocity_mps.x(), 1e-3);
  // Contact readout sign: the ground pushes the driven front wheel forward
  // and holds the rear wheels back (it spins them up). Closed form of the
  // front friction: the rest of the vehicle accelerates at a, so
  // G_x1 = (M_eff - I_w1/r_1^2) a = tau/r_1 - I_w1 a / r_1^2. 2% leaves
  // room for the one-period average of a noisy contact impulse.
  const double a = tau_Nm / (r1 * M_eff);
  const double Gx1 = tau_Nm / r1 - p.I_w1() * a / (r1 * r1);
  EXPECT_NEAR(r.forces->friction_N[0].x(), Gx1, 0.02 * Gx1);
  const double Gx_rear = -p.I_w2() * a / (r2 * r2);
  EXPECT_NEAR(r.forces->friction_N[1].x(), Gx_rear, 0.05 * std::abs(Gx_rear) + 1e-3);
  EXPECT_NEAR(r.contact->accel_realized_world_mps2.x(), a, 0.02 * a);
}

// Steady turn at constant delta: with rolling without slip the rear axle's
// midpoint moves on a circle of radius b / tan(delta) (the rear wheels
// cannot slide sideways, the front wheel rolls at delta).
class BulletWheelShape : public ::testing::TestWithParam<WheelShape> {};

TEST_P(BulletWheelShape, SteadyTurnRadiusAboutTheRearAxle) {
  Scene scene = open_ground_scene(SteeringMode::Ideal);
  scene.bullet.wheel_shape = GetParam();
  BulletPlant plant(bullet_plant_setup(scene));
  const TricycleParams& p = scene.robot;
  const double delta = 0.2;
  run(plant, actuation(0.0, delta), 0.2);     // steer first, at rest
  run(plant, actuation(0.3, delta), 2.0);     // spin up
  const StepReport r = run(plant, actuation(0.0, delta), 3.0);  // coast: steady turn
  const PlanarState s = plant.state();
  const Vec2 y_body = body_to_world(s.heading_rad).col(1);
  // Rear axle midpoint velocity, v_cm + theta-dot k x (-c x_body).
  const Vec2 v_axle = s.velocity_mps - s.yaw_rate_radps * p.rear_axle_to_cm_m * y_body;
  ASSERT_GT(v_axle.norm(), 0.2);
  const double radius = v_axle.norm() / std::abs(s.yaw_rate_radps);
  const double expected = p.wheelbase_m / std::tan(delta);
  EXPECT_NEAR(radius, expected, 0.01 * expected);  // the 1%
  EXPECT_NEAR(v_axle.dot(y_body), 0.0, 1e-3);       // the axle does not slide sideways
  for (const Vec2& slip : r.contact->slip_mps) EXPECT_LT(std::abs(slip.y()), 1e-3);
  EXPECT_NEAR(s.steer_rad, delta, 1e-6);  // the implicit motor holds delta
}
INSTANTIATE_TEST_SUITE_P(SphereAndCylinder, BulletWheelShape,
                         ::testing::Values(WheelShape::Sphere, WheelShape::Cylinder));

// PGS and Dantzig's MLCP meet the same closed forms: the straight run's speed
// (effective mass, power balance) and the steady turn's radius b / tan(delta),
// to the same bounds. Dantzig's solve fails on about half of the steps here
// (2828 of 5000 on the straight run, 2309 of 5200 on the turn) and Bullet
// solves those by PGS; checked is that it solves the rest itself.
class BulletSolverChoice : public ::testing::TestWithParam<BulletSolver> {};

TEST_P(BulletSolverChoice, MeetsTheStraightRunAndSteadyTurnClosedForms) {
  Scene scene = open_ground_scene(SteeringMode::Ideal);
  scene.bullet.solver = GetParam();
  const TricycleParams& p = scene.robot;
  {
    BulletPlant plant(bullet_plant_setup(scene));
    const double tau_Nm = 0.5, t_s = 5.0;
    run(plant, actuation(tau_Nm, 0.0), t_s);
    const double r1 = p.front_wheel_radius_m;
    const double M_eff = plant.tricycle().total_mass_kg() + p.I_w1() / (r1 * r1) +
                         2.0 * p.I_w2() / (p.rear_wheel_radius_m * p.rear_wheel_radius_m);
    const double v_expected = tau_Nm * t_s / (r1 * M_eff);
    EXPECT_NEAR(plant.state().velocity_mps.x(), v_expected, 0.01 * v_expected);  // the 1%
    EXPECT_NEAR(plant.state().velocity_mps.y(), 0.0, 1e-6);
    EXPECT_LT(plant.world().mlcp_fallbacks(), 5000);  // of 5000 physics steps
  }
  {
    BulletPlant plant(bullet_plant_setup(scene));
    const double delta = 0.2;
    run(plant, actuation(0.0, delta), 0.2);
    run(plant, actuation(0.3, delta), 2.0);
    run(plant, actuation(0.0, delta), 3.0);
    const PlanarState s = plant.state();
    const Vec2 v_axle = s.velocity_mps - s.yaw_rate_radps * p.rear_axle_to_cm_m * body_to_world(s.heading_rad).col(1);
    ASSERT_GT(v_axle.norm(), 0.2);
    const double expected = p.wheelbase_m / std::tan(delta);
    EXPECT_NEAR(v_axle.norm() / std::abs(s.yaw_rate_radps), expected, 0.01 * expected);  // the 1%
    EXPECT_NEAR(s.steer_rad, delta, 1e-6);            // the implicit motor holds delta
    EXPECT_LT(plant.world().mlcp_fallbacks(), 5200);  // of 5200 physics steps
  }
}
INSTANTIATE_TEST_SUITE_P(PgsAndDantzig, BulletSolverChoice,
                         ::testing::Values(BulletSolver::Pgs, BulletSolver::MlcpDantzig),
                         [](const auto& info) { return std::string(bullet_solver_name(info.param)); });

// Lemke's MLCP (Bullet 3.24's btLemkeSolver) does not hold this robot: the
// frame's speed passes 100 m/s within three physics steps of the start (163
// m/s at 3 ms on the straight run's torque). The plant's
// sanity bound on the frame's speed turns that into a numerical fault instead
// of a trajectory of garbage.
TEST(BulletPlant, LemkeSolverDivergesIntoANumericalFault) {
  Scene scene = open_ground_scene(SteeringMode::Ideal);
  scene.bullet.solver = BulletSolver::MlcpLemke;
  BulletPlant plant(bullet_plant_setup(scene));
  EXPECT_THROW(run(plant, actuation(0.5, 0.0), 0.1), NumericalFault);
}

// The residual threshold is Bullet's early exit from the PGS sweeps: one
// above any squared correction stops after the first sweep, so 50 allowed
// sweeps then move the robot exactly as one sweep does; at 0 all 50 run and
// the motion differs.
TEST(BulletPlant, ResidualThresholdEndsTheSweepsEarly) {
  const auto position_after_1s = [](int iterations, double threshold_m2ps2) {
    Scene scene = open_ground_scene(SteeringMode::Ideal);
    scene.bullet.solver_iterations = iterations;
    scene.bullet.residual_threshold_m2ps2 = threshold_m2ps2;
    BulletPlant plant(bullet_plant_setup(scene));
    run(plant, actuation(0.5, 0.2), 1.0);
    return plant.state().position_m;
  };
  const Vec2 one_sweep = position_after_1s(1, 0.0);
  EXPECT_EQ(position_after_1s(50, 1e30), one_sweep);
  EXPECT_NE(position_after_1s(50, 0.0), one_sweep);
}

TEST(BulletPlant, RealisticServoSettlesOnTheCommand) {
  Scene scene = open_ground_scene(SteeringMode::Realistic);
  BulletPlant plant(bullet_plant_setup(scene));
  run(plant, actuation(0.2, 0.1), 2.0);
  // Closed loop J delta-ddot = k_s (delta_r - delta) - b_s delta-dot with
  // damping ratio 2.5: slow pole ~ 6.6 1/s, so after 2 s the error is
  // e^{-13} of the step; the rolling wheel's gyroscopic and ground torques
  // are the only disturbances (no torsional friction on a sphere).
  EXPECT_NEAR(plant.state().steer_rad, 0.1, 1e-3);
}

// Block A's atan2 puts delta_r in (-pi, pi]: a command crossing -pi -> +pi
// is a small turn of the wheel, not a 2 pi swing.
TEST(BulletPlant, SteeringCommandAcrossPiTurnsTheShortWay) {
  for (SteeringMode mode : {SteeringMode::Ideal, SteeringMode::Realistic}) {
    BulletPlant plant(bullet_plant_setup(open_ground_scene(mode)));
    run(plant, actuation(0.0, -3.1), 3.0);  // wheel turned round, at rest
    ASSERT_NEAR(plant.state().steer_rad, -3.1, 1e-3);
    double max_rate_radps = 0.0;
    for (int k = 0; k < 300; ++k) {
      advance_with(plant, actuation(0.0, 3.1), 0.01);
      max_rate_radps = std::max(max_rate_radps, std::abs(plant.state().steer_rate_radps));
    }
    // 2 pi - 6.2 = 0.083 rad the short way; the long way would be 6.2 rad.
    EXPECT_NEAR(plant.state().steer_rad, 3.1, 1e-3);
    // The ideal ramp turns 0.083 rad in one 10 ms period: 8.3 rad/s; a 2 pi
    // swing would need 620 rad/s.
    EXPECT_LT(max_rate_radps, 10.0);
  }
}

TEST(BulletPlant, RejectsAnUnstableServoStep) {
  Scene scene = open_ground_scene(SteeringMode::Realistic);
  scene.steering.stiffness_Nm_per_rad = 1e4;  // fast pole ~ 1.5e4 1/s
  EXPECT_THROW(BulletPlant plant(bullet_plant_setup(scene)), InputError);
}

TEST(BulletPlant, NonFiniteInputEndsInANumericalFault) {
  BulletPlant plant(bullet_plant_setup(open_ground_scene(SteeringMode::Ideal)));
  run(plant, actuation(0.1, 0.0), 0.1);
  try {
    advance_with(plant, actuation(std::nan(""), 0.0), 0.01);
    FAIL() << "a NaN drive torque went unnoticed";
  } catch (const NumericalFault& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

TEST(BulletPlant, SettingsAreReported) {
  const Scene scene = open_ground_scene(SteeringMode::Ideal);
  BulletPlant plant(bullet_plant_setup(scene));
  const nlohmann::json j = plant.settings_json();
  EXPECT_EQ(j.at("physics_step_s").get<double>(), scene.bullet.physics_step_s);
  EXPECT_EQ(j.at("solver").get<std::string>(), "pgs");
  EXPECT_EQ(j.at("solver_iterations").get<int>(), scene.bullet.solver_iterations);
  EXPECT_EQ(j.at("residual_threshold_m2ps2").get<double>(), scene.bullet.residual_threshold_m2ps2);
  EXPECT_EQ(j.at("wheel_shape").get<std::string>(), "sphere");
  EXPECT_EQ(j.at("steering_mode").get<std::string>(), "ideal");
  EXPECT_EQ(j.at("friction").get<double>(), scene.bullet.friction);
  EXPECT_EQ(j.at("cm_height_m").get<double>(), scene.bullet.cm_height_m);
}

}  // namespace
}  // namespace trike
