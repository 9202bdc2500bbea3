/* consistent.c — parameters, the ops table and the chain-rule engine of the consistent model.
 *
 * The physics lives in generated kernels (consistent_gen.c, from tools/gen_consistent.py). Each mode is additive
 * over rods, so every output y is a function of w = (g, zl_i, S) where g are the global variables (theta,
 * theta_dot [, x, x_dot, T_s]), zl_i = (l_i, ldot_i, ldd_i, lambda_i, T_i) the variables of one rod, and
 * S_k = sum_i s_k(g, zl_i) aggregate sums (mass-matrix entries, right-hand sides, energies, ...). With the kernel
 * derivatives this engine forms, exactly,
 *     dy/dz    = dy/dw * dw/dz
 *     d2(w.y)  = (dw/dz)^T [sum_r w_r d2y_r/dw2] (dw/dz) + sum_k omega_k d2S_k/dz2,  omega_k = sum_r w_r dy_r/dS_k.
 * Running the same code on the kernels' 0/1 structural patterns (all quantities non-negative, so no cancellation)
 * gives masks that contain every entry the numeric code can make nonzero, and nothing else. */
#include "model/consistent.h"

#include "model/consistent_gen.h"
#include "model/consistent_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/constants.h"

#define MAXK TLDR_CONSISTENT_MAX_RODS
#define NL TLDR_CGEN_NL
#define MAX_NZ (4 + 5 * MAXK + 1)
#define MAX_NV (TLDR_CGEN_MAX_NG + NL)
#define MAX_NW TLDR_CGEN_MAX_NW
#define MAX_NGS (TLDR_CGEN_MAX_NG + TLDR_CGEN_MAX_NS)
#define NAME_LEN 32

typedef struct cons_data {
    tldr_consistent_params p;
    tldr_support_mode mode;
    const tldr_cgen_mode *gm;
    double P[TLDR_CGEN_NP];
    double alpha[MAXK];
    int K, nx, nu, nc, nz, ny;
    int gidx[TLDR_CGEN_MAX_NG]; /* z index of each kernel global variable */
    char *names;                /* (nx + nu + nc) * NAME_LEN */
    const char **units;         /* nx + nu + nc */
} cons_data;

static const tldr_model_ops cons_ops[3];

/* ------------------------------------------------------------------------------------------------ parameters */

void tldr_consistent_params_default(tldr_consistent_params *p)
{
    memset(p, 0, sizeof *p);
    p->r = 0.4;
    p->M = 25.0;
    p->I0 = 0.4 * 25.0 * 0.4 * 0.4;
    p->g = 9.81;
    p->K = 10;
    p->phase = 0.0;
    p->m_r = 0.1;
    p->rho0 = 0.4;
    p->l_max = 0.1;
    p->v_max = 0.1;
    p->F_max = 50.0;
    p->mu_s = 0.5;
    p->mu_t = 0.5;
    p->mu_E = 0.9;
    p->x_e = 1.0;
    p->h = 0.1;
    p->c_r = 0.0;
    p->omega_eps = 0.05;
    p->x0 = 0.0;
}

#define CHECK(cond, ...)                                                                                           \
    do {                                                                                                           \
        if (!(cond)) return tldr_error_set(err, TLDR_ERR_INVALID, "consistent model parameters: " __VA_ARGS__);  \
    } while (0)

