#pragma once
// State, inputs and outputs of the planar tricycle, shared by every plant.

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace trike {

using Vec2 = Eigen::Vector2d;

// Rotation from the body frame (x forward, y left) to the world frame (T, Q):
// eq. 3.1 with the heading theta.
inline Eigen::Matrix2d body_to_world(double heading_rad) {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

// What a plant reports at the start of a control period.
struct PlanarState {
  Vec2 position_m = Vec2::Zero();     // CM position in the world frame (T, Q)
  double heading_rad = 0.0;           // theta: body x axis from the world T axis
  Vec2 velocity_mps = Vec2::Zero();   // CM velocity in the world frame (V_T, V_Q)
  double yaw_rate_radps = 0.0;        // theta-dot
  double steer_rad = 0.0;             // delta: front wheel from the body x axis
  double steer_rate_radps = 0.0;      // delta-dot
  std::array<double, 3> wheel_rate_radps{0.0, 0.0, 0.0};  // omega_1 (front), omega_2 (left rear), omega_3 (right rear)

  Vec2 body_velocity_mps() const { return body_to_world(heading_rad).transpose() * velocity_mps; }
};

// The two actuator inputs of the tricycle.
struct Actuation {
  double drive_torque_Nm = 0.0;  // tau_1 on the front wheel axle
  double steer_cmd_rad = 0.0;    // delta_r, the steering servo's set point
};

// Forces of the Newtonian model (Figs. 3.3, 3.4). Index 0 is the front wheel,
// 1 and 2 the rear wheels 2 and 3. F are the reaction forces the wheel exerts
// on the frame at its axle, G the ground's friction force on the wheel. For
// the front wheel both are expressed in the wheel frame (x along the rolling
// direction, rotated by delta from the body frame); for the rear wheels in the
// body frame.
struct WheelForces {
  std::array<Vec2, 3> reaction_N{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};  // F_xi, F_yi
  std::array<Vec2, 3> friction_N{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};  // G_xi, G_yi
};

// A contact force at the tip of the frame, the front axle point A = (b-c, 0)
// of the body frame: Appendix B's "F_ext applied under an angle alpha at the
// tip of the frame" (inputs of Blocks B and C). F_ext is the force the robot
// exerts on what it touches, along the body-frame direction alpha; the robot
// feels -F_ext there (Block C: m a_x = ... - F_ext cos alpha). Zero is free
// motion, and every block then computes exactly what it computes without it.
struct ExternalForce {
  double force_N = 0.0;    // F_ext
  double angle_rad = 0.0;  // alpha, from body x towards body y
};

}  // namespace trike
