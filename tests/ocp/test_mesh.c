/* Non-uniform meshes and the pieces of mesh refinement (docs/ocp.md §2, §5b, §5d):
 * - Hermite–Simpson reproduces the block move's J* = 12 exactly on a graded mesh too (its exact solution lies in
 *   the interpolant's space on every interval, whatever its length); the trapezoid on the graded mesh converges;
 * - the solution's point times follow the mesh, and the interpolant is continuous across interval boundaries;
 * - tldr_ocp_guess_from puts the old interpolant's values on the new mesh's points (checked point by point);
 * - re-solving on the same mesh from tldr_ocp_guess_from + tldr_ocp_duals_extract/_guess converges at once;
 * - tldr_ocp_check_between agrees with an independent resampling here, and with the Bernstein bound the
 *   Bryson–Denham state constraint p <= 1/9 holds over whole intervals, not only at the points;
 * - a path bound's back-off (c_backoff) is enforced at the points, and checked against the bound itself. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "problems.h"
#include "solver/solver.h"
#include "tap.h"
#include "toy_models.h"

typedef struct solved {
    tldr_ocp *ocp;
    tldr_solution sol;
    double *x, *lam, *zl, *zu;
    tldr_solver_result res;
    int ok;
} solved;

static void solved_free(solved *s)
{
    tldr_solution_free(&s->sol);
    tldr_ocp_free(s->ocp);
    free(s->x);
    memset(s, 0, sizeof *s);
}

/* Graded mesh: fractions ((k/N) + (k/N)^2) / 2, intervals shrinking towards the start. */
static void graded(int N, double *fr)
{
    for (int k = 0; k <= N; k++) {
        double s = (double)k / N;
        fr[k] = 0.5 * (s + s * s);
    }
    fr[N] = 1.0;
}

/* Builds prob on `fr` (NULL: uniform) and solves it, from `guess` (with duals if given) or the straight line. */
static int solve(harness_setup prob, tldr_model *m, tldr_transcription tr, int N, const double *fr,
                 const tldr_solution *guess, const tldr_duals *duals, solved *s)
{
    memset(s, 0, sizeof *s);
    tldr_error err = {0};
    tldr_ocp_settings os;
    tldr_ocp_settings_default(&os);
    os.transcription = tr;
    tldr_status st = tldr_ocp_create(&s->ocp, &os, &err);
    if (st == TLDR_OK) st = prob(s->ocp, N, m, &err);
    if (st == TLDR_OK) st = tldr_ocp_set_mesh(s->ocp, 0, N, fr, &err);
    if (st == TLDR_OK) st = tldr_ocp_build(s->ocp, &err);
    tldr_nlp nlp;
    if (st == TLDR_OK) st = tldr_ocp_nlp(s->ocp, &nlp, &err);
    if (st == TLDR_OK) {
        s->x = calloc((size_t)(3 * nlp.n + nlp.m), sizeof(double));
        s->zl = s->x + nlp.n;
        s->zu = s->zl + nlp.n;
        s->lam = s->zu + nlp.n;
        st = guess ? tldr_ocp_guess_from(s->ocp, guess, s->x, &err) : tldr_ocp_initial_guess(s->ocp, s->x, &err);
    }
    tldr_solver_settings ss;
    tldr_solver_settings_default(&ss);
    if (st == TLDR_OK && duals) {
        st = tldr_ocp_duals_guess(s->ocp, duals, s->lam, s->zl, s->zu, &err);
        ss.warm_start = 1;
        ss.warm_mu_init = 1e-9;
    }
    if (st == TLDR_OK) st = tldr_solver_solve(&nlp, &ss, s->x, s->lam, s->zl, s->zu, &s->res, &err);
    if (st == TLDR_OK) st = tldr_ocp_extract(s->ocp, s->x, &s->sol, &err);
    if (st != TLDR_OK) tap_diag("solve (%s, N = %d): %s", tr == TLDR_TRAPEZOID ? "trapezoid" : "HS", N, err.msg);
    return s->ok = st == TLDR_OK;
}

/* Independent resampling: worst relative excess of state 0 over x_hi and of output 0 over c_hi at 10 sub-steps. */
static double resample_worst(const solved *s, const tldr_model *m, double x_hi, double c_hi, double c_scale)
{
    const tldr_phase_solution *ps = &s->sol.phases[0];
    double worst = 0, y[8], x[4], u[4];
    tldr_error err;
    for (int k = 0; k < ps->intervals; k++)
        for (int j = 1; j < 10; j++) {
            double t = ps->duration_s * (ps->mesh[k] + (ps->mesh[k + 1] - ps->mesh[k]) * j / 10.0);
            tldr_solution_eval(&s->sol, t, NULL, x, u, &err);
            m->ops->eval(m, x, u, y, &err);
            if (isfinite(x_hi)) worst = fmax(worst, (x[0] - x_hi) / fabs(x_hi));
            if (isfinite(c_hi)) worst = fmax(worst, (y[m->nx] - c_hi) / c_scale);
        }
    return worst;
}

