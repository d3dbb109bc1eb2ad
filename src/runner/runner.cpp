#include "runner/runner.hpp"

#include <cmath>
#include <sstream>

#include "model/angle.hpp"
#include "model/feasible_accel.hpp"
#include "model/numerical_fault.hpp"
#include "runner/exact_sensor.hpp"

namespace trike {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Why a state cannot be recorded, or nullopt when it is finite and sane.
std::optional<std::string> bad_state(const PlanarState& s, const RunOptions& options) {
  bool finite = s.position_m.allFinite() && std::isfinite(s.heading_rad) && s.velocity_mps.allFinite() &&
                std::isfinite(s.yaw_rate_radps) && std::isfinite(s.steer_rad) && std::isfinite(s.steer_rate_radps);
  for (double w : s.wheel_rate_radps) finite = finite && std::isfinite(w);
  if (!finite) return std::string("non-finite plant state");
  if (s.velocity_mps.norm() > options.max_speed_mps)
    return "exploding state: speed " + num(s.velocity_mps.norm()) + " m/s exceeds " + num(options.max_speed_mps) + " m/s";
  if (s.position_m.norm() > options.max_distance_m)
    return "exploding state: position " + num(s.position_m.norm()) + " m from the origin exceeds " +
           num(options.max_distance_m) + " m";
  return std::nullopt;
}

bool forces_finite(const WheelForces& f) {
  for (int i = 0; i < 3; ++i)
    if (!f.reaction_N[i].allFinite() || !f.friction_N[i].allFinite()) return false;
  return true;
}

// What drives the plant in one period: the controller or a schedule.
struct PeriodCommand {
  ControlOutput output;
  bool closed_loop = false;  // output carries the controller's Block B forces and acceleration

