/* consistent_implicit.c — ops table and assembly of the implicit form of the consistent model.
 *
 * The generated kernels (consistent_implicit_gen.c, from tools/gen_consistent.py) give every output as
 * y = b(g) + sum_i t(g, zl_i), with g the global variables (theta, theta_dot, theta_ddot [, x, x_dot, x_ddot, T_s])
 * and zl_i = (l_i, ldot_i, ldd_i, lambda_i, T_i). There are no aggregate sums (the accelerations are controls), so
 * assembly is a plain scatter: J rows and the weighted Hessian sum_r w_r d2y_r get one (g, zl_i) block per rod plus
 * the (g, g) block of the body terms. Rods never meet in one kernel, so no Hessian entry couples two rods.
 * Bitwise symmetry of H: the kernels assign H[a][b] and H[b][a] from one expression, and each block is added to
 * both triangles in the same order. The masks are the kernels' symbolic patterns scattered the same way. */
#include "model/consistent_implicit.h"

#include "model/consistent_implicit_gen.h"
#include "model/consistent_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXK TLDR_CONSISTENT_MAX_RODS
#define NL TLDR_CGEN_NL
#define NG TLDR_CIGEN_MAX_NG
#define NV TLDR_CIGEN_MAX_NV
#define NOUT (TLDR_CIGEN_MAX_NROD + TLDR_CIGEN_MAX_NGLOB) /* rod kernel outputs */
#define NAME_LEN 32
#define IG_THDD 2 /* position of theta_ddot in g */
#define IG_XDD 5  /* position of x_ddot in g (mode S) */

typedef struct imp_data {
    tldr_consistent_params p;
    tldr_support_mode mode;
    const tldr_cigen_mode *gm;
    double P[TLDR_CGEN_NP];
    double alpha[MAXK];
    int K, nx, nu, nc, nz, ny;
    int nu_explicit; /* controls of the explicit model (3K [+1]) */
    int gidx[NG];    /* z index of each kernel global variable */
    char *names;     /* (nx + nu + nc) * NAME_LEN */
    const char **units;
} imp_data;

static const tldr_model_ops imp_ops[3];

/* ------------------------------------------------------------------------------------------------ layout */

/* y row of rod output k of rod i (f rows first, then c after the eom rows). */
static int rod_row(const imp_data *d, int k, int i)
{
    const tldr_cigen_mode *gm = d->gm;
    if (k < gm->n_f_rod) return 2 + k * d->K + i;
    return d->nx + gm->n_eom + (k - gm->n_f_rod) * d->K + i;
}

/* y row of global output j: f rows, eom rows (first in c), then the mode's global path outputs after the rods. */
static int glob_row(const imp_data *d, int j)
{
    const tldr_cigen_mode *gm = d->gm;
    if (j < 2) return j;
    if (j < gm->n_f_glob) return 2 + 2 * d->K + (j - 2);
    if (j < gm->n_f_glob + gm->n_eom) return d->nx + (j - gm->n_f_glob);
    return d->nx + gm->n_eom + (gm->n_rod - gm->n_f_rod) * d->K + (j - gm->n_f_glob - gm->n_eom);
}

/* z indices of the kernel inputs v = (g, zl_i) of rod i. */
static void rod_vz(const imp_data *d, int i, int *vz)
{
    const int ng = d->gm->ng, K = d->K, nx = d->nx;
    for (int j = 0; j < ng; j++) vz[j] = d->gidx[j];
    vz[ng + 0] = 2 + i;
    vz[ng + 1] = 2 + K + i;
    vz[ng + 2] = nx + i;
    vz[ng + 3] = nx + K + i;
    vz[ng + 4] = nx + 2 * K + i;
}

static double zval(const imp_data *d, const double *x, const double *u, int k)
{
    return k < d->nx ? x[k] : u[k - d->nx];
}

static void load_g(const imp_data *d, const double *x, const double *u, double *g)
{
    for (int j = 0; j < d->gm->ng; j++) g[j] = zval(d, x, u, d->gidx[j]);
}

static void load_rod(const imp_data *d, const double *x, const double *u, int i, double *v)
{
    const int ng = d->gm->ng, K = d->K;
    v[ng + 0] = x[2 + i];
    v[ng + 1] = x[2 + K + i];
    v[ng + 2] = u[i];
    v[ng + 3] = u[K + i];
    v[ng + 4] = u[2 * K + i];
}

/* ------------------------------------------------------------------------------------------------ assembly */

