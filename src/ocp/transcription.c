/* NLP callbacks of the collocation transcription: objective, defects, path rows, links, and their exact
 * derivatives assembled from the model's dense per-point derivatives (see ocp.h for the formulation).
 *
 * Defect row (interval k, set s, state i):  sum_o alpha_o x_{q+o}[i] + T hfrac_k sum_o gamma_o f_{q+o}[i]
 * Objective:                                sum_p w_T T_p + T_p sum_q beta_q L(y_q)
 * Both are linear in T, which keeps the T-T Hessian entry zero and makes T-z entries first derivatives. */
#include "ocp/ocp_internal.h"

#include <math.h>
#include <string.h>

static const double *point_z(const tldr_ocp *o, const phase_layout *L, const double *x, int q)
{
    (void)o;
    return x + L->var_z0 + (size_t)q * L->nz;
}

tldr_status tldr_ocp_eval_points(tldr_ocp *o, const double *x, int new_x, int want_jac, tldr_error *err)
{
    if (new_x || memcmp(x, o->x_cached, sizeof(double) * (size_t)o->n) != 0) {
        memcpy(o->x_cached, x, sizeof(double) * (size_t)o->n);
        o->have_y = o->have_J = 0;
    }
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        phase_layout *L = &o->lay[p];
        const tldr_model *m = ph->model;
        for (int q = 0; q < L->npoints; q++) {
            const double *z = point_z(o, L, x, q);
            tldr_status st = TLDR_OK;
            if (!o->have_y) st = m->ops->eval(m, z, z + ph->nx, L->y + (size_t)q * L->ny, err);
            if (st == TLDR_OK && want_jac && !o->have_J)
                st = m->ops->jac(m, z, z + ph->nx, L->J + (size_t)q * L->ny * L->nz, err);
            if (st != TLDR_OK) {
                o->have_y = o->have_J = 0;
                return tldr_error_prefix(err, "phase %d, point %d: ", p, q);
            }
        }
    }
    o->have_y = 1;
    if (want_jac) o->have_J = 1;
    return TLDR_OK;
}

/* L(y) for y = (z, c) with c the model outputs at this point. */
static double lagrange_value(const tldr_phase *ph, const double *z, const double *c)
{
    const int nz = ph->nx + ph->nu;
    double s = 0;
    for (int j = 0; j < nz; j++) s += (ph->lag_lin[j] + ph->lag_quad[j] * z[j]) * z[j];
    for (int k = 0; k < ph->nc; k++) s += (ph->lag_lin[nz + k] + ph->lag_quad[nz + k] * c[k]) * c[k];
    return s;
}

/* grad_z L at a point: dense nz vector. */
static void lagrange_grad(const tldr_phase *ph, const phase_layout *L, const double *z, const double *y,
                          const double *J, double *g)
{
    const int nx = ph->nx, nz = L->nz;
    for (int j = 0; j < nz; j++) g[j] = ph->lag_lin[j] + 2 * ph->lag_quad[j] * z[j];
    for (int k = 0; k < ph->nc; k++) {
        double a = ph->lag_lin[nz + k] + 2 * ph->lag_quad[nz + k] * y[nx + k];
        if (a == 0) continue;
        const double *row = J + (size_t)(nx + k) * nz;
        for (int j = 0; j < nz; j++) g[j] += a * row[j];
    }
}

/* The control-rate penalty of a phase: sum_j w_j sum_q (u_{q+1,j} - u_{q,j})^2 / ds_q (ocp.h, rate_quad). */
static double rate_value(const tldr_phase *ph, const phase_layout *L, const double *x)
{
    double s = 0;
    for (int q = 0; q + 1 < L->npoints; q++) {
        const double ds = L->sfrac[q + 1] - L->sfrac[q];
        const double *za = x + L->var_z0 + (size_t)q * L->nz, *zb = za + L->nz;
        for (int jj = 0; jj < L->nrate; jj++) {
            const int j = ph->nx + L->rate_idx[jj];
            const double d = zb[j] - za[j];
            s += ph->rate_quad[L->rate_idx[jj]] * d * d / ds;
        }
    }
    return s;
}