  // What the plant gets beside the actuation: the controller's resolved
  // acceleration and Block A outputs, closed loop only.
  std::optional<ResolvedCommand> resolved() const {
    if (!closed_loop) return std::nullopt;
    return output.resolved();
  }
};

template <class CommandSource>
RunResult run_loop(const Scene& scene, Plant& plant, ObstacleSensor& sensor, CommandSource&& command,
                   double end_time_s, const std::string& end_reason, const RunOptions& options) {
  RunResult result;
  RunSummary& summary = result.summary;
  summary.plant = plant.name();

  const double dt = scene.control_period_s;
  // Last period index; the tiny slack keeps 200 / 0.01 at 20000 periods
  // despite round-off in the division.
  const long long last_period = static_cast<long long>(std::floor(end_time_s / dt + 1e-9));
  const BodyFootprint footprint = body_footprint(scene.robot);
  TrappedDetector trapped(options.trapped, dt);
  bool ended = false;
  auto end = [&](Outcome o, std::optional<std::string> reason) {
    summary.outcome = o;
    summary.reason = std::move(reason);
    ended = true;
  };

  long long drive_saturated_periods = 0, steer_saturated_periods = 0;
  // The true nearest points beside a raycast ring's, to measure its
  // discretisation error (RunSummary::sensed_point_error_*). Evaluated on the
  // side: the controller still gets only the ring's points.
  std::optional<ExactSensor> truth;
  std::vector<geometry::PlanarObstacle> shapes;
  if (scene.sensor.kind == SensorKind::Raycast && !scene.obstacles.empty()) {
    truth.emplace(scene.obstacles, scene.sensor.range_m);
    for (const Obstacle& o : scene.obstacles) shapes.push_back(geometry::planar_obstacle(o));
  }
  double sensed_error_sq = 0.0, range_error_sq = 0.0;
  for (long long k = 0; !ended; ++k) {
    const double t = static_cast<double>(k) * dt;
    PlanarState state;
    try {
      state = plant.state();
    } catch (const NumericalFault& e) {
      end(Outcome::Diverged, "at t = " + num(t) + " s: " + e.what());
      break;
    }
    if (auto why = bad_state(state, options)) {
      end(Outcome::Diverged, "at t = " + num(t) + " s: " + *why);
      break;
    }

    std::vector<SensedPoint> points;
    try {
      points = sensor.sense(state);
    } catch (const NumericalFault& e) {
      end(Outcome::Diverged, "at t = " + num(t) + " s: sensor: " + e.what());
      break;
    }
    PeriodCommand cmd;
    try {
      cmd = command(t, state, points);
    } catch (const NumericalFault& e) {
      end(Outcome::Diverged, "at t = " + num(t) + " s: controller: " + e.what());
      break;
    }
    const Actuation& act = cmd.output.actuation;
    if (!std::isfinite(act.drive_torque_Nm) || !std::isfinite(act.steer_cmd_rad)) {
      end(Outcome::Diverged, "at t = " + num(t) + " s: non-finite actuation (drive torque " +
                                 num(act.drive_torque_Nm) + " N m, steering command " + num(act.steer_cmd_rad) +
                                 " rad)");
      break;
    }

    RunRecord row;
    row.t_s = t;
    row.state = state;
    row.command = act;
    row.drive_torque_Nm = act.drive_torque_Nm;
    row.drive_torque_cmd_Nm = act.drive_torque_Nm;
    row.block_b_forces = cmd.output.block_b.forces;
    if (cmd.closed_loop) {
      if (forces_finite(cmd.output.block_b.forces)) row.forces = cmd.output.block_b.forces;
      if (cmd.output.accel_cmd_world_mps2.allFinite()) row.accel_cmd_world_mps2 = cmd.output.accel_cmd_world_mps2;
      if (cmd.output.accel_feasible_world_mps2.allFinite())
        row.accel_feasible_world_mps2 = cmd.output.accel_feasible_world_mps2;
      const Vec2 block_b_world = body_to_world(state.heading_rad) * cmd.output.block_b_accel_body_mps2;
      if (block_b_world.allFinite()) row.accel_block_b_world_mps2 = block_b_world;
      if (cmd.output.block_b_feasible.solved && forces_finite(cmd.output.block_b_feasible.forces))
        row.block_b_feasible_forces = cmd.output.block_b_feasible.forces;
    }
    row.rolling_speed_mps = rolling_speed_from_velocity(scene.robot, state.steer_rad, state.body_velocity_mps());
    const std::optional<ObstacleClearance> nearest_obstacle =
        nearest_obstacle_clearance(footprint, state.position_m, state.heading_rad, scene.obstacles);
    if (nearest_obstacle) row.clearance_m = nearest_obstacle->clearance_m;
    if (const SensedPoint* p = nearest_point(points)) row.sensed = *p;
    if (truth) {
      // Both lists are in obstacle-index order, at most one point per obstacle.
      std::size_t j = 0;
      for (const SensedPoint& exact : truth->sense(state)) {
        while (j < points.size() && points[j].obstacle_index < exact.obstacle_index) ++j;
        if (j == points.size() || points[j].obstacle_index != exact.obstacle_index) {
          ++summary.sensed_point_missed;
          continue;
        }
        // Where the CM is equidistant from two features of one obstacle (the
        // U trap's axis) its nearest point is not unique and the exact
        // sensor picks one. The reference is the nearest point seen from the
        // CM nudged by kTieBreak_m toward the ring's hit: the feature on the
        // hit's side of a tie; elsewhere within kTieBreak_m of the exact
        // sensor's point (the nearest point moves no more than the CM, away
        // from ties).
        constexpr double kTieBreak_m = 1e-6;
        const std::size_t o = static_cast<std::size_t>(exact.obstacle_index);
        const Vec2 toward_hit = points[j].point_m - state.position_m;
        const Vec2 reference_m =
            toward_hit.norm() > 0.0
                ? closest_point_on_shape(scene.obstacles[o], shapes[o],
                                         state.position_m + kTieBreak_m * toward_hit.normalized())
                      .point_m
                : exact.point_m;
        const double error_m = (points[j].point_m - reference_m).norm();
        sensed_error_sq += error_m * error_m;
        ++summary.sensed_point_pairs;
        summary.sensed_point_error_max_m = std::max(summary.sensed_point_error_max_m.value_or(0.0), error_m);
        const double range_error_m = points[j].range_m - exact.range_m;
        range_error_sq += range_error_m * range_error_m;
        summary.sensed_range_error_max_m =
            std::max(summary.sensed_range_error_max_m.value_or(0.0), std::abs(range_error_m));
      }
    }

    // Outcome checks on the state at t, in order of precedence.
    const double distance_to_goal_m = (state.position_m - scene.goal_position_m).norm();
    if (row.clearance_m && *row.clearance_m <= 0.0) {
      end(Outcome::Collided, "the body footprint touched " + obstacle_key(scene.obstacles, nearest_obstacle->index) +
                                 " at t = " + num(t) + " s");
    } else if (distance_to_goal_m <= scene.goal_tolerance_m) {
      summary.reach_time_s = t;
      end(Outcome::Reached, std::nullopt);
    } else if (trapped.push(distance_to_goal_m)) {
      end(Outcome::Trapped, "at t = " + num(t) + " s the distance to the goal (" + num(distance_to_goal_m) +
                                " m) has decreased by no more than " + num(options.trapped.progress_m) +
                                " m over the last " + num(options.trapped.window_s) + " s");
    } else if (k >= last_period) {
      end(Outcome::Timeout, "not at the goal at t = " + num(t) + " s (distance " + num(distance_to_goal_m) +
                                " m); " + end_reason);
    }
    if (ended) {
      result.rows.push_back(std::move(row));
      break;
    }

    StepReport report;
    try {
      report = plant.advance(act, dt, cmd.resolved());
    } catch (const NumericalFault& e) {
      result.rows.push_back(std::move(row));
      end(Outcome::Diverged, "in the period from t = " + num(t) + " s: " + e.what());
      break;
    }
    ++summary.steps;
    if (!std::isfinite(report.applied_drive_torque_Nm) || (report.forces && !forces_finite(*report.forces))) {
      result.rows.push_back(std::move(row));
      end(Outcome::Diverged, "in the period from t = " + num(t) + " s: the plant reported non-finite torque or forces");
      break;
    }
    row.drive_torque_Nm = report.applied_drive_torque_Nm;
    row.drive_torque_cmd_Nm = report.actuators.drive_torque_cmd_Nm;
    row.steer_torque_cmd_Nm = report.actuators.steer_torque_cmd_Nm;
    row.steer_torque_Nm = report.actuators.steer_torque_Nm;
    drive_saturated_periods += report.actuators.drive_saturated ? 1 : 0;
    steer_saturated_periods += report.actuators.steer_saturated ? 1 : 0;
    if (report.forces) row.forces = *report.forces;
    row.contact = report.contact;
    row.energy = report.energy;
    summary.max_abs_drive_torque_Nm = std::max(summary.max_abs_drive_torque_Nm, std::abs(row.drive_torque_Nm));
    result.rows.push_back(std::move(row));
  }

  // Metrics over the recorded rows.
  double infeasible_sq = 0.0;
  int infeasible_rows = 0, last_sign = 0;
  bool moving = false;
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    const RunRecord& r = result.rows[i];
    if (i > 0) {
      summary.path_length_m += (r.state.position_m - result.rows[i - 1].state.position_m).norm();
      summary.heading_turned_rad +=
          std::abs(wrap_to_pi(r.state.heading_rad - result.rows[i - 1].state.heading_rad));
    }
    const double u = r.rolling_speed_mps;
    if (std::abs(u) > kReversalDeadBand_mps) {
      const int sign = u > 0.0 ? 1 : -1;
      if (last_sign != 0 && sign != last_sign) ++summary.forward_speed_reversals;
      last_sign = sign;
    }
    if (std::abs(u) > kMovingSpeed_mps) moving = true;
    if (moving && std::abs(u) < kStopSpeed_mps) {
      ++summary.stops;
      moving = false;
    }
    if (r.accel_cmd_world_mps2 && r.accel_feasible_world_mps2) {
      infeasible_sq += (*r.accel_cmd_world_mps2 - *r.accel_feasible_world_mps2).squaredNorm();
      ++infeasible_rows;
    }
    if (r.clearance_m && (!summary.min_clearance_m || *r.clearance_m < *summary.min_clearance_m))
      summary.min_clearance_m = r.clearance_m;
  }
  if (summary.steps > 0) {
    summary.drive_saturated_fraction = static_cast<double>(drive_saturated_periods) / summary.steps;
    summary.steer_saturated_fraction = static_cast<double>(steer_saturated_periods) / summary.steps;
  }
  if (summary.sensed_point_pairs > 0) {
    summary.sensed_point_error_rms_m = std::sqrt(sensed_error_sq / summary.sensed_point_pairs);
    summary.sensed_range_error_rms_m = std::sqrt(range_error_sq / summary.sensed_point_pairs);
  }
  if (infeasible_rows > 0) summary.infeasible_accel_rms_mps2 = std::sqrt(infeasible_sq / infeasible_rows);
  if (!result.rows.empty()) {
    summary.final_position_error_m = (result.rows.back().state.position_m - scene.goal_position_m).norm();
    summary.simulated_time_s = result.rows.back().t_s;
  }
  return result;
}

}  // namespace

RunResult run_closed_loop(const Scene& scene, Plant& plant, ObstacleSensor& sensor, ThesisController& controller,
                          const RunOptions& options) {
  controller.reset();
  auto command = [&](double, const PlanarState& state, const std::vector<SensedPoint>& points) {
    PeriodCommand c;
    c.output = controller.update(state, points);
    c.closed_loop = true;
    return c;
  };
  return run_loop(scene, plant, sensor, command, scene.duration_s, "the scene's duration_s ends the run", options);
}

RunResult run_open_loop(const Scene& scene, Plant& plant, ObstacleSensor& sensor, const CommandSchedule& schedule,
                        const RunOptions& options) {
  auto command = [&](double t, const PlanarState&, const std::vector<SensedPoint>&) {
    PeriodCommand c;
    c.output.actuation = schedule.at(t);
    c.output.open_loop = true;
    return c;
  };
  const bool schedule_ends_first = schedule.end_time_s() < scene.duration_s;
  return run_loop(scene, plant, sensor, command, schedule_ends_first ? schedule.end_time_s() : scene.duration_s,
                  schedule_ends_first ? "the command schedule ends at its last row" : "the scene's duration_s ends the run",
                  options);
}

}  // namespace trike
