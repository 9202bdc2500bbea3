/* The ideal pusher (src/model/ideal_push.h) through the C API: M = 25 kg, I = 1.6 kg m^2, r = 0.4 m, so
 * m_eff = M + I/r^2 = 35 kg; rest-to-rest over D = 1 m (problems.c, prob_ideal_push).
 *   min time, |F| <= 10 N:  T* = 2 sqrt(D m_eff / F_max) = 3.741657 s (bang-bang, switch at T/2);
 *   min int F^2 at T = 4 s: J* = 12 m_eff^2 D^2 / T^3 = 229.6875 N^2 s (the scaled block move).
 *
 * Min time (measured, N = 50, 100, 200): trapezoid err 1.5e-3, 3.7e-4, 9.4e-5 s. For even N the switch
 * is a node and HS is exact: against T_relax = T* / sqrt(1 + 1e-8) (force bound loosened by HARNESS_BOUND_RELAX)
 * it is off by 0.9e-8, 1.8e-8, 3.6e-8 s for N = 50, 100, 200 (interior-point slack at the ~N/2 active points;
 * asserted < 1e-7 s).
 * With odd N (25, 51, 101, 201) the switch is inside an interval and both converge at order ~2:
 * trapezoid 3.0e-3 .. 4.6e-5 s, HS 1.0e-3 .. 1.5e-5 s.
 * Min effort: HS is exact (cubic state, linear force); trapezoid order 1.98, 0.062 % at N = 80. */
#include <math.h>

#include "harness.h"
#include "model/ideal_push.h"
#include "problems.h"
#include "tap.h"

