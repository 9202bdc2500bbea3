/* Jump map of the consistent model at the step edge: the inelastic no-slip impact R -> E (docs/model.md §4.4,
 * docs/model-consistent.md "Impact on the edge").
 *
 * A rolling phase (mode R) that ends at theta = theta_e (tldr_consistent_edge_theta) joins a pivot phase (mode E)
 * through x+ = J(x-). Through the impact the edge impulse has no moment about E = (x_e, h), the rod actuators are
 * internal and keep l_dot, and there is no tip or ground impulse. So positions and rod speeds are continuous,
 *     theta+ = theta-, l+ = l-, ldot+ = ldot-,
 * and theta_dot+ conserves the clockwise (-z) angular momentum about E:
 *     L_E^E(theta, l, theta_dot+, ldot) = L_E^R(theta, l, theta_dot-, ldot),
 *     L_E = I0 theta_dot + M (C - E) x C_dot + sum_i m_r (p_i - E) x p_i_dot,
 * with C(theta) of mode R before and of mode E after. L_E^E is linear in theta_dot+ with coefficient
 * a(l) = I0 + M r^2 + sum_i m_r |p_i - E|^2 > 0, so J is smooth and defined at every state, although it is only
 * physical at theta = theta_e. Sphere alone (m_r = 0): theta_dot+ = theta_dot- (1 - M r h/(I0 + M r^2)).
 *
 * Rod speeds kept through the impact need impulsive actuator forces F^_i = m_r u_i . (p_i_dot+ - p_i_dot-), which
 * do the work sum_i F^_i ldot_i; the kinetic energy changes by sum_i F^_i ldot_i - (1/2) |v+ - v-|^2_M, so it
 * cannot increase when the rods are locked (ldot = 0) but may when they move. */
#ifndef TLDR_MODEL_CONSISTENT_IMPACT_H
#define TLDR_MODEL_CONSISTENT_IMPACT_H

#include "model/consistent.h"

/* The jump map as a tldr_model: nx = 2 + 2K (states of mode R = states of mode E, consistent.h layout), nu = 0,
 * nc = 0, and the f rows ARE the mapped state: y = J(x) = (theta, theta_dot+, l_0.., ldot_0..). Exact dense
 * Jacobian (nx x nx) and weighted Hessian sum_r w_r d2 J_r (only row 1 is nonlinear). Masks: row 1 depends on
 * every state; the Hessian has no entry between two velocities (theta_dot, ldot_i). ops->name is
 * "consistent-impact-RE"; var_info gives the state names of consistent.h. Validates *p (every field). */
tldr_status tldr_consistent_impact_map_create(tldr_model *m, const tldr_consistent_params *p, tldr_error *err);

/* theta_dot+ [rad/s] of the map at the pre-impact state x_minus (nx = 2 + 2K, consistent.h layout). p must be
 * valid (tldr_consistent_params_check); no allocation. */
double tldr_consistent_impact_theta_dot(const tldr_consistent_params *p, const double *x_minus);

#endif
