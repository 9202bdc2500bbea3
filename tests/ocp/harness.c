#include "harness.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tap.h" /* tap_diag only: the TAP counter lives in each test program's own copy */

const char *harness_tr_name(tldr_transcription tr)
{
    return tr == TLDR_TRAPEZOID ? "trapezoid" : "hermite-simpson";
}

double harness_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void harness_run_free(harness_run *r)
{
    tldr_solution_free(&r->sol);
}

int harness_solve(harness_setup setup, void *ctx, tldr_transcription tr, int N, int derivative_test, harness_run *r)
{
    memset(r, 0, sizeof *r);
    r->objective = NAN;
    r->deriv_errors = -1;
    tldr_ocp_settings s;
    tldr_ocp_settings_default(&s);
    s.transcription = tr;
    tldr_ocp *o = NULL;
    double *x = NULL;
    tldr_status st = tldr_ocp_create(&o, &s, &r->err);
    if (st == TLDR_OK) st = setup(o, N, ctx, &r->err);
    if (st == TLDR_OK) st = tldr_ocp_build(o, &r->err);
    tldr_nlp nlp;
    if (st == TLDR_OK) st = tldr_ocp_nlp(o, &nlp, &r->err);
    if (st == TLDR_OK) {
        x = malloc(sizeof(double) * (size_t)nlp.n);
        if (!x) st = tldr_error_set(&r->err, TLDR_ERR_NOMEM, "harness: out of memory (%d variables)", nlp.n);
    }
    if (st == TLDR_OK) st = tldr_ocp_initial_guess(o, x, &r->err);
    if (st == TLDR_OK) {
        tldr_solver_settings ss;
        tldr_solver_settings_default(&ss);
        ss.derivative_test = derivative_test;
        tldr_solver_result res;
        st = tldr_solver_solve(&nlp, &ss, x, NULL, NULL, NULL, &res, &r->err);
        r->objective = res.objective;
        r->iterations = res.iterations;
        r->solve_s = res.solve_seconds;
        r->deriv_errors = res.derivative_test_errors;
        /* "acceptable" means the tight tolerance was missed: not good enough for a regression reference */
        if (st == TLDR_OK && res.outcome != TLDR_SOLVED)
            st = tldr_error_set(&r->err, TLDR_ERR_NOT_CONVERGED, "harness: Ipopt stopped at '%s' only",
                                res.status_name);
    }
    if (st == TLDR_OK) st = tldr_ocp_extract(o, x, &r->sol, &r->err);
    r->ok = st == TLDR_OK;
    if (!r->ok)
        tap_diag("%s N=%d: %s", harness_tr_name(tr), N, r->err.msg);
    free(x);
    tldr_ocp_free(o);
    return r->ok;
}

void harness_study_run(harness_setup setup, void *ctx, tldr_transcription tr, const int *N, int count, double exact,
                       const char *label, harness_study *out)
{
    memset(out, 0, sizeof *out);
    if (count > HARNESS_MAX_STUDY) count = HARNESS_MAX_STUDY;
    out->count = count;
    out->all_ok = 1;
    const double t0 = harness_now_s();
    for (int i = 0; i < count; i++) {
        harness_run r;
        harness_solve(setup, ctx, tr, N[i], 0, &r);
        out->N[i] = N[i];
        out->objective[i] = r.objective;
        out->err[i] = fabs(r.objective - exact);
        out->iterations[i] = r.iterations;
        out->solve_s[i] = r.solve_s;
        out->order[i] = i > 0 && out->err[i] > 0 && out->err[i - 1] > 0 ? log2(out->err[i - 1] / out->err[i]) : NAN;
        out->all_ok &= r.ok;
        tap_diag("%s %s N=%3d: J = %.12f  err = %.3e  order = %5.2f  iters = %3d  ipopt %.3f s", label,
                 harness_tr_name(tr), N[i], r.objective, out->err[i], out->order[i], r.iterations, r.solve_s);
        harness_run_free(&r);
    }
    out->wall_s = harness_now_s() - t0;
    tap_diag("%s %s: study wall time %.3f s", label, harness_tr_name(tr), out->wall_s);
}

double harness_min_order(const harness_study *s)
{
    if (s->count < 2) return NAN;
    double m = INFINITY;
    for (int i = 1; i < s->count; i++) {
        if (!(s->err[i] > 0) || !isfinite(s->order[i])) return NAN;
        m = fmin(m, s->order[i]);
    }
    return m;
}

int harness_err_decreasing(const harness_study *s)
{
    if (s->count < 2) return 0;
    for (int i = 1; i < s->count; i++)
        if (!(s->err[i] < s->err[i - 1])) return 0;
    return 1;
}
