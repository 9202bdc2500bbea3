#include "model/step_clearance.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/constants.h"
#include "model/jet.h"

typedef struct clear_data {
    const tldr_model *inner;
    int K, edge;
    double r, phase, x0, x_e, h, phi0, theta_e, delta, tau, v_touch;
    char names[2 * TLDR_CONSISTENT_MAX_RODS][24]; /* step_clear_i, then step_land_i */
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

/* step_land_i = (1 - e^(-l_i/L)) d(step_clear_i)/dt + 2 v_touch + step_clear_i / tau as a jet in rod i's local
 * variables (theta, theta_dot, l_i, ldot_i): the clearance again, built from jets so that its rate's derivatives
 * come by composition. The clearance is about twice the distance to the step, hence 2 v_touch. */
static tldr_jet land_jet(const clear_data *d, const double *x, int i)
{
    const double L = TLDR_STEP_CLEAR_EXTENDED_M;
    const tldr_jet th = tldr_jet_var(x[0], 0), thd = tldr_jet_var(x[1], 1);
    const tldr_jet l = tldr_jet_var(x[tldr_consistent_ix_l(d->K, i)], 2);
    const tldr_jet ld = tldr_jet_var(x[tldr_consistent_ix_ldot(d->K, i)], 3);
    const double z = x[0] + d->phase + TLDR_TWO_PI * i / d->K;
    const tldr_jet sz = tldr_jet_apply(&th, sin(z), cos(z), -sin(z)), cz = tldr_jet_apply(&th, cos(z), -sin(z), -cos(z));
    tldr_jet cx, cy, cxd, cyd; /* the centre and its velocity */
    if (d->edge) { /* phi = phi0 - (theta - theta_e): C = (x_e - r sin phi, h + r cos phi), dC/dt = r (cos phi, sin phi) theta_dot */
        const double phi = d->phi0 - (x[0] - d->theta_e), sp = sin(phi), cp = cos(phi);
        const tldr_jet sphi = tldr_jet_apply(&th, sp, -cp, -sp), cphi = tldr_jet_apply(&th, cp, sp, -cp);
        cx = tldr_jet_lin(-d->r, &sphi, 0.0, &sphi);
        cx.v += d->x_e;
        cy = tldr_jet_lin(d->r, &cphi, 0.0, &cphi);
        cy.v += d->h;
        const tldr_jet a = tldr_jet_mul(&cphi, &thd), b = tldr_jet_mul(&sphi, &thd);
        cxd = tldr_jet_lin(d->r, &a, 0.0, &a);
        cyd = tldr_jet_lin(d->r, &b, 0.0, &b);
    } else { /* C = (x0 + r theta, r) */
        cx = tldr_jet_lin(d->r, &th, 0.0, &th);
        cx.v += d->x0;
        cy = tldr_jet_const(d->r);
        cxd = tldr_jet_lin(d->r, &thd, 0.0, &thd);
        cyd = tldr_jet_const(0.0);
    }
    tldr_jet rr = l; /* r + l */
    rr.v += d->r;
    /* tip = C - (r + l)(sin zeta, cos zeta); its velocity dC/dt - ldot (sin, cos) - (r + l)(cos, -sin) theta_dot */
    const tldr_jet rs = tldr_jet_mul(&rr, &sz), rc = tldr_jet_mul(&rr, &cz);
    const tldr_jet tx = tldr_jet_lin(1.0, &cx, -1.0, &rs), ty = tldr_jet_lin(1.0, &cy, -1.0, &rc);
    const tldr_jet ls = tldr_jet_mul(&ld, &sz), lc = tldr_jet_mul(&ld, &cz);
    const tldr_jet rct = tldr_jet_mul(&rc, &thd), rst = tldr_jet_mul(&rs, &thd);
    tldr_jet txd = tldr_jet_lin(1.0, &cxd, -1.0, &ls), tyd = tldr_jet_lin(1.0, &cyd, -1.0, &lc);
    txd = tldr_jet_lin(1.0, &txd, -1.0, &rct);
    tyd = tldr_jet_lin(1.0, &tyd, 1.0, &rst);
    /* a = x_e - tip_x, b = tip_y - h; s = a + b + S - delta (1 - e^(-l/L)), S = sqrt((a - b)^2 + delta^2) */
    tldr_jet a = tldr_jet_lin(-1.0, &tx, 0.0, &tx), b = ty;
    a.v += d->x_e;
    b.v -= d->h;
    const tldr_jet u = tldr_jet_lin(1.0, &a, -1.0, &b), ud = tldr_jet_lin(-1.0, &txd, -1.0, &tyd); /* d(a - b)/dt */
    const double S = sqrt(u.v * u.v + d->delta * d->delta), d2 = d->delta * d->delta;
    const tldr_jet Sj = tldr_jet_apply(&u, S, u.v / S, d2 / (S * S * S));
    const tldr_jet q = tldr_jet_apply(&u, u.v / S, d2 / (S * S * S), -3.0 * d2 * u.v / (S * S * S * S * S));
    const double e = exp(-l.v / L);
    const tldr_jet fade = tldr_jet_apply(&l, e, -e / L, e / (L * L)); /* e^(-l/L) */
    tldr_jet s = tldr_jet_lin(1.0, &a, 1.0, &b);
    s = tldr_jet_lin(1.0, &s, 1.0, &Sj);
    s = tldr_jet_lin(1.0, &s, d->delta, &fade);
    s.v -= d->delta;
    /* ds/dt = da/dt + db/dt + q d(a - b)/dt + delta e^(-l/L) (-ldot / L) */
    const tldr_jet qud = tldr_jet_mul(&q, &ud), fl = tldr_jet_mul(&fade, &ld);
    tldr_jet sd = tldr_jet_lin(-1.0, &txd, 1.0, &tyd);
    sd = tldr_jet_lin(1.0, &sd, 1.0, &qud);
    sd = tldr_jet_lin(1.0, &sd, -d->delta / L, &fl);
    /* (1 - e^(-l/L)) ds/dt: a retracted rod's tip is the shell, which meets the edge at the impact */
    tldr_jet gate = tldr_jet_lin(-1.0, &fade, 0.0, &fade);
    gate.v += 1.0;
    tldr_jet o = tldr_jet_mul(&gate, &sd);
    o = tldr_jet_lin(1.0, &o, 1.0 / d->tau, &s);
    o.v += 2.0 * d->v_touch;
    return o;
}

/* step_land_i's value and gradient in (theta, theta_dot, l_i, ldot_i) from the clearance's own gradient g and
 * Hessian H in (theta, l_i), whose rate is g . (theta_dot, ldot_i): what eval and jac need, without the jets'
 * Hessians (hess differentiates land_jet; tests/model/test_step_clearance.c checks it against differences of jac). */
static double land_value(const clear_data *d, const double *x, int i, double s, const double g[2], const double H[3],
                         double grad[4])
{
    const double thd = x[1], ld = x[tldr_consistent_ix_ldot(d->K, i)];
    const double e = exp(-x[tldr_consistent_ix_l(d->K, i)] / TLDR_STEP_CLEAR_EXTENDED_M), gate = 1.0 - e;
    const double rate = g[0] * thd + g[1] * ld;
    grad[0] = gate * (H[0] * thd + H[1] * ld) + g[0] / d->tau;
    grad[1] = gate * g[0];
    grad[2] = e / TLDR_STEP_CLEAR_EXTENDED_M * rate + gate * (H[1] * thd + H[2] * ld) + g[1] / d->tau;
    grad[3] = gate * g[1];
    return gate * rate + 2.0 * d->v_touch + s / d->tau;
}

/* Column in z of rod i's local variable a (theta, theta_dot, l_i, ldot_i). */
static int column(const clear_data *d, int i, int a)
{
    return a < 2 ? a : a == 2 ? tldr_consistent_ix_l(d->K, i) : tldr_consistent_ix_ldot(d->K, i);
}

static tldr_var_info var_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const clear_data *d = m->data;
    const tldr_model *in = d->inner;
    if (kind == TLDR_VAR_OUTPUT && i >= in->nc)
        return (tldr_var_info){d->names[i - in->nc], i - in->nc < d->K ? "m" : "m/s"};
    return in->ops->var_info(in, kind, i);
}

