/* Shared driver for the known-optima suite: build an ocp for one (problem, transcription, N), solve it with Ipopt,
 * extract the solution, and run convergence studies over a halving sequence of mesh sizes.
 * Diagnostics go through tap_diag only (the callers are TAP programs). */
#ifndef TLDR_TESTS_OCP_HARNESS_H
#define TLDR_TESTS_OCP_HARNESS_H

#include "ocp/ocp.h"
#include "solver/solver.h"

/* Adds the phases (each with N intervals), their bounds, objective and links to a fresh ocp. */
typedef tldr_status (*harness_setup)(tldr_ocp *o, int N, void *ctx, tldr_error *err);

typedef struct harness_run {
    int ok;             /* build, solve (SOLVED, not merely acceptable) and extract all succeeded */
    double objective;   /* Ipopt's final objective (unscaled) */
    int iterations;
    double solve_s;     /* Ipopt wall time [s] */
    int deriv_errors;   /* errors reported by Ipopt's derivative checker; -1 when not run */
    tldr_solution sol;  /* valid when ok; release with harness_run_free */
    tldr_error err;
} harness_run;

const char *harness_tr_name(tldr_transcription tr);

/* Solves one instance. derivative_test = 1 also runs Ipopt's second-order derivative test at the start point.
 * Returns r->ok. On failure the reason is in r->err and has been printed with tap_diag. */
int harness_solve(harness_setup setup, void *ctx, tldr_transcription tr, int N, int derivative_test, harness_run *r);
void harness_run_free(harness_run *r);

/* Ipopt's bound_relax_factor (default 1e-8, not changed by src/solver/): before the solve every finite bound b of a
 * variable that is not fixed is loosened by 1e-8 * max(1, |b|), in unscaled units. Where a bound is active the
 * NLP's optimum therefore moves by dJ_opt/db * 1e-8 * max(1, |b|); the tests that reach the exact discrete optimum
 * compare against the optimum of the relaxed problem. */
#define HARNESS_BOUND_RELAX 1e-8

enum { HARNESS_MAX_STUDY = 8 };

/* A convergence study: err[i] = |objective(N[i]) - exact|, order[i] = log2(err[i-1] / err[i]) (i >= 1; the N are
 * expected to double). all_ok = every solve converged. */
typedef struct harness_study {
    int count;
    int N[HARNESS_MAX_STUDY];
    double objective[HARNESS_MAX_STUDY], err[HARNESS_MAX_STUDY], order[HARNESS_MAX_STUDY];
    int iterations[HARNESS_MAX_STUDY];
    double solve_s[HARNESS_MAX_STUDY];
    int all_ok;
    double wall_s; /* whole study, including build and extract */
} harness_study;

/* Runs the study and prints one tap_diag line per N (objective, error, order, iterations, time). */
void harness_study_run(harness_setup setup, void *ctx, tldr_transcription tr, const int *N, int count, double exact,
                       const char *label, harness_study *out);

/* Smallest order over the study (orders 1..count-1); NAN when count < 2 or an error was exactly 0. */
double harness_min_order(const harness_study *s);

/* 1 when err strictly decreases along the study. */
int harness_err_decreasing(const harness_study *s);

/* Monotonic wall clock [s]. */
double harness_now_s(void);

#endif
