#pragma once
// Blocks B (inverse dynamics) and C (forward "system dynamics") of
// Appendix B: the Newtonian model of eqs. 3.46-3.58 with F_y2 = F_y3 (3.55).

#include <Eigen/Core>

#include "model/planar_state.hpp"
#include "model/sin_cos.hpp"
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

// The q-notation of Appendix B, Block B: constants of the robot. Rear wheels
// 2 and 3 share radius, mass and inertia (the thesis writes q7, q16, q26 with
// wheel-2 values for both).
struct ThesisQ {
  double q1, q2, q3, q4, q5, q6, q7, q8, q9, q10, q11, q12, q13, q14, q16, q18, q26, q27, q28;
  explicit ThesisQ(const TricycleParams& p);
};

// Eq. 3.56 at one state (delta, omega_2, theta-dot), everything of Block B
// that does not depend on the commanded acceleration: the matrix reduced to
// the 3x3 system in (F_x1, F_y1, F_x2), its determinant and conditioning.
struct ThesisBlockBSystem {
  SinCos steer;
  double omega2_radps = 0.0, yaw_rate_radps = 0.0;
  Eigen::Matrix3d reduced;        // rows 3-5 after eliminating F_y2, F_x3
  Eigen::Vector3d eliminated_y2;  // each row's coefficient of F_y2 (halved: F_y2 enters as 2 F_y2)
  Eigen::Vector3d eliminated_x3;  // each row's coefficient of F_x3
  Eigen::Vector3d rhs_free;       // rows 3-5 of the right-hand side without F_ext
  Eigen::Vector3d minors;         // 2x2 minors of the reduced rows 2, 3 without column 1, 2, 3
  double det = 0.0;
  bool conditioned = false;  // |det| >= 1e-10 x Hadamard's bound (thesis_dynamics.cpp)
};

// Blocks B and C with the robot's constants (the q's, the inertias) computed
// once, for a loop that evaluates them every period: bit for bit the free
// functions above, which call them. Block B's system is prepared once per
// state and solved for any number of accelerations (the controller solves it
// for the command and for its feasible part).
class ThesisDynamics {
 public:
  explicit ThesisDynamics(const TricycleParams& p);

  ThesisBlockBSystem block_b_system(double omega2_radps, double yaw_rate_radps, const SinCos& steer) const;
  ThesisInverseDynamicsOutput block_b(const ThesisBlockBSystem& system, const Vec2& accel_body_mps2,
                                      const ExternalForce& external = {}) const;
  ThesisAccelerations block_c(double drive_torque_Nm, const WheelForces& forces, const SinCos& steer,
                              const ExternalForce& external = {}) const;

 private:
  TricycleParams p_;
  ThesisQ q_;
  double I_cm_, I_w1_, I_w2_;  // kg m^2
};

}  // namespace trike
