/* Export -> table -> the player compiled as firmware (player_c99.c) against the continuous plan: the quantisation
 * budget holds at 1000 random times, events are played where they happen, a flipped bit anywhere in the payload
 * is caught by init's CRC check, a rate too low is refused with the numbers, and bad settings with their names. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "export/export.h"
#include "player_c99.h"
#include "sources.h"
#include "tap.h"

static uint64_t rng_state = 0x9E3779B97F4A7C15ull;

static uint32_t rng_u32(void) /* xorshift64*: deterministic, no global libc state */
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (uint32_t)((rng_state * 0x2545F4914F6CDD1Dull) >> 32);
}

typedef struct deviation {
    double l_um, v_mmps, f_N;
} deviation;

/* The firmware player at n random times in [0, duration + 2 ticks] against the plan at the same times. */
static int replay_random(const tldr_export_table *t, const tldr_export_source *src, int n, deviation *worst)
{
    const tldr_player_table *pt = tldr_export_table_player(t);
    tldr_player p;
    memset(worst, 0, sizeof *worst);
    if (c99_player_init(&p, pt) != TLDR_PLAYER_OK) return 0;
    const uint32_t span = pt->duration_us + 2 * pt->tick_us;
    for (int i = 0; i < n; i++) {
        const uint32_t u = rng_u32() % span;
        tldr_player_output out;
        tldr_export_sample s;
        double t_s;
        int side;
        memset(&s, 0, sizeof s);
        if (c99_player_step(&p, u, &out) != TLDR_PLAYER_OK) return 0;
        tldr_export_table_plan_time(t, u, &t_s, &side);
        if (src->eval(src->ctx, t_s, side, &s, NULL) != TLDR_OK) return 0;
        if ((u >= pt->duration_us) != (out.end == 1u)) return 0;
        tldr_export_sample played;
        tldr_export_output_to_sample(&out, src->rods, &played);
        for (int r = 0; r < src->rods; r++) {
            worst->l_um = fmax(worst->l_um, 1e6 * fabs(played.l_m[r] - s.l_m[r]));
            worst->v_mmps = fmax(worst->v_mmps, 1e3 * fabs(played.ldot_mps[r] - s.ldot_mps[r]));
            worst->f_N = fmax(worst->f_N, fabs(played.force_N[r] - s.force_N[r]));
        }
    }
    return 1;
}

/* The replay within the settings' bounds, and no worse than the budget measured densely (plus 10 % and one
 * output count: a random time can fall between two of the budget's 20 points per interval). */
static void check_replay(const char *what, const tldr_export_table *t, const tldr_export_source *src,
                         const tldr_export_settings *set)
{
    const tldr_export_budget *b = tldr_export_table_budget(t);
    deviation w;
    int ok = replay_random(t, src, 1000, &w);
    tap_ok(ok, "%s: the C99 player replays 1000 random times (end flag right)", what);
    tap_ok(w.l_um <= set->extension_bound_m * 1e6 && w.v_mmps <= set->velocity_bound_mps * 1e3 &&
               w.f_N <= set->force_bound_N,
           "%s: at 1000 random times the player is within the bounds: extension %.3g um, velocity %.3g mm/s, "
           "force %.3g N", what, w.l_um, w.v_mmps, w.f_N);
    tap_ok(w.l_um <= 1.1 * b->extension_max_um + 1.0 && w.v_mmps <= 1.1 * b->velocity_max_mmps + 0.001 &&
               w.f_N <= 1.1 * b->force_max_N + 0.001,
           "%s: ... and within the reported budget (%.3g um, %.3g mm/s, %.3g N)", what, b->extension_max_um,
           b->velocity_max_mmps, b->force_max_N);
}

