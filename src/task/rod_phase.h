/* Shared pieces of the rod tasks (roll, scheduled roll, climb): the model stack of one phase and its rod
 * constraints. Private to src/task. */
#ifndef TLDR_TASK_ROD_PHASE_H
#define TLDR_TASK_ROD_PHASE_H

#include "task/builder.h"

#define TLDR_PUSH_EXTENSION_M 3e-4 /* a rod pushes with at most max_force * l / this extension (push_room_i) */
/* How far inside a limit that is active over an arc the plan keeps at the collocation points (ocp.h c_backoff), so
 * that it holds between them too. Without it the unrefined shipped meshes overshoot the rods' force ceiling by up to
 * 2.1e-3 of the planned ceiling and the edge's friction cones by up to 4.6e-4 M g between the points (docs/ocp.md
 * 5d). The edge's back-off is about twice its overshoot; the force's is larger because 3e-3 and 5e-3 each tipped a
 * solve into a worse local optimum (docs/ocp.md 5d). */
#define TLDR_FORCE_BACKOFF 1e-2     /* of the planned force ceiling */
#define TLDR_EDGE_CONE_BACKOFF 1e-3 /* of M g */

/* Consistent-model parameters from the problem (step geometry included for climbs). */
void tldr_rod_params_of(const tldr_problem *p, tldr_consistent_params *cp);

/* The model stack of a rod phase in `mode`, kept by the task: the implicit physics (its friction cones with the
 * coefficients reduced by limits.friction_margin, so |T| <= (1 - margin) mu N), the product wrapper with
 * lambda_i vt_i ("lam_vt_i") and, for min_work, the smooth positive power pos(F_i ldot_i) ("pos_power_i" [W]); for
 * climbs (`step`) the step-clearance wrapper (src/model/step_clearance.h); and the tip-approach wrapper
 * (src/model/tip_approach.h: vn_i, land_i). *top receives the outermost model. */
tldr_status tldr_rod_model_stack(tldr_task *t, const tldr_problem *p, const tldr_consistent_params *cp,
                                 tldr_support_mode mode, int step, const tldr_model **top, tldr_error *err);

/* Climbs: every step_clear_i >= 0 (no tip inside the step) and step_land_i >= 0 (tips near the step slow down) in
 * the phase. */
void tldr_rod_step_guard_bounds(const tldr_consistent_params *cp, tldr_phase *ph, const tldr_model *m);

/* Rod bounds and contact constraints of phase `phase` (ph uses `m`): stroke, speed, acceleration and force limits,
 * gap >= 0, tip friction, relaxed complementarity (registered for the homotopy), the equation of motion, scales,
 * the roles the objectives weight (forces, positive powers, accelerations) and the free duration's scale.
 * Support-specific constraints (sphere or edge reaction) are the caller's. */
tldr_status tldr_rod_phase_constraints(const tldr_problem *p, const tldr_consistent_params *cp, tldr_support_mode mode,
                                       tldr_task *t, int phase, tldr_phase *ph, const tldr_model *m, tldr_error *err);

/* lambda_i at a point times gap_i at each neighbouring point, bounded like lamgap_i (ocp.h
 * tldr_ocp_add_neighbour_product): with TLDR_NEIGHBOUR_BOTH a rod's force changes only over intervals whose tip is on
 * the ground at both ends, so the interpolated force never rises before a touch-down or after a lift-off (rolls);
 * with TLDR_NEIGHBOUR_BEFORE only the touch-down side (climbs' pivots with limits.pivot_land_first: with both sides
 * the shipped climb's homotopy ends locally infeasible, docs/ocp.md 5e). */
tldr_status tldr_rod_neighbour_contacts(const tldr_consistent_params *cp, tldr_task *t, int phase,
                                        const tldr_phase *ph, const tldr_model *m, tldr_neighbour_sides sides,
                                        tldr_error *err);

/* A phase of a fixed contact order (scheduled roll or climb) with `pusher` (a rod, or TLDR_SCHEDULE_NONE for a coast):
 * its tip stays on the ground (gap = 0) and pushes, lambda >= 0 with T = mu_t lambda, and with `slide_back` its tip
 * slides backward or sticks (vt <= 0, where that friction law holds); every other rod carries no ground force
 * (lambda = T = 0, its tip-cone row dropped). The relaxed complementarity outputs are left unbounded: a fixed order
 * needs none. Also a light push as the pusher's force guess. */