tldr_status tldr_consistent_params_check(const tldr_consistent_params *p, tldr_error *err)
{
    if (!p) return tldr_error_set(err, TLDR_ERR_INVALID, "consistent model parameters: NULL pointer");
    CHECK(isfinite(p->r) && p->r > 0, "r = %g m must be > 0", p->r);
    CHECK(isfinite(p->M) && p->M > 0, "M = %g kg must be > 0", p->M);
    CHECK(isfinite(p->I0) && p->I0 > 0, "I0 = %g kg m^2 must be > 0", p->I0);
    CHECK(isfinite(p->g) && p->g >= 0, "g = %g m/s^2 must be >= 0", p->g);
    CHECK(p->K >= 1 && p->K <= MAXK, "K = %d rods must be in 1..%d", p->K, MAXK);
    CHECK(isfinite(p->phase), "phase = %g rad must be finite", p->phase);
    CHECK(isfinite(p->m_r) && p->m_r >= 0, "m_r = %g kg must be >= 0", p->m_r);
    CHECK(isfinite(p->rho0) && p->rho0 >= 0, "rho0 = %g m must be >= 0", p->rho0);
    CHECK(isfinite(p->l_max) && p->l_max > 0, "l_max = %g m must be > 0", p->l_max);
    CHECK(isfinite(p->v_max) && p->v_max > 0, "v_max = %g m/s must be > 0", p->v_max);
    CHECK(isfinite(p->F_max) && p->F_max > 0, "F_max = %g N must be > 0", p->F_max);
    CHECK(isfinite(p->mu_s) && p->mu_s >= 0, "mu_s = %g must be >= 0", p->mu_s);
    CHECK(isfinite(p->mu_t) && p->mu_t >= 0, "mu_t = %g must be >= 0", p->mu_t);
    CHECK(isfinite(p->mu_E) && p->mu_E >= 0, "mu_E = %g must be >= 0", p->mu_E);
    CHECK(isfinite(p->x_e), "x_e = %g m must be finite", p->x_e);
    CHECK(isfinite(p->h) && p->h > 0 && p->h < p->r, "step height h = %g m must be in (0, r = %g)", p->h, p->r);
    CHECK(isfinite(p->c_r) && p->c_r >= 0, "c_r = %g must be >= 0", p->c_r);
    CHECK(isfinite(p->omega_eps) && p->omega_eps > 0, "omega_eps = %g rad/s must be > 0", p->omega_eps);
    CHECK(isfinite(p->x0), "x0 = %g m must be finite", p->x0);
    return TLDR_OK;
}

double tldr_consistent_edge_phi0(const tldr_consistent_params *p) { return acos((p->r - p->h) / p->r); }

double tldr_consistent_edge_theta(const tldr_consistent_params *p)
{
    double d = sqrt(2.0 * p->r * p->h - p->h * p->h); /* horizontal centre-to-edge distance at first contact */
    return (p->x_e - d - p->x0) / p->r;
}

/* ------------------------------------------------------------------------------------------------ layout */

/* y row of rod output k of rod i / of global output j (f rows first, then c; see consistent.h). */
static int rod_row(const cons_data *d, int k, int i)
{
    if (k < d->gm->n_f_rod) return 2 + k * d->K + i;
    return d->nx + (k - d->gm->n_f_rod) * d->K + i;
}

static int glob_row(const cons_data *d, int j)
{
    if (j < 2) return j;
    if (j < d->gm->n_f_glob) return 2 + 2 * d->K + (j - 2);
    return d->nx + (d->gm->n_rod - d->gm->n_f_rod) * d->K + (j - d->gm->n_f_glob);
}

/* z indices of rod i's local variables (l, ldot, ldd, lambda, T). */
static void rod_zidx(const cons_data *d, int i, int *zi)
{
    zi[0] = 2 + i;
    zi[1] = 2 + d->K + i;
    zi[2] = d->nx + i;
    zi[3] = d->nx + d->K + i;
    zi[4] = d->nx + 2 * d->K + i;
}

/* ------------------------------------------------------------------------------------------------ engine */

typedef struct work {
    double gv[TLDR_CGEN_MAX_NG];
    double S[TLDR_CGEN_MAX_NS];
    double GS[TLDR_CGEN_MAX_NS * MAX_NZ];       /* dS/dz */
    double s[TLDR_CGEN_MAX_NS], ds[TLDR_CGEN_MAX_NS * MAX_NV], d2s[TLDR_CGEN_MAX_NS * MAX_NV * MAX_NV];
    double w[MAX_NW];
    double yk[TLDR_CGEN_MAX_NGLOB + TLDR_CGEN_MAX_NROD];
    double dy[TLDR_CGEN_MAX_NGLOB * MAX_NW], d2y[TLDR_CGEN_MAX_NGLOB * MAX_NW * MAX_NW];
    double Hacc[MAX_NGS * MAX_NGS];           /* weighted output Hessians in the (g, S) block */
    double ZS[NL * TLDR_CGEN_MAX_NS];          /* weighted rod Hessian, (zl, S) block, one rod at a time */
    double omega[TLDR_CGEN_MAX_NS];
    double B[MAX_NGS * MAX_NZ];
} work;

