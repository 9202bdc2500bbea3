/* The header-only player on hand-made tables, compiled as firmware compiles it (C99, -pedantic, -Werror; see
 * meson.build): CRC check value, init's refusals, exact values at the knots, the Hermite cubic, linear velocity
 * and force, held flags, event knots with a jump, the end, and the integer ranges at the format's limits. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "tldr_player.h"

/* Table A: one rod, ticks of 10 ms, extension the cubic l(t) = 1000 + 20000 t - 300000 t^2 + 5e6 t^3 um (t in s),
 * velocity its derivative at the ticks in 1 um/s counts. */
static const int32_t a_l[3] = {1000, 1175, 1320};
static const int16_t a_v[3] = {20000, 15500, 14000};
static const int16_t a_f[3] = {100, -200, 300}; /* 1 mN counts */
static const int32_t a_theta[3] = {0, 1000000, -500000};
static const uint32_t a_contact[3] = {0x1u, 0x0u, 0x1u};
static const uint8_t a_phase[3] = {0, 1, 1};

static tldr_player_table table_a(void)
{
    tldr_player_table t;
    memset(&t, 0, sizeof t);
    t.format_version = TLDR_PLAYER_FORMAT_VERSION;
    t.rods = 1;
    t.samples = 3;
    t.tick_us = 10000;
    t.duration_us = 20000;
    t.v_lsb_nmps = 1000;
    t.f_lsb_uN = 1000;
    t.l_um = a_l;
    t.v = a_v;
    t.f = a_f;
    t.theta_urad = a_theta;
    t.contact = a_contact;
    t.phase = a_phase;
    t.crc32 = tldr_player_payload_crc32(&t);
    return t;
}

static double cubic_um(double t_s)
{
    return 1000.0 + 20000.0 * t_s - 300000.0 * t_s * t_s + 5e6 * t_s * t_s * t_s;
}

static void test_crc(void)
{
    const uint8_t check[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    tap_ok(tldr_player_crc32(check, 9) == 0xCBF43926u, "CRC-32 of \"123456789\" is the IEEE check value 0xCBF43926");
}

static void test_init(void)
{
    tldr_player p;
    tldr_player_output out;
    tldr_player_table t = table_a();
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_OK, "init accepts a well-formed table");
    tap_ok(tldr_player_init(0, &t) == TLDR_PLAYER_ERR_ARGUMENT && tldr_player_init(&p, 0) == TLDR_PLAYER_ERR_ARGUMENT,
           "init refuses null pointers");
    tap_ok(tldr_player_step(&p, 0, &out) == TLDR_PLAYER_ERR_ARGUMENT,
           "a failed init leaves a player that refuses to step");

    t.format_version = 2;
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_ERR_VERSION, "init refuses another format version");
    t = table_a();
    t.samples = 1;
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_ERR_SHAPE, "init refuses a table of one sample");
    t = table_a();
    t.duration_us = 20001;
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_ERR_SHAPE, "init refuses a duration beyond the last tick");
    t = table_a();
    t.duration_us = 10000;
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_ERR_SHAPE, "init refuses a duration that leaves a sample over");
    t = table_a();
    t.tick_us = 0;
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_ERR_SHAPE, "init refuses a zero tick");
    t = table_a();
    t.v_lsb_nmps = TLDR_PLAYER_MAX_LSB + 1u;
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_ERR_SHAPE, "init refuses a velocity scale beyond the limit");
    t = table_a();
    t.rods = 33;
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_ERR_SHAPE, "init refuses 33 rods");
    t = table_a();
    t.crc32 ^= 0x10u;
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_ERR_CRC, "init refuses a wrong CRC");
    {
        int16_t f2[3];
        memcpy(f2, a_f, sizeof f2);
        f2[1] ^= 0x0100;
        t = table_a();
        t.f = f2;
        tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_ERR_CRC, "init detects one flipped bit in the forces");
    }
    tap_ok(strcmp(tldr_player_status_string(TLDR_PLAYER_ERR_CRC), "table CRC-32 mismatch (corrupted payload)") == 0,
           "every status has a message");
}

