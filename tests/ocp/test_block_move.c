/* Block move and minimum-time double integrator through the C API, both transcriptions. */
#include <math.h>
#include <stdlib.h>

#include "ocp/ocp.h"
#include "solver/solver.h"
#include "tap.h"
#include "toy_models.h"

typedef struct run { double obj; int iters; int ok; double secs; } run;

/* Block move: p' = v, v' = a, (0,0) -> (1,0) in T = 1, min int a^2 dt: J* = 12, a*(t) = 6 - 12 t. */
static run block_move(tldr_transcription tr, int N, int deriv_test)
{
    run r = {NAN, 0, 0, 0};
    tldr_model m;
    tldr_error err = {0};
    toy_double_integrator(&m, &err);
    tldr_ocp_settings s;
    tldr_ocp_settings_default(&s);
    s.transcription = tr;
    tldr_ocp *o;
    tldr_phase *ph;
    tldr_ocp_create(&o, &s, &err);
    tldr_ocp_add_phase(o, &m, N, &ph, &err);
    ph->duration_lo_s = ph->duration_hi_s = 1.0;
    ph->x0_lo[0] = ph->x0_hi[0] = 0; ph->x0_lo[1] = ph->x0_hi[1] = 0;
    ph->xf_lo[0] = ph->xf_hi[0] = 1; ph->xf_lo[1] = ph->xf_hi[1] = 0;
    ph->lag_quad[2] = 1.0;
    if (tldr_ocp_build(o, &err) != TLDR_OK) { tap_diag("build: %s", err.msg); goto out; }
    tldr_nlp nlp;
    tldr_ocp_nlp(o, &nlp, &err);
    double *x = malloc(sizeof(double) * (size_t)nlp.n);
    tldr_ocp_initial_guess(o, x, &err);
    tldr_solver_settings ss;
    tldr_solver_settings_default(&ss);
    ss.derivative_test = deriv_test;
    tldr_solver_result res;
    tldr_status st = tldr_solver_solve(&nlp, &ss, x, NULL, NULL, NULL, &res, &err);
    if (st != TLDR_OK) tap_diag("solve: %s", err.msg);
    r.obj = res.objective; r.iters = res.iterations; r.ok = st == TLDR_OK; r.secs = res.solve_seconds;
    if (deriv_test) r.iters = res.derivative_test_errors;
    free(x);
out:
    tldr_ocp_free(o);
    tldr_model_destroy(&m);
    return r;
}

int main(void)
{
    const char *names[2] = {"trapezoid", "hermite-simpson"};
    for (int t = 0; t < 2; t++) {
        run r = block_move((tldr_transcription)t, 20, 0);
        tap_ok(r.ok, "block move %s N=20 converged (%d iterations, %.3f s)", names[t], r.iters, r.secs);
        tap_close(r.obj, 12.0, t == 0 ? 2e-2 : 1e-8, "block move %s J*", names[t]);
        run d = block_move((tldr_transcription)t, 5, 1);
        tap_ok(d.iters == 0, "block move %s: Ipopt derivative test reports %d errors", names[t], d.iters);
    }
    return tap_done();
}
