// Cartesian force rescaling against a bisection on Block B itself: the
// closed form of controller/force_rescaling.hpp relies on Block B being affine
// in the commanded acceleration; the bisection does not.
#include "controller/force_rescaling.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "model/kinematics.hpp"
#include "test_util.hpp"

namespace trike {
namespace {

// A state the rolling constraints allow: delta and the front wheel's rate
// give the twist (eqs. 3.25, 3.30, 3.31) and omega_2 (eq. 3.32).
ThesisInverseDynamicsInput random_state(const TricycleParams& p, test::Sampler& rng) {
  const double delta = rng.uniform(-1.0, 1.0), omega1 = rng.uniform(0.0, 12.0);
  const BodyTwist twist = forward_kinematics_front(p, omega1, delta);
  return ThesisInverseDynamicsInput{Vec2::Zero(), rear_wheel_rates(p, twist)[0], twist.yaw_rate_radps, delta};
}

double tau_at(const TricycleParams& p, ThesisInverseDynamicsInput in, const Vec2& a) {
  in.accel_body_mps2 = a;
  return thesis_inverse_dynamics(p, in).drive_torque_Nm;
}

// Largest s in [0, 1] with |tau(base + s dir)| <= limit, by bisection on
// Block B's own torques: it needs only that the fitting s form an interval
// from 0, not the two-point formula of the closed form.
double bisect(const TricycleParams& p, const ThesisInverseDynamicsInput& in, const Vec2& base, const Vec2& dir,
              double limit) {
  if (std::abs(tau_at(p, in, base + dir)) <= limit) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::abs(tau_at(p, in, base + mid * dir)) <= limit ? lo : hi) = mid;
  }
  return lo;
}

