// The reference dynamics against independent references: the kinetic energy
// summed body by body, the power balance by finite differences, Kane's
// equations against the Newton-Euler solve, inverse against forward, eq. 3.45,
// and the thesis's Blocks B and C.

#include "model/reference_dynamics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "model/thesis_dynamics.hpp"
#include "test_util.hpp"

namespace trike {
namespace {

using test::Near;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Options to exercise: the physical default, the thesis's assumption, and a
// rear-wheel yaw inertia with the minimum-norm split.
std::vector<ReferenceDynamicsOptions> all_options(const TricycleParams& p) {
  ReferenceDynamicsOptions thesis;
  thesis.steer_inertia_coupled = false;
  ReferenceDynamicsOptions engine;
  engine.rear_wheel_yaw_inertia_kgm2 = rear_wheel_yaw_inertia_sphere_kgm2(p);
  engine.rear_split = RearLateralSplit::EqualFriction;
  return {ReferenceDynamicsOptions{}, thesis, engine};
}

ReferenceState random_state(test::Sampler& s) {
  return ReferenceState{s.uniform(-80.0, 80.0) * kDeg, s.uniform(-2.0, 2.0), s.uniform(-2.0, 2.0)};
}

// Kinetic energy body by body from the rigid-frame velocity field, written
// independently of the library: rear axle centre P moves along body x at
// u cos(delta); theta-dot = u sin(delta)/b; v(point r) = v_P + theta-dot k x (r - P).
double kinetic_energy_by_bodies(const TricycleParams& p, const ReferenceDynamicsOptions& o, const ReferenceState& s) {
  const double b = p.wheelbase_m, c = p.rear_axle_to_cm_m, l = p.track_width_m;
  const double u = s.rolling_speed_mps, w = u * std::sin(s.steer_rad) / b;
  const Vec2 v_P(u * std::cos(s.steer_rad), 0.0);
  auto velocity = [&](double x, double y) { return Vec2(v_P.x() - w * y, v_P.y() + w * (x + c)); };
  const Vec2 v_O = velocity(0.0, 0.0), v_A = velocity(b - c, 0.0);
  const Vec2 v_2 = velocity(-c, l / 2), v_3 = velocity(-c, -l / 2);
  const double omega1 = v_A.norm() * (u < 0 ? -1.0 : 1.0) / p.front_wheel_radius_m;
  const double omega2 = v_2.x() / p.rear_wheel_radius_m, omega3 = v_3.x() / p.rear_wheel_radius_m;
  const double front_yaw = o.steer_inertia_coupled ? w + s.steer_rate_radps : s.steer_rate_radps;
  double T = 0.5 * p.frame_mass_kg * v_O.squaredNorm() + 0.5 * p.I_cm() * w * w;
  T += 0.5 * p.front_wheel_mass_kg * v_A.squaredNorm() + 0.5 * p.I_w1() * omega1 * omega1 +
       0.5 * p.J_w1() * front_yaw * front_yaw;
  T += 0.5 * p.rear_wheel_mass_kg * (v_2.squaredNorm() + v_3.squaredNorm()) +
       0.5 * p.I_w2() * (omega2 * omega2 + omega3 * omega3) + o.rear_wheel_yaw_inertia_kgm2 * w * w;
  return T;
}

TEST(ReferenceDynamics, KineticEnergyEqualsTheSumOverBodies) {
  const TricycleParams p;
  test::Sampler rng(11);
  for (const auto& o : all_options(p)) {
    for (int i = 0; i < 500; ++i) {
      const ReferenceState s = random_state(rng);
      // A dozen products of O(1) numbers: 1e-13 relative is 500 eps.
      EXPECT_TRUE(Near(reference_kinetic_energy_J(p, o, s), kinetic_energy_by_bodies(p, o, s), 1e-13, 1e-15));
    }
  }
}

TEST(ReferenceDynamics, TwistSatisfiesTheRollingConstraints) {
  const TricycleParams p;
  test::Sampler rng(12);
  for (int i = 0; i < 500; ++i) {
    const ReferenceState s = random_state(rng);
    const ReferenceTwist t = reference_twist(p, s);
    const double w = t.yaw_rate_radps, c = p.rear_axle_to_cm_m, half_l = p.half_track_m();
    const Vec2 v = t.cm_velocity_body_mps;
    // Rear axle lateral velocity, rear rolling slips, front slips (eqs. 3.23-3.29
    // in the body frame of tricycle_params.hpp): all zero to round-off.
    EXPECT_NEAR(v.y() - c * w, 0.0, 1e-15);
    EXPECT_NEAR(v.x() - half_l * w - p.rear_wheel_radius_m * t.wheel_rate_radps[1], 0.0, 1e-14);
    EXPECT_NEAR(v.x() + half_l * w - p.rear_wheel_radius_m * t.wheel_rate_radps[2], 0.0, 1e-14);
    const Vec2 v_A(v.x(), v.y() + (p.wheelbase_m - c) * w);
    const double co = std::cos(s.steer_rad), si = std::sin(s.steer_rad);
    EXPECT_NEAR(v_A.x() * co + v_A.y() * si - p.front_wheel_radius_m * t.wheel_rate_radps[0], 0.0, 1e-14);
    EXPECT_NEAR(-v_A.x() * si + v_A.y() * co, 0.0, 1e-15);
  }
}

// dT/dt along the forward dynamics, by central differences of T, equals the
// actuator power tau_1 omega_1 + tau_s delta-dot: checks Kane's equations
// (including the velocity-product term M0'/2) against the energy alone.
TEST(ReferenceDynamics, PowerBalanceByFiniteDifferences) {
  const TricycleParams p;
  test::Sampler rng(13);
  for (const auto& o : all_options(p)) {
    for (int i = 0; i < 300; ++i) {
      const ReferenceState s = random_state(rng);
      const double tau1 = rng.uniform(-2.0, 2.0), tau_s = rng.uniform(-0.05, 0.05);
      const ReferenceDynamicsResult r = reference_forward_dynamics(p, o, s, tau1, tau_s);
      const double h = 1e-5;
      auto T_at = [&](double k) {
        return reference_kinetic_energy_J(p, o,
                                          ReferenceState{s.steer_rad + k * h * s.steer_rate_radps,
                                                         s.rolling_speed_mps + k * h * r.rolling_accel_mps2,
                                                         s.steer_rate_radps + k * h * r.steer_accel_radps2});
      };
      const double dT_dt = (T_at(1.0) - T_at(-1.0)) / (2.0 * h);
      const double power = tau1 * s.rolling_speed_mps / p.front_wheel_radius_m + tau_s * s.steer_rate_radps;
      // Central difference: truncation h^2 T'''/6 ~ 1e-10 x O(10) and round-off
      // eps T / h ~ 1e-10; 1e-7 absolute on powers of O(10) W is ample and
      // still 1e4 below any missing term (the smallest, J_w1 sigma sigma' u delta-dot, is ~1e-3 W).
      EXPECT_NEAR(dT_dt, power, 1e-7) << "delta " << s.steer_rad << " u " << s.rolling_speed_mps;
    }
  }
}

// Kane's equations (forward) and the Newton-Euler solve (forces, tau_1) are
// two formulations; the forward dynamics reports their disagreement on tau_1.
TEST(ReferenceDynamics, KaneAgreesWithNewtonEuler) {
  const TricycleParams p;
  test::Sampler rng(14);
  for (const auto& o : all_options(p)) {
    for (int i = 0; i < 1000; ++i) {
      const ReferenceState s = random_state(rng);
      const double tau1 = rng.uniform(-3.0, 3.0), tau_s = rng.uniform(-0.1, 0.1);
      const ReferenceDynamicsResult r = reference_forward_dynamics(p, o, s, tau1, tau_s);
      // tau_1 ~ 3 N m from a 3x3 solve (determinant -b, condition < 10) over
      // forces up to ~1e3 N at the extreme steering rates: 1e-11 N m is
      // ~1e3 eps of the force scale times r_w1.
      EXPECT_LT(r.drive_torque_mismatch_Nm, 1e-11);
      // Spin equations 3.51 and 3.54 with the reported forces.
      EXPECT_NEAR(p.I_w1() * r.wheel_accel_radps2[0], tau1 - r.forces.friction_N[0].x() * p.front_wheel_radius_m,
                  1e-11);
      EXPECT_NEAR(p.I_w2() * r.wheel_accel_radps2[1], -r.forces.friction_N[1].x() * p.rear_wheel_radius_m, 1e-12);
      EXPECT_NEAR(p.I_w2() * r.wheel_accel_radps2[2], -r.forces.friction_N[2].x() * p.rear_wheel_radius_m, 1e-12);
    }
  }
}

TEST(ReferenceDynamics, ForwardOfPrescribedSteerIsConsistentWithTorqueForward) {
  // Feeding the steering torque the prescribed-steer solve returns into the
  // torque-driven forward dynamics reproduces u-dot and delta-ddot.
  const TricycleParams p;
  test::Sampler rng(15);
  for (const auto& o : all_options(p)) {
    for (int i = 0; i < 500; ++i) {
      const ReferenceState s = random_state(rng);
      const double tau1 = rng.uniform(-3.0, 3.0), steer_accel = rng.uniform(-20.0, 20.0);
      const ReferenceDynamicsResult a = reference_forward_dynamics_prescribed_steer(p, o, s, tau1, steer_accel);
      const ReferenceDynamicsResult b = reference_forward_dynamics(p, o, s, tau1, a.steer_torque_Nm);
      // 2x2 elimination with pivots M0 ~ 25 kg and J_w1 ~ 1e-3 kg m^2: 1e-12 relative.
      EXPECT_TRUE(Near(b.rolling_accel_mps2, a.rolling_accel_mps2, 1e-12, 1e-13));
      EXPECT_TRUE(Near(b.steer_accel_radps2, steer_accel, 1e-12, 1e-11));
    }
  }
}

// Inverse (from the commanded CM acceleration) then forward returns the
// commanded acceleration and the wanted delta-ddot.
TEST(ReferenceDynamics, InverseOfForwardReproducesTheCommandedAcceleration) {
  const TricycleParams p;
  test::Sampler rng(16);
  for (const auto& o : all_options(p)) {
    for (int i = 0; i < 2000; ++i) {
      ReferenceAccelCommand cmd;
      cmd.steer_rad = rng.uniform(-80.0, 80.0) * kDeg;
      cmd.rolling_speed_mps = rng.uniform(0.05, 2.0) * (rng.uniform(0.0, 1.0) < 0.2 ? -1.0 : 1.0);
      cmd.cm_accel_body_mps2 = Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
      cmd.steer_accel_radps2 = rng.uniform(-5.0, 5.0);
      const ReferenceAccelInverse inv = reference_inverse_dynamics_from_accel(p, o, cmd);
      ASSERT_TRUE(inv.solved);
      const ReferenceState s{cmd.steer_rad, cmd.rolling_speed_mps, inv.steer_rate_radps};
      const ReferenceDynamicsResult fwd =
          reference_forward_dynamics(p, o, s, inv.dynamics.drive_torque_Nm, inv.dynamics.steer_torque_Nm);
      // The 1e-10 on accelerations of O(1) m/s^2 (delta-dot reaches
      // ~40 rad/s at u = 0.05 m/s, so the products reach O(100)).
      EXPECT_NEAR(fwd.cm_accel_body_mps2.x(), cmd.cm_accel_body_mps2.x(), 1e-10);
      EXPECT_NEAR(fwd.cm_accel_body_mps2.y(), cmd.cm_accel_body_mps2.y(), 1e-10);
      EXPECT_TRUE(Near(fwd.steer_accel_radps2, cmd.steer_accel_radps2, 1e-10, 1e-10));
      EXPECT_LT(fwd.drive_torque_mismatch_Nm, 1e-10);
    }
  }
  // u = 0: the acceleration does not determine delta-dot.
  ReferenceAccelCommand still;
  still.cm_accel_body_mps2 = Vec2(0.5, 0.1);
  EXPECT_FALSE(reference_inverse_dynamics_from_accel(p, ReferenceDynamicsOptions{}, still).solved);
}

// Eq. 3.45 is the time derivative of eq. 3.34, delta = atan(v_y b / (v_x c)),
// so it holds with the time derivatives of the body-frame velocity components,
// v-dot = a - theta-dot k x v, not with the acceleration a itself. Read with a
// (as printed) it is off by theta-dot |v|^2 / ((c/b) v_x^2 + (b/c) v_y^2)
// = (u sin(delta)/c) (cos^2 delta + (c/b)^2 sin^2 delta) (ERRATA.md).
TEST(ReferenceDynamics, ImpliedSteerRateIsEquation345OfTheComponentDerivatives) {
  const TricycleParams p;
  test::Sampler rng(17);
  const double b = p.wheelbase_m, c = p.rear_axle_to_cm_m;
  auto eq345 = [&](const Vec2& acc, const Vec2& v) {
    return (acc.y() * v.x() - acc.x() * v.y()) / ((c / b + (b / c) * std::pow(v.y() / v.x(), 2)) * v.x() * v.x());
  };
  for (int i = 0; i < 1000; ++i) {
    ReferenceAccelCommand cmd;
    cmd.steer_rad = rng.uniform(-80.0, 80.0) * kDeg;
    cmd.rolling_speed_mps = rng.uniform(0.05, 2.0);
    cmd.cm_accel_body_mps2 = Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    const ReferenceAccelInverse inv = reference_inverse_dynamics_from_accel(p, ReferenceDynamicsOptions{}, cmd);
    const ReferenceTwist t = reference_twist(p, ReferenceState{cmd.steer_rad, cmd.rolling_speed_mps, 0.0});
    const Vec2 v = t.cm_velocity_body_mps, a = cmd.cm_accel_body_mps2;
    const double w = t.yaw_rate_radps;
    const Vec2 v_dot(a.x() + w * v.y(), a.y() - w * v.x());
    // delta-dot up to ~40 rad/s at the slowest speeds: 1e-12 relative.
    EXPECT_TRUE(Near(inv.steer_rate_radps, eq345(v_dot, v), 1e-12, 1e-12));
    const double u = cmd.rolling_speed_mps, si = std::sin(cmd.steer_rad), co = std::cos(cmd.steer_rad);
    const double literal_offset = (u * si / c) * (co * co + (c / b) * (c / b) * si * si);
    EXPECT_TRUE(Near(eq345(a, v) - inv.steer_rate_radps, literal_offset, 1e-11, 1e-12));
  }
}

TEST(ReferenceDynamics, RearSplitsShareTheSameTotal) {
  const TricycleParams p;
  test::Sampler rng(18);
  ReferenceDynamicsOptions equal_reaction, equal_friction;
  equal_friction.rear_split = RearLateralSplit::EqualFriction;
  for (int i = 0; i < 300; ++i) {
    const ReferenceState s = random_state(rng);
    const double tau1 = rng.uniform(-3.0, 3.0), tau_s = rng.uniform(-0.1, 0.1);
    const WheelForces a = reference_forward_dynamics(p, equal_reaction, s, tau1, tau_s).forces;
    const WheelForces b = reference_forward_dynamics(p, equal_friction, s, tau1, tau_s).forces;
    EXPECT_NEAR(a.reaction_N[1].y(), a.reaction_N[2].y(), 1e-12);
    EXPECT_NEAR(b.friction_N[1].y(), b.friction_N[2].y(), 1e-12);
    EXPECT_NEAR(a.friction_N[1].y() + a.friction_N[2].y(), b.friction_N[1].y() + b.friction_N[2].y(), 1e-11);
    // Everything else is independent of the split.
    EXPECT_NEAR(a.friction_N[0].y(), b.friction_N[0].y(), 1e-11);
    EXPECT_NEAR(a.reaction_N[1].x(), b.reaction_N[1].x(), 1e-12);
    // Minimum norm: G_y2^2 + G_y3^2 is never larger with the equal-friction split.
    EXPECT_LE(b.friction_N[1].squaredNorm() + b.friction_N[2].squaredNorm(),
              a.friction_N[1].squaredNorm() + a.friction_N[2].squaredNorm() + 1e-12);
  }
}

// The thesis's assumptions, for a like-for-like comparison with Blocks B, C.
ReferenceDynamicsOptions thesis_like() {
  ReferenceDynamicsOptions o;
  o.steer_inertia_coupled = false;
  o.rear_wheel_yaw_inertia_kgm2 = 0.0;
  o.rear_split = RearLateralSplit::EqualReaction;
  return o;
}

// Block C (eqs. 3.46-3.48, 3.51, 3.54) fed the reference forces returns the
// reference accelerations: the force conventions match WheelForces.
TEST(ReferenceDynamics, ThesisBlockCOfReferenceForcesGivesReferenceAccelerations) {
  const TricycleParams p;
  test::Sampler rng(19);
  for (int i = 0; i < 1000; ++i) {
    const ReferenceState s = random_state(rng);
    const double tau1 = rng.uniform(-3.0, 3.0);
    const ReferenceDynamicsResult r = reference_forward_dynamics(p, thesis_like(), s, tau1, 0.0);
    const ThesisAccelerations c = thesis_forward_dynamics(p, tau1, r.forces, s.steer_rad);
    // Forces up to ~1e2 N divided by m = 20 kg or I_cm = 0.18 kg m^2.
    EXPECT_NEAR(c.accel_body_mps2.x(), r.cm_accel_body_mps2.x(), 1e-12);
    EXPECT_NEAR(c.accel_body_mps2.y(), r.cm_accel_body_mps2.y(), 1e-12);
    EXPECT_NEAR(c.yaw_accel_radps2, r.yaw_accel_radps2, 1e-10);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.wheel_accel_radps2[k], r.wheel_accel_radps2[k], 1e-9);
  }
}

// Block B (eqs. 3.56-3.58 with the corrections of ERRATA.md) against the
// reference inverse dynamics, like for like: thesis_like() options, the same
// state (delta, omega_2, theta-dot from the rolling constraints) and the same
// commanded a; the reference's delta-dot is the one a implies (eq. 3.45).
// Random states over the ranges: delta in +-80 deg, CM speed 0-2 m/s,
// accelerations +-1 m/s^2.
TEST(ReferenceDynamics, ThesisBlockBAgreesWithReferenceInverseDynamics) {
  const TricycleParams p;
  test::Sampler rng(20);
  double max_tau = 0.0, max_F = 0.0, max_G = 0.0;  // relative to the sample's force/torque scale
  for (int i = 0; i < 20000; ++i) {
    ReferenceAccelCommand cmd;
    cmd.steer_rad = rng.uniform(-80.0, 80.0) * kDeg;
    const double speed = rng.uniform(0.01, 2.0);  // CM speed, m/s (u = 0 leaves delta-dot undetermined)
    const ReferenceState unit{cmd.steer_rad, 1.0, 0.0};
    cmd.rolling_speed_mps = speed / reference_twist(p, unit).cm_velocity_body_mps.norm();
    cmd.cm_accel_body_mps2 = Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    const ReferenceAccelInverse ref = reference_inverse_dynamics_from_accel(p, thesis_like(), cmd);
    ASSERT_TRUE(ref.solved);

    const ReferenceTwist t = reference_twist(p, ReferenceState{cmd.steer_rad, cmd.rolling_speed_mps, 0.0});
    const ThesisInverseDynamicsOutput th = thesis_inverse_dynamics(
        p, ThesisInverseDynamicsInput{cmd.cm_accel_body_mps2, t.wheel_rate_radps[1], t.yaw_rate_radps, cmd.steer_rad});
    ASSERT_TRUE(th.solved);

    double force_scale = 1.0;  // N
    for (int k = 0; k < 3; ++k)
      force_scale = std::max({force_scale, ref.dynamics.forces.reaction_N[k].cwiseAbs().maxCoeff(),
                              ref.dynamics.forces.friction_N[k].cwiseAbs().maxCoeff()});
    const double torque_scale = force_scale * p.front_wheel_radius_m;
    max_tau = std::max(max_tau, std::abs(th.drive_torque_Nm - ref.dynamics.drive_torque_Nm) / torque_scale);
    for (int k = 0; k < 3; ++k) {
      max_F = std::max(max_F, (th.forces.reaction_N[k] - ref.dynamics.forces.reaction_N[k]).cwiseAbs().maxCoeff() /
                                  force_scale);
      max_G = std::max(max_G, (th.forces.friction_N[k] - ref.dynamics.forces.friction_N[k]).cwiseAbs().maxCoeff() /
                                  force_scale);
    }
  }
  RecordProperty("max_rel_tau1", std::to_string(max_tau));
  RecordProperty("max_rel_F", std::to_string(max_F));
  RecordProperty("max_rel_G", std::to_string(max_G));
  // Agreement claimed in ERRATA.md ("Block B against the reference
  // dynamics"): measured 5e-15 (tau_1), 1.1e-14 (F, G) relative to the
  // largest force of the sample; asserted at 1e-12, i.e. twelve digits, with
  // two orders of margin for other compilers and flags. Any physical term
  // missing from either side is above 1e-4 of the scale (the smallest, the
  // rear wheels' centripetal m_w2 l theta-dot^2 split, reaches ~0.1).
  EXPECT_LT(max_tau, 1e-12);
  EXPECT_LT(max_F, 1e-12);
  EXPECT_LT(max_G, 1e-12);
}

// Where the physical model departs from the thesis's assumptions, the
// difference in tau_1 is the term the assumption drops (Kane's first
// equation times r_w1), here checked term by term for the same command:
//   steering inertia riding with the vehicle:  r_w1 J_w1 sigma (theta-ddot + delta-ddot)
//   rear wheel yaw inertia J_r:                r_w1 2 J_r sigma theta-ddot
// and the rear split changes only F_y2, F_y3, G_y2, G_y3, by m_w2 l theta-dot^2 / 2.
TEST(ReferenceDynamics, DeparturesFromTheThesisAssumptionsAreTheDroppedTerms) {
  const TricycleParams p;
  test::Sampler rng(21);
  ReferenceDynamicsOptions coupled = thesis_like();
  coupled.steer_inertia_coupled = true;
  ReferenceDynamicsOptions rear_yaw = thesis_like();
  rear_yaw.rear_wheel_yaw_inertia_kgm2 = rear_wheel_yaw_inertia_sphere_kgm2(p);
  ReferenceDynamicsOptions min_norm = thesis_like();
  min_norm.rear_split = RearLateralSplit::EqualFriction;
  const double r1 = p.front_wheel_radius_m, b = p.wheelbase_m;
  for (int i = 0; i < 2000; ++i) {
    ReferenceAccelCommand cmd;
    cmd.steer_rad = rng.uniform(-80.0, 80.0) * kDeg;
    cmd.rolling_speed_mps = rng.uniform(0.05, 2.0);
    cmd.cm_accel_body_mps2 = Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    cmd.steer_accel_radps2 = rng.uniform(-10.0, 10.0);
    const ReferenceAccelInverse base = reference_inverse_dynamics_from_accel(p, thesis_like(), cmd);
    const double sigma = std::sin(cmd.steer_rad) / b, w_dot = base.dynamics.yaw_accel_radps2;
    const ReferenceAccelInverse c = reference_inverse_dynamics_from_accel(p, coupled, cmd);
    // Torques of O(1) N m from a 3x3 solve: 1e-13 N m.
    EXPECT_NEAR(c.dynamics.drive_torque_Nm - base.dynamics.drive_torque_Nm,
                r1 * p.J_w1() * sigma * (w_dot + cmd.steer_accel_radps2), 1e-13);
    const ReferenceAccelInverse y = reference_inverse_dynamics_from_accel(p, rear_yaw, cmd);
    EXPECT_NEAR(y.dynamics.drive_torque_Nm - base.dynamics.drive_torque_Nm,
                r1 * 2.0 * rear_yaw.rear_wheel_yaw_inertia_kgm2 * sigma * w_dot, 1e-13);
    const ReferenceAccelInverse m = reference_inverse_dynamics_from_accel(p, min_norm, cmd);
    const double w = sigma * cmd.rolling_speed_mps;
    const double half_centripetal = 0.5 * p.rear_wheel_mass_kg * p.track_width_m * w * w;
    EXPECT_NEAR(m.dynamics.drive_torque_Nm, base.dynamics.drive_torque_Nm, 1e-13);
    EXPECT_NEAR(m.dynamics.forces.reaction_N[1].y() - base.dynamics.forces.reaction_N[1].y(), half_centripetal, 1e-11);
    EXPECT_NEAR(m.dynamics.forces.reaction_N[2].y() - base.dynamics.forces.reaction_N[2].y(), -half_centripetal, 1e-11);
  }
}

}  // namespace
}  // namespace trike

