/* The most violated constraints of an NLP point (ocp.h tldr_ocp_worst_violations): what a failed solve reports, so
 * that "locally infeasible" comes with the rows that could not be met. */
#include "ocp/ocp_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* One candidate: a scaled violation and its description. */
static void consider(tldr_ocp_violation *list, int n, int *count, double v, int phase, int interval, double t,
                     const char *fmt, const char *a, const char *b)
{
    if (!(v > 0)) return;
    /* one entry per description: keep the worse */
    char what[80];
    snprintf(what, sizeof what, fmt, a, b);
    for (int k = 0; k < *count; k++)
        if (strcmp(list[k].what, what) == 0) {
            if (v > list[k].worst) {
                list[k] = (tldr_ocp_violation){v, phase, interval, t, ""};
                snprintf(list[k].what, sizeof list[k].what, "%s", what);
                for (; k > 0 && list[k].worst > list[k - 1].worst; k--) {
                    tldr_ocp_violation s = list[k];
                    list[k] = list[k - 1];
                    list[k - 1] = s;
                }
            }
            return;
        }
    if (*count == n && v <= list[n - 1].worst) return; /* full, and no worse than the last */
    const int at = *count < n ? (*count)++ : n - 1;
    list[at] = (tldr_ocp_violation){v, phase, interval, t, ""};
    snprintf(list[at].what, sizeof list[at].what, "%s", what);
    for (int k = at; k > 0 && list[k].worst > list[k - 1].worst; k--) { /* keep sorted, worst first */
        tldr_ocp_violation s = list[k];
        list[k] = list[k - 1];
        list[k - 1] = s;
    }
}

static double excess(double v, double lo, double hi) { return fmax(lo - v, v - hi); }

tldr_status tldr_ocp_worst_violations(tldr_ocp *o, const double *x, int n, tldr_ocp_violation *list, int *count,
                                      tldr_error *err)
{
    *count = 0;
    if (!o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: worst_violations before build");
    if (n < 1) return TLDR_OK;
    tldr_ocp_refresh_bounds(o);
    double *g = malloc(sizeof(double) * (size_t)(o->m + 1));
    if (!g) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: worst_violations: out of memory");
    tldr_status st = tldr_ocp_nlp_ops.eval_g(o, x, 1, g, err);
    if (st != TLDR_OK) {
        free(g);
        return st;
    }
    static const char *kinds[] = {"state", "control"};
    double t0 = 0;
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        const tldr_model *m = ph->model;
        const double T = x[L->var_T];
        /* variable bounds (boundary conditions included) */
        for (int q = 0; q < L->npoints; q++)
            for (int i = 0; i < L->nz; i++) {
                const int v = L->var_z0 + q * L->nz + i;
                const int is_u = i >= ph->nx;
                const double e = excess(x[v], o->x_lo[v], o->x_hi[v]) / o->x_scale[v];
                consider(list, n, count, e, p, -1, t0 + T * L->sfrac[q],
                         q == 0 || q == L->npoints - 1 ? "%s %s at a phase end (its bound or boundary condition)"
                                                       : "%s %s (its bound)",
                         kinds[is_u], m->ops->var_info(m, is_u ? TLDR_VAR_CONTROL : TLDR_VAR_STATE, is_u ? i - ph->nx : i).name);
            }
        /* the dynamics */
        for (int r = 0; r < ph->intervals * L->nsets * ph->nx; r++) {
            const int row = L->row_def0 + r, k = r / (L->nsets * ph->nx), i = r % ph->nx;
            const double e = excess(g[row], o->g_lo[row], o->g_hi[row]) / o->g_scale[row];
            const double t = t0 + T * (L->sfrac[k * L->stride] + 0.5 * L->hfrac[k]);
            consider(list, n, count, e, p, k, t, "the dynamics of %s%s", m->ops->var_info(m, TLDR_VAR_STATE, i).name, "");
        }
        for (int q = 0; q < L->npoints; q++)
            for (int j = 0; j < L->npath; j++) {
                const int row = L->row_path0 + q * L->npath + j, c = L->path_idx[j];
                const double e = excess(g[row], o->g_lo[row], o->g_hi[row]) / o->g_scale[row];
                const int up = g[row] > o->g_hi[row];
                consider(list, n, count, e, p, -1, t0 + T * L->sfrac[q], "output %s %s its bound",
                         m->ops->var_info(m, TLDR_VAR_OUTPUT, c).name, up ? "above" : "below");
            }
        for (int j = 0; j < L->nfinal; j++) {
            const int row = L->row_final0 + j;
            const double e = excess(g[row], o->g_lo[row], o->g_hi[row]) / o->g_scale[row];
            consider(list, n, count, e, p, -1, t0 + T, "output %s at the phase's end%s",
                     m->ops->var_info(m, TLDR_VAR_OUTPUT, L->final_idx[j]).name, "");
        }
        for (int r = 0; r < ph->intervals * TLDR_OCP_NSUB * L->nmid; r++) {
            const int row = L->row_mid0 + r, k = r / (TLDR_OCP_NSUB * L->nmid);
            const double e = excess(g[row], o->g_lo[row], o->g_hi[row]) / o->g_scale[row];
            consider(list, n, count, e, p, k, t0 + T * (L->sfrac[k * L->stride] + 0.5 * L->hfrac[k]),
                     "state %s between the points", m->ops->var_info(m, TLDR_VAR_STATE, L->mid_idx[r % L->nmid]).name, "");
        }
        for (int r = 0; r < (L->npoints - 1) * L->nnbr * 2; r++) {
            const int row = L->row_nbr0 + r, q = r / (2 * L->nnbr), j = (r / 2) % L->nnbr;
            const double e = excess(g[row], o->g_lo[row], o->g_hi[row]) / o->g_scale[row];
            const int v = L->nbr_var[j], is_u = v >= ph->nx;
            const char *vn = m->ops->var_info(m, is_u ? TLDR_VAR_CONTROL : TLDR_VAR_STATE, is_u ? v - ph->nx : v).name;
            consider(list, n, count, e, p, -1, t0 + T * L->sfrac[q + 1 - r % 2], "%s next to a point of %s (their product)", vn,
                     m->ops->var_info(m, TLDR_VAR_OUTPUT, L->nbr_out[j]).name);
        }
        t0 += T;
    }
    for (int row = o->row_link0; row < o->m; row++) {
        const double e = excess(g[row], o->g_lo[row], o->g_hi[row]) / o->g_scale[row];
        consider(list, n, count, e, -1, -1, NAN, "the link or jump between phases%s%s", "", "");
    }
    free(g);
    return TLDR_OK;
}