static tldr_status eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    const clear_data *d = m->data;
    const tldr_model *in = d->inner;
    tldr_status st = in->ops->eval(in, x, u, y, err);
    if (st != TLDR_OK) return st;
    double g[2], H[3], grad[4];
    for (int i = 0; i < d->K; i++) {
        const double c = clearance(d, x, i, g, H);
        y[tldr_model_ny(in) + i] = c;
        y[tldr_model_ny(in) + d->K + i] = land_value(d, x, i, c, g, H, grad);
    }
    return TLDR_OK;
}

static tldr_status jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    const clear_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    tldr_status st = in->ops->jac(in, x, u, J, err);
    if (st != TLDR_OK) return st;
    double g[2], H[3], grad[4];
    for (int i = 0; i < d->K; i++) {
        double *row = J + (size_t)(ny + i) * nz;
        memset(row, 0, sizeof(double) * (size_t)nz);
        const double c = clearance(d, x, i, g, H);
        row[0] = g[0];
        row[tldr_consistent_ix_l(d->K, i)] = g[1];
        row = J + (size_t)(ny + d->K + i) * nz;
        memset(row, 0, sizeof(double) * (size_t)nz);
        land_value(d, x, i, c, g, H, grad);
        for (int a = 0; a < 4; a++) row[column(d, i, a)] = grad[a];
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
        const double wi = w[ny + i], wl = w[ny + d->K + i];
        if (wi != 0) {
            clearance(d, x, i, g, h);
            const int il = tldr_consistent_ix_l(d->K, i);
            H[0] += wi * h[0];
            H[il] += wi * h[1];
            H[(size_t)il * nz] += wi * h[1];
            H[(size_t)il * nz + il] += wi * h[2];
        }
        if (wl != 0) {
            const tldr_jet o = land_jet(d, x, i);
            for (int a = 0; a < 4; a++) /* symmetrised: the product rule sums its terms in either order */
                for (int b = 0; b < 4; b++)
                    H[(size_t)column(d, i, a) * nz + column(d, i, b)] += wl * 0.5 * (o.H[a][b] + o.H[b][a]);
        }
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
        row = mask + (size_t)(ny + d->K + i) * nz;
        memset(row, 0, (size_t)nz);
        for (int a = 0; a < 4; a++) row[column(d, i, a)] = 1;
    }
}

