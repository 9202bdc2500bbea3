/* A sparse nonlinear program, the only thing the solver layer knows:
 *
 *     min f(x)   s.t.   g_lo <= g(x) <= g_hi,   x_lo <= x <= x_hi        x in R^n, g in R^m
 *
 * Derivatives are exact: the constraint Jacobian and the Hessian of the Lagrangian
 * sigma * f + lambda . g in triplet form (Hessian: lower triangle, row >= col), structure fixed at setup.
 * Infinite bounds are +-INFINITY (mapped to Ipopt's +-1e19 by the glue). */
#ifndef TLDR_NLP_NLP_H
#define TLDR_NLP_NLP_H

#include "core/status.h"

typedef struct tldr_nlp_ops {
    tldr_status (*eval_f)(void *ctx, const double *x, int new_x, double *f, tldr_error *err);
    tldr_status (*eval_grad_f)(void *ctx, const double *x, int new_x, double *grad, tldr_error *err);
    tldr_status (*eval_g)(void *ctx, const double *x, int new_x, double *g, tldr_error *err);
    /* Values in the order of jac_row / jac_col. */
    tldr_status (*eval_jac_g)(void *ctx, const double *x, int new_x, double *values, tldr_error *err);
    /* Values in the order of hess_row / hess_col; sigma = objective factor, lambda = constraint multipliers. */
    tldr_status (*eval_h)(void *ctx, const double *x, int new_x, double sigma, const double *lambda,
                          int new_lambda, double *values, tldr_error *err);
} tldr_nlp_ops;

typedef struct tldr_nlp {
    int n, m;
    const double *x_lo, *x_hi; /* n */
    const double *g_lo, *g_hi; /* m */
    int nnz_jac;
    const int *jac_row, *jac_col; /* 0-based */
    int nnz_hess;
    const int *hess_row, *hess_col; /* 0-based, lower triangle */
    /* Optional scaling (NULL = none): the solver works with x / x_scale and g / g_scale, f * obj_scale. */
    const double *x_scale, *g_scale;
    double obj_scale; /* 0 = 1 */
    const tldr_nlp_ops *ops;
    void *ctx;
} tldr_nlp;

#endif
