#include "bullet_world/bullet_plant.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "model/angle.hpp"
#include "model/numerical_fault.hpp"
#include "model/input_error.hpp"

namespace trike {
namespace {

const char* wheel_shape_name(WheelShape s) { return s == WheelShape::Sphere ? "sphere" : "cylinder"; }

// Servo torque limit of the ideal motor per physics step: far above anything
// the light front wheel needs, so the motor is a position constraint.
constexpr double kIdealServoMaxTorque_Nm = 1e6;

}  // namespace

double steering_servo_fast_pole_per_s(const SteeringServoParams& servo, double steer_inertia_kgm2) {
  const double J = steer_inertia_kgm2, k = servo.stiffness_Nm_per_rad;
  const double b = servo.damping_Nms_per_rad(J);
  const double disc = b * b - 4.0 * J * k;
  if (disc <= 0.0) return std::sqrt(k / J);  // underdamped: |p| = sqrt(k/J)
  return (b + std::sqrt(disc)) / (2.0 * J);
}

nlohmann::json bullet_settings_json(const TricycleParams& p, const SteeringServoParams& servo,
                                    const BulletSettings& s) {
  nlohmann::json j;
  j["engine"] = "Bullet btMultiBody, double precision";
  j["bullet_version"] = btGetVersion();
  j["physics_step_s"] = s.physics_step_s;
  j["solver"] = bullet_solver_name(s.solver);
  j["solver_iterations"] = s.solver_iterations;
  j["residual_threshold_m2ps2"] = s.residual_threshold_m2ps2;
  j["friction"] = s.friction;
  j["wheel_shape"] = wheel_shape_name(s.wheel_shape);
  j["cm_height_m"] = s.cm_height_m;
  j["obstacle_height_m"] = s.obstacle_height_m;
  j["gravity_mps2"] = kGravity_mps2;
  j["frame_box_m"] = {p.wheelbase_m, p.track_width_m, kFrameBoxHeight_m};
  const double m = p.frame_mass_kg, b = p.wheelbase_m, l = p.track_width_m, h = kFrameBoxHeight_m;
  j["frame_inertia_kgm2"] = {m * (l * l + h * h) / 12.0, m * (b * b + h * h) / 12.0, p.I_cm()};
  j["fork_mass_kg"] = kForkMass_kg;
  j["fork_inertia_kgm2"] = kForkInertia_kgm2;
  j["wheel_width_m"] = kWheelWidth_m;
  j["max_joint_speed_radps"] = kMaxJointSpeed_radps;
  j["linear_damping"] = 0.0;
  j["angular_damping"] = 0.0;
  j["steering_mode"] = servo.mode == SteeringMode::Ideal ? "ideal" : "realistic";
  if (servo.mode == SteeringMode::Ideal) {
    j["steering_motor"] = {{"kp", 1.0}, {"kd", 1.0}, {"erp", 1.0}, {"max_torque_Nm", kIdealServoMaxTorque_Nm}};
  } else {
    const double pole = steering_servo_fast_pole_per_s(servo, p.J_w1());
    j["steering_servo"] = {{"k_s_Nm_per_rad", servo.stiffness_Nm_per_rad},
                           {"b_s_Nms_per_rad", servo.damping_Nms_per_rad(p.J_w1())},
                           {"fast_pole_per_s", pole},
                           {"fast_pole_times_step", pole * s.physics_step_s}};
  }
  return j;
}

BulletPlant::BulletPlant(const BulletPlantSetup& setup)
    : setup_(setup), params_(setup.robot), servo_(setup.servo), settings_(setup.settings) {
  const std::string& context = setup.context;
  const auto problems = params_.validate();
  if (!problems.empty()) throw InputError(context + ": robot: " + problems.front());
  if (!(settings_.cm_height_m > 0.0))
    throw InputError(context + ": bullet.cm_height_m: must be positive");
  const double periods = setup.control_period_s / settings_.physics_step_s;
  if (!(settings_.physics_step_s > 0.0) || std::abs(periods - std::round(periods)) > 1e-9 * periods ||
      std::round(periods) < 1.0)
    throw InputError(context + ": bullet.physics_step_s: " + std::to_string(settings_.physics_step_s) +
                     " s must divide control_period_s = " + std::to_string(setup.control_period_s) + " s");
  if (servo_.mode == SteeringMode::Realistic) {
    const double pole_h = steering_servo_fast_pole_per_s(servo_, params_.J_w1()) * settings_.physics_step_s;
    if (!(pole_h <= 1.0))
      throw InputError(context + ": bullet.physics_step_s: the steering servo's fast pole times the " +
                       "physics step is " + std::to_string(pole_h) +
                       " (explicit joint torques need <= 1); lower the step or k_s, or use the ideal servo");
  }

  build_world();
}

void BulletPlant::build_world() {
  world_ = std::make_unique<BulletWorld>(setup_.obstacles, settings_);
  tricycle_ = std::make_unique<TricycleMultiBody>(*world_, params_, setup_.start_position_m, setup_.start_heading_rad);
  heading_unwrapped_rad_ = setup_.start_heading_rad;
  start_cm_height_m_ = settings_.cm_height_m;
  time_s_ = 0.0;
  previous_steer_cmd_rad_ = 0.0;

  if (servo_.mode == SteeringMode::Ideal) {
    steering_motor_ = std::make_unique<btMultiBodyJointMotor>(&tricycle_->body(), tricycle_link::fork, 0.0,
                                                              kIdealServoMaxTorque_Nm * settings_.physics_step_s);
    steering_motor_->setErp(1.0);
    steering_motor_->setPositionTarget(0.0, 1.0);
    steering_motor_->setVelocityTarget(0.0, 1.0);
    world_->dynamics().addMultiBodyConstraint(steering_motor_.get());
  }
}

void BulletPlant::release_world() {
  if (steering_motor_) world_->dynamics().removeMultiBodyConstraint(steering_motor_.get());
  steering_motor_.reset();
  tricycle_.reset();
  world_.reset();
}

BulletPlant::~BulletPlant() { release_world(); }

void BulletPlant::reset() {
  release_world();
  build_world();
  limiter_.reset();
}

nlohmann::json BulletPlant::settings_json() const {
  nlohmann::json j = bullet_settings_json(params_, servo_, settings_);
  j["total_mass_kg"] = tricycle_->total_mass_kg();
  return j;
}

PlanarState BulletPlant::state() const {
  PlanarState s;
  const Eigen::Vector3d p = tricycle_->cm_position_m(), v = tricycle_->cm_velocity_mps();
  s.position_m = p.head<2>();
  s.velocity_mps = v.head<2>();
  s.heading_rad = heading_unwrapped_rad_;
  // Yaw rate about the world vertical (the planar model's theta-dot).
  s.yaw_rate_radps = tricycle_->angular_velocity_radps().z();
  // The fork joint turns freely (no limit) and may wind past +-pi; delta is
  // reported in (-pi, pi] like the commands.
  s.steer_rad = wrap_to_pi(tricycle_->joint_angle_rad(tricycle_link::fork));
  s.steer_rate_radps = tricycle_->joint_rate_radps(tricycle_link::fork);
  for (int w = 0; w < 3; ++w)
    s.wheel_rate_radps[static_cast<size_t>(w)] = tricycle_->joint_rate_radps(tricycle_link::front_wheel + w);
  return s;
}

void BulletPlant::physics_step(const Actuation& actuation, double steer_target_rad) {
  btMultiBody& mb = tricycle_->body();
  mb.addJointTorque(tricycle_link::front_wheel, actuation.drive_torque_Nm);
  if (steering_motor_) {
    steering_motor_->setPositionTarget(steer_target_rad, 1.0);
  } else {
    // The error is taken the short way round: delta_r and delta + 2 pi are
    // the same wheel direction (Block A's atan2 jumps at +-pi).
    const double delta = mb.getJointPos(tricycle_link::fork);
    const double tau_s = limiter_.steer_torque_Nm(servo_.torque_Nm(delta + wrap_to_pi(actuation.steer_cmd_rad - delta),
                                                                   delta, mb.getJointVel(tricycle_link::fork),
                                                                   params_.J_w1()));
    mb.addJointTorque(tricycle_link::fork, tau_s);
  }
  world_->step();
  time_s_ += settings_.physics_step_s;
  if (steering_motor_) limiter_.record_steer_torque(steering_motor_->getAppliedImpulse(0) / settings_.physics_step_s);

  const Eigen::Matrix3d R = tricycle_->frame_rotation();
  const double raw_heading = std::atan2(R(1, 0), R(0, 0));
  heading_unwrapped_rad_ += wrap_to_pi(raw_heading - heading_unwrapped_rad_);
  check_finite();
}

void BulletPlant::check_finite() const {
  const Eigen::Vector3d p = tricycle_->cm_position_m(), v = tricycle_->cm_velocity_mps();
  const Eigen::Vector3d w = tricycle_->angular_velocity_radps();
  const std::string at = " at t = " + std::to_string(time_s_) + " s";
  if (!p.allFinite() || !v.allFinite() || !w.allFinite())
    throw NumericalFault("bullet: non-finite frame state" + at);
  for (int link = 0; link < 4; ++link)
    if (!std::isfinite(tricycle_->joint_angle_rad(link)) || !std::isfinite(tricycle_->joint_rate_radps(link)))
      throw NumericalFault("bullet: non-finite joint " + std::to_string(link) + " state" + at);
  if (v.norm() > kMaxPlausibleSpeed_mps)
    throw NumericalFault("bullet: frame speed " + std::to_string(v.norm()) + " m/s exceeds " +
                         std::to_string(kMaxPlausibleSpeed_mps) + " m/s" + at);
  if (std::abs(p.z() - start_cm_height_m_) > kMaxPlausibleCmHeightChange_m)
    throw NumericalFault("bullet: frame CM left the ground plane (height " + std::to_string(p.z()) + " m)" + at);
}

StepReport BulletPlant::do_advance(const Actuation& actuation, double dt_s, const std::optional<ResolvedCommand>&) {
  const double h = settings_.physics_step_s;
  const int steps = std::max(1, static_cast<int>(std::lround(dt_s / h)));
  const double period_s = steps * h;

  const Vec2 v_start = tricycle_->cm_velocity_mps().head<2>();
  std::array<Vec2, 3> wheel_v_start;
  for (int w = 0; w < 3; ++w) wheel_v_start[static_cast<size_t>(w)] = tricycle_->wheel_centre_velocity_mps(w).head<2>();

  std::array<Eigen::Vector3d, 3> force_sum_N{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                             Eigen::Vector3d::Zero()};
  const Actuation applied =
      limiter_.begin_period(actuation, tricycle_->joint_angle_rad(tricycle_link::fork), dt_s);
  const IdealSteerRamp ramp = IdealSteerRamp::toward(previous_steer_cmd_rad_, applied.steer_cmd_rad);
  for (int k = 0; k < steps; ++k) {
    physics_step(applied, ramp.at_step(k + 1, steps));
    const auto contacts = tricycle_->ground_contacts();
    for (size_t w = 0; w < 3; ++w) force_sum_N[w] += contacts[w].force_N;
  }

  previous_steer_cmd_rad_ = ramp.to_rad;

  StepReport report;
  report.applied_drive_torque_Nm = applied.drive_torque_Nm;
  report.actuators = limiter_.period();
  const PlanarState s = state();
  const Eigen::Matrix2d to_body = body_to_world(s.heading_rad).transpose();
  const Eigen::Matrix2d to_front_wheel = body_to_world(s.heading_rad + s.steer_rad).transpose();
  const std::array<double, 3> wheel_mass_kg{params_.front_wheel_mass_kg, params_.rear_wheel_mass_kg,
                                            params_.rear_wheel_mass_kg};
  WheelForces forces;
  ContactOutputs contact;
  for (int w = 0; w < 3; ++w) {
    const size_t i = static_cast<size_t>(w);
    const Eigen::Matrix2d& to_frame = w == 0 ? to_front_wheel : to_body;
    const Eigen::Vector3d force_avg_N = force_sum_N[i] / steps;
    const Vec2 wheel_accel_mps2 = (tricycle_->wheel_centre_velocity_mps(w).head<2>() - wheel_v_start[i]) / period_s;
    const Vec2 G = to_frame * force_avg_N.head<2>();
    forces.friction_N[i] = G;
    forces.reaction_N[i] = G - wheel_mass_kg[i] * (to_frame * wheel_accel_mps2);

    contact.normal_force_N[i] = force_avg_N.z();
    contact.slip_mps[i] = tricycle_->contact_slip_mps(w);
    contact.wheel_angle_rad[i] = tricycle_->joint_angle_rad(tricycle_link::front_wheel + w);
  }
  report.forces = forces;

  contact.accel_realized_world_mps2 = (s.velocity_mps - v_start) / period_s;
  const Eigen::Matrix3d R = tricycle_->frame_rotation();
  contact.cm_height_m = tricycle_->cm_position_m().z();
  contact.roll_rad = std::atan2(R(2, 1), R(2, 2));
  contact.pitch_rad = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  report.contact = contact;
  return report;
}

}  // namespace trike
