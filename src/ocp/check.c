/* Feasibility of a solution between its collocation points: the NLP enforces bounds at the points (and, for the
 * trapezoid, on bounded states over whole intervals), but the schedule a robot executes is the interpolant. */
#include "ocp/ocp_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* Records v (already relative) if it is the worst so far. */
static void note(tldr_ocp_violation *w, double *iv, double v, int p, int k, double t, const tldr_model *m,
                 tldr_var_kind kind, int idx, int upper)
{
    if (iv && v > *iv) *iv = v;
    if (!(v > w->worst)) return;
    static const char *kinds[] = {"state", "control", "output"};
    w->worst = v;
    w->phase = p;
    w->interval = k;
    w->t_s = t;
    snprintf(w->what, sizeof w->what, "%s %s %s its %s bound", kinds[kind], m->ops->var_info(m, kind, idx).name,
             upper ? "above" : "below", upper ? "upper" : "lower");
}

static double excess(double v, double lo, double hi, int *upper)
{
    *upper = v > hi;
    return fmax(lo - v, v - hi);
}

tldr_status tldr_ocp_check_between(tldr_ocp *o, const tldr_solution *sol, int samples, double *per_interval,
                                   tldr_ocp_violation *w, tldr_error *err)
{
    *w = (tldr_ocp_violation){0, -1, -1, NAN, ""};
    if (!o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: check_between before build");
    if (samples < 2) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: check_between: samples must be >= 2 (got %d)", samples);
    if (sol->nphases != o->nphases)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: check_between: solution has %d phases, ocp %d", sol->nphases,
                              o->nphases);
    tldr_ocp_refresh_bounds(o);
    int maxz = 0, maxy = 0;
    for (int p = 0; p < o->nphases; p++) {
        if (o->lay[p].nz > maxz) maxz = o->lay[p].nz;
        if (o->lay[p].ny > maxy) maxy = o->lay[p].ny;
        if (sol->phases[p].intervals != o->phases[p].intervals)
            return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: check_between: phase %d has %d intervals, solution %d", p,
                                  o->phases[p].intervals, sol->phases[p].intervals);
    }
    double *z = malloc(sizeof(double) * (size_t)(maxz + maxy + 1));
    if (!z) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: check_between: out of memory");
    double *y = z + maxz;
    tldr_status st = TLDR_OK;
    int base = 0;
    for (int p = 0; p < o->nphases && st == TLDR_OK; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        const tldr_phase_solution *ps = &sol->phases[p];
        const tldr_model *m = ph->model;
        const double *xs = o->x_scale + L->var_z0; /* point 0's scales: the same at every point */
        for (int k = 0; k < ph->intervals && st == TLDR_OK; k++) {
            double *iv = per_interval ? per_interval + base + k : NULL;
            if (iv) *iv = 0;
            const double ta = ps->t0_s + ps->duration_s * ps->mesh[k], tb = ps->t0_s + ps->duration_s * ps->mesh[k + 1];
            for (int j = 1; j < samples; j++) {
                const double t = ta + (tb - ta) * j / samples;
                st = tldr_solution_eval_phase(sol, p, t, z, z + ph->nx, err);
                if (st == TLDR_OK) st = m->ops->eval(m, z, z + ph->nx, y, err);
                if (st != TLDR_OK) {
                    tldr_error_prefix(err, "ocp: check_between: phase %d, t = %.6g s: ", p, t);
                    break;
                }
                int up = 0;
                double v;
                for (int i = 0; i < ph->nx; i++) {
                    v = excess(z[i], ph->x_lo[i], ph->x_hi[i], &up) / xs[i];
                    note(w, iv, v, p, k, t, m, TLDR_VAR_STATE, i, up);
                }
                for (int i = 0; i < ph->nu; i++) {
                    v = excess(z[ph->nx + i], ph->u_lo[i], ph->u_hi[i], &up) / xs[ph->nx + i];
                    note(w, iv, v, p, k, t, m, TLDR_VAR_CONTROL, i, up);
                }
                for (int jj = 0; jj < L->npath; jj++) {
                    const int c = L->path_idx[jj];
                    v = excess(y[ph->nx + c], ph->c_lo[c], ph->c_hi[c], &up) / o->g_scale[L->row_path0 + jj];
                    note(w, iv, v, p, k, t, m, TLDR_VAR_OUTPUT, c, up);
                }
            }
        }
        base += ph->intervals;
    }
    free(z);
    return st;
}