/* The block move with its power bound a v <= 2 and a control-rate penalty, and the same with the bound enforced
 * POWER_BACKOFF inside at the points (ocp.h c_backoff). Without the penalty the trapezoid's control chatters between
 * the points and a back-off feeds the chatter (measured: 0.127 of scale above the bound between the points without
 * one, 0.185 with 0.1); with it the overshoot is 0.0885 of scale (0.177), and 0.2 removes it (0.1 leaves 0.022). */
#define POWER_RATE 1e-2
#define POWER_BACKOFF 0.2
static tldr_status prob_power_smooth(tldr_ocp *o, int N, void *ctx, tldr_error *err)
{
    tldr_status st = prob_block_move_power(o, N, ctx, err);
    if (st == TLDR_OK) tldr_ocp_phase(o, tldr_ocp_num_phases(o) - 1)->rate_quad[0] = POWER_RATE;
    return st;
}
static tldr_status prob_power_smooth_backoff(tldr_ocp *o, int N, void *ctx, tldr_error *err)
{
    tldr_status st = prob_power_smooth(o, N, ctx, err);
    if (st == TLDR_OK) tldr_ocp_phase(o, tldr_ocp_num_phases(o) - 1)->c_backoff[0] = POWER_BACKOFF;
    return st;
}

int main(void)
{
    tldr_model m;
    tldr_error err = {0};
    if (toy_double_integrator(&m, &err) != TLDR_OK) {
        tap_ok(0, "double integrator: %s", err.msg);
        return tap_done();
    }
    double fr[81];
    solved a, b, c;

    /* HS exact on a graded mesh; the points sit at the mesh's times */
    graded(7, fr);
    if (solve(prob_block_move, &m, TLDR_HERMITE_SIMPSON, 7, fr, NULL, NULL, &a)) {
        tap_close(a.sol.objective, BLOCK_MOVE_J, 1e-8, "hermite-simpson, graded mesh N = 7: J = 12 exactly (%.12f)",
                  a.sol.objective);
        const tldr_phase_solution *ps = &a.sol.phases[0];
        double dt = 0;
        for (int k = 0; k <= 7; k++) dt = fmax(dt, fabs(ps->t[2 * k] - fr[k] * ps->duration_s));
        for (int k = 0; k < 7; k++) dt = fmax(dt, fabs(ps->t[2 * k + 1] - 0.5 * (fr[k] + fr[k + 1]) * ps->duration_s));
        tap_ok(dt < 1e-15, "node and midpoint times follow the mesh (worst %.1e s)", dt);
        /* the exact optimum a* = 6 - 12 t is reproduced between the points too */
        double du = 0, u[2], x[2];
        for (int j = 0; j <= 100; j++) {
            tldr_solution_eval(&a.sol, j / 100.0, NULL, x, u, &err);
            du = fmax(du, fabs(u[0] - (6 - 12 * j / 100.0)));
        }
        tap_ok(du < 1e-6, "interpolated control = 6 - 12 t on the graded mesh (worst %.1e)", du);
    }
    solved_free(&a);

    /* trapezoid on graded meshes converges to J* at second order */
    double e[2];
    for (int i = 0; i < 2; i++) {
        int N = 20 * (i + 1);
        graded(N, fr);
        e[i] = solve(prob_block_move, &m, TLDR_TRAPEZOID, N, fr, NULL, NULL, &a) ? fabs(a.sol.objective - BLOCK_MOVE_J)
                                                                                 : NAN;
        solved_free(&a);
    }
    tap_ok(e[1] < e[0] && log2(e[0] / e[1]) > 1.8, "trapezoid, graded mesh: error %.2e (N = 20) -> %.2e (N = 40), "
           "order %.2f", e[0], e[1], log2(e[0] / e[1]));

    /* guess_from: a coarse uniform solution interpolated onto a graded mesh */
    if (solve(prob_block_move_power, &m, TLDR_TRAPEZOID, 10, NULL, NULL, NULL, &a)) {
        graded(23, fr);
        tldr_ocp_settings os;
        tldr_ocp_settings_default(&os);
        tldr_ocp *o = NULL;
        int ok = tldr_ocp_create(&o, &os, &err) == TLDR_OK && prob_block_move_power(o, 23, &m, &err) == TLDR_OK &&
                 tldr_ocp_set_mesh(o, 0, 23, fr, &err) == TLDR_OK && tldr_ocp_build(o, &err) == TLDR_OK;
        tldr_nlp nlp;
        ok = ok && tldr_ocp_nlp(o, &nlp, &err) == TLDR_OK;
        double *x = ok ? malloc(sizeof(double) * (size_t)nlp.n) : NULL;
        ok = ok && x && tldr_ocp_guess_from(o, &a.sol, x, &err) == TLDR_OK;
        double worst = 0;
        if (ok) {
            tap_close(x[0], a.sol.phases[0].duration_s, 1e-15, "guess_from: duration from the solution");
            for (int k = 0; k <= 23; k++) { /* point k: T, then z_k = (p, v, a) at var 1 + 3k */
                double xs[2], us[1];
                tldr_solution_eval(&a.sol, fr[k] * a.sol.phases[0].duration_s, NULL, xs, us, &err);
                worst = fmax(worst, fmax(fabs(x[1 + 3 * k] - xs[0]), fmax(fabs(x[2 + 3 * k] - xs[1]), fabs(x[3 + 3 * k] - us[0]))));
            }
        }
        tap_ok(ok && worst < 1e-15, "guess_from: every point of the graded mesh holds the old interpolant (%s, worst %.1e)",
               ok ? "ok" : err.msg, worst);
        free(x);
        tldr_ocp_free(o);

        /* the same mesh again from primal + interpolated duals: already optimal */
        tldr_duals d;
        if (tldr_ocp_duals_extract(a.ocp, a.lam, a.zl, a.zu, &d, &err) == TLDR_OK) {
            if (solve(prob_block_move_power, &m, TLDR_TRAPEZOID, 10, NULL, &a.sol, &d, &b))
                tap_ok(b.res.iterations <= 3 && fabs(b.sol.objective - a.sol.objective) < 1e-9 * fabs(a.sol.objective),
                       "duals round trip: re-solve takes %d iterations (cold %d), objective %.12f vs %.12f",
                       b.res.iterations, a.res.iterations, b.sol.objective, a.sol.objective);
            solved_free(&b);
            /* onto a refined mesh: still converges, and in fewer iterations than cold */
            graded(23, fr);
            int cold_ok = solve(prob_block_move_power, &m, TLDR_TRAPEZOID, 23, fr, NULL, NULL, &c);
            if (solve(prob_block_move_power, &m, TLDR_TRAPEZOID, 23, fr, &a.sol, &d, &b) && cold_ok)
                tap_ok(b.res.iterations < c.res.iterations && fabs(b.sol.objective - c.sol.objective) < 1e-7,
                       "warm start on a finer mesh: %d iterations (cold %d), same optimum (%.9f vs %.9f)",
                       b.res.iterations, c.res.iterations, b.sol.objective, c.sol.objective);
            solved_free(&b);
            solved_free(&c);
            tldr_duals_free(&d);
        } else {
            tap_ok(0, "duals_extract: %s", err.msg);
        }

        /* check_between agrees with the resampling here (output a v <= 2 violated between points) */
        tldr_ocp_violation w;
        double *per = malloc(sizeof(double) * 10);
        int okc = tldr_ocp_check_between(a.ocp, &a.sol, 10, per, &w, &err) == TLDR_OK;
        double mine = resample_worst(&a, &m, INFINITY, 2.0, 2.0), maxper = 0;
        for (int k = 0; okc && k < 10; k++) maxper = fmax(maxper, per[k]);
        tap_ok(okc && w.worst > 1e-6 && fabs(w.worst - mine) < 1e-12 && maxper == w.worst &&
                   strstr(w.what, "output av above its upper bound"),
               "check_between: worst %.3e (%s at t = %.3f s) = resampled %.3e = max per interval", w.worst, w.what,
               w.t_s, mine);
        free(per);
    }
    solved_free(&a);

    /* c_backoff: the power bound a v <= 2 enforced POWER_BACKOFF inside at the points; the check measures against 2
     * itself, and the back-off keeps the interpolant below it between the points */
    if (solve(prob_power_smooth, &m, TLDR_TRAPEZOID, 10, NULL, NULL, NULL, &a) &&
        solve(prob_power_smooth_backoff, &m, TLDR_TRAPEZOID, 10, NULL, NULL, NULL, &b)) {
        const tldr_phase_solution *ps = &b.sol.phases[0];
        double top = -INFINITY;
        for (int q = 0; q < ps->npoints; q++) top = fmax(top, ps->c[(size_t)q * ps->nc]);
        tldr_ocp_violation wa, wb;
        const int okc = tldr_ocp_check_between(a.ocp, &a.sol, 10, NULL, &wa, &err) == TLDR_OK &&
                        tldr_ocp_check_between(b.ocp, &b.sol, 10, NULL, &wb, &err) == TLDR_OK;
        const double mine = resample_worst(&b, &m, INFINITY, 2.0, 2.0);
        tap_ok(okc && fabs(top - (2.0 - POWER_BACKOFF)) < 1e-7 && wa.worst > 1e-3 && wb.worst == 0 && mine <= 0 &&
                   b.sol.objective > a.sol.objective,
               "c_backoff: a v peaks at %.7f = 2 - %.2f at the points; between them %.2e of scale above 2 (without the "
               "back-off %.2e; resampled %.2e); objective %.6f against %.6f", top, POWER_BACKOFF, wb.worst, wa.worst,
               mine, b.sol.objective, a.sol.objective);
    }
    solved_free(&a);
    solved_free(&b);
    {
        tldr_ocp_settings os;
        tldr_ocp_settings_default(&os);
        tldr_ocp *o = NULL;
        int ok = tldr_ocp_create(&o, &os, &err) == TLDR_OK && prob_block_move_power(o, 4, &m, &err) == TLDR_OK;
        tldr_phase *ph = ok ? tldr_ocp_phase(o, 0) : NULL;
        if (ph) ph->c_backoff[0] = -0.1;
        const int neg = ph && tldr_ocp_build(o, &err) == TLDR_ERR_INVALID && strstr(err.msg, "output 'av' back-off");
        if (ph) {
            ph->c_backoff[0] = 1.0;
            ph->c_lo[0] = 0.5; /* [0.5 + 1, 2 - 1] is empty */
        }
        const int empty = ph && tldr_ocp_build(o, &err) == TLDR_ERR_INVALID && strstr(err.msg, "empties its bounds");
        tap_ok(neg && empty, "a negative back-off, or one that empties the bounds, is refused (%s)", err.msg);
        tldr_ocp_free(o);
    }

    /* Bryson–Denham: p <= 1/9 over whole intervals (Bernstein control-point bound), not only at the nodes */
    if (solve(prob_bryson_denham, &m, TLDR_TRAPEZOID, 10, NULL, NULL, NULL, &a)) {
        tldr_ocp_violation w;
        double mine = resample_worst(&a, &m, BRYSON_DENHAM_L, INFINITY, 1);
        int okc = tldr_ocp_check_between(a.ocp, &a.sol, 10, NULL, &w, &err) == TLDR_OK;
        tap_ok(okc && w.worst < 1e-7 && mine < 1e-7, "bryson-denham N = 10: p <= 1/9 between the nodes too (worst %.1e "
               "of scale; resampled %.1e)", w.worst, mine);
    }
    solved_free(&a);

    /* check_between_each: one entry per violated quantity and side, merged over phases, worst first, capped */
    if (solve(prob_two_phase_min_time, &m, TLDR_TRAPEZOID, 8, NULL, NULL, NULL, &a)) {
        /* tightened after the solve: v <= 14 m/s in phase 0 and 12 m/s in phase 1 (the optimum peaks at 20 m/s at the
         * switch: one entry, phase 1's, replacing phase 0's) and p <= 200 m in phase 1 only; scales are the problem's,
         * 300 m and 20 m/s */
        const double v_his[2] = {14.0, 12.0}, p_hi = 200.0;
        for (int p = 0; p < 2; p++) tldr_ocp_phase(a.ocp, p)->x_hi[1] = v_his[p];
        tldr_ocp_phase(a.ocp, 1)->x_hi[0] = p_hi;
        double want_v[2] = {0, 0}, want_p = 0, x[2], u[1];
        for (int p = 0; p < 2; p++) {
            const tldr_phase_solution *ps = &a.sol.phases[p];
            for (int k = 0; k < ps->intervals; k++)
                for (int j = 1; j < 10; j++) {
                    const double t = ps->t0_s + ps->duration_s * (ps->mesh[k] + (ps->mesh[k + 1] - ps->mesh[k]) * j / 10.0);
                    tldr_solution_eval_phase(&a.sol, p, t, x, u, &err);
                    want_v[p] = fmax(want_v[p], (x[1] - v_his[p]) / 20.0);
                    if (p == 1) want_p = fmax(want_p, (x[0] - p_hi) / 300.0);
                }
        }
        tldr_ocp_violation w, each[4], one[1];
        int n = -1, n1 = -1;
        int okc = tldr_ocp_check_between_each(a.ocp, &a.sol, 10, NULL, &w, each, 4, &n, &err) == TLDR_OK &&
                  tldr_ocp_check_between_each(a.ocp, &a.sol, 10, NULL, &w, one, 1, &n1, &err) == TLDR_OK;
        const int iv = okc && n == 2 && strstr(each[0].what, "state v above") ? 0 : 1, ip = 1 - iv;
        tap_ok(okc && n == 2 && strcmp(each[iv].what, "state v above its upper bound") == 0 &&
                   strcmp(each[ip].what, "state p above its upper bound") == 0 &&
                   fabs(each[iv].worst - fmax(want_v[0], want_v[1])) < 1e-12 && each[iv].phase == 1 && want_v[1] > want_v[0] + 0.05 &&
                   fabs(each[ip].worst - want_p) < 1e-12 && each[ip].phase == 1 && each[0].worst >= each[1].worst,
               "check_between_each: v (%.4f, phase %d; resampled %.4f and %.4f per phase) and p (%.4f; resampled %.4f), "
               "worst first, %d entries", n > 0 ? each[iv].worst : NAN, n > 0 ? each[iv].phase : -1, want_v[0],
               want_v[1], n > 1 ? each[ip].worst : NAN, want_p, n);
        tap_ok(okc && n1 == 1 && strcmp(one[0].what, each[0].what) == 0 && one[0].worst == w.worst &&
                   each[0].worst == w.worst && each[0].t_s == w.t_s,
               "check_between_each: cap 1 keeps the worst (%s), which is the overall worst", n1 == 1 ? one[0].what : "-");
        /* the other way round (phase 0 worse): phase 1's smaller violation does not replace it */
        tldr_ocp_phase(a.ocp, 0)->x_hi[1] = 12.0;
        tldr_ocp_phase(a.ocp, 1)->x_hi[1] = 14.0;
        okc = tldr_ocp_check_between_each(a.ocp, &a.sol, 10, NULL, &w, each, 4, &n, &err) == TLDR_OK;
        int found = -1;
        for (int k = 0; okc && k < n; k++)
            if (strcmp(each[k].what, "state v above its upper bound") == 0) found = k;
        tap_ok(okc && n == 2 && found >= 0 && each[found].phase == 0 && fabs(each[found].worst - (want_v[0] + 2.0 / 20.0)) < 1e-12,
               "check_between_each: v worse in phase 0 is kept there (%.4f, phase %d)", found >= 0 ? each[found].worst
               : NAN, found >= 0 ? each[found].phase : -1);
        for (int p = 0; p < 2; p++) tldr_ocp_phase(a.ocp, p)->x_hi[1] = INFINITY;
        tldr_ocp_phase(a.ocp, 1)->x_hi[0] = INFINITY;
        okc = tldr_ocp_check_between_each(a.ocp, &a.sol, 10, NULL, &w, each, 4, &n, &err) == TLDR_OK;
        tap_ok(okc && n == (w.worst > 0) && (n == 0 || strcmp(each[0].what, w.what) == 0),
               "check_between_each: untightened, %d entries (worst %.1e)", n, w.worst);
        tap_ok(tldr_ocp_check_between_each(a.ocp, &a.sol, 10, NULL, &w, each, 0, &n, &err) == TLDR_ERR_INVALID &&
                   strstr(err.msg, "cap"), "check_between_each: cap 0 refused (%s)", err.msg);
    }
    solved_free(&a);

    /* bad meshes are refused with the reason */
    tldr_ocp *o = NULL;
    tldr_ocp_settings os;
    tldr_ocp_settings_default(&os);
    if (tldr_ocp_create(&o, &os, &err) == TLDR_OK && prob_block_move(o, 3, &m, &err) == TLDR_OK) {
        const double bad1[] = {0, 0.5, 0.5, 1}, bad2[] = {0, 0.2, 0.6, 0.9};
        tap_ok(tldr_ocp_set_mesh(o, 0, 3, bad1, &err) == TLDR_ERR_INVALID && strstr(err.msg, "increase"),
               "a repeated mesh fraction is refused (%s)", err.msg);
        tap_ok(tldr_ocp_set_mesh(o, 0, 3, bad2, &err) == TLDR_ERR_INVALID && strstr(err.msg, "from 0 to 1"),
               "a mesh not ending at 1 is refused (%s)", err.msg);
    }
    tldr_ocp_free(o);
    tldr_model_destroy(&m);
    return tap_done();
}