static void test_values(void)
{
    tldr_player p;
    tldr_player_output out;
    tldr_player_table t = table_a();
    uint32_t u;
    double worst_l = 0.0, worst_v = 0.0, worst_f = 0.0, worst_th = 0.0;
    int flags_ok = 1, ends_ok = 1;
    tldr_player_init(&p, &t);
    tldr_player_step(&p, 10000, &out);
    tap_ok(out.l_um[0] == 1175 && out.v_umps[0] == 15500 && out.f_mN[0] == -200 && out.theta_urad == 1000000 &&
               out.contact == 0u && out.phase == 1u && out.end == 0u,
           "at a tick the player returns the tick's values exactly");
    for (u = 0; u < 20000; u += 37) {
        const uint32_t k = u / 10000, tau = u - k * 10000;
        const double s = tau / 10000.0;
        tldr_player_step(&p, u, &out);
        worst_l = fmax(worst_l, fabs(out.l_um[0] - cubic_um(u * 1e-6)));
        worst_v = fmax(worst_v, fabs(out.v_umps[0] - (a_v[k] + s * (a_v[k + 1] - a_v[k]))));
        worst_f = fmax(worst_f, fabs(out.f_mN[0] - (a_f[k] + s * (a_f[k + 1] - a_f[k]))));
        /* time inside an interval is resolved to 1/65536 of it */
        worst_th = fmax(worst_th, fabs(out.theta_urad - (a_theta[k] + s * (a_theta[k + 1] - a_theta[k]))) /
                                      (1.0 + fabs((double)a_theta[k + 1] - a_theta[k]) / 65536.0));
        flags_ok &= out.contact == a_contact[k] && out.phase == a_phase[k];
        ends_ok &= out.end == 0u;
    }
    tap_ok(worst_l <= 1.0, "extension: the Hermite cubic reproduces a cubic plan within 1 um (worst %.3f um)", worst_l);
    tap_ok(worst_v <= 1.0, "velocity: linear between the ticks within 1 um/s (worst %.3f)", worst_v);
    tap_ok(worst_f <= 1.0, "force: linear between the ticks within 1 mN (worst %.3f)", worst_f);
    tap_ok(worst_th <= 1.0, "roll angle: linear between the ticks within 1 urad + 1/65536 of its change (worst %.3f "
           "of that)", worst_th);
    tap_ok(flags_ok, "contact and phase are held from the tick at or before t");
    tap_ok(ends_ok, "the end flag stays 0 before the end");
    tldr_player_step(&p, 20000, &out);
    tap_ok(out.end == 1u && out.l_um[0] == 1320 && out.v_umps[0] == 14000 && out.f_mN[0] == 300,
           "at the end: the last sample, end flag set");
    tldr_player_step(&p, 0xFFFFFFFFu, &out);
    tap_ok(out.end == 1u && out.l_um[0] == 1320 && out.phase == 1u, "long after the end: the last sample is held");
}

/* Table A with an event at 15 ms (inside the second interval) where everything jumps. */
static const uint32_t b_et[1] = {15000}, b_etick[1] = {2};
static const uint8_t b_ephase[2] = {1, 2};
static const uint32_t b_econtact[2] = {0x0u, 0x1u};
static const int32_t b_etheta[2] = {250000, 250000};
static const int32_t b_el[2] = {1250, 1300};
static const int16_t b_ev[2] = {15000, -3000};
static const int16_t b_ef[2] = {250, -100};

static void test_event(void)
{
    tldr_player p;
    tldr_player_output o1, o2, o3;
    tldr_player_table t = table_a();
    t.events = 1;
    t.event_t_us = b_et;
    t.event_tick = b_etick;
    t.event_phase = b_ephase;
    t.event_contact = b_econtact;
    t.event_theta_urad = b_etheta;
    t.event_l_um = b_el;
    t.event_v = b_ev;
    t.event_f = b_ef;
    t.crc32 = tldr_player_payload_crc32(&t);
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_OK, "init accepts a table with an event");
    tldr_player_step(&p, 14999, &o1);
    tldr_player_step(&p, 15000, &o2);
    tldr_player_step(&p, 17500, &o3);
    tap_ok(abs(o1.f_mN[0] - 250) <= 1 && abs(o1.l_um[0] - 1250) <= 1 && o1.phase == 1u && o1.contact == 0u,
           "1 us before the event: the event's 'before' values (force %d mN, extension %d um)", (int)o1.f_mN[0],
           (int)o1.l_um[0]);
    tap_ok(o2.f_mN[0] == -100 && o2.l_um[0] == 1300 && o2.v_umps[0] == -3000 && o2.phase == 2u && o2.contact == 1u,
           "at the event: exactly its 'after' values");
    tap_ok(abs(o3.f_mN[0] - 100) <= 1 && abs(o3.v_umps[0] - 5500) <= 1,
           "after the event: linear from the 'after' knot to the next tick (force %d mN, velocity %d um/s)",
           (int)o3.f_mN[0], (int)o3.v_umps[0]);
    {
        uint32_t tick_bad[1] = {1};
        t.event_tick = tick_bad;
        tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_ERR_SHAPE,
               "init refuses an event whose tick is not ceil(t / tick)");
    }
}

