#include "solver/homotopy.h"

#include <stdlib.h>
#include <string.h>

tldr_status tldr_solver_homotopy(const double *params, int nsteps, tldr_homotopy_update update, void *ctx,
                                 const tldr_solver_settings *s, double *x, tldr_homotopy_result *res,
                                 tldr_error *err)
{
    return tldr_solver_homotopy_duals(params, nsteps, update, ctx, s, x, NULL, NULL, NULL, res, err);
}

tldr_status tldr_solver_homotopy_duals(const double *params, int nsteps, tldr_homotopy_update update, void *ctx,
                                       const tldr_solver_settings *s, double *x, double *lambda, double *z_lo,
                                       double *z_hi, tldr_homotopy_result *res, tldr_error *err)
{
    memset(res, 0, sizeof *res);
    if (nsteps < 1 || nsteps > TLDR_HOMOTOPY_MAX_STEPS)
        return tldr_error_set(err, TLDR_ERR_INVALID, "homotopy: %d steps (allowed 1..%d)", nsteps,
                              TLDR_HOMOTOPY_MAX_STEPS);
    tldr_nlp nlp;
    tldr_status st = update(ctx, params[0], &nlp, err);
    if (st != TLDR_OK) return tldr_error_prefix(err, "homotopy step 0 (parameter %g): ", params[0]);
    const int n = nlp.n, m = nlp.m;
    double *buf = malloc(sizeof(double) * (size_t)(3 * n + m + n) + 1);
    if (!buf) return tldr_error_set(err, TLDR_ERR_NOMEM, "homotopy: out of memory");
    double *lam = lambda ? lambda : buf, *zl = z_lo ? z_lo : buf + m, *zu = z_hi ? z_hi : buf + m + n;
    double *xbest = buf + m + 2 * n;
    memcpy(xbest, x, sizeof(double) * (size_t)n);
    tldr_solver_settings ws = *s;
    for (int k = 0; k < nsteps; k++) {
        if (k > 0) {
            st = update(ctx, params[k], &nlp, err);
            if (st != TLDR_OK) {
                tldr_error_prefix(err, "homotopy step %d (parameter %g): ", k + 1, params[k]);
                break;
            }
            if (nlp.n != n || nlp.m != m) {
                st = tldr_error_set(err, TLDR_ERR_INVALID, "homotopy: step %d changed the NLP size", k);
                break;
            }
            ws.warm_start = 1;
        }
        st = tldr_solver_solve(&nlp, &ws, x, lam, zl, zu, &res->last, err);
        res->total_iterations += res->last.iterations;
        res->total_seconds += res->last.solve_seconds;
        tldr_solver_timing_add(&res->total_timing, &res->last.timing);
        res->iterations[k] = res->last.iterations;
        res->objective[k] = res->last.objective;
        res->param[k] = params[k];
        if (st != TLDR_OK) {
            memcpy(x, xbest, sizeof(double) * (size_t)n);
            tldr_error_prefix(err, "homotopy step %d of %d (parameter %g): ", k + 1, nsteps, params[k]);
            break;
        }
        memcpy(xbest, x, sizeof(double) * (size_t)n);
        res->steps_done = k + 1;
    }
    free(buf);
    return st;
}
