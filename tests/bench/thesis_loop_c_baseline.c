/* Benchmark-only baseline of the thesis loop in C (thesis_loop_c_baseline.h).
 *
 * Written for the benchmark from the equations, not taken from the printed
 * listing, but with the printed loop's arithmetic per period, so that its
 * cost is the cost of Appendix D compiled as printed:
 *   - every loop variable is a float (double in the _double variant: the
 *     same source compiled with THESIS_C_LOOP_DOUBLE); the robot's constants are double
 *     literals, as TRAJ.C's #defines are, so C's usual conversions apply
 *     where they meet (the Q constants of Blocks B and C fold at compile time);
 *   - sin, cos, atan2 and sqrt are the double functions of <math.h>, called
 *     on floats, as printed;
 *   - the period does what TRAJ.C's loop body does, in its order: impedance
 *     law (eq. 4.1), world to body, Block A (eqs. 3.34-3.38), the PD steering
 *     servo, Block B (eq. 3.56 by Gaussian elimination with partial pivoting
 *     on the 5 x 6 augmented matrix, then eqs. 3.57, 3.58), Block C (eqs.
 *     3.46-3.54), omega_i += omega-dot_i dt, Block D, v += a dt, the
 *     body-frame accumulation x, y and the rotation back to the world;
 *   - Block B, C and D each take sin and cos of delta, and the heading's are
 *     taken at both ends of the period, as printed.
 * Left out: the file output every 20th period, and two results the printed
 * loop computes and never reads (Block A's sin and cos of delta_r, and the
 * world-frame acceleration after the step, recomputed before it is used).
 * Row 5 of eq. 3.56 carries q4 cos - q1 sin, as Appendix B and INVDYN.C do
 * (src/model/ERRATA.md, E3), and G_y1's F_x3 term -q27 (q1 sin - q11 cos) (E4). */

#include "thesis_loop_c_baseline.h"

#include <math.h>

/* real is float; compiled with THESIS_C_LOOP_DOUBLE, the same source gives
 * the double-precision variant (thesis_c_loop_double_*). */
#ifdef THESIS_C_LOOP_DOUBLE
typedef double real;
typedef struct thesis_c_loop_double loop_state;
#define REAL_ABS fabs
#define LOOP_INIT thesis_c_loop_double_init
#define LOOP_PERIOD thesis_c_loop_double_period
#else
typedef float real;
typedef struct thesis_c_loop loop_state;
#define REAL_ABS fabsf
#define LOOP_INIT thesis_c_loop_init
#define LOOP_PERIOD thesis_c_loop_period
#endif

/* The robot of TRAJ.C (src/model/tricycle_params.hpp has the same values). */
#define TRACK_M 0.3                                                                /* l */
#define WHEELBASE_M 0.4                                                            /* b */
#define REAR_TO_CM_M (WHEELBASE_M * (2.0 / 3.0))                                   /* c */
#define CM_TO_FRONT_M (WHEELBASE_M - REAR_TO_CM_M)                                 /* b - c */
#define FRONT_RADIUS_M 0.07                                                        /* r_w1 */
#define REAR_RADIUS_M 0.1                                                          /* r_w2 = r_w3 */
#define FRAME_MASS_KG 20.0                                                         /* m (TRAJ.C's M) */
#define FRONT_MASS_KG 0.6                                                          /* m_w1 */
#define REAR_MASS_KG 0.8                                                           /* m_w2 = m_w3 */
#define FRAME_YAW_INERTIA (0.5 * FRAME_MASS_KG * CM_TO_FRONT_M * CM_TO_FRONT_M)    /* I_cm */
#define FRONT_SPIN_INERTIA (0.5 * FRONT_MASS_KG * FRONT_RADIUS_M * FRONT_RADIUS_M) /* I_w1 */
#define REAR_SPIN_INERTIA (0.5 * REAR_MASS_KG * REAR_RADIUS_M * REAR_RADIUS_M)     /* I_w2 */
#define STEER_INERTIA (0.3333 * FRONT_MASS_KG * FRONT_RADIUS_M * FRONT_RADIUS_M)   /* J_w1 */