static int lagrange_active(const tldr_phase *ph)
{
    for (int j = 0; j < ph->nx + ph->nu + ph->nc; j++)
        if (ph->lag_lin[j] != 0 || ph->lag_quad[j] != 0) return 1;
    return 0;
}

static tldr_status eval_f(void *ctx, const double *x, int new_x, double *f, tldr_error *err)
{
    tldr_ocp *o = ctx;
    tldr_status st = tldr_ocp_eval_points(o, x, new_x, 0, err);
    if (st != TLDR_OK) return st;
    double s = 0;
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        const double T = x[L->var_T];
        s += ph->mayer_duration * T;
        if (L->nrate) s += rate_value(ph, L, x);
        if (!lagrange_active(ph)) continue;
        double integral = 0;
        for (int q = 0; q < L->npoints; q++)
            integral += L->beta[q] * lagrange_value(ph, point_z(o, L, x, q), L->y + (size_t)q * L->ny + ph->nx);
        s += T * integral;
    }
    *f = s;
    return isfinite(s) ? TLDR_OK : tldr_error_set(err, TLDR_ERR_NUMERIC, "ocp: objective is not finite");
}

static tldr_status eval_grad_f(void *ctx, const double *x, int new_x, double *grad, tldr_error *err)
{
    tldr_ocp *o = ctx;
    memset(grad, 0, sizeof(double) * (size_t)o->n);
    int need_jac = 0;
    for (int p = 0; p < o->nphases; p++) need_jac |= lagrange_active(&o->phases[p]);
    tldr_status st = tldr_ocp_eval_points(o, x, new_x, need_jac, err);
    if (st != TLDR_OK) return st;
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        phase_layout *L = &o->lay[p];
        const double T = x[L->var_T];
        grad[L->var_T] = ph->mayer_duration;
        for (int q = 0; q + 1 < L->npoints && L->nrate; q++) { /* control-rate penalty */
            const double ds = L->sfrac[q + 1] - L->sfrac[q];
            const size_t a = (size_t)L->var_z0 + (size_t)q * L->nz, b = a + L->nz;
            for (int jj = 0; jj < L->nrate; jj++) {
                const int j = ph->nx + L->rate_idx[jj];
                const double g = 2 * ph->rate_quad[L->rate_idx[jj]] * (x[b + j] - x[a + j]) / ds;
                grad[b + j] += g;
                grad[a + j] -= g;
            }
        }
        if (!lagrange_active(ph)) continue;
        for (int q = 0; q < L->npoints; q++) {
            const double *z = point_z(o, L, x, q), *y = L->y + (size_t)q * L->ny;
            grad[L->var_T] += L->beta[q] * lagrange_value(ph, z, y + ph->nx);
            lagrange_grad(ph, L, z, y, L->J + (size_t)q * L->ny * L->nz, L->grad);
            double *gz = grad + L->var_z0 + (size_t)q * L->nz;
            for (int j = 0; j < L->nz; j++) gz[j] += T * L->beta[q] * L->grad[j];
        }
    }
    return TLDR_OK;
}

