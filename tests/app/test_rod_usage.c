/* summary.json's per-rod contact peaks on the committed rod schedules (results/roll, results/obstacle): the peak
 * ground force counts only points whose tip is within TLDR_TOUCHDOWN_GAP_M of the ground, and the largest force at a
 * point above that (the relaxed complementarity's force at a distance) is reported apart, with its gap and time.
 * Recomputed here from the schedule's columns. A force at a distance is what the final relaxation allows and no
 * more: lambda gap <= eps_final M g r at every such point, so it is at most eps_final M g r / TLDR_TOUCHDOWN_GAP_M
 * (0.16 N on the Moon obstacle, 0.98 N on the Earth roll). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "app/stored.h"
#include "report/rod_usage.h"
#include "tap.h"

static void check(const char *root, const char *name)
{
    char yaml[4096], dir[4096];
    snprintf(yaml, sizeof yaml, "%s/problems/%s.yaml", root, name);
    snprintf(dir, sizeof dir, "%s/results/%s", root, name);
    tldr_error err = {0};
    tldr_stored s;
    if (!tap_ok(tldr_stored_load(&s, yaml, dir, &err) == TLDR_OK, "%s: the committed schedule loads (%s)", name,
                err.msg))
        return;
    const int K = s.task->rods.K;
    tldr_rod_usage use[32];
    if (!tap_ok(K <= 32 && tldr_rod_usage_of(s.schedule, K, 1e-3 * s.task->rods.M * s.task->rods.g, use, &err) ==
                               TLDR_OK, "%s: rod usage (%s)", name, err.msg)) {
        tldr_stored_free(&s);
        return;
    }
    int same = 0, gaps = 0;
    double distant = 0.0, peak = 0.0, product = 0.0;
    const double Mg = s.task->rods.M * s.task->rods.g;
    const int nl = s.task->nladder; /* 0: no relaxation, and the check below fails */
    const double relax_Nm = nl > 0 ? s.task->ladder[nl - 1] * Mg * s.task->rods.r : 0.0; /* eps_final M g r */
    for (int i = 0; i < K; i++) {
        const int ig = tldr_schedule_findf(s.schedule, "gap_%d", i), il = tldr_schedule_findf(s.schedule, "lambda_%d", i);
        double near_max = 0.0, far_max = 0.0, far_gap = 0.0, far_t = 0.0;
        for (int ph = 0; ph < tldr_schedule_nphases(s.schedule); ph++)
            for (int q = 0; q < tldr_schedule_npoints(s.schedule, ph); q++) {
                const double lam = tldr_schedule_value(s.schedule, ph, q, il);
                const double gap = tldr_schedule_value(s.schedule, ph, q, ig);
                if (gap > TLDR_TOUCHDOWN_GAP_M) {
                    gaps++;
                    product = fmax(product, lam * gap);
                    if (lam > far_max) {
                        far_max = lam;
                        far_gap = gap;
                        far_t = tldr_schedule_time(s.schedule, ph, q);
                    }
                } else {
                    near_max = fmax(near_max, lam);
                }
            }
        same += use[i].peak_lambda_N == near_max && use[i].distant_lambda_N == far_max &&
                use[i].distant_gap_m == far_gap && use[i].distant_at_s == far_t;
        distant = fmax(distant, far_max);
        peak = fmax(peak, near_max);
    }
    tap_ok(gaps > 0 && peak > 1.0, "%s: the schedule has tips in the air and pushing tips (peak %.2f N)", name, peak);
    tap_ok(same == K, "%s: peak and distant forces split at the %.0e m gap as recomputed (%d of %d rods)", name,
           TLDR_TOUCHDOWN_GAP_M, same, K);
    tap_ok(nl > 0 && product <= relax_Nm * (1 + 1e-3) && distant <= relax_Nm / TLDR_TOUCHDOWN_GAP_M,
           "%s: above the gap tolerance the largest force is %.4f N and the largest lambda gap %.3g N m, within the "
           "final relaxation eps M g r = %.3g N m", name, distant, product, relax_Nm);
    tldr_stored_free(&s);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_rod_usage PROJECT_ROOT");
        return tap_done();
    }
    check(argv[1], "roll");
    check(argv[1], "obstacle");
    return tap_done();
}
