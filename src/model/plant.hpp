#pragma once
// The plant interface: anything that turns the tricycle's two actuator inputs
// into motion. Three implementations: the thesis loop
// (src/model/thesis_plant), the exact analytic plant (src/model/exact_plant),
// and Bullet (bullet_world/). Plants know nothing of controllers: a period's
// input is the actuation and the period, plus what a controller that resolves
// an acceleration may hand on (ResolvedCommand); plants that do not need it
// ignore it.

#include <array>
#include <optional>
#include <string>

#include "model/actuator_limits.hpp"
#include "model/kinematics.hpp"
#include "model/planar_state.hpp"

namespace trike {

// What a resolved-acceleration controller (the thesis loop's) computed for
// the period besides the actuation. TRAJ.C hands its plant the resolved
// acceleration and Block A's outputs (invdyn(ax, ay, ohm2, dqk, del)); the
// thesis plant integrates those. Without it, a plant runs open loop.
struct ResolvedCommand {
  Vec2 accel_body_mps2 = Vec2::Zero();  // a_x, a_y, body frame
  WheelKinematics block_a;              // Block A of the controller's velocity
};

// Wheel-ground contact of a plant that simulates it (Bullet). Index 0 is the
// front wheel, 1 and 2 the rear wheels 2 and 3, as in WheelForces.
struct ContactOutputs {
  std::array<double, 3> normal_force_N{0.0, 0.0, 0.0};  // ground normal force on each wheel, period average
  // Contact-point slip velocity at the end of the period, m/s: x along the
  // wheel's rolling direction (longitudinal), y across it (lateral).
  std::array<Vec2, 3> slip_mps{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};
  std::array<double, 3> wheel_angle_rad{0.0, 0.0, 0.0};  // wheel spin angles (the renderer draws them)
  Vec2 accel_realized_world_mps2 = Vec2::Zero();         // CM acceleration realised over the period, world
  double cm_height_m = 0.0;                              // 3-D pose of the frame at the end of the period
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
};

// The energy audit of a plant that integrates its own energy balance (exact).
struct EnergyAudit {
  double kinetic_energy_J = 0.0;  // at the end of the period
  double steer_torque_Nm = 0.0;   // tau_s at the end of the period
  double drive_work_J = 0.0;      // integral of tau_1 omega_1 since the start
  double steer_work_J = 0.0;      // integral of tau_s delta-dot since the start
};

// What happened during one control period. Which optional parts a plant
// fills is fixed per plant; the recorder decides how they are written.
struct StepReport {
  double applied_drive_torque_Nm = 0.0;   // tau_1 the plant actually applied
  std::optional<WheelForces> forces;      // the plant's own F/G, when it models them
  std::optional<ContactOutputs> contact;  // contact forces and slip, when it simulates contact
  std::optional<EnergyAudit> energy;      // energy balance, when it integrates one
  ActuatorPeriod actuators;               // commanded and applied tau_1, tau_s; saturation (model/actuator_limits.hpp)
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual std::string name() const = 0;  // "thesis", "exact", "bullet"
  // State at the start of the next control period.
  virtual PlanarState state() const = 0;
  // Advance one control period of dt_s under the actuation (zero-order hold
  // of tau_1; delta_r is the steering servo's set point). `resolved` is the
  // controller's resolved acceleration and Block A outputs when it has them.
  // Throws NumericalFault when the state stops being finite.
  StepReport advance(const Actuation& actuation, double dt_s,
                     const std::optional<ResolvedCommand>& resolved = std::nullopt) {
    return do_advance(actuation, dt_s, resolved);
  }
  // Back to the state the plant was built with: the same inputs then give the
  // same results bit for bit.
  virtual void reset() = 0;

 private:
  virtual StepReport do_advance(const Actuation& actuation, double dt_s,
                                const std::optional<ResolvedCommand>& resolved) = 0;
};

}  // namespace trike
