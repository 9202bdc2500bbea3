#include "model/step_clearance.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/constants.h"

typedef struct clear_data {
    const tldr_model *inner;
    int K, edge;
    double r, phase, x0, x_e, h, phi0, theta_e, delta;
    char names[TLDR_CONSISTENT_MAX_RODS][24];
} clear_data;

double tldr_step_clearance_of(double tx, double ty, double l, double x_e, double h, double delta)
{
    const double a = x_e - tx, b = ty - h;
    return a + b + sqrt((a - b) * (a - b) + delta * delta) - delta * (1.0 - exp(-l / TLDR_STEP_CLEAR_EXTENDED_M));
}

/* Rod i's tip and its derivatives in (theta, l_i): value v, gradient g = (d/dtheta, d/dl), Hessian
 * H = (tt, tl, ll) for both coordinates. */
typedef struct tip_jet {
    double x, y, gx[2], gy[2], hx[3], hy[3];
} tip_jet;

static tip_jet tip(const clear_data *d, double theta, double l, int i)
{
    double cx, cy, cx1, cy1, cx2, cy2;
    if (d->edge) { /* phi = phi0 - (theta - theta_e), dphi/dtheta = -1 */
        const double phi = d->phi0 - (theta - d->theta_e);
        cx = d->x_e - d->r * sin(phi); cx1 = d->r * cos(phi); cx2 = d->r * sin(phi);
        cy = d->h + d->r * cos(phi);   cy1 = d->r * sin(phi); cy2 = -d->r * cos(phi);
    } else {
        cx = d->x0 + d->r * theta; cx1 = d->r; cx2 = 0;
        cy = d->r; cy1 = 0; cy2 = 0;
    }
    const double z = theta + d->phase + TLDR_TWO_PI * i / d->K, rho = d->r + l, s = sin(z), c = cos(z);
    tip_jet t;
    t.x = cx - rho * s;
    t.y = cy - rho * c;
    t.gx[0] = cx1 - rho * c; t.gx[1] = -s;
    t.gy[0] = cy1 + rho * s; t.gy[1] = -c;
    t.hx[0] = cx2 + rho * s; t.hx[1] = -c; t.hx[2] = 0;
    t.hy[0] = cy2 + rho * c; t.hy[1] = s;  t.hy[2] = 0;
    return t;
}

/* Clearance of rod i: value, gradient (theta, l) and Hessian (tt, tl, ll). */
static double clearance(const clear_data *d, const double *x, int i, double g[2], double H[3])
{
    const double l = x[tldr_consistent_ix_l(d->K, i)];
    const tip_jet t = tip(d, x[0], l, i);
    const double a = d->x_e - t.x, b = t.y - d->h, dd = a - b, s = sqrt(dd * dd + d->delta * d->delta);
    const double q = dd / s, k = d->delta * d->delta / (s * s * s);
    for (int j = 0; j < 2; j++) {
        const double ga = -t.gx[j], gb = t.gy[j];
        g[j] = ga + gb + q * (ga - gb);
    }
    const double ga[2] = {-t.gx[0], -t.gx[1]}, gb[2] = {t.gy[0], t.gy[1]};
    const int pi[3] = {0, 0, 1}, pj[3] = {0, 1, 1};
    for (int e = 0; e < 3; e++) {
        const double ha = -t.hx[e], hb = t.hy[e];
        H[e] = ha + hb + q * (ha - hb) + k * (ga[pi[e]] - gb[pi[e]]) * (ga[pj[e]] - gb[pj[e]]);
    }
    /* the corner allowance's fade: - delta (1 - e^(-l/L)) */
    const double L = TLDR_STEP_CLEAR_EXTENDED_M, fade = d->delta * exp(-l / L);
    g[1] -= fade / L;
    H[2] += fade / (L * L);
    return a + b + s - (d->delta - fade);
}

static tldr_var_info var_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const clear_data *d = m->data;
    const tldr_model *in = d->inner;
    if (kind == TLDR_VAR_OUTPUT && i >= in->nc) return (tldr_var_info){d->names[i - in->nc], "m"};
    return in->ops->var_info(in, kind, i);
}

