/* The transcription's interpolant (tldr_solution_eval) and the solution <-> NLP vector round trip
 * (tldr_ocp_extract / tldr_ocp_pack), on the block move whose exact solution is p = 3t^2 - 2t^3, v = 6t - 6t^2,
 * a = 6 - 12t.
 *
 * Trapezoid: states are interpolated quadratically from the node derivatives, controls linearly; the error against
 * the exact solution is the discretisation error O(h^2) plus the interpolation error, so it must shrink ~4x per
 * halving of h. Hermite–Simpson: the discrete solution is exact (see test_block_move.c) and the exact cubic state
 * and linear control lie in the interpolant's space, so the interpolant must match to solver precision. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "problems.h"
#include "tap.h"
#include "toy_models.h"

enum { NSAMPLES = 257 };

static double exact_p(double t) { return 3 * t * t - 2 * t * t * t; }
static double exact_v(double t) { return 6 * t - 6 * t * t; }
static double exact_a(double t) { return 6 - 12 * t; }

/* Deterministic pseudo-random times in [0, 1] (64-bit LCG, top 53 bits). */
static double next_time(unsigned long long *state)
{
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*state >> 11) / 9007199254740992.0;
}

typedef struct interp_err { double x, u; int ok; } interp_err;

/* Max |interpolant - exact| over the sample times for the state (p, v) and the control. */
static interp_err sample_errors(const tldr_solution *sol)
{
    interp_err e = {0, 0, 1};
    unsigned long long seed = 12345;
    tldr_error err;
    for (int k = 0; k < NSAMPLES; k++) {
        const double t = next_time(&seed);
        double x[2], u[1];
        int phase = -1;
        if (tldr_solution_eval(sol, t, &phase, x, u, &err) != TLDR_OK || phase != 0) {
            tap_diag("eval at t = %g: %s (phase %d)", t, err.msg, phase);
            e.ok = 0;
            continue;
        }
        e.x = fmax(e.x, fmax(fabs(x[0] - exact_p(t)), fabs(x[1] - exact_v(t))));
        e.u = fmax(e.u, fabs(u[0] - exact_a(t)));
    }
    return e;
}

/* At the collocation times the interpolant must return the stored values; outside [0, T] it clamps. */
static int nodes_reproduced(const tldr_solution *sol)
{
    const tldr_phase_solution *ps = &sol->phases[0];
    tldr_error err;
    double worst = 0;
    for (int q = 0; q < ps->npoints; q++) {
        double x[2], u[1];
        if (tldr_solution_eval(sol, ps->t[q], NULL, x, u, &err) != TLDR_OK) return 0;
        for (int i = 0; i < 2; i++) worst = fmax(worst, fabs(x[i] - ps->x[q * 2 + i]));
        worst = fmax(worst, fabs(u[0] - ps->u[q]));
    }
    double xl[2], xr[2];
    if (tldr_solution_eval(sol, -1.0, NULL, xl, NULL, &err) != TLDR_OK) return 0;
    if (tldr_solution_eval(sol, 2.0, NULL, xr, NULL, &err) != TLDR_OK) return 0;
    const double *xN = ps->x + (size_t)(ps->npoints - 1) * 2;
    worst = fmax(worst, fmax(fabs(xl[0] - ps->x[0]), fabs(xl[1] - ps->x[1])));
    worst = fmax(worst, fmax(fabs(xr[0] - xN[0]), fabs(xr[1] - xN[1])));
    return worst <= 1e-12;
}

static void interpolant_study(const tldr_model *m, tldr_transcription tr)
{
    const char *name = harness_tr_name(tr);
    const int Ns[] = {10, 20, 40};
    interp_err e[3];
    for (int i = 0; i < 3; i++) {
        harness_run r;
        if (!harness_solve(prob_block_move, (void *)m, tr, Ns[i], 0, &r)) {
            tap_ok(0, "interpolant %s N=%d: solve", name, Ns[i]);
            return;
        }
        e[i] = sample_errors(&r.sol);
        tap_ok(e[i].ok && nodes_reproduced(&r.sol), "interpolant %s N=%d: evaluates, reproduces the points, clamps",
               name, Ns[i]);
        tap_diag("interpolant %s N=%2d: max state err %.3e, max control err %.3e over %d random times", name, Ns[i],
                 e[i].x, e[i].u, NSAMPLES);
        harness_run_free(&r);
    }
    if (tr == TLDR_TRAPEZOID) {
        const double o1 = log2(e[0].x / e[1].x), o2 = log2(e[1].x / e[2].x);
        tap_diag("interpolant trapezoid: state error orders %.2f, %.2f", o1, o2);
        tap_ok(o1 > 1.7 && o2 > 1.7, "interpolant trapezoid: state error shrinks at order > 1.7 (%.2f, %.2f)", o1, o2);
        tap_ok(e[2].x < 1e-2, "interpolant trapezoid N=40: state error %.2e < 1e-2", e[2].x);
        /* the trapezoid control is only first-order accurate near the ends (measured orders 0.69, 0.86): assert
         * that it improves, not a rate */
        tap_ok(e[1].u < e[0].u && e[2].u < e[1].u, "interpolant trapezoid: control error decreases (%.3f, %.3f, %.3f)",
               e[0].u, e[1].u, e[2].u);
    } else {
        int exact = 1;
        for (int i = 0; i < 3; i++) exact &= e[i].x < 1e-8 && e[i].u < 1e-8;
        tap_ok(exact, "interpolant hermite-simpson: state and control match the exact cubic/linear to 1e-8 "
                      "(N=40: %.2e, %.2e)", e[2].x, e[2].u);
    }
}

