/* The problem file's solver.ipopt entries as the solver layer's options, checked against Ipopt itself. */
#ifndef TLDR_APP_SOLVER_OPTIONS_H
#define TLDR_APP_SOLVER_OPTIONS_H

#include "io/problem.h"
#include "solver/solver.h"

/* out[0 .. *n) point into p (which must outlive them). A refused option gives TLDR_ERR_INPUT and
 * "FILE:LINE:COL: solver.ipopt: why" (naming the option). */
tldr_status tldr_app_ipopt_options(const tldr_problem *p, tldr_ipopt_option out[TLDR_MAX_IPOPT_OPTIONS], int *n,
                                   tldr_error *err);

#endif
