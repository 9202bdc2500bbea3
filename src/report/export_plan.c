/* The export's view of a solved schedule (export_plan.h). */
#include "report/export_plan.h"

#include <math.h>

#include "report/rod_usage.h"
#include <stdlib.h>
#include <string.h>

/* A rod whose tip the plan has in the air at point q (gap > TLDR_TOUCHDOWN_GAP_M) and pushing on the ground at
 * q + 1: the trapezoid interpolant ramps the contact force in over the interval while the tip is still in the air,
 * and an actuator driven by that ramp brings its tip down early and fast. The force feed-forward is held at point
 * q's (the rod in the air) over the interval and steps at q + 1, an event of the table. */
typedef struct touchdown_hold {
    int rod, phase;
    double t0_s, t1_s; /* points q and q + 1 */
    double force_N;    /* F_i at point q */
} touchdown_hold;

struct tldr_export_plan {
    tldr_export_source src;
    tldr_schedule *s;
    int K;
    double contact_N;
    int theta, l[TLDR_EXPORT_MAX_RODS], ldot[TLDR_EXPORT_MAX_RODS], F[TLDR_EXPORT_MAX_RODS], lam[TLDR_EXPORT_MAX_RODS];
    double event_t[TLDR_EXPORT_MAX_EVENTS];
    const char *event_what[TLDR_EXPORT_MAX_EVENTS];
    touchdown_hold *holds;
    int nholds;
    double *knots;
    double *values; /* one schedule row */
};

void tldr_export_plan_free(tldr_export_plan *p)
{
    if (!p) return;
    free(p->knots);
    free(p->holds);
    free(p->values);
    free(p);
}

const tldr_export_source *tldr_export_plan_source(const tldr_export_plan *p) { return &p->src; }

/* The phase holding t; at a boundary the one that ends there (side -1) or starts there (side +1). */
static int phase_at(const tldr_solution *sol, double t, int side)
{
    for (int p = 0; p < sol->nphases; p++) {
        const tldr_phase_solution *ps = &sol->phases[p];
        const double end = ps->t0_s + ps->duration_s;
        if (t < end || p == sol->nphases - 1) return p;
        if (t == end) return side < 0 ? p : p + 1;
    }
    return sol->nphases - 1;
}

static tldr_status eval(void *ctx, double t_s, int side, tldr_export_sample *out, tldr_error *err)
{
    tldr_export_plan *p = ctx;
    const int ph = phase_at(tldr_schedule_solution(p->s), t_s, side);
    tldr_status st = tldr_schedule_eval_phase(p->s, ph, t_s, p->values, err);
    if (st != TLDR_OK) return st;
    const double *v = p->values;
    out->phase = ph;
    out->theta_rad = v[p->theta];
    for (int i = 0; i < p->K; i++) {
        out->l_m[i] = v[p->l[i]];
        out->ldot_mps[i] = v[p->ldot[i]];
        out->force_N[i] = v[p->F[i]];
        out->contact[i] = v[p->lam[i]] > p->contact_N;
    }
    for (int h = 0; h < p->nholds; h++) {
        const touchdown_hold *d = &p->holds[h];
        if (d->phase == ph && t_s > d->t0_s && (t_s < d->t1_s || (t_s == d->t1_s && side < 0))) {
            out->force_N[d->rod] = d->force_N;
            out->contact[d->rod] = 0;
        }
    }
    return TLDR_OK;
}

/* 1 when t_s is already an event. */
static int has_event(const tldr_export_plan *p, int ne, double t_s)
{
    for (int e = 0; e < ne; e++)
        if (p->event_t[e] == t_s) return 1;
    return 0;
}

/* The touch-down holds of every rod, and an event at each step that is not one yet. The table has room for
 * TLDR_EXPORT_MAX_EVENTS events; a hold beyond that is refused rather than smeared over a tick. */