/* extract -> pack must give back the NLP vector bit for bit, and extract of that the same solution; pack must refuse
 * a solution of another mesh; re-solving from the packed optimum must take (almost) no iterations. */
static void round_trip(const tldr_model *m, tldr_transcription tr)
{
    const char *name = harness_tr_name(tr);
    tldr_error err = {0};
    tldr_ocp_settings s;
    tldr_ocp_settings_default(&s);
    s.transcription = tr;
    tldr_ocp *o = NULL;
    tldr_solution sol = {0}, sol2 = {0};
    double *x = NULL, *x2 = NULL;
    tldr_nlp nlp;
    tldr_solver_settings ss;
    tldr_solver_settings_default(&ss);
    tldr_solver_result res;
    int ok = tldr_ocp_create(&o, &s, &err) == TLDR_OK && prob_block_move(o, 12, (void *)m, &err) == TLDR_OK &&
             tldr_ocp_build(o, &err) == TLDR_OK && tldr_ocp_nlp(o, &nlp, &err) == TLDR_OK;
    if (ok) {
        x = malloc(sizeof(double) * (size_t)nlp.n);
        x2 = malloc(sizeof(double) * (size_t)nlp.n);
        ok = x && x2 && tldr_ocp_initial_guess(o, x, &err) == TLDR_OK &&
             tldr_solver_solve(&nlp, &ss, x, NULL, NULL, NULL, &res, &err) == TLDR_OK &&
             tldr_ocp_extract(o, x, &sol, &err) == TLDR_OK;
    }
    if (!tap_ok(ok, "round trip %s: solve and extract", name)) {
        tap_diag("%s", err.msg);
        goto out;
    }
    for (int i = 0; i < nlp.n; i++) x2[i] = NAN;
    tap_ok(tldr_ocp_pack(o, &sol, x2, &err) == TLDR_OK && memcmp(x, x2, sizeof(double) * (size_t)nlp.n) == 0,
           "round trip %s: pack(extract(x)) == x bit for bit (%d variables)", name, nlp.n);
    const tldr_phase_solution *a = &sol.phases[0];
    int same = tldr_ocp_extract(o, x2, &sol2, &err) == TLDR_OK && sol2.phases[0].npoints == a->npoints &&
               sol2.objective == sol.objective && sol2.phases[0].duration_s == a->duration_s;
    for (int q = 0; same && q < a->npoints; q++) {
        const tldr_phase_solution *b = &sol2.phases[0];
        same = b->t[q] == a->t[q] && b->x[2 * q] == a->x[2 * q] && b->x[2 * q + 1] == a->x[2 * q + 1] &&
               b->u[q] == a->u[q] && b->c[q] == a->c[q] && b->xdot[2 * q] == a->xdot[2 * q];
    }
    tap_ok(same, "round trip %s: extract(pack(sol)) == sol (times, states, controls, outputs, derivatives)", name);
    /* a solution of a 13-interval mesh must be refused by the 12-interval ocp */
    harness_run r13;
    if (harness_solve(prob_block_move, (void *)m, tr, 13, 0, &r13)) {
        tldr_status st = tldr_ocp_pack(o, &r13.sol, x2, &err);
        tap_ok(st == TLDR_ERR_INVALID, "round trip %s: pack refuses a 13-interval solution (%s)", name,
               st == TLDR_OK ? "accepted" : err.msg);
    } else {
        tap_ok(0, "round trip %s: 13-interval solve", name);
    }
    harness_run_free(&r13);
    /* and so must a solution of the other transcription on the same 12 intervals */
    harness_run rx;
    const tldr_transcription tx = tr == TLDR_TRAPEZOID ? TLDR_HERMITE_SIMPSON : TLDR_TRAPEZOID;
    if (harness_solve(prob_block_move, (void *)m, tx, 12, 0, &rx)) {
        tldr_status st = tldr_ocp_pack(o, &rx.sol, x2, &err);
        tap_ok(st == TLDR_ERR_INVALID, "round trip %s: pack refuses a %s solution (%s)", name, harness_tr_name(tx),
               st == TLDR_OK ? "accepted" : err.msg);
    } else {
        tap_ok(0, "round trip %s: %s solve", name, harness_tr_name(tx));
    }
    harness_run_free(&rx);
    /* warm start from the packed optimum: already optimal, so Ipopt stops at once (mu must still be driven down) */
    tldr_ocp_pack(o, &sol, x2, &err);
    ok = tldr_solver_solve(&nlp, &ss, x2, NULL, NULL, NULL, &res, &err) == TLDR_OK;
    tap_ok(ok && fabs(res.objective - sol.objective) <= 1e-9 * fabs(sol.objective),
           "round trip %s: re-solve from the packed optimum keeps J = %.12f (got %.12f, %d iterations)", name,
           sol.objective, res.objective, res.iterations);
out:
    tldr_solution_free(&sol);
    tldr_solution_free(&sol2);
    free(x);
    free(x2);
    tldr_ocp_free(o);
}

int main(void)
{
    tldr_model m;
    tldr_error err = {0};
    if (toy_double_integrator(&m, &err) != TLDR_OK) {
        tap_ok(0, "double integrator: %s", err.msg);
        return tap_done();
    }
    for (int t = 0; t < 2; t++) {
        interpolant_study(&m, (tldr_transcription)t);
        round_trip(&m, (tldr_transcription)t);
    }
    tldr_model_destroy(&m);
    return tap_done();
}
