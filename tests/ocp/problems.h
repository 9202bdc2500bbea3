/* The known-optima problems of the collocation regression suite, as harness_setup functions (harness.h), and
 * their exact optima. Each setup adds its phases with N intervals each; ctx is documented per problem and must
 * outlive the ocp (the models are borrowed). Derivations are in problems.c. */
#ifndef TLDR_TESTS_OCP_PROBLEMS_H
#define TLDR_TESTS_OCP_PROBLEMS_H

#include "ocp/ocp.h"

/* Block move: p' = v, v' = a, (0,0) -> (1,0) in T = 1 s, min int a^2: J* = 12.  ctx: toy_double_integrator. */
#define BLOCK_MOVE_J 12.0
tldr_status prob_block_move(tldr_ocp *o, int N, void *ctx, tldr_error *err);

/* The block move plus an objective on, a path bound on and a final bound on the nonlinear output a v
 * (see problems.c): no closed-form optimum; exercises the output rows' derivatives.  ctx: toy_double_integrator. */
tldr_status prob_block_move_pinned(tldr_ocp *o, int N, void *ctx, tldr_error *err);
tldr_status prob_block_move_power(tldr_ocp *o, int N, void *ctx, tldr_error *err);

/* Bryson–Denham: as the block move but x(0) = (0, 1), x(1) = (0, -1), p <= l = 1/9, min 1/2 int a^2:
 * J* = 4 / (9 l) = 4.  ctx: toy_double_integrator. */
#define BRYSON_DENHAM_L (1.0 / 9.0)
#define BRYSON_DENHAM_J (4.0 / (9.0 * BRYSON_DENHAM_L))
tldr_status prob_bryson_denham(tldr_ocp *o, int N, void *ctx, tldr_error *err);

/* Minimum-time double integrator: -2 <= a <= 1, (0,0) -> (300,0), min T: T* = 30 s (switch at 20 s).
 * ctx: toy_double_integrator. */
#define MIN_TIME_DI_T 30.0
tldr_status prob_min_time_di(tldr_ocp *o, int N, void *ctx, tldr_error *err);

/* The same task in two phases with free durations and a state linkage: phase 0 may only accelerate
 * (0 <= a <= 1), phase 1 only brake (-2 <= a <= 0); min T0 + T1: T0* = 20 s, T1* = 10 s.
 * ctx: toy_double_integrator (both phases). */
#define TWO_PHASE_T0 20.0
#define TWO_PHASE_T1 10.0
tldr_status prob_two_phase_min_time(tldr_ocp *o, int N, void *ctx, tldr_error *err);

/* Brachistochrone from rest at the origin to x = y = BRACH_TARGET_M (y downward), g = BRACH_G, min T.
 * ctx: toy_brachistochrone(g = BRACH_G). */
#define BRACH_G 10.0
#define BRACH_TARGET_M 2.0
tldr_status prob_brachistochrone(tldr_ocp *o, int N, void *ctx, tldr_error *err);

/* Cycloid through the origin and (x, y), y > 0 downward, under gravity g: solves
 * (th - sin th) / (1 - cos th) = x / y for th in (0, 2 pi) by bisection to 1e-12, then R = y / (1 - cos th) and
 * t = th sqrt(R / g). Writes th and R when the pointers are non-NULL; returns t [s], or NAN for bad input. */
double cycloid_time(double x_m, double y_m, double g, double *theta_rad, double *radius_m);

/* Ideal pusher rest-to-rest over distance_m: min_time = 1 -> min T with |F| <= force_max_N;
 * min_time = 0 -> min int F^2 dt at fixed T = duration_s. */
typedef struct ideal_push_task {
    const tldr_model *model; /* tldr_ideal_push_create */
    double m_eff_kg;         /* tldr_ideal_push_effective_mass, for the guesses and the reference */
    double distance_m, force_max_N, duration_s;
    int min_time;
} ideal_push_task;
tldr_status prob_ideal_push(tldr_ocp *o, int N, void *ctx, tldr_error *err);

#endif
