#pragma once
// The runner: drives a plant with the thesis controller (closed loop) or with
// a command schedule (open loop), classifies how the run ends, and measures it.
//
// Closed loop, per control period k (t_k = k dt_c):
//   state  = plant.state()                 (checked finite: else "diverged")
//   points = sensor.sense(state)
//   out    = controller.update(state, points)
//   outcome checks on state (collided, reached, trapped, timeout, in that order)
//   record the row for t_k
//   if an outcome was reached: stop; else report = plant.advance(out, dt_c)
// The first row is the initial state at t = 0; a row's actuation and forces
// are the ones applied over [t_k, t_k + dt_c]. The last row (the one at which
// the run ended) carries what the controller commands there, which is not
// applied: its drive torque is the commanded one and its forces are Block B's.
// A NumericalFault from the plant ends the run as "diverged" with its reason;
// the rows stay those with finite states.

#include <optional>
#include <string>
#include <vector>

#include "controller/thesis_controller.hpp"
#include "model/obstacle_sensor.hpp"
#include "model/plant.hpp"
#include "runner/command_file.hpp"
#include "runner/outcome.hpp"
#include "runner/plant_factory.hpp"
#include "scene/scene.hpp"

namespace trike {

// One row of trajectory.csv.
struct RunRecord {
  double t_s = 0.0;
  PlanarState state;
  Actuation command;                          // steer_cmd_rad from here
  double drive_torque_Nm = 0.0;               // tau_1 applied by the plant (commanded on the last row)
  double drive_torque_cmd_Nm = 0.0;           // tau_1 asked of the plant (model/actuator_limits.hpp)
  std::optional<double> steer_torque_cmd_Nm;  // servo tau_s asked for, end of the period; none on the last row
  std::optional<double> steer_torque_Nm;      // servo tau_s applied, end of the period; none on the last row
  std::optional<WheelForces> forces;          // plant's own F, G if modelled, else Block B's; none open loop
  std::optional<Vec2> accel_cmd_world_mps2;   // controller's resolved acceleration (A_T, A_Q); none open loop
  std::optional<double> clearance_m;          // footprint to nearest obstacle surface; none without obstacles
  std::optional<SensedPoint> sensed;          // nearest sensed obstacle point, if any
  // The plant's typed outputs for the period (StepReport); none on the last
  // row and when the plant does not report them. The recorder chooses the
  // columns (recording/trajectory_csv.hpp).
  std::optional<ContactOutputs> contact;
  std::optional<EnergyAudit> energy;
  WheelForces block_b_forces;  // the controller's Block B F, G at this row (zero open loop)
  // The command's split at the measured state (model/feasible_accel.hpp):
  double rolling_speed_mps = 0.0;               // u of the measured velocity (every row)
  std::optional<Vec2> accel_feasible_world_mps2;  // feasible part of accel_cmd; none open loop
  // Not written to trajectory.csv (compare.json uses them):
  std::optional<Vec2> accel_block_b_world_mps2;   // what Block B was given, world frame
  std::optional<WheelForces> block_b_feasible_forces;  // Block B fed the feasible part
};

struct RunSummary {
  std::string plant;                      // Plant::name()
  Outcome outcome = Outcome::Timeout;
  std::optional<std::string> reason;      // why it ended (null when reached)
  std::optional<double> reach_time_s;     // time of the first |CM - goal| <= tolerance
  std::optional<double> min_clearance_m;  // over all rows; null without obstacles
  double path_length_m = 0.0;             // sum of |CM displacement| between rows
  double final_position_error_m = 0.0;    // |CM - goal| at the last row
  double max_abs_drive_torque_Nm = 0.0;   // over the applied torques
  int steps = 0;                          // plant.advance() calls
  double simulated_time_s = 0.0;          // t of the last row
  // Motion quality (issue: the feasible port of the impedance law):
  std::optional<double> infeasible_accel_rms_mps2;  // rms |accel_cmd - feasible part|; null open loop
  int forward_speed_reversals = 0;  // sign changes of u, ignoring |u| <= kReversalDeadBand_mps
  int stops = 0;                    // |u| fell below kStopSpeed_mps after exceeding kMovingSpeed_mps
  double heading_turned_rad = 0.0;  // sum of |heading change| between rows
  // Fractions of the plant's periods in which an actuator saturated
  // (ActuatorPeriod::drive_saturated, steer_saturated); 0 without steps.
  double drive_saturated_fraction = 0.0;
  double steer_saturated_fraction = 0.0;
  // The discretisation error of range sensing (raycast runs only; null with
  // the exact sensor or when nothing was compared): per control period and
  // per obstacle that both the ring and the exact sensor see within range,
  // |ring's nearest hit on it - its true nearest surface point to the CM|
  // (the exact sensor's answer at the same state). An obstacle seen by one
  // and not the other is not compared; sensed_point_missed counts the
  // (period, obstacle) pairs the exact sensor sees and the ring does not.
  // Where the true nearest point is not unique (a CM equidistant from two
  // features, as on the U trap's axis) the tie is broken toward the ring's
  // hit (runner.cpp). The range error (ring's range - true range, >= 0
  // without noise) needs no reference point.
  std::optional<double> sensed_point_error_rms_m;
  std::optional<double> sensed_point_error_max_m;
  std::optional<double> sensed_range_error_rms_m;
  std::optional<double> sensed_range_error_max_m;  // of |ring's range - true range|
  int sensed_point_pairs = 0;   // (period, obstacle) pairs compared
  int sensed_point_missed = 0;  // seen by the exact sensor, missed by every ray
};

inline constexpr double kReversalDeadBand_mps = 1e-3;
inline constexpr double kStopSpeed_mps = 0.01;
inline constexpr double kMovingSpeed_mps = 0.05;

struct RunResult {
  std::vector<RunRecord> rows;
  RunSummary summary;
};

// Limits of a run besides the scene's duration.
struct RunOptions {
  TrappedCriterion trapped;
  // A state whose speed or distance from the origin exceeds these is
  // "exploding" and ends the run as diverged.
  double max_speed_mps = 1.0e3;
  double max_distance_m = 1.0e6;
};

RunResult run_closed_loop(const Scene& scene, Plant& plant, ObstacleSensor& sensor, ThesisController& controller,
                          const RunOptions& options = {});

// Open loop: each period the plant gets only the schedule's actuation (no
// ResolvedCommand); the rows carry no controller quantities. The run ends at the scene's duration
// or the schedule's last row, whichever is earlier ("timeout"), or earlier on
// collided, reached, trapped or diverged as in the closed loop.
RunResult run_open_loop(const Scene& scene, Plant& plant, ObstacleSensor& sensor, const CommandSchedule& schedule,
                        const RunOptions& options = {});

}  // namespace trike
