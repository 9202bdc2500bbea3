/* Contact schedules of rod rolls (contact.sequencing scheduled): the order in which rods push. */
#ifndef TLDR_TASK_ROLL_SCHEDULE_H
#define TLDR_TASK_ROLL_SCHEDULE_H

#include "io/problem.h"

/* Shortest duration of a scheduled phase [s]: keeps every phase's mesh from collapsing. A phase that ends at this
 * bound was not worth having in the schedule. */
#define TLDR_SCHED_MIN_PHASE_S 0.01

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
tldr_status tldr_roll_schedule_derive(const tldr_problem *p, int *entry, int *n, tldr_error *err);

#endif
