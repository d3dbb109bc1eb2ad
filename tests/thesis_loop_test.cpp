// The thesis loop plant driven by the plant-agnostic controller against a
// direct, monolithic transcription of Appendix D's loop (TRAJ.C / OBSK.C
// order of updates, double precision), and the loop's documented quirks.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controller/thesis_controller.hpp"
#include "model/kinematics.hpp"
#include "model/thesis_dynamics.hpp"
#include "model/thesis_plant.hpp"
#include "test_util.hpp"
#include "controller_drive.hpp"

namespace trike {
namespace {

struct LoopSetup {
  TricycleParams robot;
  SteeringServoParams servo;
  ControllerParams ctl;
  ThesisLoopOptions loop;
  Vec2 start = Vec2(1.0, 1.0);
  double heading0 = 0.0;
  std::vector<std::pair<Vec2, double>> obstacles;  // centre, radius
};

LoopSetup fig5_setup(SteeringMode mode) {
  LoopSetup s;
  s.servo.mode = mode;
  s.servo.stiffness_Nm_per_rad = 0.5;
  s.ctl.attraction.stiffness_N_per_m = 1.5;
  s.ctl.attraction.damping_Ns_per_m = 2.0 * std::sqrt(1.5 * 20.0);
  s.ctl.repulsion.stiffness_N_per_m2 = 10.0;
  s.ctl.repulsion.damping_Ns_per_m = 1.0;
  s.ctl.repulsion.influence_radius_m = 2.0;
  s.ctl.control_period_s = 0.01;
  return s;
}

std::vector<SensedPoint> closest_points(const LoopSetup& s, const Vec2& robot) {
  std::vector<SensedPoint> pts;
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const Vec2 d = robot - s.obstacles[i].first;
    SensedPoint p;
    p.point_m = s.obstacles[i].first + s.obstacles[i].second * d / d.norm();
    p.range_m = d.norm() - s.obstacles[i].second;
    p.obstacle_index = static_cast<int>(i);
    pts.push_back(p);
  }
  return pts;
}

struct Sample {
  Vec2 position;
  double heading;
};

// Controller + ThesisPlant, as the runner drives them.
std::vector<Sample> run_split(const LoopSetup& s, int steps) {
  ThesisPlant plant(s.robot, s.servo, s.loop, s.start, s.heading0);
  ThesisController ctl(s.robot, s.ctl);
  std::vector<Sample> out;
  for (int k = 0; k < steps; ++k) {
    const PlanarState st = plant.state();
    out.push_back({st.position_m, st.heading_rad});
    advance_with(plant, ctl.update(st, closest_points(s, st.position_m)), s.ctl.control_period_s);
  }
  return out;
}

// Appendix D's main loop in one piece: the loop's own world velocity V
// (which carries v += a dt), Blocks A-D called in TRAJ.C's order.
std::vector<Sample> run_monolithic(const LoopSetup& s, int steps) {
  const TricycleParams& p = s.robot;
  const double M = p.frame_mass_kg, dt = s.ctl.control_period_s;
  const double kp = s.ctl.attraction.stiffness_N_per_m, kv = s.ctl.attraction.damping_Ns_per_m;
  Vec2 X = s.start, V = Vec2::Zero(), body_xy = Vec2::Zero();
  double qk = s.heading0, del = 0.0, ddel = 0.0;
  std::vector<Sample> out;
  for (int k = 0; k < steps; ++k) {
    out.push_back({X, qk});
    Vec2 A = (kp / M) * (s.ctl.goal_m - X) + (kv / M) * (Vec2::Zero() - V);
    A += total_repulsive_force(s.ctl.repulsion, X, V, closest_points(s, X)) / M;
    const Eigen::Matrix2d Rt = body_to_world(qk).transpose();
    const Vec2 v = Rt * V, a_cmd = Rt * A;
    const WheelKinematics ik = inverse_kinematics(p, v);  // invkin()
    if (s.servo.mode == SteeringMode::Ideal) {
      del = ik.steer_rad;
    } else {
      const double J = p.J_w1(), ks = s.servo.stiffness_Nm_per_rad, bs = 5.0 * std::sqrt(ks * J);
      const double dddel = (ks / J) * (ik.steer_rad - del) - (bs / J) * ddel;
      ddel += dddel * dt;
      del += ddel * dt + 0.5 * dddel * dt * dt;
    }
    const auto inv = thesis_inverse_dynamics(p, {a_cmd, ik.omega2_radps, ik.yaw_rate_radps, del});  // invdyn()
    const auto acc = thesis_forward_dynamics(p, inv.drive_torque_Nm, inv.forces, del);              // robot()
    const double ohm1 = ik.omega1_radps + acc.wheel_accel_radps2[0] * dt;
    const double ohm2 = ik.omega2_radps + acc.wheel_accel_radps2[1] * dt;
    const double ohm3 = ik.omega3_radps + acc.wheel_accel_radps2[2] * dt;
    const BodyTwist fk = forward_kinematics_block_d(p, ohm1, ohm2, ohm3, del);  // forkin()
    const double dqk = fk.yaw_rate_radps;
    const Vec2 a = acc.accel_body_mps2;
    const double ddqk = (a.y() - 0.5 * p.track_width_m * dqk * dqk - p.rear_wheel_radius_m * ohm2 * dqk) /
                        p.rear_axle_to_cm_m;
    const Vec2 vl = fk.velocity_mps + a * dt;  // vx = vx + ax*dt
    const Vec2 step = vl * dt + 0.5 * a * dt * dt;
    qk += dqk * dt + 0.5 * ddqk * dt * dt;
    if (s.loop.position == ThesisPositionIntegration::LiteralBody) {
      body_xy += step;
      X = body_to_world(qk) * body_xy + s.start;
    } else {
      X += body_to_world(qk) * step;
    }
    V = body_to_world(qk) * vl;
  }
  return out;
}

// The split form and the monolithic form perform the same operations up to
// the order of a few additions (v + a dt is formed before or after the
// rotation), so they differ by round-off, amplified along the run by the
// closed loop. 1e-9 m over 20 s is seven orders below the centimetre scale
// at which a misplaced update shows (a one-step delay moves the path by mm).
TEST(ThesisLoop, SplitControllerAndPlantReproduceTheMonolithicLoop) {
  for (SteeringMode mode : {SteeringMode::Ideal, SteeringMode::Realistic}) {
    for (bool with_obstacle : {false, true}) {
      LoopSetup s = fig5_setup(mode);
      if (with_obstacle) s.obstacles.push_back({Vec2(4.0, 2.5), 1.0});
      const int steps = 2000;
      const auto split = run_split(s, steps), mono = run_monolithic(s, steps);
      double max_err = 0.0;
      for (int k = 0; k < steps; ++k) max_err = std::max(max_err, (split[k].position - mono[k].position).norm());
      EXPECT_LT(max_err, 1e-9) << "mode " << static_cast<int>(mode) << " obstacle " << with_obstacle;
      EXPECT_GT((split.back().position - s.start).norm(), 2.0);  // the robot really moved
    }
  }
}

// Quirk: the loop counts the commanded acceleration twice on a straight
// line: Block C's omega-dot enters forkin()'s velocity, then v += a dt adds
// it again. From rest, heading at the goal: |v| after one period = 2 |a| dt.
TEST(ThesisLoop, StraightLineFirstStepCountsTheAccelerationTwice) {
  LoopSetup s = fig5_setup(SteeringMode::Ideal);
  s.heading0 = M_PI / 4.0;  // straight at D(10,10)
  ThesisPlant plant(s.robot, s.servo, s.loop, s.start, s.heading0);
  ThesisController ctl(s.robot, s.ctl);
  const ControlOutput u = ctl.update(plant.state(), {});
  const double a = u.accel_cmd_world_mps2.norm();
  EXPECT_TRUE(test::Near(a, 1.5 / 20.0 * 9.0 * std::sqrt(2.0), 1e-14));
  advance_with(plant, u, 0.01);
  // The plant reports the forkin() velocity (one a dt) ...
  EXPECT_TRUE(test::Near(plant.state().velocity_mps.norm(), a * 0.01, 1e-12));
  // ... and the controller adds the carried a dt: the loop's V is 2 a dt.
  const ControlOutput u2 = ctl.update(plant.state(), {});
  EXPECT_TRUE(test::Near(u2.block_a_velocity_world_mps.norm(), 2.0 * a * 0.01, 1e-12));
}

double max_step_over_speed(const std::vector<Sample>& path, double dt) {
  // Largest displacement in one period relative to 1 m/s * dt; the robot in
  // these runs never exceeds 1 m/s (checked in the world-frame run).
  double worst = 0.0;
  for (size_t k = 1; k < path.size(); ++k) worst = std::max(worst, (path[k].position - path[k - 1].position).norm() / dt);
  return worst;
}

// Quirk: TRAJ.C accumulates a body-frame x, y and rotates the total by the
// current heading, so the position swings whenever the heading changes.
// Default (world-frame integration) moves continuously at the robot's speed.
TEST(ThesisLoop, LiteralBodyFramePositionJumpsWorldFrameDoesNot) {
  LoopSetup s = fig5_setup(SteeringMode::Ideal);
  const auto world = run_split(s, 3000);
  s.loop.position = ThesisPositionIntegration::LiteralBody;
  const auto literal = run_split(s, 3000);
  const double world_speed = max_step_over_speed(world, 0.01), literal_speed = max_step_over_speed(literal, 0.01);
  EXPECT_LT(world_speed, 1.0);          // m/s: the impedance keeps the robot below 1 m/s
  EXPECT_GT(literal_speed, 3.0 * world_speed);  // apparent jumps of several times the real speed
}

double max_deviation_from_line(const std::vector<Sample>& path, const Vec2& a, const Vec2& b) {
  const Vec2 u = (b - a).normalized();
  double worst = 0.0;
  for (const auto& s : path) {
    const Vec2 d = s.position - a;
    worst = std::max(worst, std::abs(d.x() * u.y() - d.y() * u.x()));
  }
  return worst;
}

// Section 5.1: ideal steering gives a quasi-straight path, realistic
// steering a curved one (Figs. 5.1a, 5.1b).
TEST(ThesisLoop, IdealSteeringIsQuasiStraightRealisticIsCurved) {
  const auto ideal = run_split(fig5_setup(SteeringMode::Ideal), 6000);
  const auto realistic = run_split(fig5_setup(SteeringMode::Realistic), 6000);
  const double dev_ideal = max_deviation_from_line(ideal, Vec2(1, 1), Vec2(10, 10));
  const double dev_real = max_deviation_from_line(realistic, Vec2(1, 1), Vec2(10, 10));
  EXPECT_LT(dev_ideal, 0.5 * dev_real);
  EXPECT_LT((ideal.back().position - Vec2(10, 10)).norm(), 0.2);  // both arrive within 60 s
  EXPECT_LT((realistic.back().position - Vec2(10, 10)).norm(), 0.5);
}

}  // namespace
}  // namespace trike

