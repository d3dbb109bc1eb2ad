#pragma once
// Cartesian force rescaling (Ch. VI: "Torque saturation and other motion
// constraints can be incorporated in the controller using a Cartesian force
// rescaling scheme" [Necsulescu, 1990]): when Block B's drive torque for the
// commanded CM acceleration exceeds the drive's limit, shrink the command,
// keeping its direction, by the largest factor whose torque fits.
//
// Block B is affine in the commanded acceleration at a fixed state (eq. 3.56
// is linear in its right-hand side, which is affine in m a; eq. 3.57 is linear
// in the forces), so along a ray a(s) = a_base + s d the torque is
// tau_1(s) = tau_1(0) + s (tau_1(1) - tau_1(0)), and the largest s in [0, 1]
// with |tau_1(s)| <= tau_max is a closed form of two Block B solves.

#include <functional>
#include <optional>

#include "model/thesis_dynamics.hpp"

namespace trike {

// Which part of the command gives way first.
enum class RescalePriority {
  RepulsionFirst,  // scale the attraction; the repulsion too only if it alone does not fit
  Uniform,         // scale attraction and repulsion together
};

struct RescaledCommand {
  Vec2 accel_body_mps2 = Vec2::Zero();  // the command Block B is given, body frame
  double attraction_scale = 1.0;        // factor on the attraction, in [0, 1]
  double repulsion_scale = 1.0;         // factor on the repulsion, in [0, 1]
  ThesisInverseDynamicsOutput block_b;  // Block B at accel_body_mps2
  // False when even the zero command needs more than the limit (the state's
  // velocity terms alone exceed it): the command is then zero and the plant's
  // clipping decides.
  bool fits = true;
};

// `state` carries omega_2, theta-dot and delta (its accel_body_mps2 is
// ignored); attraction and repulsion are the two parts of the commanded CM
// acceleration in the body frame. max_drive_torque_Nm > 0. Returns nullopt
// when Block B cannot be solved at this state (the caller's numerical fault).
std::optional<RescaledCommand> rescale_for_drive_limit(const TricycleParams& robot,
                                                       const ThesisInverseDynamicsInput& state,
                                                       const Vec2& attraction_body_mps2,
                                                       const Vec2& repulsion_body_mps2, double max_drive_torque_Nm,
                                                       RescalePriority priority,
                                                       const ExternalForce& external = {});

// The same priorities for any command-to-torque map that is affine in the
// command at a fixed state (the controller's: Block B of the command itself,
// of its feasible projection, or of the curvature law's feasible
// acceleration, all affine in the command; the curvature law's creep floor is
// the one exception, and the plant's clip then takes the rest).
struct CommandScale {
  double attraction = 1.0;  // factor on the attraction, in [0, 1]
  double repulsion = 1.0;   // factor on the repulsion, in [0, 1]
  bool fits = true;         // false: even the zero command exceeds the limit (both factors 0)
};
CommandScale scale_command_for_drive_limit(const std::function<double(const Vec2&)>& drive_torque_of_command_Nm,
                                           const Vec2& attraction, const Vec2& repulsion,
                                           double max_drive_torque_Nm, RescalePriority priority);

// The largest s in [0, 1] with |tau0 + s (tau1 - tau0)| <= limit, given
// |tau0| <= limit: the closed form above, exposed for its test.
double largest_fitting_scale(double tau_at_zero_Nm, double tau_at_one_Nm, double limit_Nm);

}  // namespace trike