static tldr_status find_touchdown_holds(tldr_export_plan *p, const tldr_schedule *s, int *ne, tldr_error *err)
{
    int cap = 0;
    for (int ph = 0; ph < tldr_schedule_nphases(s); ph++) cap += tldr_schedule_npoints(s, ph) * p->K;
    p->holds = malloc(sizeof *p->holds * (size_t)(cap > 0 ? cap : 1));
    if (!p->holds) return tldr_error_set(err, TLDR_ERR_NOMEM, "export: out of memory");
    for (int i = 0; i < p->K; i++) {
        const int ig = tldr_schedule_findf(s, "gap_%d", i);
        if (ig < 0) continue; /* no tip gap in this model: nothing to hold */
        for (int ph = 0; ph < tldr_schedule_nphases(s); ph++) {
            if (!tldr_schedule_has(s, ph, ig)) continue;
            for (int q = 0; q + 1 < tldr_schedule_npoints(s, ph); q++) {
                if (!tldr_rod_lands_at(s, ph, q + 1, ig) ||
                    !(tldr_schedule_value(s, ph, q + 1, p->lam[i]) > p->contact_N))
                    continue;
                const double t1 = tldr_schedule_time(s, ph, q + 1);
                if (!has_event(p, *ne, t1)) {
                    if (*ne == TLDR_EXPORT_MAX_EVENTS)
                        return tldr_error_set(err, TLDR_ERR_INPUT,
                                              "export: more than %d touch-downs and phase boundaries (rod %d at "
                                              "t = %.4f s); the table has no room for their force steps",
                                              TLDR_EXPORT_MAX_EVENTS, i, t1);
                    p->event_t[*ne] = t1;
                    p->event_what[(*ne)++] = "touch-down";
                }
                p->holds[p->nholds++] = (touchdown_hold){i, ph, tldr_schedule_time(s, ph, q), t1,
                                                         tldr_schedule_value(s, ph, q, p->F[i])};
            }
        }
    }
    return TLDR_OK;
}

tldr_status tldr_export_plan_create(tldr_export_plan **out, const tldr_task *t, tldr_schedule *s, tldr_error *err)
{
    *out = NULL;
    if (!t->has_rods) return tldr_error_set(err, TLDR_ERR_INVALID, "export: %s has no rods to export", t->info.name);
    const tldr_consistent_params *cp = &t->rods;
    if (cp->K > TLDR_EXPORT_MAX_RODS)
        return tldr_error_set(err, TLDR_ERR_INPUT, "export: %d rods (at most %d)", cp->K, TLDR_EXPORT_MAX_RODS);
    tldr_export_plan *p = calloc(1, sizeof *p);
    if (!p) return tldr_error_set(err, TLDR_ERR_NOMEM, "export: out of memory");
    p->s = s;
    p->K = cp->K;
    p->contact_N = 1e-3 * cp->M * cp->g;
    p->theta = tldr_schedule_find(s, "theta");
    int ok = p->theta >= 0;
    for (int i = 0; i < p->K; i++) {
        p->l[i] = tldr_schedule_findf(s, "l_%d", i);
        p->ldot[i] = tldr_schedule_findf(s, "ldot_%d", i);
        p->F[i] = tldr_schedule_findf(s, "F_%d", i);
        p->lam[i] = tldr_schedule_findf(s, "lambda_%d", i);
        ok &= p->l[i] >= 0 && p->ldot[i] >= 0 && p->F[i] >= 0 && p->lam[i] >= 0;
    }
    const tldr_solution *sol = tldr_schedule_solution(s);
    int npts = 0;
    for (int ph = 0; ph < sol->nphases; ph++) npts += sol->phases[ph].npoints;
    p->values = malloc(sizeof(double) * (size_t)tldr_schedule_ncolumns(s));
    p->knots = malloc(sizeof(double) * (size_t)npts);
    if (!ok || !p->values || !p->knots) {
        tldr_export_plan_free(p);
        return ok ? tldr_error_set(err, TLDR_ERR_NOMEM, "export: out of memory")
                  : tldr_error_set(err, TLDR_ERR_INVALID, "export: the schedule lacks theta, l_i, ldot_i, F_i or lambda_i");
    }
    int nk = 0;
    for (int ph = 0; ph < sol->nphases; ph++)
        for (int q = 0; q < sol->phases[ph].npoints; q++) p->knots[nk++] = sol->phases[ph].t[q];
    int ne = 0;
    for (int ph = 1; ph < sol->nphases; ph++) {
        p->event_t[ne] = sol->phases[ph].t0_s;
        p->event_what[ne++] = t->phase[ph].entry ? t->phase[ph].entry : "phase boundary";
    }
    tldr_status st = find_touchdown_holds(p, s, &ne, err);
    if (st != TLDR_OK) {
        tldr_export_plan_free(p);
        return st;
    }
    p->src = (tldr_export_source){t->info.name, p->K, 0.0, sol->final_time_s, ne, p->event_t, p->event_what, nk,
                                  p->knots, cp->l_max, cp->v_max, cp->F_max, eval, p};
    *out = p;
    return TLDR_OK;
}
