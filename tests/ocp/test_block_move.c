/* Block move (problems.c): p' = v, v' = a, (0,0) -> (1,0) in T = 1, min int a^2 dt: J* = 12, a* = 6 - 12t.
 *
 * Trapezoid: the discrete optimum converges to J* at second order; measured over N = 10, 20, 40, 80.
 * Hermite–Simpson: the exact solution is a cubic state with a linear control, which lies in the HS interpolant's
 * space (cubic states, quadratic controls) and satisfies the Simpson defects exactly; Simpson quadrature of the
 * quadratic a^2 is exact too. So HS reproduces J* for every N (asserted to 1e-8), and its convergence order is
 * measured on the brachistochrone (test_brachistochrone.c) instead. */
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
    const int Ns[] = {10, 20, 40, 80};
    const int count = (int)(sizeof Ns / sizeof Ns[0]);
    for (int t = 0; t < 2; t++) {
        const tldr_transcription tr = (tldr_transcription)t;
        const char *name = harness_tr_name(tr);
        harness_run d;
        harness_solve(prob_block_move, &m, tr, 5, 1, &d);
        tap_ok(d.ok && d.deriv_errors == 0, "block move %s N=5: converged, derivative test reports %d errors", name,
               d.deriv_errors);
        harness_run_free(&d);

        harness_study s;
        harness_study_run(prob_block_move, &m, tr, Ns, count, BLOCK_MOVE_J, "block move", &s);
        tap_ok(s.all_ok, "block move %s: all %d solves converged (%.2f s)", name, count, s.wall_s);
        if (tr == TLDR_TRAPEZOID) {
            /* measured err(20) = 0.1166 (~47/N^2): 2 % at N = 20 and 0.2 % at N = 80 leave ample margin */
            tap_close(s.objective[1], BLOCK_MOVE_J, 2e-2, "block move trapezoid N=20 J*");
            tap_close(s.objective[count - 1], BLOCK_MOVE_J, 2e-3, "block move trapezoid N=%d J*", Ns[count - 1]);
            const double order = harness_min_order(&s);
            tap_ok(order > 1.7, "block move trapezoid: convergence order %.3f > 1.7 over N = 10..80", order);
        } else {
            int exact = 1;
            for (int i = 0; i < count; i++) exact &= fabs(s.objective[i] - BLOCK_MOVE_J) <= 1e-8 * BLOCK_MOVE_J;
            tap_ok(exact, "block move hermite-simpson: J = 12 to 1e-8 at every N (max err %.2e)",
                   fmax(fmax(s.err[0], s.err[1]), fmax(s.err[2], s.err[3])));
        }
    }
    /* The output rows (objective on, path and final bounds on c = a v): the derivative test at a point where every
     * Hessian term is nonzero, and self-convergence |J(2N) - J(N)| decreasing. */
    for (int t = 0; t < 2; t++) {
        const tldr_transcription tr = (tldr_transcription)t;
        const char *name = harness_tr_name(tr);
        harness_run d;
        harness_solve(prob_block_move_power, &m, tr, 5, 1, &d);
        tap_ok(d.ok && d.deriv_errors == 0, "block move + power terms %s N=5: converged, derivative test reports %d "
               "errors", name, d.deriv_errors);
        harness_run_free(&d);
        harness_study s;
        harness_study_run(prob_block_move_power, &m, tr, Ns, count, NAN, "block move + power", &s);
        const double d1 = fabs(s.objective[1] - s.objective[0]), d2 = fabs(s.objective[2] - s.objective[1]),
                     d3 = fabs(s.objective[3] - s.objective[2]);
        tap_diag("block move + power %s: |J(2N) - J(N)| = %.3e, %.3e, %.3e", name, d1, d2, d3);
        tap_ok(s.all_ok && d2 < d1 && d3 < d2, "block move + power %s: converged at every N, self-convergent", name);
    }
    /* First- and last-point control bounds (u0, uf) hold at those points only: the pinned move has a = 0 there, its
     * other points free, and costs more than the free one. */
    for (int t = 0; t < 2; t++) {
        const tldr_transcription tr = (tldr_transcription)t;
        harness_run free_run, pinned;
        harness_solve(prob_block_move, &m, tr, 20, 0, &free_run);
        harness_solve(prob_block_move_pinned, &m, tr, 20, 1, &pinned);
        if (tap_ok(free_run.ok && pinned.ok && pinned.deriv_errors == 0, "pinned block move %s N=20: converged",
                   harness_tr_name(tr))) {
            const tldr_phase_solution *ps = &pinned.sol.phases[0];
            const double a0 = ps->u[0], af = ps->u[ps->npoints - 1], a1 = ps->u[1];
            tap_ok(fabs(a0) < 1e-8 && fabs(af) < 1e-8 && fabs(a1) > 1.0 && pinned.objective > free_run.objective,
                   "pinned block move %s: a = %.1e and %.1e at the ends, %.3f at the second point; J = %.4f > %.4f",
                   harness_tr_name(tr), a0, af, a1, pinned.objective, free_run.objective);
        }
        harness_run_free(&free_run);
        harness_run_free(&pinned);
    }
    /* The derivative test is not vacuous: a 10 % error in the output Hessian must be reported. */
    tldr_model bad;
    if (toy_double_integrator_bad_hessian(&bad, 1.1, &err) == TLDR_OK) {
        harness_run d;
        harness_solve(prob_block_move_power, &bad, TLDR_HERMITE_SIMPSON, 5, 1, &d);
        tap_ok(d.deriv_errors > 0, "derivative test catches a 10 %% error in the output Hessian (%d errors reported)",
               d.deriv_errors);
        harness_run_free(&d);
        tldr_model_destroy(&bad);
    } else {
        tap_ok(0, "bad-Hessian model: %s", err.msg);
    }
    tldr_model_destroy(&m);
    return tap_done();
}
