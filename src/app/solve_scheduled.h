/* Scheduled (fixed-order) contact mode for rod rolls (model consistent), and its use as a warm start for the
 * contact-implicit solve (docs/model-consistent.md "Scheduled contact mode", docs/problem-format.md).
 *
 * Scheduled: one OCP phase per schedule entry; in phase j rod s_j pushes with its tip on the ground (gap = 0,
 * lambda >= 0, T = mu_t lambda, vt <= 0), every other rod has lambda = T = 0 and gap >= 0; an entry "none" is a coast
 * phase. No complementarity, so a single Ipopt solve and no homotopy. The durations are free; their sum is at most
 * the horizon (min_time) or equal to it (min_effort, min_work), through a clock state appended after the physics
 * states (the OCP engine bounds each duration only): the scheduled report's model has nx + 1 states, the last one
 * "clock" [s]; state, control and output indices of the physics are unchanged. */
#ifndef TLDR_APP_SOLVE_SCHEDULED_H
#define TLDR_APP_SOLVE_SCHEDULED_H

#include "app/solve.h"

/* Shortest duration of a scheduled phase [s]: keeps every phase's mesh from collapsing. A phase that ends at this
 * bound was not worth having in the schedule. */
#define TLDR_SCHED_MIN_PHASE_S 0.01

/* tldr_scheduled_report (what a scheduled solve did) is in app/solve.h: the solve report carries one. */

/* The derived schedule of a roll (contact.schedule auto), from the geometry: rod i's push window is
 * zeta_i in (0, zeta_max), zeta_max = acos(r / (r + stroke)), zeta_i = theta + phase + 2 pi i / K. Entries, in order:
 *   - every rod whose window overlaps the roll, theta in [0, target), in the order they pass under the centre
 *     (decreasing i mod K as theta grows); this includes a rod already in its window at the start (zeta_i(0) in
 *     (0, zeta_max)): it is within reach of the stroke and has the longest lever arm, r tan zeta_i;
 *   - "none" before them unless the first is straight down at theta = 0: only a retracted tip there touches the
 *     ground, any other first pusher extends during a coast first;
 *   - with end_at_rest, the brake: the next rod to pass under the centre, if it can reach the ground in front of the
 *     centre at the target (zeta_i(target) > -zeta_max).
 * Fills entry[0..*n); TLDR_ERR_INPUT if the problem is no rod roll. */
tldr_status tldr_schedule_derive(const tldr_problem *p, int *entry, int *n, tldr_error *err);

/* Builds the scheduled OCP of a roll with the given schedule into rep (models, ocp; rep->nrelaxed = 0, so no
 * homotopy). rep must be zeroed with rep->ocp created; the caller builds the ocp (task_roll_scheduled.c). */
tldr_status tldr_task_roll_scheduled(const tldr_problem *p, const int *entry, int n, tldr_solve_report *rep,
                                     tldr_error *err);

/* (a) contact.sequencing scheduled: builds and solves the scheduled OCP into rep (rep owns everything; free with
 *     tldr_solve_report_free).
 * (b) contact.sequencing implicit with contact.warm_start scheduled: solves (a) into a temporary report, then the
 *     contact-implicit problem from its solution (tldr_app_solve with opt->initial_guess) into rep, in one solve at
 *     contact.eps_final (no homotopy: the scheduled solution is already complementary). If either fails, the
 *     implicit problem is solved cold with its full homotopy instead and sr->note says why.
 * sr (may be NULL) receives what the scheduled solve did. Errors as tldr_app_solve. */
tldr_status tldr_app_solve_scheduled_report(const tldr_problem *p, const tldr_solve_options *opt,
                                            tldr_solve_report *rep, tldr_scheduled_report *sr, tldr_error *err);

/* The same without the report. */
tldr_status tldr_app_solve_scheduled(const tldr_problem *p, const tldr_solve_options *opt, tldr_solve_report *rep,
                                     tldr_error *err);

#endif
