/* Sampling and quantisation: the plan (tldr_export_source) -> the player's integer table. */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "export/table.h"

/* ---- the source description ---- */

/* Lower-case C identifier from a schedule name: [A-Za-z0-9_] kept, anything else '_', "s_" before a leading
 * digit (a leading underscore would be reserved). */
static tldr_status sanitise_name(const char *name, char *ident, size_t n, tldr_error *err)
{
    if (!name || !name[0]) return tldr_error_set(err, TLDR_ERR_INPUT, "export: the schedule needs a name");
    size_t k = 0;
    if (isdigit((unsigned char)name[0]) || name[0] == '_') {
        ident[k++] = 's';
        ident[k++] = '_';
    }
    for (const char *p = name; *p; p++) {
        if (k + 1 >= n)
            return tldr_error_set(err, TLDR_ERR_INPUT, "export: schedule name '%.40s...' is longer than %zu characters",
                                  name, n - 4);
        unsigned char c = (unsigned char)*p;
        ident[k++] = (char)(isalnum(c) && c < 0x80 ? tolower(c) : '_');
    }
    ident[k] = '\0';
    return TLDR_OK;
}

static tldr_status check_limit(double v, double hi, const char *field, const char *unit, tldr_error *err)
{
    if (isfinite(v) && v > 0.0 && v <= hi) return TLDR_OK;
    return tldr_error_set(err, TLDR_ERR_INPUT, "export source %s: %g %s is outside (0, %g] %s", field, v, unit, hi,
                          unit);
}

static tldr_status check_source(const tldr_export_source *s, tldr_error *err)
{
    if (!s) return tldr_error_set(err, TLDR_ERR_INVALID, "export: NULL source");
    if (!s->eval) return tldr_error_set(err, TLDR_ERR_INVALID, "export source: no eval callback");
    if (s->rods < 1 || s->rods > TLDR_EXPORT_MAX_RODS)
        return tldr_error_set(err, TLDR_ERR_INPUT, "export source rods: %d is outside [1, %d]", s->rods,
                              TLDR_EXPORT_MAX_RODS);
    if (!isfinite(s->t0_s) || !isfinite(s->tf_s) || !(s->tf_s > s->t0_s) || s->tf_s - s->t0_s > 3600.0)
        return tldr_error_set(err, TLDR_ERR_INPUT,
                              "export source: the plan from t0 = %g s to tf = %g s must last (0, 3600] s", s->t0_s,
                              s->tf_s);
    tldr_status st = check_limit(s->l_max_m, 1000.0, "l_max_m", "m", err);
    /* 100 m/s and 100 kN keep the scales within TLDR_PLAYER_MAX_LSB */
    if (st == TLDR_OK) st = check_limit(s->v_max_mps, 100.0, "v_max_mps", "m/s", err);
    if (st == TLDR_OK) st = check_limit(s->f_max_N, 1e5, "f_max_N", "N", err);
    if (st != TLDR_OK) return st;
    if (s->nevents < 0 || s->nevents > TLDR_EXPORT_MAX_EVENTS || (s->nevents > 0 && !s->event_t_s))
        return tldr_error_set(err, TLDR_ERR_INPUT, "export source: %d events (at most %d, with their times)",
                              s->nevents, TLDR_EXPORT_MAX_EVENTS);
    if (s->nknots < 0 || s->nknots > TLDR_EXPORT_MAX_CANDIDATE_KNOTS || (s->nknots > 0 && !s->knot_t_s))
        return tldr_error_set(err, TLDR_ERR_INPUT, "export source: %d candidate knots (at most %d, with their times)",
                              s->nknots, TLDR_EXPORT_MAX_CANDIDATE_KNOTS);
    for (int k = 0; k < s->nknots; k++)
        if (!isfinite(s->knot_t_s[k]))
            return tldr_error_set(err, TLDR_ERR_INPUT, "export source knot %d: t = %g s is not finite", k,
                                  s->knot_t_s[k]);
    const double slack = 1e-9 * (1.0 + fabs(s->tf_s)); /* a boundary summed from phase durations */
    for (int e = 0; e < s->nevents; e++) {
        double te = s->event_t_s[e];
        if (!isfinite(te) || te < s->t0_s - slack || te > s->tf_s + slack)
            return tldr_error_set(err, TLDR_ERR_INPUT,
                                  "export source event %d (%s): t = %.9g s is outside the plan [%.9g, %.9g] s", e,
                                  s->event_what && s->event_what[e] ? s->event_what[e] : "unnamed", te, s->t0_s,
                                  s->tf_s);
    }
    return TLDR_OK;
}