static void patternize(double *v, const unsigned char *pat, int n)
{
    for (int k = 0; k < n; k++) v[k] = pat[k] ? 1.0 : 0.0;
}

static void rod_vars(const cons_data *d, const double *x, const double *u, int i, double *zl)
{
    zl[0] = x[2 + i];
    zl[1] = x[2 + d->K + i];
    zl[2] = u[i];
    zl[3] = u[d->K + i];
    zl[4] = u[2 * d->K + i];
}

/* Accumulates one kernel's outputs (rod i, or i < 0 for the global kernel) into y, J and the Hessian buffers. */
static void scatter_outputs(const cons_data *d, work *wk, int i, int nout, const double *wts, double *y, double *J,
                            double *H)
{
    const tldr_cgen_mode *gm = d->gm;
    const int ng = gm->ng, ns = gm->ns, nw = ng + NL + ns, nz = d->nz;
    int zi[NL] = {0}; /* read only when i >= 0, where rod_zidx fills it */
    if (i >= 0) rod_zidx(d, i, zi);
    if (H && i >= 0) memset(wk->ZS, 0, sizeof wk->ZS);
    for (int o = 0; o < nout; o++) {
        int row = i >= 0 ? rod_row(d, o, i) : glob_row(d, o);
        y[row] = wk->yk[o];
        const double *dy = wk->dy + (size_t)o * nw;
        if (J) {
            double *Jr = J + (size_t)row * nz;
            for (int j = 0; j < ng; j++) Jr[d->gidx[j]] += dy[j];
            if (i >= 0)
                for (int j = 0; j < NL; j++) Jr[zi[j]] += dy[ng + j];
            for (int k = 0; k < ns; k++) {
                double c = dy[ng + NL + k];
                if (c == 0.0) continue;
                const double *gs = wk->GS + (size_t)k * nz;
                for (int col = 0; col < nz; col++) Jr[col] += c * gs[col];
            }
        }
        if (H) {
            double wr = wts[row];
            if (wr == 0.0) continue;
            const double *h = wk->d2y + (size_t)o * nw * nw;
            for (int k = 0; k < ns; k++) wk->omega[k] += wr * dy[ng + NL + k];
            /* (g, S) x (g, S) block, index a < ng -> g, a >= ng -> S */
            for (int a = 0; a < ng + ns; a++) {
                int wa = a < ng ? a : a + NL;
                for (int b = 0; b < ng + ns; b++) {
                    int wb = b < ng ? b : b + NL;
                    wk->Hacc[a * (ng + ns) + b] += wr * h[wa * nw + wb];
                }
            }
            if (i < 0) continue;
            for (int a = 0; a < NL; a++) {
                const double *ha = h + (size_t)(ng + a) * nw;
                for (int b = 0; b < NL; b++) H[(size_t)zi[a] * nz + zi[b]] += wr * ha[ng + b];
                for (int b = 0; b < ng; b++) {
                    H[(size_t)zi[a] * nz + d->gidx[b]] += wr * ha[b];
                    H[(size_t)d->gidx[b] * nz + zi[a]] += wr * ha[b];
                }
                for (int k = 0; k < ns; k++) wk->ZS[a * ns + k] += wr * ha[ng + NL + k];
            }
        }
    }
    if (H && i >= 0) /* (zl, S) block through dS/dz, both triangles */
        for (int a = 0; a < NL; a++)
            for (int k = 0; k < ns; k++) {
                double c = wk->ZS[a * ns + k];
                if (c == 0.0) continue;
                const double *gs = wk->GS + (size_t)k * nz;
                for (int col = 0; col < nz; col++) {
                    H[(size_t)zi[a] * nz + col] += c * gs[col];
                    H[(size_t)col * nz + zi[a]] += c * gs[col];
                }
            }
}