void tldr_rod_schedule_bounds(const tldr_consistent_params *cp, tldr_phase *ph, const tldr_model *m, int pusher,
                              int slide_back);

/* The sphere on flat ground: it carries at least limits.min_shell_force of the weight (no lift-off, with a
 * margin) and stays inside its friction cone (with limits.friction_margin). */
void tldr_rod_sphere_support(const tldr_problem *p, const tldr_consistent_params *cp, tldr_phase *ph,
                             const tldr_model *m);

/* A roll's end at rest, held: at the final point a rod tip in front of the contact point and one behind it press
 * on the ground, each side with at least limits.rest_preload M g (the sum of lambda_i over the rods that can reach
 * the ground there at the target angle, outputs "stance_front" and "stance_back"), so the robot is wedged and stays
 * where it stopped; the side whose tips have the longer lever about the contact point (the larger tan|zeta_i|) with
 * at most limits.rest_preload_max M g. The other side presses what the moment balance then needs, more.
 * Why a cap: the plan's wedge holds with its tip friction at mu_t lambda_i (the law of a pushing tip), a robot at
 * rest has no friction to rely on, and with the same actuator forces its tips then leave a moment
 * mu_t r sum lambda_i tan^2 zeta_i that rolls it on until the position loops take it up: the rest the plant finds
 * moves away from the planned one in proportion to the press (docs/ocp.md 5f). The balance makes the long-lever side
 * the lighter one; capping it caps the moment.
 * Wraps *top (kept by the task) with those outputs; call before the phase is added, then tldr_rod_rest_stance_bounds
 * on it. *sides: bit 0 front, bit 1 back, set where a rod reaches (a side without one is left free); bit 2 set when
 * the front has the longer lever. */
tldr_status tldr_rod_rest_stance(tldr_task *t, const tldr_consistent_params *cp, double theta, const tldr_model **top,
                                 int *sides, tldr_error *err);
void tldr_rod_rest_stance_bounds(const tldr_problem *p, const tldr_consistent_params *cp, tldr_phase *ph,
                                 const tldr_model *m, int sides);
enum { TLDR_STANCE_FRONT_LONGER = 4 }; /* the bit of *sides */

/* A roll's end at rest is a static equilibrium of the rods held where they stopped: at the final point the roll
 * acceleration and every rod's acceleration are zero (outputs "rest_theta_ddot" [rad/s^2] and "rest_ldd_i"
 * [m/s^2], bounded to 0 by tldr_rod_rest_equilibrium_bounds). Zero velocities alone leave the robot free to start
 * rolling again the moment the plan ends, e.g. with its centre of mass behind the contact point. Wraps *top (kept
 * by the task); call before the phase is added. */
tldr_status tldr_rod_rest_equilibrium(tldr_task *t, const tldr_consistent_params *cp, const tldr_model **top,
                                      tldr_error *err);
void tldr_rod_rest_equilibrium_bounds(const tldr_consistent_params *cp, tldr_phase *ph, const tldr_model *m);

/* A climb's quasi-static starting point (climb_guess.c): the task's initial_guess hook. */
tldr_status tldr_climb_guess(const tldr_task *t, tldr_solution *out, tldr_error *err);

/* Post-solve hook of rod tasks: the energy balance of the schedule, sampled through the interpolant at 20 points per
 * interval (findings group "energy", all in J): delta_E (kinetic + potential, end minus start), actuator_work
 * (integral of sum F_i ldot_i), tip_friction_work (sum T_i vt_i), tip_normal_work (sum lambda_i vn_i: 0 for a tip that
 * only pushes where it touches), impact (the jumps of E between phases), residual (delta_E minus all of these:
 * what the dynamics miss between the collocation points), and residual_fraction (residual over the integral of
 * |sum F_i ldot_i|). */
/* Post-solve hook of rod tasks (idle_tip_report.c): the idle-tip integral and its term in the objective, as
 * findings "idle_tips": "hover_integral_s" [s] and "objective_term" [the objective's unit]. */
tldr_status tldr_rod_idle_tip_report(const tldr_task *t, const tldr_ocp *ocp, const tldr_solution *sol,
                                     tldr_findings *f, tldr_error *err);
tldr_status tldr_rod_energy_report(const tldr_task *t, const tldr_ocp *ocp, const tldr_solution *sol,
                                   tldr_findings *f, tldr_error *err);

#endif
