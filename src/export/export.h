/* Firmware export: samples a rod schedule at a fixed rate into the integer setpoint table that the header-only
 * player plays (tldr_player_table, firmware/tldr_player.h), measures what the player makes of it against the plan,
 * refuses a table that strays beyond the quantisation bounds, and writes it as a C header, CSV or JSON.
 * Formats, units, CRC and defaults: docs/export-format.md.
 *
 * The optimiser is not visible here: the caller adapts its solution to tldr_export_source (an eval callback). */
#ifndef TLDR_EXPORT_EXPORT_H
#define TLDR_EXPORT_EXPORT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "core/status.h"
#include "firmware/tldr_player.h"

#define TLDR_EXPORT_MAX_RODS 32   /* = TLDR_PLAYER_MAX_RODS: the contact flags are one uint32 bit mask */
#define TLDR_EXPORT_MAX_EVENTS 64
#define TLDR_EXPORT_MAX_KNOTS 960 /* added plan knots; with the events at most TLDR_PLAYER_MAX_EVENTS */
#define TLDR_EXPORT_MAX_CANDIDATE_KNOTS 1000000
#define TLDR_EXPORT_MAX_SAMPLES 2000000 /* ticks per table; more is refused as a bad rate */

/* ---- what is exported: the plan, through a callback ---- */

typedef struct tldr_export_sample {
    int phase;                                   /* phase index at t, 0 .. 255 */
    double theta_rad;                            /* roll angle, for monitoring */
    double l_m[TLDR_EXPORT_MAX_RODS];            /* extension setpoint */
    double ldot_mps[TLDR_EXPORT_MAX_RODS];       /* velocity feed-forward */
    double force_N[TLDR_EXPORT_MAX_RODS];        /* force feed-forward */
    unsigned char contact[TLDR_EXPORT_MAX_RODS]; /* 1: tip expected on the ground */
} tldr_export_sample;

typedef struct tldr_export_source {
    const char *name;       /* schedule name: prefixes every C identifier (sanitised), e.g. "obstacle" */
    int rods;               /* 1 .. TLDR_EXPORT_MAX_RODS */
    double t0_s, tf_s;      /* the plan's start and end, tf - t0 in (0, 3600] s */
    int nevents;            /* 0 .. TLDR_EXPORT_MAX_EVENTS: phase boundaries, impacts */
    const double *event_t_s;        /* [nevents] in [t0, tf], any order */
    const char *const *event_what;  /* [nevents] short descriptions ("phase boundary", "edge impact"), or NULL */
    /* Candidate knots: times where the plan's interpolant is not smooth (its collocation points). Where a tick
     * interval breaks a bound, the candidates inside it become knots of the table (events described "plan knot",
     * at most TLDR_EXPORT_MAX_KNOTS), so a fast change between ticks is played as planned. May be 0 / NULL. */
    int nknots;
    const double *knot_t_s;
    double l_max_m, v_max_mps, f_max_N; /* the robot's limits: they fix the integer scales (1.25 x headroom) */
    /* The plan at t_s. side -1: the limit from the left (at an event, the phase that ends there), +1: from the
     * right; between events both give the same. Called only with t0 <= t_s <= tf. */
    tldr_status (*eval)(void *ctx, double t_s, int side, tldr_export_sample *out, tldr_error *err);
    void *ctx;
} tldr_export_source;

/* ---- settings (one field per key of the problem file's export: block) ---- */

enum {
    TLDR_EXPORT_FORMAT_HEADER = 1u, /* schedule_<name>.h */
    TLDR_EXPORT_FORMAT_CSV = 2u,    /* setpoints.csv */
    TLDR_EXPORT_FORMAT_JSON = 4u,   /* setpoints.json */
    TLDR_EXPORT_FORMAT_ALL = 7u
};

#define TLDR_EXPORT_DEFAULT_RATE_HZ 200.0
#define TLDR_EXPORT_DEFAULT_EXTENSION_BOUND_M 50e-6
#define TLDR_EXPORT_DEFAULT_VELOCITY_BOUND_MPS 1e-3
#define TLDR_EXPORT_DEFAULT_FORCE_BOUND_N 0.5
#define TLDR_EXPORT_DEFAULT_CHECK_POINTS 20
#define TLDR_EXPORT_MIN_RATE_HZ 1.0
#define TLDR_EXPORT_MAX_RATE_HZ 100000.0

typedef struct tldr_export_settings {
    double rate_hz;            /* rate: table rate, 1 .. 100000 Hz; tick = round(1e6 / rate) us */
    unsigned formats;          /* formats: TLDR_EXPORT_FORMAT_* bits, at least one */
    double extension_bound_m;  /* extension_bound: max |player - plan| of any rod's extension, > 0 */
    double velocity_bound_mps; /* velocity_bound: the same for the velocity feed-forward, > 0 */
    double force_bound_N;      /* force_bound: the same for the force feed-forward, > 0 */
    int check_points;          /* check_points: comparison times per knot interval, 1 .. 1000 */
    int raise_rate;            /* 1: a table at rate_hz that misses a bound is built instead at the lowest candidate
                                * rate above it that meets every bound (a rate the user did not choose: the problem
                                * file's default); 0 (default): refused */
} tldr_export_settings;

void tldr_export_settings_default(tldr_export_settings *s);

/* TLDR_ERR_INPUT naming the setting (its problem-file key) when a value is out of range. */
tldr_status tldr_export_settings_check(const tldr_export_settings *s, tldr_error *err);