/* Evaluates y (always), J (if non-NULL) and H = sum_r wts_r d2y_r (if non-NULL). pattern != 0 replaces every
 * kernel derivative by its structural 0/1 pattern (used for the masks). */
static void run(const cons_data *d, const double *x, const double *u, const double *wts, double *y, double *J,
                double *H, int pattern, work *wk)
{
    const tldr_cgen_mode *gm = d->gm;
    const int ng = gm->ng, ns = gm->ns, nv = ng + NL, nw = nv + ns, nz = d->nz, K = d->K;
    const int deriv = J || H;

    wk->gv[0] = x[0];
    wk->gv[1] = x[1];
    if (d->mode == TLDR_SUPPORT_SLIP) {
        wk->gv[2] = x[2 + 2 * K];
        wk->gv[3] = x[3 + 2 * K];
        wk->gv[4] = u[3 * K];
    }
    memset(wk->S, 0, sizeof wk->S);
    if (deriv) memset(wk->GS, 0, sizeof(double) * (size_t)ns * nz);
    if (H) {
        memset(wk->Hacc, 0, sizeof wk->Hacc);
        memset(wk->omega, 0, sizeof wk->omega);
        memset(H, 0, sizeof(double) * (size_t)nz * nz);
    }
    if (J) memset(J, 0, sizeof(double) * (size_t)d->ny * nz);

    /* pass 1: the sums and their gradients */
    double v[MAX_NV];
    int zi[NL];
    memcpy(v, wk->gv, sizeof(double) * ng);
    for (int i = 0; i < K; i++) {
        rod_vars(d, x, u, i, v + ng);
        if (!deriv) {
            gm->sums_val(d->P, d->alpha[i], v, wk->s);
        } else {
            gm->sums(d->P, d->alpha[i], v, wk->s, wk->ds, wk->d2s);
            if (pattern) patternize(wk->ds, gm->sums_dpat, ns * nv);
            rod_zidx(d, i, zi);
            for (int k = 0; k < ns; k++) {
                double *gs = wk->GS + (size_t)k * nz;
                const double *dsk = wk->ds + (size_t)k * nv;
                for (int j = 0; j < ng; j++) gs[d->gidx[j]] += dsk[j];
                for (int j = 0; j < NL; j++) gs[zi[j]] += dsk[ng + j];
            }
        }
        for (int k = 0; k < ns; k++) wk->S[k] += wk->s[k];
    }

    /* pass 2: outputs */
    memcpy(wk->w, wk->gv, sizeof(double) * ng);
    memset(wk->w + ng, 0, sizeof(double) * NL);
    memcpy(wk->w + nv, wk->S, sizeof(double) * ns);
    if (!deriv) {
        gm->globout_val(d->P, wk->w, wk->yk);
        for (int o = 0; o < gm->n_glob; o++) y[glob_row(d, o)] = wk->yk[o];
        for (int i = 0; i < K; i++) {
            rod_vars(d, x, u, i, wk->w + ng);
            gm->rodout_val(d->P, d->alpha[i], wk->w, wk->yk);
            for (int o = 0; o < gm->n_rod; o++) y[rod_row(d, o, i)] = wk->yk[o];
        }
        return;
    }
    gm->globout(d->P, wk->w, wk->yk, wk->dy, wk->d2y);
    if (pattern) {
        patternize(wk->dy, gm->globout_dpat, gm->n_glob * nw);
        patternize(wk->d2y, gm->globout_hpat, gm->n_glob * nw * nw);
    }
    scatter_outputs(d, wk, -1, gm->n_glob, wts, y, J, H);
    for (int i = 0; i < K; i++) {
        rod_vars(d, x, u, i, wk->w + ng);
        gm->rodout(d->P, d->alpha[i], wk->w, wk->yk, wk->dy, wk->d2y);
        if (pattern) {
            patternize(wk->dy, gm->rodout_dpat, gm->n_rod * nw);
            patternize(wk->d2y, gm->rodout_hpat, gm->n_rod * nw * nw);
        }
        scatter_outputs(d, wk, i, gm->n_rod, wts, y, J, H);
    }
    if (!H) return;

    /* (g, S) block: H += Jm^T Hacc Jm with Jm rows = unit rows (g) and dS/dz (S). B = Hacc Jm first. */
    const int na = ng + ns;
    memset(wk->B, 0, sizeof(double) * (size_t)na * nz);
    for (int a = 0; a < na; a++) {
        double *Ba = wk->B + (size_t)a * nz;
        for (int b = 0; b < na; b++) {
            double c = wk->Hacc[a * na + b];
            if (c == 0.0) continue;
            if (b < ng) {
                Ba[d->gidx[b]] += c;
            } else {
                const double *gs = wk->GS + (size_t)(b - ng) * nz;
                for (int col = 0; col < nz; col++) Ba[col] += c * gs[col];
            }
        }
    }
    for (int a = 0; a < na; a++) {
        const double *Ba = wk->B + (size_t)a * nz;
        if (a < ng) {
            double *Hr = H + (size_t)d->gidx[a] * nz;
            for (int col = 0; col < nz; col++) Hr[col] += Ba[col];
        } else {
            const double *gs = wk->GS + (size_t)(a - ng) * nz;
            for (int row = 0; row < nz; row++) {
                if (gs[row] == 0.0) continue;
                double *Hr = H + (size_t)row * nz;
                for (int col = 0; col < nz; col++) Hr[col] += gs[row] * Ba[col];
            }
        }
    }

    /* pass 3: curvature of the sums, weighted by omega */
    for (int i = 0; i < K; i++) {
        rod_vars(d, x, u, i, v + ng);
        gm->sums(d->P, d->alpha[i], v, wk->s, wk->ds, wk->d2s);
        if (pattern) patternize(wk->d2s, gm->sums_hpat, ns * nv * nv);
        rod_zidx(d, i, zi);
        int vz[MAX_NV];
        for (int j = 0; j < ng; j++) vz[j] = d->gidx[j];
        for (int j = 0; j < NL; j++) vz[ng + j] = zi[j];
        for (int k = 0; k < ns; k++) {
            double om = wk->omega[k];
            if (om == 0.0) continue;
            const double *h = wk->d2s + (size_t)k * nv * nv;
            for (int a = 0; a < nv; a++)
                for (int b = 0; b < nv; b++) H[(size_t)vz[a] * nz + vz[b]] += om * h[a * nv + b];
        }
    }
    /* exact symmetry: different summation orders make H_ij and H_ji differ in the last bit */
    for (int a = 0; a < nz; a++)
        for (int b = a + 1; b < nz; b++) {
            double s = 0.5 * (H[(size_t)a * nz + b] + H[(size_t)b * nz + a]);
            H[(size_t)a * nz + b] = H[(size_t)b * nz + a] = s;
        }
}

