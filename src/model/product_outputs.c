#include "model/product_outputs.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct product_data {
    const tldr_model *inner;
    int n;
    tldr_product_def *defs;
    /* scratch sized at creation (evaluation functions must not allocate) */
    double *y, *J, *w;
    unsigned char *jm, *hm;
} product_data;

/* Index into the inner model's y or z vectors: z index for states/controls, y index for outputs. */
static int z_index(const tldr_model *in, tldr_product_factor f)
{
    return f.kind == TLDR_VAR_STATE ? f.index : f.kind == TLDR_VAR_CONTROL ? in->nx + f.index : -1;
}

static double factor_value(const tldr_model *in, tldr_product_factor f, const double *x, const double *u,
                           const double *y)
{
    if (f.kind == TLDR_VAR_STATE) return x[f.index];
    if (f.kind == TLDR_VAR_CONTROL) return u[f.index];
    return y[in->nx + f.index];
}

/* Gradient of a factor w.r.t. z into g (nz). */
static void factor_grad(const tldr_model *in, tldr_product_factor f, const double *J, double *g)
{
    const int nz = tldr_model_nz(in);
    int zi = z_index(in, f);
    if (zi >= 0) {
        memset(g, 0, sizeof(double) * (size_t)nz);
        g[zi] = 1.0;
    } else {
        memcpy(g, J + (size_t)(in->nx + f.index) * nz, sizeof(double) * (size_t)nz);
    }
}

/* The output as a function of the product s, with its first and second derivatives. */
static double outer_fn(const tldr_product_def *p, double sv, double *d1, double *d2)
{
    const double dl = p->positive_delta;
    if (dl <= 0) {
        *d1 = 1.0;
        *d2 = 0.0;
        return sv;
    }
    const double q = sqrt(sv * sv + dl * dl);
    *d1 = 0.5 * (1.0 + sv / q);
    *d2 = 0.5 * dl * dl / (q * q * q);
    return 0.5 * (sv + q);
}

static tldr_var_info var_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const product_data *d = m->data;
    if (kind == TLDR_VAR_OUTPUT && i >= d->inner->nc) {
        const tldr_product_def *p = &d->defs[i - d->inner->nc];
        return (tldr_var_info){p->name, p->unit};
    }
    return d->inner->ops->var_info(d->inner, kind, i);
}

static tldr_status eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    const product_data *d = m->data;
    const tldr_model *in = d->inner;
    tldr_status st = in->ops->eval(in, x, u, y, err); /* inner outputs occupy the first nx + nc entries */
    if (st != TLDR_OK) return st;
    for (int k = 0; k < d->n; k++) {
        double sv = factor_value(in, d->defs[k].a, x, u, y) * factor_value(in, d->defs[k].b, x, u, y), d1, d2;
        y[in->nx + in->nc + k] = outer_fn(&d->defs[k], sv, &d1, &d2);
    }
    return TLDR_OK;
}

static tldr_status jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    const product_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny_in = tldr_model_ny(in);
    tldr_status st = in->ops->eval(in, x, u, d->y, err);
    if (st == TLDR_OK) st = in->ops->jac(in, x, u, J, err); /* rows 0..ny_in-1 */
    if (st != TLDR_OK) return st;
    double *ga = d->w, *gb = d->w + nz;
    for (int k = 0; k < d->n; k++) {
        const tldr_product_def *p = &d->defs[k];
        double a = factor_value(in, p->a, x, u, d->y), b = factor_value(in, p->b, x, u, d->y), d1, d2;
        outer_fn(p, a * b, &d1, &d2);
        factor_grad(in, p->a, J, ga);
        factor_grad(in, p->b, J, gb);
        double *row = J + (size_t)(ny_in + k) * nz;
        for (int j = 0; j < nz; j++) row[j] = d1 * (b * ga[j] + a * gb[j]);
    }
    return TLDR_OK;
}

static tldr_status hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                        tldr_error *err)
{
    const product_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny_in = tldr_model_ny(in);
    tldr_status st = in->ops->eval(in, x, u, d->y, err);
    if (st == TLDR_OK) st = in->ops->jac(in, x, u, d->J, err);
    if (st != TLDR_OK) return st;
    /* second-order terms of the factors go to the inner Hessian as extra weights: w_p * b on a, w_p * a on b */
    double *win = d->w + 2 * (size_t)nz;
    memcpy(win, w, sizeof(double) * (size_t)ny_in);
    for (int k = 0; k < d->n; k++) {
        const tldr_product_def *p = &d->defs[k];
        double a = factor_value(in, p->a, x, u, d->y), b = factor_value(in, p->b, x, u, d->y), d1, d2;
        outer_fn(p, a * b, &d1, &d2);
        double wk = w[ny_in + k] * d1;
        if (p->a.kind == TLDR_VAR_OUTPUT) win[in->nx + p->a.index] += wk * b;
        if (p->b.kind == TLDR_VAR_OUTPUT) win[in->nx + p->b.index] += wk * a;
    }
    if ((st = in->ops->hess(in, x, u, win, H, err)) != TLDR_OK) return st;
    double *ga = d->w, *gb = d->w + nz;
    double *gs = d->w + 2 * (size_t)nz + (size_t)ny_in;
    for (int k = 0; k < d->n; k++) {
        const tldr_product_def *p = &d->defs[k];
        if (w[ny_in + k] == 0) continue;
        double a = factor_value(in, p->a, x, u, d->y), b = factor_value(in, p->b, x, u, d->y), d1, d2;
        outer_fn(p, a * b, &d1, &d2);
        const double w1 = w[ny_in + k] * d1, w2 = w[ny_in + k] * d2;
        factor_grad(in, p->a, d->J, ga);
        factor_grad(in, p->b, d->J, gb);
        for (int j = 0; j < nz; j++) gs[j] = b * ga[j] + a * gb[j];
        /* symmetric by construction: each term is written as w * (u_i v_j + v_i u_j) or w * (g_i g_j) */
        for (int i = 0; i < nz; i++)
            for (int j = 0; j < nz; j++)
                H[(size_t)i * nz + j] += w1 * (ga[i] * gb[j] + gb[i] * ga[j]) + w2 * (gs[i] * gs[j]);
    }
    return TLDR_OK;
}