static tldr_status eval_g(void *ctx, const double *x, int new_x, double *g, tldr_error *err)
{
    tldr_ocp *o = ctx;
    tldr_status st = tldr_ocp_eval_points(o, x, new_x, 0, err);
    if (st != TLDR_OK) return st;
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        const int nx = ph->nx;
        const double T = x[L->var_T];
        for (int k = 0; k < ph->intervals; k++)
            for (int s = 0; s < L->nsets; s++) {
                const defect_set *d = &L->sets[s];
                double *row = g + L->row_def0 + (size_t)(k * L->nsets + s) * nx;
                for (int i = 0; i < nx; i++) row[i] = 0;
                for (int off = 0; off < L->noffsets; off++) {
                    int q = L->stride * k + off;
                    const double *z = point_z(o, L, x, q), *f = L->y + (size_t)q * L->ny;
                    const double Tg = T * L->hfrac[k] * d->gamma[off];
                    for (int i = 0; i < nx; i++) row[i] += d->alpha[off] * z[i] + Tg * f[i];
                }
            }
        for (int q = 0; q < L->npoints; q++)
            for (int j = 0; j < L->npath; j++)
                g[L->row_path0 + q * L->npath + j] = L->y[(size_t)q * L->ny + nx + L->path_idx[j]];
        for (int j = 0; j < L->nfinal; j++)
            g[L->row_final0 + j] = L->y[(size_t)(L->npoints - 1) * L->ny + nx + L->final_idx[j]];
        for (int k = 0; k < ph->intervals && L->nmid; k++)
            for (int m = 0; m < TLDR_OCP_NSUB; m++)
                for (int j = 0; j < L->nmid; j++) {
                    const int i = L->mid_idx[j];
                    double v = 0;
                    for (int off = 0; off < 2; off++) {
                        const int q = k + off;
                        v += L->midset[m].alpha[off] * point_z(o, L, x, q)[i] +
                             T * L->hfrac[k] * L->midset[m].gamma[off] * L->y[(size_t)q * L->ny + i];
                    }
                    g[L->row_mid0 + (k * TLDR_OCP_NSUB + m) * L->nmid + j] = v;
                }
        for (int q = 0; q + 1 < L->npoints; q++)
            for (int j = 0; j < L->nnbr; j++) {
                const int v = L->nbr_var[j], c = nx + L->nbr_out[j], r = L->row_nbr0 + (q * L->nnbr + j) * 2;
                g[r] = point_z(o, L, x, q + 1)[v] * L->y[(size_t)q * L->ny + c];
                g[r + 1] = point_z(o, L, x, q)[v] * L->y[(size_t)(q + 1) * L->ny + c];
            }
    }
    for (int k = 0; k < o->nlinks; k++) {
        const ocp_link *lk = &o->links[k];
        const phase_layout *A = &o->lay[lk->to_phase - 1], *B = &o->lay[lk->to_phase];
        g[o->row_link0 + k] = point_z(o, B, x, 0)[lk->to_state] - point_z(o, A, x, A->npoints - 1)[lk->from_state];
    }
    for (int k = 0; k < o->njumps; k++) {
        ocp_jump *j = &o->jumps[k];
        const phase_layout *A = &o->lay[j->to_phase - 1], *B = &o->lay[j->to_phase];
        const double *xa = point_z(o, A, x, A->npoints - 1), *xb = point_z(o, B, x, 0);
        st = j->map->ops->eval(j->map, xa, xa, j->y, err);
        if (st != TLDR_OK) return tldr_error_prefix(err, "jump map into phase %d: ", j->to_phase);
        for (int i = 0; i < j->nx; i++) g[j->row0 + i] = xb[i] - j->y[i];
    }
    for (int r = 0; r < o->m; r++)
        if (!isfinite(g[r])) return tldr_error_set(err, TLDR_ERR_NUMERIC, "ocp: constraint row %d is not finite", r);
    return TLDR_OK;
}

/* Emits one Jacobian entry: structure (row/col) or value, never both in one walk. */
#define EMIT(r, c, v)                                          \
    do {                                                       \
        if (row) { row[n] = (r); col[n] = (c); }               \
        if (values) values[n] = (v);                           \
        n++;                                                   \
    } while (0)

/* One row sum_o alpha_o x_{q+o}[i] + T hfrac_k sum_o gamma_o f_{q+o}[i] (q = stride k): T column first, then each
 * point's columns. Structure (row/col) or values; returns the number of entries. */
static int emit_linear_dyn_row(const phase_layout *L, const defect_set *d, int noffsets, int k, int stride, int i,
                               int r, double T, int *row, int *col, double *values)
{
    const int nz = L->nz;
    const double hk = L->hfrac[k];
    int n = 0;
    double dT = 0;
    if (values)
        for (int off = 0; off < noffsets; off++) dT += hk * d->gamma[off] * L->y[(size_t)(stride * k + off) * L->ny + i];
    EMIT(r, L->var_T, dT);
    for (int off = 0; off < noffsets; off++) {
        int q = stride * k + off, c0 = L->var_z0 + q * nz;
        const unsigned char *mrow = L->jmask + (size_t)i * nz;
        const double *Jrow = values ? L->J + ((size_t)q * L->ny + i) * nz : NULL;
        for (int j = 0; j < nz; j++) {
            int lin = (j == i && d->alpha[off] != 0), dyn = (mrow[j] && d->gamma[off] != 0);
            if (!lin && !dyn) continue;
            EMIT(r, c0 + j, values ? (lin ? d->alpha[off] : 0) + (dyn ? T * hk * d->gamma[off] * Jrow[j] : 0) : 0);
        }
    }
    return n;
}

