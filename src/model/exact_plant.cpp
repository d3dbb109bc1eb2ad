#include "model/exact_plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/numerical_fault.hpp"

namespace trike {

namespace {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

// One classical RK4 step of y' = f(t, y).
template <int N, class F>
Vec<N> rk4_step(const F& f, double t, const Vec<N>& y, double h) {
  const Vec<N> k1 = f(t, y);
  const Vec<N> k2 = f(t + 0.5 * h, y + 0.5 * h * k1);
  const Vec<N> k3 = f(t + 0.5 * h, y + 0.5 * h * k2);
  const Vec<N> k4 = f(t + h, y + h * k3);
  return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// CM world velocity from the rolling constraints (pose equations).
Vec2 cm_world_velocity(const ReferenceTwist& twist, double heading_rad) {
  return body_to_world(heading_rad) * twist.cm_velocity_body_mps;
}

}  // namespace

ExactPlant::ExactPlant(const TricycleParams& robot, const SteeringServoParams& servo, const ExactPlantOptions& options,
                       const Vec2& start_position_m, double start_heading_rad,
                       const ReferenceDynamicsOptions& dynamics)
    : robot_(robot),
      servo_(servo),
      options_(options),
      dynamics_(dynamics),
      start_position_m_(start_position_m),
      start_heading_rad_(start_heading_rad),
      position_m_(start_position_m),
      heading_rad_(start_heading_rad) {
  if (!(options_.substep_s > 0.0) || !std::isfinite(options_.substep_s))
    throw NumericalFault("exact plant: substep_s must be finite and > 0");
}

void ExactPlant::reset() {
  position_m_ = start_position_m_;
  heading_rad_ = start_heading_rad_;
  dyn_ = ReferenceState{};
  time_s_ = 0.0;
  drive_work_J_ = 0.0;
  steer_work_J_ = 0.0;
  limiter_.reset();
}

void ExactPlant::set_dynamic_state(const ReferenceState& s) { dyn_ = s; }

double ExactPlant::kinetic_energy_J() const { return reference_kinetic_energy_J(robot_, dynamics_, dyn_); }

PlanarState ExactPlant::state() const {
  const ReferenceTwist twist = reference_twist(robot_, dyn_);
  PlanarState s;
  s.position_m = position_m_;
  s.heading_rad = heading_rad_;
  s.velocity_mps = body_to_world(heading_rad_) * twist.cm_velocity_body_mps;
  s.yaw_rate_radps = twist.yaw_rate_radps;
  s.steer_rad = dyn_.steer_rad;
  s.steer_rate_radps = dyn_.steer_rate_radps;
  s.wheel_rate_radps = twist.wheel_rate_radps;
  return s;
}

void ExactPlant::check_finite(const char* where) const {
  if (position_m_.allFinite() && std::isfinite(heading_rad_) && std::isfinite(dyn_.steer_rad) &&
      std::isfinite(dyn_.rolling_speed_mps) && std::isfinite(dyn_.steer_rate_radps))
    return;
  std::ostringstream msg;
  msg << "exact plant: non-finite state " << where << " at t = " << time_s_ << " s (delta = " << dyn_.steer_rad
      << " rad, u = " << dyn_.rolling_speed_mps << " m/s, delta-dot = " << dyn_.steer_rate_radps << " rad/s)";
  throw NumericalFault(msg.str());
}

void ExactPlant::advance_realistic(double tau1, double steer_cmd, double dt, int substeps) {
  // y = (x, y, theta, delta, u, delta-dot, drive work, steer work).
  const double J = robot_.J_w1(), r1 = robot_.front_wheel_radius_m;
  auto f = [&](double, const Vec<8>& y) {
    const ReferenceState s{y(3), y(4), y(5)};
    const double tau_s = limiter_.steer_torque_Nm(servo_.torque_Nm(steer_cmd, s.steer_rad, s.steer_rate_radps, J));
    // cos and sin of delta once for both (the values each would compute);
    // theta-dot = sin(delta) / b u is the twist's yaw rate (the same expression).
    const double co = std::cos(s.steer_rad), si = std::sin(s.steer_rad);
    const ReferenceGeneralizedAccel r = reference_generalized_accel(robot_, dynamics_, s, tau1, tau_s, co, si);
    const ReferenceTwist twist = reference_twist(robot_, s, co, si);
    const Vec2 v = cm_world_velocity(twist, y(2));
    Vec<8> dy;
    dy << v.x(), v.y(), twist.yaw_rate_radps, s.steer_rate_radps,
        r.rolling_accel_mps2, r.steer_accel_radps2, tau1 * s.rolling_speed_mps / r1, tau_s * s.steer_rate_radps;
    return dy;
  };
  Vec<8> y;
  y << position_m_.x(), position_m_.y(), heading_rad_, dyn_.steer_rad, dyn_.rolling_speed_mps, dyn_.steer_rate_radps,
      drive_work_J_, steer_work_J_;
  const double h = dt / substeps;
  for (int k = 0; k < substeps; ++k) {
    y = rk4_step<8>(f, time_s_ + k * h, y, h);
    if (!y.allFinite()) break;
  }
  position_m_ = Vec2(y(0), y(1));
  heading_rad_ = y(2);
  dyn_ = ReferenceState{y(3), y(4), y(5)};
  drive_work_J_ = y(6);
  steer_work_J_ = y(7);
}

void ExactPlant::advance_ideal(double tau1, double steer_cmd, double dt, int substeps) {
  const double r1 = robot_.front_wheel_radius_m, b = robot_.wheelbase_m;
  const double delta0 = dyn_.steer_rad;
  const double ramp_rate = IdealSteerRamp{delta0, steer_cmd}.rate_radps(dt);

  // Rate jump at the period boundary: p_u continuous, the impulse's work is
  // the kinetic-energy change (header comment).
  {
    const double energy_before = kinetic_energy_J();
    if (dynamics_.steer_inertia_coupled) {
      const double J = robot_.J_w1(), sigma = std::sin(delta0) / b;
      const double M0 = reference_rolling_mass_kg(robot_, dynamics_, delta0);
      const double p_u = M0 * dyn_.rolling_speed_mps + J * sigma * (sigma * dyn_.rolling_speed_mps + dyn_.steer_rate_radps);
      dyn_.rolling_speed_mps = (p_u - J * sigma * ramp_rate) / (M0 + J * sigma * sigma);
    }
    dyn_.steer_rate_radps = ramp_rate;
    steer_work_J_ += kinetic_energy_J() - energy_before;
  }

  // y = (x, y, theta, u, drive work, steer work); delta(t) = delta0 + rate t.
  auto f = [&](double t_local, const Vec<6>& y) {
    const ReferenceState s{delta0 + ramp_rate * t_local, y(3), ramp_rate};
    const ReferenceGeneralizedAccel r =
        reference_generalized_accel_prescribed_steer(robot_, dynamics_, s, tau1, 0.0);
    const ReferenceTwist twist = reference_twist(robot_, s);  // yaw rate sin(delta) / b u, as above
    const Vec2 v = cm_world_velocity(twist, y(2));
    Vec<6> dy;
    dy << v.x(), v.y(), twist.yaw_rate_radps, r.rolling_accel_mps2,
        tau1 * s.rolling_speed_mps / r1, r.steer_torque_Nm * ramp_rate;
    return dy;
  };
  Vec<6> y;
  y << position_m_.x(), position_m_.y(), heading_rad_, dyn_.rolling_speed_mps, drive_work_J_, steer_work_J_;
  const double h = dt / substeps;
  for (int k = 0; k < substeps; ++k) {
    y = rk4_step<6>(f, k * h, y, h);
    if (!y.allFinite()) break;
  }
  position_m_ = Vec2(y(0), y(1));
  heading_rad_ = y(2);
  dyn_.steer_rad = steer_cmd;  // delta0 + rate dt, exactly
  dyn_.rolling_speed_mps = y(3);
  drive_work_J_ = y(4);
  steer_work_J_ = y(5);
}

StepReport ExactPlant::do_advance(const Actuation& commanded, double dt_s, const std::optional<ResolvedCommand>&) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw NumericalFault("exact plant: control period must be finite and > 0");
  if (!std::isfinite(commanded.drive_torque_Nm) || !std::isfinite(commanded.steer_cmd_rad))
    throw NumericalFault("exact plant: non-finite actuation (drive torque " + std::to_string(commanded.drive_torque_Nm) +
                         " N m, steering command " + std::to_string(commanded.steer_cmd_rad) + " rad)");
  const Actuation actuation = limiter_.begin_period(commanded, dyn_.steer_rad, dt_s);
  const double tau1 = actuation.drive_torque_Nm, raw_steer_cmd = actuation.steer_cmd_rad;
  // The steering joint turns the short way to the commanded direction (a
  // servo taking the raw difference would swing the wheel round, ERRATA L10):
  // the realistic servo's set point is the ideal ramp's end.
  const double steer_cmd = IdealSteerRamp::toward(dyn_.steer_rad, raw_steer_cmd).to_rad;
  // The small slack keeps dt_c = 10 substeps from becoming 11 by round-off.
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt_s / options_.substep_s - 1e-9)));

  double tau_s_end;
  ReferenceDynamicsResult end;
  if (servo_.mode == SteeringMode::Realistic) {
    advance_realistic(tau1, steer_cmd, dt_s, substeps);
    time_s_ += dt_s;
    check_finite("after the period");
    tau_s_end = limiter_.steer_torque_Nm(servo_.torque_Nm(steer_cmd, dyn_.steer_rad, dyn_.steer_rate_radps, robot_.J_w1()));
    end = reference_forward_dynamics(robot_, dynamics_, dyn_, tau1, tau_s_end);
  } else {
    advance_ideal(tau1, steer_cmd, dt_s, substeps);
    time_s_ += dt_s;
    check_finite("after the period");
    end = reference_forward_dynamics_prescribed_steer(robot_, dynamics_, dyn_, tau1, 0.0);
    tau_s_end = end.steer_torque_Nm;
    limiter_.record_steer_torque(tau_s_end);
  }

  StepReport report;
  report.applied_drive_torque_Nm = tau1;
  report.forces = end.forces;
  report.energy = EnergyAudit{kinetic_energy_J(), tau_s_end, drive_work_J_, steer_work_J_};
  report.actuators = limiter_.period();
  return report;
}

}  // namespace trike
