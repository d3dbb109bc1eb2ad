#pragma once
// Reference dynamics of the planar tricycle: an independent formulation of the
// same rigid bodies and no-slip constraints as Chapter III, derived with Kane's
// method in two generalized speeds and checked against a Newton-Euler solve of
// the per-body free-body diagrams. It is not derived from eqs. 3.56-3.58.
//
// Bodies (body frame x forward, y left, origin at the frame's CM O):
//   frame        mass m at O, yaw inertia I_cm about O;
//   front wheel  mass m_w1 at A = (b-c, 0), spin inertia I_w1 about its axle,
//                steering inertia J_w1 about the vertical steering axis through A;
//   rear wheels  mass m_w2 at P_2 = (-c, +l/2) and P_3 = (-c, -l/2), spin I_w2,
//                yaw inertia J_r about the vertical through their centre
//                (option; the thesis neglects it, Bullet's wheel bodies have it).
// Wheel centres are the axle positions of tricycle_params.hpp. The wheels'
// masses sit at their centres; "CM" below is always the frame's CM O, as in
// the thesis (its m a_x uses the frame mass alone, eq. 3.46).
//
// Constraints: rear wheels roll without lateral slip, every wheel rolls
// without longitudinal slip, the front wheel also without lateral slip. With
// the front rolling speed u = r_w1 omega_1 (m/s) and the steering angle delta,
// sigma(delta) = sin(delta)/b, every velocity of the vehicle is u times a
// function of delta (rear axle centre P = (-c, 0) moves along x at u cos delta):
//   theta-dot = sigma u                                   (cf. eq. 3.30)
//   v_O = u (cos delta, c sigma)      (body frame)        (cf. eqs. 3.25, 3.31)
//   v_A = u (cos delta, sin delta),   v_Pi = u (g_i, 0),  g_{2,3} = cos delta -+ (l/2) sigma
//   omega_1 = u / r_w1,  omega_i = u g_i / r_w2                (cf. eqs. 3.32, 3.33)
//   front wheel yaw rate = theta-dot + delta-dot; rear wheel yaw rate = theta-dot.
// The generalized speeds are (u, delta-dot). No translational velocity depends
// on delta-dot: the front axle point lies on the steering axis.
//
// Kinetic energy (frame + wheels, each wheel's translation, spin and yaw):
//   T = 1/2 M0(delta) u^2 + 1/2 J_w1 (sigma u + delta-dot)^2,
//   M0 = K_f + (m + 2 K_r) cos^2 delta + (m c^2 + I_cm + 2 J_r + K_r l^2/2) sin^2 delta / b^2,
//   K_f = m_w1 + I_w1 / r_w1^2,   K_r = m_w2 + I_w2 / r_w2^2.
//
// Kane's equations. Partial velocities w.r.t. u: every point's velocity / u
// (e_k(delta)), angular: sigma (frame, rear yaw, front yaw), 1/r_w1, g_i/r_w2
// (spins); w.r.t. delta-dot: only the front wheel's yaw (1). The ground
// forces act at contact points with zero velocity and do no virtual work; the
// drive torque tau_1 acts between frame and front wheel about the axle (frame
// partial about that axis is zero) -> generalized force tau_1 / r_w1; the
// steering torque tau_s acts between frame and front wheel about the vertical
// -> generalized forces (0, tau_s). For a point moving as u e(delta),
// a . e = u-dot |e|^2 + 1/2 u delta-dot d|e|^2/d delta (the rotation part is
// normal to e), and likewise for every rotation proportional to u, so
//   (u):        M0 u-dot + 1/2 M0'(delta) delta-dot u + J_w1 sigma (theta-ddot + delta-ddot) = tau_1 / r_w1
//   (delta-dot):                                       J_w1 (theta-ddot + delta-ddot)       = tau_s
// with theta-ddot = sigma u-dot + sigma' delta-dot u, sigma' = cos(delta)/b,
//   M0' = sin(2 delta) [(m c^2 + I_cm + 2 J_r + K_r l^2/2)/b^2 - (m + 2 K_r)].
// Mass matrix in (u-dot, delta-ddot): [[M0 + J_w1 sigma^2, J_w1 sigma], [J_w1 sigma, J_w1]];
// velocity-product terms: [1/2 M0' delta-dot u + J_w1 sigma sigma' delta-dot u, J_w1 sigma' delta-dot u];
// generalized forces: [tau_1 / r_w1, tau_s]. Eliminating delta-ddot:
//   M0 u-dot = tau_1 / r_w1 - sigma tau_s - 1/2 M0' delta-dot u,   theta-ddot + delta-ddot = tau_s / J_w1.
// Power balance (u times the first plus delta-dot times the second):
//   dT/dt = tau_1 omega_1 + tau_s delta-dot, structurally.
//
// Contact force (ExternalForce, planar_state.hpp): the robot feels
// -F_ext (cos alpha, sin alpha) at A, whose partial velocities are (cos delta,
// sin delta) w.r.t. u and zero w.r.t. delta-dot (A is on the steering axis),
// so it adds -F_ext cos(alpha - delta) to the u equation's generalized force
// and nothing to the steering's; in the Newton-Euler solve it joins the
// frame's force balance and, with arm b-c, its moment balance. Its power is
// -F_ext u cos(alpha - delta).
//
// Thesis option (steer_inertia_coupled = false): the front wheel's yaw inertia
// is not part of the vehicle (no J_w1 term in the drive equation, no steering
// reaction on the frame, eq. 3.48) and the steering is the separate servo of
// TRAJ.C, J_w1 delta-ddot = tau_s. Then T = 1/2 M0 u^2 + 1/2 J_w1 delta-dot^2.
//
// Forces (WheelForces conventions of planar_state.hpp). Given the
// accelerations, a Newton-Euler solve of the free bodies (eqs. 3.46-3.54 in
// structure, rebuilt here with the moment arms of the body frame above):
//   rear wheel i:  m_w2 a_Pi = G_i - F_i,  I_w2 omega-dot_i = -G_xi r_w2,  J_r theta-ddot = M_i (axle twist)
//   front wheel:   m_w1 R(delta)^T a_A = G_1 - F_1 (wheel frame),  I_w1 omega-dot_1 = tau_1 - G_x1 r_w1,
//                  J_w1 (theta-ddot + delta-ddot) = tau_s (no force moment: A is on the steering axis)
//   frame:         m a_O = R(delta) F_1 + F_2 + F_3,
//                  I_cm theta-ddot = (b-c) [R F_1]_y + sum_i (x_i F_yi - y_i F_xi) - tau_s - M_2 - M_3
// leaves three linear equations in (G_x1, G_y1, G_y2 + G_y3) with determinant
// -b, never singular, giving tau_1 independently of Kane's equations. Only the
// sum of the rear lateral forces is determined (both rear wheels sit at x = -c):
// the split is RearLateralSplit, by default F_y2 = F_y3 as Appendix A argues.