static tldr_status eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    const clear_data *d = m->data;
    const tldr_model *in = d->inner;
    tldr_status st = in->ops->eval(in, x, u, y, err);
    if (st != TLDR_OK) return st;
    double g[2], H[3];
    for (int i = 0; i < d->K; i++) y[tldr_model_ny(in) + i] = clearance(d, x, i, g, H);
    return TLDR_OK;
}

static tldr_status jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    const clear_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    tldr_status st = in->ops->jac(in, x, u, J, err);
    if (st != TLDR_OK) return st;
    double g[2], H[3];
    for (int i = 0; i < d->K; i++) {
        double *row = J + (size_t)(ny + i) * nz;
        memset(row, 0, sizeof(double) * (size_t)nz);
        clearance(d, x, i, g, H);
        row[0] = g[0];
        row[tldr_consistent_ix_l(d->K, i)] = g[1];
    }
    return TLDR_OK;
}

static tldr_status hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                        tldr_error *err)
{
    const clear_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    tldr_status st = in->ops->hess(in, x, u, w, H, err); /* reads the first ny weights only */
    if (st != TLDR_OK) return st;
    double g[2], h[3];
    for (int i = 0; i < d->K; i++) {
        const double wi = w[ny + i];
        if (wi == 0) continue;
        clearance(d, x, i, g, h);
        const int il = tldr_consistent_ix_l(d->K, i);
        H[0] += wi * h[0];
        H[il] += wi * h[1];
        H[(size_t)il * nz] += wi * h[1];
        H[(size_t)il * nz + il] += wi * h[2];
    }
    return TLDR_OK;
}

static void jac_mask(const tldr_model *m, unsigned char *mask)
{
    const clear_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    in->ops->jac_mask(in, mask);
    for (int i = 0; i < d->K; i++) {
        unsigned char *row = mask + (size_t)(ny + i) * nz;
        memset(row, 0, (size_t)nz);
        row[0] = row[tldr_consistent_ix_l(d->K, i)] = 1;
    }
}

static void hess_mask(const tldr_model *m, unsigned char *mask)
{
    const clear_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in);
    in->ops->hess_mask(in, mask);
    for (int i = 0; i < d->K; i++) {
        const int il = tldr_consistent_ix_l(d->K, i);
        mask[0] = mask[il] = mask[(size_t)il * nz] = mask[(size_t)il * nz + il] = 1;
    }
}

static void free_data(tldr_model *m) { free(m->data); }

static const tldr_model_ops clear_ops = {
    .name = "step-clearance",
    .var_info = var_info,
    .eval = eval,
    .jac = jac,
    .hess = hess,
    .jac_mask = jac_mask,
    .hess_mask = hess_mask,
    .free_data = free_data,
};

tldr_status tldr_step_clearance_create(tldr_model *out, const tldr_model *inner, const tldr_consistent_params *p,
                                       tldr_support_mode mode, double delta, tldr_error *err)
{
    memset(out, 0, sizeof *out);
    if (mode != TLDR_SUPPORT_ROLL && mode != TLDR_SUPPORT_EDGE)
        return tldr_error_set(err, TLDR_ERR_INVALID, "step clearance: mode must be R or E (got %d)", (int)mode);
    if (!(delta > 0)) return tldr_error_set(err, TLDR_ERR_INVALID, "step clearance: delta must be > 0 m (got %g)", delta);
    if (p->K < 1 || p->K > TLDR_CONSISTENT_MAX_RODS || inner->nx < 2 + 2 * p->K)
        return tldr_error_set(err, TLDR_ERR_INVALID, "step clearance: %d rods do not fit a model with %d states", p->K,
                              inner->nx);
    clear_data *d = calloc(1, sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "step clearance: out of memory");
    *d = (clear_data){inner, p->K, mode == TLDR_SUPPORT_EDGE, p->r, p->phase, p->x0, p->x_e, p->h,
                      tldr_consistent_edge_phi0(p), tldr_consistent_edge_theta(p), delta, {{0}}};
    for (int i = 0; i < p->K; i++) snprintf(d->names[i], sizeof d->names[i], "step_clear_%d", i);
    out->ops = &clear_ops;
    out->data = d;
    out->nx = inner->nx;
    out->nu = inner->nu;
    out->nc = inner->nc + p->K;
    return TLDR_OK;
}