static tldr_status check_finite(const cons_data *d, const tldr_model *m, const double *v, int n, const char *what,
                                tldr_error *err)
{
    for (int k = 0; k < n; k++)
        if (!isfinite(v[k]))
            return tldr_error_set(err, TLDR_ERR_NUMERIC, "%s: non-finite %s entry %d (K = %d)", m->ops->name, what,
                                  k, d->K);
    return TLDR_OK;
}

static tldr_status check_inputs(const tldr_model *m, const double *x, const double *u, tldr_error *err)
{
    const cons_data *d = m->data;
    tldr_status st = check_finite(d, m, x, d->nx, "state", err);
    return st ? st : check_finite(d, m, u, d->nu, "control", err);
}

static tldr_status op_eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    const cons_data *d = m->data;
    tldr_status st = check_inputs(m, x, u, err);
    if (st) return st;
    work wk;
    run(d, x, u, NULL, y, NULL, NULL, 0, &wk);
    return check_finite(d, m, y, d->ny, "output", err);
}

static tldr_status op_jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    const cons_data *d = m->data;
    tldr_status st = check_inputs(m, x, u, err);
    if (st) return st;
    work wk;
    double y[4 + 8 * MAXK + TLDR_CGEN_MAX_NGLOB + TLDR_CGEN_MAX_NROD * MAXK];
    run(d, x, u, NULL, y, J, NULL, 0, &wk);
    return check_finite(d, m, J, d->ny * d->nz, "Jacobian", err);
}