void tldr_ocp_jac_walk(tldr_ocp *o, const double *x, int *row, int *col, double *values, int *count)
{
    int n = 0;
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        const int nx = ph->nx, nz = L->nz;
        const double T = values ? x[L->var_T] : 0;
        for (int k = 0; k < ph->intervals; k++)
            for (int s = 0; s < L->nsets; s++) {
                const defect_set *d = &L->sets[s];
                for (int i = 0; i < nx; i++)
                    n += emit_linear_dyn_row(L, d, L->noffsets, k, L->stride, i, L->row_def0 + (k * L->nsets + s) * nx + i,
                                             T, row ? row + n : NULL, col ? col + n : NULL, values ? values + n : NULL);
            }
        for (int q = 0; q < L->npoints; q++)
            for (int jj = 0; jj < L->npath; jj++) {
                int r = L->row_path0 + q * L->npath + jj, out = nx + L->path_idx[jj], c0 = L->var_z0 + q * nz;
                const unsigned char *mrow = L->jmask + (size_t)out * nz;
                const double *Jrow = values ? L->J + ((size_t)q * L->ny + out) * nz : NULL;
                for (int j = 0; j < nz; j++)
                    if (mrow[j]) EMIT(r, c0 + j, values ? Jrow[j] : 0);
            }
        for (int jj = 0; jj < L->nfinal; jj++) {
            int q = L->npoints - 1, r = L->row_final0 + jj, out = nx + L->final_idx[jj], c0 = L->var_z0 + q * nz;
            const unsigned char *mrow = L->jmask + (size_t)out * nz;
            const double *Jrow = values ? L->J + ((size_t)q * L->ny + out) * nz : NULL;
            for (int j = 0; j < nz; j++)
                if (mrow[j]) EMIT(r, c0 + j, values ? Jrow[j] : 0);
        }
        for (int k = 0; k < ph->intervals; k++)
            for (int m = 0; m < TLDR_OCP_NSUB; m++)
                for (int jj = 0; jj < L->nmid; jj++)
                    n += emit_linear_dyn_row(L, &L->midset[m], 2, k, 1, L->mid_idx[jj],
                                             L->row_mid0 + (k * TLDR_OCP_NSUB + m) * L->nmid + jj, T,
                                             row ? row + n : NULL, col ? col + n : NULL, values ? values + n : NULL);
        /* neighbour products: the variable's column at one point, the output's at the other */
        for (int q = 0; q + 1 < L->npoints; q++)
            for (int jj = 0; jj < L->nnbr; jj++)
                for (int side = 0; side < 2; side++) {
                    const int r = L->row_nbr0 + (q * L->nnbr + jj) * 2 + side, v = L->nbr_var[jj];
                    const int out = nx + L->nbr_out[jj], qv = side ? q : q + 1, qc = side ? q + 1 : q;
                    const double zv = values ? x[L->var_z0 + (size_t)qv * nz + v] : 0;
                    EMIT(r, L->var_z0 + qv * nz + v, values ? L->y[(size_t)qc * L->ny + out] : 0);
                    const unsigned char *mrow = L->jmask + (size_t)out * nz;
                    const double *Jrow = values ? L->J + ((size_t)qc * L->ny + out) * nz : NULL;
                    for (int j = 0; j < nz; j++)
                        if (mrow[j]) EMIT(r, L->var_z0 + qc * nz + j, values ? zv * Jrow[j] : 0);
                }
    }
    for (int k = 0; k < o->nlinks; k++) {
        const ocp_link *lk = &o->links[k];
        const phase_layout *A = &o->lay[lk->to_phase - 1], *B = &o->lay[lk->to_phase];
        EMIT(o->row_link0 + k, B->var_z0 + lk->to_state, 1.0);
        EMIT(o->row_link0 + k, A->var_z0 + (A->npoints - 1) * A->nz + lk->from_state, -1.0);
    }
    for (int k = 0; k < o->njumps; k++) {
        ocp_jump *j = &o->jumps[k];
        const phase_layout *A = &o->lay[j->to_phase - 1], *B = &o->lay[j->to_phase];
        const int ca = A->var_z0 + (A->npoints - 1) * A->nz, nxj = j->nx;
        if (values) { /* the map's Jacobian at this x (its evaluation was checked by eval_g) */
            const double *xa = x + ca;
            tldr_error e;
            if (j->map->ops->jac(j->map, xa, xa, j->J, &e) != TLDR_OK)
                for (int q = 0; q < tldr_model_ny(j->map) * nxj; q++) j->J[q] = NAN;
        }
        for (int i = 0; i < nxj; i++) {
            EMIT(j->row0 + i, B->var_z0 + i, 1.0);
            for (int c = 0; c < nxj; c++)
                if (j->jmask[i * nxj + c]) EMIT(j->row0 + i, ca + c, values ? -j->J[i * nxj + c] : 0);
        }
    }
    *count = n;
}

