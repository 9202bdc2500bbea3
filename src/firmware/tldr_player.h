/* tldr_player.h: plays a tldropt setpoint table (format version 1) in rod-controller firmware.
 *
 * Header-only C99. Includes only <stdint.h>; no allocation, no libm, no floating point at all: the hot path
 * (tldr_player_step) is integer arithmetic with int64 intermediates. The table struct below is both what
 * `tldropt export` writes into schedule_<name>.h (static const arrays) and what host tools build in memory, so the
 * code that plays a table in the verification is the code that is flashed.
 *
 * Usage (a 1 kHz control interrupt; the complete example is in docs/export-format.md):
 *
 *     #include "schedule_obstacle.h"            (includes this header)
 *     static tldr_player player;
 *     if (tldr_player_init(&player, &obstacle_table) != TLDR_PLAYER_OK) fault();   (checks version and CRC)
 *     ...
 *     tldr_player_output out;
 *     tldr_player_step(&player, t_us_since_start, &out);   (out.l_um[r], out.v_umps[r], out.f_mN[r], out.end)
 *
 * Interpolation between knots (a knot is a tick, or one side of an event; see docs/export-format.md):
 *   extension  cubic Hermite through (l, v) at both knots: C1, and exact for the plan's slope at every knot;
 *   velocity   linear between the knots' velocity feed-forwards: the Hermite cubic's derivative amplifies the
 *              1 um extension rounding by up to 1.5 / h (measured at 1 kHz on a smooth 10-rod plan: 4.9 mm/s
 *              against 0.0024 mm/s linear, and far worse on the short intervals next to an event);
 *   force      linear; roll angle linear;
 *   contact and phase  held from the knot at or before t.
 * Events (phase boundaries, impacts) are knots at their exact microsecond with the values just before and just
 * after, so a jump or a kink in the plan is played where it happens, not smeared over a tick.
 * Before 0 nothing exists (t is unsigned); from duration_us on the last sample is held and out.end is 1. */
#ifndef TLDR_PLAYER_H
#define TLDR_PLAYER_H

#include <stdint.h>

#define TLDR_PLAYER_FORMAT_VERSION 1u

/* Limits that keep every intermediate of tldr_player_step inside int64 (checked by tldr_player_init). */
#define TLDR_PLAYER_MAX_RODS 32u
#define TLDR_PLAYER_MAX_EVENTS 1024u
#define TLDR_PLAYER_MAX_TICK_US 1000000u   /* 1 Hz */
#define TLDR_PLAYER_MAX_LSB 4000000u       /* v_lsb_nmps and f_lsb_uN: 100 m/s and 100 kN at 1.25 x / 32767 */

typedef enum tldr_player_status {
    TLDR_PLAYER_OK = 0,
    TLDR_PLAYER_ERR_ARGUMENT = 1, /* a null pointer, or step without a successful init */
    TLDR_PLAYER_ERR_VERSION = 2,  /* the table's format_version is not TLDR_PLAYER_FORMAT_VERSION */
    TLDR_PLAYER_ERR_SHAPE = 3,    /* counts, tick, duration, scales or event order outside the format's rules */
    TLDR_PLAYER_ERR_CRC = 4       /* the payload's CRC-32 differs from table->crc32: corrupted */
} tldr_player_status;

/* One schedule. Arrays are sample-major: rod r of sample k is at [k * rods + r]; event arrays hold two records per
 * event, side 0 (just before) and side 1 (just after): rod r of event e, side s is at [(e * 2 + s) * rods + r]. */
