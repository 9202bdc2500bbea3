/* DIR/points/plan.json: the points of a sweep and their values, written by every run (and by `sweep slurm`) and
 * read by collect, which needs nothing else. Private to src/sweep. */
#ifndef TLDR_SWEEP_PLAN_H
#define TLDR_SWEEP_PLAN_H

#include "sweep/sweep.h"

typedef struct sweep_plan_axis {
    char key[160];
    char unit[24];
    int nvalues;       /* grid and zip: the axis' values in order; sample: those of a list axis, 0 for a range */
    char **values;
} sweep_plan_axis;

typedef struct sweep_plan {
    char name[128];
    tldr_sweep_combine combine;
    int naxes;
    sweep_plan_axis axis[TLDR_SWEEP_MAX_AXES];
    int npoints;
    char **ids;
    char **values;     /* npoints x naxes texts */
} sweep_plan;

/* The plan's text for sw (the same text for the same sweep, wherever it is run from). */
tldr_status sweep_plan_text(const tldr_sweep *sw, char **text, size_t *len, tldr_error *err);

/* Reads DIR/points/plan.json. TLDR_ERR_INPUT "DIR is not a sweep's folder" when it is missing. */
tldr_status sweep_plan_read(const char *dir, sweep_plan *plan, tldr_error *err);
void sweep_plan_free(sweep_plan *plan);

#endif
