#include "model/thesis_dynamics.hpp"

#include <Eigen/LU>
#include <cmath>

namespace trike {

// The q's written with the six reciprocals the definitions share, so that
// they cost six divisions instead of twenty.
ThesisQ::ThesisQ(const TricycleParams& p) {
  const double b_c = p.cm_to_front_m(), c = p.rear_axle_to_cm_m, half_l = 0.5 * p.track_width_m;
  const double r1 = p.front_wheel_radius_m, r2 = p.rear_wheel_radius_m;
  const double mw1 = p.front_wheel_mass_kg, mw2 = p.rear_wheel_mass_kg;
  const double Iw1 = p.I_w1(), Iw2 = p.I_w2();
  const double inv_I = 1.0 / p.I_cm();
  const double inv_front = 1.0 / (Iw1 + mw1 * r1 * r1), inv_rear = 1.0 / (Iw2 + mw2 * r2 * r2);
  q1 = 1.0 / p.frame_mass_kg;
  q2 = c * half_l * inv_I;       // c l / (2 I_cm)
  q3 = half_l * half_l * inv_I;  // (l/2)^2 / I_cm
  q4 = b_c * half_l * inv_I;     // (b-c) (l/2) / I_cm
  q5 = c * c * inv_I;
  q6 = q2;
  q7 = r2 * r2 * inv_rear;
  q8 = q1 + q7;
  q9 = c * b_c * inv_I;
  q10 = q1 - q9;
  q11 = q4;  // (b-c) (l/2) / I_cm, printed twice
  q12 = b_c * b_c * inv_I;
  q13 = r1 * r1 * inv_front;
  q14 = r1 * inv_front;  // q13 / r_w1
  q16 = Iw2 * inv_rear;
  q18 = Iw1 * inv_front;
  q26 = mw2;  // q17 / r_w2 = m_w2 r_w2 / r_w2
  q27 = mw1;  // q19 / r_w1
  q28 = mw1;  // q15 / q14 = (m_w1 r_w1 / D) / (r_w1 / D)
}

ThesisDynamics::ThesisDynamics(const TricycleParams& p)
    : p_(p), q_(p), I_cm_(p.I_cm()), I_w1_(p.I_w1()), I_w2_(p.I_w2()) {}

ThesisBlockBSystem ThesisDynamics::block_b_system(double omega2, double w, const SinCos& steer) const {
  const ThesisQ& q = q_;
  const double s = steer.sin, co = steer.cos;
  const double c = p_.rear_axle_to_cm_m, l = p_.track_width_m, r2 = p_.rear_wheel_radius_m;
  const double w2 = w * w;

  // Eq. 3.56, unknowns (F_x1, F_y1, F_x2, F_y2 = F_y3, F_x3). Rows: frame x and
  // y (3.46, 3.47 with 3.55); rolling of rear wheel 2; lateral no-slip of the
  // rear axle; rolling of rear wheel 3. Row 5, column 2 is q4 cos - q1 sin as
  // in Appendix B and INVDYN.C; eq. 3.56 prints -q1 sin - q4 cos (ERRATA E3).
  // Rows 1 and 2 are (cos, -sin, 1, 0, 1) and (sin, cos, 0, 2, 0), right-hand
  // side m a; rows 3-5 do not depend on a.
  Eigen::Matrix<double, 3, 5> A;
  A << q.q1 * co - q.q4 * s, -q.q1 * s - q.q4 * co, q.q3 + q.q8, 2.0 * q.q2, q.q1 - q.q3,  //
      q.q10 * s, q.q10 * co, q.q6, 2.0 * (q.q1 + q.q5), -q.q6,                             //
      q.q1 * co + q.q4 * s, q.q4 * co - q.q1 * s, q.q1 - q.q3, -2.0 * q.q2, q.q3 + q.q8;

  // Rows 1 and 2 give F_x3 and F_y2 in terms of the others,
  //   F_x3 = m a_x - cos F_x1 + sin F_y1 - F_x2,  F_y2 = (m a_y - sin F_x1 - cos F_y1) / 2,
  // which leaves a 3x3 system in (F_x1, F_y1, F_x2), solved by Cramer's rule
  // (block_b): the same solution as eliminating the 5x5 (INVDYN.C), at a
  // fifth of the cost of a pivoted LU. Singular, or so ill-conditioned that
  // the forces lose more than ten of sixteen digits (the system tends to
  // singular as c -> 0 or I_cm -> inf, where the solve returned torques of
  // 1e9 N m that looked like data): |det| of the reduced system against the
  // product of the norms of rows 3-5 as printed (Hadamard's bound; measured
  // against the printed rows so that cancellation in the elimination counts
  // too) below 1e-10. For the shipped robot it is >= 0.35 over every delta.
  ThesisBlockBSystem sys;
  sys.steer = steer;
  sys.omega2_radps = omega2;
  sys.yaw_rate_radps = w;
  sys.rhs_free << -c * w2, r2 * omega2 * w + (l / 2.0) * w2, -c * w2;
  for (int row = 0; row < 3; ++row) {
    const double y2 = A(row, 3) / 2.0, x3 = A(row, 4);  // coefficients of the eliminated F_y2, F_x3
    sys.eliminated_y2(row) = y2;
    sys.eliminated_x3(row) = x3;
    sys.reduced(row, 0) = A(row, 0) - y2 * s - x3 * co;
    sys.reduced(row, 1) = A(row, 1) - y2 * co + x3 * s;
    sys.reduced(row, 2) = A(row, 2) - x3;
  }
  // The determinant expanded along row 1, as Eigen's 3x3 determinant does,
  // keeping the 2x2 minors of rows 2 and 3: Cramer's rule in block_b replaces
  // one column at a time and reuses the minor without it.
  const Eigen::Matrix3d& R = sys.reduced;
  sys.minors << R(1, 1) * R(2, 2) - R(1, 2) * R(2, 1),  // columns 2, 3
      R(1, 0) * R(2, 2) - R(1, 2) * R(2, 0),            // columns 1, 3
      R(1, 0) * R(2, 1) - R(1, 1) * R(2, 0);            // columns 1, 2
  sys.det = R(0, 0) * sys.minors(0) - R(0, 1) * sys.minors(1) + R(0, 2) * sys.minors(2);
  const double row_norms = A.row(0).norm() * A.row(1).norm() * A.row(2).norm();  // rows before elimination
  constexpr double kMinHadamardRatio = 1e-10;
  sys.conditioned = std::abs(sys.det) >= kMinHadamardRatio * row_norms;
  return sys;
}

ThesisInverseDynamicsOutput ThesisDynamics::block_b(const ThesisBlockBSystem& sys, const Vec2& accel_body_mps2,
                                                    const ExternalForce& external) const {
  const ThesisQ& q = q_;
  const double s = sys.steer.sin, co = sys.steer.cos;
  const double m = p_.frame_mass_kg, l = p_.track_width_m, b_c = p_.cm_to_front_m();
  const double r2 = p_.rear_wheel_radius_m;
  const double w = sys.yaw_rate_radps, w2 = w * w, omega2 = sys.omega2_radps;

  Eigen::Matrix<double, 5, 1> rhs;
  rhs << m * accel_body_mps2.x(), m * accel_body_mps2.y(), sys.rhs_free(0), sys.rhs_free(1), sys.rhs_free(2);
  // F_ext: rows 1 and 2 as Appendix B prints them (m a + F_ext (cos, sin)
  // alpha). Rows 3-5 are printed "for F_ext = 0" (ERRATA E13): there F_x1 and
  // F_y1 reach the constraints only through the frame's accelerations, as a
  // body-frame force (cos, sin; -sin, cos) delta at the tip, with coefficients
  // (q1, -q4), (0, q10), (q1, q4) for its body x and y components; -F_ext at
  // the same point enters with the same coefficients, moved to the right.
  const bool contact = external.force_N != 0.0;  // free motion stays bit for bit what it was
  const double F_ext = external.force_N;
  double ca = 1.0, sa = 0.0;
  if (contact) {
    ca = std::cos(external.angle_rad), sa = std::sin(external.angle_rad);
    rhs(0) += F_ext * ca;
    rhs(1) += F_ext * sa;
    rhs(2) += F_ext * (q.q1 * ca - q.q4 * sa);
    rhs(3) += F_ext * q.q10 * sa;
    rhs(4) += F_ext * (q.q1 * ca + q.q4 * sa);
  }

  ThesisInverseDynamicsOutput out;
  if (!sys.conditioned) return out;  // solved = false (block_b_system)
  Eigen::Vector3d r3;
  for (int row = 0; row < 3; ++row)
    r3(row) = rhs(row + 2) - sys.eliminated_y2(row) * rhs(1) - sys.eliminated_x3(row) * rhs(0);
  // Cramer's rule: column k replaced by r3, each determinant expanded as the
  // system's (block_b_system).
  const Eigen::Matrix3d& R = sys.reduced;
  const Eigen::Vector3d& M = sys.minors;
  Eigen::Vector3d x;
  x(0) =
      (r3(0) * M(0) - R(0, 1) * (r3(1) * R(2, 2) - R(1, 2) * r3(2)) + R(0, 2) * (r3(1) * R(2, 1) - R(1, 1) * r3(2))) /
      sys.det;
  x(1) =
      (R(0, 0) * (r3(1) * R(2, 2) - R(1, 2) * r3(2)) - r3(0) * M(1) + R(0, 2) * (R(1, 0) * r3(2) - r3(1) * R(2, 0))) /
      sys.det;
  x(2) =
      (R(0, 0) * (R(1, 1) * r3(2) - r3(1) * R(2, 1)) - R(0, 1) * (R(1, 0) * r3(2) - r3(1) * R(2, 0)) + r3(0) * M(2)) /
      sys.det;
  Eigen::Matrix<double, 5, 1> f;
  f(0) = x(0);
  f(1) = x(1);
  f(2) = x(2);
  f(3) = (rhs(1) - s * x(0) - co * x(1)) / 2.0;
  f(4) = rhs(0) - co * x(0) + s * x(1) - x(2);
  const double Fx1 = f(0), Fy1 = f(1), Fx2 = f(2), Fy2 = f(3), Fx3 = f(4), Fy3 = Fy2;  // eq. 3.55
  out.solved = f.allFinite();

  // Eq. 3.57.
  double tau_numerator = (q.q1 + q.q13 + q.q12 * s * s) * Fx1 + (q.q12 * s * co) * Fy1 +
                         (q.q1 * co - q.q11 * s) * Fx2 + 2.0 * q.q10 * s * Fy2 + (q.q1 * co + q.q11 * s) * Fx3 -
                         b_c * co * w2;
  // The numerator is the tip's acceleration along the wheel, q1 (X cos + Y
  // sin) + q12 Y sin for a body-frame force (X, Y) at the tip, plus the
  // wheel's own terms; F_ext is X = -F_ext cos alpha, Y = -F_ext sin alpha.
  if (contact) tau_numerator -= F_ext * (q.q1 * co * ca + (q.q1 + q.q12) * s * sa);
  out.drive_torque_Nm = tau_numerator / q.q14;

  // Eq. 3.58. The F_x3 term of G_y1 is -q27 (q1 sin - q11 cos) as in
  // INVDYN.C; eqs. 3.58 and Appendix B print "+ q11 cos" (ERRATA E4).
  // G_x1 = q28 (numerator of 3.57) + q18 F_x1, term by term as printed.
  const double Gx1 = q.q28 * tau_numerator + q.q18 * Fx1;
  double Gy1 = q.q27 * q.q12 * s * co * Fx1 + (1.0 + q.q1 * q.q27 + q.q12 * q.q27 * co * co) * Fy1 -
               q.q27 * (q.q1 * s + q.q11 * co) * Fx2 + 2.0 * q.q27 * q.q10 * co * Fy2 -
               q.q27 * (q.q1 * s - q.q11 * co) * Fx3 + q.q27 * b_c * w2 * s;
  // G_y1 = F_y1 + m_w1 (the tip's acceleration across the wheel); F_ext's
  // part of it by the same expansion as tau_1's (ERRATA E13). G_x1 carries
  // it through tau_numerator.
  if (contact) Gy1 += q.q27 * F_ext * (q.q1 * s * ca - (q.q1 + q.q12) * co * sa);
  const double Gx2 = q.q16 * Fx2;
  const double Gy2 = Fy2 + q.q26 * r2 * omega2 * w;
  const double Gx3 = q.q16 * Fx3;
  const double Gy3 = Fy3 + q.q26 * r2 * omega2 * w + p_.rear_wheel_mass_kg * l * w2;

  out.forces.reaction_N = {Vec2(Fx1, Fy1), Vec2(Fx2, Fy2), Vec2(Fx3, Fy3)};
  out.forces.friction_N = {Vec2(Gx1, Gy1), Vec2(Gx2, Gy2), Vec2(Gx3, Gy3)};
  out.solved = out.solved && std::isfinite(out.drive_torque_Nm);
  return out;
}

ThesisAccelerations ThesisDynamics::block_c(double drive_torque_Nm, const WheelForces& f, const SinCos& steer,
                                            const ExternalForce& external) const {
  const double s = steer.sin, co = steer.cos;
  const double m = p_.frame_mass_kg, c = p_.rear_axle_to_cm_m, half_l = p_.half_track_m(), b_c = p_.cm_to_front_m();
  const Vec2 F1 = f.reaction_N[0], F2 = f.reaction_N[1], F3 = f.reaction_N[2];
  double front_x_body = F1.x() * co - F1.y() * s;  // front reaction in the body frame
  double front_y_body = F1.x() * s + F1.y() * co;
  // Appendix B, Block C: "- F_ext cos alpha" in a_x, "- F_ext sin alpha" in
  // a_y and in the tip's moment arm (b-c) of theta-ddot; F_ext acts where the
  // front reaction does, so it joins it.
  if (external.force_N != 0.0) {
    front_x_body -= external.force_N * std::cos(external.angle_rad);
    front_y_body -= external.force_N * std::sin(external.angle_rad);
  }
  ThesisAccelerations a;
  a.accel_body_mps2 = Vec2((F2.x() + F3.x() + front_x_body) / m,   // eq. 3.46
                           (F2.y() + F3.y() + front_y_body) / m);  // eq. 3.47
  // Eq. 3.48 with the moment signs of Appendix B (ERRATA E2).
  a.yaw_accel_radps2 = (b_c * front_y_body - half_l * F2.x() + half_l * F3.x() - c * (F2.y() + F3.y())) / I_cm_;
  a.wheel_accel_radps2 = {(drive_torque_Nm - f.friction_N[0].x() * p_.front_wheel_radius_m) / I_w1_,  // eq. 3.51
                          -f.friction_N[1].x() * p_.rear_wheel_radius_m / I_w2_,                      // eq. 3.54
                          -f.friction_N[2].x() * p_.rear_wheel_radius_m / I_w2_};
  return a;
}

ThesisInverseDynamicsOutput thesis_inverse_dynamics(const TricycleParams& p, const ThesisInverseDynamicsInput& in,
                                                    const ExternalForce& external) {
  const ThesisDynamics dynamics(p);
  return dynamics.block_b(dynamics.block_b_system(in.omega2_radps, in.yaw_rate_radps, SinCos(in.steer_rad)),
                          in.accel_body_mps2, external);
}

ThesisAccelerations thesis_forward_dynamics(const TricycleParams& p, double drive_torque_Nm, const WheelForces& f,
                                            double steer_rad, const ExternalForce& external) {
  return ThesisDynamics(p).block_c(drive_torque_Nm, f, SinCos(steer_rad), external);
}

}  // namespace trike