void LOOP_INIT(loop_state* loop, real stiffness_N_per_m, real damping_Ns_per_m, real servo_stiffness_Nm_per_rad,
               real period_s, real start_x_m, real start_y_m, real heading_rad, real goal_x_m, real goal_y_m) {
  loop->stiffness_N_per_m = stiffness_N_per_m;
  loop->damping_Ns_per_m = damping_Ns_per_m;
  loop->servo_stiffness_Nm_per_rad = servo_stiffness_Nm_per_rad;
  loop->period_s = period_s;
  loop->goal_m[0] = goal_x_m;
  loop->goal_m[1] = goal_y_m;
  loop->start_m[0] = loop->position_m[0] = start_x_m;
  loop->start_m[1] = loop->position_m[1] = start_y_m;
  loop->velocity_mps[0] = loop->velocity_mps[1] = 0.0f;
  loop->body_accumulated_m[0] = loop->body_accumulated_m[1] = 0.0f;
  loop->heading_rad = heading_rad;
  loop->steer_rad = 0.0f;
  loop->steer_rate_radps = 0.0f;
  loop->drive_torque_Nm = 0.0f;
}

/* Block A: wheel rates and steering command for a body-frame velocity. */
struct wheel_command {
  real omega[3]; /* front, left rear, right rear, rad/s */
  real yaw_rate_radps;
  real steer_cmd_rad;
};

static struct wheel_command block_a(real vx, real vy) {
  struct wheel_command k;
  k.yaw_rate_radps = vy / REAR_TO_CM_M;                                 /* 3.37 */
  k.omega[1] = (vx - 0.5 * TRACK_M * k.yaw_rate_radps) / REAR_RADIUS_M; /* 3.35 */
  const real front_lateral = vy + CM_TO_FRONT_M * k.yaw_rate_radps;
  k.omega[0] = sqrt(vx * vx + front_lateral * front_lateral) / FRONT_RADIUS_M;                             /* 3.38 */
  k.omega[2] = (vx + 0.5 * TRACK_M * k.yaw_rate_radps) / REAR_RADIUS_M;                                    /* 3.36 */
  k.steer_cmd_rad = (vx == 0.0f && vy == 0.0f) ? 0.0f : (real)atan2(vy * WHEELBASE_M, vx * REAR_TO_CM_M);  /* 3.34 */
  return k;
}

/* Block B's results: forces on the wheels and the drive torque. */
struct wheel_loads {
  real reaction[6]; /* F_x1, F_y1, F_x2, F_y2, F_x3, F_y3 */
  real friction[6]; /* G_x1, G_y1, G_x2, G_y2, G_x3, G_y3 */
  real drive_torque_Nm;
};

/* Solves the n = 5 system held in the augmented m[5][6] in place (the
 * solution ends in column 5); returns 0 when a pivot vanishes. */
static int solve_augmented_5(real m[5][6]) {
  for (int col = 0; col < 4; ++col) {
    int best = col;
    real best_abs = REAL_ABS(m[col][col]);
    for (int row = col + 1; row < 5; ++row)
      if (REAL_ABS(m[row][col]) > best_abs) best_abs = REAL_ABS(m[row][col]), best = row;
    if (!(best_abs > 0.0f)) return 0;
    if (best != col)
      for (int k = col; k < 6; ++k) {
        const real t = m[col][k];
        m[col][k] = m[best][k];
        m[best][k] = t;
      }
    for (int row = col + 1; row < 5; ++row) {
      const real factor = m[row][col] / m[col][col];
      m[row][col] = 0.0f;
      for (int k = col + 1; k < 6; ++k) m[row][k] -= m[col][k] * factor;
    }
  }
  if (m[4][4] == 0.0f) return 0;
  m[4][5] /= m[4][4];
  for (int row = 3; row >= 0; --row) {
    real acc = 0.0f;
    for (int k = row + 1; k < 5; ++k) acc += m[row][k] * m[k][5];
    m[row][5] = (m[row][5] - acc) / m[row][row];
  }
  return 1;
}