static tldr_status op_hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                           tldr_error *err)
{
    const cons_data *d = m->data;
    tldr_status st = check_inputs(m, x, u, err);
    if (st) return st;
    st = check_finite(d, m, w, d->ny, "weight", err);
    if (st) return st;
    work wk;
    double y[4 + 8 * MAXK + TLDR_CGEN_MAX_NGLOB + TLDR_CGEN_MAX_NROD * MAXK];
    run(d, x, u, w, y, NULL, H, 0, &wk);
    return check_finite(d, m, H, d->nz * d->nz, "Hessian", err);
}

/* A benign point for the pattern runs (values are overwritten by patterns; only finiteness matters). */
static void pattern_point(const cons_data *d, double *x, double *u)
{
    for (int k = 0; k < d->nx; k++) x[k] = 0.1 + 0.01 * k;
    for (int k = 0; k < d->nu; k++) u[k] = 0.2 + 0.01 * k;
}

static void op_jac_mask(const tldr_model *m, unsigned char *mask)
{
    const cons_data *d = m->data;
    double x[4 + 2 * MAXK], u[1 + 3 * MAXK], y[4 + 8 * MAXK + TLDR_CGEN_MAX_NGLOB + TLDR_CGEN_MAX_NROD * MAXK];
    double *J = malloc(sizeof(double) * (size_t)d->ny * d->nz);
    work *wk = malloc(sizeof *wk);
    if (!J || !wk) { /* cannot happen in practice; a dense mask is always valid */
        free(J); free(wk);
        tldr_model_dense_jac_mask(m, mask);
        return;
    }
    pattern_point(d, x, u);
    run(d, x, u, NULL, y, J, NULL, 1, wk);
    for (int k = 0; k < d->ny * d->nz; k++) mask[k] = J[k] != 0.0;
    free(J);
    free(wk);
}

static void op_hess_mask(const tldr_model *m, unsigned char *mask)
{
    const cons_data *d = m->data;
    double x[4 + 2 * MAXK], u[1 + 3 * MAXK], y[4 + 8 * MAXK + TLDR_CGEN_MAX_NGLOB + TLDR_CGEN_MAX_NROD * MAXK];
    double w[4 + 8 * MAXK + TLDR_CGEN_MAX_NGLOB + TLDR_CGEN_MAX_NROD * MAXK];
    double *H = malloc(sizeof(double) * (size_t)d->nz * d->nz);
    work *wk = malloc(sizeof *wk);
    if (!H || !wk) {
        free(H); free(wk);
        tldr_model_dense_hess_mask(m, mask);
        return;
    }
    pattern_point(d, x, u);
    for (int k = 0; k < d->ny; k++) w[k] = 1.0;
    run(d, x, u, w, y, NULL, H, 1, wk);
    for (int k = 0; k < d->nz * d->nz; k++) mask[k] = H[k] != 0.0;
    free(H);
    free(wk);
}

static tldr_var_info op_var_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const cons_data *d = m->data;
    int k = kind == TLDR_VAR_STATE ? i : kind == TLDR_VAR_CONTROL ? d->nx + i : d->nx + d->nu + i;
    tldr_var_info vi = {d->names + (size_t)k * NAME_LEN, d->units[k]};
    return vi;
}

