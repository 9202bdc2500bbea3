#include "model/tip_approach.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/constants.h"
#include "model/jet.h"

#define NV TLDR_JET_NV /* local variables of a rod's outputs: (theta, theta_dot, l_i, ldot_i, lambda_i) */
#define NOUT 4 /* outputs per rod: vn, land, clear, hover */

typedef struct approach_data {
    const tldr_model *inner;
    int K, edge;
    double r, phase, h, phi0, theta_e, tau, v_touch, hover_force, clearance;
    char names[NOUT * TLDR_CONSISTENT_MAX_RODS][24];
} approach_data;

/* hover_i = (1 - exp(-l_i / l_s)) exp(-(gap_i / g_h)^2) exp(-lambda_i / hover_force). The gap enters squared so the
 * output stays below 1 at the infeasible iterates where gap_i < 0; l_i and lambda_i are >= 0 by their bounds. */
static tldr_jet hover(const approach_data *d, const double *x, const double *u, int i, const tldr_jet *gap)
{
    tldr_jet a = {0}, b = {0}, c = {0};
    const double e = exp(-x[tldr_consistent_ix_l(d->K, i)] / TLDR_TIP_CLEAR_LENGTH_M);
    a.v = 1.0 - e;
    a.g[2] = e / TLDR_TIP_CLEAR_LENGTH_M;
    a.H[2][2] = -e / (TLDR_TIP_CLEAR_LENGTH_M * TLDR_TIP_CLEAR_LENGTH_M);
    const double gc2 = TLDR_HOVER_GAP_M * TLDR_HOVER_GAP_M;
    b.v = exp(-gap->v * gap->v / gc2);
    for (int p = 0; p < NV; p++) {
        const double qp = 2.0 * gap->v * gap->g[p] / gc2;
        b.g[p] = -b.v * qp;
        for (int q = 0; q < NV; q++) {
            const double qq = 2.0 * gap->v * gap->g[q] / gc2;
            b.H[p][q] = b.v * (qp * qq - 2.0 * (gap->g[p] * gap->g[q] + gap->v * gap->H[p][q]) / gc2);
        }
    }
    c.v = exp(-u[tldr_consistent_iu_lambda(d->K, i)] / d->hover_force);
    c.g[4] = -c.v / d->hover_force;
    c.H[4][4] = c.v / (d->hover_force * d->hover_force);
    const tldr_jet ab = tldr_jet_mul(&a, &b);
    return tldr_jet_mul(&ab, &c);
}

/* gap_i and its rate d gap_i / dt as jets. */
static void gap_jets(const approach_data *d, const double *x, int i, tldr_jet *gap, tldr_jet *rate)
{
    const double th = x[0], thd = x[1], l = x[tldr_consistent_ix_l(d->K, i)], ld = x[tldr_consistent_ix_ldot(d->K, i)];
    const double z = th + d->phase + TLDR_TWO_PI * i / d->K, s = sin(z), c = cos(z), rho = d->r + l;
    memset(gap, 0, sizeof *gap);
    memset(rate, 0, sizeof *rate);
    /* the rod's part: -(r + l) cos zeta and its rate (r + l) sin zeta theta_dot - ldot cos zeta */
    gap->v = -rho * c;
    gap->g[0] = rho * s; gap->g[2] = -c;
    gap->H[0][0] = rho * c; gap->H[0][2] = gap->H[2][0] = s;
    rate->v = rho * s * thd - ld * c;
    rate->g[0] = rho * c * thd + ld * s; rate->g[1] = rho * s; rate->g[2] = s * thd; rate->g[3] = -c;
    rate->H[0][0] = -rho * s * thd + ld * c;
    rate->H[0][1] = rate->H[1][0] = rho * c;
    rate->H[0][2] = rate->H[2][0] = c * thd;
    rate->H[0][3] = rate->H[3][0] = s;
    rate->H[1][2] = rate->H[2][1] = s;
    /* the centre's height: r (rolling), h + r cos phi with phi = phi0 - (theta - theta_e) (on the edge) */
    if (!d->edge) {
        gap->v += d->r;
        return;
    }
    const double phi = d->phi0 - (th - d->theta_e), sp = sin(phi), cp = cos(phi);
    gap->v += d->h + d->r * cp;
    gap->g[0] += d->r * sp;
    gap->H[0][0] += -d->r * cp;
    rate->v += d->r * sp * thd;
    rate->g[0] += -d->r * cp * thd;
    rate->g[1] += d->r * sp;
    rate->H[0][0] += -d->r * sp * thd;
    rate->H[0][1] += -d->r * cp;
    rate->H[1][0] += -d->r * cp;
}

