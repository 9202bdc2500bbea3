/* The plan the replay compares with (report/verification.c) is a table of the schedule, 32 rows per collocation
 * interval, linear between rows. Checked on the committed results/obstacle schedule (two phases, the edge impact
 * between them) against the full schedule evaluation: at every collocation point and phase boundary, and at 4000
 * pseudo-random times, the roll angle, its rate, every rod's extension and the planned support force, and the phase.
 * The bounds are what the comparison can afford: the verdict's tolerances are 0.02 rad and millimetres. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "stored_replay.h"
#include "tap.h"

typedef struct worst {
    double theta_rad, theta_dot_radps, l_m, support_N;
    int phase_mismatch, n;
} worst;

/* Compares the table with the schedule at t_s; the schedule's phase is the later one at a boundary. */
static int compare(const tldr_verification *v, tldr_schedule *s, const tldr_task *t, double t_s, double *values,
                   worst *w, tldr_error *err)
{
    tldr_sim_plan_point pp;
    int ph = -1;
    if (tldr_verification_plan_at(v, t_s, &pp, err) != TLDR_OK || tldr_schedule_eval(s, t_s, values, &ph, err) != TLDR_OK)
        return 0;
    const int ns = tldr_schedule_find(s, "N_s"), rn = tldr_schedule_find(s, "R_n");
    const double sup = ns >= 0 && isfinite(values[ns]) ? values[ns] : rn >= 0 ? values[rn] : NAN;
    w->theta_rad = fmax(w->theta_rad, fabs(pp.theta_rad - values[tldr_schedule_find(s, "theta")]));
    w->theta_dot_radps = fmax(w->theta_dot_radps, fabs(pp.theta_dot_radps - values[tldr_schedule_find(s, "theta_dot")]));
    for (int i = 0; i < t->rods.K; i++)
        w->l_m = fmax(w->l_m, fabs(pp.l_m[i] - values[tldr_schedule_findf(s, "l_%d", i)]));
    if (isfinite(sup) || isfinite(pp.support_N)) w->support_N = fmax(w->support_N, fabs(pp.support_N - sup));
    if (!isfinite(w->support_N)) w->support_N = INFINITY;
    w->phase_mismatch += pp.phase != ph || pp.support != (tldr_support_mode)t->phase[ph].support;
    w->n++;
    return 1;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_verification_plan PROJECT_ROOT");
        return tap_done();
    }
    tldr_error err = {0};
    stored_replay r;
    double values[1024];
    if (!tap_ok(stored_replay_open(&r, argv[1], "obstacle", &err) == TLDR_OK &&
                    tldr_schedule_ncolumns(r.s.schedule) <= 1024,
                "the committed obstacle schedule loads and its verification sets up (%s)", err.msg))
        return tap_done();
    const tldr_verification *v = r.v;

    worst at_points = {0}, between = {0};
    int ok = 1;
    const tldr_solution *sol = tldr_schedule_solution(r.s.schedule);
    for (int p = 0; p < sol->nphases && ok; p++) {
        const tldr_phase_solution *ps = &sol->phases[p];
        for (int k = 0; k <= ps->intervals && ok; k++)
            ok = compare(v, r.s.schedule, r.s.task, ps->t0_s + ps->duration_s * ps->mesh[k], values, &at_points, &err);
    }
    uint64_t x = 0x9e3779b97f4a7c15u; /* xorshift64: the same times on every run */
    for (int j = 0; j < 4000 && ok; j++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        const double t_s = sol->final_time_s * (double)(x >> 11) / 9007199254740992.0;
        ok = compare(v, r.s.schedule, r.s.task, t_s, values, &between, &err);
    }
    tap_ok(ok, "the table and the schedule evaluate at %d + %d times (%s)", at_points.n, between.n, err.msg);
    tap_ok(at_points.theta_rad <= 1e-12 && at_points.l_m <= 1e-12 && at_points.support_N <= 1e-9 &&
           at_points.phase_mismatch == 0,
           "at the collocation points and phase boundaries the table is the schedule: theta %.2g rad, l %.2g m, "
           "support %.2g N, %d phase mismatches", at_points.theta_rad, at_points.l_m, at_points.support_N,
           at_points.phase_mismatch);
    tap_ok(between.theta_rad <= 1e-5 && between.theta_dot_radps <= 1e-3 && between.l_m <= 1e-5,
           "between them the roll angle is within %.2g rad (bound 1e-5), its rate %.2g rad/s (1e-3), the extensions "
           "%.2g m (1e-5; the export's own bound is 5e-5)", between.theta_rad, between.theta_dot_radps, between.l_m);
    tap_ok(between.support_N <= 0.05 && between.phase_mismatch == 0,
           "the planned support force within %.2g N (bound 0.05 N, 0.1 %% of the weight), the phase and support mode "
           "the schedule's at every time (%d mismatches)", between.support_N, between.phase_mismatch);
    stored_replay_free(&r);
    return tap_done();
}
