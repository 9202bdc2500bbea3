/* consistent_impact.c — the R -> E impact jump map of the consistent model as a tldr_model (consistent_impact.h).
 *
 * Only row 1 of J(x) is nonlinear: theta_dot+ = N / A with N = n0(theta, theta_dot) + sum_i n_i(theta, theta_dot,
 * l_i, ldot_i) and A = a0 + sum_i a_i(l_i) (generated kernels, consistent_impact_gen.c from tools/gen_impact.py,
 * each with gradient and Hessian in its own inputs). Then, exactly,
 *     d(N/A)  = dN/A - N dA/A^2
 *     d2(N/A) = d2N/A - N d2A/A^2 - (dN dA^T + dA dN^T)/A^2 + 2 N dA dA^T/A^3.
 * The masks come from the kernels' 0/1 patterns through the same formula, so they hold every entry the numeric
 * code can make nonzero. */
#include "model/consistent_impact.h"

#include "model/consistent_gen.h"
#include "model/consistent_impact_gen.h"
#include "model/consistent_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXK TLDR_CONSISTENT_MAX_RODS
#define MAX_NX (2 + 2 * MAXK)
#define NAME_LEN 16
#define NVR TLDR_IMPGEN_NV_ROD
#define NVB TLDR_IMPGEN_NV_BODY

/* The impact kernels take the consistent model's parameter array. */
typedef char impact_np_matches_consistent[((int)TLDR_IMPGEN_NP == (int)TLDR_CGEN_NP) ? 1 : -1];

typedef struct impact_data {
    tldr_consistent_params p;
    double P[TLDR_CGEN_NP];
    double alpha[MAXK];
    int K, nx;
    char names[MAX_NX][NAME_LEN];
} impact_data;

/* z index of input k of rod i's kernel, v = (theta, theta_dot, l_i, ldot_i). */
static int rod_z(int K, int i, int k)
{
    return k < 2 ? k : k == 2 ? tldr_consistent_ix_l(K, i) : tldr_consistent_ix_ldot(K, i);
}

/* N and A at x (values only). */
static void num_den(const double *P, const double *alpha, int K, const double *x, double *N, double *A)
{
    const tldr_impgen *kg = &tldr_impgen_kernels;
    double y[2], v[NVR] = {x[0], x[1], 0, 0};
    kg->body_val(P, v, y);
    *N = y[0];
    *A = y[1];
    for (int i = 0; i < K; i++) {
        v[2] = x[tldr_consistent_ix_l(K, i)];
        v[3] = x[tldr_consistent_ix_ldot(K, i)];
        kg->rod_val(P, alpha[i], v, y);
        *N += y[0];
        *A += y[1];
    }
}

double tldr_consistent_impact_theta_dot(const tldr_consistent_params *p, const double *x_minus)
{
    double P[TLDR_CGEN_NP], alpha[MAXK], N, A;
    tldr_consistent_pack(p, P, alpha);
    num_den(P, alpha, p->K, x_minus, &N, &A);
    return N / A;
}

/* ------------------------------------------------------------------------------------------------ ops */

static tldr_status check_finite(double v, const char *where, tldr_error *err)
{
    if (isfinite(v)) return TLDR_OK;
    return tldr_error_set(err, TLDR_ERR_NUMERIC, "consistent impact map %s: theta_dot+ is not finite (%g)", where,
                          v);
}

static tldr_status op_eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    (void)u;
    const impact_data *d = m->data;
    double N, A;
    num_den(d->P, d->alpha, d->K, x, &N, &A);
    memcpy(y, x, sizeof(double) * (size_t)d->nx);
    y[1] = N / A;
    return check_finite(y[1], "eval", err);
}

