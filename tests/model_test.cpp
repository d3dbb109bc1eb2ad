// Blocks A-D of Appendix B against each other and against closed forms
// worked by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "model/kinematics.hpp"
#include "model/thesis_dynamics.hpp"
#include "test_util.hpp"

namespace trike {
namespace {

using test::Near;

// Round-off scale: the blocks are a few dozen flops on O(1) quantities and a
// 5x5 solve with condition number below 1e3 (checked on the random states
// used here), so 1e-12 relative leaves two orders of margin over eps*cond.
constexpr double kRoundOff = 1e-12;

TEST(BlockAD, InverseAndForwardKinematicsAreInverses) {
  const TricycleParams p;
  test::Sampler s(7);
  for (int i = 0; i < 1000; ++i) {
    const Vec2 v(s.uniform(-2.0, 2.0), s.uniform(-1.0, 1.0));
    const WheelKinematics k = inverse_kinematics(p, v);
    const BodyTwist front = forward_kinematics_front(p, k.omega1_radps, k.steer_rad);
    EXPECT_TRUE(Near(front.velocity_mps.x(), v.x(), kRoundOff, kRoundOff));
    EXPECT_TRUE(Near(front.velocity_mps.y(), v.y(), kRoundOff, kRoundOff));
    EXPECT_TRUE(Near(front.yaw_rate_radps, k.yaw_rate_radps, kRoundOff, kRoundOff));
    // Block D as TRAJ.C uses it: yaw rate from the rear wheels.
    const BodyTwist d = forward_kinematics_block_d(p, k.omega1_radps, k.omega2_radps, k.omega3_radps, k.steer_rad);
    EXPECT_TRUE(Near(d.velocity_mps.x(), v.x(), kRoundOff, kRoundOff));
    EXPECT_TRUE(Near(d.velocity_mps.y(), v.y(), kRoundOff, kRoundOff));
    const auto rear = rear_wheel_rates(p, front);
    EXPECT_TRUE(Near(rear[0], k.omega2_radps, kRoundOff, kRoundOff));
    EXPECT_TRUE(Near(rear[1], k.omega3_radps, kRoundOff, kRoundOff));
  }
}

TEST(BlockAD, ForwardThenInverseRecoversWheelRateAndSteer) {
  const TricycleParams p;
  test::Sampler s(11);
  for (int i = 0; i < 1000; ++i) {
    const double omega1 = s.uniform(0.1, 30.0), steer = s.uniform(-1.4, 1.4);
    const WheelKinematics k = inverse_kinematics(p, forward_kinematics_front(p, omega1, steer).velocity_mps);
    EXPECT_TRUE(Near(k.omega1_radps, omega1, kRoundOff));
    EXPECT_TRUE(Near(k.steer_rad, steer, kRoundOff, kRoundOff));
  }
}

TEST(BlockA, StandstillGivesZeroSteer) {
  const WheelKinematics k = inverse_kinematics(TricycleParams{}, Vec2::Zero());
  EXPECT_EQ(k.steer_rad, 0.0);
  EXPECT_EQ(k.omega1_radps, 0.0);
}

// A random state of the thesis model: a velocity satisfying the rolling
// constraints (via Block A) and an arbitrary commanded acceleration.
struct RandomState {
  ThesisInverseDynamicsInput in;
  WheelKinematics k;
};
RandomState random_state(const TricycleParams& p, test::Sampler& s) {
  RandomState r;
  r.k = inverse_kinematics(p, forward_kinematics_front(p, s.uniform(0.0, 2.0) / p.front_wheel_radius_m,
                                                       s.uniform(-1.4, 1.4))
                                  .velocity_mps);
  r.in.accel_body_mps2 = Vec2(s.uniform(-1.0, 1.0), s.uniform(-1.0, 1.0));
  r.in.omega2_radps = r.k.omega2_radps;
  r.in.yaw_rate_radps = r.k.yaw_rate_radps;
  r.in.steer_rad = r.k.steer_rad;
  return r;
}

TEST(BlockBC, ForwardDynamicsOfInverseDynamicsReturnsTheCommand) {
  const TricycleParams p;
  test::Sampler s(3);
  for (int i = 0; i < 1000; ++i) {
    const RandomState r = random_state(p, s);
    const ThesisInverseDynamicsOutput inv = thesis_inverse_dynamics(p, r.in);
    ASSERT_TRUE(inv.solved);
    const ThesisAccelerations acc = thesis_forward_dynamics(p, inv.drive_torque_Nm, inv.forces, r.in.steer_rad);
    EXPECT_TRUE(Near(acc.accel_body_mps2.x(), r.in.accel_body_mps2.x(), kRoundOff, kRoundOff));
    EXPECT_TRUE(Near(acc.accel_body_mps2.y(), r.in.accel_body_mps2.y(), kRoundOff, kRoundOff));

    // The accelerations Block C returns satisfy the kinematic equations the
    // 5x5 system was built from (second, independent check of its rows):
    const double w = r.in.yaw_rate_radps, c = p.rear_axle_to_cm_m, bc = p.cm_to_front_m(), hl = p.half_track_m();
    const double ax = r.in.accel_body_mps2.x(), ay = r.in.accel_body_mps2.y(), wdd = acc.yaw_accel_radps2;
    // rear-axle lateral constraint, eq. 3.40 (y) for wheel 2: a_y - c theta-ddot - (l/2) w^2 = r_w2 omega_2 w
    EXPECT_TRUE(Near(ay - c * wdd - hl * w * w, p.rear_wheel_radius_m * r.in.omega2_radps * w, kRoundOff, kRoundOff));
    // rear-wheel rolling, eqs. 3.18/3.20 with eq. 3.10
    EXPECT_TRUE(Near(p.rear_wheel_radius_m * acc.wheel_accel_radps2[1], ax - hl * wdd + c * w * w, kRoundOff, kRoundOff));
    EXPECT_TRUE(Near(p.rear_wheel_radius_m * acc.wheel_accel_radps2[2], ax + hl * wdd + c * w * w, kRoundOff, kRoundOff));
    // front-wheel rolling, eq. 3.41
    const double sd = std::sin(r.in.steer_rad), cd = std::cos(r.in.steer_rad);
    EXPECT_TRUE(Near(p.front_wheel_radius_m * acc.wheel_accel_radps2[0],
                     (ax - bc * w * w) * cd + (ay + bc * wdd) * sd, kRoundOff, kRoundOff));
  }
}

// Straight line, delta = 0, from rest. By hand: rear wheels roll with
// a = r_w2 omega-dot, so F_x2 = F_x3 = -(m_w2 + I_w2/r_w2^2) a; the frame
// gives F_x1 = m a - F_x2 - F_x3; the front wheel tau_1 = I_w1 a/r_w1 +
// r_w1 (F_x1 + m_w1 a). Hence tau_1 = r_w1 M_eff a with
//   M_eff = m + m_w1 + 2 m_w2 + I_w1/r_w1^2 + 2 I_w2/r_w2^2 = 23.3 kg.
TEST(BlockB, StraightLineAccelerationHandWorked) {
  const TricycleParams p;
  const double M_eff = 20.0 + 0.6 + 2 * 0.8 + 0.5 * 0.6 + 2 * 0.5 * 0.8;
  ASSERT_DOUBLE_EQ(M_eff, 23.3);
  for (double a : {-1.0, 0.25, 0.7}) {
    const ThesisInverseDynamicsOutput inv = thesis_inverse_dynamics(p, {Vec2(a, 0.0), 0.0, 0.0, 0.0});
    ASSERT_TRUE(inv.solved);
    EXPECT_TRUE(Near(inv.drive_torque_Nm, p.front_wheel_radius_m * M_eff * a, kRoundOff));
    EXPECT_TRUE(Near(inv.forces.reaction_N[1].x(), -(0.8 + 0.4) * a, kRoundOff));
    EXPECT_TRUE(Near(inv.forces.reaction_N[0].x(), 20.0 * a + 2 * 1.2 * a, kRoundOff));
  }
}

// At rest, pushing a wall through the frame tip with F_ext (Appendix B's
// contact input), no acceleration wanted. By hand: nothing moves, so no wheel
// spins up and the rear wheels, free to roll, carry no longitudinal force
// (F_x2 = F_x3 = 0); the frame balance leaves the front wheel to supply
// F_ext, so G_x1 = F_x1 = F_ext along the wheel and tau_1 = F_ext r_w1: the
// drive torque balances the push through the wheel radius. Head-on with the
// wheel straight, and at a steering angle delta pushing along the wheel
// (alpha = delta), where the push has no component across the wheel.
TEST(BlockB, PushingAWallAtRestHandWorked) {
  const TricycleParams p;
  for (double delta : {0.0, 0.4, -0.7}) {
    for (double F : {2.0, 15.0}) {
      const ExternalForce push{F, delta};
      const ThesisInverseDynamicsOutput inv = thesis_inverse_dynamics(p, {Vec2::Zero(), 0.0, 0.0, delta}, push);
      ASSERT_TRUE(inv.solved);
      EXPECT_TRUE(Near(inv.drive_torque_Nm, F * p.front_wheel_radius_m, kRoundOff, kRoundOff)) << delta;
      EXPECT_TRUE(Near(inv.forces.reaction_N[0].x(), F, kRoundOff, kRoundOff));
      EXPECT_TRUE(Near(inv.forces.friction_N[0].x(), F, kRoundOff, kRoundOff));
      EXPECT_TRUE(Near(inv.forces.friction_N[0].y(), 0.0, kRoundOff, kRoundOff));
      for (int k = 1; k < 3; ++k) EXPECT_TRUE(Near(inv.forces.reaction_N[k].x(), 0.0, kRoundOff, kRoundOff));
      // Block C with the same push: the robot stays at rest.
      const ThesisAccelerations acc = thesis_forward_dynamics(p, inv.drive_torque_Nm, inv.forces, delta, push);
      EXPECT_TRUE(Near(acc.accel_body_mps2.norm(), 0.0, kRoundOff, kRoundOff));
      EXPECT_TRUE(Near(acc.yaw_accel_radps2, 0.0, kRoundOff, kRoundOff));
      for (double w_dot : acc.wheel_accel_radps2) EXPECT_TRUE(Near(w_dot, 0.0, kRoundOff, kRoundOff));
    }
  }
}

// Block C of Block B's output with the same F_ext returns the commanded
// acceleration and satisfies the rolling constraints, as in free motion.
TEST(BlockBC, ForwardOfInverseReturnsTheCommandUnderContact) {
  const TricycleParams p;
  test::Sampler s(5);
  for (int i = 0; i < 1000; ++i) {
    const RandomState r = random_state(p, s);
    const ExternalForce ext{s.uniform(0.0, 30.0), s.uniform(-3.14159, 3.14159)};
    const ThesisInverseDynamicsOutput inv = thesis_inverse_dynamics(p, r.in, ext);
    ASSERT_TRUE(inv.solved);
    const ThesisAccelerations acc = thesis_forward_dynamics(p, inv.drive_torque_Nm, inv.forces, r.in.steer_rad, ext);
    EXPECT_TRUE(Near(acc.accel_body_mps2.x(), r.in.accel_body_mps2.x(), kRoundOff, kRoundOff));
    EXPECT_TRUE(Near(acc.accel_body_mps2.y(), r.in.accel_body_mps2.y(), kRoundOff, kRoundOff));
    const double w = r.in.yaw_rate_radps, c = p.rear_axle_to_cm_m, bc = p.cm_to_front_m(), hl = p.half_track_m();
    const double ax = r.in.accel_body_mps2.x(), ay = r.in.accel_body_mps2.y(), wdd = acc.yaw_accel_radps2;
    // The constraint rows, with the contact terms of ERRATA E13.
    EXPECT_TRUE(Near(ay - c * wdd - hl * w * w, p.rear_wheel_radius_m * r.in.omega2_radps * w, kRoundOff, kRoundOff));
    EXPECT_TRUE(Near(p.rear_wheel_radius_m * acc.wheel_accel_radps2[1], ax - hl * wdd + c * w * w, kRoundOff, kRoundOff));
    EXPECT_TRUE(Near(p.rear_wheel_radius_m * acc.wheel_accel_radps2[2], ax + hl * wdd + c * w * w, kRoundOff, kRoundOff));
    const double sd = std::sin(r.in.steer_rad), cd = std::cos(r.in.steer_rad);
    EXPECT_TRUE(Near(p.front_wheel_radius_m * acc.wheel_accel_radps2[0],
                     (ax - bc * w * w) * cd + (ay + bc * wdd) * sd, kRoundOff, kRoundOff));
  }
}

// Constant-delta turn. Along the circle of the rolling constraints with
// front rolling speed u and delta fixed, the kinetic energy is
// T = M_eff(delta) u^2 / 2 with (worked by hand from the body velocities)
//   M_eff = m (cos^2 d + (c/b)^2 sin^2 d) + I_cm sin^2 d / b^2 + m_w1 + I_w1/r_w1^2
//         + (m_w2 + I_w2/r_w2^2) (2 cos^2 d + (l^2/2) sin^2 d / b^2)
// and the constraint forces do no work, so tau_1 omega_1 = M_eff u u-dot,
// i.e. tau_1 = r_w1 M_eff u-dot, and tau_1 = 0 at constant speed.
TEST(BlockB, ConstantSteerTurnHandWorked) {
  const TricycleParams p;
  const double b = p.wheelbase_m, c = p.rear_axle_to_cm_m, l = p.track_width_m, r1 = p.front_wheel_radius_m;
  for (double delta : {-0.6, 0.2, 0.5, 1.0}) {
    for (double u : {0.3, 1.5}) {
      for (double u_dot : {0.0, 0.4, -0.8}) {
        const double sd = std::sin(delta), cd = std::cos(delta), w = u * sd / b;
        const Vec2 v(u * cd, c * w);
        const Vec2 a = Vec2(u_dot * cd, u_dot * c * sd / b) + w * Vec2(-v.y(), v.x());  // d/dt v + w k x v
        const double M_eff = 20.0 * (cd * cd + (c / b) * (c / b) * sd * sd) + p.I_cm() * sd * sd / (b * b) + 0.6 +
                             p.I_w1() / (r1 * r1) + (0.8 + p.I_w2() / 0.01) * (2 * cd * cd + 0.5 * l * l * sd * sd / (b * b));
        const WheelKinematics k = inverse_kinematics(p, v);
        const ThesisInverseDynamicsOutput inv = thesis_inverse_dynamics(p, {a, k.omega2_radps, k.yaw_rate_radps, delta});
        ASSERT_TRUE(inv.solved);
        EXPECT_TRUE(Near(inv.drive_torque_Nm, r1 * M_eff * u_dot, 1e-10, 1e-12))
            << "delta " << delta << " u " << u << " u_dot " << u_dot;
      }
    }
  }
}

// The loop prepares Block B's system once per state and solves it for several
// accelerations (the controller's command and its feasible part). Each solve
// must be, bit for bit, Block B evaluated afresh at that acceleration (the
// regression runs depend on it), and Block B's affinity in a (eq. 3.56 is
// linear, its right-hand side affine in m a) must show between the solves.
TEST(BlockB, OnePreparedSystemSolvesEveryAccelerationAsAFreshCall) {
  const TricycleParams p;
  const ThesisDynamics dynamics(p);
  for (double delta : {-1.2, -0.3, 0.0, 0.7, 1.4}) {
    const double omega2 = 9.0, w = 0.8;
    const ThesisBlockBSystem system = dynamics.block_b_system(omega2, w, SinCos(delta));
    const Vec2 a0(0.3, -0.2), a1(-0.5, 0.9);
    const ThesisInverseDynamicsOutput s0 = dynamics.block_b(system, a0), s1 = dynamics.block_b(system, a1),
                                      mid = dynamics.block_b(system, 0.5 * (a0 + a1));
    const ThesisInverseDynamicsOutput f0 = thesis_inverse_dynamics(p, {a0, omega2, w, delta}),
                                      f1 = thesis_inverse_dynamics(p, {a1, omega2, w, delta});
    ASSERT_TRUE(s0.solved && s1.solved && f0.solved && f1.solved);
    EXPECT_EQ(s0.drive_torque_Nm, f0.drive_torque_Nm) << "delta " << delta;
    EXPECT_EQ(s1.drive_torque_Nm, f1.drive_torque_Nm) << "delta " << delta;
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(s0.forces.reaction_N[i], f0.forces.reaction_N[i]) << "delta " << delta << " wheel " << i;
      EXPECT_EQ(s1.forces.friction_N[i], f1.forces.friction_N[i]) << "delta " << delta << " wheel " << i;
    }
    EXPECT_TRUE(Near(mid.drive_torque_Nm, 0.5 * (s0.drive_torque_Nm + s1.drive_torque_Nm), kRoundOff, kRoundOff))
        << "delta " << delta;
  }
}

TEST(TricycleParams, DerivedInertiasFollowAppendixD) {
  const TricycleParams p;
  EXPECT_DOUBLE_EQ(p.I_cm(), 0.5 * 20.0 * (0.4 / 3.0) * (0.4 / 3.0));
  EXPECT_DOUBLE_EQ(p.I_w1(), 0.5 * 0.6 * 0.07 * 0.07);
  EXPECT_DOUBLE_EQ(p.I_w2(), 0.5 * 0.8 * 0.1 * 0.1);
  EXPECT_DOUBLE_EQ(p.J_w1(), 0.3333 * 0.6 * 0.07 * 0.07);
  EXPECT_TRUE(p.validate().empty());
  TricycleParams bad;
  bad.wheelbase_m = -1.0;
  bad.frame_mass_kg = std::nan("");
  EXPECT_EQ(bad.validate().size(), 2u);
}

}  // namespace
}  // namespace trike