/* Output k (0: vn_i, 1: land_i, 2: clear_i, 3: hover_i) of rod i as a jet. */
static tldr_jet output(const approach_data *d, const double *x, const double *u, int i, int k)
{
    tldr_jet gap, rate;
    gap_jets(d, x, i, &gap, &rate);
    if (k == 0) return rate;
    if (k == 3) return hover(d, x, u, i, &gap);
    if (k == 2) { /* clear_i = gap_i - g_c (1 - exp(-l_i / l_s)) */
        const double e = exp(-x[tldr_consistent_ix_l(d->K, i)] / TLDR_TIP_CLEAR_LENGTH_M);
        gap.v -= d->clearance * (1 - e);
        gap.g[2] -= d->clearance * e / TLDR_TIP_CLEAR_LENGTH_M;
        gap.H[2][2] += d->clearance * e / (TLDR_TIP_CLEAR_LENGTH_M * TLDR_TIP_CLEAR_LENGTH_M);
        return gap;
    }
    tldr_jet o = rate;
    o.v += d->v_touch + gap.v / d->tau;
    for (int a = 0; a < NV; a++) {
        o.g[a] += gap.g[a] / d->tau;
        for (int b = 0; b < NV; b++) o.H[a][b] += gap.H[a][b] / d->tau;
    }
    return o;
}

/* Column in z of rod i's local variable a. */
static int column(const approach_data *d, int i, int a)
{
    return a < 2    ? a
         : a == 2 ? tldr_consistent_ix_l(d->K, i)
         : a == 3 ? tldr_consistent_ix_ldot(d->K, i)
                  : d->inner->nx + tldr_consistent_iu_lambda(d->K, i);
}

static tldr_var_info var_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const approach_data *d = m->data;
    const tldr_model *in = d->inner;
    if (kind == TLDR_VAR_OUTPUT && i >= in->nc)
        return (tldr_var_info){d->names[i - in->nc], i - in->nc < 2 * d->K ? "m/s" : i - in->nc < 3 * d->K ? "m" : "1"};
    return in->ops->var_info(in, kind, i);
}

static tldr_status eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    const approach_data *d = m->data;
    const tldr_model *in = d->inner;
    tldr_status st = in->ops->eval(in, x, u, y, err);
    if (st != TLDR_OK) return st;
    const int ny = tldr_model_ny(in);
    for (int i = 0; i < d->K; i++)
        for (int k = 0; k < NOUT; k++) y[ny + k * d->K + i] = output(d, x, u, i, k).v;
    return TLDR_OK;
}

static tldr_status jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    const approach_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    tldr_status st = in->ops->jac(in, x, u, J, err);
    if (st != TLDR_OK) return st;
    for (int i = 0; i < d->K; i++)
        for (int k = 0; k < NOUT; k++) {
            double *row = J + (size_t)(ny + k * d->K + i) * nz;
            memset(row, 0, sizeof(double) * (size_t)nz);
            const tldr_jet o = output(d, x, u, i, k);
            for (int a = 0; a < NV; a++) row[column(d, i, a)] = o.g[a];
        }
    return TLDR_OK;
}

static tldr_status hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                        tldr_error *err)
{
    const approach_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    tldr_status st = in->ops->hess(in, x, u, w, H, err); /* reads the first ny weights only */
    if (st != TLDR_OK) return st;
    for (int i = 0; i < d->K; i++)
        for (int k = 0; k < NOUT; k++) {
            const double wi = w[ny + k * d->K + i];
            if (wi == 0) continue;
            const tldr_jet o = output(d, x, u, i, k);
            for (int a = 0; a < NV; a++)
                for (int b = 0; b < NV; b++) H[(size_t)column(d, i, a) * nz + column(d, i, b)] += wi * o.H[a][b];
        }
    return TLDR_OK;
}

