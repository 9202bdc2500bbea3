/* A model wrapper that appends, for each rod of a consistent-model robot, how fast its tip approaches the flat ground
 * and a soft touch-down margin:
 *
 *   vn_i   = d gap_i / dt  [m/s]                              (the tip's vertical velocity; < 0: approaching)
 *   land_i = vn_i + v_touch + gap_i / tau_land  [m/s] >= 0    (what the OCP bounds)
 *   clear_i = gap_i - g_c (1 - exp(-l_i / l_s))  [m]          (>= 0: an extended tip stays g_c off the ground)
 *   hover_i = (1 - exp(-l_i / l_s)) exp(-(gap_i / g_h)^2) exp(-lambda_i / F_h)  [1]   (an idle tip near the ground)
 *
 * With land_i >= 0 a tip may approach the ground no faster than v_touch + gap / tau_land: it slows as the gap
 * closes and touches down at v_touch at most, instead of hitting it (the rigid model has no cost for an impact, so
 * without this an optimum uses them). clear_i is for rods that must not touch the ground (a leverage-only roll): a
 * tip flush with the shell (l_i = 0) is the shell, anything extended keeps g_c of clearance (limits.tip_clearance), or
 * a compliant ground would take its weight where the plan says none, and a robot a little off the plan's timing
 * touches the ground with it. hover_i is near 1 while an extended tip is within
 * a fraction of g_h of the ground and pushes much less than F_h: the rigid plan lets such a tip skim the ground at no
 * cost, but a real ground yields under the shell (0.4 mm under the paper robot's weight in the plant) and the idle
 * tip then carries load where the plan says none; the objective penalises its time integral (limits.hover_weight). gap_i = C_y - (r + l_i) cos zeta_i with the centre C of mode R (rolling, C_y =
 * r) or E (pivoting on the edge, C_y = h + r cos phi), as in consistent.h. Exact derivatives (hand-derived; FD-tested
 * in tests/model/test_tip_approach.c). */
#ifndef TLDR_MODEL_TIP_APPROACH_H
#define TLDR_MODEL_TIP_APPROACH_H

#include "model/consistent.h"

#define TLDR_HOVER_GAP_M 2e-3        /* g_h: the width of the hover term's gap window */
#define TLDR_TIP_CLEAR_LENGTH_M 1e-3 /* l_s: the clearance is fully required from a few l_s of extension on */
#define TLDR_HOVER_FORCE_SHARE 0.02  /* F_h = this share of the weight M g (of max_force without gravity) */

/* Wraps `inner` (a consistent-model phase of `mode` R or E with parameters p, controls in the layout of
 * consistent.h; borrowed, must outlive out). tau_land_s > 0, v_touch_mps >= 0, hover_force_N > 0 (F_h),
 * clearance_m >= 0 (g_c). */
tldr_status tldr_tip_approach_create(tldr_model *out, const tldr_model *inner, const tldr_consistent_params *p,
                                     tldr_support_mode mode, double tau_land_s, double v_touch_mps,
                                     double hover_force_N, double clearance_m, tldr_error *err);

#endif