/* Structural nonzeros of a factor's gradient. */
static void factor_pattern(const tldr_model *in, tldr_product_factor f, const unsigned char *jm, unsigned char *pat)
{
    const int nz = tldr_model_nz(in);
    int zi = z_index(in, f);
    if (zi >= 0) {
        memset(pat, 0, (size_t)nz);
        pat[zi] = 1;
    } else {
        memcpy(pat, jm + (size_t)(in->nx + f.index) * nz, (size_t)nz);
    }
}

static void jac_mask(const tldr_model *m, unsigned char *mask)
{
    const product_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny_in = tldr_model_ny(in);
    in->ops->jac_mask(in, mask);
    unsigned char *pa = d->hm, *pb = d->hm + nz; /* hm is scratch here (jac_mask is called once, at build) */
    for (int k = 0; k < d->n; k++) {
        factor_pattern(in, d->defs[k].a, mask, pa);
        factor_pattern(in, d->defs[k].b, mask, pb);
        for (int j = 0; j < nz; j++) mask[(size_t)(ny_in + k) * nz + j] = pa[j] || pb[j];
    }
}

static void hess_mask(const tldr_model *m, unsigned char *mask)
{
    const product_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in);
    in->ops->hess_mask(in, mask); /* covers the factors' own second derivatives */
    in->ops->jac_mask(in, d->jm);
    unsigned char *pa = d->hm, *pb = d->hm + nz;
    for (int k = 0; k < d->n; k++) {
        factor_pattern(in, d->defs[k].a, d->jm, pa);
        factor_pattern(in, d->defs[k].b, d->jm, pb);
        const int pos = d->defs[k].positive_delta > 0;
        for (int i = 0; i < nz; i++)
            for (int j = 0; j < nz; j++)
                if ((pa[i] && pb[j]) || (pb[i] && pa[j]) || (pos && (pa[i] || pb[i]) && (pa[j] || pb[j])))
                    mask[(size_t)i * nz + j] = 1;
    }
}

static void free_data(tldr_model *m)
{
    product_data *d = m->data;
    if (!d) return;
    free(d->defs); free(d->y); free(d->J); free(d->w); free(d->jm); free(d->hm);
    free(d);
}

static const tldr_model_ops product_ops = {
    .name = "product-outputs",
    .var_info = var_info,
    .eval = eval,
    .jac = jac,
    .hess = hess,
    .jac_mask = jac_mask,
    .hess_mask = hess_mask,
    .free_data = free_data,
};

static int factor_ok(const tldr_model *in, tldr_product_factor f)
{
    int n = f.kind == TLDR_VAR_STATE ? in->nx : f.kind == TLDR_VAR_CONTROL ? in->nu : in->nc;
    return f.index >= 0 && f.index < n;
}

tldr_status tldr_product_model_create(tldr_model *out, const tldr_model *inner, const tldr_product_def *defs, int n,
                                      tldr_error *err)
{
    memset(out, 0, sizeof *out);
    if (n < 0) return tldr_error_set(err, TLDR_ERR_INVALID, "product outputs: negative count %d", n);
    for (int k = 0; k < n; k++)
        if (!factor_ok(inner, defs[k].a) || !factor_ok(inner, defs[k].b))
            return tldr_error_set(err, TLDR_ERR_INVALID, "product outputs: product %d ('%s') has a factor out of range",
                                  k, defs[k].name);
    const int nz = tldr_model_nz(inner), ny_in = tldr_model_ny(inner);
    product_data *d = calloc(1, sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "product outputs: out of memory");
    d->inner = inner;
    d->n = n;
    d->defs = malloc(sizeof *d->defs * (size_t)(n + 1));
    d->y = malloc(sizeof(double) * (size_t)ny_in);
    d->J = malloc(sizeof(double) * (size_t)ny_in * (size_t)nz);
    d->w = malloc(sizeof(double) * (size_t)(3 * nz + ny_in));
    d->jm = malloc((size_t)ny_in * (size_t)nz + 1);
    d->hm = malloc(2 * (size_t)nz + 1);
    out->data = d;
    out->ops = &product_ops;
    if (!d->defs || !d->y || !d->J || !d->w || !d->jm || !d->hm) {
        tldr_model_destroy(out);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "product outputs: out of memory");
    }
    if (n) memcpy(d->defs, defs, sizeof *defs * (size_t)n);
    out->nx = inner->nx;
    out->nu = inner->nu;
    out->nc = inner->nc + n;
    return TLDR_OK;
}
