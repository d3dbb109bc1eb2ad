#include "controller/force_rescaling.hpp"

#include <algorithm>
#include <cmath>

namespace trike {

double largest_fitting_scale(double tau0, double tau1, double limit) {
  if (std::abs(tau1) <= limit) return 1.0;
  // tau(s) leaves [-limit, limit] through the bound on tau1's side.
  const double bound = tau1 > 0.0 ? limit : -limit;
  return std::clamp((bound - tau0) / (tau1 - tau0), 0.0, 1.0);
}

CommandScale scale_command_for_drive_limit(const std::function<double(const Vec2&)>& tau, const Vec2& attraction,
                                           const Vec2& repulsion, double limit, RescalePriority priority) {
  CommandScale k;
  const double tau_full = tau(attraction + repulsion);
  if (std::abs(tau_full) <= limit) return k;
  if (priority == RescalePriority::RepulsionFirst) {
    const double tau_repulsion = tau(repulsion);
    if (std::abs(tau_repulsion) <= limit) {
      k.attraction = largest_fitting_scale(tau_repulsion, tau_full, limit);
      return k;
    }
    k.attraction = 0.0;
    const double tau_zero = tau(Vec2::Zero());
    if (std::abs(tau_zero) > limit) return {0.0, 0.0, false};
    k.repulsion = largest_fitting_scale(tau_zero, tau_repulsion, limit);
    return k;
  }
  const double tau_zero = tau(Vec2::Zero());
  if (std::abs(tau_zero) > limit) return {0.0, 0.0, false};
  k.attraction = k.repulsion = largest_fitting_scale(tau_zero, tau_full, limit);
  return k;
}

std::optional<RescaledCommand> rescale_for_drive_limit(const TricycleParams& robot,
                                                       const ThesisInverseDynamicsInput& state,
                                                       const Vec2& attraction, const Vec2& repulsion,
                                                       double limit, RescalePriority priority,
                                                       const ExternalForce& external) {
  auto block_b = [&](const Vec2& a) {
    ThesisInverseDynamicsInput in = state;
    in.accel_body_mps2 = a;
    return thesis_inverse_dynamics(robot, in, external);
  };
  RescaledCommand out;
  out.block_b = block_b(attraction + repulsion);
  if (!out.block_b.solved) return std::nullopt;
  out.accel_body_mps2 = attraction + repulsion;
  if (std::abs(out.block_b.drive_torque_Nm) <= limit) return out;  // fits as commanded

  // Along a ray from `base` in direction `dir`: scale s, torque at s = 1 known.
  auto scale_along = [&](const Vec2& base, const ThesisInverseDynamicsOutput& at_base, const Vec2& dir,
                         double tau_full) -> std::pair<double, Vec2> {
    const double s = largest_fitting_scale(at_base.drive_torque_Nm, tau_full, limit);
    return {s, base + s * dir};
  };
  const double tau_full = out.block_b.drive_torque_Nm;
  if (priority == RescalePriority::RepulsionFirst) {
    const ThesisInverseDynamicsOutput at_repulsion = block_b(repulsion);
    if (!at_repulsion.solved) return std::nullopt;
    if (std::abs(at_repulsion.drive_torque_Nm) <= limit) {
      const auto [s, a] = scale_along(repulsion, at_repulsion, attraction, tau_full);
      out.attraction_scale = s;
      out.accel_body_mps2 = a;
      out.block_b = block_b(a);
      return out.block_b.solved ? std::optional(out) : std::nullopt;
    }
    // The repulsion alone does not fit: drop the attraction, scale the rest.
    out.attraction_scale = 0.0;
    const ThesisInverseDynamicsOutput at_zero = block_b(Vec2::Zero());
    if (!at_zero.solved) return std::nullopt;
    if (std::abs(at_zero.drive_torque_Nm) > limit) {
      out.fits = false, out.repulsion_scale = 0.0, out.accel_body_mps2 = Vec2::Zero(), out.block_b = at_zero;
      return out;
    }
    const auto [s, a] = scale_along(Vec2::Zero(), at_zero, repulsion, at_repulsion.drive_torque_Nm);
    out.repulsion_scale = s;
    out.accel_body_mps2 = a;
  } else {
    const ThesisInverseDynamicsOutput at_zero = block_b(Vec2::Zero());
    if (!at_zero.solved) return std::nullopt;
    if (std::abs(at_zero.drive_torque_Nm) > limit) {
      out.fits = false, out.attraction_scale = out.repulsion_scale = 0.0;
      out.accel_body_mps2 = Vec2::Zero(), out.block_b = at_zero;
      return out;
    }
    const auto [s, a] = scale_along(Vec2::Zero(), at_zero, attraction + repulsion, tau_full);
    out.attraction_scale = out.repulsion_scale = s;
    out.accel_body_mps2 = a;
  }
  out.block_b = block_b(out.accel_body_mps2);
  return out.block_b.solved ? std::optional(out) : std::nullopt;
}

}  // namespace trike
