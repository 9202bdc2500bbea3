/* The quantisation budget: the player's output against the plan, densely between the knots, and the refusal (with
 * the lowest rate that would do) when a deviation exceeds its bound. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/json.h"
#include "export/table.h"

typedef struct meter {
    tldr_export_table *t;
    const tldr_export_source *src;
    tldr_player player;
} meter;

/* Running maximum of one quantity: per rod, over the rods, and where. */
static void note(double dev, int rod, double t_s, double *per_rod, double *max, int *max_rod, double *max_t)
{
    if (dev > per_rod[rod]) per_rod[rod] = dev;
    if (dev > *max) {
        *max = dev;
        *max_rod = rod;
        *max_t = t_s;
    }
}

static tldr_status compare_at(meter *m, uint32_t u, tldr_error *err)
{
    tldr_export_budget *b = &m->t->budget;
    const tldr_player_table *p = &m->t->player;
    tldr_player_output out;
    tldr_export_sample s;
    double t_s;
    int side;
    if (tldr_player_step(&m->player, u, &out) != TLDR_PLAYER_OK)
        return tldr_error_set(err, TLDR_ERR_INVALID, "export: the player refused to step at %u us", (unsigned)u);
    tldr_export_table_plan_time(m->t, u, &t_s, &side);
    memset(&s, 0, sizeof s);
    tldr_status st = m->src->eval(m->src->ctx, t_s, side, &s, err);
    if (st != TLDR_OK) {
        tldr_error_prefix(err, "export: plan at t = %.9g s: ", t_s);
        return st;
    }
    uint32_t mask = 0;
    int broken = 0;
    for (int r = 0; r < b->rods; r++) {
        const double dl = fabs(out.l_um[r] - s.l_m[r] * 1e6), dv = fabs(out.v_umps[r] * 1e-3 - s.ldot_mps[r] * 1e3),
                     df = fabs(out.f_mN[r] * 1e-3 - s.force_N[r]);
        note(dl, r, t_s, b->extension_um, &b->extension_max_um, &b->extension_rod, &b->extension_t_s);
        note(dv, r, t_s, b->velocity_mmps, &b->velocity_max_mmps, &b->velocity_rod, &b->velocity_t_s);
        note(df, r, t_s, b->force_N, &b->force_max_N, &b->force_rod, &b->force_t_s);
        broken |= dl > b->extension_bound_um || dv > b->velocity_bound_mmps || df > b->force_bound_N;
        if (s.contact[r]) mask |= (uint32_t)1 << r;
    }
    if (broken) { /* the tick interval this time lies in (the last one holds the end) */
        uint32_t k = u / p->tick_us;
        m->t->fail[k < p->samples - 2 ? k : p->samples - 2] = 1;
    }
    if (mask != out.contact) b->contact_mismatches++;
    if ((uint32_t)s.phase != out.phase) b->phase_mismatches++;
    b->points++;
    return TLDR_OK;
}

/* Knot times (ticks and events), sorted and without repeats, into a new array. */
static uint32_t *knot_times(const tldr_player_table *p, size_t *n)
{
    uint32_t *u = malloc(((size_t)p->samples + p->events) * sizeof *u);
    if (!u) return NULL;
    size_t k = 0, e = 0, m = 0;
    while (k < p->samples || e < p->events) {
        uint32_t tk = k < p->samples ? (k + 1 < p->samples ? (uint32_t)k * p->tick_us : p->duration_us) : UINT32_MAX;
        uint32_t te = e < p->events ? p->event_t_us[e] : UINT32_MAX;
        uint32_t next = tk <= te ? tk : te;
        if (tk == next) k++;
        if (te == next) e++;
        if (m == 0 || u[m - 1] != next) u[m++] = next;
    }
    *n = m;
    return u;
}

