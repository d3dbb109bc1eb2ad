#pragma once
// Blocks B (inverse dynamics) and C (forward "system dynamics") of
// Appendix B: the Newtonian model of eqs. 3.46-3.58 with F_y2 = F_y3 (3.55).

#include "model/planar_state.hpp"
#include "model/tricycle_params.hpp"

namespace trike {

// Inputs of Block B (Appendix B lists a_x, a_y, omega_2, theta-dot, delta).
struct ThesisInverseDynamicsInput {
  Vec2 accel_body_mps2 = Vec2::Zero();  // commanded CM acceleration a_x, a_y (body frame)
  double omega2_radps = 0.0;            // left rear wheel rate
  double yaw_rate_radps = 0.0;          // theta-dot
  double steer_rad = 0.0;               // delta
};

struct ThesisInverseDynamicsOutput {
  double drive_torque_Nm = 0.0;  // tau_1, eq. 3.57
  WheelForces forces;            // F from eq. 3.56, G from eq. 3.58
  bool solved = false;           // false when the 5x5 system of eq. 3.56 is singular or ill-conditioned (rcond < 1e-10)
};

// Block B: solve eq. 3.56 (with the row corrections of ERRATA.md) for
// F_x1, F_y1, F_x2, F_y2 = F_y3, F_x3, then tau_1 (3.57) and G (3.58). With a
// contact force, the force balances carry it as Appendix B prints them and the
// constraint rows, tau_1 and G_y1 carry the terms the thesis leaves out
// ("For F_ext = 0, ...": ERRATA E13).
ThesisInverseDynamicsOutput thesis_inverse_dynamics(const TricycleParams& p, const ThesisInverseDynamicsInput& in,
                                                    const ExternalForce& external = {});

// Block C outputs.
struct ThesisAccelerations {
  Vec2 accel_body_mps2 = Vec2::Zero();                 // a_x, a_y
  double yaw_accel_radps2 = 0.0;                       // theta-double-dot, eq. 3.48
  std::array<double, 3> wheel_accel_radps2{0, 0, 0};  // omega-dot_1..3, eqs. 3.51, 3.54
};

// Block C: frame accelerations from F (eqs. 3.46-3.48) and wheel spin
// accelerations from tau_1 and G (eqs. 3.51, 3.54); a contact force enters
// a_x, a_y and theta-ddot as Appendix B's Block C prints it.
ThesisAccelerations thesis_forward_dynamics(const TricycleParams& p, double drive_torque_Nm,
                                            const WheelForces& forces, double steer_rad,
                                            const ExternalForce& external = {});

}  // namespace trike