typedef struct tldr_player_table {
    uint32_t format_version; /* TLDR_PLAYER_FORMAT_VERSION; the first member in every format version */
    uint32_t crc32;          /* CRC-32 (IEEE) of the payload serialisation, tldr_player_payload_crc32 */
    uint32_t rods;           /* 1 .. TLDR_PLAYER_MAX_RODS */
    uint32_t samples;        /* >= 2; sample k at k * tick_us for k < samples - 1, the last at duration_us */
    uint32_t events;         /* 0 .. TLDR_PLAYER_MAX_EVENTS */
    uint32_t tick_us;        /* tick period [us], 1 .. TLDR_PLAYER_MAX_TICK_US */
    uint32_t duration_us;    /* (samples - 2) * tick_us < duration_us <= (samples - 1) * tick_us */
    uint32_t v_lsb_nmps;     /* velocity scale [nm/s per count], 1 .. TLDR_PLAYER_MAX_LSB */
    uint32_t f_lsb_uN;       /* force scale [uN per count], 1 .. TLDR_PLAYER_MAX_LSB */
    const int32_t *l_um;        /* [samples * rods] extension setpoint [um] */
    const int16_t *v;           /* [samples * rods] velocity feed-forward [v_lsb_nmps counts] */
    const int16_t *f;           /* [samples * rods] force feed-forward [f_lsb_uN counts] */
    const int32_t *theta_urad;  /* [samples] roll angle [urad], for monitoring */
    const uint32_t *contact;    /* [samples] bit r set: rod r's tip expected on the ground */
    const uint8_t *phase;       /* [samples] phase index */
    const uint32_t *event_t_us; /* [events] time since the start [us], non-decreasing, <= duration_us */
    const uint32_t *event_tick; /* [events] first tick at or after the event: ceil(event_t_us / tick_us) */
    const uint8_t *event_phase;       /* [events * 2] */
    const uint32_t *event_contact;    /* [events * 2] */
    const int32_t *event_theta_urad;  /* [events * 2] */
    const int32_t *event_l_um;        /* [events * 2 * rods] */
    const int16_t *event_v;           /* [events * 2 * rods] */
    const int16_t *event_f;           /* [events * 2 * rods] */
    const char *const *event_what;    /* [events] descriptions, or 0; not covered by the CRC */
    const char *name;                 /* schedule name, or 0; not covered by the CRC */
} tldr_player_table;

/* Setpoints at one time. Only the first `rods` entries of each array are written. */
typedef struct tldr_player_output {
    int32_t l_um[TLDR_PLAYER_MAX_RODS];   /* extension setpoint [um] */
    int32_t v_umps[TLDR_PLAYER_MAX_RODS]; /* velocity feed-forward [um/s] */
    int32_t f_mN[TLDR_PLAYER_MAX_RODS];   /* force feed-forward [mN] */
    uint32_t contact;                     /* bit r set: rod r's tip expected on the ground */
    int32_t theta_urad;                   /* planned roll angle [urad] */
    uint32_t phase;                       /* phase index */
    uint32_t end;                         /* 1 from duration_us on (the last sample is held) */
} tldr_player_output;

/* A player: the table it plays and two scale factors computed once. Fill with tldr_player_init. */
typedef struct tldr_player {
    const tldr_player_table *table; /* 0 until tldr_player_init succeeds */
    uint32_t v_umps_q16;            /* v_lsb_nmps / 1000 in Q16: counts -> um/s */
    uint32_t f_mN_q16;              /* f_lsb_uN / 1000 in Q16: counts -> mN */
    uint32_t hv_tick_q16;           /* um moved in one tick at one velocity count, Q16 */
} tldr_player;

/* ---- CRC-32: IEEE 802.3 polynomial, reflected (0xEDB88320), init and final xor 0xFFFFFFFF ---- */

static inline uint32_t tldr_player_crc32_byte(uint32_t crc, uint8_t byte)
{
    int i;
    crc ^= byte;
    for (i = 0; i < 8; i++) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    return crc;
}

/* Little-endian bytes of a 32- or 16-bit two's-complement word, whatever the host's byte order. */
static inline uint32_t tldr_player_crc32_u32(uint32_t crc, uint32_t v)
{
    crc = tldr_player_crc32_byte(crc, (uint8_t)(v & 0xFFu));
    crc = tldr_player_crc32_byte(crc, (uint8_t)((v >> 8) & 0xFFu));
    crc = tldr_player_crc32_byte(crc, (uint8_t)((v >> 16) & 0xFFu));
    return tldr_player_crc32_byte(crc, (uint8_t)((v >> 24) & 0xFFu));
}

static inline uint32_t tldr_player_crc32_u16(uint32_t crc, uint16_t v)
{
    crc = tldr_player_crc32_byte(crc, (uint8_t)(v & 0xFFu));
    return tldr_player_crc32_byte(crc, (uint8_t)((v >> 8) & 0xFFu));
}

/* CRC-32 of n plain bytes ("123456789" gives 0xCBF43926). */
static inline uint32_t tldr_player_crc32(const uint8_t *bytes, uint32_t n)
{
    uint32_t crc = 0xFFFFFFFFu, i;
    for (i = 0; i < n; i++) crc = tldr_player_crc32_byte(crc, bytes[i]);
    return crc ^ 0xFFFFFFFFu;
}

/* CRC-32 of the payload serialisation (docs/export-format.md): the eight header words format_version, rods,
 * samples, events, tick_us, duration_us, v_lsb_nmps, f_lsb_uN as uint32; then each array whole, in this order,
 * every element little-endian: l_um, v, f, theta_urad, contact, phase, event_t_us, event_tick, event_phase,
 * event_contact, event_theta_urad, event_l_um, event_v, event_f. The caller ensures the counts match the arrays. */
