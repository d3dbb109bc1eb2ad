#include "model/thesis_plant.hpp"

#include <cmath>
#include <string>

#include "model/angle.hpp"
#include "model/kinematics.hpp"
#include "model/numerical_fault.hpp"
#include "model/thesis_dynamics.hpp"

namespace trike {

ThesisPlant::ThesisPlant(const TricycleParams& robot, const SteeringServoParams& servo,
                         const ThesisLoopOptions& options, const Vec2& start_position_m, double start_heading_rad)
    : robot_(robot),
      servo_(servo),
      options_(options),
      start_position_m_(start_position_m),
      start_heading_rad_(start_heading_rad),
      position_m_(start_position_m),
      body_accumulated_m_(Vec2::Zero()),
      heading_rad_(start_heading_rad),
      heading_to_world_(body_to_world(start_heading_rad)),
      rolling_velocity_body_mps_(Vec2::Zero()),
      dynamics_(robot) {}

void ThesisPlant::reset() {
  position_m_ = start_position_m_;
  body_accumulated_m_ = Vec2::Zero();
  heading_rad_ = start_heading_rad_;
  heading_to_world_ = body_to_world(start_heading_rad_);
  rolling_velocity_body_mps_ = Vec2::Zero();
  yaw_rate_radps_ = 0.0;
  steer_rad_ = 0.0;
  steer_rate_radps_ = 0.0;
  wheel_rate_radps_ = {0.0, 0.0, 0.0};
  last_accel_body_mps2_ = Vec2::Zero();
  limiter_.reset();
}

PlanarState ThesisPlant::state() const {
  PlanarState s;
  s.position_m = position_m_;
  s.heading_rad = heading_rad_;
  s.velocity_mps = heading_to_world_ * rolling_velocity_body_mps_;
  s.yaw_rate_radps = yaw_rate_radps_;
  s.steer_rad = steer_rad_;
  s.steer_rate_radps = steer_rate_radps_;
  s.wheel_rate_radps = wheel_rate_radps_;
  return s;
}

ResolvedCommand ThesisPlant::open_loop_command(const Actuation& actuation, double steer_before_rad,
                                               double dt) const {
  ResolvedCommand u;
  const Vec2 loop_velocity = rolling_velocity_body_mps_ + last_accel_body_mps2_ * dt;
  u.block_a = inverse_kinematics(robot_, loop_velocity);
  const double b = robot_.wheelbase_m, c = robot_.rear_axle_to_cm_m;
  // The steering rate the period's change of direction implies (the short way:
  // a command 2 pi away is the same wheel direction).
  const double d = steer_rad_, d_dot = wrap_to_pi(steer_rad_ - steer_before_rad) / dt;
  const double rolling_speed = robot_.front_wheel_radius_m * u.block_a.omega1_radps;
  const Vec2 e(std::cos(d), (c / b) * std::sin(d)), e_prime(-std::sin(d), (c / b) * std::cos(d));
  const double w = u.block_a.yaw_rate_radps;
  const Vec2 a0 = rolling_speed * d_dot * e_prime + w * Vec2(-loop_velocity.y(), loop_velocity.x());
  auto torque_for = [&](const Vec2& a) {
    return thesis_inverse_dynamics(robot_, {a, u.block_a.omega2_radps, w, d}).drive_torque_Nm;
  };
  const double tau_at_a0 = torque_for(a0), tau_per_u_dot = torque_for(a0 + e) - tau_at_a0;
  if (!(std::abs(tau_per_u_dot) > 0.0) || !std::isfinite(tau_per_u_dot))
    throw NumericalFault("thesis loop (open loop): drive torque does not move the robot at delta = " + std::to_string(d));
  u.accel_body_mps2 = a0 + ((actuation.drive_torque_Nm - tau_at_a0) / tau_per_u_dot) * e;
  return u;
}

StepReport ThesisPlant::do_advance(const Actuation& actuation, double dt,
                                   const std::optional<ResolvedCommand>& resolved) {
  // 1. Steering servo, TRAJ.C's update order and integration.
  limiter_.begin_period();
  const double steer_cmd = limiter_.steer_reference_rad(actuation.steer_cmd_rad, steer_rad_, dt);
  const double steer_before = steer_rad_;
  if (servo_.mode == SteeringMode::Ideal) {
    steer_rate_radps_ = (steer_cmd - steer_rad_) / dt;  // recorded only; the loop has J_w1 = 0
    steer_rad_ = steer_cmd;
    limiter_.record_steer_torque(0.0);
  } else {
    const double J = robot_.J_w1();
    const double steer_accel = limiter_.steer_torque_Nm(servo_.torque_Nm(steer_cmd, steer_rad_, steer_rate_radps_, J)) / J;
    steer_rate_radps_ += steer_accel * dt;
    steer_rad_ += steer_rate_radps_ * dt + 0.5 * steer_accel * dt * dt;
  }

  Actuation scheduled = actuation;
  if (!resolved) scheduled.drive_torque_Nm = limiter_.drive_torque_Nm(scheduled.drive_torque_Nm);
  const ResolvedCommand control = resolved ? *resolved : open_loop_command(scheduled, steer_before, dt);

  // Blocks B, C and D all read the new steering angle: its sine and cosine once.
  const SinCos steer(steer_rad_);

  // 2. Block B at the new steering angle, fed the controller's resolved
  // acceleration and Block A outputs (TRAJ.C calls invdyn(ax, ay, ohm2, dqk, del)).
  const ThesisBlockBSystem system =
      dynamics_.block_b_system(control.block_a.omega2_radps, control.block_a.yaw_rate_radps, steer);
  ThesisInverseDynamicsOutput inv = dynamics_.block_b(system, control.accel_body_mps2);
  if (!inv.solved) throw NumericalFault("thesis loop: the 5x5 system of eq. 3.56 is singular at delta = " +
                                        std::to_string(steer_rad_) + " rad");
  double drive_torque_Nm = inv.drive_torque_Nm;
  if (resolved) {
    drive_torque_Nm = limiter_.drive_torque_Nm(inv.drive_torque_Nm);
    if (limiter_.period().drive_saturated) {
      // The drive saturates: a + lambda e with Block B's tau_1 = the clamped torque (header).
      const Vec2 e(steer.cos, robot_.rear_axle_to_cm_m / robot_.wheelbase_m * steer.sin);
      const double tau_per_lambda =
          dynamics_.block_b(system, control.accel_body_mps2 + e).drive_torque_Nm - inv.drive_torque_Nm;
      if (!(std::abs(tau_per_lambda) > 0.0) || !std::isfinite(tau_per_lambda))
        throw NumericalFault("thesis loop: drive torque does not move the robot at delta = " + std::to_string(steer_rad_));
      inv = dynamics_.block_b(system, control.accel_body_mps2 +
                                          ((drive_torque_Nm - inv.drive_torque_Nm) / tau_per_lambda) * e);
      if (!inv.solved) throw NumericalFault("thesis loop: the 5x5 system of eq. 3.56 is singular at delta = " +
                                            std::to_string(steer_rad_) + " rad");
    }
  }

  // 3. Block C: returns the commanded acceleration by construction (the
  // clamped drive's acceleration when the drive saturates).
  const ThesisAccelerations acc =
      dynamics_.block_c(limiter_.period().drive_saturated ? drive_torque_Nm : inv.drive_torque_Nm, inv.forces, steer);

  // 4. Wheel rates: Block A's rates plus one Euler step of Block C's.
  const std::array<double, 3> block_a_rates{control.block_a.omega1_radps, control.block_a.omega2_radps,
                                            control.block_a.omega3_radps};
  for (int i = 0; i < 3; ++i) wheel_rate_radps_[i] = block_a_rates[i] + acc.wheel_accel_radps2[i] * dt;

  // 5. forkin(): yaw rate from the rear wheels, velocity from the front wheel,
  // yaw acceleration from the rear-axle lateral constraint (eq. 3.42).
  const BodyTwist twist = forward_kinematics_block_d_sincos(robot_, wheel_rate_radps_[0], wheel_rate_radps_[1],
                                                            wheel_rate_radps_[2], steer);
  yaw_rate_radps_ = twist.yaw_rate_radps;
  const double w = yaw_rate_radps_;
  const double yaw_accel = (acc.accel_body_mps2.y() - robot_.half_track_m() * w * w -
                            robot_.rear_wheel_radius_m * wheel_rate_radps_[1] * w) /
                           robot_.rear_axle_to_cm_m;
  rolling_velocity_body_mps_ = twist.velocity_mps;

  // 6. v += a dt, then position and heading (TRAJ.C).
  const Vec2 a = acc.accel_body_mps2;
  last_accel_body_mps2_ = a;
  const Vec2 loop_velocity = rolling_velocity_body_mps_ + a * dt;
  const Vec2 body_step = loop_velocity * dt + 0.5 * a * dt * dt;
  heading_rad_ += w * dt + 0.5 * yaw_accel * dt * dt;
  heading_to_world_ = body_to_world(heading_rad_);  // also state()'s, until the next step
  if (options_.position == ThesisPositionIntegration::LiteralBody) {
    body_accumulated_m_ += body_step;
    position_m_ = heading_to_world_ * body_accumulated_m_ + start_position_m_;
  } else {
    position_m_ += heading_to_world_ * body_step;
  }

  if (!position_m_.allFinite() || !std::isfinite(heading_rad_) || !rolling_velocity_body_mps_.allFinite())
    throw NumericalFault("thesis loop: non-finite state");

  StepReport report;
  report.applied_drive_torque_Nm = limiter_.period().drive_saturated ? drive_torque_Nm : inv.drive_torque_Nm;
  report.forces = inv.forces;
  report.actuators = limiter_.period();
  if (!resolved) report.actuators.drive_torque_Nm = report.applied_drive_torque_Nm;
  return report;
}

}  // namespace trike