static void test_smooth10(void)
{
    tldr_export_source src;
    tldr_export_settings set;
    tldr_export_table *t = NULL;
    tldr_error err = {0};
    smooth10_source(&src);
    tldr_export_settings_default(&set);
    tldr_status st = tldr_export_build(&t, &src, &set, &err);
    if (!tap_ok(st == TLDR_OK && t, "smooth10 (10 rods, 4 s, 2 events) exports at the defaults: %s",
                st == TLDR_OK ? "ok" : err.msg))
        return;
    const tldr_player_table *p = tldr_export_table_player(t);
    const tldr_export_budget *b = tldr_export_table_budget(t);
    tldr_export_budget_print(b, stdout, "# ");
    tap_ok(p->tick_us == 5000 && p->duration_us == 4000000 && p->samples == 801 && p->rods == 10 && p->events == 2,
           "smooth10: tick 5000 us, 801 samples, the last one exactly at tf");
    tap_ok(p->event_t_us[0] == 1223457 && p->event_tick[0] == 245 && p->event_t_us[1] == 2531235 &&
               p->event_tick[1] == 507 && strcmp(p->event_what[0], "phase boundary") == 0 &&
               strcmp(p->event_what[1], "edge impact") == 0,
           "smooth10: events sorted, at their microsecond, with the first tick at or after them and their names");
    const size_t R = 10, N = 801, E = 2;
    tap_ok(b->payload_bytes == N * R * 8 + N * 9 + E * 8 + 2 * E * 9 + 2 * E * R * 8,
           "smooth10: payload %zu bytes = the arrays' sizes", b->payload_bytes);
    tap_ok(b->extension_max_um <= 50.0 && b->velocity_max_mmps <= 1.0 && b->force_max_N <= 0.5 && b->knots == 0,
           "smooth10: budget within the default bounds without plan knots");
    check_replay("smooth10", t, &src, &set);

    /* the jumps are played where they happen: 1 us before the event and at it */
    tldr_player pl;
    tldr_player_output o1, o2;
    c99_player_init(&pl, p);
    c99_player_step(&pl, p->event_t_us[0] - 1, &o1);
    c99_player_step(&pl, p->event_t_us[0], &o2);
    double worst = 0.0;
    for (int r = 0; r < 10; r++) worst = fmax(worst, fabs(1e-3 * (o2.f_mN[r] - o1.f_mN[r]) - 4.0));
    tap_ok(worst < 0.01 && o1.phase == 0 && o2.phase == 1,
           "phase boundary: every force jumps by 4 N within 1 us (worst %.4f N off), the phase with it", worst);
    c99_player_step(&pl, p->event_t_us[1] - 1, &o1);
    c99_player_step(&pl, p->event_t_us[1], &o2);
    worst = 0.0;
    for (int r = 0; r < 10; r++)
        worst = fmax(worst, fabs(1e-6 * (o2.v_umps[r] - o1.v_umps[r]) - 0.02 * ((r % 3) - 1)));
    tap_ok(worst < 1e-4 && o2.phase == 2 && o2.contact == 0x124u,
           "edge impact: every velocity jumps by its kink within 1 us (worst %.2g m/s off), contact switches", worst);
    tldr_export_table_free(t);
}

