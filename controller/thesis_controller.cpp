#include "controller/thesis_controller.hpp"

#include <string>

#include "model/numerical_fault.hpp"

namespace trike {

ThesisController::ThesisController(const TricycleParams& robot, const ControllerParams& params)
    : robot_(robot), params_(params) {}

void ThesisController::reset() { previous_accel_body_mps2_ = Vec2::Zero(); }

ControlOutput ThesisController::update(const PlanarState& measured, const std::vector<SensedPoint>& obstacle_points) {
  ControlOutput out;
  const Eigen::Matrix2d R = body_to_world(measured.heading_rad);
  const double virtual_mass_kg = robot_.frame_mass_kg;  // TRAJ.C: kp/M, kv/M

  // Velocity handed to Block A and damped by the impedance (header comment).
  Vec2 v = measured.velocity_mps;
  if (params_.carry_commanded_acceleration) v += R * previous_accel_body_mps2_ * params_.control_period_s;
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

  // Block A: steering command from the velocity.
  out.block_a = inverse_kinematics(robot_, R.transpose() * v);
  out.actuation.steer_cmd_rad = out.block_a.steer_rad;

  // Block B: drive torque at the measured steering angle.
  out.block_b = thesis_inverse_dynamics(
      robot_, {out.accel_cmd_body_mps2, out.block_a.omega2_radps, out.block_a.yaw_rate_radps, measured.steer_rad});
  out.actuation.drive_torque_Nm = out.block_b.drive_torque_Nm;
  // An unsolved Block B leaves tau_1 = 0: driving on with it would hide the fault.
  if (!out.block_b.solved)
    throw NumericalFault("Block B: the 5x5 system of eq. 3.56 is singular or ill-conditioned at delta = " +
                         std::to_string(measured.steer_rad) + " rad");

  previous_accel_body_mps2_ = out.accel_cmd_body_mps2;
  return out;
}

}  // namespace trike
