/* Multipliers carried from one mesh to another (see ocp.h): a refined problem warm-started with its primal guess
 * alone restarts the interior-point method far from the central path; with interpolated multipliers it starts
 * close to the coarse optimum's. */
#include "ocp/ocp_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void tldr_duals_free(tldr_duals *d)
{
    if (!d) return;
    for (int p = 0; p < d->nphases; p++) free(d->phases[p].sfrac); /* one block per phase */
    free(d->phases);
    free(d->rest);
    memset(d, 0, sizeof *d);
}

tldr_status tldr_ocp_duals_extract(const tldr_ocp *o, const double *lam, const double *zl, const double *zu,
                                   tldr_duals *d, tldr_error *err)
{
    memset(d, 0, sizeof *d);
    if (!o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: duals_extract before build");
    d->phases = calloc((size_t)o->nphases, sizeof *d->phases);
    d->nrest = o->m - o->row_link0;
    d->rest = malloc(sizeof(double) * (size_t)(d->nrest + 1));
    if (!d->phases || !d->rest) { tldr_duals_free(d); return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory (duals)"); }
    d->nphases = o->nphases;
    memcpy(d->rest, lam + o->row_link0, sizeof(double) * (size_t)d->nrest);
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        tldr_phase_duals *pd = &d->phases[p];
        const int np = L->npoints, nz = L->nz, nc = ph->nc, nx = ph->nx, N = ph->intervals;
        *pd = (tldr_phase_duals){nz, nc, nx, N, np, L->nsets, 0, 0, 0, 0, 0, 0, 0, zl[L->var_T], zu[L->var_T], L->nnbr, 0};
        size_t total = (size_t)np * (1 + 2 * (size_t)nz + (size_t)nc + 2 * (size_t)L->nnbr) +
                       (size_t)N * (L->nsets + 1) * nx + nc;
        double *b = calloc(total + 1, sizeof(double));
        if (!b) { tldr_duals_free(d); return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory (duals)"); }
        pd->sfrac = b; b += np;
        pd->zl = b; b += (size_t)np * nz;
        pd->zu = b; b += (size_t)np * nz;
        pd->path = b; b += (size_t)np * nc;
        pd->defect = b; b += (size_t)N * L->nsets * nx;
        pd->mid = b; b += (size_t)N * nx;
        pd->final = b; b += nc;
        pd->nbr = b;
        memcpy(pd->sfrac, L->sfrac, sizeof(double) * (size_t)np);
        for (int q = 0; q + 1 < np; q++) /* a pair's rows act over its two points: per unit time of that span */
            for (int r = 0; r < 2 * L->nnbr; r++)
                pd->nbr[(size_t)q * 2 * L->nnbr + r] =
                    lam[L->row_nbr0 + q * 2 * L->nnbr + r] / (L->sfrac[q + 1] - L->sfrac[q]);
        for (int q = 0; q < np; q++) {
            const double w = L->beta[q];
            for (int j = 0; j < nz; j++) {
                pd->zl[(size_t)q * nz + j] = zl[L->var_z0 + q * nz + j] / w;
                pd->zu[(size_t)q * nz + j] = zu[L->var_z0 + q * nz + j] / w;
            }
            for (int jj = 0; jj < L->npath; jj++)
                pd->path[(size_t)q * nc + L->path_idx[jj]] = lam[L->row_path0 + q * L->npath + jj] / w;
        }
        memcpy(pd->defect, lam + L->row_def0, sizeof(double) * (size_t)N * L->nsets * nx);
        for (int k = 0; k < N; k++)
            for (int jj = 0; jj < L->nmid; jj++)
                pd->mid[(size_t)k * nx + L->mid_idx[jj]] = lam[L->row_mid0 + k * L->nmid + jj] / L->hfrac[k];
        for (int jj = 0; jj < L->nfinal; jj++) pd->final[L->final_idx[jj]] = lam[L->row_final0 + jj];
    }
    return TLDR_OK;
}

/* Index a and weight w with sigma between sfrac[a] and sfrac[a + 1] (w the share of a + 1). */
static void bracket(const tldr_phase_duals *pd, double sigma, int *a, double *w)
{
    int lo = 0, hi = pd->npoints - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (pd->sfrac[mid] <= sigma) lo = mid;
        else hi = mid;
    }
    const double span = pd->sfrac[hi] - pd->sfrac[lo];
    *a = lo;
    *w = span > 0 ? fmin(fmax((sigma - pd->sfrac[lo]) / span, 0.0), 1.0) : 0.0;
}

/* The old interval containing fraction sigma (its points: stride 1 or 2). */
static int old_interval(const tldr_phase_duals *pd, double sigma)
{
    int a;
    double w;
    bracket(pd, sigma, &a, &w);
    int k = pd->nsets == 2 ? a / 2 : a;
    return k >= pd->intervals ? pd->intervals - 1 : k;
}

tldr_status tldr_ocp_duals_guess(const tldr_ocp *o, const tldr_duals *d, double *lam, double *zl, double *zu,
                                 tldr_error *err)
{
    if (!o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: duals_guess before build");
    if (d->nphases != o->nphases || d->nrest != o->m - o->row_link0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: duals_guess: %d phases / %d link rows, ocp has %d / %d",
                              d->nphases, d->nrest, o->nphases, o->m - o->row_link0);
    memcpy(lam + o->row_link0, d->rest, sizeof(double) * (size_t)d->nrest);
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        const tldr_phase_duals *pd = &d->phases[p];
        const int nz = L->nz, nc = ph->nc, nx = ph->nx;
        if (pd->nz != nz || pd->nc != nc || pd->nsets != L->nsets || pd->nnbr != L->nnbr)
            return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: duals_guess: phase %d has other dimensions", p);
        zl[L->var_T] = pd->zl_T;
        zu[L->var_T] = pd->zu_T;
        for (int q = 0; q < L->npoints; q++) {
            int a;
            double w;
            bracket(pd, L->sfrac[q], &a, &w);
            const int b = a + 1 < pd->npoints ? a + 1 : a;
            const double beta = L->beta[q];
            for (int j = 0; j < nz; j++) {
                zl[L->var_z0 + q * nz + j] = beta * ((1 - w) * pd->zl[(size_t)a * nz + j] + w * pd->zl[(size_t)b * nz + j]);
                zu[L->var_z0 + q * nz + j] = beta * ((1 - w) * pd->zu[(size_t)a * nz + j] + w * pd->zu[(size_t)b * nz + j]);
            }
            for (int jj = 0; jj < L->npath; jj++) {
                const int c = L->path_idx[jj];
                lam[L->row_path0 + q * L->npath + jj] =
                    beta * ((1 - w) * pd->path[(size_t)a * nc + c] + w * pd->path[(size_t)b * nc + c]);
            }
            if (q + 1 == L->npoints) continue;
            /* the old pair containing the middle of the new one */
            int ka;
            double wk;
            bracket(pd, 0.5 * (L->sfrac[q] + L->sfrac[q + 1]), &ka, &wk);
            if (ka + 1 >= pd->npoints) ka = pd->npoints - 2;
            const double span = L->sfrac[q + 1] - L->sfrac[q];
            for (int r = 0; r < 2 * L->nnbr; r++)
                lam[L->row_nbr0 + q * 2 * L->nnbr + r] = span * pd->nbr[(size_t)ka * 2 * L->nnbr + r];
        }
        for (int k = 0; k < ph->intervals; k++) {
            const double mid = L->sfrac[L->stride * k] + 0.5 * L->hfrac[k];
            const int ko = old_interval(pd, mid);
            memcpy(lam + L->row_def0 + (size_t)k * L->nsets * nx, pd->defect + (size_t)ko * pd->nsets * nx,
                   sizeof(double) * (size_t)L->nsets * nx);
            for (int jj = 0; jj < L->nmid; jj++)
                lam[L->row_mid0 + k * L->nmid + jj] = L->hfrac[k] * pd->mid[(size_t)ko * nx + L->mid_idx[jj]];
        }
        for (int jj = 0; jj < L->nfinal; jj++) lam[L->row_final0 + jj] = pd->final[L->final_idx[jj]];
    }
    return TLDR_OK;
}
