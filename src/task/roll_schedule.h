/* Contact schedules of rod rolls (contact.sequencing scheduled): the order in which rods push. */
#ifndef TLDR_TASK_ROLL_SCHEDULE_H
#define TLDR_TASK_ROLL_SCHEDULE_H

#include "io/problem.h"
#include "model/consistent.h"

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

/* The same rules for a roll of p's rods over [0, target] [rad] on flat ground, with the brake entry if `brake`
 * (a climb's roll to the edge has none: the edge stops it). */
tldr_status tldr_roll_schedule_derive_to(const tldr_problem *p, double target, int brake, int *entry, int *n,
                                         tldr_error *err);

/* The first roll angle > from at which rod `rod` is straight down (zeta = 0) [rad]. */
double tldr_roll_pass_after(const tldr_consistent_params *cp, int rod, double from);

/* Guess of the phases' roll-angle boundaries b[0..n] (b[0] = 0, b[n] = target) of schedule entry[0..n): a coast
 * before a pusher ends where that pusher's window opens; between two pushers the switch is at the middle of the
 * overlap of their windows; a pusher whose window opens beyond the target (the brake) takes over half-way through
 * the remaining roll. */
void tldr_roll_schedule_boundaries(const tldr_consistent_params *cp, const int *entry, int n, double target, double *b);

#endif
