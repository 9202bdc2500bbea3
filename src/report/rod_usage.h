/* What each rod of a rod-model schedule did (private to src/report). */
#ifndef TLDR_REPORT_ROD_USAGE_H
#define TLDR_REPORT_ROD_USAGE_H

#include "schedule/schedule.h"

#define TLDR_MAX_CONTACTS 16

/* Time intervals with a contact force lambda_i above threshold_N (over all phases, joined across boundaries), peak
 * |F_i|, peak lambda_i and the largest extension. The relaxed complementarity lets a plan put a small force on a tip
 * that is microns off the ground; peak_lambda_N counts only points whose gap is within TLDR_TOUCHDOWN_GAP_M (every
 * point where the model has no gap), and distant_lambda_N is the largest lambda_i at a point above that: the force
 * at a distance left in the plan. */
typedef struct tldr_rod_usage {
    int ncontacts;
    double start_s[TLDR_MAX_CONTACTS], end_s[TLDR_MAX_CONTACTS];
    double peak_force_N, peak_lambda_N, max_extension_m;
    double distant_lambda_N, distant_gap_m, distant_at_s; /* at that point: its gap and time (0 when none) */
    int ntouchdowns;           /* points where the tip reaches the ground (gap <= TLDR_TOUCHDOWN_GAP_M after a point
                                  above it) */
    double touchdown_speed_mps; /* the fastest of them, -vn_i at that point (0 without touch-downs or vn_i) */
} tldr_rod_usage;

#define TLDR_TOUCHDOWN_GAP_M 1e-4 /* a tip within 0.1 mm of the ground is on it, for the report */

/* 1 when the tip whose gap is column ig lands at point q of phase p: above TLDR_TOUCHDOWN_GAP_M at q - 1, within
 * it at q. Shared by the report's touch-downs and the export's force holds. */
static inline int tldr_rod_lands_at(const tldr_schedule *s, int p, int q, int ig)
{
    return ig >= 0 && q > 0 && tldr_schedule_value(s, p, q - 1, ig) > TLDR_TOUCHDOWN_GAP_M &&
           tldr_schedule_value(s, p, q, ig) <= TLDR_TOUCHDOWN_GAP_M;
}

tldr_status tldr_rod_usage_of(const tldr_schedule *s, int K, double threshold_N, tldr_rod_usage *usage,
                              tldr_error *err);

#endif