static struct wheel_loads block_b(real ax, real ay, real omega2, real yaw_rate, real steer) {
  const real s = sin(steer), c = cos(steer);
  /* Appendix B's q-constants (real, as the listing stores them). */
  const real q1 = 1.0 / FRAME_MASS_KG;
  const real q2 = REAR_TO_CM_M * TRACK_M / (2.0 * FRAME_YAW_INERTIA);
  const real q3 = TRACK_M * TRACK_M / (4.0 * FRAME_YAW_INERTIA);
  const real q4 = CM_TO_FRONT_M * TRACK_M / (2.0 * FRAME_YAW_INERTIA);
  const real q5 = REAR_TO_CM_M * REAR_TO_CM_M / FRAME_YAW_INERTIA;
  const real q6 = q2;
  const real q7 = REAR_RADIUS_M * REAR_RADIUS_M / (REAR_SPIN_INERTIA + REAR_MASS_KG * REAR_RADIUS_M * REAR_RADIUS_M);
  const real q8 = q1 + q7;
  const real q9 = REAR_TO_CM_M * CM_TO_FRONT_M / FRAME_YAW_INERTIA;
  const real q10 = q1 - q9;
  const real q11 = TRACK_M * CM_TO_FRONT_M / (2.0 * FRAME_YAW_INERTIA);
  const real q12 = CM_TO_FRONT_M * CM_TO_FRONT_M / FRAME_YAW_INERTIA;
  const real front_den = FRONT_SPIN_INERTIA + FRONT_MASS_KG * FRONT_RADIUS_M * FRONT_RADIUS_M;
  const real q13 = FRONT_RADIUS_M * FRONT_RADIUS_M / front_den;
  const real q14 = q13 / FRONT_RADIUS_M;
  const real q15 = FRONT_MASS_KG * FRONT_RADIUS_M / front_den;
  const real q16 = REAR_SPIN_INERTIA / (REAR_SPIN_INERTIA + REAR_MASS_KG * REAR_RADIUS_M * REAR_RADIUS_M);
  const real q18 = FRONT_SPIN_INERTIA / front_den;
  const real q26 = REAR_MASS_KG * REAR_RADIUS_M / REAR_RADIUS_M;
  const real q27 = FRONT_MASS_KG * FRONT_RADIUS_M / FRONT_RADIUS_M;
  const real q28 = q15 / q14;
  const real w2 = yaw_rate * yaw_rate;

  /* Eq. 3.56: unknowns F_x1, F_y1, F_x2, F_y2 (= F_y3), F_x3. */
  real m[5][6] = {
      {c, -s, 1.0f, 0.0f, 1.0f, FRAME_MASS_KG * ax},
      {s, c, 0.0f, 2.0f, 0.0f, FRAME_MASS_KG * ay},
      {q1 * c - q4 * s, -q1 * s - q4 * c, q3 + q8, 2 * q2, q1 - q3, -REAR_TO_CM_M * w2},
      {q10 * s, q10 * c, q6, 2 * (q1 + q5), -q6, REAR_RADIUS_M * omega2 * yaw_rate + (TRACK_M / 2.0) * w2},
      {q1 * c + q4 * s, q4 * c - q1 * s, q1 - q3, -2 * q2, q8 + q3, -REAR_TO_CM_M * w2},
  };
  struct wheel_loads out = {{0}, {0}, 0.0f};
  if (!solve_augmented_5(m)) return out;
  const real fx1 = m[0][5], fy1 = m[1][5], fx2 = m[2][5], fy2 = m[3][5], fx3 = m[4][5];
  out.reaction[0] = fx1, out.reaction[1] = fy1, out.reaction[2] = fx2;
  out.reaction[3] = fy2, out.reaction[4] = fx3, out.reaction[5] = fy2; /* 3.55 */