/* ---- allocation ---- */

void tldr_export_table_free(tldr_export_table *t)
{
    if (!t) return;
    free(t->l_um);
    free(t->v);
    free(t->f);
    free(t->theta_urad);
    free(t->contact);
    free(t->phase);
    free(t->event_t_us);
    free(t->event_tick);
    free(t->event_phase);
    free(t->event_contact);
    free(t->event_theta_urad);
    free(t->event_l_um);
    free(t->event_v);
    free(t->event_f);
    free(t->event_t_s);
    free(t->event_what);
    free(t->event_what_ptr);
    free(t->fail);
    free(t);
}

static tldr_status allocate(tldr_export_table *t, size_t samples, size_t events, size_t rods, tldr_error *err)
{
    const size_t n = samples * rods, ne = 2 * events, nr = ne * rods;
    int ok = (t->l_um = calloc(n, sizeof *t->l_um)) && (t->v = calloc(n, sizeof *t->v)) &&
             (t->f = calloc(n, sizeof *t->f)) && (t->theta_urad = calloc(samples, sizeof *t->theta_urad)) &&
             (t->contact = calloc(samples, sizeof *t->contact)) && (t->phase = calloc(samples, sizeof *t->phase)) &&
             (t->fail = calloc(samples - 1, sizeof *t->fail));
    if (ok && events > 0)
        ok = (t->event_t_us = calloc(events, sizeof *t->event_t_us)) &&
             (t->event_tick = calloc(events, sizeof *t->event_tick)) &&
             (t->event_phase = calloc(ne, sizeof *t->event_phase)) &&
             (t->event_contact = calloc(ne, sizeof *t->event_contact)) &&
             (t->event_theta_urad = calloc(ne, sizeof *t->event_theta_urad)) &&
             (t->event_l_um = calloc(nr, sizeof *t->event_l_um)) &&
             (t->event_v = calloc(nr, sizeof *t->event_v)) && (t->event_f = calloc(nr, sizeof *t->event_f)) &&
             (t->event_t_s = calloc(events, sizeof *t->event_t_s)) &&
             (t->event_what = calloc(events, sizeof *t->event_what)) &&
             (t->event_what_ptr = calloc(events, sizeof *t->event_what_ptr));
    if (!ok)
        return tldr_error_set(err, TLDR_ERR_NOMEM, "export: no memory for a table of %zu samples x %zu rods",
                              samples, rods);
    return TLDR_OK;
}

size_t tldr_export_payload_bytes(const tldr_player_table *p)
{
    const size_t n = (size_t)p->samples * p->rods, ne = 2 * (size_t)p->events, nr = ne * p->rods;
    return n * (4 + 2 + 2) + (size_t)p->samples * (4 + 4 + 1) + (size_t)p->events * (4 + 4) + ne * (1 + 4 + 4) +
           nr * (4 + 2 + 2);
}

/* ---- one knot: evaluate and quantise ---- */

typedef struct knot_dst {
    int32_t *l;
    int16_t *v, *f;
    int32_t *theta;
    uint32_t *contact;
    uint8_t *phase;
} knot_dst;

static knot_dst tick_dst(tldr_export_table *t, uint32_t k)
{
    const uint32_t R = t->player.rods;
    knot_dst d = {t->l_um + k * R, t->v + k * R, t->f + k * R, t->theta_urad + k, t->contact + k, t->phase + k};
    return d;
}