/* N, A and their gradients dN, dA (nx each); when H is non-NULL also adds w1 (d2N/A - N d2A/A^2) into H. */
static void grad_parts(const impact_data *d, const double *x, double *N, double *A, double *dN, double *dA,
                       double w1, double *H)
{
    const tldr_impgen *kg = &tldr_impgen_kernels;
    const int K = d->K, nx = d->nx;
    double y[2], dy[2 * NVR], d2y[2 * NVR * NVR];
    memset(dN, 0, sizeof(double) * (size_t)nx);
    memset(dA, 0, sizeof(double) * (size_t)nx);
    /* A needs the whole sum before the Hessian can be scaled: first pass values only */
    num_den(d->P, d->alpha, K, x, N, A);
    const double ia = 1.0 / *A, cA = *N * ia * ia;
    double v[NVR] = {x[0], x[1], 0, 0};
    kg->body(d->P, v, y, dy, d2y);
    for (int a = 0; a < NVB; a++) {
        dN[a] += dy[a];
        dA[a] += dy[NVB + a];
        if (H)
            for (int b = 0; b < NVB; b++)
                H[a * nx + b] += w1 * (d2y[a * NVB + b] * ia - d2y[NVB * NVB + a * NVB + b] * cA);
    }
    for (int i = 0; i < K; i++) {
        v[2] = x[tldr_consistent_ix_l(K, i)];
        v[3] = x[tldr_consistent_ix_ldot(K, i)];
        kg->rod(d->P, d->alpha[i], v, y, dy, d2y);
        for (int a = 0; a < NVR; a++) {
            const int za = rod_z(K, i, a);
            dN[za] += dy[a];
            dA[za] += dy[NVR + a];
            if (H)
                for (int b = 0; b < NVR; b++)
                    H[za * nx + rod_z(K, i, b)] +=
                        w1 * (d2y[a * NVR + b] * ia - d2y[NVR * NVR + a * NVR + b] * cA);
        }
    }
}

static tldr_status op_jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    (void)u;
    const impact_data *d = m->data;
    const int nx = d->nx;
    double N, A, dN[MAX_NX], dA[MAX_NX];
    grad_parts(d, x, &N, &A, dN, dA, 0.0, NULL);
    memset(J, 0, sizeof(double) * (size_t)nx * nx);
    for (int r = 0; r < nx; r++) J[r * nx + r] = 1.0;
    for (int j = 0; j < nx; j++) J[nx + j] = dN[j] / A - N * dA[j] / (A * A);
    return check_finite(N / A, "jac", err);
}

static tldr_status op_hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                           tldr_error *err)
{
    (void)u;
    const impact_data *d = m->data;
    const int nx = d->nx;
    double N, A, dN[MAX_NX], dA[MAX_NX];
    memset(H, 0, sizeof(double) * (size_t)nx * nx);
    grad_parts(d, x, &N, &A, dN, dA, w[1], H);
    const double w1 = w[1], A2 = A * A, c3 = 2.0 * N / (A2 * A);
    /* one expression per pair, added to both triangles: the Hessian stays bitwise symmetric */
    for (int i = 0; i < nx; i++)
        for (int j = i; j < nx; j++) {
            const double hij = w1 * (c3 * (dA[i] * dA[j]) - (dN[i] * dA[j] + dA[i] * dN[j]) / A2);
            H[i * nx + j] += hij;
            if (j != i) H[j * nx + i] += hij;
        }
    return check_finite(N / A, "hess", err);
}

