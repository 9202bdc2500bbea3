/* Ipopt glue (the only file that includes Ipopt): settings with defaults, one solve verb, status -> message.
 *
 * Ipopt is not thread-safe (MUMPS): never call tldr_solver_solve from two threads of one process at once. */
#ifndef TLDR_SOLVER_SOLVER_H
#define TLDR_SOLVER_SOLVER_H

#include <stdio.h>

#include "nlp/nlp.h"

/* ---- Ipopt options passed through from the problem file (solver.ipopt) ----
 *
 * Any Ipopt option by name, applied after the tool's own settings (so it wins over them). The kind says which of
 * Ipopt's typed setters receives the value; tldr_solver_check_options resolves an integer written for a number
 * option to TLDR_IPOPT_NUMBER. Options this layer derives from tldr_solver_settings fields, or must own for
 * reproducible results, are refused by the check (see tldr_solver_option_reserved). */
typedef enum tldr_ipopt_kind {
    TLDR_IPOPT_STRING = 0,  /* AddIpoptStrOption: text */
    TLDR_IPOPT_INTEGER = 1, /* AddIpoptIntOption: integer */
    TLDR_IPOPT_NUMBER = 2   /* AddIpoptNumOption: number */
} tldr_ipopt_kind;

typedef struct tldr_ipopt_option {
    const char *name;   /* Ipopt's option name, e.g. "mu_strategy" (borrowed) */
    tldr_ipopt_kind kind;
    const char *text;   /* TLDR_IPOPT_STRING (borrowed) */
    long integer;       /* TLDR_IPOPT_INTEGER */
    double number;      /* TLDR_IPOPT_NUMBER (and the value of an integer resolved to a number option) */
} tldr_ipopt_option;

/* One Ipopt iteration, as the monitor sees it. */
typedef struct tldr_solver_iterate {
    const char *stage;   /* the settings' stage label ("" when none) */
    int iteration;       /* Ipopt's iteration counter (0 = the start point) */
    int restoration;     /* 1 while in the restoration phase */
    double objective;    /* scaled objective */
    double inf_pr, inf_du, mu;
} tldr_solver_iterate;

/* Called after every iteration. TLDR_OK: go on; any other code stops the solve, which then returns that code and
 * the monitor's message (err). */
typedef tldr_status (*tldr_solver_monitor_fn)(void *ctx, const tldr_solver_iterate *it, tldr_error *err);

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
    /* MUMPS ordering, default 3 (SCOTCH's nested dissection, run single-threaded and with its random generator
     * reset before every solve: the solve sets SCOTCH_PTHREAD_NUMBER=1 and calls SCOTCH_randomReset, since SCOTCH's
     * threads, and a generator running on from the last ordering, make the ordering differ from run to run). On the
     * shipped rod problems its fewer, larger fronts factorise in half the time of AMD's (0) many small ones although
     * they hold 3x the entries; its fill grows faster with the mesh, and on the 10-rod roll at 160 intervals AMD
     * factorises faster (docs/ocp.md section 5c). Ipopt's default (7, automatic) picks SCOTCH only on larger
     * systems. */
    int mumps_pivot_order;
    /* MUMPS workspace head-room in percent, default 100 (Ipopt's 1000 makes MUMPS clear a 10x workspace at every
     * factorisation, which dominated the rod problems' run time; Ipopt still grows it when MUMPS asks). */
    int mumps_mem_percent;
    /* MUMPS scaling of the KKT matrix: ICNTL(6) (mumps_permuting_scaling) default 0, ICNTL(8) (mumps_scaling)
     * default 8, i.e. no weighted matching, and a row/column scaling computed afresh at every factorisation.
     * Ipopt's defaults (7, 77) let MUMPS take the scaling of a weighted matching computed once, in the analysis,
     * from the first KKT matrix of a solve; late in a solve, with the barrier terms orders of magnitude away
     * from their first values, that scaling made threshold pivoting delay pivots until the fronts grew 20-80x
     * (rod roll, N = 40..160: 30x the factor, 3-11 s per factorisation, workspace doubled up to 6400 %;
     * docs/ocp.md section 5c). */
    int mumps_permuting_scaling;
    int mumps_scaling;
    FILE *progress;         /* if non-NULL, one line per iteration: iter, objective, inf_pr, inf_du, mu */
    tldr_solver_monitor_fn monitor; /* if non-NULL, called after every iteration (may stop the solve) */
    void *monitor_ctx;
    const char *stage;      /* a label for the monitor ("homotopy step 2 of 5"), borrowed; NULL: "" */
    /* Extra Ipopt options (borrowed, may be NULL), applied last; check them first with tldr_solver_check_options. */
    const tldr_ipopt_option *ipopt_options;
    int n_ipopt_options;
} tldr_solver_settings;

