// Actuator limits (src/model/actuator_limits.hpp) on every plant, and the
// controller's Cartesian force rescaling (controller.saturation) in closed
// loop. The references: the limits themselves (an applied torque is never
// above its limit), an unlimited run (bit-identical rows), and Block B.
#include "model/actuator_limits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "recording/trajectory_csv.hpp"
#include "runner/runner.hpp"
#include "scene/scene_loader.hpp"

namespace trike {
namespace {

Scene fig5_4b(double duration_s = 40.0) {
  Scene s = load_scene(std::string(TRIKE_SOURCE_DIR) + "/scenes/fig5_4b.toml");
  s.duration_s = duration_s;  // past the obstacle's influence: the steering and the drive both work hard
  return s;
}

RunResult run(const Scene& scene, const std::string& plant_name) {
  auto plant = make_plant(plant_name, scene);
  auto sensor = make_sensor(scene);
  ThesisController controller = make_controller(scene);
  return run_closed_loop(scene, *plant, *sensor, controller);
}

TEST(ActuatorLimiter, UnlimitedPassesEverythingThrough) {
  ActuatorLimiter limiter;
  const Actuation in{1.2345e3, 7.0};  // a steering command far from the angle: no short-way change either
  const Actuation out = limiter.begin_period(in, 0.0, 0.01);
  EXPECT_EQ(out.drive_torque_Nm, in.drive_torque_Nm);
  EXPECT_EQ(out.steer_cmd_rad, in.steer_cmd_rad);
  EXPECT_EQ(limiter.steer_torque_Nm(-42.0), -42.0);
  EXPECT_FALSE(limiter.period().drive_saturated);
  EXPECT_FALSE(limiter.period().steer_saturated);
}

TEST(ActuatorLimiter, ClampsTorquesAndSlewsTheSteeringReferenceTheShortWay) {
  ActuatorLimits limits;
  limits.max_drive_torque_Nm = 0.5;
  limits.max_steer_torque_Nm = 0.2;
  limits.max_steer_rate_radps = 1.0;
  ActuatorLimiter limiter(limits);
  const double dt = 0.01;
  // From delta = 3.1 rad to a command of -3.1 rad: 0.083 rad the short way
  // round (through pi), 8.3 periods at 1 rad/s.
  Actuation out = limiter.begin_period({-2.0, -3.1}, 3.1, dt);
  EXPECT_EQ(out.drive_torque_Nm, -0.5);
  EXPECT_TRUE(limiter.period().drive_saturated);
  EXPECT_NEAR(out.steer_cmd_rad, 3.1 + 0.01, 1e-15);  // positive: across +pi, not back through 0
  EXPECT_TRUE(limiter.period().steer_saturated);
  EXPECT_EQ(limiter.steer_torque_Nm(0.3), 0.2);
  EXPECT_EQ(limiter.period().steer_torque_cmd_Nm, 0.3);
  int periods = 1;
  while (limiter.period().steer_saturated && periods < 100) {
    out = limiter.begin_period({0.1, -3.1}, 0.0, dt);
    ++periods;
  }
  // 2 pi - 6.2 = 0.0832 rad at 0.01 rad per period: 9 periods, the last one unsaturated and exactly the command.
  EXPECT_EQ(periods, 9);
  EXPECT_EQ(out.steer_cmd_rad, -3.1);
  EXPECT_EQ(out.drive_torque_Nm, 0.1);
  EXPECT_FALSE(limiter.period().drive_saturated);
}

// Finite limits far above anything a run asks leave every row bit-identical
// to an unlimited run (the clamp is the identity, the slew limit hands the
// command itself through), on every plant and with rescaling asked for.
TEST(ActuatorLimits, UnreachedLimitsAreBitIdenticalToNone) {
  for (const char* plant : {"thesis", "exact", "bullet"}) {
    const Scene base = fig5_4b(plant == std::string("bullet") ? 10.0 : 40.0);
    Scene limited = base;
    limited.actuator_limits = {1e6, 1e6, 1e6};
    limited.law.saturation = ForceSaturation::Rescale;
    const RunResult a = run(base, plant), b = run(limited, plant);
    EXPECT_EQ(trajectory_csv(a.rows), trajectory_csv(b.rows)) << plant;
    EXPECT_EQ(b.summary.drive_saturated_fraction, 0.0) << plant;
    EXPECT_EQ(b.summary.steer_saturated_fraction, 0.0) << plant;
  }
}

// The applied torques never exceed the limits, on every plant; the limits are
// a quarter of what the unlimited run asks, so they act.
TEST(ActuatorLimits, AppliedTorquesNeverExceedTheLimitsOnEveryPlant) {
  for (const char* plant : {"thesis", "exact", "bullet"}) {
    const bool bullet = plant == std::string("bullet");
    Scene scene = fig5_4b(bullet ? 15.0 : 40.0);
    const RunResult free_run = run(scene, plant);
    double peak_steer_torque_Nm = 0.0;
    for (const RunRecord& r : free_run.rows)
      if (r.steer_torque_Nm) peak_steer_torque_Nm = std::max(peak_steer_torque_Nm, std::abs(*r.steer_torque_Nm));
    scene.actuator_limits.max_drive_torque_Nm = 0.25 * free_run.summary.max_abs_drive_torque_Nm;
    scene.actuator_limits.max_steer_torque_Nm = 0.25 * peak_steer_torque_Nm;
    const RunResult limited = run(scene, plant);
    ASSERT_GT(limited.summary.steps, 100) << plant;
    EXPECT_GT(limited.summary.drive_saturated_fraction, 0.0) << plant;
    EXPECT_GT(limited.summary.steer_saturated_fraction, 0.0) << plant;
    bool drive_clipped = false;
    for (std::size_t k = 0; k + 1 < limited.rows.size(); ++k) {  // the last row is not applied
      const RunRecord& r = limited.rows[k];
      EXPECT_LE(std::abs(r.drive_torque_Nm), scene.actuator_limits.max_drive_torque_Nm) << plant << " row " << k;
      ASSERT_TRUE(r.steer_torque_Nm.has_value());
      EXPECT_LE(std::abs(*r.steer_torque_Nm), scene.actuator_limits.max_steer_torque_Nm) << plant << " row " << k;
      drive_clipped = drive_clipped || std::abs(r.drive_torque_cmd_Nm) > scene.actuator_limits.max_drive_torque_Nm;
    }
    EXPECT_TRUE(drive_clipped) << plant;
  }
}

// The steering rate limit: the ideal servo follows the slewed reference, so
// |delta-dot| over each period is within the limit (the analytic plants:
// exactly, to round-off; Bullet's motor reaches its target within a physics
// step, so its rate is the ramp's to the solver's tolerance).
TEST(ActuatorLimits, IdealServoTurnsNoFasterThanTheRateLimit) {
  for (const char* plant : {"thesis", "exact", "bullet"}) {
    const bool bullet = plant == std::string("bullet");
    Scene scene = fig5_4b(bullet ? 15.0 : 40.0);
    scene.steering.mode = SteeringMode::Ideal;
    scene.actuator_limits.max_steer_rate_radps = 0.2;
    const RunResult r = run(scene, plant);
    EXPECT_GT(r.summary.steer_saturated_fraction, 0.0) << plant;
    // Round-off of delta (|delta| < pi) divided by dt = 0.01 s for the analytic plants; Bullet: 1 % of the limit.
    const double slack = bullet ? 0.01 * 0.2 : 1e-12;
    for (std::size_t k = 1; k < r.rows.size(); ++k) {
      const double rate =
          std::remainder(r.rows[k].state.steer_rad - r.rows[k - 1].state.steer_rad, 2 * std::numbers::pi) /
          scene.control_period_s;
      EXPECT_LE(std::abs(rate), 0.2 + slack) << plant << " row " << k;
    }
  }
}

// Rescaling: the controller's Block B torque fits the limit on every period
// in which even the zero command fits; the plant then has nothing to clip
// but the change of delta over the period (thesis loop: Block B at the new
// delta) or the engine's own dynamics.
TEST(ForceSaturation, RescaledCommandFitsTheDriveLimitOnBothLaws) {
  for (ControlLaw law : {ControlLaw::Thesis, ControlLaw::Curvature}) {
    Scene scene = fig5_4b();
    scene.law.law = law;
    const RunResult free_run = run(scene, "exact");
    scene.actuator_limits.max_drive_torque_Nm = 0.5 * free_run.summary.max_abs_drive_torque_Nm;
    scene.law.saturation = ForceSaturation::Rescale;
    auto plant = make_plant("exact", scene);
    auto sensor = make_sensor(scene);
    ThesisController controller = make_controller(scene);
    int scaled = 0;
    for (int k = 0; k < 3000; ++k) {
      const PlanarState state = plant->state();
      const ControlOutput out = controller.update(state, sensor->sense(state));
      if (out.attraction_scale < 1.0) ++scaled;
      if (out.attraction_scale > 0.0 || out.repulsion_scale > 0.0) {
        EXPECT_LE(std::abs(out.block_b.drive_torque_Nm), scene.actuator_limits.max_drive_torque_Nm * (1 + 1e-9))
            << "law " << static_cast<int>(law) << " period " << k;
      }
      plant->advance(out.actuation, scene.control_period_s);  // the exact plant needs no resolved command
    }
    EXPECT_GT(scaled, 10) << "law " << static_cast<int>(law);
  }
}

}  // namespace
}  // namespace trike
