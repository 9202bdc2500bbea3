/* Bryson–Denham (problems.c): double integrator, x(0) = (0, 1), x(1) = (0, -1), p <= l = 1/9, min 1/2 int a^2:
 * J* = 4/(9 l) = 4, with the state constraint active on [3l, 1 - 3l] = [1/3, 2/3] and corners in the control at the
 * junctions.
 *
 * Reference actually solved: Ipopt loosens the bound to l + 1e-8 (HARNESS_BOUND_RELAX), whose optimum is
 * J_relax = 4 / (9 (l + 1e-8)) = 4 - 3.6e-7. HS reaches this to ~1e-9 when the junctions are nodes, so the
 * convergence studies measure the error against J_relax (the continuous problem Ipopt sees), while the optimum is
 * asserted against the true J* = 4.
 *
 * Measured (N = 10, 20, 40, 80, junctions inside intervals):
 *   trapezoid  |J - J_relax| = 3.6e-1, 8.3e-2, 2.2e-2, 5.5e-3  (order ~2 even here: the error is dominated by the
 *              smooth arcs; the corners contribute at higher order)
 *   HS         |J - J_relax| = 4.9e-4, 3.0e-5, 1.2e-5, 3.1e-7  (irregular: it depends on where 1/3 falls in an
 *              interval, so only the decrease is asserted)
 * Tolerances on J* at N = 80: trapezoid 2e-3 relative (measured 1.4e-3: the O(h^2) error, ~35/N^2 absolute),
 * HS 1e-6 absolute (measured discretisation 3.1e-7 plus the 3.6e-7 bound relaxation). */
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
    const double l = BRYSON_DENHAM_L;
    const double J_relax = 4.0 / (9.0 * (l + HARNESS_BOUND_RELAX * fmax(1.0, l)));
    tap_diag("bryson-denham: J* = %.12f, optimum of the Ipopt-relaxed bound J_relax = %.12f", BRYSON_DENHAM_J,
             J_relax);
    const int Ns[] = {10, 20, 40, 80};
    const int count = (int)(sizeof Ns / sizeof Ns[0]);
    for (int t = 0; t < 2; t++) {
        const tldr_transcription tr = (tldr_transcription)t;
        const char *name = harness_tr_name(tr);
        harness_run d;
        harness_solve(prob_bryson_denham, &m, tr, 6, 1, &d);
        tap_ok(d.ok && d.deriv_errors == 0, "bryson-denham %s N=6: converged, derivative test reports %d errors", name,
               d.deriv_errors);
        harness_run_free(&d);

        harness_study s;
        harness_study_run(prob_bryson_denham, &m, tr, Ns, count, J_relax, "bryson-denham", &s);
        tap_ok(s.all_ok, "bryson-denham %s: all solves converged (%.2f s)", name, s.wall_s);
        tap_ok(harness_err_decreasing(&s), "bryson-denham %s: error decreases as N doubles (%.2e %.2e %.2e %.2e)",
               name, s.err[0], s.err[1], s.err[2], s.err[3]);
        if (tr == TLDR_TRAPEZOID)
            tap_close(s.objective[count - 1], BRYSON_DENHAM_J, 2e-3, "bryson-denham trapezoid N=80 J*");
        else
            tap_close(s.objective[count - 1], BRYSON_DENHAM_J, 1e-6 / BRYSON_DENHAM_J, "bryson-denham hermite-simpson "
                      "N=80 J*");
    }
    /* With N a multiple of 3 the junctions t = 1/3, 2/3 are nodes and the exact solution (piecewise cubic p,
     * linear a) is in the HS space on every interval: HS is exact up to solver tolerance (measured 1.2e-9,
     * 3.5e-9, 5.7e-9 for N = 12, 24, 48: the interior-point residual grows with the number of active points). */
    const int Ms[] = {12, 24, 48};
    harness_study s3;
    harness_study_run(prob_bryson_denham, &m, TLDR_HERMITE_SIMPSON, Ms, 3, J_relax, "bryson-denham (junctions on "
                      "nodes)", &s3);
    tap_ok(s3.all_ok && s3.err[0] < 1e-8 && s3.err[1] < 1e-8 && s3.err[2] < 1e-8,
           "bryson-denham hermite-simpson N=12,24,48: exact (|J - J_relax| = %.1e, %.1e, %.1e < 1e-8)", s3.err[0],
           s3.err[1], s3.err[2]);
    tldr_model_destroy(&m);
    return tap_done();
}