static inline uint32_t tldr_player_payload_crc32(const tldr_player_table *t)
{
    uint32_t c = 0xFFFFFFFFu, i;
    const uint32_t n = t->samples * t->rods, ne = 2u * t->events, nr = ne * t->rods;
    c = tldr_player_crc32_u32(c, t->format_version);
    c = tldr_player_crc32_u32(c, t->rods);
    c = tldr_player_crc32_u32(c, t->samples);
    c = tldr_player_crc32_u32(c, t->events);
    c = tldr_player_crc32_u32(c, t->tick_us);
    c = tldr_player_crc32_u32(c, t->duration_us);
    c = tldr_player_crc32_u32(c, t->v_lsb_nmps);
    c = tldr_player_crc32_u32(c, t->f_lsb_uN);
    for (i = 0; i < n; i++) c = tldr_player_crc32_u32(c, (uint32_t)t->l_um[i]);
    for (i = 0; i < n; i++) c = tldr_player_crc32_u16(c, (uint16_t)t->v[i]);
    for (i = 0; i < n; i++) c = tldr_player_crc32_u16(c, (uint16_t)t->f[i]);
    for (i = 0; i < t->samples; i++) c = tldr_player_crc32_u32(c, (uint32_t)t->theta_urad[i]);
    for (i = 0; i < t->samples; i++) c = tldr_player_crc32_u32(c, t->contact[i]);
    for (i = 0; i < t->samples; i++) c = tldr_player_crc32_byte(c, t->phase[i]);
    for (i = 0; i < t->events; i++) c = tldr_player_crc32_u32(c, t->event_t_us[i]);
    for (i = 0; i < t->events; i++) c = tldr_player_crc32_u32(c, t->event_tick[i]);
    for (i = 0; i < ne; i++) c = tldr_player_crc32_byte(c, t->event_phase[i]);
    for (i = 0; i < ne; i++) c = tldr_player_crc32_u32(c, t->event_contact[i]);
    for (i = 0; i < ne; i++) c = tldr_player_crc32_u32(c, (uint32_t)t->event_theta_urad[i]);
    for (i = 0; i < nr; i++) c = tldr_player_crc32_u32(c, (uint32_t)t->event_l_um[i]);
    for (i = 0; i < nr; i++) c = tldr_player_crc32_u16(c, (uint16_t)t->event_v[i]);
    for (i = 0; i < nr; i++) c = tldr_player_crc32_u16(c, (uint16_t)t->event_f[i]);
    return c ^ 0xFFFFFFFFu;
}

/* ---- shape check and init ---- */

/* The format's rules on counts, tick, duration, scales and events (no CRC). */
static inline tldr_player_status tldr_player_check_shape(const tldr_player_table *t)
{
    uint32_t e;
    if (t->rods < 1u || t->rods > TLDR_PLAYER_MAX_RODS || t->samples < 2u || t->events > TLDR_PLAYER_MAX_EVENTS)
        return TLDR_PLAYER_ERR_SHAPE;
    if ((uint64_t)t->samples * t->rods > 0x7FFFFFFFu) return TLDR_PLAYER_ERR_SHAPE; /* indices fit uint32 */
    if (t->tick_us < 1u || t->tick_us > TLDR_PLAYER_MAX_TICK_US) return TLDR_PLAYER_ERR_SHAPE;
    if ((uint64_t)t->duration_us > (uint64_t)(t->samples - 1u) * t->tick_us ||
        (uint64_t)t->duration_us <= (uint64_t)(t->samples - 2u) * t->tick_us)
        return TLDR_PLAYER_ERR_SHAPE;
    if (t->v_lsb_nmps < 1u || t->v_lsb_nmps > TLDR_PLAYER_MAX_LSB || t->f_lsb_uN < 1u ||
        t->f_lsb_uN > TLDR_PLAYER_MAX_LSB)
        return TLDR_PLAYER_ERR_SHAPE;
    if (!t->l_um || !t->v || !t->f || !t->theta_urad || !t->contact || !t->phase) return TLDR_PLAYER_ERR_SHAPE;
    if (t->events > 0u && (!t->event_t_us || !t->event_tick || !t->event_phase || !t->event_contact ||
                           !t->event_theta_urad || !t->event_l_um || !t->event_v || !t->event_f))
        return TLDR_PLAYER_ERR_SHAPE;
    for (e = 0; e < t->events; e++) {
        if (t->event_t_us[e] > t->duration_us || (e > 0u && t->event_t_us[e] < t->event_t_us[e - 1u]))
            return TLDR_PLAYER_ERR_SHAPE;
        if ((uint64_t)t->event_tick[e] != ((uint64_t)t->event_t_us[e] + t->tick_us - 1u) / t->tick_us)
            return TLDR_PLAYER_ERR_SHAPE;
    }
    return TLDR_PLAYER_OK;
}