TEST(ForceRescaling, ClosedFormAgreesWithBisection) {
  const TricycleParams p;
  test::Sampler rng(41);
  int scaled = 0, repulsion_scaled = 0;
  for (int i = 0; i < 2000; ++i) {
    const ThesisInverseDynamicsInput in = random_state(p, rng);
    const Vec2 attraction(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
    const Vec2 repulsion(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
    const double limit = rng.uniform(0.05, 1.5);  // N m; unsaturated peaks are ~1-3 N m
    for (RescalePriority priority : {RescalePriority::RepulsionFirst, RescalePriority::Uniform}) {
      const auto r = rescale_for_drive_limit(p, in, attraction, repulsion, limit, priority);
      ASSERT_TRUE(r.has_value());
      if (!r->fits) {
        EXPECT_GT(std::abs(tau_at(p, in, Vec2::Zero())), limit);
        continue;
      }
      // The torque fits, to the round-off of two Block B solves.
      EXPECT_LE(std::abs(r->block_b.drive_torque_Nm), limit * (1.0 + 1e-12) + 1e-13);
      // And s is the largest that fits: the bisection's, to its resolution
      // plus the closed form's round-off (tau varies by ~1 N m over s in [0, 1]).
      if (priority == RescalePriority::Uniform) {
        EXPECT_NEAR(r->attraction_scale, bisect(p, in, Vec2::Zero(), attraction + repulsion, limit), 1e-11);
        EXPECT_EQ(r->attraction_scale, r->repulsion_scale);
      } else if (r->attraction_scale > 0.0 || r->repulsion_scale == 1.0) {
        EXPECT_EQ(r->repulsion_scale, 1.0);
        EXPECT_NEAR(r->attraction_scale, bisect(p, in, repulsion, attraction, limit), 1e-11);
      } else {
        ++repulsion_scaled;
        EXPECT_GT(std::abs(tau_at(p, in, repulsion)), limit);
        EXPECT_NEAR(r->repulsion_scale, bisect(p, in, Vec2::Zero(), repulsion, limit), 1e-11);
      }
      if (r->attraction_scale < 1.0) ++scaled;
      // The direction of each scaled part is kept.
      const Vec2 expected = r->attraction_scale * attraction + r->repulsion_scale * repulsion;
      EXPECT_NEAR((r->accel_body_mps2 - expected).norm(), 0.0, 1e-15);
    }
  }
  // The draws exercise every branch.
  EXPECT_GT(scaled, 500);
  EXPECT_GT(repulsion_scaled, 50);
}

// The controller's form, for any affine command-to-torque map, gives the
// scales of the Block B form (tested against bisection above) when the map is
// Block B of the command, and fits on the feasible projection's map (Block B
// of a0 + (e . (a - a0) / |e|^2) e, the thesis law with block_b_accel =
// feasible) by bisection.
TEST(ForceRescaling, AnyAffineMapAgreesWithTheBlockBFormAndWithBisection) {
  const TricycleParams p;
  test::Sampler rng(43);
  for (int i = 0; i < 500; ++i) {
    const ThesisInverseDynamicsInput in = random_state(p, rng);
    const Vec2 attraction(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
    const Vec2 repulsion(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
    const double limit = rng.uniform(0.05, 1.5);
    for (RescalePriority priority : {RescalePriority::RepulsionFirst, RescalePriority::Uniform}) {
      const auto block_b_form = rescale_for_drive_limit(p, in, attraction, repulsion, limit, priority);
      ASSERT_TRUE(block_b_form.has_value());
      const CommandScale k = scale_command_for_drive_limit([&](const Vec2& a) { return tau_at(p, in, a); }, attraction,
                                                           repulsion, limit, priority);
      EXPECT_EQ(k.fits, block_b_form->fits);
      EXPECT_EQ(k.attraction, block_b_form->attraction_scale);
      EXPECT_EQ(k.repulsion, block_b_form->repulsion_scale);
    }
    // Projected map, uniform priority: the scale is the bisection's on the projected torques.
    const Vec2 a0(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
    const Vec2 e(std::cos(in.steer_rad), (p.rear_axle_to_cm_m / p.wheelbase_m) * std::sin(in.steer_rad));
    auto projected = [&](const Vec2& a) { return tau_at(p, in, a0 + (e.dot(a - a0) / e.squaredNorm()) * e); };
    const CommandScale k =
        scale_command_for_drive_limit(projected, attraction, repulsion, limit, RescalePriority::Uniform);
    if (!k.fits) continue;
    double lo = 0.0, hi = 1.0;
    if (std::abs(projected(attraction + repulsion)) <= limit) lo = 1.0;
    for (int j = 0; j < 200 && hi - lo > 1e-15; ++j) {
      const double mid = 0.5 * (lo + hi);
      (std::abs(projected(mid * (attraction + repulsion))) <= limit ? lo : hi) = mid;
    }
    EXPECT_NEAR(k.attraction, lo, 1e-11);  // as above: bisection resolution plus round-off
  }
}

TEST(ForceRescaling, CommandThatFitsIsUntouched) {
  const TricycleParams p;
  const ThesisInverseDynamicsInput in{Vec2::Zero(), 0.0, 0.0, 0.0};
  // Straight from rest: tau_1 = r_w1 M_eff a_x = 0.2 * 23.3 * 0.1 = 0.466 N m.
  const auto r = rescale_for_drive_limit(p, in, Vec2(0.1, 0.0), Vec2::Zero(), 1.0, RescalePriority::Uniform);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->attraction_scale, 1.0);
  EXPECT_EQ(r->accel_body_mps2, Vec2(0.1, 0.0));
  // Halve the limit: the straight line's torque is linear through zero, so
  // the scale is limit / torque exactly.
  const double tau = tau_at(p, in, Vec2(0.1, 0.0));
  const auto half = rescale_for_drive_limit(p, in, Vec2(0.1, 0.0), Vec2::Zero(), 0.5 * tau, RescalePriority::Uniform);
  ASSERT_TRUE(half.has_value());
  EXPECT_NEAR(half->attraction_scale, 0.5, 1e-15);
}

TEST(ForceRescaling, LargestFittingScaleClosedForm) {
  EXPECT_EQ(largest_fitting_scale(0.0, 0.5, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(largest_fitting_scale(0.0, 4.0, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(largest_fitting_scale(0.5, -2.5, 1.0), 0.5);   // leaves through -1 at s = 1.5/3
  EXPECT_DOUBLE_EQ(largest_fitting_scale(-1.0, 3.0, 1.0), 0.5);   // from the lower bound to the upper
}

}  // namespace
}  // namespace trike