namespace trike {
namespace {

// Open loop (replay): the plant turns the applied tau_1 into the thesis
// model's acceleration itself. On a straight line the loop's quirk shows as
// in closed loop: each period adds a dt through forkin() and a dt through
// v += a dt, so after n periods from rest the rolling speed is (2n - 1) a dt
// with a = tau_1 / (r_w1 M_eff), M_eff = 23.3 kg (tests/model_test.cpp).
TEST(ThesisLoop, OpenLoopStraightLineFollowsTheLoopsDoubleCount) {
  const TricycleParams robot;
  SteeringServoParams servo;
  servo.mode = SteeringMode::Ideal;
  ThesisPlant plant(robot, servo, ThesisLoopOptions{}, Vec2(0, 0), 0.0);
  ControlOutput u;
  u.open_loop = true;
  u.actuation.drive_torque_Nm = 0.5;
  u.actuation.steer_cmd_rad = 0.0;
  const double dt = 0.01, a = 0.5 / (0.07 * 23.3);
  const int n = 100;
  StepReport last;
  for (int k = 0; k < n; ++k) last = advance_with(plant, u, dt);
  EXPECT_TRUE(test::Near(plant.state().velocity_mps.x(), (2 * n - 1) * a * dt, 1e-12));
  EXPECT_TRUE(test::Near(last.applied_drive_torque_Nm, 0.5, 1e-12));  // Block B returns the applied torque
  EXPECT_NEAR(plant.state().velocity_mps.y(), 0.0, 1e-15);
}

}  // namespace
}  // namespace trike
