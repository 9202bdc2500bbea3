/* A model wrapper that appends, for each rod of a consistent-model robot climbing a step, how far its tip stays out
 * of the step (the block x > x_e, y < h):
 *
 *   step_clear_i = a + b + sqrt((a - b)^2 + delta^2)  [m],   a = x_e - tip_x,  b = tip_y - h,
 *
 * a smooth maximum of a and b (times 2): step_clear_i >= 0 means the tip is behind the edge's plane or above the
 * step's top, except within a corner region where it may be up to delta/2 inside both (the smooth maximum exceeds
 * the true one by at most delta/2). That side of the approximation is the one that works: a retracted rod's tip is
 * on the shell, and while the sphere pivots on the edge the shell point that touches it stays there, so a rod
 * pointing at the contact has its tip exactly at the corner — a smoothing that cut into the corner instead would
 * make that pivot infeasible. The consistent model's contacts are on the lower ground (gap_i); without this bound a
 * tip may pass through the step, which the real robot cannot do. Tip = C + (r + l_i)(-sin zeta_i, -cos zeta_i),
 * zeta_i = theta + alpha_i, with the centre C of mode R (rolling) or E (pivoting on the edge) as in consistent.h.
 * Exact derivatives. */
#ifndef TLDR_MODEL_STEP_CLEARANCE_H
#define TLDR_MODEL_STEP_CLEARANCE_H

#include "model/consistent.h"

/* Wraps `inner` (a consistent-model phase of `mode` R or E with parameters p, whose x_e and h describe the step;
 * borrowed, must outlive out). delta_m > 0 is the corner rounding. */
tldr_status tldr_step_clearance_create(tldr_model *out, const tldr_model *inner, const tldr_consistent_params *p,
                                       tldr_support_mode mode, double delta_m, tldr_error *err);

/* The same clearance for one tip position [m] (for reports and tests). */
double tldr_step_clearance_of(double tip_x_m, double tip_y_m, double x_e_m, double h_m, double delta_m);

#endif