static tldr_status eval_jac_g(void *ctx, const double *x, int new_x, double *values, tldr_error *err)
{
    tldr_ocp *o = ctx;
    tldr_status st = tldr_ocp_eval_points(o, x, new_x, 1, err);
    if (st != TLDR_OK) return st;
    int count = 0;
    tldr_ocp_jac_walk(o, x, NULL, NULL, values, &count);
    return TLDR_OK;
}

/* Hessian structure; eval_h emits values in exactly this order (per point: block entries, then T coupling). */
void tldr_ocp_hess_structure(const tldr_ocp *o, int *row, int *col, int *count)
{
    int n = 0;
    for (int p = 0; p < o->nphases; p++) {
        const phase_layout *L = &o->lay[p];
        for (int q = 0; q < L->npoints; q++) {
            int c0 = L->var_z0 + q * L->nz;
            for (int e = 0; e < L->nhb; e++, n++)
                if (row) { row[n] = c0 + L->hb_i[e]; col[n] = c0 + L->hb_j[e]; }
            for (int e = 0; e < L->nhc; e++, n++)
                if (row) { row[n] = c0 + L->hc_j[e]; col[n] = L->var_T; }
        }
        /* control-rate penalty: (u_q, u_q), (u_{q+1}, u_{q+1}), (u_{q+1}, u_q) per pair; duplicates are summed */
        for (int q = 0; q + 1 < L->npoints; q++)
            for (int jj = 0; jj < L->nrate; jj++, n += 3)
                if (row) {
                    const int a = L->var_z0 + q * L->nz + o->phases[p].nx + L->rate_idx[jj], b = a + L->nz;
                    row[n] = col[n] = a;
                    row[n + 1] = col[n + 1] = b;
                    row[n + 2] = b;
                    col[n + 2] = a;
                }
        /* neighbour products: (variable at one point, output's columns at the other); point q+1 is the row */
        const tldr_phase *ph = &o->phases[p];
        for (int q = 0; q + 1 < L->npoints; q++)
            for (int jj = 0; jj < L->nnbr; jj++) {
                const unsigned char *mrow = L->jmask + (size_t)(ph->nx + L->nbr_out[jj]) * L->nz;
                const int a = L->var_z0 + q * L->nz, b = a + L->nz, v = L->nbr_var[jj];
                for (int side = 0; side < 2; side++)
                    for (int j = 0; j < L->nz; j++)
                        if (mrow[j]) {
                            if (row) {
                                row[n] = side ? b + j : b + v;
                                col[n] = side ? a + v : a + j;
                            }
                            n++;
                        }
            }
    }
    for (int k = 0; k < o->njumps; k++) { /* may repeat entries of the block above: Ipopt sums duplicates */
        const ocp_jump *j = &o->jumps[k];
        const phase_layout *A = &o->lay[j->to_phase - 1];
        const int ca = A->var_z0 + (A->npoints - 1) * A->nz;
        for (int e = 0; e < j->nhb; e++, n++)
            if (row) { row[n] = ca + j->hb_i[e]; col[n] = ca + j->hb_j[e]; }
    }
    *count = n;
}

