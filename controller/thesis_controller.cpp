#include "controller/thesis_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "controller/force_rescaling.hpp"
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
  if (const SensedPoint* nearest = nearest_point(obstacle_points)) {
    out.has_obstacle = true;
    out.nearest_obstacle = *nearest;
  }

  out.rolling_speed_mps = rolling_speed_from_velocity(robot_, steer, v_body_measured);
  const FeasibleAccelLine line = feasible_accel_line(robot_, steer, measured.steer_rate_radps, out.rolling_speed_mps);
  // Block A: the thesis law's of v_A, the curvature law's of the measured
  // velocity; neither depends on this period's command, so Block B's system
  // is prepared once for every command below.
  const Vec2& v_body = v_body_measured;
  out.block_a = inverse_kinematics(robot_, curvature ? v_body : Vec2(R.transpose() * v));
  const ThesisBlockBSystem system =
      dynamics_.block_b_system(out.block_a.omega2_radps, out.block_a.yaw_rate_radps, steer);
  // What each law hands Block B for a body-frame command (affine in it, but
  // for the curvature law's creep floor).
  auto block_b_accel_of = [&](const Vec2& accel_cmd_body) -> Vec2 {
    const AccelSplit sp = split_accel(line, accel_cmd_body);
    if (!curvature) return params_.law.block_b_accel == BlockBAccel::Command ? accel_cmd_body : sp.feasible_body_mps2;
    // Drive: match the command along the feasible line (u-dot* of the split),
    // forward only: below v_min a non-negligible command gets at least the creep.
    double rolling_accel = sp.rolling_accel_mps2;
    if (out.rolling_speed_mps < params_.law.speed_floor_mps && accel_cmd_body.norm() > kNegligibleAccel_mps2)
      rolling_accel = std::max(rolling_accel, params_.law.creep_accel_mps2);
    return line.offset_mps2 + rolling_accel * line.direction;
  };

  // Cartesian force rescaling (controller.saturation; force_rescaling.hpp):
  // shrink the command so that Block B's tau_1 fits the drive's limit,
  // keeping its direction (rescale_repulsion_first: the attraction first).
  if (params_.law.saturation != ForceSaturation::Clip &&
      params_.law.max_drive_torque_Nm < std::numeric_limits<double>::infinity()) {
    auto tau = [&](const Vec2& accel_cmd_body) {
      const ThesisInverseDynamicsOutput b = dynamics_.block_b(system, block_b_accel_of(accel_cmd_body));
      require_solved(b, measured.steer_rad);
      return b.drive_torque_Nm;
    };
    const CommandScale k = scale_command_for_drive_limit(
        tau, R.transpose() * out.attraction_accel_world_mps2, R.transpose() * out.repulsion_accel_world_mps2,
        params_.law.max_drive_torque_Nm,
        params_.law.saturation == ForceSaturation::RescaleRepulsionFirst ? RescalePriority::RepulsionFirst
                                                                         : RescalePriority::Uniform);
    out.attraction_scale = k.attraction;
    out.repulsion_scale = k.repulsion;
    out.attraction_accel_world_mps2 *= k.attraction;
    out.repulsion_accel_world_mps2 *= k.repulsion;
  }
  out.accel_cmd_world_mps2 = out.attraction_accel_world_mps2 + out.repulsion_accel_world_mps2;
  out.accel_cmd_body_mps2 = R.transpose() * out.accel_cmd_world_mps2;

  // The split of the command at the measured state (model/feasible_accel.hpp).
  const AccelSplit split = split_accel(line, out.accel_cmd_body_mps2);
  out.accel_feasible_body_mps2 = split.feasible_body_mps2;
  out.accel_feasible_world_mps2 = R * split.feasible_body_mps2;

  if (!curvature) {
    // Block A: steering command from the velocity.
    out.actuation.steer_cmd_rad = out.block_a.steer_rad;

    // Block B: drive torque at the measured steering angle; its system also
    // gives the feasible part's.
    out.block_b_accel_body_mps2 = block_b_accel_of(out.accel_cmd_body_mps2);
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
  out.actuation.steer_cmd_rad = curvature_steer_command(robot_, params_.law, out.accel_cmd_body_mps2, v_body.x(),
                                                        out.rolling_speed_mps);
  out.block_b_accel_body_mps2 = block_b_accel_of(out.accel_cmd_body_mps2);
  out.block_b = dynamics_.block_b(system, out.block_b_accel_body_mps2);
  require_solved(out.block_b, measured.steer_rad);
  out.block_b_feasible = out.block_b;
  out.actuation.drive_torque_Nm = out.block_b.drive_torque_Nm;
  previous_accel_body_mps2_ = out.accel_cmd_body_mps2;
  return out;
}

}  // namespace trike