tldr_status tldr_export_measure(tldr_export_table *t, const tldr_export_source *src, tldr_error *err)
{
    meter m = {t, src, {0}};
    const tldr_player_table *p = &t->player;
    tldr_player_status ps = tldr_player_init(&m.player, p);
    if (ps != TLDR_PLAYER_OK)
        return tldr_error_set(err, TLDR_ERR_INVALID, "export: the player refuses the table just built: %s",
                              tldr_player_status_string(ps));
    tldr_export_budget *b = &t->budget;
    memset(b, 0, sizeof *b);
    b->rods = (int)p->rods;
    b->knots = t->knots;
    b->samples = (int)p->samples;
    b->events = (int)p->events;
    b->tick_us = p->tick_us;
    b->duration_us = p->duration_us;
    b->crc32 = p->crc32;
    b->rate_hz = 1e6 / p->tick_us;
    b->requested_rate_hz = t->settings.rate_hz;
    b->payload_bytes = tldr_export_payload_bytes(p);
    b->extension_bound_um = t->settings.extension_bound_m * 1e6;
    b->velocity_bound_mmps = t->settings.velocity_bound_mps * 1e3;
    b->force_bound_N = t->settings.force_bound_N;
    memset(t->fail, 0, (size_t)(p->samples - 1) * sizeof *t->fail);

    size_t n;
    uint32_t *knots = knot_times(p, &n);
    if (!knots) return tldr_error_set(err, TLDR_ERR_NOMEM, "export: no memory for the budget's knot list");
    const uint64_t P = (uint64_t)t->settings.check_points;
    tldr_status st = TLDR_OK;
    for (size_t i = 0; i + 1 < n && st == TLDR_OK; i++) {
        const uint64_t a = knots[i], h = knots[i + 1] - knots[i];
        uint32_t prev = 0;
        for (uint64_t j = 0; j < P && st == TLDR_OK; j++) {
            uint32_t u = (uint32_t)(a + h * j / P);
            if (j > 0 && u == prev) continue;
            prev = u;
            st = compare_at(&m, u, err);
        }
    }
    if (st == TLDR_OK) st = compare_at(&m, p->duration_us, err);
    free(knots);
    return st;
}

/* ---- judging ---- */

int tldr_export_budget_met(const tldr_export_budget *b)
{
    return b->extension_max_um <= b->extension_bound_um && b->velocity_max_mmps <= b->velocity_bound_mmps &&
           b->force_max_N <= b->force_bound_N;
}

/* Rates 2^a 5^b Hz: each divides 1 s into whole microseconds. */
static int candidate_rates(double *rate, int cap)
{
    int n = 0;
    for (double p5 = 1.0; p5 <= TLDR_EXPORT_MAX_RATE_HZ; p5 *= 5.0)
        for (double r = p5; r <= TLDR_EXPORT_MAX_RATE_HZ && n < cap; r *= 2.0) rate[n++] = r;
    for (int i = 1; i < n; i++) /* insertion sort */
        for (int j = i; j > 0 && rate[j - 1] > rate[j]; j--) {
            double x = rate[j];
            rate[j] = rate[j - 1];
            rate[j - 1] = x;
        }
    return n;
}

/* 1: a table at this rate meets every bound; 0: it does not or cannot be built; -1: the plan failed. */
static int probe(const tldr_export_table *t, const tldr_export_source *src, double rate, tldr_error *err)
{
    tldr_export_settings s = t->settings;
    s.rate_hz = rate;
    tldr_export_table *q = NULL;
    tldr_error e2;
    tldr_status st = tldr_export_build_adaptive(&q, src, &s, &e2);
    if (st != TLDR_OK) {
        if (st == TLDR_ERR_INPUT || st == TLDR_ERR_INFEASIBLE) return 0;
        if (err) *err = e2;
        return -1;
    }
    int ok = tldr_export_budget_met(&q->budget);
    tldr_export_table_free(q);
    return ok;
}

/* The lowest candidate rate above the table's that meets every bound (0 if none); -1 when the plan failed. */
static double lowest_rate(const tldr_export_table *t, const tldr_export_source *src, tldr_error *err)
{
    double rate[128];
    int n = candidate_rates(rate, 128), lo = 0;
    while (lo < n && rate[lo] <= t->settings.rate_hz) lo++;
    if (lo == n) return 0.0;
    /* exponential search for a passing rate, then bisection below it */
    int fail = lo - 1, pass = -1;
    for (int i = lo, step = 1;; step *= 2) {
        int r = probe(t, src, rate[i], err);
        if (r < 0) return -1.0;
        if (r) {
            pass = i;
            break;
        }
        fail = i;
        if (i == n - 1) break;
        i = i + step < n - 1 ? i + step : n - 1;
    }
    if (pass < 0) return 0.0;
    while (pass - fail > 1) {
        int mid = fail + (pass - fail) / 2;
        int r = probe(t, src, rate[mid], err);
        if (r < 0) return -1.0;
        if (r) pass = mid;
        else fail = mid;
    }
    return rate[pass];
}

