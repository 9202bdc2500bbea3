/* The clock wrapper (clock_state.h). */
#include "model/clock_state.h"

#include <stdlib.h>
#include <string.h>

typedef struct clock_data {
    const tldr_model *inner;
    double *J, *H, *w; /* inner Jacobian, Hessian and weights */
    unsigned char *mask;
} clock_data;

/* Index in the wrapper's z = (x, clock, u) of the inner z index j. */
static int clock_col(const tldr_model *in, int j) { return j < in->nx ? j : j + 1; }

static tldr_var_info clock_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const tldr_model *in = ((const clock_data *)m->data)->inner;
    if (kind == TLDR_VAR_STATE && i == in->nx) return (tldr_var_info){"clock", "s"};
    return in->ops->var_info(in, kind, i);
}

static tldr_status clock_eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    const tldr_model *in = ((const clock_data *)m->data)->inner;
    tldr_status st = in->ops->eval(in, x, u, y, err); /* the inner model reads x[0..nx) only */
    if (st != TLDR_OK) return st;
    memmove(y + in->nx + 1, y + in->nx, sizeof(double) * (size_t)in->nc);
    y[in->nx] = 1.0;
    return TLDR_OK;
}

static tldr_status clock_jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    const clock_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    tldr_status st = in->ops->jac(in, x, u, d->J, err);
    if (st != TLDR_OK) return st;
    memset(J, 0, sizeof(double) * (size_t)(ny + 1) * (size_t)(nz + 1));
    for (int r = 0; r < ny; r++)
        for (int j = 0; j < nz; j++) J[(size_t)clock_col(in, r) * (nz + 1) + clock_col(in, j)] = d->J[(size_t)r * nz + j];
    return TLDR_OK;
}

static tldr_status clock_hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                              tldr_error *err)
{
    const clock_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    for (int r = 0; r < ny; r++) d->w[r] = w[clock_col(in, r)]; /* the clock row is linear: its weight drops */
    tldr_status st = in->ops->hess(in, x, u, d->w, d->H, err);
    if (st != TLDR_OK) return st;
    memset(H, 0, sizeof(double) * (size_t)(nz + 1) * (size_t)(nz + 1));
    for (int i = 0; i < nz; i++)
        for (int j = 0; j < nz; j++) H[(size_t)clock_col(in, i) * (nz + 1) + clock_col(in, j)] = d->H[(size_t)i * nz + j];
    return TLDR_OK;
}

static void clock_jac_mask(const tldr_model *m, unsigned char *mask)
{
    const clock_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    in->ops->jac_mask(in, d->mask);
    memset(mask, 0, (size_t)(ny + 1) * (size_t)(nz + 1));
    for (int r = 0; r < ny; r++)
        for (int j = 0; j < nz; j++) mask[(size_t)clock_col(in, r) * (nz + 1) + clock_col(in, j)] = d->mask[(size_t)r * nz + j];
}

static void clock_hess_mask(const tldr_model *m, unsigned char *mask)
{
    const clock_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in);
    in->ops->hess_mask(in, d->mask);
    memset(mask, 0, (size_t)(nz + 1) * (size_t)(nz + 1));
    for (int i = 0; i < nz; i++)
        for (int j = 0; j < nz; j++) mask[(size_t)clock_col(in, i) * (nz + 1) + clock_col(in, j)] = d->mask[(size_t)i * nz + j];
}

static void clock_free(tldr_model *m)
{
    clock_data *d = m->data;
    if (!d) return;
    free(d->J);
    free(d->H);
    free(d->w);
    free(d->mask);
    free(d);
}

static const tldr_model_ops clock_ops = {
    .name = "clock",
    .var_info = clock_info,
    .eval = clock_eval,
    .jac = clock_jac,
    .hess = clock_hess,
    .jac_mask = clock_jac_mask,
    .hess_mask = clock_hess_mask,
    .free_data = clock_free,
};

tldr_status tldr_clock_model_create(tldr_model *out, const tldr_model *inner, tldr_error *err)
{
    const size_t nz = (size_t)tldr_model_nz(inner), ny = (size_t)tldr_model_ny(inner);
    clock_data *d = calloc(1, sizeof *d);
    if (d) {
        d->inner = inner;
        d->J = malloc(sizeof(double) * ny * nz);
        d->H = malloc(sizeof(double) * nz * nz);
        d->w = malloc(sizeof(double) * ny);
        d->mask = malloc(ny * nz > nz * nz ? ny * nz : nz * nz);
    }
    if (!d || !d->J || !d->H || !d->w || !d->mask) {
        tldr_model tmp = {&clock_ops, d, 0, 0, 0};
        clock_free(&tmp);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "clock model: out of memory (nz = %zu, ny = %zu)", nz, ny);
    }
    *out = (tldr_model){&clock_ops, d, inner->nx + 1, inner->nu, inner->nc};
    return TLDR_OK;
}
