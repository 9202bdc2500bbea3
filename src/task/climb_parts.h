/* Pieces shared by the two climb builders (build_climb.c: contact-implicit; build_climb_scheduled.c: a fixed order
 * of pushes). Private to src/task. */
#ifndef TLDR_TASK_CLIMB_PARTS_H
#define TLDR_TASK_CLIMB_PARTS_H

#include "task/builder.h"

/* The climb's pre-solve physics checks (stroke > step height; from rest at the edge, the static force at pivot
 * onset within the plan's force): TLDR_ERR_INFEASIBLE with the number that makes it impossible. */
tldr_status tldr_climb_presolve_checks(const tldr_problem *p, const tldr_consistent_params *cp, tldr_error *err);

/* What every climb task carries: rods, step, margin, failure hint, post-solve checks (tips against the step,
 * energy, idle tips). TLDR_ERR_INPUT for objectives a rolling climb cannot have. */
tldr_status tldr_climb_task_setup(tldr_task *t, const tldr_problem *p, const tldr_consistent_params *cp,
                                  tldr_error *err);

/* Phase R's start: at theta = 0 at rest, every rod retracted and at rest. */
void tldr_climb_start_retracted_at_rest(tldr_phase *ph, int K);

/* A pivot phase start from rest at the edge: the sphere at rest at theta_e, every rod at rest (wherever the plan
 * sets it: the robot sets its rods on the lower ground before the plan's t = 0). */
void tldr_climb_start_at_edge_at_rest(const tldr_consistent_params *cp, tldr_phase *ph);

/* The edge's support in a pivot phase (ph uses m, mode E): phi in [0, phi0], R_n >= limits.min_edge_force M g
 * within the edge's friction cone, the sphere clear of the lower ground, no tip inside the step. With `last`, the
 * end of the climb: phi = 0 (on the top), still moving forward, the centre of mass task.margin beyond the edge. */
tldr_status tldr_climb_edge_support(const tldr_problem *p, const tldr_consistent_params *cp, tldr_phase *ph,
                                    const tldr_model *m, int last, tldr_error *err);

/* A climb ends on the top still rolling, and the firmware then holds the last extensions: a rod extended ahead of
 * the contact point would strike the top as the sphere rolls on (problems/climb-scheduled.yaml with speed_margin 0.32
 * ended with rod 7 41.6 mm out, 0.64 rad ahead, and its tip met the top 0.2 rad later, in the replay's settling).
 * So every rod whose angle from the downward vertical at the end (theta_end_rad + phase + 2 pi i / K, known: a
 * climb ends at phi = 0) lies in [-pi/2, 0], ahead and below the centre, ends at most TLDR_CLIMB_END_FLUSH_M out,
 * flush with the shell as the plant counts a foot (verify.flush_m). Sets ph's final bounds on those l_i. The
 * scheduled climb sets them; the contact-implicit climb does not (with them, obstacle.yaml's homotopy ended in
 * another basin, 4.61266 s, whose plan fails its replay), and every climb's solve warns when its end has such a rod
 * out. */
#define TLDR_CLIMB_END_FLUSH_M 1e-3
void tldr_climb_end_front_rods_flush(const tldr_consistent_params *cp, double theta_end_rad, tldr_phase *ph);

/* A scheduled pivot phase whose pusher (a rod, or TLDR_SCHEDULE_NONE: nothing to do) takes over from the phase
 * before starts with lambda <= limits.pivot_push_start M g at the phase's first point, so its force rises over the
 * first interval instead of stepping from 0 (or from the previous pusher's) at the switch. The step is a step of the
 * edge's load: on problems/climb-scheduled.yaml, uncapped, rod 9 took over at 1.976 s with 32.7 N at once, the edge
 * force fell from 36.7 to 7.6 N in the plan and to 3.5 N in the replay, and robots 4-5 % light left the edge for
 * 21-34 ms. A pusher's tip is on the ground throughout its phase, so the force cannot start at 0: the gravity-only
 * pivot then needs more rod acceleration than max_accel gives (0.1 M g: locally infeasible). */
void tldr_climb_pivot_push_start(const tldr_problem *p, const tldr_consistent_params *cp, tldr_phase *ph, int pusher);

/* Links pivot phase `phase` to the roll phase before it: continuity with task.arrive_at_rest, else the edge impact
 * (angular momentum about the edge conserved, model/consistent_impact.h). */
tldr_status tldr_climb_link_edge(tldr_task *t, const tldr_problem *p, const tldr_consistent_params *cp, int phase,
                                 tldr_error *err);

#endif
