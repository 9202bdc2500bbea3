/* Test helper: a hand-made rod program and its rigid-body plan, for the referee and spread tests.
 *
 * The sphere starts at rest at theta0 on flat ground, rod 0 (phase 0) just behind the contact point. The program:
 *   touch:   rod 0 extends (setpoint accelerating at 1 m/s^2 up to v_touch) until its tip meets the ground (plan at
 *            rest);
 *   push:    rod 0 pushes with the constant force F_push, following the tip-on-ground geometry l = r/cos(zeta) - r,
 *            until zeta = zeta_end (the plan integrates (I_c) theta_dd = lambda r tan(zeta) with
 *            lambda = F / (cos zeta + mu_t sin zeta), I_c the rolling inertia with every rod's mass);
 *   retract: rod 0 retracts (at 1 m/s^2 up to v_retract), the sphere coasts;
 *   hold.
 * Setpoints and plan are tabulated every 1 ms and interpolated linearly. */
#ifndef TLDR_TESTS_SIM_SYNTHETIC_H
#define TLDR_TESTS_SIM_SYNTHETIC_H

#include "sim/sim.h"

#define SYNTH_MAX 20000

typedef struct synth {
    tldr_consistent_params p;
    double theta0, v_touch, F_push, zeta_end, v_retract, t_final;
    /* tables */
    int n;
    double dt;
    double t[SYNTH_MAX], th[SYNTH_MAX], thd[SYNTH_MAX], l[SYNTH_MAX], v[SYNTH_MAX], F[SYNTH_MAX], N[SYNTH_MAX];
    double t_touch, t_push_end; /* phase boundaries of the plan [s] */
} synth;

/* Builds the plan (p is the robot the plan assumes). Returns 0, or -1 if the program does not fit in t_final. */
int synth_build(synth *s);

/* A task for this program: roll from theta0, reach theta_plan(t_final) - margin (not at rest). */
void synth_task(const synth *s, double margin_rad, tldr_sim_task *task);

tldr_status synth_setpoints(void *ctx, double t, tldr_sim_setpoint *sp, tldr_error *err);
tldr_status synth_plan(void *ctx, double t, tldr_sim_plan_point *p, tldr_error *err);

#endif