static void assemble_eval(const imp_data *d, const double *x, const double *u, double *y)
{
    const tldr_cigen_mode *gm = d->gm;
    double v[NV], yk[NOUT];
    load_g(d, x, u, v);
    gm->glob_val(d->P, v, yk);
    for (int j = 0; j < gm->n_glob; j++) y[glob_row(d, j)] = yk[j];
    for (int i = 0; i < d->K; i++) {
        load_rod(d, x, u, i, v);
        gm->rod_val(d->P, d->alpha[i], v, yk);
        for (int k = 0; k < gm->n_rod; k++) y[rod_row(d, k, i)] = yk[k];
        for (int j = 0; j < gm->n_glob; j++) y[glob_row(d, j)] += yk[gm->n_rod + j];
    }
}

/* J (ny x nz). pattern != 0 writes the structural 0/1 pattern instead (for the mask). */
static void assemble_jac(const imp_data *d, const double *x, const double *u, double *J, int pattern)
{
    const tldr_cigen_mode *gm = d->gm;
    const int ng = gm->ng, nv = ng + NL, nz = d->nz, nro = gm->n_rod + gm->n_glob;
    double v[NV], yk[NOUT], dy[NOUT * NV];
    int vz[NV];
    memset(J, 0, sizeof(double) * (size_t)d->ny * nz);
    load_g(d, x, u, v);
    if (pattern)
        for (int k = 0; k < gm->n_glob * ng; k++) dy[k] = gm->glob_dpat[k];
    else
        gm->glob_jac(d->P, v, yk, dy);
    for (int j = 0; j < gm->n_glob; j++) {
        double *Jr = J + (size_t)glob_row(d, j) * nz;
        for (int a = 0; a < ng; a++) Jr[d->gidx[a]] += dy[j * ng + a];
    }
    for (int i = 0; i < d->K; i++) {
        load_rod(d, x, u, i, v);
        rod_vz(d, i, vz);
        if (pattern)
            for (int k = 0; k < nro * nv; k++) dy[k] = gm->rod_dpat[k];
        else
            gm->rod_jac(d->P, d->alpha[i], v, yk, dy);
        for (int o = 0; o < nro; o++) {
            int row = o < gm->n_rod ? rod_row(d, o, i) : glob_row(d, o - gm->n_rod);
            double *Jr = J + (size_t)row * nz;
            const double *dyo = dy + (size_t)o * nv;
            for (int a = 0; a < nv; a++) Jr[vz[a]] += dyo[a];
        }
    }
    if (pattern)
        for (int k = 0; k < d->ny * nz; k++) J[k] = J[k] != 0.0;
}

/* H = sum_r wts_r d2y_r (nz x nz). pattern != 0 writes the structural pattern (weights ignored). */
static void assemble_hess(const imp_data *d, const double *x, const double *u, const double *wts, double *H,
                          int pattern)
{
    const tldr_cigen_mode *gm = d->gm;
    const int ng = gm->ng, nv = ng + NL, nz = d->nz;
    double v[NV], W[NOUT], Hk[NV * NV];
    int vz[NV];
    memset(H, 0, sizeof(double) * (size_t)nz * nz);
    load_g(d, x, u, v);
    for (int j = 0; j < gm->n_glob; j++) W[gm->n_rod + j] = pattern ? 1.0 : wts[glob_row(d, j)];
    if (pattern)
        for (int k = 0; k < ng * ng; k++) Hk[k] = gm->glob_hpat[k];
    else
        gm->glob_hess(d->P, v, W + gm->n_rod, Hk);
    for (int a = 0; a < ng; a++)
        for (int b = 0; b < ng; b++) H[(size_t)d->gidx[a] * nz + d->gidx[b]] += Hk[a * ng + b];
    for (int i = 0; i < d->K; i++) {
        load_rod(d, x, u, i, v);
        rod_vz(d, i, vz);
        if (pattern) {
            for (int k = 0; k < nv * nv; k++) Hk[k] = gm->rod_hpat[k];
        } else {
            for (int k = 0; k < gm->n_rod; k++) W[k] = wts[rod_row(d, k, i)];
            gm->rod_hess(d->P, d->alpha[i], v, W, Hk);
        }
        for (int a = 0; a < nv; a++) {
            double *Hr = H + (size_t)vz[a] * nz;
            const double *Ha = Hk + (size_t)a * nv;
            for (int b = 0; b < nv; b++) Hr[vz[b]] += Ha[b];
        }
    }
    if (pattern)
        for (int k = 0; k < nz * nz; k++) H[k] = H[k] != 0.0;
}