static void op_free(tldr_model *m)
{
    cons_data *d = m->data;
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
static const tldr_model_ops cons_ops[3] = {OPS("consistent-R"), OPS("consistent-S"), OPS("consistent-E")};

/* ------------------------------------------------------------------------------------------------ creation */

static void set_name(cons_data *d, int k, const char *unit, const char *fmt, int idx)
{
    char *dst = d->names + (size_t)k * NAME_LEN;
    if (idx >= 0)
        snprintf(dst, NAME_LEN, "%s_%d", fmt, idx);
    else
        snprintf(dst, NAME_LEN, "%s", fmt);
    d->units[k] = unit;
}

static void fill_names(cons_data *d)
{
    const int K = d->K, nx = d->nx, nu = d->nu;
    set_name(d, 0, "rad", "theta", -1);
    set_name(d, 1, "rad/s", "theta_dot", -1);
    for (int i = 0; i < K; i++) {
        set_name(d, 2 + i, "m", "l", i);
        set_name(d, 2 + K + i, "m/s", "ldot", i);
        set_name(d, nx + i, "m/s^2", "ldd", i);
        set_name(d, nx + K + i, "N", "lambda", i);
        set_name(d, nx + 2 * K + i, "N", "T", i);
    }
    if (d->mode == TLDR_SUPPORT_SLIP) {
        set_name(d, 2 + 2 * K, "m", "x", -1);
        set_name(d, 3 + 2 * K, "m/s", "x_dot", -1);
        set_name(d, nx + 3 * K, "N", "T_s", -1);
    }
    const tldr_cgen_mode *gm = d->gm;
    for (int o = gm->n_f_rod; o < gm->n_rod; o++)
        for (int i = 0; i < K; i++)
            set_name(d, nx + nu + rod_row(d, o, i) - nx, gm->rod_names[o].unit, gm->rod_names[o].name, i);
    for (int j = gm->n_f_glob; j < gm->n_glob; j++)
        set_name(d, nx + nu + glob_row(d, j) - nx, gm->glob_names[j].unit, gm->glob_names[j].name, -1);
}

tldr_status tldr_consistent_model_create(tldr_model *m, const tldr_consistent_params *p, tldr_support_mode mode,
                                         tldr_error *err)
{
    if (!m) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_consistent_model_create: NULL model");
    memset(m, 0, sizeof *m);
    tldr_status st = tldr_consistent_params_check(p, err);
    if (st) return st;
    if (mode != TLDR_SUPPORT_ROLL && mode != TLDR_SUPPORT_SLIP && mode != TLDR_SUPPORT_EDGE)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_consistent_model_create: unknown support mode %d",
                              (int)mode);
    cons_data *d = calloc(1, sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "tldr_consistent_model_create: out of memory");
    d->p = *p;
    d->mode = mode;
    d->gm = mode == TLDR_SUPPORT_ROLL ? &tldr_cgen_mode_R : mode == TLDR_SUPPORT_SLIP ? &tldr_cgen_mode_S
                                                                                     : &tldr_cgen_mode_E;
    const int K = p->K, slip = mode == TLDR_SUPPORT_SLIP;
    d->K = K;
    d->nx = 2 + 2 * K + (slip ? 2 : 0);
    d->nu = 3 * K + (slip ? 1 : 0);
    d->nc = (d->gm->n_rod - d->gm->n_f_rod) * K + (d->gm->n_glob - d->gm->n_f_glob);
    d->nz = d->nx + d->nu;
    d->ny = d->nx + d->nc;
    d->gidx[0] = 0;
    d->gidx[1] = 1;
    if (slip) {
        d->gidx[2] = 2 + 2 * K;
        d->gidx[3] = 3 + 2 * K;
        d->gidx[4] = d->nx + 3 * K;
    }
    tldr_consistent_pack(p, d->P, d->alpha);
    int nn = d->nx + d->nu + d->nc;
    d->names = calloc((size_t)nn, NAME_LEN);
    d->units = calloc((size_t)nn, sizeof *d->units);
    if (!d->names || !d->units) {
        free(d->names);
        free((void *)d->units);
        free(d);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "tldr_consistent_model_create: out of memory");
    }
    fill_names(d);
    m->ops = &cons_ops[mode];
    m->data = d;
    m->nx = d->nx;
    m->nu = d->nu;
    m->nc = d->nc;
    return TLDR_OK;
}