/* Hessian of the Lagrangian at one point: block (into L->H, dense nz x nz) and T coupling (into L->v, nz). */
static tldr_status point_hessian(const tldr_ocp *o, int p, const tldr_phase *ph, phase_layout *L, const double *x, int q,
                                 double sigma, const double *lambda, tldr_error *err)
{
    const int nx = ph->nx, nz = L->nz, ny = L->ny;
    const double T = x[L->var_T];
    const double *z = point_z(o, L, x, q), *y = L->y + (size_t)q * ny, *J = L->J + (size_t)q * ny * nz;
    const double *dw = L->dynw + (size_t)q * nx;
    const int lag = lagrange_active(ph);
    const double sb = sigma * L->beta[q]; /* objective weight of this point, per unit T */
    for (int i = 0; i < nx; i++) L->w[i] = T * dw[i];
    for (int k = 0; k < ph->nc; k++)
        L->w[nx + k] = lag ? sb * T * (ph->lag_lin[nz + k] + 2 * ph->lag_quad[nz + k] * y[nx + k]) : 0;
    for (int jj = 0; jj < L->npath; jj++) L->w[nx + L->path_idx[jj]] += lambda[L->row_path0 + q * L->npath + jj];
    if (q == L->npoints - 1)
        for (int jj = 0; jj < L->nfinal; jj++) L->w[nx + L->final_idx[jj]] += lambda[L->row_final0 + jj];
    for (int jj = 0; jj < L->nnbr; jj++) { /* the output's curvature, weighted by the neighbour's variable */
        const int v = L->nbr_var[jj], c = nx + L->nbr_out[jj];
        if (q + 1 < L->npoints)
            L->w[c] += lambda[L->row_nbr0 + (q * L->nnbr + jj) * 2] * point_z(o, L, x, q + 1)[v];
        if (q > 0) L->w[c] += lambda[L->row_nbr0 + ((q - 1) * L->nnbr + jj) * 2 + 1] * point_z(o, L, x, q - 1)[v];
    }
    tldr_status st = ph->model->ops->hess(ph->model, z, z + nx, L->w, L->H, err);
    if (st != TLDR_OK) return tldr_error_prefix(err, "phase %d, point %d: Hessian: ", p, q);
    if (lag) {
        for (int j = 0; j < nz; j++) L->H[j * nz + j] += 2 * sb * T * ph->lag_quad[j];
        for (int k = 0; k < ph->nc; k++) {
            double a = 2 * sb * T * ph->lag_quad[nz + k];
            if (a == 0) continue;
            const double *r = J + (size_t)(nx + k) * nz;
            for (int i = 0; i < nz; i++)
                if (r[i] != 0)
                    for (int j = 0; j < nz; j++) L->H[i * nz + j] += a * r[i] * r[j];
        }
    }
    /* T coupling: d/dT of the gradient w.r.t. z = sum_i dynw_i grad f_i + sigma beta grad L */
    for (int j = 0; j < nz; j++) L->v[j] = 0;
    for (int i = 0; i < nx; i++) {
        if (dw[i] == 0) continue;
        const double *r = J + (size_t)i * nz;
        for (int j = 0; j < nz; j++) L->v[j] += dw[i] * r[j];
    }
    if (lag) {
        lagrange_grad(ph, L, z, y, J, L->grad);
        for (int j = 0; j < nz; j++) L->v[j] += sb * L->grad[j];
    }
    return TLDR_OK;
}

