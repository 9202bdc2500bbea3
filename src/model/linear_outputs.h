/* A model wrapper that appends outputs linear in the states and controls, y_k = sum_j a_kj z_j (z = (x, u)), after
 * another model's outputs: sums of contact forces, differences of states, a control as an output (so the OCP can
 * bound it at the final point). Exact derivatives: a constant Jacobian row, no Hessian. */
#ifndef TLDR_MODEL_LINEAR_OUTPUTS_H
#define TLDR_MODEL_LINEAR_OUTPUTS_H

#include "model/model.h"

#define TLDR_LINEAR_MAX_OUTPUTS 40 /* room for one per rod (32 at most) and a few more */

typedef struct tldr_linear_output {
    char name[48], unit[24];
    const double *coeff; /* nz = nx + nu coefficients over z = (x, u); copied at creation */
} tldr_linear_output;

/* Wraps `inner` (borrowed: must outlive out) with n <= TLDR_LINEAR_MAX_OUTPUTS linear outputs. */
tldr_status tldr_linear_outputs_create(tldr_model *out, const tldr_model *inner, const tldr_linear_output *defs, int n,
                                       tldr_error *err);

#endif