/* Checks the table (version, shape, CRC) and prepares p. On failure p->table stays 0 and step refuses. Runs once
 * at start-up: the bitwise CRC costs about 8 shifts per payload byte. */
static inline tldr_player_status tldr_player_init(tldr_player *p, const tldr_player_table *t)
{
    tldr_player_status s;
    if (!p) return TLDR_PLAYER_ERR_ARGUMENT;
    p->table = 0;
    if (!t) return TLDR_PLAYER_ERR_ARGUMENT;
    if (t->format_version != TLDR_PLAYER_FORMAT_VERSION) return TLDR_PLAYER_ERR_VERSION;
    s = tldr_player_check_shape(t);
    if (s != TLDR_PLAYER_OK) return s;
    if (tldr_player_payload_crc32(t) != t->crc32) return TLDR_PLAYER_ERR_CRC;
    p->v_umps_q16 = (uint32_t)(((uint64_t)t->v_lsb_nmps * 65536u + 500u) / 1000u);
    p->f_mN_q16 = (uint32_t)(((uint64_t)t->f_lsb_uN * 65536u + 500u) / 1000u);
    p->hv_tick_q16 = (uint32_t)(((uint64_t)t->tick_us * t->v_lsb_nmps * 65536u + 500000000u) / 1000000000u);
    p->table = t;
    return TLDR_PLAYER_OK;
}

static inline const char *tldr_player_status_string(tldr_player_status s)
{
    switch (s) {
    case TLDR_PLAYER_OK: return "ok";
    case TLDR_PLAYER_ERR_ARGUMENT: return "null pointer or player not initialised";
    case TLDR_PLAYER_ERR_VERSION: return "table format version not supported by this player";
    case TLDR_PLAYER_ERR_SHAPE: return "table counts, tick, scales or events break the format";
    case TLDR_PLAYER_ERR_CRC: return "table CRC-32 mismatch (corrupted payload)";
    }
    return "unknown player status";
}

/* ---- playback ---- */

/* x / 2^k rounded half away from zero, without shifting a negative number (implementation-defined in C). */
static inline int64_t tldr_player_shr_round(int64_t x, unsigned k)
{
    const uint64_t half = (uint64_t)1 << (k - 1u);
    if (x >= 0) return (int64_t)(((uint64_t)x + half) >> k);
    return -(int64_t)(((uint64_t)(-x) + half) >> k);
}

/* One side of a knot: pointers to its rods' values and its scalars. */
typedef struct tldr_player_knot {
    const int32_t *l;
    const int16_t *v, *f;
    int32_t theta;
    uint32_t contact, phase, t_us;
} tldr_player_knot;

static inline void tldr_player_knot_tick(const tldr_player_table *t, uint32_t k, uint32_t t_us,
                                         tldr_player_knot *kn)
{
    kn->l = t->l_um + k * t->rods;
    kn->v = t->v + k * t->rods;
    kn->f = t->f + k * t->rods;
    kn->theta = t->theta_urad[k];
    kn->contact = t->contact[k];
    kn->phase = t->phase[k];
    kn->t_us = t_us;
}

static inline void tldr_player_knot_event(const tldr_player_table *t, uint32_t e, uint32_t side,
                                          tldr_player_knot *kn)
{
    const uint32_t rec = e * 2u + side;
    kn->l = t->event_l_um + rec * t->rods;
    kn->v = t->event_v + rec * t->rods;
    kn->f = t->event_f + rec * t->rods;
    kn->theta = t->event_theta_urad[rec];
    kn->contact = t->event_contact[rec];
    kn->phase = t->event_phase[rec];
    kn->t_us = t->event_t_us[e];
}

/* Setpoints at t_us (microseconds since the start of the schedule). Returns TLDR_PLAYER_ERR_ARGUMENT when p was
 * not initialised (out untouched), else TLDR_PLAYER_OK. Cost: a binary search over the events, one division (32-bit
 * for intervals under 65.5 ms, else 64-bit; a second, 64-bit, in an interval shortened by an event or the end), and
 * multiply-shifts per rod. */