static void hess_mask(const tldr_model *m, unsigned char *mask)
{
    const clear_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in);
    in->ops->hess_mask(in, mask);
    /* the clearance couples (theta, l_i); its rate is linear in theta_dot and ldot_i, so theta_dot-theta_dot,
     * theta_dot-ldot and ldot-ldot stay zero */
    static const int pa[7][2] = {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {1, 2}, {2, 2}, {2, 3}};
    for (int i = 0; i < d->K; i++)
        for (int e = 0; e < 7; e++) {
            const int a = column(d, i, pa[e][0]), b = column(d, i, pa[e][1]);
            mask[(size_t)a * nz + b] = mask[(size_t)b * nz + a] = 1;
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
                                       tldr_support_mode mode, double delta, double tau_land_s, double v_touch_mps,
                                       tldr_error *err)
{
    memset(out, 0, sizeof *out);
    if (mode != TLDR_SUPPORT_ROLL && mode != TLDR_SUPPORT_EDGE)
        return tldr_error_set(err, TLDR_ERR_INVALID, "step clearance: mode must be R or E (got %d)", (int)mode);
    if (!(delta > 0) || !(tau_land_s > 0) || !(v_touch_mps >= 0))
        return tldr_error_set(err, TLDR_ERR_INVALID, "step clearance: delta must be > 0 m, tau_land > 0 s and v_touch "
                              ">= 0 m/s (got %g m, %g s, %g m/s)", delta, tau_land_s, v_touch_mps);
    if (p->K < 1 || p->K > TLDR_CONSISTENT_MAX_RODS || inner->nx < 2 + 2 * p->K)
        return tldr_error_set(err, TLDR_ERR_INVALID, "step clearance: %d rods do not fit a model with %d states", p->K,
                              inner->nx);
    clear_data *d = calloc(1, sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "step clearance: out of memory");
    *d = (clear_data){inner, p->K, mode == TLDR_SUPPORT_EDGE, p->r, p->phase, p->x0, p->x_e, p->h,
                      tldr_consistent_edge_phi0(p), tldr_consistent_edge_theta(p), delta, tau_land_s, v_touch_mps, {{0}}};
    for (int i = 0; i < p->K; i++) {
        snprintf(d->names[i], sizeof d->names[i], "step_clear_%d", i);
        snprintf(d->names[p->K + i], sizeof d->names[p->K + i], "step_land_%d", i);
    }
    out->ops = &clear_ops;
    out->data = d;
    out->nx = inner->nx;
    out->nu = inner->nu;
    out->nc = inner->nc + 2 * p->K;
    return TLDR_OK;
}
