/* Plan knots where the ticks are too coarse: a trapezoid plan's force is piecewise linear between its collocation
 * points, and a contact that lands between two ticks ramps the force over a few milliseconds. Rather than raise the
 * rate for the whole table, the collocation points inside the offending tick intervals become knots, where the
 * player then bends exactly as the plan does. */
#include <math.h>
#include <stdlib.h>

#include "export/table.h"

/* 1 when u (us) is already a knot of t: a tick, an event or a plan knot. */
static int is_knot(const tldr_export_table *t, uint32_t u)
{
    const tldr_player_table *p = &t->player;
    if (u % p->tick_us == 0 || u >= p->duration_us) return 1;
    uint32_t lo = 0, hi = p->events;
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2;
        if (p->event_t_us[mid] < u) lo = mid + 1;
        else hi = mid;
    }
    return lo < p->events && p->event_t_us[lo] == u;
}

static int has(const double *list, int n, double t0_s, uint32_t u)
{
    for (int i = 0; i < n; i++)
        if (nearbyint((list[i] - t0_s) * 1e6) == (double)u) return 1;
    return 0;
}

tldr_status tldr_export_build_adaptive(tldr_export_table **table, const tldr_export_source *src,
                                       const tldr_export_settings *settings, tldr_error *err)
{
    if (!table) return tldr_error_set(err, TLDR_ERR_INVALID, "export: NULL table pointer");
    double *knots = NULL;
    int n = 0;
    tldr_export_table *t = NULL;
    tldr_status st = TLDR_OK;
    for (int pass = 0;; pass++) {
        st = tldr_export_build_with(&t, src, settings, knots, n, err);
        if (st != TLDR_OK || tldr_export_budget_met(&t->budget) || src->nknots == 0 ||
            pass == TLDR_EXPORT_KNOT_PASSES)
            break;
        const tldr_player_table *p = &t->player;
        const int cap = TLDR_EXPORT_MAX_KNOTS < (int)TLDR_PLAYER_MAX_EVENTS - src->nevents
                            ? TLDR_EXPORT_MAX_KNOTS
                            : (int)TLDR_PLAYER_MAX_EVENTS - src->nevents;
        double *grown = realloc(knots, (size_t)cap * sizeof *grown);
        if (!grown) {
            st = tldr_error_set(err, TLDR_ERR_NOMEM, "export: no memory for %d plan knots", cap);
            break;
        }
        knots = grown;
        const int before = n;
        for (int c = 0; c < src->nknots && n < cap; c++) {
            const double tc = src->knot_t_s[c], u = nearbyint((tc - src->t0_s) * 1e6);
            if (!(u > 0.0 && u < p->duration_us)) continue;
            const uint32_t uu = (uint32_t)u, k = uu / p->tick_us;
            if (!t->fail[k < p->samples - 2 ? k : p->samples - 2] || is_knot(t, uu) || has(knots, n, src->t0_s, uu))
                continue;
            knots[n++] = tc;
        }
        if (n == before) break; /* nothing left to add: judge what there is */
        tldr_export_table_free(t);
        t = NULL;
    }
    free(knots);
    if (st != TLDR_OK) {
        tldr_export_table_free(t);
        *table = NULL;
        return st;
    }
    *table = t;
    return TLDR_OK;
}
