/* Homotopy driver: solves a sequence of NLPs that differ in one parameter (e.g. a complementarity relaxation
 * eps = 1e-1 -> 1e-6), each warm-started from the previous solution (primal and multipliers).
 * The NLPs must share n, m and sparsity; only bounds and function values may change with the parameter. */
#ifndef TLDR_SOLVER_HOMOTOPY_H
#define TLDR_SOLVER_HOMOTOPY_H

#include "solver/solver.h"

/* Sets the parameter and fills *nlp with the NLP for it. */
typedef tldr_status (*tldr_homotopy_update)(void *ctx, double param, tldr_nlp *nlp, tldr_error *err);

#define TLDR_HOMOTOPY_MAX_STEPS 64

typedef struct tldr_homotopy_result {
    int steps_done;                             /* steps that converged */
    int iterations[TLDR_HOMOTOPY_MAX_STEPS];    /* Ipopt iterations per step */
    double objective[TLDR_HOMOTOPY_MAX_STEPS];  /* objective per step */
    double param[TLDR_HOMOTOPY_MAX_STEPS];
    int total_iterations;
    double total_seconds;                       /* wall time of all steps' IpoptSolve */
    tldr_solver_timing total_timing;            /* CPU time of all steps (solver.h) */
    tldr_solver_result last;                    /* result of the last step attempted */
} tldr_homotopy_result;

/* Runs the steps params[0..nsteps-1] in order from x (n, in: start point, out: last solution); the first step uses
 * s as given, later steps set warm_start. Stops at the first step that does not converge and returns
 * TLDR_ERR_NOT_CONVERGED with a message naming the step and parameter (x then holds the last converged solution). */
tldr_status tldr_solver_homotopy(const double *params, int nsteps, tldr_homotopy_update update, void *ctx,
                                 const tldr_solver_settings *s, double *x, tldr_homotopy_result *res,
                                 tldr_error *err);

/* The same, also returning the last converged step's multipliers in lambda (m), z_lo, z_hi (n) when not NULL (the
 * NLP's sizes are those of params[0]'s update); after a failed step they hold that step's last iterate's. */
tldr_status tldr_solver_homotopy_duals(const double *params, int nsteps, tldr_homotopy_update update, void *ctx,
                                       const tldr_solver_settings *s, double *x, double *lambda, double *z_lo,
                                       double *z_hi, tldr_homotopy_result *res, tldr_error *err);

#endif
