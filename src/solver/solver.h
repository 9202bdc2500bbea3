/* Ipopt glue (the only file that includes Ipopt): settings with defaults, one solve verb, status -> message.
 *
 * Ipopt is not thread-safe (MUMPS): never call tldr_solver_solve from two threads of one process at once. */
#ifndef TLDR_SOLVER_SOLVER_H
#define TLDR_SOLVER_SOLVER_H

#include <stdio.h>

#include "nlp/nlp.h"

typedef struct tldr_solver_settings {
    double tol;             /* Ipopt tol (scaled NLP), default 1e-9 */
    double acceptable_tol;  /* Ipopt acceptable_tol, default 1e-6 */
    int max_iter;           /* default 3000 */
    double max_cpu_time_s;  /* default 600 s */
    int print_level;        /* Ipopt console print level 0..12, default 0 (silent) */
    int limited_memory;     /* 1: hessian_approximation limited-memory (eval_h unused); default 0 = exact */
    int derivative_test;    /* 1: run Ipopt's second-order derivative test at the start point; default 0 */
    double derivative_test_tol; /* relative tolerance of the derivative test, default 1e-5 */
    int warm_start;         /* 1: use the given multipliers (warm_start_init_point yes); default 0 */
    double warm_mu_init;    /* barrier parameter to restart from when warm starting, default 1e-4 */
    double mu_init;         /* barrier parameter of a cold start (primal guess only), default 0 = Ipopt's 0.1; a small
                             * value keeps a good primal guess (e.g. a solution on a coarser mesh) near the boundary
                             * where it already is */
    /* MUMPS ordering, default 0 (AMD). Ipopt's default (7, automatic) picks SCOTCH on larger KKT systems, and
     * Debian's SCOTCH seeds its random generator per run: the iterates, iteration counts and results then differ
     * from run to run. A fixed ordering keeps solves reproducible (same binary, same input, same answer). */
    int mumps_pivot_order;
    /* MUMPS workspace head-room in percent, default 100 (Ipopt's 1000 makes MUMPS clear a 10x workspace at every
     * factorisation, which dominated the rod problems' run time; Ipopt still grows it when MUMPS asks). */
    int mumps_mem_percent;
    FILE *progress;         /* if non-NULL, one line per iteration: iter, objective, inf_pr, inf_du, mu */
} tldr_solver_settings;

typedef enum tldr_solver_outcome {
    TLDR_SOLVED = 0,          /* converged to tol */
    TLDR_SOLVED_ACCEPTABLE,   /* converged to acceptable_tol only */
    TLDR_INFEASIBLE,          /* Ipopt found the constraints locally infeasible */
    TLDR_ITERATION_LIMIT,     /* max_iter or max_cpu_time reached */
    TLDR_SOLVER_FAILED        /* restoration failure, step too small, evaluation error, ... */
} tldr_solver_outcome;

typedef struct tldr_solver_result {
    tldr_solver_outcome outcome;
    int ipopt_status;          /* raw ApplicationReturnStatus */
    const char *status_name;   /* "solved", "acceptable", "infeasible", "iteration_limit", "failed" */
    int iterations;
    double objective;          /* unscaled */
    double inf_pr, inf_du;     /* last iteration's (scaled) primal and dual infeasibility */
    double solve_seconds;      /* wall time of IpoptSolve */
    int derivative_test_errors; /* -1 when the test was not run */
} tldr_solver_result;

void tldr_solver_settings_default(tldr_solver_settings *s);

/* Solves nlp from x (n, in: start point, out: solution). lambda (m), z_lo, z_hi (n) may be NULL; when given they
 * are used as the starting multipliers if s->warm_start, and receive the final multipliers.
 * Returns TLDR_OK when the solve converged (outcome SOLVED or SOLVED_ACCEPTABLE), TLDR_ERR_NOT_CONVERGED otherwise
 * (the result and x still hold the last iterate), TLDR_ERR_INVALID for a bad NLP or settings,
 * TLDR_ERR_IO if the derivative test output could not be captured. */
tldr_status tldr_solver_solve(const tldr_nlp *nlp, const tldr_solver_settings *s, double *x, double *lambda,
                              double *z_lo, double *z_hi, tldr_solver_result *res, tldr_error *err);

/* One-line explanation of an Ipopt ApplicationReturnStatus. Never NULL. */
const char *tldr_solver_ipopt_message(int ipopt_status);

#endif
