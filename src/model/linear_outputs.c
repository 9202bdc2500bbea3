#include "model/linear_outputs.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct linear_data {
    const tldr_model *inner;
    int n;
    char name[TLDR_LINEAR_MAX_OUTPUTS][48], unit[TLDR_LINEAR_MAX_OUTPUTS][24];
    double *a; /* n x nz */
} linear_data;

static tldr_var_info var_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const linear_data *d = m->data;
    if (kind == TLDR_VAR_OUTPUT && i >= d->inner->nc) return (tldr_var_info){d->name[i - d->inner->nc], d->unit[i - d->inner->nc]};
    return d->inner->ops->var_info(d->inner, kind, i);
}

static tldr_status eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    const linear_data *d = m->data;
    const tldr_model *in = d->inner;
    tldr_status st = in->ops->eval(in, x, u, y, err);
    if (st != TLDR_OK) return st;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    for (int k = 0; k < d->n; k++) {
        const double *a = d->a + (size_t)k * nz;
        double v = 0;
        for (int j = 0; j < in->nx; j++) v += a[j] * x[j];
        for (int j = 0; j < in->nu; j++) v += a[in->nx + j] * u[j];
        y[ny + k] = v;
    }
    return TLDR_OK;
}

static tldr_status jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    const linear_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    tldr_status st = in->ops->jac(in, x, u, J, err);
    if (st != TLDR_OK) return st;
    memcpy(J + (size_t)ny * nz, d->a, sizeof(double) * (size_t)d->n * nz);
    return TLDR_OK;
}

static tldr_status hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                        tldr_error *err)
{
    const linear_data *d = m->data;
    return d->inner->ops->hess(d->inner, x, u, w, H, err); /* the linear rows add nothing; the inner model reads its
                                                             * own weights only */
}

static void jac_mask(const tldr_model *m, unsigned char *mask)
{
    const linear_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    in->ops->jac_mask(in, mask);
    for (int k = 0; k < d->n; k++)
        for (int j = 0; j < nz; j++) mask[(size_t)(ny + k) * nz + j] = d->a[(size_t)k * nz + j] != 0;
}

static void hess_mask(const tldr_model *m, unsigned char *mask)
{
    const linear_data *d = m->data;
    d->inner->ops->hess_mask(d->inner, mask);
}

static void free_data(tldr_model *m)
{
    linear_data *d = m->data;
    if (d) free(d->a);
    free(d);
}

static const tldr_model_ops linear_ops = {
    .name = "linear-outputs",
    .var_info = var_info,
    .eval = eval,
    .jac = jac,
    .hess = hess,
    .jac_mask = jac_mask,
    .hess_mask = hess_mask,
    .free_data = free_data,
};

tldr_status tldr_linear_outputs_create(tldr_model *out, const tldr_model *inner, const tldr_linear_output *defs, int n,
                                       tldr_error *err)
{
    memset(out, 0, sizeof *out);
    if (n < 1 || n > TLDR_LINEAR_MAX_OUTPUTS)
        return tldr_error_set(err, TLDR_ERR_INVALID, "linear outputs: %d outputs (1..%d)", n, TLDR_LINEAR_MAX_OUTPUTS);
    const int nz = tldr_model_nz(inner);
    linear_data *d = calloc(1, sizeof *d);
    if (d) d->a = malloc(sizeof(double) * (size_t)n * nz);
    if (!d || !d->a) {
        free(d);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "linear outputs: out of memory");
    }
    d->inner = inner;
    d->n = n;
    for (int k = 0; k < n; k++) {
        snprintf(d->name[k], sizeof d->name[k], "%s", defs[k].name);
        snprintf(d->unit[k], sizeof d->unit[k], "%s", defs[k].unit);
        memcpy(d->a + (size_t)k * nz, defs[k].coeff, sizeof(double) * (size_t)nz);
    }
    *out = (tldr_model){&linear_ops, d, inner->nx, inner->nu, inner->nc + n};
    return TLDR_OK;
}
