/* One row of sweep.csv per point, as collect gathers it and the plots draw it. Private to src/sweep. */
#ifndef TLDR_SWEEP_COLLECT_H
#define TLDR_SWEEP_COLLECT_H

#include "sweep/plan.h"
#include "sweep/point_state.h"

typedef struct sweep_row {
    pt_status status;
    char status_text[32]; /* the summary's status for a solved point ("solved", "acceptable"), else pt_status_name */
    pt_summary sum;       /* solved points only; NANs and "" otherwise */
    double cpu_s;         /* NAN when not recorded */
} sweep_row;

/* 1 when a solved row's replay through the plant failed. */
int sweep_row_verification_failed(const sweep_row *r);

/* The plots of collect into DIR: map.svg for two axes, axis.svg for one; names[k] gets each file's name ("" for
 * none: more than two axes, or values that are not numbers where the plot needs numbers). */
tldr_status sweep_plots_write(const sweep_plan *plan, const sweep_row *rows, const char *dir, char names[2][32],
                              tldr_error *err);

#endif
