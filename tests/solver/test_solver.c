/* Solver layer on hand-written NLPs: a relaxed complementarity ladder solved with warm starts (what the pipeline's
 * homotopy does with its stages), status mapping, and an evaluation error surfacing as a message.
 *
 * min (x - 1)^2 + (y - 0.5)^2  s.t.  x, y >= 0,  x y <= eps.
 * As eps -> 0 the solution tends to (1, 0) (objective 0.25), the better of the two complementary branches;
 * for small eps on that branch: x ~ 1, y = eps / x. */
#include <math.h>
#include <string.h>

#include "solver/solver.h"
#include "tap.h"

typedef struct toy { double eps; int fail_eval; double lo[2], hi[2], glo[1], ghi[1]; int jr[2], jc[2], hr[3], hc[3]; } toy;

static tldr_status f(void *c, const double *x, int nx, double *v, tldr_error *e)
{
    (void)nx;
    toy *t = c;
    if (t->fail_eval) return tldr_error_set(e, TLDR_ERR_NUMERIC, "toy: evaluation refused at x = %g", x[0]);
    *v = (x[0] - 1) * (x[0] - 1) + (x[1] - 0.5) * (x[1] - 0.5);
    return TLDR_OK;
}
static tldr_status gf(void *c, const double *x, int nx, double *g, tldr_error *e)
{
    (void)c; (void)nx; (void)e;
    g[0] = 2 * (x[0] - 1); g[1] = 2 * (x[1] - 0.5);
    return TLDR_OK;
}
static tldr_status g(void *c, const double *x, int nx, double *v, tldr_error *e)
{
    (void)c; (void)nx; (void)e;
    v[0] = x[0] * x[1];
    return TLDR_OK;
}
static tldr_status jg(void *c, const double *x, int nx, double *v, tldr_error *e)
{
    (void)c; (void)nx; (void)e;
    v[0] = x[1]; v[1] = x[0];
    return TLDR_OK;
}
static tldr_status h(void *c, const double *x, int nx, double s, const double *l, int nl, double *v, tldr_error *e)
{
    (void)c; (void)x; (void)nx; (void)nl; (void)e;
    v[0] = 2 * s; v[1] = l[0]; v[2] = 2 * s; /* (0,0), (1,0), (1,1) */
    return TLDR_OK;
}
static const tldr_nlp_ops ops = {f, gf, g, jg, h};

static void fill(toy *t, tldr_nlp *nlp)
{
    t->lo[0] = t->lo[1] = 0; t->hi[0] = t->hi[1] = INFINITY;
    t->glo[0] = -INFINITY; t->ghi[0] = t->eps;
    t->jr[0] = t->jr[1] = 0; t->jc[0] = 0; t->jc[1] = 1;
    t->hr[0] = 0; t->hc[0] = 0; t->hr[1] = 1; t->hc[1] = 0; t->hr[2] = 1; t->hc[2] = 1;
    *nlp = (tldr_nlp){.n = 2, .m = 1, .x_lo = t->lo, .x_hi = t->hi, .g_lo = t->glo, .g_hi = t->ghi,
                      .nnz_jac = 2, .jac_row = t->jr, .jac_col = t->jc, .nnz_hess = 3, .hess_row = t->hr,
                      .hess_col = t->hc, .ops = &ops, .ctx = t};
}

int main(void)
{
    toy t = {0};
    tldr_solver_settings s;
    tldr_solver_settings_default(&s);
    double params[6] = {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6}, objective[6] = {0};
    double x[2] = {0.9, 0.1}, lam0[1] = {0}, zl0[2] = {0}, zu0[2] = {0};
    tldr_error err = {0};
    tldr_status st = TLDR_OK;
    int done = 0;
    tldr_solver_settings ls = s;
    for (int k = 0; k < 6 && st == TLDR_OK; k++) { /* each step from the last one's primal and dual solution */
        tldr_nlp nlp;
        t.eps = params[k];
        fill(&t, &nlp);
        tldr_solver_result r;
        st = tldr_solver_solve(&nlp, &ls, x, lam0, zl0, zu0, &r, &err);
        ls.warm_start = 1;
        objective[k] = r.objective;
        tap_diag("step %d eps %.0e: %d iterations, objective %.9f", k, params[k], r.iterations, r.objective);
        done += st == TLDR_OK;
    }
    tap_ok(st == TLDR_OK && done == 6, "ladder eps 1e-1 -> 1e-6: all 6 steps converged (%s)", err.msg);
    tap_close(x[0], 1.0, 1e-5, "x -> 1");
    tap_ok(fabs(x[1] - 1e-6 / x[0]) < 0.05e-6, "y = eps / x within 5%% on the active branch (y = %.4e)", x[1]);
    tap_close(objective[5], 0.25, 1e-5, "objective -> 0.25");
    /* a warm start from the optimum and its multipliers needs fewer iterations than the cold solve */
    {
        tldr_nlp wn;
        t.eps = 1e-3;
        fill(&t, &wn);
        double xc[2] = {0.9, 0.1}, lam[1], zl[2], zu[2];
        tldr_solver_result cold, warm;
        tldr_solver_settings ws = s;
        tldr_status a = tldr_solver_solve(&wn, &ws, xc, lam, zl, zu, &cold, &err);
        ws.warm_start = 1;
        tldr_status b = tldr_solver_solve(&wn, &ws, xc, lam, zl, zu, &warm, &err);
        tap_ok(a == TLDR_OK && b == TLDR_OK && warm.iterations < cold.iterations,
               "warm start from the optimum: %d iterations (cold %d)", warm.iterations, cold.iterations);
    }

    /* status mapping: an iteration limit is reported as not converged with Ipopt's reason */
    tldr_nlp nlp;
    t.eps = 1e-3;
    fill(&t, &nlp);
    s.max_iter = 1;
    double y[2] = {0.5, 0.5};
    tldr_solver_result r;
    st = tldr_solver_solve(&nlp, &s, y, NULL, NULL, NULL, &r, &err);
    tap_ok(st == TLDR_ERR_NOT_CONVERGED && r.outcome == TLDR_ITERATION_LIMIT &&
               strstr(err.msg, "maximum number of iterations"),
           "max_iter 1: not converged, outcome iteration_limit (%s)", err.msg);

    /* an evaluation error reaches the caller as a message */
    s.max_iter = 100;
    t.fail_eval = 1;
    st = tldr_solver_solve(&nlp, &s, y, NULL, NULL, NULL, &r, &err);
    tap_ok(st == TLDR_ERR_NOT_CONVERGED && strstr(err.msg, "evaluation refused"),
           "a failing evaluation is reported with its message (%s)", err.msg);
    return tap_done();
}
