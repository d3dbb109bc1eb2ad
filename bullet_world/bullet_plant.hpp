#pragma once
// The Bullet plant: the scene's tricycle as a btMultiBody on the ground among
// the scene's obstacles (bullet_world.hpp, tricycle_multibody.hpp), driven by
// the actuation.
//
// Each control period of dt runs dt / physics_step_s physics steps; before
// each step the drive torque tau_1 is added to the front wheel joint (Bullet
// clears joint torques after every step) and the steering servo acts:
//   ideal:     an implicit btMultiBodyJointMotor with position gain 1 and
//              velocity gain 1, i.e. the fork's target rate is
//              (target - delta)/h, so delta reaches the target within one
//              physics step h. The target ramps linearly from the previous
//              command to delta_r over the control period, as the exact
//              plant's ideal servo does (src/model/exact_plant.hpp), so delta
//              reaches delta_r at the end of the period without an impulsive
//              steering rate;
//   realistic: the steering torque k_s (delta_r - delta) - b_s delta-dot of
//              SteeringServoParams::torque_Nm on the fork joint. Bullet's
//              explicit joint torque is stable only while the servo's fast
//              pole p = (b_s + sqrt(b_s^2 - 4 J k_s)) / (2 J) (|p| = sqrt(k_s/J)
//              when underdamped) keeps p h below about 2 (DESIGN.md, Bullet
//              notes); the constructor demands p h <= 1 and throws InputError
//              otherwise.
//
// Actuator limits (model/actuator_limits.hpp): tau_1 is clamped and the
// steering command rate-limited once per control period; the realistic
// servo's torque is clamped at every physics step. The actuators' record
// carries tau_s of the last physics step: the servo's, or the ideal motor's
// (its constraint impulse over the step).
//
// state(): the frame CM (the analytic plants' origin) position and velocity
// in the plane, heading (continuous, unwrapped), yaw rate, steering angle
// and rate, wheel joint rates.
//
// StepReport:
//   forces.friction_N (G): the ground's friction force on each wheel from the
//     contact manifolds, averaged over the period's physics steps; front
//     wheel in its wheel frame (rotated by delta), rear wheels in the body
//     frame, as WheelForces. Horizontal part only (the normal force is in
//     `contact`).
//   forces.reaction_N (F): the force each wheel exerts on the frame, from
//     the wheel's planar Newton equation m_wi a_i = G_i - F_i with a_i the
//     wheel centre's period-averaged acceleration (eqs. 3.49, 3.52 of the
//     thesis's free-body split), same frames as G.
//   contact (ContactOutputs, model/plant.hpp):
//     accel_realized_world_mps2   realized CM acceleration over the period, world
//     normal_force_N              ground normal force on each wheel, period average
//     slip_mps                    contact-point slip (longitudinal, lateral) at the end of the period
//     wheel_angle_rad             wheel spin angles (renderer)
//     cm_height_m, roll_rad, pitch_rad   3-D pose of the frame

#include <nlohmann/json.hpp>

#include <memory>

#include <string>
#include <vector>

#include "bullet_world/bullet_settings.hpp"
#include "bullet_world/bullet_world.hpp"
#include "bullet_world/tricycle_multibody.hpp"
#include "model/actuator_limits.hpp"
#include "model/obstacle.hpp"
#include "model/plant.hpp"
#include "model/steering_servo.hpp"

namespace trike {

// Limits beyond which the state counts as exploding (NumericalFault).
constexpr double kMaxPlausibleSpeed_mps = 100.0;
constexpr double kMaxPlausibleCmHeightChange_m = 1.0;

// Everything the Bullet plant is built from.
struct BulletPlantSetup {
  TricycleParams robot;
  SteeringServoParams servo;
  BulletSettings settings;
  std::vector<Obstacle> obstacles;
  Vec2 start_position_m = Vec2::Zero();
  double start_heading_rad = 0.0;
  double control_period_s = 0.01;  // physics_step_s must divide it
  std::string context = "scene";   // names the source in InputError messages (the scene file)
};

class BulletPlant : public Plant {
 public:
  // Throws InputError (prefixed with setup.context) for invalid robot
  // parameters, a physics step that does not divide the control period, or a
  // realistic servo too stiff for the step.
  explicit BulletPlant(const BulletPlantSetup& setup);
  ~BulletPlant() override;

  std::string name() const override { return "bullet"; }
  PlanarState state() const override;
  // A fresh world with the tricycle at rest at the start pose.
  void reset() override;
  void set_actuator_limits(const ActuatorLimits& limits) { limiter_ = ActuatorLimiter(limits); }

  // Every setting the plant runs with, for summary.json "settings".
  nlohmann::json settings_json() const;

  // The engine, for sensors, tests and benchmarks.
  BulletWorld& world() { return *world_; }
  TricycleMultiBody& tricycle() { return *tricycle_; }
  const TricycleMultiBody& tricycle() const { return *tricycle_; }
  double time_s() const { return time_s_; }
  // The ideal servo's joint motor (nullptr with the realistic servo).
  btMultiBodyJointMotor* steering_motor() { return steering_motor_.get(); }

  // One physics step under the given actuation, the ideal servo holding
  // the fork at steer_target_rad (what advance() repeats).
  void physics_step(const Actuation& actuation, double steer_target_rad);
  void physics_step(const Actuation& actuation) { physics_step(actuation, actuation.steer_cmd_rad); }

 private:
  StepReport do_advance(const Actuation& actuation, double dt_s,
                        const std::optional<ResolvedCommand>& resolved) override;
  void build_world();
  void release_world();
  void check_finite() const;

  BulletPlantSetup setup_;
  TricycleParams params_;
  SteeringServoParams servo_;
  BulletSettings settings_;
  ActuatorLimiter limiter_;
  std::unique_ptr<BulletWorld> world_;
  std::unique_ptr<TricycleMultiBody> tricycle_;
  std::unique_ptr<btMultiBodyJointMotor> steering_motor_;  // ideal servo only
  double start_cm_height_m_ = 0.0;
  double time_s_ = 0.0;
  double heading_unwrapped_rad_ = 0.0;
  double previous_steer_cmd_rad_ = 0.0;  // start of the ideal servo's ramp
};

// Fast pole of the realistic steering servo, 1/s (see BulletPlant).
double steering_servo_fast_pole_per_s(const SteeringServoParams& servo, double steer_inertia_kgm2);

// settings_json() without building a world: for reporting a scene's settings.
nlohmann::json bullet_settings_json(const TricycleParams& robot, const SteeringServoParams& servo,
                                    const BulletSettings& settings);

}  // namespace trike