// ---- Contact motion: F_ext at the tip of the frame (Appendix B) ----------

namespace trike {
namespace {

// Contact forces up to 30 N in any body direction: a push of the order of the
// robot's weight at the frame tip (docking, pushing).
ExternalForce random_contact(test::Sampler& rng) {
  return ExternalForce{rng.uniform(0.0, 30.0), rng.uniform(-kPi, kPi)};
}

// The contact force's power enters the balance as -F_ext u cos(alpha - delta);
// and Kane's equations still agree with the Newton-Euler solve, which
// carries the force through the frame's balances instead.
TEST(ReferenceDynamicsContact, PowerBalanceAndKaneAgreeWithNewtonEuler) {
  const TricycleParams p;
  test::Sampler rng(31);
  for (const auto& o : all_options(p)) {
    for (int i = 0; i < 300; ++i) {
      const ReferenceState s = random_state(rng);
      const double tau1 = rng.uniform(-2.0, 2.0), tau_s = rng.uniform(-0.05, 0.05);
      const ExternalForce ext = random_contact(rng);
      const ReferenceDynamicsResult r = reference_forward_dynamics(p, o, s, tau1, tau_s, ext);
      // Same bound as KaneAgreesWithNewtonEuler: forces now also include F_ext.
      EXPECT_LT(r.drive_torque_mismatch_Nm, 1e-11);
      const double h = 1e-5;
      auto T_at = [&](double k) {
        return reference_kinetic_energy_J(p, o,
                                          ReferenceState{s.steer_rad + k * h * s.steer_rate_radps,
                                                         s.rolling_speed_mps + k * h * r.rolling_accel_mps2,
                                                         s.steer_rate_radps + k * h * r.steer_accel_radps2});
      };
      const double dT_dt = (T_at(1.0) - T_at(-1.0)) / (2.0 * h);
      const double power = tau1 * s.rolling_speed_mps / p.front_wheel_radius_m + tau_s * s.steer_rate_radps -
                           ext.force_N * s.rolling_speed_mps * std::cos(ext.angle_rad - s.steer_rad);
      // As PowerBalanceByFiniteDifferences; the contact's power is up to 60 W.
      EXPECT_NEAR(dT_dt, power, 1e-7);
    }
  }
}

// Block C of the reference's forces with the same F_ext returns the
// reference's accelerations (Block C as Appendix B prints it).
TEST(ReferenceDynamicsContact, ThesisBlockCOfReferenceForcesGivesReferenceAccelerations) {
  const TricycleParams p;
  test::Sampler rng(32);
  for (int i = 0; i < 1000; ++i) {
    const ReferenceState s = random_state(rng);
    const double tau1 = rng.uniform(-3.0, 3.0);
    const ExternalForce ext = random_contact(rng);
    const ReferenceDynamicsResult r = reference_forward_dynamics(p, thesis_like(), s, tau1, 0.0, ext);
    const ThesisAccelerations c = thesis_forward_dynamics(p, tau1, r.forces, s.steer_rad, ext);
    // Bounds of the free-motion test.
    EXPECT_NEAR(c.accel_body_mps2.x(), r.cm_accel_body_mps2.x(), 1e-12);
    EXPECT_NEAR(c.accel_body_mps2.y(), r.cm_accel_body_mps2.y(), 1e-12);
    EXPECT_NEAR(c.yaw_accel_radps2, r.yaw_accel_radps2, 1e-10);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.wheel_accel_radps2[k], r.wheel_accel_radps2[k], 1e-9);
  }
}

// Block B with F_ext (rows 1-2 as printed, rows 3-5, tau_1 and G_y1 with
// the terms of ERRATA E13) against the reference inverse dynamics extended
// by the same force, like for like as ThesisBlockBAgreesWithReferenceInverseDynamics.
// Measured: 4.8e-15 (tau_1), 1.1e-14 (F, G); with the printed rows and
// tau_1, G_y1 of free motion instead, 0.17, 0.23 and 0.18.
TEST(ReferenceDynamicsContact, ThesisBlockBAgreesWithReferenceInverseDynamics) {
  const TricycleParams p;
  test::Sampler rng(33);
  double max_tau = 0.0, max_F = 0.0, max_G = 0.0;
  for (int i = 0; i < 20000; ++i) {
    ReferenceAccelCommand cmd;
    cmd.steer_rad = rng.uniform(-80.0, 80.0) * kDeg;
    const double speed = rng.uniform(0.01, 2.0);
    const ReferenceState unit{cmd.steer_rad, 1.0, 0.0};
    cmd.rolling_speed_mps = speed / reference_twist(p, unit).cm_velocity_body_mps.norm();
    cmd.cm_accel_body_mps2 = Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    const ExternalForce ext = random_contact(rng);
    const ReferenceAccelInverse ref = reference_inverse_dynamics_from_accel(p, thesis_like(), cmd, ext);
    ASSERT_TRUE(ref.solved);
    const ReferenceTwist t = reference_twist(p, ReferenceState{cmd.steer_rad, cmd.rolling_speed_mps, 0.0});
    const ThesisInverseDynamicsOutput th = thesis_inverse_dynamics(
        p, ThesisInverseDynamicsInput{cmd.cm_accel_body_mps2, t.wheel_rate_radps[1], t.yaw_rate_radps, cmd.steer_rad},
        ext);
    ASSERT_TRUE(th.solved);
    double force_scale = std::max(1.0, ext.force_N);
    for (int k = 0; k < 3; ++k)
      force_scale = std::max({force_scale, ref.dynamics.forces.reaction_N[k].cwiseAbs().maxCoeff(),
                              ref.dynamics.forces.friction_N[k].cwiseAbs().maxCoeff()});
    max_tau = std::max(max_tau, std::abs(th.drive_torque_Nm - ref.dynamics.drive_torque_Nm) /
                                    (force_scale * p.front_wheel_radius_m));
    for (int k = 0; k < 3; ++k) {
      max_F = std::max(max_F, (th.forces.reaction_N[k] - ref.dynamics.forces.reaction_N[k]).cwiseAbs().maxCoeff() /
                                  force_scale);
      max_G = std::max(max_G, (th.forces.friction_N[k] - ref.dynamics.forces.friction_N[k]).cwiseAbs().maxCoeff() /
                                  force_scale);
    }
  }
  auto sci = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2e", v);
    return std::string(text);
  };
  RecordProperty("max_rel_tau1", sci(max_tau));
  RecordProperty("max_rel_F", sci(max_F));
  RecordProperty("max_rel_G", sci(max_G));
  // Twelve digits, as in free motion.
  EXPECT_LT(max_tau, 1e-12);
  EXPECT_LT(max_F, 1e-12);
  EXPECT_LT(max_G, 1e-12);
}

}  // namespace
}  // namespace trike