/* Flips one bit of one element in each array (and header word) of a copy; init must refuse every one. */
static void test_crc(void)
{
    tldr_export_source src;
    tldr_export_settings set;
    tldr_export_table *t = NULL;
    smooth10_source(&src);
    tldr_export_settings_default(&set);
    set.rate_hz = 50;
    if (!tap_ok(tldr_export_build(&t, &src, &set, NULL) == TLDR_OK, "CRC: smooth10 at 50 Hz")) return;
    const tldr_player_table *p = tldr_export_table_player(t);
    const size_t R = p->rods, N = p->samples, E = p->events;
    struct {
        const char *name;
        const void *src;
        size_t bytes;
        int shape_checked; /* event times and ticks are also checked for order and consistency */
    } arr[] = {
        {"l_um", p->l_um, N * R * 4, 0},           {"v", p->v, N * R * 2, 0},
        {"f", p->f, N * R * 2, 0},                 {"theta_urad", p->theta_urad, N * 4, 0},
        {"contact", p->contact, N * 4, 0},         {"phase", p->phase, N, 0},
        {"event_t_us", p->event_t_us, E * 4, 1},   {"event_tick", p->event_tick, E * 4, 1},
        {"event_phase", p->event_phase, 2 * E, 0}, {"event_contact", p->event_contact, 2 * E * 4, 0},
        {"event_theta_urad", p->event_theta_urad, 2 * E * 4, 0},
        {"event_l_um", p->event_l_um, 2 * E * R * 4, 0},
        {"event_v", p->event_v, 2 * E * R * 2, 0}, {"event_f", p->event_f, 2 * E * R * 2, 0},
    };
    const int narr = (int)(sizeof arr / sizeof arr[0]);
    void *copy[14];
    for (int i = 0; i < narr; i++) {
        copy[i] = malloc(arr[i].bytes);
        memcpy(copy[i], arr[i].src, arr[i].bytes);
    }
    tldr_player_table c = *p;
    c.l_um = copy[0];
    c.v = copy[1];
    c.f = copy[2];
    c.theta_urad = copy[3];
    c.contact = copy[4];
    c.phase = copy[5];
    c.event_t_us = copy[6];
    c.event_tick = copy[7];
    c.event_phase = copy[8];
    c.event_contact = copy[9];
    c.event_theta_urad = copy[10];
    c.event_l_um = copy[11];
    c.event_v = copy[12];
    c.event_f = copy[13];
    tldr_player pl;
    tap_ok(c99_player_init(&pl, &c) == TLDR_PLAYER_OK, "CRC: the copied table plays");
    int caught = 0, exact = 0;
    for (int i = 0; i < narr; i++) {
        uint8_t *bytes = copy[i];
        const size_t byte = rng_u32() % arr[i].bytes;
        const uint8_t bit = (uint8_t)(1u << (rng_u32() % 8));
        bytes[byte] ^= bit;
        tldr_player_status s = c99_player_init(&pl, &c);
        caught += s != TLDR_PLAYER_OK;
        exact += s == TLDR_PLAYER_ERR_CRC || (arr[i].shape_checked && s == TLDR_PLAYER_ERR_SHAPE);
        if (s == TLDR_PLAYER_OK)
            tap_diag("flipping bit 0x%02x of byte %zu in %s went unnoticed", bit, byte, arr[i].name);
        bytes[byte] ^= bit;
    }
    tap_ok(caught == narr && exact == narr,
           "CRC: one flipped bit in each of the %d arrays is refused by init (%d of %d)", narr, caught, narr);
    /* header words; the counts lose their lowest set bit (a larger count would read beyond the arrays) */
    uint32_t *words[] = {&c.rods, &c.samples, &c.events, &c.tick_us, &c.duration_us, &c.v_lsb_nmps, &c.f_lsb_uN};
    caught = 0;
    for (int i = 0; i < 7; i++) {
        const uint32_t bit = i < 3 ? (*words[i] & (0u - *words[i])) : 1u;
        *words[i] ^= bit;
        caught += c99_player_init(&pl, &c) != TLDR_PLAYER_OK;
        *words[i] ^= bit;
    }
    tap_ok(caught == 7, "CRC: one bit flipped in each header word is refused too (%d of 7)", caught);
    tap_ok(c99_player_init(&pl, &c) == TLDR_PLAYER_OK, "CRC: restored, the table plays again");
    for (int i = 0; i < narr; i++) free(copy[i]);
    tldr_export_table_free(t);
}

static void test_obstacle(const char *csv)
{
    plan_csv *plan = NULL;
    tldr_export_source src;
    tldr_export_settings set;
    tldr_export_table *t = NULL;
    tldr_error err = {0};
    if (!tap_ok(plan_csv_load(csv, &plan, &src, &err) == TLDR_OK, "obstacle: the reference schedule %s loads %s",
                csv, err.msg))
        return;
    tldr_export_settings_default(&set);
    /* 100 Hz: the unrefined climb's force steps (measured: 7 of them) fall between ticks, so the export needs plan
     * knots there; at the default 200 Hz it needs none */
    set.rate_hz = 100.0;
    tldr_status st = tldr_export_build(&t, &src, &set, &err);
    if (tap_ok(st == TLDR_OK, "obstacle (%d rods, %.3f s, %d events): exports at 100 Hz: %s", src.rods,
               src.tf_s - src.t0_s, src.nevents, st == TLDR_OK ? "ok" : err.msg)) {
        const tldr_export_budget *b = tldr_export_table_budget(t);
        tldr_export_budget_print(b, stdout, "# ");
        tap_ok(b->knots > 0 && b->knots <= TLDR_EXPORT_MAX_KNOTS,
               "obstacle: %d collocation points became knots where the ticks were too coarse", b->knots);
        check_replay("obstacle", t, &src, &set);
        tldr_export_table_free(t);
    }
    /* without candidate knots the same rate cannot follow the plan */
    src.nknots = 0;
    set.check_points = 4; /* the rate search probes up to 8 kHz: keep it cheap */
    st = tldr_export_build(&t, &src, &set, &err);
    tap_ok(st == TLDR_ERR_INFEASIBLE && strstr(err.msg, "deviates"),
           "obstacle without plan knots at 100 Hz: refused: %s", err.msg);
    plan_csv_free(plan);
}

