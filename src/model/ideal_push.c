#include "model/ideal_push.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { NX = 2, NU = 1, NC = 1, NZ = NX + NU, NY = NX + NC };

typedef struct ideal_push_data {
    tldr_ideal_push_params p;
    double inv_meff; /* 1 / (M + I/r^2) [1/kg] */
} ideal_push_data;

double tldr_ideal_push_effective_mass(const tldr_ideal_push_params *p)
{
    return p->mass_kg + p->inertia_kgm2 / (p->radius_m * p->radius_m);
}

static tldr_var_info var_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    (void)m;
    static const tldr_var_info states[NX] = {{"x", "m"}, {"v", "m/s"}};
    static const tldr_var_info controls[NU] = {{"F", "N"}};
    static const tldr_var_info outputs[NC] = {{"theta", "rad"}};
    return kind == TLDR_VAR_STATE ? states[i] : kind == TLDR_VAR_CONTROL ? controls[i] : outputs[i];
}

static tldr_status eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    (void)err;
    const ideal_push_data *d = m->data;
    y[0] = x[1];
    y[1] = u[0] * d->inv_meff;
    y[2] = x[0] / d->p.radius_m;
    return TLDR_OK;
}

static tldr_status jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    (void)x; (void)u; (void)err;
    const ideal_push_data *d = m->data;
    memset(J, 0, sizeof(double) * NY * NZ);
    J[0 * NZ + 1] = 1.0;
    J[1 * NZ + 2] = d->inv_meff;
    J[2 * NZ + 0] = 1.0 / d->p.radius_m;
    return TLDR_OK;
}

static tldr_status hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                        tldr_error *err)
{
    (void)m; (void)x; (void)u; (void)w; (void)err;
    memset(H, 0, sizeof(double) * NZ * NZ); /* every output is linear in (x, u) */
    return TLDR_OK;
}

static void jac_mask(const tldr_model *m, unsigned char *mask)
{
    (void)m;
    memset(mask, 0, NY * NZ);
    mask[0 * NZ + 1] = mask[1 * NZ + 2] = mask[2 * NZ + 0] = 1;
}

static void hess_mask(const tldr_model *m, unsigned char *mask)
{
    (void)m;
    memset(mask, 0, NZ * NZ);
}

static void free_data(tldr_model *m) { free(m->data); }

static const tldr_model_ops ideal_push_ops = {
    .name = "ideal-push",
    .var_info = var_info,
    .eval = eval,
    .jac = jac,
    .hess = hess,
    .jac_mask = jac_mask,
    .hess_mask = hess_mask,
    .free_data = free_data,
};

tldr_status tldr_ideal_push_create(tldr_model *m, const tldr_ideal_push_params *p, tldr_error *err)
{
    memset(m, 0, sizeof *m);
    if (!(p->radius_m > 0) || !isfinite(p->radius_m))
        return tldr_error_set(err, TLDR_ERR_INVALID, "ideal-push: radius must be > 0 m (got %g)", p->radius_m);
    if (!(p->mass_kg > 0) || !isfinite(p->mass_kg))
        return tldr_error_set(err, TLDR_ERR_INVALID, "ideal-push: mass must be > 0 kg (got %g)", p->mass_kg);
    if (!(p->inertia_kgm2 > 0) || !isfinite(p->inertia_kgm2))
        return tldr_error_set(err, TLDR_ERR_INVALID, "ideal-push: inertia must be > 0 kg m^2 (got %g)",
                              p->inertia_kgm2);
    ideal_push_data *d = malloc(sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "ideal-push: out of memory");
    d->p = *p;
    d->inv_meff = 1.0 / tldr_ideal_push_effective_mass(p);
    m->ops = &ideal_push_ops;
    m->data = d;
    m->nx = NX;
    m->nu = NU;
    m->nc = NC;
    return TLDR_OK;
}