/* ------------------------------------------------------------------------------------------------ ops */

static tldr_status check_finite(const tldr_model *m, const double *v, int n, const char *what, tldr_error *err)
{
    for (int k = 0; k < n; k++)
        if (!isfinite(v[k]))
            return tldr_error_set(err, TLDR_ERR_NUMERIC, "%s: non-finite %s entry %d (K = %d)", m->ops->name, what,
                                  k, ((const imp_data *)m->data)->K);
    return TLDR_OK;
}

static tldr_status check_inputs(const tldr_model *m, const double *x, const double *u, tldr_error *err)
{
    tldr_status st = check_finite(m, x, m->nx, "state", err);
    return st ? st : check_finite(m, u, m->nu, "control", err);
}

static tldr_status op_eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    tldr_status st = check_inputs(m, x, u, err);
    if (st) return st;
    assemble_eval(m->data, x, u, y);
    return check_finite(m, y, tldr_model_ny(m), "output", err);
}

static tldr_status op_jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    tldr_status st = check_inputs(m, x, u, err);
    if (st) return st;
    assemble_jac(m->data, x, u, J, 0);
    return check_finite(m, J, tldr_model_ny(m) * tldr_model_nz(m), "Jacobian", err);
}

static tldr_status op_hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                           tldr_error *err)
{
    tldr_status st = check_inputs(m, x, u, err);
    if (st) return st;
    if ((st = check_finite(m, w, tldr_model_ny(m), "weight", err))) return st;
    assemble_hess(m->data, x, u, w, H, 0);
    return check_finite(m, H, tldr_model_nz(m) * tldr_model_nz(m), "Hessian", err);
}

/* The pattern runs read no values, but load_g/load_rod still read x and u: give them a finite point. */
static void op_jac_mask(const tldr_model *m, unsigned char *mask)
{
    const imp_data *d = m->data;
    double x[4 + 2 * MAXK] = {0}, u[3 + 3 * MAXK] = {0};
    double *J = malloc(sizeof(double) * (size_t)d->ny * d->nz);
    if (!J) { /* a dense mask is always valid */
        tldr_model_dense_jac_mask(m, mask);
        return;
    }
    assemble_jac(d, x, u, J, 1);
    for (int k = 0; k < d->ny * d->nz; k++) mask[k] = J[k] != 0.0;
    free(J);
}

static void op_hess_mask(const tldr_model *m, unsigned char *mask)
{
    const imp_data *d = m->data;
    double x[4 + 2 * MAXK] = {0}, u[3 + 3 * MAXK] = {0};
    double *H = malloc(sizeof(double) * (size_t)d->nz * d->nz);
    if (!H) {
        tldr_model_dense_hess_mask(m, mask);
        return;
    }
    assemble_hess(d, x, u, NULL, H, 1);
    for (int k = 0; k < d->nz * d->nz; k++) mask[k] = H[k] != 0.0;
    free(H);
}

static tldr_var_info op_var_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const imp_data *d = m->data;
    int k = kind == TLDR_VAR_STATE ? i : kind == TLDR_VAR_CONTROL ? d->nx + i : d->nx + d->nu + i;
    tldr_var_info vi = {d->names + (size_t)k * NAME_LEN, d->units[k]};
    return vi;
}

static void op_free(tldr_model *m)
{
    imp_data *d = m->data;
    if (!d) return;
    free(d->names);
    free((void *)d->units);
    free(d);
    m->data = NULL;
}

#define OPS(nm)                                                                                                    \
    {                                                                                                              \
        .name = nm, .var_info = op_var_info, .eval = op_eval, .jac = op_jac, .hess = op_hess,                      \
        .jac_mask = op_jac_mask, .hess_mask = op_hess_mask, .free_data = op_free                                   \
    }
static const tldr_model_ops imp_ops[3] = {OPS("consistent-R-implicit"), OPS("consistent-S-implicit"),
                                          OPS("consistent-E-implicit")};

/* ------------------------------------------------------------------------------------------------ creation */

static void set_name(imp_data *d, int k, const char *unit, const char *base, int idx)
{
    char *dst = d->names + (size_t)k * NAME_LEN;
    if (idx >= 0)
        snprintf(dst, NAME_LEN, "%s_%d", base, idx);
    else
        snprintf(dst, NAME_LEN, "%s", base);
    d->units[k] = unit;
}

