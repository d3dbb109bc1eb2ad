#pragma once
// The thesis loop plant: Appendix D's simulation loop (TRAJ.C / OBSK.C),
// re-implemented in double precision with its order of updates:
//
//   1. steering servo: ideal (delta = delta_r) or TRAJ.C's PD step
//        delta-ddot = (k_s (delta_r - delta) - b_s delta-dot) / J_w1
//        delta-dot += delta-ddot dt;  delta += delta-dot dt + delta-ddot dt^2/2
//   2. Block B with the controller's resolved acceleration a and Block A
//      outputs (omega_2, theta-dot) at the new delta -> F, G, tau_1
//   3. Block C -> a (= commanded, by construction), theta-ddot, omega-dot_i
//   4. omega_i = omega_i(Block A) + omega-dot_i dt
//   5. forkin() (Block D): theta-dot from the rear wheels, v from omega_1, delta
//   6. v += a dt; position += v dt + a dt^2/2; theta += theta-dot dt + theta-ddot dt^2/2
//
// The plant's reported velocity is the forkin() velocity of step 5 (the
// rolling velocity); the "+= a dt" of step 6 is the part the controller adds
// back itself (controller/thesis_controller.hpp), so that the loop's velocity
// is reproduced exactly while the controller stays plant-agnostic.
// Quirks and departures are listed in src/model/ERRATA.md.
//
// Closed loop, the controller hands its resolved acceleration and Block A
// outputs over as the ResolvedCommand of advance() (model/plant.hpp).
// Open loop (no ResolvedCommand, replay of tau_1 and delta_r): there is
// no controller to carry v += a dt or to supply the resolved acceleration, so
// the plant does both itself: Block A is fed its own loop velocity
// v + a_prev dt, and the acceleration is the one the thesis model assigns to
// the applied tau_1 and the servo's delta-dot. Differentiating the rolling
// velocity v = u e(delta), e = (cos delta, (c/b) sin delta), u = r_w1 omega_1:
//   a = u-dot e(delta) + u delta-dot e'(delta) + theta-dot k x v,
// with u-dot the one unknown; tau_1 from Block B is affine in a, hence in
// u-dot, so two Block B evaluations give u-dot. Steps 2-6 then run as in the
// closed loop, and Block B returns the applied tau_1 by construction.
//
// Actuator limits (model/actuator_limits.hpp): the steering reference is
// rate-limited before step 1 and the realistic servo's torque clamped in it
// (the ideal servo has J_w1 = 0 and no torque: tau_s is recorded as 0). The
// loop's drive torque is its own Block B's at step 2; when it exceeds the
// limit, the acceleration handed to Block C is moved along the rolling
// direction e(delta) = (cos delta, (c/b) sin delta), the only direction the
// drive acts in, to a + lambda e with Block B's tau_1 = the clamped torque
// (tau_1 is affine in a: two Block B evaluations give lambda, as in the open
// loop). In the open loop the scheduled torque is clamped before it is
// converted to an acceleration.

#include "model/actuator_limits.hpp"
#include "model/plant.hpp"
#include "model/steering_servo.hpp"
#include "model/thesis_dynamics.hpp"
#include "model/thesis_plant_options.hpp"
#include "model/tricycle_params.hpp"

namespace trike {

class ThesisPlant : public Plant {
 public:
  ThesisPlant(const TricycleParams& robot, const SteeringServoParams& servo, const ThesisLoopOptions& options,
              const Vec2& start_position_m, double start_heading_rad);

  std::string name() const override { return "thesis"; }
  PlanarState state() const override;
  void reset() override;
  void set_actuator_limits(const ActuatorLimits& limits) { limiter_ = ActuatorLimiter(limits); }

 private:
  StepReport do_advance(const Actuation& actuation, double dt_s,
                        const std::optional<ResolvedCommand>& resolved) override;

  TricycleParams robot_;
  SteeringServoParams servo_;
  ThesisLoopOptions options_;
  ActuatorLimiter limiter_;
  Vec2 start_position_m_;
  double start_heading_rad_;
  // Loop variables of TRAJ.C, double precision.
  Vec2 position_m_;                 // X, Y (world)
  Vec2 body_accumulated_m_;         // x, y of the literal body-frame accumulation
  double heading_rad_;              // qk
  Eigen::Matrix2d heading_to_world_;  // body_to_world(heading_rad_), taken once per step
  Vec2 rolling_velocity_body_mps_;  // vx, vy after forkin()
  double yaw_rate_radps_ = 0.0;     // dqk after forkin()
  double steer_rad_ = 0.0;          // del
  double steer_rate_radps_ = 0.0;   // ddel
  std::array<double, 3> wheel_rate_radps_{0, 0, 0};  // ohm1..3
  Vec2 last_accel_body_mps2_ = Vec2::Zero();          // a of the last step (open loop carries it)
  ThesisDynamics dynamics_;                           // Blocks B and C with robot_'s constants, computed once

  // The controller-side quantities of an open-loop step (see above).
  ResolvedCommand open_loop_command(const Actuation& actuation, double steer_before_rad, double dt_s) const;
};

}  // namespace trike
