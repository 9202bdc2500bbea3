/* What builders use to fill a task (private to src/task). A builder reads the problem and calls these; the
 * objective is applied after it returns (objective.c), so builders declare roles and never weight anything. */
#ifndef TLDR_TASK_BUILDER_H
#define TLDR_TASK_BUILDER_H

#include "task/task.h"

/* A builder: fills t (created with its info, solve settings, objective row and OCP description) from p. */
typedef tldr_status (*tldr_task_builder)(tldr_task *t, const tldr_problem *p, tldr_error *err);

/* Moves *m into the task (zeroing *m) and returns its lasting address; on a full table frees *m and returns NULL
 * with err set. Keep a model before anything points at it. */
const tldr_model *tldr_task_keep(tldr_task *t, tldr_model *m, tldr_error *err);

/* Appends a phase using `model` (kept by the task) to the OCP description; *ph points into the description. */
tldr_status tldr_task_add_phase(tldr_task *t, const tldr_model *model, const char *label, int support,
                                int intervals, tldr_phase **ph, tldr_error *err);

/* Registers output `out` of phase `phase` as relaxed: its upper bound is eps * scale at each homotopy step. */
tldr_status tldr_task_add_relaxed(tldr_task *t, int phase, int out, double scale, tldr_error *err);

/* Declares what a variable is to the objectives. */
tldr_status tldr_task_add_role(tldr_task *t, int phase, tldr_role role, tldr_var_kind kind, int index, double scale,
                               tldr_error *err);

/* The homotopy ladder: decades from eps_start down to eps_final (when any output is relaxed). */
void tldr_task_set_ladder(tldr_task *t, double eps_start, double eps_final);

/* The duration to base a phase's initial guess on: `typical_s` when the objective leaves the time free, the horizon
 * when it fixes it. */
double tldr_task_expected_duration(const tldr_task *t, double typical_s);

/* Appends a pre-solve warning to t->warnings. */
void tldr_task_warn(tldr_task *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Output index by printf-style name with one int (e.g. "gap_%d", i), or -1. */
int tldr_task_out(const tldr_model *m, const char *fmt, int i);

/* The builders (one file each). */
tldr_status tldr_build_roll_ideal_push(tldr_task *t, const tldr_problem *p, tldr_error *err);
tldr_status tldr_build_roll_paper(tldr_task *t, const tldr_problem *p, tldr_error *err);
tldr_status tldr_build_roll_rods(tldr_task *t, const tldr_problem *p, tldr_error *err);
tldr_status tldr_build_roll_scheduled(tldr_task *t, const tldr_problem *p, tldr_error *err);
tldr_status tldr_build_climb(tldr_task *t, const tldr_problem *p, tldr_error *err);
tldr_status tldr_build_climb_scheduled(tldr_task *t, const tldr_problem *p, tldr_error *err);

#endif