static void fill_names(imp_data *d)
{
    const int K = d->K, nx = d->nx, nu = d->nu;
    const tldr_cigen_mode *gm = d->gm;
    set_name(d, 0, "rad", "theta", -1);
    set_name(d, 1, "rad/s", "theta_dot", -1);
    for (int i = 0; i < K; i++) {
        set_name(d, 2 + i, "m", "l", i);
        set_name(d, 2 + K + i, "m/s", "ldot", i);
        set_name(d, nx + i, "m/s^2", "ldd", i);
        set_name(d, nx + K + i, "N", "lambda", i);
        set_name(d, nx + 2 * K + i, "N", "T", i);
    }
    set_name(d, nx + tldr_consistent_implicit_iu_theta_ddot(K, d->mode), "rad/s^2", "theta_ddot", -1);
    if (d->mode == TLDR_SUPPORT_SLIP) {
        set_name(d, 2 + 2 * K, "m", "x", -1);
        set_name(d, 3 + 2 * K, "m/s", "x_dot", -1);
        set_name(d, nx + 3 * K, "N", "T_s", -1);
        set_name(d, nx + tldr_consistent_implicit_iu_x_ddot(K), "m/s^2", "x_ddot", -1);
    }
    /* output k of the model is y row nx + k, i.e. name slot nx + nu + k */
    for (int o = gm->n_f_rod; o < gm->n_rod; o++)
        for (int i = 0; i < K; i++)
            set_name(d, nu + rod_row(d, o, i), gm->rod_names[o].unit, gm->rod_names[o].name, i);
    for (int j = gm->n_f_glob; j < gm->n_glob; j++)
        set_name(d, nu + glob_row(d, j), gm->glob_names[j].unit, gm->glob_names[j].name, -1);
}

tldr_status tldr_consistent_implicit_create(tldr_model *m, const tldr_consistent_params *p, tldr_support_mode mode,
                                            tldr_error *err)
{
    if (!m) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_consistent_implicit_create: NULL model");
    memset(m, 0, sizeof *m);
    tldr_status st = tldr_consistent_params_check(p, err);
    if (st) return st;
    if (mode != TLDR_SUPPORT_ROLL && mode != TLDR_SUPPORT_SLIP && mode != TLDR_SUPPORT_EDGE)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_consistent_implicit_create: unknown support mode %d",
                              (int)mode);
    imp_data *d = calloc(1, sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "tldr_consistent_implicit_create: out of memory");
    const int K = p->K, slip = mode == TLDR_SUPPORT_SLIP;
    d->p = *p;
    d->mode = mode;
    d->gm = mode == TLDR_SUPPORT_ROLL ? &tldr_cigen_mode_R : slip ? &tldr_cigen_mode_S : &tldr_cigen_mode_E;
    d->K = K;
    d->nx = 2 + 2 * K + (slip ? 2 : 0);
    d->nu_explicit = 3 * K + (slip ? 1 : 0);
    d->nu = d->nu_explicit + (slip ? 2 : 1);
    d->nc = d->gm->n_eom + (d->gm->n_rod - d->gm->n_f_rod) * K + (d->gm->n_glob - d->gm->n_f_glob - d->gm->n_eom);
    d->nz = d->nx + d->nu;
    d->ny = d->nx + d->nc;
    /* g = (theta, theta_dot, theta_ddot [, x, x_dot, x_ddot, T_s]) */
    d->gidx[0] = 0;
    d->gidx[1] = 1;
    d->gidx[IG_THDD] = d->nx + tldr_consistent_implicit_iu_theta_ddot(K, mode);
    if (slip) {
        d->gidx[3] = 2 + 2 * K;
        d->gidx[4] = 3 + 2 * K;
        d->gidx[IG_XDD] = d->nx + tldr_consistent_implicit_iu_x_ddot(K);
        d->gidx[6] = d->nx + 3 * K;
    }
    tldr_consistent_pack(p, d->P, d->alpha);
    int nn = d->nx + d->nu + d->nc;
    d->names = calloc((size_t)nn, NAME_LEN);
    d->units = calloc((size_t)nn, sizeof *d->units);
    if (!d->names || !d->units) {
        free(d->names);
        free((void *)d->units);
        free(d);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "tldr_consistent_implicit_create: out of memory");
    }
    fill_names(d);
    m->ops = &imp_ops[mode];
    m->data = d;
    m->nx = d->nx;
    m->nu = d->nu;
    m->nc = d->nc;
    return TLDR_OK;
}

int tldr_consistent_implicit_is(const tldr_model *m)
{
    return m && m->data && (m->ops == &imp_ops[0] || m->ops == &imp_ops[1] || m->ops == &imp_ops[2]);
}

