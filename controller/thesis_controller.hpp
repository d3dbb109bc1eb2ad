#pragma once
// The thesis controller (Fig. 3.5): impedance attraction (eq. 4.1) plus the
// repulsive field (eqs. 4.2-4.7) give a resolved CM acceleration; Block A
// turns a velocity into the steering command delta_r; Block B turns the
// acceleration into the drive torque tau_1.
//
// Inputs per control period: the plant's measured state and the sensed
// obstacle points. Outputs: Actuation (tau_1, delta_r) and the intermediate
// quantities, for recording and for the thesis loop plant.
//
// The velocity handed to Block A. Block A's eq. 3.34 returns the *current*
// steering angle when fed a velocity that satisfies the rolling constraints,
// so a controller fed the measured velocity alone would never steer. In
// Appendix D the loop's velocity already carries the previous period's
// commanded acceleration (v += a dt after forkin()), which is what steers the
// robot. This controller forms that velocity explicitly, on every plant:
//
//   v_A = v_measured + R(theta) a_body,prev dt_c
//
// where a_body,prev is the previous period's commanded acceleration in the
// body frame (rotated with the current heading, exactly as TRAJ.C rotates
// (vx + ax dt) with the new qk). v_A is also the velocity the impedance and
// the repulsion damp. Plants report their rolling velocity as measured; the
// thesis loop plant's measurement is its forkin() velocity, so the thesis loop
// is reproduced exactly (tests/thesis_loop_test.cpp checks this against a
// direct transcription of the loop).
//
// The controller knows nothing about the plant behind it.
//
// With ControlLawParams::law = Curvature (control_law.hpp) the same impedance
// and repulsion reach the actuators through the feasible accelerations
// instead; see update() and control_law.hpp. Either law reports the split of
// its command into the feasible part and the rest at the measured state.

#include <vector>

#include "controller/control_law.hpp"
#include "controller/impedance.hpp"
#include "controller/repulsion.hpp"
#include "model/kinematics.hpp"
#include "model/plant.hpp"
#include "model/thesis_dynamics.hpp"

namespace trike {

struct ControllerParams {
  ImpedanceGains attraction;
  RepulsionParams repulsion;
  Vec2 goal_m = Vec2(10.0, 10.0);
  double control_period_s = 0.01;  // dt_c
  // Add the previous commanded acceleration times dt_c to the measured
  // velocity before Block A (see above). Off gives the naive port.
  bool carry_commanded_acceleration = true;
  ControlLawParams law;  // default: the thesis law, Block B fed the command
};

struct ControlOutput {
  Actuation actuation;                           // tau_1 and delta_r
  // True when only `actuation` is meaningful (open-loop replay of a command
  // file); the fields below are then left at their defaults.
  bool open_loop = false;
  Vec2 attraction_accel_world_mps2 = Vec2::Zero();  // eq. 4.1 term
  Vec2 repulsion_accel_world_mps2 = Vec2::Zero();   // F_r / M
  Vec2 accel_cmd_world_mps2 = Vec2::Zero();      // A_T, A_Q (sum)
  Vec2 accel_cmd_body_mps2 = Vec2::Zero();       // a_x, a_y
  Vec2 block_a_velocity_world_mps = Vec2::Zero();  // v_A, world frame
  WheelKinematics block_a;                       // Block A of v_A (delta_r = block_a.steer_rad)
  ThesisInverseDynamicsOutput block_b;           // Block B at the measured delta
  // The split of the command at the measured state (model/feasible_accel.hpp).
  double rolling_speed_mps = 0.0;                   // u of the measured velocity
  Vec2 accel_feasible_body_mps2 = Vec2::Zero();     // projection of a_x, a_y onto the feasible line
  Vec2 accel_feasible_world_mps2 = Vec2::Zero();    // the same, world frame
  Vec2 block_b_accel_body_mps2 = Vec2::Zero();      // what Block B was given, body frame
  // Block B fed the feasible part (the thesis law with block_b_accel =
  // command computes it beside its own Block B, for comparison only).
  ThesisInverseDynamicsOutput block_b_feasible;
  // Cartesian force rescaling (controller.saturation = rescale*): the factors
  // the attraction and repulsion above were scaled by; 1 under clip.
  double attraction_scale = 1.0;
  double repulsion_scale = 1.0;
  bool has_obstacle = false;                     // a sensed point was used
  SensedPoint nearest_obstacle;                  // nearest sensed point (when has_obstacle)

  // What a plant gets beside the actuation (Plant::advance): the resolved
  // acceleration and Block A outputs the thesis loop integrates.
  ResolvedCommand resolved() const { return ResolvedCommand{accel_cmd_body_mps2, block_a}; }
};

// The curvature law's steering command delta_r for the body-frame command a
// at body speed v_x and rolling speed u (thesis_controller.cpp, control_law.hpp).
double curvature_steer_command(const TricycleParams& robot, const ControlLawParams& law, const Vec2& accel_body_mps2,
                               double body_speed_x_mps, double rolling_speed_mps);

class ThesisController {
 public:
  ThesisController(const TricycleParams& robot, const ControllerParams& params);

  // Forget the previous commanded acceleration (start of a run).
  void reset();

  // One control period. Throws NumericalFault when Block B cannot be solved
  // (the runner ends the run as "diverged" with that reason).
  ControlOutput update(const PlanarState& measured, const std::vector<SensedPoint>& obstacle_points);

  const ControllerParams& params() const { return params_; }
  const TricycleParams& robot() const { return robot_; }

 private:
  TricycleParams robot_;
  ControllerParams params_;
  ThesisDynamics dynamics_;  // Block B with robot_'s constants, computed once
  Vec2 previous_accel_body_mps2_ = Vec2::Zero();
};

}  // namespace trike
