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

/* The loop's variables, all float as in TRAJ.C. World frame (T, Q) for
 * position and velocity, body frame for the accumulated x, y. */
struct thesis_c_loop {
  float stiffness_N_per_m;          /* K of eq. 4.1 (TRAJ.C kp) */
  float damping_Ns_per_m;           /* B of eq. 4.1 (kv) */
  float servo_stiffness_Nm_per_rad; /* k_s of the steering servo (ks) */
  float period_s;                   /* dt */
  float goal_m[2];                  /* R_D */
  float start_m[2];                 /* where the body-frame accumulation starts */
  float position_m[2];              /* X, Y */
  float velocity_mps[2];            /* V_T, V_Q */
  float body_accumulated_m[2];      /* x, y */
  float heading_rad;                /* theta */
  float steer_rad;                  /* delta */
  float steer_rate_radps;           /* delta-dot */
  float drive_torque_Nm;            /* tau_1 of the last period */
};

/* At rest at start_m, heading heading_rad, steering straight. */
void thesis_c_loop_init(struct thesis_c_loop* loop, float stiffness_N_per_m, float damping_Ns_per_m,
                        float servo_stiffness_Nm_per_rad, float period_s, float start_x_m, float start_y_m,
                        float heading_rad, float goal_x_m, float goal_y_m);

/* One control period: impedance law, Block A, servo, Block B, Block C,
 * wheel rates, Block D, integration. */
void thesis_c_loop_period(struct thesis_c_loop* loop);

#ifdef __cplusplus
}
#endif

#endif