static void jac_mask(const tldr_model *m, unsigned char *mask)
{
    const approach_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    in->ops->jac_mask(in, mask);
    for (int i = 0; i < d->K; i++)
        for (int k = 0; k < NOUT; k++) {
            unsigned char *row = mask + (size_t)(ny + k * d->K + i) * nz;
            memset(row, 0, (size_t)nz);
            for (int a = 0; a < (k == 3 ? NV : 4); a++) row[column(d, i, a)] = 1; /* lambda_i: hover_i only */
        }
}

static void hess_mask(const tldr_model *m, unsigned char *mask)
{
    const approach_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in);
    in->ops->hess_mask(in, mask);
    /* (theta, theta_dot, l_i, ldot_i, lambda_i) pairs that a rate or gap couples; theta_dot-theta_dot,
     * theta_dot-ldot, l-ldot and ldot-ldot are zero; l-l is the clearance's and the hover's, the lambda pairs the
     * hover's (it is a function of theta, l_i and lambda_i) */
    static const int pa[9][2] = {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {1, 2}, {2, 2}, {0, 4}, {2, 4}, {4, 4}};
    for (int i = 0; i < d->K; i++)
        for (int e = 0; e < 9; e++) {
            const int a = column(d, i, pa[e][0]), b = column(d, i, pa[e][1]);
            mask[(size_t)a * nz + b] = mask[(size_t)b * nz + a] = 1;
        }
}

static void free_data(tldr_model *m) { free(m->data); }

static const tldr_model_ops approach_ops = {
    .name = "tip-approach",
    .var_info = var_info,
    .eval = eval,
    .jac = jac,
    .hess = hess,
    .jac_mask = jac_mask,
    .hess_mask = hess_mask,
    .free_data = free_data,
};

tldr_status tldr_tip_approach_create(tldr_model *out, const tldr_model *inner, const tldr_consistent_params *p,
                                     tldr_support_mode mode, double tau_land_s, double v_touch_mps,
                                     double hover_force_N, double clearance_m, tldr_error *err)
{
    memset(out, 0, sizeof *out);
    if (mode != TLDR_SUPPORT_ROLL && mode != TLDR_SUPPORT_EDGE)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tip approach: mode must be R or E (got %d)", (int)mode);
    if (!(tau_land_s > 0) || !(v_touch_mps >= 0) || !(hover_force_N > 0) || !(clearance_m >= 0))
        return tldr_error_set(err, TLDR_ERR_INVALID, "tip approach: tau_land must be > 0 s, v_touch >= 0 m/s, "
                              "hover_force > 0 N and clearance >= 0 m (got %g s, %g m/s, %g N, %g m)", tau_land_s,
                              v_touch_mps, hover_force_N, clearance_m);
    if (p->K < 1 || p->K > TLDR_CONSISTENT_MAX_RODS || inner->nx < 2 + 2 * p->K || inner->nu < 2 * p->K)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tip approach: %d rods do not fit a model with %d states and "
                              "%d controls", p->K, inner->nx, inner->nu);
    approach_data *d = calloc(1, sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "tip approach: out of memory");
    *d = (approach_data){inner, p->K, mode == TLDR_SUPPORT_EDGE, p->r, p->phase, p->h, tldr_consistent_edge_phi0(p),
                         tldr_consistent_edge_theta(p), tau_land_s, v_touch_mps, hover_force_N, clearance_m, {{0}}};
    for (int i = 0; i < p->K; i++) {
        snprintf(d->names[i], sizeof d->names[i], "vn_%d", i);
        snprintf(d->names[p->K + i], sizeof d->names[p->K + i], "land_%d", i);
        snprintf(d->names[2 * p->K + i], sizeof d->names[2 * p->K + i], "clear_%d", i);
        snprintf(d->names[3 * p->K + i], sizeof d->names[3 * p->K + i], "hover_%d", i);
    }
    out->ops = &approach_ops;
    out->data = d;
    out->nx = inner->nx;
    out->nu = inner->nu;
    out->nc = inner->nc + NOUT * p->K;
    return TLDR_OK;
}
