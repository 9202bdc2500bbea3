/* A model wrapper that appends product outputs p_k = a_k * b_k (or their smooth positive part) to another model's outputs, where each factor is any
 * state, control or output of the inner model. Tasks use it for constraints the physics model does not provide
 * directly, e.g. lambda_i * v_t,i <= 0 (a tip may push only while it slides backward or sticks) — without touching
 * the physics. Derivatives are exact (product rule on the inner model's exact derivatives). */
#ifndef TLDR_MODEL_PRODUCT_OUTPUTS_H
#define TLDR_MODEL_PRODUCT_OUTPUTS_H

#include "model/model.h"

#define TLDR_PRODUCT_NAME_LEN 48

typedef struct tldr_product_factor {
    tldr_var_kind kind; /* state, control or output of the inner model */
    int index;
} tldr_product_factor;

typedef struct tldr_product_def {
    tldr_product_factor a, b;
    char name[TLDR_PRODUCT_NAME_LEN]; /* output name, e.g. "lam_vt_0" */
    char unit[TLDR_PRODUCT_NAME_LEN]; /* e.g. "N m/s" */
    /* > 0: the output is the smooth positive part of the product, pos(s) = (s + sqrt(s^2 + delta^2)) / 2 with
     * s = a b (e.g. positive mechanical power for a min-work objective); 0: the plain product. Same unit as s. */
    double positive_delta;
} tldr_product_def;

/* Creates `out` wrapping `inner` (borrowed: must outlive out) with n products appended after inner's outputs.
 * States, controls and dynamics are the inner model's. */
tldr_status tldr_product_model_create(tldr_model *out, const tldr_model *inner, const tldr_product_def *defs, int n,
                                      tldr_error *err);

#endif