typedef enum tldr_solver_outcome {
    TLDR_SOLVED = 0,          /* converged to tol */
    TLDR_SOLVED_ACCEPTABLE,   /* converged to acceptable_tol only */
    TLDR_INFEASIBLE,          /* Ipopt found the constraints locally infeasible */
    TLDR_ITERATION_LIMIT,     /* max_iter or max_cpu_time reached */
    TLDR_SOLVER_FAILED        /* restoration failure, step too small, evaluation error, ... */
} tldr_solver_outcome;

/* Where the CPU time of one solve went (process CPU time, CLOCK_PROCESS_CPUTIME_ID, so BLAS threads count too).
 * Ipopt's own work (linear algebra: MUMPS and BLAS; line search, updates) is solve_cpu_s - callbacks_cpu_s. */
typedef struct tldr_solver_timing {
    double solve_cpu_s;     /* CPU seconds of IpoptSolve, callbacks included */
    double callbacks_cpu_s; /* CPU seconds inside the NLP callbacks: the sum of the five below */
    double f_cpu_s, grad_f_cpu_s, g_cpu_s, jac_g_cpu_s, hess_cpu_s;
    int f_evals, grad_f_evals, g_evals, jac_g_evals, hess_evals; /* value calls (structure queries excluded) */
} tldr_solver_timing;

/* Adds b's times and counts to a's (a homotopy's or a refinement's total). */
void tldr_solver_timing_add(tldr_solver_timing *a, const tldr_solver_timing *b);

typedef struct tldr_solver_result {
    tldr_solver_outcome outcome;
    int ipopt_status;          /* raw ApplicationReturnStatus */
    const char *status_name;   /* "solved", "acceptable", "infeasible", "iteration_limit", "failed" */
    int iterations;
    double objective;          /* unscaled */
    double inf_pr, inf_du;     /* last iteration's (scaled) primal and dual infeasibility */
    double solve_seconds;      /* wall time of IpoptSolve */
    tldr_solver_timing timing; /* CPU time of IpoptSolve and of the callbacks in it */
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

/* Checks options against Ipopt's own option list (names, types, ranges, string settings) by setting them on a
 * throw-away Ipopt problem, in order; Ipopt's complaint (which it prints on stdout) is captured into the message.
 * Refuses names in tldr_solver_option_reserved and non-finite numbers. An integer given for a number option has its
 * kind changed to TLDR_IPOPT_NUMBER (number = integer), so opts must be writable. Returns TLDR_OK, or
 * TLDR_ERR_INPUT with *failed = the index of the first refused option (else -1) and err->msg saying why, without a
 * location: the caller prefixes FILE:LINE:COL. Redirects file descriptor 1 while Ipopt speaks: like
 * tldr_solver_solve, not for concurrent use. */
tldr_status tldr_solver_check_options(tldr_ipopt_option *opts, int nopts, int *failed, tldr_error *err);

/* NULL for an option users may set; otherwise why it is refused, naming the problem-file key to use instead where
 * there is one (e.g. tol: "set solver.tol"). */
const char *tldr_solver_option_reserved(const char *name);

/* NULL, or a warning for an accepted option that replaces a choice the tool makes per solve (warm_start_*,
 * mu_init: the homotopy and mesh refinement set these for warm re-solves; a value given here applies to every
 * solve, cold or warm). */
const char *tldr_solver_option_warning(const char *name);

/* One-line explanation of an Ipopt ApplicationReturnStatus. Never NULL. */
const char *tldr_solver_ipopt_message(int ipopt_status);

#endif
