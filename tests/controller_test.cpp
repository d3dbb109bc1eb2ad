// The controller: the repulsive field of eqs. 4.2-4.7, the impedance of
// eq. 4.1, and the velocity the controller hands to Block A.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controller/thesis_controller.hpp"
#include "model/kinematics.hpp"
#include "test_util.hpp"

namespace trike {
namespace {

using test::Near;

RepulsionParams field(double K_r, double B_r, double r_b) {
  RepulsionParams p;
  p.stiffness_N_per_m2 = K_r;
  p.damping_Ns_per_m = B_r;
  p.influence_radius_m = r_b;
  return p;
}

SensedPoint point_at(const Vec2& p) {
  SensedPoint s;
  s.point_m = p;
  return s;
}

TEST(Repulsion, ZeroBeyondInfluenceRadius) {
  const RepulsionParams p = field(10.0, 1.0, 2.0);
  const Vec2 robot(0.0, 0.0), velocity(0.3, -0.2);
  EXPECT_EQ(repulsive_force(p, robot, velocity, point_at(Vec2(2.0, 0.0))), Vec2::Zero());  // R = r_b exactly
  EXPECT_EQ(repulsive_force(p, robot, velocity, point_at(Vec2(0.0, 5.0))), Vec2::Zero());
}

TEST(Repulsion, SpringIsContinuousAtInfluenceRadiusAndGrowsAsTheSquare) {
  const RepulsionParams p = field(10.0, 0.0, 2.0);
  const Vec2 robot(1.0, 1.0), zero_velocity = Vec2::Zero();
  // Obstacle point along +x: the force points along -x (away from the obstacle).
  auto force_at = [&](double distance) {
    return repulsive_force(p, robot, zero_velocity, point_at(robot + Vec2(distance, 0.0)));
  };
  // Continuity: just inside r_b the force is K_r eps^2 (not a jump).
  const double eps = 1e-6;
  EXPECT_TRUE(Near(force_at(2.0 - eps).norm(), 10.0 * eps * eps, 1e-6));
  // Eq. 4.3 by hand: intrusion 0.5 m -> 10 * 0.25 = 2.5 N.
  EXPECT_TRUE(Near(force_at(1.5).x(), -2.5, 1e-15));
  EXPECT_EQ(force_at(1.5).y(), 0.0);
  // Doubling the intrusion quadruples the force.
  EXPECT_TRUE(Near(force_at(2.0 - 0.6).norm() / force_at(2.0 - 0.3).norm(), 4.0, 1e-12));
}

TEST(Repulsion, DampingOpposesVelocity) {
  const RepulsionParams spring_only = field(10.0, 0.0, 2.0), with_damper = field(10.0, 1.5, 2.0);
  const Vec2 robot(0.0, 0.0), obstacle(0.0, 1.0), velocity(0.4, 0.3);
  const Vec2 damping = repulsive_force(with_damper, robot, velocity, point_at(obstacle)) -
                       repulsive_force(spring_only, robot, velocity, point_at(obstacle));
  EXPECT_TRUE(Near(damping.x(), -1.5 * 0.4, 0.0, 1e-14));  // eq. 4.6: -B_r T-dot_m; round-off of the spring term
  EXPECT_TRUE(Near(damping.y(), -1.5 * 0.3, 0.0, 1e-14));
  EXPECT_LT(damping.dot(velocity), 0.0);
}

TEST(Repulsion, NearestModeUsesTheClosestPointSumModeAddsAll) {
  RepulsionParams p = field(10.0, 0.0, 2.0);
  const Vec2 robot(0.0, 0.0);
  SensedPoint a = point_at(Vec2(1.0, 0.0)), b = point_at(Vec2(0.0, -1.5));
  a.range_m = 1.0;
  b.range_m = 1.5;
  const Vec2 fa = repulsive_force(p, robot, Vec2::Zero(), a), fb = repulsive_force(p, robot, Vec2::Zero(), b);
  p.mode = RepulsionMode::Nearest;
  EXPECT_EQ(total_repulsive_force(p, robot, Vec2::Zero(), {b, a}), fa);
  p.mode = RepulsionMode::Sum;
  EXPECT_EQ(total_repulsive_force(p, robot, Vec2::Zero(), {b, a}), fa + fb);
}

TEST(Impedance, FromFrequencyIsCriticallyDampedForRatioOne) {
  const ImpedanceGains g = ImpedanceGains::from_frequency(0.5, 1.0, 20.0);
  EXPECT_DOUBLE_EQ(g.stiffness_N_per_m, 5.0);
  EXPECT_DOUBLE_EQ(g.damping_Ns_per_m, 2.0 * std::sqrt(g.stiffness_N_per_m * 20.0));
  // Eq. 4.1 by hand: K/M (goal - x) - B/M v.
  const Vec2 a = impedance_acceleration(g, 20.0, Vec2(10, 10), Vec2(1, 1), Vec2(0.5, 0.0));
  EXPECT_TRUE(Near(a.x(), 0.25 * 9.0 - (20.0 / 20.0) * 0.5, 1e-14));  // B/M = 2 sqrt(5*20)/20 = 1
  EXPECT_TRUE(Near(a.y(), 0.25 * 9.0, 1e-14));
}

// DESIGN.md's subtlety: on a rolling-consistent velocity Block A returns the
// current steering angle, so the naive port (no carried acceleration) never
// steers; the thesis form adds the previous command times dt_c.
TEST(ThesisController, NaivePortReturnsTheCurrentSteerAngle) {
  const TricycleParams robot;
  ControllerParams params;
  params.carry_commanded_acceleration = false;
  ThesisController naive(robot, params);
  PlanarState s;
  s.heading_rad = 0.3;
  s.steer_rad = 0.25;
  const BodyTwist t = forward_kinematics_front(robot, 10.0, s.steer_rad);
  s.velocity_mps = body_to_world(s.heading_rad) * t.velocity_mps;
  s.yaw_rate_radps = t.yaw_rate_radps;
  EXPECT_TRUE(Near(naive.update(s, {}).actuation.steer_cmd_rad, s.steer_rad, 1e-12));
  EXPECT_TRUE(Near(naive.update(s, {}).actuation.steer_cmd_rad, s.steer_rad, 1e-12));
}

TEST(ThesisController, CarriedAccelerationEntersBlockAVelocity) {
  const TricycleParams robot;
  ControllerParams params;
  params.control_period_s = 0.01;
  ThesisController ctl(robot, params);
  PlanarState s;
  s.position_m = Vec2(1.0, 1.0);
  s.heading_rad = 0.4;
  s.velocity_mps = body_to_world(0.4) * Vec2(0.5, 0.0);
  const ControlOutput first = ctl.update(s, {});
  EXPECT_EQ(first.block_a_velocity_world_mps, s.velocity_mps);  // nothing carried yet
  const ControlOutput second = ctl.update(s, {});
  const Vec2 expected = s.velocity_mps + body_to_world(0.4) * first.accel_cmd_body_mps2 * 0.01;
  EXPECT_TRUE(Near(second.block_a_velocity_world_mps.x(), expected.x(), 1e-15, 1e-15));
  EXPECT_TRUE(Near(second.block_a_velocity_world_mps.y(), expected.y(), 1e-15, 1e-15));
  EXPECT_NE(second.actuation.steer_cmd_rad, 0.0);  // the carried acceleration steers
  ctl.reset();
  EXPECT_EQ(ctl.update(s, {}).block_a_velocity_world_mps, s.velocity_mps);
}

}  // namespace
}  // namespace trike

