/* Minimum-time double integrator (problems.c): -2 <= a <= 1, (0,0) -> (300,0), min T: T* = 30 s, bang-bang with
 * the switch at 20 s = 2T/3.
 *
 * Convergence is not smooth (the control jumps). With N not a multiple of 3 the switch lies inside an interval;
 * measured over N = 10, 20, 40, 80 both transcriptions converge at order 2.00 (trapezoid err 2.7e-1 .. 4.1e-3,
 * HS 3.8e-2 .. 5.9e-4); asserted: the error decreases at every doubling and the N = 80 error is below twice the
 * measured one (trapezoid 8.2e-3, HS 1.2e-3). With N a multiple of 3 the switch is a node and HS is exact:
 * the bang-bang solution (a constant per interval, p quadratic) satisfies every HS defect. Exact means against the
 * optimum of the problem Ipopt sees, with the control bounds loosened by HARNESS_BOUND_RELAX:
 * T_relax = sqrt(2 D (1/a_max + 1/b_max)) with a_max = 1 + 1e-8, b_max = 2 + 2e-8, i.e. 30 - 1.5e-7 s. */
#include <math.h>

#include "harness.h"
#include "problems.h"
#include "tap.h"
#include "toy_models.h"

int main(void)
{
    tldr_model m;
    tldr_error err = {0};
    if (toy_double_integrator(&m, &err) != TLDR_OK) {
        tap_ok(0, "double integrator: %s", err.msg);
        return tap_done();
    }
    const double a_max = 1 + HARNESS_BOUND_RELAX, b_max = 2 * (1 + HARNESS_BOUND_RELAX);
    const double T_relax = sqrt(2 * 300.0 * (1 / a_max + 1 / b_max));
    tap_diag("min-time: T* = %.12f s, optimum with Ipopt-relaxed control bounds T_relax = %.12f s", MIN_TIME_DI_T,
             T_relax);
    const int Ns[] = {10, 20, 40, 80};
    const int count = (int)(sizeof Ns / sizeof Ns[0]);
    const double tol80[2] = {8.2e-3, 1.2e-3}; /* s: twice the measured N = 80 error, see above */
    for (int t = 0; t < 2; t++) {
        const tldr_transcription tr = (tldr_transcription)t;
        const char *name = harness_tr_name(tr);
        harness_run d;
        harness_solve(prob_min_time_di, &m, tr, 6, 1, &d);
        tap_ok(d.ok && d.deriv_errors == 0, "min-time %s N=6: converged, derivative test reports %d errors", name,
               d.deriv_errors);
        harness_run_free(&d);
        harness_study s;
        harness_study_run(prob_min_time_di, &m, tr, Ns, count, MIN_TIME_DI_T, "min-time", &s);
        tap_ok(s.all_ok, "min-time %s: all solves converged (%.2f s)", name, s.wall_s);
        tap_ok(harness_err_decreasing(&s), "min-time %s: error decreases as N doubles (%.2e %.2e %.2e %.2e)", name,
               s.err[0], s.err[1], s.err[2], s.err[3]);
        tap_close(s.objective[count - 1], MIN_TIME_DI_T, tol80[t] / MIN_TIME_DI_T, "min-time %s N=80 T*", name);
    }
    const int Ms[] = {12, 24, 48};
    harness_study s3;
    harness_study_run(prob_min_time_di, &m, TLDR_HERMITE_SIMPSON, Ms, 3, T_relax, "min-time (switch on a node)", &s3);
    tap_ok(s3.all_ok && s3.err[0] < 3e-8 && s3.err[1] < 3e-8 && s3.err[2] < 3e-8,
           "min-time hermite-simpson N=12,24,48: exact (|T - T_relax| = %.1e, %.1e, %.1e < 3e-8 s)", s3.err[0],
           s3.err[1], s3.err[2]);
    tldr_model_destroy(&m);
    return tap_done();
}