typedef struct excess {
    const char *what, *unit;
    double dev, bound, scale, t_s; /* dev and bound in the budget's unit; scale converts to `unit` */
    int rod;
} excess;

/* The three deviations of b, the worst ratio to its bound first. */
static void excesses(const tldr_export_budget *b, excess x[3])
{
    x[0] = (excess){"extension", "mm", b->extension_max_um, b->extension_bound_um, 1e-3, b->extension_t_s,
                    b->extension_rod};
    x[1] = (excess){"velocity", "mm/s", b->velocity_max_mmps, b->velocity_bound_mmps, 1.0, b->velocity_t_s,
                    b->velocity_rod};
    x[2] = (excess){"force", "N", b->force_max_N, b->force_bound_N, 1.0, b->force_t_s, b->force_rod};
    for (int i = 1; i < 3; i++) /* worst ratio first */
        for (int j = i; j > 0 && x[j].dev / x[j].bound > x[j - 1].dev / x[j - 1].bound; j--) {
            excess tmp = x[j];
            x[j] = x[j - 1];
            x[j - 1] = tmp;
        }
}

void tldr_export_budget_excess(const tldr_export_budget *b, char *buf, size_t n)
{
    excess x[3];
    excesses(b, x);
    if (n == 0) return;
    buf[0] = '\0';
    if (x[0].dev > x[0].bound)
        snprintf(buf, n, "rod %d %s %.3g %s against %.3g %s at t = %.6g s", x[0].rod, x[0].what,
                 x[0].dev * x[0].scale, x[0].unit, x[0].bound * x[0].scale, x[0].unit, x[0].t_s);
}

tldr_status tldr_export_judge(const tldr_export_table *t, const tldr_export_source *src, double *lowest_hz,
                              tldr_error *err)
{
    const tldr_export_budget *b = &t->budget;
    if (tldr_export_budget_met(b)) return TLDR_OK;
    excess x[3];
    excesses(b, x);
    double rate = lowest_rate(t, src, err);
    if (rate < 0.0) return err ? err->code : TLDR_ERR_NUMERIC;
    if (lowest_hz) *lowest_hz = rate;
    char msg[TLDR_ERROR_MSG_LEN];
    int k = snprintf(msg, sizeof msg, "export: rate %g Hz: rod %d %s deviates %.3g %s from the plan at t = %.6g s "
                     "(bound %.3g %s)", b->rate_hz, x[0].rod, x[0].what, x[0].dev * x[0].scale, x[0].unit,
                     x[0].t_s, x[0].bound * x[0].scale, x[0].unit);
    for (int i = 1; i < 3 && k > 0 && (size_t)k < sizeof msg; i++)
        if (x[i].dev > x[i].bound)
            k += snprintf(msg + k, sizeof msg - (size_t)k, "; also rod %d %s %.3g %s (bound %.3g %s)", x[i].rod,
                          x[i].what, x[i].dev * x[i].scale, x[i].unit, x[i].bound * x[i].scale, x[i].unit);
    if (b->knots > 0 && k > 0 && (size_t)k < sizeof msg)
        k += snprintf(msg + k, sizeof msg - (size_t)k, " with %d plan knots added", b->knots);
    if (k > 0 && (size_t)k < sizeof msg) {
        if (rate > 0.0)
            snprintf(msg + k, sizeof msg - (size_t)k, "; try a rate >= %g Hz (measured to meet every bound)", rate);
        else
            snprintf(msg + k, sizeof msg - (size_t)k,
                     "; no rate up to %g Hz meets every bound: the bound is below the table's resolution or the plan "
                     "jumps between its events", TLDR_EXPORT_MAX_RATE_HZ);
    }
    return tldr_error_set(err, TLDR_ERR_INFEASIBLE, "%s", msg);
}

/* ---- reporting ---- */