static knot_dst event_dst(tldr_export_table *t, uint32_t e, uint32_t side)
{
    const uint32_t R = t->player.rods, rec = e * 2 + side;
    knot_dst d = {t->event_l_um + rec * R, t->event_v + rec * R, t->event_f + rec * R, t->event_theta_urad + rec,
                  t->event_contact + rec, t->event_phase + rec};
    return d;
}

static void copy_knot(knot_dst to, knot_dst from, uint32_t R)
{
    memcpy(to.l, from.l, R * sizeof *to.l);
    memcpy(to.v, from.v, R * sizeof *to.v);
    memcpy(to.f, from.f, R * sizeof *to.f);
    *to.theta = *from.theta;
    *to.contact = *from.contact;
    *to.phase = *from.phase;
}

static tldr_status to_count(double x, double lsb_si, double limit, int rod, const char *what, const char *unit,
                            double t_s, int16_t *out, tldr_error *err)
{
    if (!isfinite(x))
        return tldr_error_set(err, TLDR_ERR_NUMERIC, "export: rod %d %s is not finite at t = %.9g s", rod, what,
                              t_s);
    double c = nearbyint(x / lsb_si);
    if (fabs(c) > 32767.0)
        return tldr_error_set(err, TLDR_ERR_INFEASIBLE,
                              "export: rod %d %s %.6g %s at t = %.9g s is outside the table's range +-%.6g %s "
                              "(%g x the limit %g %s)",
                              rod, what, x, unit, t_s, 32767.0 * lsb_si, unit, TLDR_EXPORT_HEADROOM, limit, unit);
    *out = (int16_t)c;
    return TLDR_OK;
}

static tldr_status quantise(const tldr_export_table *t, const tldr_export_sample *s, double t_s, knot_dst d,
                            tldr_error *err)
{
    const int R = (int)t->player.rods;
    const double v_lsb = t->player.v_lsb_nmps * 1e-9, f_lsb = t->player.f_lsb_uN * 1e-6;
    if (s->phase < 0 || s->phase > 255)
        return tldr_error_set(err, TLDR_ERR_INVALID, "export: plan phase %d at t = %.9g s is outside 0 .. 255",
                              s->phase, t_s);
    if (!isfinite(s->theta_rad) || fabs(s->theta_rad) > 2000.0)
        return tldr_error_set(err, TLDR_ERR_NUMERIC, "export: roll angle %g rad at t = %.9g s is not in +-2000 rad",
                              s->theta_rad, t_s);
    *d.phase = (uint8_t)s->phase;
    *d.theta = (int32_t)llround(s->theta_rad * 1e6);
    uint32_t mask = 0;
    for (int r = 0; r < R; r++) {
        if (!isfinite(s->l_m[r]) || fabs(s->l_m[r]) > 2000.0)
            return tldr_error_set(err, TLDR_ERR_NUMERIC, "export: rod %d extension %g m at t = %.9g s is not in "
                                  "+-2000 m", r, s->l_m[r], t_s);
        d.l[r] = (int32_t)llround(s->l_m[r] * 1e6);
        tldr_status st = to_count(s->ldot_mps[r], v_lsb, t->v_max_mps, r, "velocity", "m/s", t_s, &d.v[r], err);
        if (st == TLDR_OK) st = to_count(s->force_N[r], f_lsb, t->f_max_N, r, "force", "N", t_s, &d.f[r], err);
        if (st != TLDR_OK) return st;
        if (s->contact[r]) mask |= (uint32_t)1 << r;
    }
    *d.contact = mask;
    return TLDR_OK;
}

static tldr_status eval_knot(const tldr_export_table *t, const tldr_export_source *src, double t_s, int side,
                             knot_dst d, tldr_error *err)
{
    tldr_export_sample s;
    memset(&s, 0, sizeof s);
    if (t_s < t->t0_s) t_s = t->t0_s;
    if (t_s > t->tf_s) t_s = t->tf_s;
    tldr_status st = src->eval(src->ctx, t_s, side, &s, err);
    if (st != TLDR_OK) {
        tldr_error_prefix(err, "export: plan at t = %.9g s: ", t_s);
        return st;
    }
    return quantise(t, &s, t_s, d, err);
}

