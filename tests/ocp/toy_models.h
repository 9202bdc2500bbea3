/* Small models with known optimal-control solutions, for the collocation regression suite. */
#ifndef TLDR_TESTS_TOY_MODELS_H
#define TLDR_TESTS_TOY_MODELS_H

#include "model/model.h"

/* x = (p, v), u = (a): p' = v, v' = a; outputs c = (a * v) (a nonlinear output to exercise Hessians). */
tldr_status toy_double_integrator(tldr_model *m, tldr_error *err);

/* The double integrator with its output Hessian multiplied by factor (1 = correct): lets the suite show that the
 * derivative test it relies on does catch a wrong second derivative. */
tldr_status toy_double_integrator_bad_hessian(tldr_model *m, double factor, tldr_error *err);

/* x = (x, y, v), u = (theta): x' = v sin theta, y' = v cos theta, v' = g cos theta (y downward). */
tldr_status toy_brachistochrone(tldr_model *m, double g, tldr_error *err);

/* Jump map (p, v) -> (p, 0.5 v + 0.1 p^2): nu = 0, dynamics rows = the mapped state (tldr_ocp_link_map). */
tldr_status toy_jump_map(tldr_model *m, tldr_error *err);

#endif