  /* Eq. 3.58. */
  out.friction[0] = (q28 * (q1 + q13 + q12 * s * s) + q18) * fx1 + q28 * q12 * s * c * fy1 +
                    q28 * (q1 * c - q11 * s) * fx2 + 2.0 * q28 * q10 * s * fy2 + q28 * (q1 * c + q11 * s) * fx3 -
                    q28 * CM_TO_FRONT_M * w2 * c;
  out.friction[1] = q27 * (q12 * s * c) * fx1 + (1 + q1 * q27 + q27 * q12 * c * c) * fy1 -
                    q27 * (q1 * s + q11 * c) * fx2 + 2.0 * q27 * q10 * c * fy2 - q27 * (q1 * s - q11 * c) * fx3 +
                    q27 * CM_TO_FRONT_M * s * w2;
  out.friction[2] = q16 * fx2;
  out.friction[3] = fy2 + q26 * REAR_RADIUS_M * omega2 * yaw_rate;
  out.friction[4] = q16 * fx3;
  out.friction[5] = fy2 + q26 * REAR_RADIUS_M * omega2 * yaw_rate + REAR_MASS_KG * TRACK_M * w2;
  /* Eq. 3.57. */
  out.drive_torque_Nm = ((q1 + q13 + q12 * s * s) * fx1 + (q12 * c * s) * fy1 + (q1 * c - q11 * s) * fx2 +
                         2.0 * q10 * s * fy2 + (q1 * c + q11 * s) * fx3 - CM_TO_FRONT_M * c * w2) /
                        q14;
  return out;
}

/* Block C's results. */
struct frame_accel {
  real accel[2];  /* a_x, a_y, body frame */
  real yaw_accel; /* theta-ddot, eq. 3.48 */
  real wheel_accel[3];
};

static struct frame_accel block_c(const struct wheel_loads* f, real steer) {
  const real q1 = 1.0 / FRAME_MASS_KG;
  const real s = sin(steer), c = cos(steer);
  const real fx1 = f->reaction[0], fy1 = f->reaction[1], fx2 = f->reaction[2], fy2 = f->reaction[3];
  const real fx3 = f->reaction[4], fy3 = f->reaction[5];
  struct frame_accel a;
  a.accel[0] = q1 * fx2 + q1 * fx3 + q1 * fx1 * c - q1 * fy1 * s; /* 3.46 */
  a.accel[1] = 2.0 * q1 * fy2 + q1 * fx1 * s + q1 * fy1 * c;      /* 3.47 */
  a.yaw_accel = (1.0 / FRAME_YAW_INERTIA) * (CM_TO_FRONT_M * fx1 * s + CM_TO_FRONT_M * fy1 * c - 0.5 * TRACK_M * fx2 +
                                             0.5 * TRACK_M * fx3 - REAR_TO_CM_M * fy2 - REAR_TO_CM_M * fy3);
  a.wheel_accel[0] = (f->drive_torque_Nm - f->friction[0] * FRONT_RADIUS_M) / FRONT_SPIN_INERTIA; /* 3.51 */
  a.wheel_accel[1] = (-f->friction[2] * REAR_RADIUS_M) / REAR_SPIN_INERTIA;                       /* 3.54 */
  a.wheel_accel[2] = (-f->friction[4] * REAR_RADIUS_M) / REAR_SPIN_INERTIA;
  return a;
}