void tldr_consistent_pack(const tldr_consistent_params *p, double *P, double *alpha)
{
    for (int i = 0; i < p->K; i++) alpha[i] = p->phase + TLDR_TWO_PI * i / p->K;
    P[TLDR_CGEN_P_R] = p->r;
    P[TLDR_CGEN_P_M] = p->M;
    P[TLDR_CGEN_P_I0] = p->I0;
    P[TLDR_CGEN_P_G] = p->g;
    P[TLDR_CGEN_P_M_R] = p->m_r;
    P[TLDR_CGEN_P_RHO0] = p->rho0;
    P[TLDR_CGEN_P_MU_S] = p->mu_s;
    P[TLDR_CGEN_P_MU_T] = p->mu_t;
    P[TLDR_CGEN_P_MU_E] = p->mu_E;
    P[TLDR_CGEN_P_X_E] = p->x_e;
    P[TLDR_CGEN_P_H] = p->h;
    P[TLDR_CGEN_P_C_R] = p->c_r;
    P[TLDR_CGEN_P_OMEGA_EPS] = p->omega_eps;
    P[TLDR_CGEN_P_X0] = p->x0;
    P[TLDR_CGEN_P_PHIE] = tldr_consistent_edge_phi0(p) + tldr_consistent_edge_theta(p);
    P[TLDR_CGEN_P_M_TOT] = p->M + p->K * p->m_r;
}

int tldr_consistent_model_is(const tldr_model *m)
{
    return m && m->data && (m->ops == &cons_ops[0] || m->ops == &cons_ops[1] || m->ops == &cons_ops[2]);
}

const tldr_consistent_params *tldr_consistent_model_params(const tldr_model *m)
{
    return tldr_consistent_model_is(m) ? &((const cons_data *)m->data)->p : NULL;
}

int tldr_consistent_model_mode(const tldr_model *m)
{
    return tldr_consistent_model_is(m) ? (int)((const cons_data *)m->data)->mode : -1;
}

/* ------------------------------------------------------------------------------------------------ plain functions */

tldr_status tldr_consistent_output(const tldr_model *m, const double *x, const double *u, const char *name,
                                   double *value, tldr_error *err)
{
    if (!tldr_consistent_model_is(m) || !x || !name || !value)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_consistent_output: not a consistent model or NULL arg");
    const cons_data *d = m->data;
    int row = -1;
    const tldr_cgen_mode *gm = d->gm;
    for (int j = 0; j < gm->n_f_glob && row < 0; j++)
        if (strcmp(gm->glob_names[j].name, name) == 0) row = glob_row(d, j);
    if (row < 0) {
        int k = tldr_model_find(m, TLDR_VAR_OUTPUT, name);
        if (k >= 0) row = d->nx + k;
    }
    if (row < 0) return tldr_error_set(err, TLDR_ERR_INVALID, "%s: no output named \"%s\"", m->ops->name, name);
    double uz[1 + 3 * MAXK] = {0};
    double y[4 + 8 * MAXK + TLDR_CGEN_MAX_NGLOB + TLDR_CGEN_MAX_NROD * MAXK];
    tldr_status st = op_eval(m, x, u ? u : uz, y, err);
    if (st) return st;
    *value = y[row];
    return TLDR_OK;
}

tldr_status tldr_consistent_energy(const tldr_model *m, const double *x, double *total_J, double *kinetic_J,
                                   tldr_error *err)
{
    tldr_status st = TLDR_OK;
    if (total_J && (st = tldr_consistent_output(m, x, NULL, "energy", total_J, err))) return st;
    if (kinetic_J && (st = tldr_consistent_output(m, x, NULL, "kinetic", kinetic_J, err))) return st;
    return st;
}

tldr_status tldr_consistent_com(const tldr_model *m, const double *x, double *x_cm, double *y_cm, tldr_error *err)
{
    tldr_status st = TLDR_OK;
    if (x_cm && (st = tldr_consistent_output(m, x, NULL, "x_cm", x_cm, err))) return st;
    if (y_cm && (st = tldr_consistent_output(m, x, NULL, "y_cm", y_cm, err))) return st;
    return st;
}

tldr_status tldr_consistent_support_force(const tldr_model *m, const double *x, const double *u,
                                          double *tangential_N, double *normal_N, tldr_error *err)
{
    if (!u) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_consistent_support_force: NULL controls");
    int edge = tldr_consistent_model_mode(m) == TLDR_SUPPORT_EDGE;
    tldr_status st = TLDR_OK;
    if (tangential_N && (st = tldr_consistent_output(m, x, u, edge ? "R_t" : "T_s", tangential_N, err))) return st;
    if (normal_N && (st = tldr_consistent_output(m, x, u, edge ? "R_n" : "N_s", normal_N, err))) return st;
    return st;
}