/* Structural patterns of dN, dA (nx) and of d2N | d2A (nx x nx) from the kernels' 0/1 patterns. */
static void patterns(const impact_data *d, unsigned char *pN, unsigned char *pA, unsigned char *h2)
{
    const tldr_impgen *kg = &tldr_impgen_kernels;
    const int K = d->K, nx = d->nx;
    memset(pN, 0, (size_t)nx);
    memset(pA, 0, (size_t)nx);
    memset(h2, 0, (size_t)nx * nx);
    for (int a = 0; a < NVB; a++) {
        pN[a] |= kg->body_dpat[a];
        pA[a] |= kg->body_dpat[NVB + a];
        for (int b = 0; b < NVB; b++)
            h2[a * nx + b] |= kg->body_hpat[a * NVB + b] | kg->body_hpat[NVB * NVB + a * NVB + b];
    }
    for (int i = 0; i < K; i++)
        for (int a = 0; a < NVR; a++) {
            const int za = rod_z(K, i, a);
            pN[za] |= kg->rod_dpat[a];
            pA[za] |= kg->rod_dpat[NVR + a];
            for (int b = 0; b < NVR; b++)
                h2[za * nx + rod_z(K, i, b)] |= kg->rod_hpat[a * NVR + b] | kg->rod_hpat[NVR * NVR + a * NVR + b];
        }
}

static void op_jac_mask(const tldr_model *m, unsigned char *mask)
{
    const impact_data *d = m->data;
    const int nx = d->nx;
    unsigned char pN[MAX_NX], pA[MAX_NX], h2[MAX_NX * MAX_NX];
    patterns(d, pN, pA, h2);
    memset(mask, 0, (size_t)nx * nx);
    for (int r = 0; r < nx; r++) mask[r * nx + r] = 1;
    for (int j = 0; j < nx; j++) mask[nx + j] = pN[j] | pA[j];
}

static void op_hess_mask(const tldr_model *m, unsigned char *mask)
{
    const impact_data *d = m->data;
    const int nx = d->nx;
    unsigned char pN[MAX_NX], pA[MAX_NX], h2[MAX_NX * MAX_NX];
    patterns(d, pN, pA, h2);
    for (int i = 0; i < nx; i++)
        for (int j = 0; j < nx; j++)
            mask[i * nx + j] =
                h2[i * nx + j] | (pA[i] & pA[j]) | (pN[i] & pA[j]) | (pA[i] & pN[j]);
}

static tldr_var_info op_var_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const impact_data *d = m->data;
    static const char *const units[4] = {"rad", "rad/s", "m", "m/s"};
    tldr_var_info vi = {"", ""};
    if (kind != TLDR_VAR_STATE) return vi; /* nu = nc = 0: never asked */
    vi.name = d->names[i];
    vi.unit = units[i < 2 ? i : i < 2 + d->K ? 2 : 3];
    return vi;
}

static void op_free(tldr_model *m) { free(m->data); }

static const tldr_model_ops impact_ops = {
    .name = "consistent-impact-RE", .var_info = op_var_info, .eval = op_eval, .jac = op_jac, .hess = op_hess,
    .jac_mask = op_jac_mask, .hess_mask = op_hess_mask, .free_data = op_free,
};

tldr_status tldr_consistent_impact_map_create(tldr_model *m, const tldr_consistent_params *p, tldr_error *err)
{
    if (!m) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_consistent_impact_map_create: NULL model");
    memset(m, 0, sizeof *m);
    tldr_status st = tldr_consistent_params_check(p, err);
    if (st != TLDR_OK) {
        tldr_error_prefix(err, "consistent impact map: ");
        return st;
    }
    impact_data *d = calloc(1, sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "consistent impact map: out of memory (K = %d)", p->K);
    d->p = *p;
    d->K = p->K;
    d->nx = 2 + 2 * p->K;
    tldr_consistent_pack(p, d->P, d->alpha);
    snprintf(d->names[0], NAME_LEN, "theta");
    snprintf(d->names[1], NAME_LEN, "theta_dot");
    for (int i = 0; i < p->K; i++) {
        snprintf(d->names[tldr_consistent_ix_l(p->K, i)], NAME_LEN, "l_%d", i);
        snprintf(d->names[tldr_consistent_ix_ldot(p->K, i)], NAME_LEN, "ldot_%d", i);
    }
    m->ops = &impact_ops;
    m->data = d;
    m->nx = d->nx;
    m->nu = 0;
    m->nc = 0;
    return TLDR_OK;
}