void tldr_export_budget_print(const tldr_export_budget *b, FILE *f, const char *prefix)
{
    if (!prefix) prefix = "";
    if (b->raised_because[0])
        fprintf(f, "%srate raised from %g Hz, which misses a bound (%s), to %g Hz, the lowest that meets every bound "
                "(export.rate fixes a rate)\n", prefix, b->requested_rate_hz, b->raised_because, b->rate_hz);
    fprintf(f, "%stable: %d rods, %d samples at %g Hz (tick %u us), %d events (%d of them plan knots), %zu bytes, "
            "CRC-32 0x%08x\n", prefix, b->rods, b->samples, b->rate_hz, (unsigned)b->tick_us, b->events, b->knots,
            b->payload_bytes, (unsigned)b->crc32);
    fprintf(f, "%splayer vs plan at %d times: extension %.3g um (rod %d, t = %.6g s; bound %.3g um)\n", prefix,
            b->points, b->extension_max_um, b->extension_rod, b->extension_t_s, b->extension_bound_um);
    fprintf(f, "%s  velocity %.3g mm/s (rod %d, t = %.6g s; bound %.3g mm/s), force %.3g N (rod %d, t = %.6g s; "
            "bound %.3g N)\n", prefix, b->velocity_max_mmps, b->velocity_rod, b->velocity_t_s,
            b->velocity_bound_mmps, b->force_max_N, b->force_rod, b->force_t_s, b->force_bound_N);
    if (b->contact_mismatches || b->phase_mismatches)
        fprintf(f, "%s  held flags differ from the plan at %d (contact) and %d (phase) of the times\n", prefix,
                b->contact_mismatches, b->phase_mismatches);
}

static void key_num(FILE *f, int indent, const char *key, double v, int comma)
{
    fprintf(f, "%*s\"%s\": ", indent, "", key);
    tldr_json_number(f, v);
    fputs(comma ? ",\n" : "\n", f);
}

void tldr_export_budget_write_json(const tldr_export_budget *b, FILE *f, int indent)
{
    const int in = indent + 2;
    fputs("{\n", f);
    key_num(f, in, "rate_hz", b->rate_hz, 1);
    key_num(f, in, "requested_rate_hz", b->requested_rate_hz, 1);
    key_num(f, in, "tick_us", b->tick_us, 1);
    key_num(f, in, "samples", b->samples, 1);
    key_num(f, in, "events", b->events, 1);
    key_num(f, in, "knots", b->knots, 1);
    key_num(f, in, "payload_bytes", (double)b->payload_bytes, 1);
    fprintf(f, "%*s\"crc32\": \"0x%08x\",\n", in, "", (unsigned)b->crc32);
    key_num(f, in, "points", b->points, 1);
    key_num(f, in, "extension_max_um", b->extension_max_um, 1);
    key_num(f, in, "extension_rod", b->extension_rod, 1);
    key_num(f, in, "extension_t_s", b->extension_t_s, 1);
    key_num(f, in, "extension_bound_um", b->extension_bound_um, 1);
    key_num(f, in, "velocity_max_mmps", b->velocity_max_mmps, 1);
    key_num(f, in, "velocity_rod", b->velocity_rod, 1);
    key_num(f, in, "velocity_t_s", b->velocity_t_s, 1);
    key_num(f, in, "velocity_bound_mmps", b->velocity_bound_mmps, 1);
    key_num(f, in, "force_max_N", b->force_max_N, 1);
    key_num(f, in, "force_rod", b->force_rod, 1);
    key_num(f, in, "force_t_s", b->force_t_s, 1);
    key_num(f, in, "force_bound_N", b->force_bound_N, 1);
    key_num(f, in, "contact_mismatches", b->contact_mismatches, 1);
    key_num(f, in, "phase_mismatches", b->phase_mismatches, 1);
    fprintf(f, "%*s\"per_rod\": [\n", in, "");
    for (int r = 0; r < b->rods; r++) {
        fprintf(f, "%*s{\"rod\": %d, \"extension_um\": ", in + 2, "", r);
        tldr_json_number(f, b->extension_um[r]);
        fputs(", \"velocity_mmps\": ", f);
        tldr_json_number(f, b->velocity_mmps[r]);
        fputs(", \"force_N\": ", f);
        tldr_json_number(f, b->force_N[r]);
        fputs(r + 1 < b->rods ? "},\n" : "}\n", f);
    }
    fprintf(f, "%*s]\n%*s}", in, "", indent, "");
}
