#include "controller/thesis_controller.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "model/feasible_accel.hpp"
#include "model/numerical_fault.hpp"

namespace trike {

ThesisController::ThesisController(const TricycleParams& robot, const ControllerParams& params)
    : robot_(robot), params_(params), dynamics_(robot) {}

void ThesisController::reset() { previous_accel_body_mps2_ = Vec2::Zero(); }

namespace {

void require_solved(const ThesisInverseDynamicsOutput& block_b, double steer_rad) {
  // An unsolved Block B leaves tau_1 = 0: driving on with it would hide the fault.
  if (!block_b.solved)
    throw NumericalFault("Block B: the 5x5 system of eq. 3.56 is singular or ill-conditioned at delta = " +
                         std::to_string(steer_rad) + " rad");
}

}  // namespace

// The curvature law's steering command (control_law.hpp): the steady-turning
// steering angle for the lateral command, delta_r = atan(b a_y / max(v_x^2,
// v_min^2)), clamped to +-delta_max. Below v_min with the command pointing
// behind the robot (a_x < 0) the wheel goes to full lock towards a_y; a goal
// straight behind at rest (a_y = 0, a saddle of the formula: |a_y| within
// 1e-9 |a|, the round-off of rotating a into body axes) turns left
// (+delta_max, counter-clockwise), so the outcome does not hang on round-off.
double curvature_steer_command(const TricycleParams& robot, const ControlLawParams& law, const Vec2& accel_body_mps2,
                               double body_speed_x_mps, double rolling_speed_mps) {
  const double v2 = std::max(body_speed_x_mps * body_speed_x_mps, law.speed_floor_mps * law.speed_floor_mps);
  const double limit = law.steer_limit_rad;
  if (rolling_speed_mps < law.speed_floor_mps && accel_body_mps2.x() < 0.0 &&
      accel_body_mps2.norm() > kNegligibleAccel_mps2)
    return accel_body_mps2.y() >= -1e-9 * accel_body_mps2.norm() ? limit : -limit;
  return std::clamp(std::atan(robot.wheelbase_m * accel_body_mps2.y() / v2), -limit, limit);
}

ControlOutput ThesisController::update(const PlanarState& measured, const std::vector<SensedPoint>& obstacle_points) {
  ControlOutput out;
  const Eigen::Matrix2d R = body_to_world(measured.heading_rad);
  const double virtual_mass_kg = robot_.frame_mass_kg;  // TRAJ.C: kp/M, kv/M
  const bool curvature = params_.law.law == ControlLaw::Curvature;
  // What the laws and the split read of the measured state, computed once:
  // the body-frame velocity (measured.body_velocity_mps(), bit for bit) and
  // delta's sine and cosine.
  const Vec2 v_body_measured = R.transpose() * measured.velocity_mps;
  const SinCos steer(measured.steer_rad);

  // Velocity handed to Block A and damped by the impedance (header comment).
  // The curvature law damps the measured velocity: it has no a dt_c carry.
  Vec2 v = measured.velocity_mps;
  if (params_.carry_commanded_acceleration && !curvature) v += R * previous_accel_body_mps2_ * params_.control_period_s;
  out.block_a_velocity_world_mps = v;

  // Resolved acceleration: eq. 4.1 plus the repulsive field (eq. 4.5).
  out.attraction_accel_world_mps2 =
      impedance_acceleration(params_.attraction, virtual_mass_kg, params_.goal_m, measured.position_m, v);
  out.repulsion_accel_world_mps2 =
      total_repulsive_force(params_.repulsion, measured.position_m, v, obstacle_points) / virtual_mass_kg;
  out.accel_cmd_world_mps2 = out.attraction_accel_world_mps2 + out.repulsion_accel_world_mps2;
  out.accel_cmd_body_mps2 = R.transpose() * out.accel_cmd_world_mps2;

  if (const SensedPoint* nearest = nearest_point(obstacle_points)) {
    out.has_obstacle = true;
    out.nearest_obstacle = *nearest;
  }

  // The split of the command at the measured state (model/feasible_accel.hpp).
  out.rolling_speed_mps = rolling_speed_from_velocity(robot_, steer, v_body_measured);
  const FeasibleAccelLine line = feasible_accel_line(robot_, steer, measured.steer_rate_radps, out.rolling_speed_mps);
  const AccelSplit split = split_accel(line, out.accel_cmd_body_mps2);
  out.accel_feasible_body_mps2 = split.feasible_body_mps2;
  out.accel_feasible_world_mps2 = R * split.feasible_body_mps2;

  if (!curvature) {
    // Block A: steering command from the velocity.
    out.block_a = inverse_kinematics(robot_, R.transpose() * v);
    out.actuation.steer_cmd_rad = out.block_a.steer_rad;

    // Block B: drive torque at the measured steering angle; its system,
    // prepared once, also gives the feasible part's.
    out.block_b_accel_body_mps2 = params_.law.block_b_accel == BlockBAccel::Command ? out.accel_cmd_body_mps2
                                                                                     : out.accel_feasible_body_mps2;
    const ThesisBlockBSystem system =
        dynamics_.block_b_system(out.block_a.omega2_radps, out.block_a.yaw_rate_radps, steer);
    out.block_b = dynamics_.block_b(system, out.block_b_accel_body_mps2);
    require_solved(out.block_b, measured.steer_rad);
    out.block_b_feasible = params_.law.block_b_accel == BlockBAccel::Feasible
                               ? out.block_b
                               : dynamics_.block_b(system, out.accel_feasible_body_mps2);
    out.actuation.drive_torque_Nm = out.block_b.drive_torque_Nm;
    previous_accel_body_mps2_ = out.accel_cmd_body_mps2;
    return out;
  }

  // Curvature law (control_law.hpp). Block A of the measured velocity gives
  // Block B its omega_2 and theta-dot; the steering command is the curvature's.
  const Vec2& v_body = v_body_measured;
  out.block_a = inverse_kinematics(robot_, v_body);
  out.actuation.steer_cmd_rad = curvature_steer_command(robot_, params_.law, out.accel_cmd_body_mps2, v_body.x(),
                                                        out.rolling_speed_mps);
  // Drive: match the command along the feasible line (u-dot* of the split),
  // forward only: below v_min a non-negligible command gets at least the creep.
  double rolling_accel = split.rolling_accel_mps2;
  if (out.rolling_speed_mps < params_.law.speed_floor_mps && out.accel_cmd_body_mps2.norm() > kNegligibleAccel_mps2)
    rolling_accel = std::max(rolling_accel, params_.law.creep_accel_mps2);
  out.block_b_accel_body_mps2 = line.offset_mps2 + rolling_accel * line.direction;
  out.block_b = dynamics_.block_b(dynamics_.block_b_system(out.block_a.omega2_radps, out.block_a.yaw_rate_radps, steer),
                                  out.block_b_accel_body_mps2);
  require_solved(out.block_b, measured.steer_rad);
  out.block_b_feasible = out.block_b;
  out.actuation.drive_torque_Nm = out.block_b.drive_torque_Nm;
  previous_accel_body_mps2_ = out.accel_cmd_body_mps2;
  return out;
}

}  // namespace trike