/* ---- plan time of a player time ---- */

/* Index of the last event at exactly u, or -1. */
static int last_event_at(const tldr_player_table *p, uint32_t u)
{
    uint32_t lo = 0, hi = p->events;
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2;
        if (p->event_t_us[mid] <= u) lo = mid + 1;
        else hi = mid;
    }
    return (lo > 0 && p->event_t_us[lo - 1] == u) ? (int)lo - 1 : -1;
}

void tldr_export_table_plan_time(const tldr_export_table *t, uint32_t t_us, double *t_s, int *side)
{
    const tldr_player_table *p = &t->player;
    if (t_us >= p->duration_us) {
        *t_s = t->tf_s;
        *side = -1;
        return;
    }
    int e = last_event_at(p, t_us);
    *side = +1;
    if (e >= 0) {
        *t_s = t->event_t_s[e];
        return;
    }
    double ts = t->t0_s + (double)t_us * 1e-6;
    *t_s = ts < t->tf_s ? ts : t->tf_s;
}

/* ---- the table ---- */

static tldr_status layout(tldr_export_table *t, const tldr_export_source *src, const tldr_export_settings *s,
                          int nevents, tldr_error *err)
{
    tldr_player_table *p = &t->player;
    const double dur_us = nearbyint((src->tf_s - src->t0_s) * 1e6);
    const double tick_us = nearbyint(1e6 / s->rate_hz);
    if (dur_us < 1.0)
        return tldr_error_set(err, TLDR_ERR_INPUT, "export: the plan lasts less than 1 us (%g s)",
                              src->tf_s - src->t0_s);
    double samples = ceil(dur_us / tick_us) + 1.0;
    if (samples > TLDR_EXPORT_MAX_SAMPLES)
        return tldr_error_set(err, TLDR_ERR_INPUT,
                              "export rate: %g Hz over %g s gives %.0f samples (more than %d): lower the rate",
                              s->rate_hz, src->tf_s - src->t0_s, samples, TLDR_EXPORT_MAX_SAMPLES);
    p->format_version = TLDR_PLAYER_FORMAT_VERSION;
    p->rods = (uint32_t)src->rods;
    p->samples = (uint32_t)samples;
    p->events = (uint32_t)nevents;
    p->tick_us = (uint32_t)tick_us;
    p->duration_us = (uint32_t)dur_us;
    p->v_lsb_nmps = (uint32_t)ceil(TLDR_EXPORT_HEADROOM * src->v_max_mps * 1e9 / 32767.0);
    p->f_lsb_uN = (uint32_t)ceil(TLDR_EXPORT_HEADROOM * src->f_max_N * 1e6 / 32767.0);
    return TLDR_OK;
}

/* Events (the source's and the added plan knots), sorted by time (stable), with their microsecond, tick and both
 * sides. */
