/* Second-order forward jets over a rod's few local variables: a value with its gradient and Hessian, for the
 * hand-written wrapper outputs whose exact derivatives are compositions of products and scalar functions
 * (src/model/tip_approach.c, src/model/step_clearance.c). The local variables are (theta, theta_dot, l_i, ldot_i,
 * lambda_i); a wrapper maps them to its model's columns. */
#ifndef TLDR_MODEL_JET_H
#define TLDR_MODEL_JET_H

#include <string.h>

#define TLDR_JET_NV 5

typedef struct tldr_jet {
    double v, g[TLDR_JET_NV], H[TLDR_JET_NV][TLDR_JET_NV];
} tldr_jet;

/* a constant */
static inline tldr_jet tldr_jet_const(double v)
{
    tldr_jet o;
    memset(&o, 0, sizeof o);
    o.v = v;
    return o;
}

/* local variable k at value v */
static inline tldr_jet tldr_jet_var(double v, int k)
{
    tldr_jet o = tldr_jet_const(v);
    o.g[k] = 1.0;
    return o;
}

/* ca a + cb b */
static inline tldr_jet tldr_jet_lin(double ca, const tldr_jet *a, double cb, const tldr_jet *b)
{
    tldr_jet o;
    o.v = ca * a->v + cb * b->v;
    for (int i = 0; i < TLDR_JET_NV; i++) {
        o.g[i] = ca * a->g[i] + cb * b->g[i];
        for (int j = 0; j < TLDR_JET_NV; j++) o.H[i][j] = ca * a->H[i][j] + cb * b->H[i][j];
    }
    return o;
}

/* a b, by the product rule */
static inline tldr_jet tldr_jet_mul(const tldr_jet *a, const tldr_jet *b)
{
    tldr_jet o;
    o.v = a->v * b->v;
    for (int i = 0; i < TLDR_JET_NV; i++) {
        o.g[i] = a->v * b->g[i] + b->v * a->g[i];
        for (int j = 0; j < TLDR_JET_NV; j++)
            o.H[i][j] = a->v * b->H[i][j] + b->v * a->H[i][j] + a->g[i] * b->g[j] + b->g[i] * a->g[j];
    }
    return o;
}

/* f(a) for a scalar function with f = f(a.v), f1 = f'(a.v), f2 = f''(a.v), by the chain rule */
static inline tldr_jet tldr_jet_apply(const tldr_jet *a, double f, double f1, double f2)
{
    tldr_jet o;
    o.v = f;
    for (int i = 0; i < TLDR_JET_NV; i++) {
        o.g[i] = f1 * a->g[i];
        for (int j = 0; j < TLDR_JET_NV; j++) o.H[i][j] = f1 * a->H[i][j] + f2 * a->g[i] * a->g[j];
    }
    return o;
}

#endif