static void test_low_rate(void)
{
    tldr_export_source src;
    tldr_export_settings set;
    tldr_export_table *t = NULL;
    tldr_error err = {0};
    fast_source(&src);
    tldr_export_settings_default(&set);
    set.rate_hz = 20;
    tldr_status st = tldr_export_build(&t, &src, &set, &err);
    const char *try_at = strstr(err.msg, "try a rate >= ");
    const double suggested = try_at ? strtod(try_at + strlen("try a rate >= "), NULL) : 0.0;
    tap_ok(st == TLDR_ERR_INFEASIBLE && !t && strstr(err.msg, "rate 20 Hz: rod ") && strstr(err.msg, "deviates") &&
               strstr(err.msg, "(bound ") && suggested > 20.0,
           "fast plan at 20 Hz: refused (exit %d) with the numbers: %s", tldr_status_exit_code(st), err.msg);
    set.rate_hz = suggested;
    st = tldr_export_build(&t, &src, &set, &err);
    tap_ok(st == TLDR_OK, "fast plan at the suggested %g Hz: exports", suggested);
    tldr_export_table_free(t);
    set.rate_hz = suggested / 2.0;
    st = tldr_export_build(&t, &src, &set, &err);
    tap_ok(st == TLDR_ERR_INFEASIBLE, "fast plan at half of it (%g Hz): refused", suggested / 2.0);
    tldr_export_table_free(t);

    /* a rate the user did not choose (raise_rate): built at the rate the refusal would suggest, saying why */
    tldr_export_settings_default(&set);
    set.rate_hz = 20;
    set.raise_rate = 1;
    st = tldr_export_build(&t, &src, &set, &err);
    const tldr_export_budget *b = st == TLDR_OK ? tldr_export_table_budget(t) : NULL;
    tap_ok(b && b->rate_hz == suggested && b->requested_rate_hz == 20.0 && strstr(b->raised_because, "rod ") &&
               strstr(b->raised_because, " against ") && b->extension_max_um <= b->extension_bound_um &&
               b->velocity_max_mmps <= b->velocity_bound_mmps && b->force_max_N <= b->force_bound_N,
           "fast plan at a default 20 Hz: built at %g Hz (requested %g Hz) because %s", b ? b->rate_hz : 0.0,
           b ? b->requested_rate_hz : 0.0, b ? b->raised_because : err.msg);
    tldr_export_table_free(t);
    set.rate_hz = suggested;
    st = tldr_export_build(&t, &src, &set, &err);
    b = st == TLDR_OK ? tldr_export_table_budget(t) : NULL;
    tap_ok(b && b->rate_hz == suggested && b->requested_rate_hz == suggested && !b->raised_because[0],
           "a default rate that meets every bound is kept (%g Hz)", suggested);
    tldr_export_table_free(t);

    tldr_export_settings_default(&set);
    set.extension_bound_m = 1e-7; /* below the 1 um resolution */
    set.check_points = 2;         /* the search probes up to 100 kHz: keep it cheap */
    st = tldr_export_build(&t, &src, &set, &err);
    tap_ok(st == TLDR_ERR_INFEASIBLE && strstr(err.msg, "no rate up to 100000 Hz"),
           "a bound below the resolution: refused, no rate helps: %s", err.msg);
    set.raise_rate = 1;
    st = tldr_export_build(&t, &src, &set, &err);
    tap_ok(st == TLDR_ERR_INFEASIBLE && !t && strstr(err.msg, "no rate up to 100000 Hz"),
           "the same with a default rate: still refused, no rate to raise it to");
}

static void expect_input(tldr_status st, const tldr_error *err, const char *needle, const char *what)
{
    tap_ok(st == TLDR_ERR_INPUT && strstr(err->msg, needle), "%s refused: %s", what, err->msg);
}

