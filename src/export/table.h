/* The export table's layout, shared by the builder, the budget and the writers (not part of the public API). */
#ifndef TLDR_EXPORT_TABLE_H
#define TLDR_EXPORT_TABLE_H

#include "export/export.h"

#define TLDR_EXPORT_NAME_LEN 128
#define TLDR_EXPORT_WHAT_LEN 96

/* 1.25 x the limit is full scale of an int16: the plan meets its limits only within the solver's tolerance. */
#define TLDR_EXPORT_HEADROOM 1.25

#define TLDR_EXPORT_KNOT_WHAT "plan knot" /* the description of an added plan knot */
#define TLDR_EXPORT_KNOT_PASSES 4          /* rounds of knot insertion before the budget is judged */

struct tldr_export_table {
    char name[TLDR_EXPORT_NAME_LEN];  /* as given */
    char ident[TLDR_EXPORT_NAME_LEN]; /* C identifier, lower case */
    double t0_s, tf_s;
    double l_max_m, v_max_mps, f_max_N;
    tldr_export_settings settings;

    /* arrays the player table points into (sizes in tldr_player_table) */
    int32_t *l_um;
    int16_t *v, *f;
    int32_t *theta_urad;
    uint32_t *contact;
    uint8_t *phase;
    uint32_t *event_t_us, *event_tick;
    uint8_t *event_phase;
    uint32_t *event_contact;
    int32_t *event_theta_urad, *event_l_um;
    int16_t *event_v, *event_f;
    double *event_t_s;                        /* exact plan times, sorted */
    char (*event_what)[TLDR_EXPORT_WHAT_LEN]; /* descriptions ("" when none given) */
    const char **event_what_ptr;              /* the player table's view of event_what */

    int knots;     /* plan knots among the events */
    uint8_t *fail; /* [samples - 1]: 1 where a tick interval broke a bound when measured */

    tldr_player_table player;
    tldr_export_budget budget;
};

/* Plays t with the player against src (settings->check_points per knot interval) into t->budget and t->fail. */
tldr_status tldr_export_measure(tldr_export_table *t, const tldr_export_source *src, tldr_error *err);

/* Builds with the source's events and these extra plan knots, and measures; does not judge. */
tldr_status tldr_export_build_with(tldr_export_table **table, const tldr_export_source *src,
                                   const tldr_export_settings *settings, const double *knot_t_s, int nknots,
                                   tldr_error *err);

/* Builds, then adds the source's candidate knots inside the tick intervals that break a bound, up to
 * TLDR_EXPORT_KNOT_PASSES times; measures; does not judge. */
tldr_status tldr_export_build_adaptive(tldr_export_table **table, const tldr_export_source *src,
                                       const tldr_export_settings *settings, tldr_error *err);

/* 1 when every deviation of b is within its bound. */
int tldr_export_budget_met(const tldr_export_budget *b);

/* TLDR_ERR_INFEASIBLE with the numbers when t's budget exceeds a bound (after searching the lowest rate that
 * meets every bound, for the message, and into *lowest_hz when not NULL: 0 when none does); TLDR_OK otherwise. */
tldr_status tldr_export_judge(const tldr_export_table *t, const tldr_export_source *src, double *lowest_hz,
                              tldr_error *err);

/* The first bound b misses, e.g. "rod 3 extension 0.0507 mm against 0.05 mm", into buf ("" when none). */
void tldr_export_budget_excess(const tldr_export_budget *b, char *buf, size_t n);

/* Bytes of the payload arrays. */
size_t tldr_export_payload_bytes(const tldr_player_table *p);

#endif