static inline tldr_player_status tldr_player_step(const tldr_player *p, uint32_t t_us, tldr_player_output *out)
{
    const tldr_player_table *t;
    tldr_player_knot a, b;
    uint32_t k, last, ta, tb, lo, hi, h, tau, r, hv;
    int64_t S, s2, s3, b01, b10, b11;
    if (!p || !p->table || !out) return TLDR_PLAYER_ERR_ARGUMENT;
    t = p->table;
    last = t->samples - 1u;
    if (t_us >= t->duration_us) { /* hold the last sample */
        tldr_player_knot_tick(t, last, t->duration_us, &a);
        for (r = 0; r < t->rods; r++) {
            out->l_um[r] = a.l[r];
            out->v_umps[r] = (int32_t)tldr_player_shr_round((int64_t)a.v[r] * p->v_umps_q16, 16);
            out->f_mN[r] = (int32_t)tldr_player_shr_round((int64_t)a.f[r] * p->f_mN_q16, 16);
        }
        out->contact = a.contact;
        out->theta_urad = a.theta;
        out->phase = a.phase;
        out->end = 1u;
        return TLDR_PLAYER_OK;
    }
    /* tick interval [ta, tb) holding t; the last one ends at duration_us */
    k = t_us / t->tick_us;
    if (k > last - 1u) k = last - 1u;
    ta = k * t->tick_us;
    tb = (k + 1u == last) ? t->duration_us : ta + t->tick_us;
    tldr_player_knot_tick(t, k, ta, &a);
    tldr_player_knot_tick(t, k + 1u, tb, &b);
    /* events: lo = number of events at or before t; the one before (if inside the interval) replaces the left
     * knot by its "after" side, the one after (if inside) the right knot by its "before" side */
    lo = 0;
    hi = t->events;
    while (lo < hi) {
        const uint32_t mid = lo + (hi - lo) / 2u;
        if (t->event_t_us[mid] <= t_us) lo = mid + 1u;
        else hi = mid;
    }
    if (lo > 0u && t->event_t_us[lo - 1u] >= ta) tldr_player_knot_event(t, lo - 1u, 1u, &a);
    if (lo < t->events && t->event_t_us[lo] <= tb) tldr_player_knot_event(t, lo, 0u, &b);

    h = b.t_us - a.t_us; /* >= 1: a.t_us <= t_us < b.t_us */
    tau = t_us - a.t_us;
    /* s = tau / h in Q16, rounded (values then resolve 1/65536 of their change over the interval); in 32 bits
     * when h < 65536 us, since then (tau << 16) + h / 2 < h << 16 <= 2^32 */
    if (h < 65536u) S = (int64_t)((((uint32_t)tau << 16) + h / 2u) / h);
    else S = (int64_t)((((uint64_t)tau << 16) + h / 2u) / h);
    /* Hermite basis in Q16: h01 = 3s^2 - 2s^3, h10 = s^3 - 2s^2 + s, h11 = s^3 - s^2 */
    s2 = S * S;                                   /* Q32 */
    s3 = tldr_player_shr_round(s2 * S, 16);       /* Q32 */
    b01 = tldr_player_shr_round(3 * s2 - 2 * s3, 16);
    b10 = tldr_player_shr_round(s3 - 2 * s2 + S * 65536, 16);
    b11 = tldr_player_shr_round(s3 - s2, 16);
    /* um moved over h at one velocity count, Q16 */
    hv = (h == t->tick_us) ? p->hv_tick_q16
                           : (uint32_t)(((uint64_t)h * t->v_lsb_nmps * 65536u + 500000000u) / 1000000000u);
    for (r = 0; r < t->rods; r++) {
        const int64_t dl = (int64_t)b.l[r] - a.l[r];
        const int64_t w = b10 * a.v[r] + b11 * b.v[r];                        /* Q16 counts */
        const int64_t vq = (int64_t)a.v[r] * 65536 + ((int64_t)b.v[r] - a.v[r]) * S; /* Q16 counts */
        const int64_t fq = (int64_t)a.f[r] * 65536 + ((int64_t)b.f[r] - a.f[r]) * S;
        /* both Hermite terms in Q16 um, rounded once */
        out->l_um[r] = (int32_t)(a.l[r] + tldr_player_shr_round(dl * b01 + tldr_player_shr_round(w * hv, 16), 16));
        out->v_umps[r] = (int32_t)tldr_player_shr_round(vq * p->v_umps_q16, 32);
        out->f_mN[r] = (int32_t)tldr_player_shr_round(fq * p->f_mN_q16, 32);
    }
    out->theta_urad = (int32_t)(a.theta + tldr_player_shr_round(((int64_t)b.theta - a.theta) * S, 16));
    out->contact = a.contact;
    out->phase = a.phase;
    out->end = 0u;
    return TLDR_PLAYER_OK;
}

#endif
