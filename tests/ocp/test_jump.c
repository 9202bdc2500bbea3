/* Phases joined by a jump map (tldr_ocp_link_map) solved by Ipopt: converges under both transcriptions, the jump
 * holds at the optimum, and Ipopt's second-order derivative test (which sees the jump's Hessian entries summed into
 * the previous phase's last block) reports no error.
 * Problem: double integrator, phase 1 from rest at p = 0 for 0.5 s, jump (p, v) -> (p, v/2 + p^2/10), phase 2 for
 * 0.5 s to rest at p = 1, minimise the integral of u^2 over both phases. */
#include <math.h>
#include <stdlib.h>

#include "ocp/ocp.h"
#include "solver/solver.h"
#include "tap.h"
#include "toy_models.h"

static void run(tldr_transcription tr, int N, int deriv_test)
{
    const char *name = tr == TLDR_TRAPEZOID ? "trapezoid" : "hermite-simpson";
    tldr_model di, jm;
    tldr_error err = {0};
    toy_double_integrator(&di, &err);
    toy_jump_map(&jm, &err);
    tldr_ocp_settings s;
    tldr_ocp_settings_default(&s);
    s.transcription = tr;
    tldr_ocp *o;
    tldr_phase *a, *b;
    tldr_ocp_create(&o, &s, &err);
    tldr_ocp_add_phase(o, &di, N, &a, &err);
    tldr_ocp_add_phase(o, &di, N, &b, &err);
    a->duration_lo_s = a->duration_hi_s = b->duration_lo_s = b->duration_hi_s = 0.5;
    a->x0_lo[0] = a->x0_hi[0] = a->x0_lo[1] = a->x0_hi[1] = 0;
    b->xf_lo[0] = b->xf_hi[0] = 1;
    b->xf_lo[1] = b->xf_hi[1] = 0;
    a->lag_quad[2] = b->lag_quad[2] = 1.0;
    tldr_ocp_link_map(o, 1, &jm, &err);
    tldr_status st = tldr_ocp_build(o, &err);
    tldr_nlp nlp;
    if (st == TLDR_OK) st = tldr_ocp_nlp(o, &nlp, &err);
    double *x = st == TLDR_OK ? malloc(sizeof(double) * (size_t)nlp.n) : NULL;
    if (x) tldr_ocp_initial_guess(o, x, &err);
    tldr_solver_settings ss;
    tldr_solver_settings_default(&ss);
    ss.derivative_test = deriv_test;
    tldr_solver_result res = {0};
    if (x) st = tldr_solver_solve(&nlp, &ss, x, NULL, NULL, NULL, &res, &err);
    tap_ok(st == TLDR_OK, "%s N=%d: solved (%s; %d iterations, objective %.9f)", name, N, err.msg, res.iterations,
           res.objective);
    if (deriv_test) tap_ok(res.derivative_test_errors == 0, "%s: derivative test errors %d", name, res.derivative_test_errors);
    tldr_solution sol;
    if (st == TLDR_OK && tldr_ocp_extract(o, x, &sol, &err) == TLDR_OK) {
        const tldr_phase_solution *pa = &sol.phases[0], *pb = &sol.phases[1];
        const double *xe = pa->x + (size_t)(pa->npoints - 1) * pa->nx, *xs = pb->x;
        double want = 0.5 * xe[1] + 0.1 * xe[0] * xe[0];
        tap_ok(fabs(xs[0] - xe[0]) < 1e-8 && fabs(xs[1] - want) < 1e-8,
               "%s: the jump holds at the optimum (v+ = %.6f, v-/2 + p^2/10 = %.6f)", name, xs[1], want);
        tldr_solution_free(&sol);
    }
    free(x);
    tldr_ocp_free(o);
    tldr_model_destroy(&di);
    tldr_model_destroy(&jm);
}

int main(void)
{
    run(TLDR_TRAPEZOID, 20, 0);
    run(TLDR_HERMITE_SIMPSON, 20, 0);
    run(TLDR_TRAPEZOID, 4, 1);
    run(TLDR_HERMITE_SIMPSON, 4, 1);
    return tap_done();
}
