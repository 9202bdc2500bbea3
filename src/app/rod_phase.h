/* Shared pieces of the rod tasks (roll, climb): the physics + wrapper models of one phase and its rod constraints.
 * Private to src/app. */
#ifndef TLDR_APP_ROD_PHASE_H
#define TLDR_APP_ROD_PHASE_H

#include "app/task.h"

/* Consistent-model parameters from the problem (step geometry included for climbs). */
void tldr_rod_params_of(const tldr_problem *p, tldr_consistent_params *cp);

/* Creates the implicit physics model of `mode` into *physics and the product wrapper into *model: lambda_i vt_i
 * ("lam_vt_i"), and with `work` also the smooth positive power pos(F_i ldot_i) ("pos_power_i" [W], for min_work). */
tldr_status tldr_rod_models_create(const tldr_consistent_params *cp, tldr_support_mode mode, int work,
                                   tldr_model *physics, tldr_model *model, tldr_error *err);

/* Climbs: moves *model into *storage and makes *model the step-clearance wrapper of it (src/model/step_clearance.h),
 * so no rod tip may enter the step; then bounds every step_clear_i >= 0 in phase ph (call after the phase exists).
 * delta: the corner rounding, 1 mm. */
tldr_status tldr_rod_step_guard(const tldr_consistent_params *cp, tldr_support_mode mode, tldr_model *storage,
                                tldr_model *model, tldr_error *err);
void tldr_rod_step_guard_bounds(const tldr_consistent_params *cp, tldr_phase *ph, const tldr_model *m);

/* Rod bounds and contact constraints of phase `phase` (ph uses `m`): stroke, speed, acceleration and force limits,
 * gap >= 0, tip friction, relaxed complementarity (registered for the homotopy), the equation of motion, scales,
 * the objective (min_time Mayer weight or min_effort integrand) and the rod-acceleration regulariser. Support-
 * specific constraints (sphere or edge reaction) are the caller's. */
tldr_status tldr_rod_phase_constraints(const tldr_problem *p, const tldr_consistent_params *cp, tldr_support_mode mode,
                                       tldr_solve_report *rep, int phase, tldr_phase *ph, const tldr_model *m,
                                       tldr_error *err);

/* Output index by printf-style name with one int (e.g. "gap_%d", i), or -1. */
int tldr_rod_out(const tldr_model *m, const char *fmt, int i);

/* Homotopy steps: decades from contact.eps_start to contact.eps_final (when any output is relaxed). */
void tldr_rod_homotopy_steps(const tldr_problem *p, tldr_solve_report *rep);

#endif
