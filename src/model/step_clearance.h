/* A model wrapper that appends, for each rod of a consistent-model robot climbing a step, how far its tip stays out
 * of the step (the block x > x_e, y < h):
 *
 *   step_clear_i = a + b + sqrt((a - b)^2 + delta^2) - delta (1 - exp(-l_i / L))  [m],
 *   a = x_e - tip_x,  b = tip_y - h,  L = TLDR_STEP_CLEAR_EXTENDED_M (5 mm),
 *
 * a smooth maximum of a and b (times 2), less a corner allowance that vanishes as the rod extends: step_clear_i >= 0
 * means the tip is behind the edge's plane or above the step's top, except within a corner region where it may be up
 * to (delta/2) exp(-l_i / L) inside both. A retracted rod needs the allowance: its tip is on the shell, and while
 * the sphere pivots on the edge the shell point that touches it stays there, so a rod pointing at the contact has
 * its tip exactly at the corner — a smoothing that cut into the corner would make that pivot infeasible. An extended
 * rod's tip is not on the shell: without the second term it could sit delta/2 = 0.5 mm inside the corner, and
 * problems/obstacle.yaml's plan put rod 8's tip, 49 mm out, 0.057 mm into the step between two points. With it an
 * extended tip stays out of the corner (0.18 mm at most at l = 5 mm, 3.4 um at 25 mm) and about delta/2 off the
 * step's face and top. L = 1 mm made a gallery climb (tests/gallery, moon-16-s10-h75-f300) end locally infeasible;
 * 5 mm solves it. The consistent model's contacts are on the lower ground (gap_i); without this bound a tip may pass
 * through the step, which the real robot cannot do. Tip = C + (r + l_i)(-sin zeta_i, -cos zeta_i), zeta_i = theta +
 * alpha_i, with the centre C of mode R (rolling) or E (pivoting on the edge) as in consistent.h.
 * The wrapper also appends a soft approach to the step, as tip_approach.h's land_i is to the ground:
 *
 *   step_land_i = (1 - exp(-l_i / L)) d(step_clear_i)/dt + 2 v_touch + step_clear_i / tau_land  [m/s] >= 0,
 *
 * so an extended tip nears the step's face or top no faster than about v_touch + distance / tau_land (the
 * clearance is about twice the distance) and meets it at v_touch at most. Without it the plan may swing a tip past
 * the step 0.5 mm off its surface at any speed; the plant's ground sinks under the shell and its timing differs by a
 * little, and such a tip then strikes the step (tests/gallery: rod 8 at 0.07 m/s on the step before the impact). The
 * gate (1 - exp(-l_i / L)) frees a retracted rod, whose tip is the shell where it meets the edge at the impact.
 * Exact derivatives. */
#ifndef TLDR_MODEL_STEP_CLEARANCE_H
#define TLDR_MODEL_STEP_CLEARANCE_H

#include "model/consistent.h"

/* Wraps `inner` (a consistent-model phase of `mode` R or E with parameters p, whose x_e and h describe the step;
 * borrowed, must outlive out): outputs step_clear_i [m], then step_land_i [m/s]. delta_m > 0 is the corner
 * rounding, tau_land_s > 0 and v_touch_mps >= 0 the soft approach's time and touch speed. */
tldr_status tldr_step_clearance_create(tldr_model *out, const tldr_model *inner, const tldr_consistent_params *p,
                                       tldr_support_mode mode, double delta_m, double tau_land_s, double v_touch_mps,
                                       tldr_error *err);

/* Length [m] over which a rod's corner allowance fades as it extends (the L above). */
#define TLDR_STEP_CLEAR_EXTENDED_M 5e-3

/* The same clearance for one tip position [m] of a rod extended l_m (for reports and tests). */
double tldr_step_clearance_of(double tip_x_m, double tip_y_m, double l_m, double x_e_m, double h_m, double delta_m);

#endif
