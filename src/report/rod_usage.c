#include "report/rod_usage.h"

#include <math.h>
#include <string.h>

tldr_status tldr_rod_usage_of(const tldr_schedule *s, int K, double threshold_N, tldr_rod_usage *usage,
                              tldr_error *err)
{
    for (int i = 0; i < K; i++) {
        tldr_rod_usage *u = &usage[i];
        memset(u, 0, sizeof *u);
        const int il = tldr_schedule_findf(s, "lambda_%d", i), iF = tldr_schedule_findf(s, "F_%d", i);
        const int ie = tldr_schedule_findf(s, "l_%d", i);
        const int ig = tldr_schedule_findf(s, "gap_%d", i), iv = tldr_schedule_findf(s, "vn_%d", i);
        if (il < 0 || iF < 0 || ie < 0)
            return tldr_error_set(err, TLDR_ERR_INVALID, "report: rod %d not in the schedule", i);
        for (int p = 0; p < tldr_schedule_nphases(s); p++) {
            /* a contact that runs up to the end of the previous phase continues into this one */
            int on = u->ncontacts > 0 && p > 0 && u->end_s[u->ncontacts - 1] >= tldr_schedule_time(s, p, 0);
            for (int q = 0; q < tldr_schedule_npoints(s, p); q++) {
                const double lam = tldr_schedule_value(s, p, q, il), t = tldr_schedule_time(s, p, q);
                const double gap = ig >= 0 ? tldr_schedule_value(s, p, q, ig) : NAN;
                if (!(gap > TLDR_TOUCHDOWN_GAP_M)) u->peak_lambda_N = fmax(u->peak_lambda_N, lam);
                else if (lam > u->distant_lambda_N) {
                    u->distant_lambda_N = lam;
                    u->distant_gap_m = gap;
                    u->distant_at_s = t;
                }
                u->peak_force_N = fmax(u->peak_force_N, fabs(tldr_schedule_value(s, p, q, iF)));
                u->max_extension_m = fmax(u->max_extension_m, tldr_schedule_value(s, p, q, ie));
                const int now = lam > threshold_N;
                if (now && !on && u->ncontacts < TLDR_MAX_CONTACTS) u->start_s[u->ncontacts++] = t;
                if (now && u->ncontacts) u->end_s[u->ncontacts - 1] = t;
                on = now;
                if (iv >= 0 && tldr_rod_lands_at(s, p, q, ig)) {
                    u->ntouchdowns++;
                    u->touchdown_speed_mps = fmax(u->touchdown_speed_mps, -tldr_schedule_value(s, p, q, iv));
                }
            }
        }
    }
    return TLDR_OK;
}
