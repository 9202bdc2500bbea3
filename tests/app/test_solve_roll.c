/* The walking skeleton end to end (YAML -> task -> Ipopt -> solution) against the ideal pusher's closed forms:
 *   min-time rest-to-rest  t* = 2 sqrt(D m_eff / F_max)      (3.741657 s for D = 1 m, F_max = 10 N)
 *   min-effort at fixed T  J* = 12 m_eff^2 D^2 / T^3         (229.6875 N^2 s for D = 1 m, T = 4 s)
 * with m_eff = M + I/r^2 = 35 kg (M = 25 kg, I = 1.6 kg m^2, r = 0.4 m). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "solve_util.h"
#include "tap.h"

static const char *problems_dir;

static double solve_file(const char *file, int intervals, int method, int *iters, double *secs)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", problems_dir, file);
    tldr_problem p;
    tldr_error err = {0};
    if (tldr_problem_load(path, &p, &err) != TLDR_OK) {
        tap_diag("load: %s", err.msg);
        return NAN;
    }
    if (intervals > 0) p.transcription.intervals = intervals;
    if (method >= 0) p.transcription.method = (tldr_transcription_kind)method;
    solved sv;
    double obj = NAN;
    if (solve_problem(&p, &sv) == TLDR_OK) {
        obj = sv.res.final.solution.objective;
        *iters = sv.res.record.iterations;
        *secs = sv.res.record.solve_seconds;
    } else {
        tap_diag("solve %s: %s", file, sv.err.msg);
    }
    solved_free(&sv);
    return obj;
}

int main(int argc, char **argv)
{
    problems_dir = argc > 1 ? argv[1] : "problems";
    const double meff = 25.0 + 1.6 / (0.4 * 0.4);
    const double tstar = 2 * sqrt(1.0 * meff / 10.0), jstar = 12 * meff * meff / 64.0;
    tap_close(tstar, 3.741657, 1e-6, "closed form t* (sanity)");
    tap_close(jstar, 229.6875, 1e-12, "closed form J* (sanity)");

    const char *mname[2] = {"trapezoid", "hermite-simpson"};
    for (int m = 0; m < 2; m++) {
        int it = 0;
        double secs = 0;
        double t100 = solve_file("roll-ideal.yaml", 100, m, &it, &secs);
        tap_diag("roll-ideal.yaml %s N=100: t_f = %.9f s (err %.2e), %d iterations, %.3f s", mname[m], t100,
                 fabs(t100 - tstar) / tstar, it, secs);
        tap_close(t100, tstar, 1e-2, "min-time %s N=100 within 1%%", mname[m]);
        double prev = INFINITY;
        int shrinking = 1;
        for (int N = 10; N <= 80; N *= 2) {
            double t = solve_file("roll-ideal.yaml", N, m, &it, &secs);
            double e = fabs(t - tstar);
            tap_diag("  min-time %s N=%d: t_f = %.9f, err %.3e, %d iterations", mname[m], N, t, e, it);
            if (!(e <= 1.01 * prev || e < 1e-7 * tstar)) shrinking = 0; /* below 1e-7: at the solver tolerance */
            prev = e;
        }
        tap_ok(shrinking, "min-time %s: error does not grow as N doubles 10 -> 80", mname[m]);

        double j = solve_file("roll-effort.yaml", 100, m, &it, &secs);
        tap_diag("roll-effort.yaml %s N=100: J = %.9f N^2 s (err %.2e), %d iterations, %.3f s", mname[m], j,
                 fabs(j - jstar) / jstar, it, secs);
        tap_close(j, jstar, 1e-3, "min-effort %s N=100 within 0.1%%", mname[m]);
        double e10 = fabs(solve_file("roll-effort.yaml", 10, m, &it, &secs) - jstar);
        double e20 = fabs(solve_file("roll-effort.yaml", 20, m, &it, &secs) - jstar);
        tap_diag("  min-effort %s: err N=10 %.3e, N=20 %.3e", mname[m], e10, e20);
        tap_ok(e20 < e10 || e20 < 1e-9 * jstar, "min-effort %s: error shrinks from N=10 to N=20", mname[m]);
    }
    return tap_done();
}
