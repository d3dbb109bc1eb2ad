#ifndef TRIKE_THESIS_LOOP_C_BASELINE_H
#define TRIKE_THESIS_LOOP_C_BASELINE_H
/* Benchmark-only baseline: one period of the thesis's simulation loop
 * (Appendix D, TRAJ.C) in C, in single precision, with the printed loop's
 * per-period arithmetic. It is the yardstick BM_ThesisLoopC sets beside
 * BM_ThesisLoopStep (model_bench.cpp); nothing else uses it. See the .c file
 * for what it does and what it leaves out. */

#ifdef __cplusplus
extern "C" {
#endif

/* The loop's variables, float as in TRAJ.C (REAL double in the _double
 * variant). World frame (T, Q) for position and velocity, body frame for the
 * accumulated x, y. */
#define THESIS_C_LOOP_FIELDS(REAL)                                                \
  REAL stiffness_N_per_m;          /* K of eq. 4.1 (TRAJ.C kp) */                 \
  REAL damping_Ns_per_m;           /* B of eq. 4.1 (kv) */                        \
  REAL servo_stiffness_Nm_per_rad; /* k_s of the steering servo (ks) */           \
  REAL period_s;                   /* dt */                                       \
  REAL goal_m[2];                  /* R_D */                                      \
  REAL start_m[2];                 /* where the body-frame accumulation starts */ \
  REAL position_m[2];              /* X, Y */                                     \
  REAL velocity_mps[2];            /* V_T, V_Q */                                 \
  REAL body_accumulated_m[2];      /* x, y */                                     \
  REAL heading_rad;                /* theta */                                    \
  REAL steer_rad;                  /* delta */                                    \
  REAL steer_rate_radps;           /* delta-dot */                                \
  REAL drive_torque_Nm;            /* tau_1 of the last period */

struct thesis_c_loop {
  THESIS_C_LOOP_FIELDS(float)
};

/* At rest at start_m, heading heading_rad, steering straight. */
void thesis_c_loop_init(struct thesis_c_loop* loop, float stiffness_N_per_m, float damping_Ns_per_m,
                        float servo_stiffness_Nm_per_rad, float period_s, float start_x_m, float start_y_m,
                        float heading_rad, float goal_x_m, float goal_y_m);

/* One control period: impedance law, Block A, servo, Block B, Block C,
 * wheel rates, Block D, integration. */
void thesis_c_loop_period(struct thesis_c_loop* loop);

/* The same loop, the same source compiled with double variables: what
 * precision alone costs (BM_ThesisLoopCDouble). */
struct thesis_c_loop_double {
  THESIS_C_LOOP_FIELDS(double)
};
void thesis_c_loop_double_init(struct thesis_c_loop_double* loop, double stiffness_N_per_m, double damping_Ns_per_m,
                               double servo_stiffness_Nm_per_rad, double period_s, double start_x_m, double start_y_m,
                               double heading_rad, double goal_x_m, double goal_y_m);
void thesis_c_loop_double_period(struct thesis_c_loop_double* loop);

#ifdef __cplusplus
}
#endif

#endif