static tldr_status fill_events(tldr_export_table *t, const tldr_export_source *src, const double *knot_t_s,
                               tldr_error *err)
{
    tldr_player_table *p = &t->player;
    const int E = (int)p->events;
    for (int e = 0; e < E; e++) { /* source events first, knots after: the stable sort keeps that order at ties */
        const int is_src = e < src->nevents;
        t->event_t_s[e] = is_src ? src->event_t_s[e] : knot_t_s[e - src->nevents];
        const char *what = !is_src                                 ? TLDR_EXPORT_KNOT_WHAT
                           : src->event_what && src->event_what[e] ? src->event_what[e]
                                                                   : "";
        snprintf(t->event_what[e], sizeof t->event_what[e], "%s", what);
    }
    for (int i = 1; i < E; i++) /* insertion sort, stable */
        for (int j = i; j > 0 && t->event_t_s[j - 1] > t->event_t_s[j]; j--) {
            double x = t->event_t_s[j];
            t->event_t_s[j] = t->event_t_s[j - 1];
            t->event_t_s[j - 1] = x;
            char w[TLDR_EXPORT_WHAT_LEN];
            memcpy(w, t->event_what[j], sizeof w);
            memcpy(t->event_what[j], t->event_what[j - 1], sizeof w);
            memcpy(t->event_what[j - 1], w, sizeof w);
        }
    for (int e = 0; e < E; e++) {
        double te = t->event_t_s[e];
        te = te < t->t0_s ? t->t0_s : (te > t->tf_s ? t->tf_s : te);
        double u = nearbyint((te - t->t0_s) * 1e6);
        if (u > p->duration_us) u = p->duration_us;
        t->event_t_s[e] = te;
        t->event_t_us[e] = (uint32_t)u;
        t->event_tick[e] = (uint32_t)(((uint64_t)t->event_t_us[e] + p->tick_us - 1) / p->tick_us);
        t->event_what_ptr[e] = t->event_what[e];
        /* at the ends only one side exists: both records are that side */
        const int at_start = t->event_t_us[e] == 0, at_end = t->event_t_us[e] == p->duration_us;
        tldr_status st = eval_knot(t, src, te, at_start ? +1 : -1, event_dst(t, (uint32_t)e, 0), err);
        if (st == TLDR_OK) st = eval_knot(t, src, te, at_end ? -1 : +1, event_dst(t, (uint32_t)e, 1), err);
        if (st != TLDR_OK) return st;
    }
    return TLDR_OK;
}

/* Ticks; a tick on an event's microsecond takes the knot the player plays there (the last event's "after"; at the
 * end, the first event's "before"), so the arrays agree with the events. */
static tldr_status fill_ticks(tldr_export_table *t, const tldr_export_source *src, tldr_error *err)
{
    tldr_player_table *p = &t->player;
    const uint32_t last = p->samples - 1;
    uint32_t e = 0; /* first event at or after the tick */
    for (uint32_t k = 0; k <= last; k++) {
        const uint32_t u = k < last ? k * p->tick_us : p->duration_us;
        while (e < p->events && t->event_t_us[e] < u) e++;
        uint32_t g = e; /* events at exactly u: [e, g) */
        while (g < p->events && t->event_t_us[g] == u) g++;
        if (g > e) {
            copy_knot(tick_dst(t, k), k < last ? event_dst(t, g - 1, 1) : event_dst(t, e, 0), p->rods);
            continue;
        }
        double ts;
        int side;
        tldr_export_table_plan_time(t, u, &ts, &side);
        tldr_status st = eval_knot(t, src, ts, side, tick_dst(t, k), err);
        if (st != TLDR_OK) return st;
    }
    return TLDR_OK;
}

static void point_player(tldr_export_table *t)
{
    tldr_player_table *p = &t->player;
    p->l_um = t->l_um;
    p->v = t->v;
    p->f = t->f;
    p->theta_urad = t->theta_urad;
    p->contact = t->contact;
    p->phase = t->phase;
    p->event_t_us = t->event_t_us;
    p->event_tick = t->event_tick;
    p->event_phase = t->event_phase;
    p->event_contact = t->event_contact;
    p->event_theta_urad = t->event_theta_urad;
    p->event_l_um = t->event_l_um;
    p->event_v = t->event_v;
    p->event_f = t->event_f;
    p->event_what = t->event_what_ptr;
    p->name = t->name;
}

