/* The derived contact schedule of a rod roll (contact.schedule auto; roll_schedule.h). */
#include "task/roll_schedule.h"

#include <math.h>
#include <stdlib.h>

#include "core/constants.h"

typedef struct pass {
    double theta; /* roll angle at which the rod is straight down (zeta = 0) [rad] */
    int rod;
} pass;

static int by_theta(const void *a, const void *b)
{
    const double d = ((const pass *)a)->theta - ((const pass *)b)->theta;
    return (d > 0) - (d < 0);
}

/* zeta_max for flat ground: the stroke's reach, acos(r / (r + l_max)). */
static double zeta_max_of(const tldr_problem *p)
{
    return acos(p->robot.radius_m / (p->robot.radius_m + p->robot.rods.stroke_m));
}

tldr_status tldr_roll_schedule_derive(const tldr_problem *p, int *entry, int *n, tldr_error *err)
{
    if (p->task.type != TLDR_TASK_ROLL || p->model != TLDR_MODEL_CONSISTENT)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: a derived schedule needs task roll with model consistent",
                              p->source_path);
    const double target = p->task.target_roll_given ? p->task.target_roll_rad : p->task.distance_m / p->robot.radius_m;
    return tldr_roll_schedule_derive_to(p, target, p->task.end_at_rest, entry, n, err);
}

tldr_status tldr_roll_schedule_derive_to(const tldr_problem *p, double target, int brake, int *entry, int *n,
                                         tldr_error *err)
{
    const int K = p->robot.rods.count;
    const double zmax = zeta_max_of(p), tol = 1e-9;
    /* passes under the centre at theta in [0, target + zeta_max): the roll's pushers, then the brake candidate */
    pass ps[4 * TLDR_MAX_SCHEDULE];
    int np = 0;
    for (int i = 0; i < K; i++) {
        double alpha = p->robot.rods.phase_rad + TLDR_TWO_PI * i / K;
        double th = fmod(-alpha, TLDR_TWO_PI);
        if (th < -tol) th += TLDR_TWO_PI;
        if (th > TLDR_TWO_PI - tol) th -= TLDR_TWO_PI;
        if (fabs(th) <= tol) th = 0.0;
        if (th - TLDR_TWO_PI > -zmax) th -= TLDR_TWO_PI; /* already in its window at the start, and within reach */
        for (; th < target + zmax; th += TLDR_TWO_PI) {
            if (np == (int)(sizeof ps / sizeof ps[0]))
                return tldr_error_set(err, TLDR_ERR_INPUT, "%s: the roll passes more than %d rods under the centre; "
                                      "give contact.schedule or split the roll", p->source_path, TLDR_MAX_SCHEDULE);
            ps[np++] = (pass){th, i};
        }
    }
    qsort(ps, (size_t)np, sizeof ps[0], by_theta);
    int m = 0;
    /* only a rod straight down has its retracted tip on the ground at the start; any other first pusher extends
     * during a coast first */
    if (np == 0 || ps[0].theta != 0.0) entry[m++] = TLDR_SCHEDULE_NONE;
    int k = 0;
    for (; k < np && ps[k].theta < target - tol; k++) {
        if (m == TLDR_MAX_SCHEDULE)
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s: the derived schedule has more than %d entries; give "
                                  "contact.schedule or split the roll", p->source_path, TLDR_MAX_SCHEDULE);
        entry[m++] = ps[k].rod;
    }
    /* the brake: in front of the centre at the target, within reach of the stroke */
    if (brake && k < np && ps[k].theta - target < zmax && m < TLDR_MAX_SCHEDULE &&
        (m == 0 || entry[m - 1] != ps[k].rod))
        entry[m++] = ps[k].rod;
    *n = m;
    return TLDR_OK;
}

double tldr_roll_pass_after(const tldr_consistent_params *cp, int rod, double from)
{
    double th = fmod(-(cp->phase + TLDR_TWO_PI * rod / cp->K) - from, TLDR_TWO_PI);
    if (th <= 0) th += TLDR_TWO_PI;
    return from + th;
}

void tldr_roll_schedule_boundaries(const tldr_consistent_params *cp, const int *entry, int n, double target, double *b)
{
    const double zmax = acos(cp->r / (cp->r + cp->l_max));
    /* end of the previous pusher's window [rad] */
    double prev_end = entry[0] == TLDR_SCHEDULE_NONE ? NAN : tldr_roll_pass_after(cp, entry[0], -zmax) + zmax;
    b[0] = 0.0;
    b[n] = target;
    for (int j = 1; j < n; j++) {
        b[j] = b[j - 1];
        const int q = entry[j];
        if (q == TLDR_SCHEDULE_NONE) continue;
        const double th = tldr_roll_pass_after(cp, q, b[j - 1] - zmax); /* q's window that can still push */
        if (th >= target) b[j] = 0.5 * (b[j - 1] + target);
        else b[j] = fmin(fmax(isfinite(prev_end) ? 0.5 * (th + prev_end) : th, b[j - 1]), target);
        prev_end = th + zmax;
    }
}