/* "header,csv,json" (any order, comma-separated, no blanks) -> format bits. TLDR_ERR_INPUT on an unknown or empty
 * name. */
tldr_status tldr_export_formats_parse(const char *list, unsigned *formats, tldr_error *err);

/* "header", "csv" or "json" for one format bit; NULL for anything else. */
const char *tldr_export_format_name(unsigned format);

/* ---- the quantisation budget: what the player plays against the plan ---- */

typedef struct tldr_export_budget {
    /* the table */
    int rods, samples, events; /* events: the source's and the added plan knots */
    int knots;                 /* plan knots among the events */
    uint32_t tick_us, duration_us, crc32;
    double rate_hz;            /* 1e6 / tick_us: the rate the table really has */
    double requested_rate_hz;  /* the settings' rate; below rate_hz when raise_rate raised it */
    char raised_because[160];  /* why it was raised: the first bound the requested rate missed ("" when not) */
    size_t payload_bytes;      /* bytes of the arrays (what the table costs in flash, names excluded) */
    /* the comparison: player output at `points` microsecond times against the plan there */
    int points;
    double extension_um[TLDR_EXPORT_MAX_RODS]; /* per rod: max |player - plan| */
    double velocity_mmps[TLDR_EXPORT_MAX_RODS];
    double force_N[TLDR_EXPORT_MAX_RODS];
    double extension_max_um, velocity_max_mmps, force_max_N; /* over the rods */
    int extension_rod, velocity_rod, force_rod;              /* where the maxima are */
    double extension_t_s, velocity_t_s, force_t_s;           /* plan time of the maxima */
    double extension_bound_um, velocity_bound_mmps, force_bound_N; /* the settings' bounds */
    int contact_mismatches, phase_mismatches; /* points where the held flags differ from the plan (not bounded) */
} tldr_export_budget;

/* Human-readable summary, a few lines, each starting with `prefix`. */
void tldr_export_budget_print(const tldr_export_budget *b, FILE *f, const char *prefix);

/* One JSON object (fixed key order, no trailing newline), for summary.json and setpoints.json. */
void tldr_export_budget_write_json(const tldr_export_budget *b, FILE *f, int indent);

/* ---- the table ---- */

typedef struct tldr_export_table tldr_export_table; /* opaque; owns its arrays */

/* Samples src at the settings' rate from t0 to tf (the last sample exactly at tf), puts every event in as a knot
 * with its values on both sides, quantises, computes the CRC, and plays the table with the player against src
 * (check_points times per knot interval); where a tick interval breaks a bound, adds the source's candidate knots
 * inside it and measures again. On success *table is a new table (free with tldr_export_table_free).
 * Errors (*table = NULL): TLDR_ERR_INPUT bad settings or source description (naming the setting or field);
 * TLDR_ERR_INFEASIBLE a deviation beyond its bound (message with rod, quantity, deviation, bound, time and the
 * lowest rate that meets every bound, measured) or a plan value outside the table's range; errors of src->eval
 * are passed on with the time prefixed. With settings->raise_rate a deviation beyond its bound builds the table at
 * that lowest rate instead (budget: requested_rate_hz, raised_because), and is refused only when no rate helps. */
tldr_status tldr_export_build(tldr_export_table **table, const tldr_export_source *src,
                              const tldr_export_settings *settings, tldr_error *err);

void tldr_export_table_free(tldr_export_table *t);

/* The player's view: tldr_player_init(&p, tldr_export_table_player(t)) plays what the files hold. Valid while t
 * lives. */
const tldr_player_table *tldr_export_table_player(const tldr_export_table *t);

const tldr_export_budget *tldr_export_table_budget(const tldr_export_table *t);

/* The sanitised C identifier of the schedule name (lower case; the macros use its upper case). */
const char *tldr_export_table_identifier(const tldr_export_table *t);

/* The plan time and side that the player's output at t_us stands for: the event's exact time where t_us is an
 * event's microsecond (side +1, the player plays the "after" knot there), tf (side -1) from the end on,
 * t0 + t_us * 1e-6 (side +1) elsewhere. Use it to compare player and plan. */
void tldr_export_table_plan_time(const tldr_export_table *t, uint32_t t_us, double *t_s, int *side);

/* A player output in SI units, as a plan sample (for tools that compare what is played with the plan, such as the
 * verification): extension, velocity, force, contact, roll angle and phase of rods 0 .. rods - 1. */
void tldr_export_output_to_sample(const tldr_player_output *out, int rods, tldr_export_sample *s);

/* ---- writers: a table into an open stream (TLDR_ERR_IO when the stream fails) ---- */

tldr_status tldr_export_write_header(const tldr_export_table *t, FILE *f, tldr_error *err);
tldr_status tldr_export_write_csv(const tldr_export_table *t, FILE *f, tldr_error *err);
tldr_status tldr_export_write_json(const tldr_export_table *t, FILE *f, tldr_error *err);

/* The file name of one format: "schedule_<identifier>.h", "setpoints.csv", "setpoints.json". Returns buf. */
char *tldr_export_file_name(const tldr_export_table *t, unsigned format, char *buf, size_t n);

/* Writes every format in `formats` into dir (created if needed), each file atomically. */
tldr_status tldr_export_write_files(const tldr_export_table *t, unsigned formats, const char *dir,
                                    tldr_error *err);

#endif