int tldr_consistent_implicit_mode(const tldr_model *m)
{
    return tldr_consistent_implicit_is(m) ? (int)((const imp_data *)m->data)->mode : -1;
}

/* ------------------------------------------------------------------------------------------------ accelerations */

/* eom(acc) = r0 + A acc exactly (the rows are linear in the accelerations, rolling resistance included). */
static void eom_linear(const imp_data *d, const double *x, const double *u, double *r0, double *A)
{
    const tldr_cigen_mode *gm = d->gm;
    const int ng = gm->ng, nv = ng + NL, ne = gm->n_eom;
    double v[NV], yk[NOUT], dy[NOUT * NV];
    load_g(d, x, u, v);
    v[IG_THDD] = 0.0;
    if (ne > 1) v[IG_XDD] = 0.0;
    const int ig[2] = {IG_THDD, IG_XDD};
    gm->glob_jac(d->P, v, yk, dy);
    for (int e = 0; e < ne; e++) {
        int j = gm->n_f_glob + e;
        r0[e] = yk[j];
        for (int c = 0; c < ne; c++) A[e * ne + c] = dy[j * ng + ig[c]];
    }
    for (int i = 0; i < d->K; i++) {
        load_rod(d, x, u, i, v);
        gm->rod_jac(d->P, d->alpha[i], v, yk, dy);
        for (int e = 0; e < ne; e++) {
            int o = gm->n_rod + gm->n_f_glob + e;
            r0[e] += yk[o];
            for (int c = 0; c < ne; c++) A[e * ne + c] += dy[o * nv + ig[c]];
        }
    }
}

tldr_status tldr_consistent_implicit_accel(const tldr_model *m, const double *x, const double *u, double *theta_ddot,
                                           double *x_ddot, tldr_error *err)
{
    if (!tldr_consistent_implicit_is(m) || !x || !u || !theta_ddot)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_consistent_implicit_accel: not an implicit consistent "
                                                     "model or NULL argument");
    const imp_data *d = m->data;
    tldr_status st = check_inputs(m, x, u, err);
    if (st) return st;
    double r0[2], A[4];
    eom_linear(d, x, u, r0, A);
    if (d->gm->n_eom == 1) {
        if (!(fabs(A[0]) > 0.0) || !isfinite(A[0]))
            return tldr_error_set(err, TLDR_ERR_NUMERIC, "%s: singular mass term %g in the theta row",
                                  m->ops->name, A[0]);
        *theta_ddot = -r0[0] / A[0];
        if (x_ddot) *x_ddot = 0.0;
    } else {
        double det = A[0] * A[3] - A[1] * A[2];
        if (!(fabs(det) > 0.0) || !isfinite(det))
            return tldr_error_set(err, TLDR_ERR_NUMERIC, "%s: singular 2x2 mass matrix (det %g)", m->ops->name,
                                  det);
        *theta_ddot = (-r0[0] * A[3] + A[1] * r0[1]) / det;
        if (x_ddot) *x_ddot = (-A[0] * r0[1] + A[2] * r0[0]) / det;
    }
    if (!isfinite(*theta_ddot) || (x_ddot && !isfinite(*x_ddot)))
        return tldr_error_set(err, TLDR_ERR_NUMERIC, "%s: non-finite acceleration", m->ops->name);
    return TLDR_OK;
}

tldr_status tldr_consistent_implicit_controls(const tldr_model *m, const double *x, const double *u_explicit,
                                              double *u_implicit, tldr_error *err)
{
    if (!tldr_consistent_implicit_is(m) || !x || !u_explicit || !u_implicit)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_consistent_implicit_controls: not an implicit "
                                                     "consistent model or NULL argument");
    const imp_data *d = m->data;
    memmove(u_implicit, u_explicit, sizeof(double) * (size_t)d->nu_explicit);
    for (int k = d->nu_explicit; k < d->nu; k++) u_implicit[k] = 0.0;
    double thdd = 0.0, xdd = 0.0;
    tldr_status st = tldr_consistent_implicit_accel(m, x, u_implicit, &thdd, &xdd, err);
    if (st) return st;
    u_implicit[tldr_consistent_implicit_iu_theta_ddot(d->K, d->mode)] = thdd;
    if (d->mode == TLDR_SUPPORT_SLIP) u_implicit[tldr_consistent_implicit_iu_x_ddot(d->K)] = xdd;
    return TLDR_OK;
}
