#pragma once
// Actuator limits (scene keys robot.max_drive_torque_Nm,
// robot.max_steer_torque_Nm, robot.max_steer_rate_radps): the saturation the
// thesis names but does not simulate (Ch. VI: impedance control of a
// non-omnidirectional robot "is further limited by servomotors saturation
// torque"). Saturation is physics, so every plant applies it, through one
// ActuatorLimiter at the start of its advance and, for the realistic servo,
// at each evaluation of the servo torque:
//
//   drive:      tau_1 applied = clamp(tau_1 commanded, +-max_drive_torque_Nm),
//               held over the period like the command;
//   steer rate: the servo's reference moves toward delta_r by at most
//               max_steer_rate_radps dt_c per period (the short way round):
//               a slew limit on the servo input. The ideal servo follows its
//               reference exactly, so |delta-dot| <= the limit holds exactly;
//               the realistic servo's closed loop k_s / (J_w1 s^2 + b_s s +
//               k_s) is overdamped at TRAJ.C's damping ratio 2.5 and has no
//               zero, so its impulse response is non-negative with unit area
//               and its rate never exceeds the reference's, up to the
//               coupling of delta with the rolling motion;
//   steer torque: the realistic servo's torque (model/steering_servo.hpp)
//               tau_s = k_s (delta_r - delta) - b_s delta-dot is clamped to
//               +-max_steer_torque_Nm before it acts on J_w1. The ideal servo
//               is a kinematic constraint (the thesis's J_w1 = 0, Fig. 5.1a)
//               with no torque of its own to limit, so the scene loader
//               refuses a steer torque limit with it.
//
// Every limit defaults to +infinity; an unlimited actuator passes its input
// through unchanged (clamp against +-inf is the identity), so runs without
// limits are bit-identical to runs before the limits existed.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "model/planar_state.hpp"

namespace trike {

struct ActuatorLimits {
  static constexpr double kUnlimited = std::numeric_limits<double>::infinity();
  double max_drive_torque_Nm = kUnlimited;   // |tau_1| on the front wheel axle
  double max_steer_torque_Nm = kUnlimited;   // |tau_s| of the steering servo about the steering axis
  double max_steer_rate_radps = kUnlimited;  // |d delta_r / dt| of the servo's reference
  bool drive_limited() const { return max_drive_torque_Nm < kUnlimited; }
  bool steer_torque_limited() const { return max_steer_torque_Nm < kUnlimited; }
  bool steer_rate_limited() const { return max_steer_rate_radps < kUnlimited; }
};

// What the actuators did over one control period.
struct ActuatorPeriod {
  double drive_torque_cmd_Nm = 0.0;  // tau_1 asked for
  double drive_torque_Nm = 0.0;      // tau_1 applied
  double steer_torque_cmd_Nm = 0.0;  // the servo law's tau_s at the period's last evaluation
  double steer_torque_Nm = 0.0;      // tau_s applied there
  bool drive_saturated = false;      // |tau_1 cmd| > limit
  bool steer_saturated = false;      // the rate limit moved the reference, or tau_s was clamped at any evaluation
};

class ActuatorLimiter {
 public:
  explicit ActuatorLimiter(const ActuatorLimits& limits = {}) : limits_(limits) {}

  const ActuatorLimits& limits() const { return limits_; }
  // Forget the past (a plant's reset()): the rate limit starts again from the plant's angle.
  void reset() { *this = ActuatorLimiter(limits_); }

  // Start of a control period: forget the last period's record.
  void begin_period() { period_ = ActuatorPeriod{}; }

  // The drive torque the plant applies for the commanded one.
  double drive_torque_Nm(double commanded_Nm) {
    period_.drive_torque_cmd_Nm = commanded_Nm;
    period_.drive_torque_Nm = std::clamp(commanded_Nm, -limits_.max_drive_torque_Nm, limits_.max_drive_torque_Nm);
    period_.drive_saturated = period_.drive_torque_Nm != commanded_Nm;
    return period_.drive_torque_Nm;
  }

  // The servo reference the plant applies over a period of dt_s for the
  // commanded delta_r. `steer_rad` (the plant's steering angle) is the rate
  // limit's starting reference on the first call.
  double steer_reference_rad(double commanded_rad, double steer_rad, double dt_s) {
    if (!limits_.steer_rate_limited()) return commanded_rad;
    if (!started_) reference_rad_ = steer_rad;
    started_ = true;
    const double step = std::remainder(commanded_rad - reference_rad_, 2.0 * std::numbers::pi);
    const double max_step = limits_.max_steer_rate_radps * dt_s;
    const double limited = std::clamp(step, -max_step, max_step);
    if (limited != step) period_.steer_saturated = true;
    // Unsaturated: the command itself, so the plants' own short-way logic sees what it always saw.
    reference_rad_ = limited != step ? reference_rad_ + limited : commanded_rad;
    return reference_rad_;
  }

  // Both of the above, for a plant that takes the actuation as it comes.
  Actuation begin_period(const Actuation& commanded, double steer_rad, double dt_s) {
    begin_period();
    return {drive_torque_Nm(commanded.drive_torque_Nm), steer_reference_rad(commanded.steer_cmd_rad, steer_rad, dt_s)};
  }

  // The realistic servo's torque through the limit; call it wherever the
  // plant evaluates the servo law within the period.
  double steer_torque_Nm(double servo_law_torque_Nm) {
    const double applied = std::clamp(servo_law_torque_Nm, -limits_.max_steer_torque_Nm, limits_.max_steer_torque_Nm);
    if (applied != servo_law_torque_Nm) period_.steer_saturated = true;
    period_.steer_torque_cmd_Nm = servo_law_torque_Nm;
    period_.steer_torque_Nm = applied;
    return applied;
  }
  // Record a steering torque the plant computed without a servo law (the
  // ideal servo's constraint torque): commanded = applied.
  void record_steer_torque(double tau_s_Nm) { period_.steer_torque_cmd_Nm = period_.steer_torque_Nm = tau_s_Nm; }

  const ActuatorPeriod& period() const { return period_; }

 private:
  ActuatorLimits limits_;
  ActuatorPeriod period_;
  bool started_ = false;
  double reference_rad_ = 0.0;  // the rate-limited servo reference of the last period
};

}  // namespace trike
