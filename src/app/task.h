/* Task builders: turn a problem into models and an OCP (private to src/app). */
#ifndef TLDR_APP_TASK_H
#define TLDR_APP_TASK_H

#include "app/solve.h"

/* roll with the ideal pusher (task_roll_ideal.c) */
tldr_status tldr_task_roll_ideal_push(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err);
/* roll with the consistent rod model, contact-implicit (task_roll_rods.c) */
tldr_status tldr_task_roll_rods(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err);

/* climb a step with the consistent rod model: roll to the edge (if not touching it), pivot (task_climb.c) */
tldr_status tldr_task_climb(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err);

/* Prefixes err (a failed climb solve) with the static pivot-onset numbers, which usually explain it. */
tldr_status tldr_task_climb_hint(const tldr_problem *p, tldr_error *err);

/* roll with the paper-faithful model, printed or corrected (task_roll_paper.c) */
tldr_status tldr_task_roll_paper(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err);

/* Registers output `out` of phase `phase` as relaxed: its upper bound is eps * scale at each homotopy step. */
tldr_status tldr_task_add_relaxed(tldr_solve_report *rep, int phase, int out, double scale, tldr_error *err);

#endif
