// The feasible-acceleration line (model/feasible_accel.hpp) against the
// reference dynamics: whatever torques act, Kane's forward dynamics puts the
// CM acceleration on the line a0 + u-dot e of the state, and a command on the
// line has no infeasible part.

#include "model/feasible_accel.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "model/reference_dynamics.hpp"
#include "test_util.hpp"

namespace trike {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<ReferenceDynamicsOptions> all_options(const TricycleParams& p) {
  ReferenceDynamicsOptions thesis;
  thesis.steer_inertia_coupled = false;
  ReferenceDynamicsOptions engine;
  engine.rear_wheel_yaw_inertia_kgm2 = rear_wheel_yaw_inertia_disc_kgm2(p);
  engine.rear_split = RearLateralSplit::EqualFriction;
  return {ReferenceDynamicsOptions{}, thesis, engine};
}

// Random states and torques (drive and steering, or a prescribed steering
// acceleration): the forward dynamics' CM acceleration lies on the line with
// u-dot its own rolling acceleration. Scales: |a| up to ~1e2 m/s^2 at
// |delta-dot| = 2 rad/s and the larger torques; 1e-12 m/s^2 is ~10 eps of that.
TEST(FeasibleAccel, ForwardDynamicsAccelerationLiesOnTheLine) {
  const TricycleParams p;
  test::Sampler rng(41);
  for (const auto& o : all_options(p)) {
    for (int i = 0; i < 2000; ++i) {
      const ReferenceState s{rng.uniform(-80.0, 80.0) * kDeg, rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)};
      const double tau1 = rng.uniform(-3.0, 3.0);
      const ReferenceDynamicsResult r = i % 2 == 0
                                            ? reference_forward_dynamics(p, o, s, tau1, rng.uniform(-0.1, 0.1))
                                            : reference_forward_dynamics_prescribed_steer(p, o, s, tau1,
                                                                                          rng.uniform(-20.0, 20.0));
      const FeasibleAccelLine line = feasible_accel_line(p, s.steer_rad, s.steer_rate_radps, s.rolling_speed_mps);
      const Vec2 on_line = line.offset_mps2 + r.rolling_accel_mps2 * line.direction;
      EXPECT_NEAR(r.cm_accel_body_mps2.x(), on_line.x(), 1e-12);
      EXPECT_NEAR(r.cm_accel_body_mps2.y(), on_line.y(), 1e-12);
      // The projection of the realised acceleration is itself, with its u-dot.
      const AccelSplit split = split_accel(line, r.cm_accel_body_mps2);
      EXPECT_LT(split.infeasible_body_mps2.norm(), 1e-12);
      EXPECT_NEAR(split.rolling_accel_mps2, r.rolling_accel_mps2, 1e-11);
    }
  }
}

// A command a0 + k e splits into itself and zero; a command a0 + k e + j n
// (n normal to e) has infeasible part j n and u-dot* = k.
TEST(FeasibleAccel, ProjectionSeparatesTheLineFromItsNormal) {
  const TricycleParams p;
  test::Sampler rng(42);
  for (int i = 0; i < 1000; ++i) {
    const FeasibleAccelLine line =
        feasible_accel_line(p, rng.uniform(-80.0, 80.0) * kDeg, rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
    const double k = rng.uniform(-1.0, 1.0), j = rng.uniform(-1.0, 1.0);
    const Vec2 n(-line.direction.y(), line.direction.x());
    const AccelSplit on = split_accel(line, line.offset_mps2 + k * line.direction);
    EXPECT_LT(on.infeasible_body_mps2.norm(), 1e-13);  // O(1) m/s^2 operands: a few eps
    EXPECT_NEAR(on.rolling_accel_mps2, k, 1e-13);
    const AccelSplit off = split_accel(line, line.offset_mps2 + k * line.direction + j * n);
    EXPECT_NEAR(off.rolling_accel_mps2, k, 1e-13);
    EXPECT_LT((off.infeasible_body_mps2 - j * n).norm(), 1e-13);
    EXPECT_NEAR(off.infeasible_body_mps2.dot(line.direction), 0.0, 1e-13);
  }
}

// u from a velocity that satisfies the rolling constraints is the reference's u.
TEST(FeasibleAccel, RollingSpeedFromTheConstrainedVelocity) {
  const TricycleParams p;
  test::Sampler rng(43);
  for (int i = 0; i < 1000; ++i) {
    const ReferenceState s{rng.uniform(-89.0, 89.0) * kDeg, rng.uniform(-2.0, 2.0), 0.0};
    const ReferenceTwist tw = reference_twist(p, s);
    EXPECT_NEAR(rolling_speed_from_velocity(p, s.steer_rad, tw.cm_velocity_body_mps), s.rolling_speed_mps, 1e-14);
  }
}

}  // namespace
}  // namespace trike