void LOOP_PERIOD(loop_state* loop) {
  const real dt = loop->period_s;
  /* Impedance law, target velocity zero (eq. 4.1 as TRAJ.C writes it). */
  const real accel_world_x = (loop->stiffness_N_per_m / FRAME_MASS_KG) * (loop->goal_m[0] - loop->position_m[0]) +
                             (loop->damping_Ns_per_m / FRAME_MASS_KG) * (0.0f - loop->velocity_mps[0]);
  const real accel_world_y = (loop->stiffness_N_per_m / FRAME_MASS_KG) * (loop->goal_m[1] - loop->position_m[1]) +
                             (loop->damping_Ns_per_m / FRAME_MASS_KG) * (0.0f - loop->velocity_mps[1]);
  const real th = loop->heading_rad;
  real vx = loop->velocity_mps[0] * cos(th) + loop->velocity_mps[1] * sin(th);
  real vy = loop->velocity_mps[1] * cos(th) - loop->velocity_mps[0] * sin(th);
  const real ax_cmd = accel_world_x * cos(th) + accel_world_y * sin(th);
  const real ay_cmd = accel_world_y * cos(th) - accel_world_x * sin(th);

  const struct wheel_command k = block_a(vx, vy);

  /* PD steering servo, b_s = 5 sqrt(k_s J_w1). */
  const real ks = loop->servo_stiffness_Nm_per_rad;
  const real bs = 5. * sqrt(ks * STEER_INERTIA);
  const real steer_accel =
      (ks / STEER_INERTIA) * (k.steer_cmd_rad - loop->steer_rad) - (bs / STEER_INERTIA) * loop->steer_rate_radps;
  loop->steer_rate_radps = loop->steer_rate_radps + steer_accel * dt;
  loop->steer_rad = loop->steer_rad + loop->steer_rate_radps * dt + 0.5 * steer_accel * dt * dt;
  const real steer = loop->steer_rad;

  const struct wheel_loads loads = block_b(ax_cmd, ay_cmd, k.omega[1], k.yaw_rate_radps, steer);
  loop->drive_torque_Nm = loads.drive_torque_Nm;
  const struct frame_accel acc = block_c(&loads, steer);
  real omega[3];
  for (int i = 0; i < 3; ++i) omega[i] = k.omega[i] + acc.wheel_accel[i] * dt;

  /* Block D: yaw rate from the rear wheels, velocity from the front one;
   * the yaw acceleration from the rear axle's lateral constraint. */
  const real yaw_rate = (REAR_RADIUS_M * omega[2] - REAR_RADIUS_M * omega[1]) / TRACK_M;
  const real yaw_accel =
      (acc.accel[1] - 0.5 * TRACK_M * yaw_rate * yaw_rate - REAR_RADIUS_M * omega[1] * yaw_rate) / REAR_TO_CM_M;
  const real sd = sin(steer), cd = cos(steer);
  vx = FRONT_RADIUS_M * omega[0] * cd;
  vy = FRONT_RADIUS_M * omega[0] * sd - CM_TO_FRONT_M * yaw_rate;

  /* Integration, then back to the world frame with the new heading. */
  vx = vx + acc.accel[0] * dt;
  vy = vy + acc.accel[1] * dt;
  loop->body_accumulated_m[0] = loop->body_accumulated_m[0] + vx * dt + 0.5 * acc.accel[0] * dt * dt;
  loop->body_accumulated_m[1] = loop->body_accumulated_m[1] + vy * dt + 0.5 * acc.accel[1] * dt * dt;
  loop->heading_rad = loop->heading_rad + yaw_rate * dt + 0.5 * yaw_accel * dt * dt;
  const real thn = loop->heading_rad;
  loop->velocity_mps[0] = vx * cos(thn) - vy * sin(thn);
  loop->velocity_mps[1] = vx * sin(thn) + vy * cos(thn);
  const real x = loop->body_accumulated_m[0], y = loop->body_accumulated_m[1];
  loop->position_m[0] = x * cos(thn) - y * sin(thn) + loop->start_m[0];
  loop->position_m[1] = x * sin(thn) + y * cos(thn) + loop->start_m[1];
}
