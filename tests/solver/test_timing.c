/* The CPU-time split of a solve (tldr_solver_timing): callbacks are charged to the right kind, their sum is the
 * callbacks total, and what Ipopt does itself is the rest of the solve's CPU time.
 *
 * min (x - 2)^2 + (y + 1)^2  s.t.  x + y = 0.5: eval_g burns a fixed CPU time per call, so its share is known. */
#include <math.h>
#include <string.h>
#include <time.h>

#include "solver/solver.h"
#include "tap.h"

#define BURN_S 2e-3

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static volatile double sink;

static void burn(double seconds)
{
    const double t0 = cpu_now();
    double acc = 0;
    while (cpu_now() - t0 < seconds)
        for (int i = 0; i < 1000; i++) acc += sin((double)i);
    sink = acc;
}

static tldr_status f(void *c, const double *x, int nx, double *v, tldr_error *e)
{
    (void)c; (void)nx; (void)e;
    *v = (x[0] - 2) * (x[0] - 2) + (x[1] + 1) * (x[1] + 1);
    return TLDR_OK;
}
static tldr_status gf(void *c, const double *x, int nx, double *g, tldr_error *e)
{
    (void)c; (void)nx; (void)e;
    g[0] = 2 * (x[0] - 2);
    g[1] = 2 * (x[1] + 1);
    return TLDR_OK;
}
static tldr_status g(void *c, const double *x, int nx, double *v, tldr_error *e)
{
    (void)c; (void)nx; (void)e;
    burn(BURN_S);
    v[0] = x[0] + x[1];
    return TLDR_OK;
}
static tldr_status jg(void *c, const double *x, int nx, double *v, tldr_error *e)
{
    (void)c; (void)x; (void)nx; (void)e;
    v[0] = v[1] = 1;
    return TLDR_OK;
}
static tldr_status h(void *c, const double *x, int nx, double s, const double *l, int nl, double *v, tldr_error *e)
{
    (void)c; (void)x; (void)nx; (void)l; (void)nl; (void)e;
    v[0] = v[1] = 2 * s;
    return TLDR_OK;
}
static const tldr_nlp_ops ops = {f, gf, g, jg, h};

static double lo[2] = {-10, -10}, hi[2] = {10, 10}, glo[1] = {0.5}, ghi[1] = {0.5};
static int jr[2] = {0, 0}, jc[2] = {0, 1}, hr[2] = {0, 1}, hc[2] = {0, 1};

static void make_nlp(double p, tldr_nlp *nlp)
{
    glo[0] = ghi[0] = p;
    *nlp = (tldr_nlp){.n = 2, .m = 1, .x_lo = lo, .x_hi = hi, .g_lo = glo, .g_hi = ghi, .nnz_jac = 2,
                      .jac_row = jr, .jac_col = jc, .nnz_hess = 2, .hess_row = hr, .hess_col = hc, .ops = &ops};
}

int main(void)
{
    tldr_nlp nlp;
    make_nlp(0.5, &nlp);
    tldr_solver_settings s;
    tldr_solver_settings_default(&s);
    double x[2] = {0, 0};
    tldr_solver_result r;
    tldr_error err = {0};
    tldr_status st = tldr_solver_solve(&nlp, &s, x, NULL, NULL, NULL, &r, &err);
    const tldr_solver_timing *t = &r.timing;
    tap_ok(st == TLDR_OK && fabs(x[0] - 1.75) < 1e-6, "solved (x = %g, want 1.75; %s)", x[0], err.msg);
    tap_diag("evals f %d grad %d g %d jac %d hess %d; CPU solve %.4f s, callbacks %.4f s (g %.4f s)", t->f_evals,
             t->grad_f_evals, t->g_evals, t->jac_g_evals, t->hess_evals, t->solve_cpu_s, t->callbacks_cpu_s,
             t->g_cpu_s);
    tap_ok(t->f_evals > 0 && t->grad_f_evals > 0 && t->g_evals > 0 && t->jac_g_evals > 0 && t->hess_evals > 0,
           "every callback kind is counted");
    tap_ok(t->g_cpu_s >= 0.95 * BURN_S * t->g_evals && t->g_cpu_s <= 3 * BURN_S * t->g_evals + 0.05,
           "eval_g's CPU time is its %d calls x %.0f ms burnt (%.4f s)", t->g_evals, 1e3 * BURN_S, t->g_cpu_s);
    tap_ok(t->f_cpu_s < t->g_cpu_s && t->hess_cpu_s < t->g_cpu_s, "the cheap callbacks are charged less than g");
    tap_close(t->callbacks_cpu_s, t->f_cpu_s + t->grad_f_cpu_s + t->g_cpu_s + t->jac_g_cpu_s + t->hess_cpu_s, 1e-12,
              "the callbacks total is the sum of the five kinds");
    tap_ok(t->solve_cpu_s >= t->callbacks_cpu_s, "the solve's CPU time (%.4f s) includes the callbacks (%.4f s)",
           t->solve_cpu_s, t->callbacks_cpu_s);

    /* the timing of a sequence of solves (a homotopy's steps, a refinement's passes) adds up */
    tldr_solver_timing sum;
    memset(&sum, 0, sizeof sum);
    tldr_solver_result r2;
    double y[2] = {0, 0};
    glo[0] = ghi[0] = 0.25;
    st = tldr_solver_solve(&nlp, &s, y, NULL, NULL, NULL, &r2, &err);
    tldr_solver_timing_add(&sum, &r.timing);
    tldr_solver_timing_add(&sum, &r2.timing);
    tap_ok(st == TLDR_OK && sum.g_evals == r.timing.g_evals + r2.timing.g_evals &&
               fabs(sum.g_cpu_s - (r.timing.g_cpu_s + r2.timing.g_cpu_s)) < 1e-12 &&
               fabs(sum.solve_cpu_s - (r.timing.solve_cpu_s + r2.timing.solve_cpu_s)) < 1e-12,
           "tldr_solver_timing_add sums two solves (%d g calls, %.4f s)", sum.g_evals, sum.g_cpu_s);
    return tap_done();
}
