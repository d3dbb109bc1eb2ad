#pragma once
// The exact analytic plant: the reference dynamics (model/reference_dynamics.hpp)
// integrated as a true forward dynamics from the actuator inputs.
//
// Each control period of dt_c is cut into n = ceil(dt_c / substep_s) equal RK4
// steps. The drive torque tau_1 = actuation.drive_torque_Nm is held
// over the period (zero-order hold). The steering:
//   realistic: the servo torque tau_s = k_s (delta_r - delta) - b_s delta-dot
//              (SteeringServoParams::torque_Nm) is evaluated at every RK4
//              stage and acts on J_w1 through the dynamics (delta, delta-dot
//              are states);
//   ideal:     delta(t) is a kinematic input, the linear ramp from the
//              previous command to the new one over the period, so that
//              delta reaches each command at the end of its period and the
//              ramp's rate delta-dot = (delta_r - delta_prev)/dt_c enters the
//              dynamics. At a period boundary delta-dot jumps; the steering
//              actuator's impulse acts on the delta coordinate only, so the
//              generalized momentum of the rolling speed,
//                p_u = dT/du = M0 u + J_w1 sigma (sigma u + delta-dot),
//              is continuous across the jump and u is reset from it (with the
//              thesis option J_w1 is not in p_u and u is continuous). Within
//              a period delta-ddot = 0. The ramp lags the commands by one
//              period; the trajectory converges (first order) as dt_c -> 0.
// The integrated state also carries the work of tau_1 omega_1 and of
// tau_s delta-dot (the jump's impulse work is its kinetic-energy change), so
// that the energy balance can be audited.
//
// state(): the CM world velocity, yaw rate and wheel rates follow from the
// generalized speeds through the rolling constraints (reference_twist), so the
// constraints hold by construction. StepReport: applied tau_1, the reference
// F, G at the end of the period, the energy audit (kinetic energy and tau_s
// at the end of the period, the drive and steering work since the start) and
// the actuators' record.
//
// Actuator limits (model/actuator_limits.hpp): tau_1 is clamped and the
// steering command rate-limited once per period; the realistic servo's
// torque is clamped at every RK4 stage, so the work integral is the applied
// torque's.

#include "model/actuator_limits.hpp"
#include "model/exact_plant_options.hpp"
#include "model/plant.hpp"
#include "model/reference_dynamics.hpp"
#include "model/steering_servo.hpp"

namespace trike {

class ExactPlant : public Plant {
 public:
  ExactPlant(const TricycleParams& robot, const SteeringServoParams& servo, const ExactPlantOptions& options,
             const Vec2& start_position_m, double start_heading_rad,
             const ReferenceDynamicsOptions& dynamics = ReferenceDynamicsOptions{});

  std::string name() const override { return "exact"; }
  PlanarState state() const override;
  void reset() override;  // back to rest at the start pose (also undoes set_dynamic_state)
  void set_actuator_limits(const ActuatorLimits& limits) { limiter_ = ActuatorLimiter(limits); }

  // Start from a moving or steered state instead of rest (tests, replays).
  // With the ideal servo, the steering angle is also the previous command.
  void set_dynamic_state(const ReferenceState& s);
  const ReferenceState& dynamic_state() const { return dyn_; }
  double time_s() const { return time_s_; }
  double kinetic_energy_J() const;
  double drive_work_J() const { return drive_work_J_; }  // integral of tau_1 omega_1 since the start
  double steer_work_J() const { return steer_work_J_; }  // integral of tau_s delta-dot since the start

 private:
  StepReport do_advance(const Actuation& actuation, double dt_s,
                        const std::optional<ResolvedCommand>& resolved) override;
  void advance_realistic(double drive_torque_Nm, double steer_cmd_rad, double dt_s, int substeps);
  void advance_ideal(double drive_torque_Nm, double steer_cmd_rad, double dt_s, int substeps);
  void check_finite(const char* where) const;

  TricycleParams robot_;
  SteeringServoParams servo_;
  ExactPlantOptions options_;
  ReferenceDynamicsOptions dynamics_;
  ActuatorLimiter limiter_;
  Vec2 start_position_m_;
  double start_heading_rad_;
  Vec2 position_m_;        // CM, world frame
  double heading_rad_;     // theta
  ReferenceState dyn_;     // delta, u, delta-dot
  double time_s_ = 0.0;
  double drive_work_J_ = 0.0;
  double steer_work_J_ = 0.0;
};

}  // namespace trike
