/* Implicit form of the consistent rigid-body model (docs/model-consistent.md, "Implicit form").
 *
 * Same physics and parameters as consistent.h, but the accelerations are controls and the equations of motion are
 * path outputs that the OCP bounds to [0, 0]. Every output is then b(g) + sum_i t(g, zl_i): each rod couples only
 * with the global variables (theta, theta_dot, theta_ddot [, x, x_dot, x_ddot, T_s]) and never with another rod,
 * so the Hessian is block-sparse (the explicit form's theta_ddot = rhs/M_thth couples everything).
 *
 *   states   x = as in consistent.h: (theta, theta_dot, l_i, ldot_i [, x, x_dot])
 *   controls u = the explicit controls (ldd_i, lambda_i, T_i [, T_s]) followed by
 *                theta_ddot [rad/s^2] [, x_ddot [m/s^2] in mode S]
 *   f = (theta_dot, theta_ddot, ldot_i, ldd_i [, x_dot, x_ddot]), linear
 *   c = eom_theta [N m] (theta-row residual d/dt dL/dtheta_dot - dL/dtheta - Q_theta, including rolling
 *       resistance in mode R) [, eom_x [N] (x-row residual) in mode S], then exactly the path outputs of the
 *       explicit model, in the same order and with the same names, computed with the acceleration controls.
 * Where eom = 0 the outputs equal the explicit model's. ops->name: "consistent-R-implicit", "-S-", "-E-". */
#ifndef TLDR_MODEL_CONSISTENT_IMPLICIT_H
#define TLDR_MODEL_CONSISTENT_IMPLICIT_H

#include "model/consistent.h"

/* Validating constructor (same parameter checks as tldr_consistent_model_create; c_r acts in mode R as there).
 * Free with tldr_model_destroy. */
tldr_status tldr_consistent_implicit_create(tldr_model *m, const tldr_consistent_params *p, tldr_support_mode mode,
                                            tldr_error *err);

/* 1 if m was made by tldr_consistent_implicit_create; its mode (-1 otherwise). */
int tldr_consistent_implicit_is(const tldr_model *m);
int tldr_consistent_implicit_mode(const tldr_model *m);

/* Control indices of the accelerations (the other indices are those of consistent.h). */
static inline int tldr_consistent_implicit_iu_theta_ddot(int K, tldr_support_mode mode)
{
    return 3 * K + (mode == TLDR_SUPPORT_SLIP ? 1 : 0);
}
static inline int tldr_consistent_implicit_iu_x_ddot(int K) { return 3 * K + 2; } /* mode S only */
/* Output index (into c) of eom_theta (always 0) and eom_x (1, mode S only). */
static inline int tldr_consistent_implicit_ic_eom_theta(void) { return 0; }
static inline int tldr_consistent_implicit_ic_eom_x(void) { return 1; }

/* The explicit accelerations at (x, u): solves the (linear) equations of motion eom = 0 for theta_ddot [rad/s^2]
 * and, in mode S, x_ddot [m/s^2] (x_ddot may be NULL otherwise). u is in the implicit layout; its acceleration
 * entries are ignored. These are the values the explicit model returns as its theta_ddot / x_ddot rows. */
tldr_status tldr_consistent_implicit_accel(const tldr_model *m, const double *x, const double *u, double *theta_ddot,
                                           double *x_ddot, tldr_error *err);

/* Implicit controls from explicit ones: copies u_explicit (3K [+1] entries) into u_implicit and appends the
 * explicit accelerations at (x, u_explicit), so every eom residual is zero (initial guesses, tests). */
tldr_status tldr_consistent_implicit_controls(const tldr_model *m, const double *x, const double *u_explicit,
                                              double *u_implicit, tldr_error *err);

#endif
