#include "model/reference_dynamics.hpp"

#include <Eigen/LU>
#include <cmath>

namespace trike {

namespace {

// Lumped constants of the header comment.
struct Lumped {
  double b, c, half_l, r1, r2;
  double m, m_w1, m_w2, I_cm, I_w1, I_w2, J_w1, J_r;
  double K_f, K_r;  // rolling masses of the front and of each rear wheel, kg
  double yaw_group; // m c^2 + I_cm + 2 J_r + K_r l^2/2, kg m^2
  Lumped(const TricycleParams& p, const ReferenceDynamicsOptions& o)
      : b(p.wheelbase_m),
        c(p.rear_axle_to_cm_m),
        half_l(p.half_track_m()),
        r1(p.front_wheel_radius_m),
        r2(p.rear_wheel_radius_m),
        m(p.frame_mass_kg),
        m_w1(p.front_wheel_mass_kg),
        m_w2(p.rear_wheel_mass_kg),
        I_cm(p.I_cm()),
        I_w1(p.I_w1()),
        I_w2(p.I_w2()),
        J_w1(p.J_w1()),
        J_r(o.rear_wheel_yaw_inertia_kgm2) {
    K_f = m_w1 + I_w1 / (r1 * r1);
    K_r = m_w2 + I_w2 / (r2 * r2);
    yaw_group = m * c * c + I_cm + 2.0 * J_r + K_r * 2.0 * half_l * half_l;  // K_r l^2 / 2
  }
  double M0(double d) const { return M0(std::cos(d), std::sin(d)); }
  // The same from cos delta and sin delta, where the caller has them.
  double M0(double co, double s) const { return K_f + (m + 2.0 * K_r) * co * co + yaw_group * s * s / (b * b); }
  double M0_slope(double d) const { return std::sin(2.0 * d) * (yaw_group / (b * b) - (m + 2.0 * K_r)); }
};

// Newton-Euler solve of the free bodies for given generalized accelerations
// (header comment, "Forces"). Fills accelerations, tau_1, tau_s and forces.
ReferenceDynamicsResult newton_euler(const Lumped& L, const ReferenceDynamicsOptions& o, const ReferenceState& s,
                                     double u_dot, double steer_accel, const ExternalForce& external) {
  const double d = s.steer_rad, u = s.rolling_speed_mps, d_dot = s.steer_rate_radps;
  const double co = std::cos(d), si = std::sin(d);
  const double sigma = si / L.b, sigma_slope = co / L.b;
  const double w = sigma * u;                                   // theta-dot
  const double w_dot = sigma * u_dot + sigma_slope * d_dot * u;  // theta-ddot
  const double xf = L.b - L.c, xr = -L.c;

  // Acceleration of O: body-frame derivative of v_O = u (cos d, c sigma) plus
  // the rotation of the frame, theta-dot k x v_O.
  const Vec2 v_O(u * co, L.c * sigma * u);
  const Vec2 a_O(u_dot * co - u * si * d_dot - w * v_O.y(),
                 L.c * (sigma * u_dot + sigma_slope * d_dot * u) + w * v_O.x());
  auto point_accel = [&](double x, double y) {
    return Vec2(a_O.x() - w_dot * y - w * w * x, a_O.y() + w_dot * x - w * w * y);
  };
  const Vec2 a_A = point_accel(xf, 0.0);
  const Vec2 a_P2 = point_accel(xr, L.half_l);
  const Vec2 a_P3 = point_accel(xr, -L.half_l);
  const Vec2 e(co, si), n(-si, co);                  // front wheel rolling and lateral directions
  const Vec2 a_A_wheel(a_A.dot(e), a_A.dot(n));  // a_A.e = u-dot by construction

  ReferenceDynamicsResult r;
  r.rolling_accel_mps2 = u_dot;
  r.steer_accel_radps2 = steer_accel;
  r.yaw_accel_radps2 = w_dot;
  r.cm_accel_body_mps2 = a_O;
  // Rear centres move along body x at r_w2 omega_i with no lateral velocity,
  // so their body-x acceleration is r_w2 omega-dot_i.
  r.wheel_accel_radps2 = {u_dot / L.r1, a_P2.x() / L.r2, a_P3.x() / L.r2};

  // Rear wheels: spin gives G_x, translation gives F_x.
  const double Gx2 = -L.I_w2 * r.wheel_accel_radps2[1] / L.r2;
  const double Gx3 = -L.I_w2 * r.wheel_accel_radps2[2] / L.r2;
  const double Fx2 = Gx2 - L.m_w2 * a_P2.x();
  const double Fx3 = Gx3 - L.m_w2 * a_P3.x();
  const double M_rear = L.J_r * w_dot;  // axle twist on each rear wheel
  // Steering torque of the frame on the front wheel.
  const double tau_s = o.steer_inertia_coupled ? L.J_w1 * (w_dot + steer_accel) : L.J_w1 * steer_accel;
  const double tau_s_on_vehicle = o.steer_inertia_coupled ? tau_s : 0.0;

  // Frame equations with F_1 = G_1 - m_w1 a_A (wheel frame) and
  // F_y2 + F_y3 = S - m_w2 (a_P2y + a_P3y); unknowns G_x1, G_y1, S = G_y2 + G_y3.
  const double rear_lateral_inertia = L.m_w2 * (a_P2.y() + a_P3.y());
  Eigen::Matrix3d A;
  A << co, -si, 0.0,  //
      si, co, 1.0,    //
      xf * si, xf * co, xr;
  Eigen::Vector3d rhs(L.m * a_O.x() + L.m_w1 * a_A.x() - Fx2 - Fx3,
                      L.m * a_O.y() + L.m_w1 * a_A.y() + rear_lateral_inertia,
                      L.I_cm * w_dot + xf * L.m_w1 * a_A.y() + xr * rear_lateral_inertia +
                          L.half_l * Fx2 - L.half_l * Fx3 + tau_s_on_vehicle + 2.0 * M_rear);
  // The frame also feels -F_ext at A: the wheel forces must supply F_ext on
  // top of the inertia, and its moment (b-c) F_ext sin alpha.
  if (external.force_N != 0.0) {
    const double Fx = external.force_N * std::cos(external.angle_rad), Fy = external.force_N * std::sin(external.angle_rad);
    rhs += Eigen::Vector3d(Fx, Fy, xf * Fy);
  }
  const Eigen::Vector3d g = A.partialPivLu().solve(rhs);
  const double Gx1 = g(0), Gy1 = g(1), S = g(2);

  double Gy2, Gy3, Fy2, Fy3;
  if (o.rear_split == RearLateralSplit::EqualReaction) {
    Fy2 = Fy3 = 0.5 * (S - rear_lateral_inertia);
    Gy2 = Fy2 + L.m_w2 * a_P2.y();
    Gy3 = Fy3 + L.m_w2 * a_P3.y();
  } else {
    Gy2 = Gy3 = 0.5 * S;
    Fy2 = Gy2 - L.m_w2 * a_P2.y();
    Fy3 = Gy3 - L.m_w2 * a_P3.y();
  }
  const Vec2 G1(Gx1, Gy1);
  const Vec2 F1 = G1 - L.m_w1 * a_A_wheel;
  r.forces.reaction_N = {F1, Vec2(Fx2, Fy2), Vec2(Fx3, Fy3)};
  r.forces.friction_N = {G1, Vec2(Gx2, Gy2), Vec2(Gx3, Gy3)};
  r.drive_torque_Nm = Gx1 * L.r1 + L.I_w1 * r.wheel_accel_radps2[0];  // eq. 3.51 solved for tau_1
  r.steer_torque_Nm = tau_s;
  return r;
}

}  // namespace

double rear_wheel_yaw_inertia_sphere_kgm2(const TricycleParams& p) {
  return 0.4 * p.rear_wheel_mass_kg * p.rear_wheel_radius_m * p.rear_wheel_radius_m;
}
double rear_wheel_yaw_inertia_disc_kgm2(const TricycleParams& p) {
  return 0.25 * p.rear_wheel_mass_kg * p.rear_wheel_radius_m * p.rear_wheel_radius_m;
}

ReferenceTwist reference_twist(const TricycleParams& p, const ReferenceState& s) {
  return reference_twist(p, s, std::cos(s.steer_rad), std::sin(s.steer_rad));
}

ReferenceTwist reference_twist(const TricycleParams& p, const ReferenceState& s, double co, double sin_steer) {
  const double sigma = sin_steer / p.wheelbase_m;
  const double u = s.rolling_speed_mps, half_l = p.half_track_m();
  ReferenceTwist t;
  t.yaw_rate_radps = sigma * u;
  t.cm_velocity_body_mps = Vec2(u * co, p.rear_axle_to_cm_m * sigma * u);
  t.wheel_rate_radps = {u / p.front_wheel_radius_m, u * (co - half_l * sigma) / p.rear_wheel_radius_m,
                        u * (co + half_l * sigma) / p.rear_wheel_radius_m};
  return t;
}

double reference_rolling_mass_kg(const TricycleParams& p, const ReferenceDynamicsOptions& o, double steer_rad) {
  return Lumped(p, o).M0(steer_rad);
}
double reference_rolling_mass_slope_kg_per_rad(const TricycleParams& p, const ReferenceDynamicsOptions& o,
                                               double steer_rad) {
  return Lumped(p, o).M0_slope(steer_rad);
}

double reference_kinetic_energy_J(const TricycleParams& p, const ReferenceDynamicsOptions& o, const ReferenceState& s) {
  const Lumped L(p, o);
  const double u = s.rolling_speed_mps, sigma = std::sin(s.steer_rad) / L.b;
  const double front_yaw_rate = o.steer_inertia_coupled ? sigma * u + s.steer_rate_radps : s.steer_rate_radps;
  return 0.5 * L.M0(s.steer_rad) * u * u + 0.5 * L.J_w1 * front_yaw_rate * front_yaw_rate;
}

// The generalized force of the u equation, N: tau_1 / r_w1, and with contact
// -F_ext cos(alpha - delta) (header comment).
double rolling_generalized_force_N(const Lumped& L, double drive_torque_Nm, double steer_rad,
                                   const ExternalForce& external) {
  double Q = drive_torque_Nm / L.r1;
  if (external.force_N != 0.0) Q -= external.force_N * std::cos(external.angle_rad - steer_rad);
  return Q;
}

ReferenceGeneralizedAccel reference_generalized_accel(const TricycleParams& p, const ReferenceDynamicsOptions& o,
                                                      const ReferenceState& s, double drive_torque_Nm,
                                                      double steer_torque_Nm, const ExternalForce& external) {
  return reference_generalized_accel(p, o, s, drive_torque_Nm, steer_torque_Nm, std::cos(s.steer_rad),
                                     std::sin(s.steer_rad), external);
}

ReferenceGeneralizedAccel reference_generalized_accel(const TricycleParams& p, const ReferenceDynamicsOptions& o,
                                                      const ReferenceState& s, double drive_torque_Nm,
                                                      double steer_torque_Nm, double co, double si,
                                                      const ExternalForce& external) {
  const Lumped L(p, o);
  const double d = s.steer_rad, u = s.rolling_speed_mps, d_dot = s.steer_rate_radps;
  const double sigma = si / L.b, sigma_slope = co / L.b;
  const double Q_u = rolling_generalized_force_N(L, drive_torque_Nm, d, external);
  ReferenceGeneralizedAccel g;
  g.steer_torque_Nm = steer_torque_Nm;
  if (o.steer_inertia_coupled) {
    // Kane's equations with delta-ddot eliminated (header comment).
    g.rolling_accel_mps2 = (Q_u - sigma * steer_torque_Nm - 0.5 * L.M0_slope(d) * d_dot * u) / L.M0(co, si);
    g.steer_accel_radps2 = steer_torque_Nm / L.J_w1 - sigma * g.rolling_accel_mps2 - sigma_slope * d_dot * u;
  } else {
    g.rolling_accel_mps2 = (Q_u - 0.5 * L.M0_slope(d) * d_dot * u) / L.M0(co, si);
    g.steer_accel_radps2 = steer_torque_Nm / L.J_w1;
  }
  return g;
}

ReferenceGeneralizedAccel reference_generalized_accel_prescribed_steer(const TricycleParams& p,
                                                                       const ReferenceDynamicsOptions& o,
                                                                       const ReferenceState& s,
                                                                       double drive_torque_Nm,
                                                                       double steer_accel_radps2,
                                                                       const ExternalForce& external) {
  const Lumped L(p, o);
  const double d = s.steer_rad, u = s.rolling_speed_mps, d_dot = s.steer_rate_radps;
  const double si = std::sin(d), co = std::cos(d);  // once: the same values M0(d) would compute
  const double sigma = si / L.b, sigma_slope = co / L.b;
  const double Q_u = rolling_generalized_force_N(L, drive_torque_Nm, d, external);
  ReferenceGeneralizedAccel g;
  g.steer_accel_radps2 = steer_accel_radps2;
  if (o.steer_inertia_coupled) {
    // First Kane equation with delta-ddot known: (M0 + J sigma^2) u-dot = tau_1/r_w1
    // - 1/2 M0' delta-dot u - J sigma (sigma' delta-dot u + delta-ddot); the second gives tau_s.
    g.rolling_accel_mps2 = (Q_u - 0.5 * L.M0_slope(d) * d_dot * u -
                            L.J_w1 * sigma * (sigma_slope * d_dot * u + steer_accel_radps2)) /
                           (L.M0(co, si) + L.J_w1 * sigma * sigma);
    g.steer_torque_Nm = L.J_w1 * (sigma * g.rolling_accel_mps2 + sigma_slope * d_dot * u + steer_accel_radps2);
  } else {
    g.rolling_accel_mps2 = (Q_u - 0.5 * L.M0_slope(d) * d_dot * u) / L.M0(co, si);
    g.steer_torque_Nm = L.J_w1 * steer_accel_radps2;
  }
  return g;
}

ReferenceDynamicsResult reference_forward_dynamics(const TricycleParams& p, const ReferenceDynamicsOptions& o,
                                                   const ReferenceState& s, double drive_torque_Nm,
                                                   double steer_torque_Nm, const ExternalForce& external) {
  const ReferenceGeneralizedAccel g = reference_generalized_accel(p, o, s, drive_torque_Nm, steer_torque_Nm, external);
  ReferenceDynamicsResult r =
      newton_euler(Lumped(p, o), o, s, g.rolling_accel_mps2, g.steer_accel_radps2, external);
  r.drive_torque_mismatch_Nm = std::abs(r.drive_torque_Nm - drive_torque_Nm);
  r.drive_torque_Nm = drive_torque_Nm;
  r.steer_torque_Nm = steer_torque_Nm;
  return r;
}

ReferenceDynamicsResult reference_forward_dynamics_prescribed_steer(const TricycleParams& p,
                                                                    const ReferenceDynamicsOptions& o,
                                                                    const ReferenceState& s, double drive_torque_Nm,
                                                                    double steer_accel_radps2,
                                                                    const ExternalForce& external) {
  const ReferenceGeneralizedAccel g =
      reference_generalized_accel_prescribed_steer(p, o, s, drive_torque_Nm, steer_accel_radps2, external);
  ReferenceDynamicsResult r = newton_euler(Lumped(p, o), o, s, g.rolling_accel_mps2, steer_accel_radps2, external);
  r.drive_torque_mismatch_Nm = std::abs(r.drive_torque_Nm - drive_torque_Nm);
  r.drive_torque_Nm = drive_torque_Nm;
  return r;
}

ReferenceDynamicsResult reference_inverse_dynamics(const TricycleParams& p, const ReferenceDynamicsOptions& o,
                                                   const ReferenceState& s, double rolling_accel_mps2,
                                                   double steer_accel_radps2, const ExternalForce& external) {
  return newton_euler(Lumped(p, o), o, s, rolling_accel_mps2, steer_accel_radps2, external);
}

ReferenceAccelInverse reference_inverse_dynamics_from_accel(const TricycleParams& p,
                                                            const ReferenceDynamicsOptions& o,
                                                            const ReferenceAccelCommand& cmd,
                                                            const ExternalForce& external) {
  ReferenceAccelInverse out;
  const double b = p.wheelbase_m, c = p.rear_axle_to_cm_m;
  const double d = cmd.steer_rad, u = cmd.rolling_speed_mps;
  if (u == 0.0 || !std::isfinite(u)) return out;
  const double co = std::cos(d), si = std::sin(d);
  // Remove the velocity-product terms, undo the c/b scale of the lateral row,
  // then the remaining matrix [[cos, -sin], [sin, cos]] (columns u-dot, u delta-dot)
  // is a rotation.
  const double ax = cmd.cm_accel_body_mps2.x() + (c / (b * b)) * u * u * si * si;
  const double ay = (b / c) * (cmd.cm_accel_body_mps2.y() - u * u * si * co / b);
  const double u_dot = co * ax + si * ay;
  const double d_dot = (-si * ax + co * ay) / u;
  out.steer_rate_radps = d_dot;
  out.dynamics =
      reference_inverse_dynamics(p, o, ReferenceState{d, u, d_dot}, u_dot, cmd.steer_accel_radps2, external);
  out.solved = std::isfinite(out.dynamics.drive_torque_Nm) && std::isfinite(d_dot);
  return out;
}

}  // namespace trike
