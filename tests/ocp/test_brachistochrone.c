/* Brachistochrone (problems.c): x' = v sin u, y' = v cos u, v' = g cos u (y down), g = 10, from rest at the
 * origin to x = y = 2, min T. Reference: the cycloid through the end point, from its closed form (cycloid_time:
 * bisection for theta_f, R = y / (1 - cos theta_f), T* = theta_f sqrt(R / g)). The optimal trajectory is smooth
 * (u = phi/2 with phi = t sqrt(g/R)), so both transcriptions show their design order on it:
 * the Hermite–Simpson order measured here is the suite's HS order check. */
#include <math.h>

#include "harness.h"
#include "problems.h"
#include "tap.h"
#include "toy_models.h"

/* Max distance [m] between the interpolated path and the cycloid x = R (phi - sin phi), y = R (1 - cos phi),
 * phi = t sqrt(g / R), over 101 times in [0, T*], and the final-speed error against energy, v = sqrt(2 g y). */
static void path_errors(const tldr_solution *sol, double R, double Tstar, double *path_m, double *speed_mps)
{
    tldr_error err;
    *path_m = 0;
    for (int k = 0; k <= 100; k++) {
        const double t = Tstar * k / 100.0, phi = t * sqrt(BRACH_G / R);
        double x[3];
        if (tldr_solution_eval(sol, t, NULL, x, NULL, &err) != TLDR_OK) { *path_m = INFINITY; break; }
        *path_m = fmax(*path_m, hypot(x[0] - R * (phi - sin(phi)), x[1] - R * (1 - cos(phi))));
    }
    const tldr_phase_solution *ps = &sol->phases[0];
    const double *xf = ps->x + (size_t)(ps->npoints - 1) * 3;
    *speed_mps = fabs(xf[2] - sqrt(2 * BRACH_G * xf[1]));
}

int main(void)
{
    tldr_model m;
    tldr_error err = {0};
    if (toy_brachistochrone(&m, BRACH_G, &err) != TLDR_OK) {
        tap_ok(0, "brachistochrone model: %s", err.msg);
        return tap_done();
    }
    double th, R;
    const double Tstar = cycloid_time(BRACH_TARGET_M, BRACH_TARGET_M, BRACH_G, &th, &R);
    const double resid = (th - sin(th)) / (1 - cos(th)) - 1.0;
    tap_diag("cycloid: theta_f = %.15f rad, R = %.15f m, T* = %.15f s (residual %.1e)", th, R, Tstar, resid);
    tap_ok(isfinite(Tstar) && fabs(resid) < 1e-11 && fabs(R * (th - sin(th)) - BRACH_TARGET_M) < 1e-11,
           "cycloid reference passes through (2, 2)");
    const int Ns[] = {10, 20, 40, 80};
    const int count = (int)(sizeof Ns / sizeof Ns[0]);
    for (int t = 0; t < 2; t++) {
        const tldr_transcription tr = (tldr_transcription)t;
        const char *name = harness_tr_name(tr);
        harness_run d;
        harness_solve(prob_brachistochrone, &m, tr, 6, 1, &d);
        tap_ok(d.ok && d.deriv_errors == 0, "brachistochrone %s N=6: converged, derivative test reports %d errors",
               name, d.deriv_errors);
        harness_run_free(&d);
        harness_study s;
        harness_study_run(prob_brachistochrone, &m, tr, Ns, count, Tstar, "brachistochrone", &s);
        tap_ok(s.all_ok, "brachistochrone %s: all solves converged (%.2f s)", name, s.wall_s);
        const double order = harness_min_order(&s);
        tap_ok(order > (tr == TLDR_TRAPEZOID ? 1.7 : 3.0), "brachistochrone %s: convergence order %.3f > %s", name,
               order, tr == TLDR_TRAPEZOID ? "1.7" : "3");
        /* measured N = 80 relative errors: trapezoid 9.3e-6, HS 3.0e-11 */
        tap_close(s.objective[count - 1], Tstar, tr == TLDR_TRAPEZOID ? 2e-5 : 1e-9, "brachistochrone %s N=80 T*",
                  name);
        harness_run r;
        if (harness_solve(prob_brachistochrone, &m, tr, 40, 0, &r)) {
            double path, speed;
            path_errors(&r.sol, R, Tstar, &path, &speed);
            tap_diag("brachistochrone %s N=40: max distance to the cycloid %.3e m, final speed error %.3e m/s", name,
                     path, speed);
            /* measured: trapezoid 9.5e-4 m, 7.1e-4 m/s; HS 2.3e-7 m, 7.1e-9 m/s; tolerances about twice that */
            tap_ok(path < (tr == TLDR_TRAPEZOID ? 2e-3 : 5e-7) && speed < (tr == TLDR_TRAPEZOID ? 1.5e-3 : 1.5e-8),
                   "brachistochrone %s N=40: interpolated path on the cycloid (%.2e m), energy kept (%.2e m/s)", name,
                   path, speed);
        } else {
            tap_ok(0, "brachistochrone %s N=40: solve", name);
        }
        harness_run_free(&r);
    }
    tldr_model_destroy(&m);
    return tap_done();
}
