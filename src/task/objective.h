/* Objectives as data: one row per objective kind (objective.c). A row says how the final time enters (a Mayer
 * weight, or a fixed horizon), which declared role is integrated and how (squared or linear), what unit the value
 * has, and which reference scale makes the smoothing regulariser commensurate with it. tldr_objective_apply turns
 * the row and the builder's roles into the OCP's weights, once, after the builder has run. */
#ifndef TLDR_TASK_OBJECTIVE_H
#define TLDR_TASK_OBJECTIVE_H

#include "task/task.h"

typedef enum tldr_unit_scale {
    TLDR_UNIT_ONE = 0,          /* the objective is a time [s]: regulariser weights are per second */
    TLDR_UNIT_ROLE_SQUARED = 1, /* the integrand's role scale squared (force limit^2 for N^2 s) */
    TLDR_UNIT_ROLE = 2          /* the integrand's role scale (largest power for J) */
} tldr_unit_scale;

typedef struct tldr_objective_row {
    tldr_objective_kind kind;
    const char *name;        /* as in the problem file */
    const char *unit;        /* of the objective's value */
    const char *description;
    double duration_weight;  /* Mayer weight on each phase's duration (the final time); 0 with a fixed horizon */
    int fixed_horizon;       /* 1: the horizon is the fixed final time */
    int integrand;           /* 1: integrate the role below */
    tldr_role role;
    int squared;             /* 1: sum of squares of the role's variables; 0: their sum */
    tldr_unit_scale unit_scale;
} tldr_objective_row;

/* The task's objective name and unit ("s", "N^2 s", "J"), for reports. */
const char *tldr_task_objective_name(const tldr_task *t);
const char *tldr_task_objective_unit(const tldr_task *t);

/* The row of an objective kind (NULL for an unknown kind). */
const tldr_objective_row *tldr_objective_row_of(tldr_objective_kind kind);

/* Weights, duration bounds and the regulariser of every phase of t from t->objective and t->role; after the builder.
 * TLDR_ERR_INPUT when the task cannot carry the objective (no variable has its role; a fixed horizon over several
 * phases without a clock state). */
tldr_status tldr_objective_apply(tldr_task *t, tldr_error *err);

#endif