static void test_bad_settings(void)
{
    tldr_export_source src;
    tldr_export_settings set;
    tldr_export_table *t = NULL;
    tldr_error err = {0};
    smooth10_source(&src);
    const double rates[] = {0.0, -5.0, NAN, INFINITY, 2e5};
    const char *names[] = {"rate 0", "rate -5", "rate nan", "rate inf", "rate 200 kHz"};
    for (int i = 0; i < 5; i++) {
        tldr_export_settings_default(&set);
        set.rate_hz = rates[i];
        expect_input(tldr_export_build(&t, &src, &set, &err), &err, "export rate", names[i]);
    }
    tldr_export_settings_default(&set);
    set.extension_bound_m = 0.0;
    expect_input(tldr_export_build(&t, &src, &set, &err), &err, "export extension_bound", "extension bound 0");
    tldr_export_settings_default(&set);
    set.velocity_bound_mps = -1.0;
    expect_input(tldr_export_build(&t, &src, &set, &err), &err, "export velocity_bound", "velocity bound -1");
    tldr_export_settings_default(&set);
    set.force_bound_N = NAN;
    expect_input(tldr_export_build(&t, &src, &set, &err), &err, "export force_bound", "force bound nan");
    tldr_export_settings_default(&set);
    set.check_points = 0;
    expect_input(tldr_export_build(&t, &src, &set, &err), &err, "export check_points", "check_points 0");
    tldr_export_settings_default(&set);
    set.formats = 8;
    expect_input(tldr_export_build(&t, &src, &set, &err), &err, "export formats", "format bit 8");

    unsigned f = 0;
    tap_ok(tldr_export_formats_parse("json,header", &f, &err) == TLDR_OK &&
               f == (TLDR_EXPORT_FORMAT_JSON | TLDR_EXPORT_FORMAT_HEADER),
           "formats 'json,header' parse");
    expect_input(tldr_export_formats_parse("header,xml", &f, &err), &err, "unknown format 'xml'", "format 'xml'");
    expect_input(tldr_export_formats_parse("", &f, &err), &err, "unknown format ''", "an empty format list");
    tap_ok(strcmp(tldr_export_format_name(TLDR_EXPORT_FORMAT_CSV), "csv") == 0 && !tldr_export_format_name(3),
           "format names");

    /* samples: 100 kHz over an hour */
    tldr_export_source longer = src;
    longer.tf_s = longer.t0_s + 3600.0;
    longer.nevents = 0;
    tldr_export_settings_default(&set);
    set.rate_hz = 1e5;
    expect_input(tldr_export_build(&t, &longer, &set, &err), &err, "samples (more than 2000000)",
                 "100 kHz over an hour");

    tldr_export_settings_default(&set);
    tldr_export_source bad = src;
    bad.rods = 33;
    expect_input(tldr_export_build(&t, &bad, &set, &err), &err, "export source rods", "33 rods");
    bad = src;
    bad.tf_s = bad.t0_s;
    expect_input(tldr_export_build(&t, &bad, &set, &err), &err, "must last", "a plan of zero length");
    bad = src;
    bad.v_max_mps = 0.0;
    expect_input(tldr_export_build(&t, &bad, &set, &err), &err, "v_max_mps", "a zero speed limit");
    bad = src;
    bad.name = "";
    expect_input(tldr_export_build(&t, &bad, &set, &err), &err, "needs a name", "an empty name");
    bad = src;
    const double late[1] = {9.0};
    bad.nevents = 1;
    bad.event_t_s = late;
    expect_input(tldr_export_build(&t, &bad, &set, &err), &err, "outside the plan", "an event after tf");
    bad = src;
    bad.v_max_mps = 0.05; /* the plan moves at up to 0.095 m/s: beyond 1.25 x 0.05 */
    tldr_status st = tldr_export_build(&t, &bad, &set, &err);
    tap_ok(st == TLDR_ERR_INFEASIBLE && strstr(err.msg, "outside the table's range"),
           "a plan faster than its limit allows: refused: %s", err.msg);

    bad = src;
    bad.name = "2nd-climb.v1";
    st = tldr_export_build(&t, &bad, &set, &err);
    tap_ok(st == TLDR_OK && strcmp(tldr_export_table_identifier(t), "s_2nd_climb_v1") == 0,
           "the name '2nd-climb.v1' becomes the C identifier '%s'",
           st == TLDR_OK ? tldr_export_table_identifier(t) : "");
    tldr_export_table_free(t);
}

int main(int argc, char **argv)
{
    test_smooth10();
    test_crc();
    if (argc > 1) test_obstacle(argv[1]);
    else tap_ok(0, "usage: test_export_replay results/obstacle/schedule.csv");
    test_low_rate();
    test_bad_settings();
    return tap_done();
}