int main(void)
{
    tldr_model m;
    tldr_error err = {0};
    const tldr_ideal_push_params par = {.radius_m = 0.4, .mass_kg = 25.0, .inertia_kgm2 = 1.6};
    if (tldr_ideal_push_create(&m, &par, &err) != TLDR_OK) {
        tap_ok(0, "ideal push: %s", err.msg);
        return tap_done();
    }
    const double meff = tldr_ideal_push_effective_mass(&par);
    tap_close(meff, 35.0, 1e-14, "m_eff = M + I/r^2");
    ideal_push_task tt = {&m, meff, 1.0, 10.0, NAN, 1}, te = {&m, meff, 1.0, NAN, 4.0, 0};
    const double Tstar = 2 * sqrt(tt.distance_m * meff / tt.force_max_N);
    const double T_relax = Tstar / sqrt(1 + HARNESS_BOUND_RELAX);
    const double Jstar = 12 * meff * meff * te.distance_m * te.distance_m / pow(te.duration_s, 3);
    tap_diag("ideal push: T* = %.9f s (bound-relaxed %.9f s), J* = %.9f N^2 s", Tstar, T_relax, Jstar);
    const int Nt[] = {50, 100, 200}, No[] = {25, 51, 101, 201}, Ne[] = {10, 20, 40, 80};
    for (int t = 0; t < 2; t++) {
        const tldr_transcription tr = (tldr_transcription)t;
        const char *name = harness_tr_name(tr);
        for (int k = 0; k < 2; k++) {
            harness_run d;
            harness_solve(prob_ideal_push, k ? (void *)&te : (void *)&tt, tr, 6, 1, &d);
            tap_ok(d.ok && d.deriv_errors == 0, "ideal push %s %s N=6: converged, derivative test reports %d errors",
                   k ? "min-effort" : "min-time", name, d.deriv_errors);
            harness_run_free(&d);
        }

        harness_study s, so;
        harness_study_run(prob_ideal_push, &tt, tr, Nt, 3, Tstar, "ideal push min-time (even N)", &s);
        tap_ok(s.all_ok, "ideal push min-time %s: all solves converged", name);
        tap_close(s.objective[1], Tstar, 1e-2, "ideal push min-time %s N=100 within 1 %%", name);
        if (tr == TLDR_TRAPEZOID) {
            tap_ok(harness_err_decreasing(&s), "ideal push min-time trapezoid, even N: error decreases (%.2e %.2e "
                   "%.2e)", s.err[0], s.err[1], s.err[2]);
        } else {
            int exact = 1;
            for (int i = 0; i < 3; i++) exact &= fabs(s.objective[i] - T_relax) < 1e-7;
            tap_ok(exact, "ideal push min-time hermite-simpson, even N (switch on a node): exact, |T - T_relax| = "
                   "%.1e, %.1e, %.1e < 1e-7 s", fabs(s.objective[0] - T_relax), fabs(s.objective[1] - T_relax),
                   fabs(s.objective[2] - T_relax));
        }
        harness_study_run(prob_ideal_push, &tt, tr, No, 4, Tstar, "ideal push min-time (odd N)", &so);
        tap_ok(so.all_ok && harness_err_decreasing(&so), "ideal push min-time %s, odd N (switch inside an interval): "
               "error decreases (%.2e %.2e %.2e %.2e)", name, so.err[0], so.err[1], so.err[2], so.err[3]);
        tap_ok(so.err[2] < 1e-2 * Tstar, "ideal push min-time %s N=101 within 1 %% (rel err %.1e)", name,
               so.err[2] / Tstar);

        harness_study e;
        harness_study_run(prob_ideal_push, &te, tr, Ne, 4, Jstar, "ideal push min-effort", &e);
        tap_ok(e.all_ok, "ideal push min-effort %s: all solves converged", name);
        if (tr == TLDR_TRAPEZOID) {
            tap_close(e.objective[3], Jstar, 1e-3, "ideal push min-effort trapezoid N=80 within 0.1 %%");
            const double order = harness_min_order(&e);
            tap_ok(order > 1.7, "ideal push min-effort trapezoid: convergence order %.3f > 1.7", order);
        } else {
            int exact = 1;
            for (int i = 0; i < 4; i++) exact &= fabs(e.objective[i] - Jstar) <= 1e-8 * Jstar;
            tap_ok(exact, "ideal push min-effort hermite-simpson: J* to 1e-8 at every N (solution in the HS space)");
        }
    }
    /* The bang-bang's shape (shared/docs/model.md: switch 1.870829 s, peak 0.534522 m/s). With the switch on a node
     * HS's T is exact, but the trajectory is not unique: T does not depend on the switch node's control c (Ipopt
     * returns the centre of [-F_max, F_max], c = 0: measured 6e-14 N at N = 100). The interval ending at the switch
     * then carries (F, F, c) and gains (h/6)(F - c)/m_eff less speed than the bang-bang, so the peak speed is short by
     * v_peak (1 - c/F_max) / (3N), exactly v_peak / (3N) for c = 0 (measured 3.3 % at N = 10, 0.33 % at N = 100).
     * Asserted: the peak sits at T* / 2 and its deficit is within the whole family's bound 2 v_peak / (3N). */
    harness_run r;
    const int Np = 100;
    if (harness_solve(prob_ideal_push, &tt, TLDR_HERMITE_SIMPSON, Np, 0, &r)) {
        const tldr_phase_solution *ps = &r.sol.phases[0];
        int qmax = 0;
        for (int q = 1; q < ps->npoints; q++)
            if (ps->x[2 * q + 1] > ps->x[2 * qmax + 1]) qmax = q;
        const double v_peak = tt.force_max_N / meff * Tstar / 2, deficit = v_peak - ps->x[2 * qmax + 1];
        tap_diag("ideal push min-time HS N=%d: peak v = %.9f m/s at t = %.9f s, switch-node F = %.2e N (bang-bang "
                 "%.9f m/s at %.9f s; deficit %.4e = %.6f x v_peak/(3N))", Np, ps->x[2 * qmax + 1], ps->t[qmax],
                 ps->u[qmax], v_peak, Tstar / 2, deficit, deficit / (v_peak / (3.0 * Np)));
        tap_ok(fabs(ps->t[qmax] - Tstar / 2) < 1e-7 && deficit >= -1e-9 && deficit <= 2 * v_peak / (3.0 * Np) + 1e-9,
               "ideal push min-time hermite-simpson N=%d: peak speed at the switch (%.6f s), %.4e m/s short of the "
               "bang-bang's %.6f m/s, within 2 v_peak/(3N) = %.4e", Np, ps->t[qmax], deficit, v_peak,
               2 * v_peak / (3.0 * Np));
    } else {
        tap_ok(0, "ideal push min-time hermite-simpson N=%d: solve", Np);
    }
    harness_run_free(&r);
    tldr_model_destroy(&m);
    return tap_done();
}