/* The format's extremes: 1 s ticks, the largest scales, full-scale counts, +-2e9 um. */
static const int32_t c_l[4] = {2000000000, -2000000000, -2000000000, 2000000000};
static const int16_t c_v[4] = {32767, -32768, -32768, 32767};
static const int16_t c_f[4] = {-32768, 32767, 32767, -32768};
static const int32_t c_theta[2] = {2000000000, -2000000000};
static const uint32_t c_contact[2] = {0xFFFFFFFFu, 0u};
static const uint8_t c_phase[2] = {255, 0};

static void test_extremes(void)
{
    tldr_player p;
    tldr_player_output out;
    tldr_player_table t;
    int i, r;
    double worst = 0.0;
    memset(&t, 0, sizeof t);
    t.format_version = TLDR_PLAYER_FORMAT_VERSION;
    t.rods = 2;
    t.samples = 2;
    t.tick_us = TLDR_PLAYER_MAX_TICK_US;
    t.duration_us = TLDR_PLAYER_MAX_TICK_US;
    t.v_lsb_nmps = TLDR_PLAYER_MAX_LSB;
    t.f_lsb_uN = TLDR_PLAYER_MAX_LSB;
    t.l_um = c_l;
    t.v = c_v;
    t.f = c_f;
    t.theta_urad = c_theta;
    t.contact = c_contact;
    t.phase = c_phase;
    t.crc32 = tldr_player_payload_crc32(&t);
    tap_ok(tldr_player_init(&p, &t) == TLDR_PLAYER_OK, "init accepts the format's extremes");
    /* a grid, and the times around 65536 us where the quotient tau / h needs more than 32 bits */
    static const uint32_t extra[6] = {65534u, 65535u, 65536u, 65537u, 999998u, 999999u};
    for (i = 0; i < 127 + 6; i++) {
        const uint32_t u = i < 127 ? i * 7919u : extra[i - 127];
        const double s = u / 1e6, h = 1.0;
        tldr_player_step(&p, u, &out);
        for (r = 0; r < 2; r++) {
            const double l0 = c_l[r], l1 = c_l[2 + r], v0 = c_v[r] * 4000.0, v1 = c_v[2 + r] * 4000.0;
            const double l = (2 * s * s * s - 3 * s * s + 1) * l0 + (3 * s * s - 2 * s * s * s) * l1 +
                             h * ((s * s * s - 2 * s * s + s) * v0 + (s * s * s - s * s) * v1);
            const double v = v0 + s * (v1 - v0), f = (c_f[r] + s * (c_f[2 + r] - c_f[r])) * 4000.0;
            /* resolution: 1/65536 of the interval in time and in the Hermite basis */
            const double fd = 4000.0 * fabs((double)c_f[2 + r] - c_f[r]);
            const double lres = 2.5 * (fabs(l1 - l0) + h * (fabs(v0) + fabs(v1))) / 65536.0;
            worst = fmax(worst, fabs(out.l_um[r] - l) / (lres + 2.0));
            worst = fmax(worst, fabs(out.v_umps[r] - v) / (fabs(v1 - v0) / 65536.0 + 2.0));
            worst = fmax(worst, fabs(out.f_mN[r] - f) / (fd / 65536.0 + 2.0));
        }
    }
    tap_ok(worst <= 1.0, "at the extremes the integer path agrees with the real-number formulas to 1/65536 of the "
           "interval's change (worst %.3f of that; no overflow, which UBSan would report)", worst);
}

int main(void)
{
    test_crc();
    test_init();
    test_values();
    test_event();
    test_extremes();
    return tap_done();
}
