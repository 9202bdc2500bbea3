/* The schedule: a solution as the user sees it.
 *
 * Per phase, its time grid (the collocation points) and named, unit-carrying columns: states, controls and path
 * outputs of that phase's model. The columns are the union over the phases (states first, then controls, then
 * outputs, each in order of first appearance), and a column a phase does not have is explicitly absent there (NAN
 * from the accessors; an empty CSV cell, a JSON null). Between the points, tldr_schedule_eval goes through the
 * transcription's interpolant for states and controls and evaluates the phase's model for the outputs.
 *
 * Every writer reads this: schedule.csv, summary.json, the plots, the firmware export and the verification. A
 * schedule borrows the solution and the models of the ocp it came from; both must outlive it. */
#ifndef TLDR_SCHEDULE_SCHEDULE_H
#define TLDR_SCHEDULE_SCHEDULE_H

#include "ocp/ocp.h"

typedef struct tldr_schedule tldr_schedule;

typedef struct tldr_schedule_column {
    char name[48];
    char unit[24];
    tldr_var_kind kind;
} tldr_schedule_column;

/* sol must be a solution of ocp (same phases). */
tldr_status tldr_schedule_create(tldr_schedule **s, const tldr_ocp *ocp, const tldr_solution *sol, tldr_error *err);
void tldr_schedule_free(tldr_schedule *s);

const tldr_solution *tldr_schedule_solution(const tldr_schedule *s);
int tldr_schedule_ncolumns(const tldr_schedule *s);
const tldr_schedule_column *tldr_schedule_column_info(const tldr_schedule *s, int col);
/* Column index of a name, or -1. */
int tldr_schedule_find(const tldr_schedule *s, const char *name);
/* The same with a printf-style name of one int ("l_%d", i). */
int tldr_schedule_findf(const tldr_schedule *s, const char *fmt, int i);

int tldr_schedule_nphases(const tldr_schedule *s);
int tldr_schedule_npoints(const tldr_schedule *s, int phase);
double tldr_schedule_time(const tldr_schedule *s, int phase, int point);
/* 1 if phase has the column. */
int tldr_schedule_has(const tldr_schedule *s, int phase, int col);
/* The value at a collocation point; NAN where the phase lacks the column. */
double tldr_schedule_value(const tldr_schedule *s, int phase, int point, int col);
/* The model of a phase (for its own indices). */
const tldr_model *tldr_schedule_model(const tldr_schedule *s, int phase);

/* Every column at absolute time t_s (clamped into the solution), through the interpolant and the phase's model;
 * values has ncolumns entries, NAN where absent. *phase (may be NULL): the phase containing t (the later one at a
 * boundary). Not thread-safe: uses the schedule's buffers. */
tldr_status tldr_schedule_eval(tldr_schedule *s, double t_s, double *values, int *phase, tldr_error *err);
/* The same within phase p (t clamped into it). */
tldr_status tldr_schedule_eval_phase(tldr_schedule *s, int p, double t_s, double *values, tldr_error *err);

#endif