tldr_status tldr_export_build_with(tldr_export_table **table, const tldr_export_source *src,
                                   const tldr_export_settings *settings, const double *knot_t_s, int nknots,
                                   tldr_error *err)
{
    if (!table) return tldr_error_set(err, TLDR_ERR_INVALID, "export: NULL table pointer");
    *table = NULL;
    tldr_status st = tldr_export_settings_check(settings, err);
    if (st == TLDR_OK) st = check_source(src, err);
    if (st != TLDR_OK) return st;
    if (nknots < 0 || src->nevents + nknots > (int)TLDR_PLAYER_MAX_EVENTS)
        return tldr_error_set(err, TLDR_ERR_INVALID, "export: %d events and %d knots (at most %u in all)",
                              src->nevents, nknots, TLDR_PLAYER_MAX_EVENTS);
    tldr_export_table *t = calloc(1, sizeof *t);
    if (!t) return tldr_error_set(err, TLDR_ERR_NOMEM, "export: no memory for the table");
    snprintf(t->name, sizeof t->name, "%s", src->name ? src->name : "");
    t->t0_s = src->t0_s;
    t->tf_s = src->tf_s;
    t->l_max_m = src->l_max_m;
    t->v_max_mps = src->v_max_mps;
    t->f_max_N = src->f_max_N;
    t->settings = *settings;
    t->knots = nknots;
    st = sanitise_name(src->name, t->ident, sizeof t->ident, err);
    if (st == TLDR_OK) st = layout(t, src, settings, src->nevents + nknots, err);
    if (st == TLDR_OK) st = allocate(t, t->player.samples, t->player.events, t->player.rods, err);
    if (st == TLDR_OK) {
        point_player(t);
        st = fill_events(t, src, knot_t_s, err);
    }
    if (st == TLDR_OK) st = fill_ticks(t, src, err);
    if (st == TLDR_OK) {
        t->player.crc32 = tldr_player_payload_crc32(&t->player);
        st = tldr_export_measure(t, src, err);
    }
    if (st != TLDR_OK) {
        tldr_export_table_free(t);
        return st;
    }
    *table = t;
    return TLDR_OK;
}

tldr_status tldr_export_build(tldr_export_table **table, const tldr_export_source *src,
                              const tldr_export_settings *settings, tldr_error *err)
{
    tldr_status st = tldr_export_build_adaptive(table, src, settings, err);
    if (st != TLDR_OK) return st;
    double lowest_hz = 0.0;
    st = tldr_export_judge(*table, src, &lowest_hz, err);
    if (st == TLDR_ERR_INFEASIBLE && settings->raise_rate && lowest_hz > 0.0) {
        /* the requested rate was a default: build at the lowest one that meets every bound, and say why */
        char because[sizeof (*table)->budget.raised_because];
        tldr_export_budget_excess(&(*table)->budget, because, sizeof because);
        tldr_export_table_free(*table);
        *table = NULL;
        tldr_export_settings raised = *settings;
        raised.rate_hz = lowest_hz;
        raised.raise_rate = 0;
        st = tldr_export_build_adaptive(table, src, &raised, err);
        if (st != TLDR_OK) return st;
        st = tldr_export_judge(*table, src, NULL, err);
        if (st == TLDR_OK) {
            (*table)->budget.requested_rate_hz = settings->rate_hz;
            snprintf((*table)->budget.raised_because, sizeof because, "%s", because);
        }
    }
    if (st != TLDR_OK) {
        tldr_export_table_free(*table);
        *table = NULL;
    }
    return st;
}

const tldr_player_table *tldr_export_table_player(const tldr_export_table *t) { return &t->player; }

const tldr_export_budget *tldr_export_table_budget(const tldr_export_table *t) { return &t->budget; }

const char *tldr_export_table_identifier(const tldr_export_table *t) { return t->ident; }

void tldr_export_output_to_sample(const tldr_player_output *out, int rods, tldr_export_sample *s)
{
    s->phase = (int)out->phase;
    s->theta_rad = out->theta_urad / 1e6;
    for (int r = 0; r < rods && r < TLDR_EXPORT_MAX_RODS; r++) {
        s->l_m[r] = out->l_um[r] / 1e6;
        s->ldot_mps[r] = out->v_umps[r] / 1e6;
        s->force_N[r] = out->f_mN[r] / 1e3;
        s->contact[r] = (unsigned char)((out->contact >> r) & 1u);
    }
}