static tldr_status eval_h(void *ctx, const double *x, int new_x, double sigma, const double *lambda, int new_lambda,
                          double *values, tldr_error *err)
{
    (void)new_lambda;
    tldr_ocp *o = ctx;
    tldr_status st = tldr_ocp_eval_points(o, x, new_x, 1, err);
    if (st != TLDR_OK) return st;
    int n = 0;
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        phase_layout *L = &o->lay[p];
        const int nx = ph->nx, nz = L->nz;
        /* gather sum of lambda * gamma per point and state */
        memset(L->dynw, 0, sizeof(double) * (size_t)L->npoints * nx);
        for (int k = 0; k < ph->intervals; k++)
            for (int s = 0; s < L->nsets; s++) {
                const defect_set *d = &L->sets[s];
                const double *lam = lambda + L->row_def0 + (size_t)(k * L->nsets + s) * nx;
                for (int off = 0; off < L->noffsets; off++) {
                    if (d->gamma[off] == 0) continue;
                    double *dw = L->dynw + (size_t)(L->stride * k + off) * nx;
                    const double g = L->hfrac[k] * d->gamma[off];
                    for (int i = 0; i < nx; i++) dw[i] += lam[i] * g;
                }
            }
        for (int k = 0; k < ph->intervals; k++)
            for (int m = 0; m < TLDR_OCP_NSUB; m++)
                for (int jj = 0; jj < L->nmid; jj++) {
                    const double lam = lambda[L->row_mid0 + (k * TLDR_OCP_NSUB + m) * L->nmid + jj];
                    const int i = L->mid_idx[jj];
                    for (int off = 0; off < 2; off++)
                        L->dynw[(size_t)(k + off) * nx + i] += lam * L->hfrac[k] * L->midset[m].gamma[off];
                }
        for (int q = 0; q < L->npoints; q++) {
            st = point_hessian(o, p, ph, L, x, q, sigma, lambda, err);
            if (st != TLDR_OK) return st;
            for (int e = 0; e < L->nhb; e++) values[n++] = L->H[L->hb_i[e] * nz + L->hb_j[e]];
            for (int e = 0; e < L->nhc; e++) values[n++] = L->v[L->hc_j[e]];
        }
        for (int q = 0; q + 1 < L->npoints; q++)
            for (int jj = 0; jj < L->nrate; jj++) {
                const double c = 2 * sigma * ph->rate_quad[L->rate_idx[jj]] / (L->sfrac[q + 1] - L->sfrac[q]);
                values[n++] = c;
                values[n++] = c;
                values[n++] = -c;
            }
        for (int q = 0; q + 1 < L->npoints; q++)
            for (int jj = 0; jj < L->nnbr; jj++) {
                const int out = nx + L->nbr_out[jj];
                const unsigned char *mrow = L->jmask + (size_t)out * nz;
                for (int side = 0; side < 2; side++) {
                    const double mu = lambda[L->row_nbr0 + (q * L->nnbr + jj) * 2 + side];
                    const double *Jrow = L->J + ((size_t)(side ? q + 1 : q) * L->ny + out) * nz;
                    for (int j = 0; j < nz; j++)
                        if (mrow[j]) values[n++] = mu * Jrow[j];
                }
            }
    }
    for (int k = 0; k < o->njumps; k++) {
        ocp_jump *j = &o->jumps[k];
        const phase_layout *A = &o->lay[j->to_phase - 1];
        const double *xa = point_z(o, A, x, A->npoints - 1);
        for (int i = 0; i < j->nx; i++) j->w[i] = -lambda[j->row0 + i]; /* rows are x_next - J(x_prev) */
        st = j->map->ops->hess(j->map, xa, xa, j->w, j->H, err);
        if (st != TLDR_OK) return tldr_error_prefix(err, "jump map into phase %d: Hessian: ", j->to_phase);
        for (int e = 0; e < j->nhb; e++) values[n++] = j->H[j->hb_i[e] * j->nx + j->hb_j[e]];
    }
    return TLDR_OK;
}

const tldr_nlp_ops tldr_ocp_nlp_ops = {
    .eval_f = eval_f,
    .eval_grad_f = eval_grad_f,
    .eval_g = eval_g,
    .eval_jac_g = eval_jac_g,
    .eval_h = eval_h,
};