#include <array>

#include "model/planar_state.hpp"
#include "model/tricycle_params.hpp"

namespace trike {

// How the statically indeterminate rear lateral force is shared.
enum class RearLateralSplit {
  EqualReaction,  // F_y2 = F_y3, the rigid axle of Appendix A (eq. 3.55)
  EqualFriction,  // G_y2 = G_y3: the minimum-norm ground forces (least friction demand)
};

struct ReferenceDynamicsOptions {
  // true: the front wheel's yaw inertia J_w1 rides with the vehicle, steering
  // torque reacts on the frame (a physical tricycle, and Bullet). false: the
  // thesis's assumption, J_w1 only in the decoupled servo J_w1 delta-ddot = tau_s.
  bool steer_inertia_coupled = true;
  // J_r, each rear wheel about the vertical through its centre, kg m^2. The
  // thesis neglects it (0, the default). The Bullet tricycle's rear wheel
  // bodies carry 1/2 I_w2 = 1/4 m_w2 r_w2^2 (a disc): with
  // rear_wheel_yaw_inertia_disc_kgm2() and steer_inertia_coupled = true the
  // reference has the same rigid bodies as the engine (its fork is massless).
  double rear_wheel_yaw_inertia_kgm2 = 0.0;
  RearLateralSplit rear_split = RearLateralSplit::EqualReaction;
};

// Yaw inertia of a rear wheel modelled as a sphere (2/5 m r^2) or a thin disc
// (1/4 m r^2), for matching an engine's wheel bodies, kg m^2.
double rear_wheel_yaw_inertia_sphere_kgm2(const TricycleParams& p);
double rear_wheel_yaw_inertia_disc_kgm2(const TricycleParams& p);

// The dynamic state: steering angle and the two generalized speeds. The pose
// (position, heading) is cyclic and does not enter the dynamics.
struct ReferenceState {
  double steer_rad = 0.0;          // delta
  double rolling_speed_mps = 0.0;  // u = r_w1 omega_1, front wheel rolling speed
  double steer_rate_radps = 0.0;   // delta-dot
};

// Everything the rolling constraints give from a ReferenceState.
struct ReferenceTwist {
  Vec2 cm_velocity_body_mps = Vec2::Zero();   // v_O, body frame
  double yaw_rate_radps = 0.0;                // theta-dot
  std::array<double, 3> wheel_rate_radps{0, 0, 0};  // omega_1, omega_2, omega_3
};
ReferenceTwist reference_twist(const TricycleParams& p, const ReferenceState& s);
// The same from cos and sin of s.steer_rad, for a caller that has them (an
// integrator evaluating several functions of one state): identical results.
ReferenceTwist reference_twist(const TricycleParams& p, const ReferenceState& s, double cos_steer, double sin_steer);

// M0(delta) and dM0/d delta of the header comment, kg and kg/rad.
double reference_rolling_mass_kg(const TricycleParams& p, const ReferenceDynamicsOptions& o, double steer_rad);
double reference_rolling_mass_slope_kg_per_rad(const TricycleParams& p, const ReferenceDynamicsOptions& o,
                                               double steer_rad);

// Kinetic energy T of the header comment (thesis option: the servo's
// 1/2 J_w1 delta-dot^2 included), J.
double reference_kinetic_energy_J(const TricycleParams& p, const ReferenceDynamicsOptions& o, const ReferenceState& s);

// Accelerations, torques and forces at one instant.
struct ReferenceDynamicsResult {
  double rolling_accel_mps2 = 0.0;   // u-dot
  double steer_accel_radps2 = 0.0;   // delta-ddot
  double yaw_accel_radps2 = 0.0;     // theta-ddot
  Vec2 cm_accel_body_mps2 = Vec2::Zero();  // acceleration of O, body-frame components (a_x, a_y)
  std::array<double, 3> wheel_accel_radps2{0, 0, 0};  // omega-dot_1..3
  double drive_torque_Nm = 0.0;      // tau_1 (input of the forward dynamics; output of the inverse)
  double steer_torque_Nm = 0.0;      // tau_s (idem)
  WheelForces forces;                // F, G from the Newton-Euler solve
  // Forward dynamics only: |tau_1(Newton-Euler) - tau_1(input)|, the
  // disagreement of the two formulations, N m (round-off when all is well).
  double drive_torque_mismatch_Nm = 0.0;
};

// Kane's equations alone (no forces): what an integrator needs.
struct ReferenceGeneralizedAccel {
  double rolling_accel_mps2 = 0.0;  // u-dot
  double steer_accel_radps2 = 0.0;  // delta-ddot
  double steer_torque_Nm = 0.0;     // tau_s (given, or the one a prescribed steering needs)
};
ReferenceGeneralizedAccel reference_generalized_accel(const TricycleParams& p, const ReferenceDynamicsOptions& o,
                                                      const ReferenceState& s, double drive_torque_Nm,
                                                      double steer_torque_Nm, const ExternalForce& external = {});
ReferenceGeneralizedAccel reference_generalized_accel(const TricycleParams& p, const ReferenceDynamicsOptions& o,
                                                      const ReferenceState& s, double drive_torque_Nm,
                                                      double steer_torque_Nm, double cos_steer, double sin_steer,
                                                      const ExternalForce& external = {});
ReferenceGeneralizedAccel reference_generalized_accel_prescribed_steer(const TricycleParams& p,
                                                                       const ReferenceDynamicsOptions& o,
                                                                       const ReferenceState& s,
                                                                       double drive_torque_Nm,
                                                                       double steer_accel_radps2,
                                                                       const ExternalForce& external = {});

// Forward dynamics: state + tau_1 + tau_s -> accelerations, forces (Kane).
ReferenceDynamicsResult reference_forward_dynamics(const TricycleParams& p, const ReferenceDynamicsOptions& o,
                                                   const ReferenceState& s, double drive_torque_Nm,
                                                   double steer_torque_Nm, const ExternalForce& external = {});

// Forward dynamics with the steering as a kinematic input (ideal servo):
// delta, delta-dot in `s` and delta-ddot given; returns u-dot and the steering
// torque that realises the prescribed steering.
ReferenceDynamicsResult reference_forward_dynamics_prescribed_steer(const TricycleParams& p,
                                                                    const ReferenceDynamicsOptions& o,
                                                                    const ReferenceState& s, double drive_torque_Nm,
                                                                    double steer_accel_radps2,
                                                                    const ExternalForce& external = {});

// Inverse dynamics in generalized accelerations: state + (u-dot, delta-ddot)
// -> tau_1, tau_s, F, G by the Newton-Euler solve alone.
ReferenceDynamicsResult reference_inverse_dynamics(const TricycleParams& p, const ReferenceDynamicsOptions& o,
                                                   const ReferenceState& s, double rolling_accel_mps2,
                                                   double steer_accel_radps2, const ExternalForce& external = {});

// Inverse dynamics from a commanded CM acceleration, as Block B is used.
struct ReferenceAccelCommand {
  double steer_rad = 0.0;                  // delta
  double rolling_speed_mps = 0.0;          // u, must be non-zero (a fixes delta-dot only when moving)
  Vec2 cm_accel_body_mps2 = Vec2::Zero();  // commanded a_x, a_y of O, body frame
  double steer_accel_radps2 = 0.0;         // delta-ddot wanted (enters tau_1 only when coupled)
};
struct ReferenceAccelInverse {
  bool solved = false;                // false at u = 0 (delta-dot undetermined)
  double steer_rate_radps = 0.0;      // delta-dot implied by a (the rate of eq. 3.45)
  ReferenceDynamicsResult dynamics;   // tau_1, tau_s, F, G, accelerations
};
// a = [[cos d, -u sin d], [(c/b) sin d, (c/b) u cos d]] (u-dot, delta-dot)
//     + (-(c/b^2) u^2 sin^2 d, u^2 sin d cos d / b), determinant (c/b) u.
ReferenceAccelInverse reference_inverse_dynamics_from_accel(const TricycleParams& p,
                                                            const ReferenceDynamicsOptions& o,
                                                            const ReferenceAccelCommand& cmd,
                                                            const ExternalForce& external = {});

}  // namespace trike
