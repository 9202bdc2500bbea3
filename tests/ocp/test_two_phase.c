/* Two-phase minimum time with a free switching time and a state linkage (problems.c, prob_two_phase_min_time):
 * phase 0 may only accelerate (0 <= a <= 1), phase 1 only brake (-2 <= a <= 0), (0,0) -> (300,0), p and v linked
 * across the switch (tldr_ocp_link_all), min T0 + T1. Derivation in problems.c: T0* = 20 s (the bang-bang switch),
 * T1* = 10 s.
 *
 * Trapezoid: a = const per phase makes the discrete optimum the continuous one at every N; asserted against the
 * optimum with Ipopt's relaxed control bounds (HARNESS_BOUND_RELAX: a_max = 1 + 1e-8, b_max = 2 + 2e-8, so
 * T0 = 20 / sqrt(1 + 1e-8), T1 = T0 / 2) to 3e-8 s (measured 1e-10 .. 1e-8, growing with N: the
 * interior-point slack at the active bounds).
 *
 * Hermite–Simpson is NOT exact here, and its optimum lies BELOW 30 s (measured N = 5: T0 = 19.770, T1 = 10.226,
 * J = 29.9961): the control bounds hold only at the collocation points, and HS's quadratic control through the
 * first interval of phase 1 (u = 0, -2, -2 at its node, midpoint, node) dips to -2.25 between them, i.e. it brakes
 * harder than the bound allows. Two phases give the switch two independent control values, which is what makes
 * this profitable (the one-phase problem of test_min_time.c is exact with the switch on a node). The relaxation
 * vanishes as h -> 0: measured |J - 30| = 3.9e-3, 9.4e-4, 2.3e-4, 5.8e-5 (order 2) and |T0 - 20| = 0.23, 0.11,
 * 0.056, 0.028 (order 1) for N = 5, 10, 20, 40 per phase; asserted: both decrease, J order > 1.7, and at N = 40
 * twice the measured errors. */
#include <math.h>

#include "harness.h"
#include "problems.h"
#include "tap.h"
#include "toy_models.h"

/* The interpolant across the phase boundary: the later phase owns t = T0 (from the solution); p, v compared with
 * the exact bang-bang (scaled by 300 m and 20 m/s). */
static void check_boundary(const tldr_solution *sol, const char *name, double tol)
{
    tldr_error err;
    const double t0 = sol->phases[1].t0_s;
    const double ts[] = {10.0, t0 - 1e-9, t0, 25.0, sol->final_time_s + 1.0};
    const int want_phase[] = {0, 0, 1, 1, 1};
    double worst = 0;
    int phases_ok = 1;
    for (int k = 0; k < 5; k++) {
        const double t = fmin(ts[k], 30.0); /* beyond the end the interpolant clamps to the final state */
        const double p = t <= 20 ? 0.5 * t * t : 200 + 20 * (t - 20) - (t - 20) * (t - 20);
        const double v = t <= 20 ? t : 20 - 2 * (t - 20);
        double x[2];
        int ph = -1;
        if (tldr_solution_eval(sol, ts[k], &ph, x, NULL, &err) != TLDR_OK) { phases_ok = 0; continue; }
        phases_ok &= ph == want_phase[k];
        worst = fmax(worst, fmax(fabs(x[0] - p) / 300, fabs(x[1] - v) / 20));
    }
    tap_ok(phases_ok && worst < tol, "two-phase %s: interpolant picks the later phase at the switch and follows the "
           "bang-bang trajectory (max scaled err %.2e < %.0e)", name, worst, tol);
}

int main(void)
{
    tldr_model m;
    tldr_error err = {0};
    if (toy_double_integrator(&m, &err) != TLDR_OK) {
        tap_ok(0, "double integrator: %s", err.msg);
        return tap_done();
    }
    const double T0_relax = TWO_PHASE_T0 / sqrt(1 + HARNESS_BOUND_RELAX), T1_relax = 0.5 * T0_relax;
    const int Ns[] = {5, 10, 20, 40};
    enum { COUNT = 4 };
    for (int t = 0; t < 2; t++) {
        const tldr_transcription tr = (tldr_transcription)t;
        const char *name = harness_tr_name(tr);
        harness_run d;
        harness_solve(prob_two_phase_min_time, &m, tr, 4, 1, &d);
        tap_ok(d.ok && d.deriv_errors == 0, "two-phase %s N=4: converged, derivative test reports %d errors", name,
               d.deriv_errors);
        harness_run_free(&d);
        double eJ[COUNT], eT0[COUNT];
        int all_ok = 1, exact = 1;
        for (int i = 0; i < COUNT; i++) {
            harness_run r;
            eJ[i] = eT0[i] = NAN;
            if (!harness_solve(prob_two_phase_min_time, &m, tr, Ns[i], 0, &r)) { all_ok = 0; continue; }
            const double T0 = r.sol.phases[0].duration_s, T1 = r.sol.phases[1].duration_s;
            eJ[i] = fabs(r.objective - (TWO_PHASE_T0 + TWO_PHASE_T1));
            eT0[i] = fabs(T0 - TWO_PHASE_T0);
            tap_diag("two-phase %s N=%2d per phase: T0 = %.10f  T1 = %.10f  J = %.10f  |J-30| = %.2e  iters = %d  "
                     "ipopt %.3f s", name, Ns[i], T0, T1, r.objective, eJ[i], r.iterations, r.solve_s);
            exact &= fabs(T0 - T0_relax) < 3e-8 && fabs(T1 - T1_relax) < 3e-8 &&
                     fabs(r.objective - (T0_relax + T1_relax)) < 3e-8;
            /* HS measured 2.3e-5 at N = 20: the trajectory error is second order in the switch-time error */
            if (i == 2) check_boundary(&r.sol, name, tr == TLDR_TRAPEZOID ? 1e-6 : 1e-4);
            harness_run_free(&r);
        }
        tap_ok(all_ok, "two-phase %s: N = 5, 10, 20, 40 per phase converged", name);
        if (tr == TLDR_TRAPEZOID) {
            tap_ok(exact, "two-phase trapezoid: T0 = 20, T1 = 10, J = 30 (bound-relaxed) to 3e-8 s at every N");
        } else {
            int dec = 1;
            for (int i = 1; i < COUNT; i++) dec &= eJ[i] < eJ[i - 1] && eT0[i] < eT0[i - 1];
            const double order = log2(eJ[COUNT - 2] / eJ[COUNT - 1]);
            tap_ok(dec, "two-phase hermite-simpson: |J - 30| and |T0 - 20| decrease as N doubles");
            tap_ok(order > 1.7, "two-phase hermite-simpson: objective error order %.2f > 1.7 (N = 20 -> 40)", order);
            tap_ok(eJ[COUNT - 1] < 1.2e-4 && eT0[COUNT - 1] < 0.056,
                   "two-phase hermite-simpson N=40: |J - 30| = %.2e < 1.2e-4 s, |T0 - 20| = %.3f < 0.056 s",
                   eJ[COUNT - 1], eT0[COUNT - 1]);
        }
    }
    tldr_model_destroy(&m);
    return tap_done();
}
