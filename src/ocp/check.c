/* Feasibility of a solution between its collocation points: the NLP enforces bounds at the points (and, for the
 * trapezoid, on bounded states over whole intervals), but the schedule a robot executes is the interpolant. */
#include "ocp/ocp_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The worst sample of one bounded quantity of one phase and side (its slot). */
typedef struct quantity_worst {
    double v;
    int interval;
    double t_s;
} quantity_worst;

/* A phase's slots: lower and upper side of every state, control and bounded path output, in that order. */
static int slots_of(const tldr_phase *ph, const phase_layout *L) { return 2 * (ph->nx + ph->nu + L->npath); }

static void describe(tldr_ocp_violation *w, const tldr_model *m, tldr_var_kind kind, int idx, int upper)
{
    static const char *kinds[] = {"state", "control", "output"};
    snprintf(w->what, sizeof w->what, "%s %s %s its %s bound", kinds[kind], m->ops->var_info(m, kind, idx).name,
             upper ? "above" : "below", upper ? "upper" : "lower");
}

/* Records v (already relative) if it is the worst so far: overall, of its interval (iv) and of its slot (q, if not
 * NULL). */
static void note(tldr_ocp_violation *w, double *iv, quantity_worst *q, double v, int p, int k, double t,
                 const tldr_model *m, tldr_var_kind kind, int idx, int upper)
{
    if (iv && v > *iv) *iv = v;
    if (q && v > q->v) *q = (quantity_worst){v, k, t};
    if (!(v > w->worst)) return;
    w->worst = v;
    w->phase = p;
    w->interval = k;
    w->t_s = t;
    describe(w, m, kind, idx, upper);
}

static double excess(double v, double lo, double hi, int *upper)
{
    *upper = v > hi;
    return fmax(lo - v, v - hi);
}

/* Inserts e into each[0 .. *count) (worst first, at most cap entries). An entry with e's description (the same
 * quantity in an earlier phase) keeps the worse of the two. */
static void insert_each(tldr_ocp_violation *each, int cap, int *count, const tldr_ocp_violation *e)
{
    int n = *count;
    for (int j = 0; j < n; j++)
        if (strcmp(each[j].what, e->what) == 0) {
            if (!(e->worst > each[j].worst)) return;
            memmove(each + j, each + j + 1, sizeof *each * (size_t)(n - j - 1)); /* re-inserted below */
            n--;
            break;
        }
    int at = n;
    while (at > 0 && e->worst > each[at - 1].worst) at--;
    if (at >= cap) {
        *count = n;
        return;
    }
    if (n == cap) n--; /* the least bad entry drops out */
    memmove(each + at + 1, each + at, sizeof *each * (size_t)(n - at));
    each[at] = *e;
    *count = n + 1;
}

/* Phase p's violated slots into each. */
static void collect_each(const tldr_ocp *o, int p, const quantity_worst *q, tldr_ocp_violation *each, int cap,
                         int *count)
{
    const tldr_phase *ph = &o->phases[p];
    const phase_layout *L = &o->lay[p];
    for (int s = 0; s < slots_of(ph, L); s++) {
        if (!(q[s].v > 0)) continue;
        const int item = s / 2, upper = s % 2;
        tldr_ocp_violation e = {q[s].v, p, q[s].interval, q[s].t_s, ""};
        if (item < ph->nx) describe(&e, ph->model, TLDR_VAR_STATE, item, upper);
        else if (item < ph->nx + ph->nu) describe(&e, ph->model, TLDR_VAR_CONTROL, item - ph->nx, upper);
        else describe(&e, ph->model, TLDR_VAR_OUTPUT, L->path_idx[item - ph->nx - ph->nu], upper);
        insert_each(each, cap, count, &e);
    }
}

tldr_status tldr_ocp_check_between_each(tldr_ocp *o, const tldr_solution *sol, int samples, double *per_interval,
                                        tldr_ocp_violation *w, tldr_ocp_violation *each, int cap, int *count,
                                        tldr_error *err)
{
    *w = (tldr_ocp_violation){0, -1, -1, NAN, ""};
    if (count) *count = 0;
    if (!o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: check_between before build");
    if (samples < 2) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: check_between: samples must be >= 2 (got %d)", samples);
    if (each && (cap < 1 || !count))
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: check_between: each needs cap >= 1 and count (got cap %d)",
                              cap);
    if (sol->nphases != o->nphases)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: check_between: solution has %d phases, ocp %d", sol->nphases,
                              o->nphases);
    tldr_ocp_refresh_bounds(o);
    int maxz = 0, maxy = 0, maxslot = 0;
    for (int p = 0; p < o->nphases; p++) {
        if (o->lay[p].nz > maxz) maxz = o->lay[p].nz;
        if (o->lay[p].ny > maxy) maxy = o->lay[p].ny;
        if (slots_of(&o->phases[p], &o->lay[p]) > maxslot) maxslot = slots_of(&o->phases[p], &o->lay[p]);
        if (sol->phases[p].intervals != o->phases[p].intervals)
            return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: check_between: phase %d has %d intervals, solution %d", p,
                                  o->phases[p].intervals, sol->phases[p].intervals);
    }
    double *z = malloc(sizeof(double) * (size_t)(maxz + maxy + 1));
    quantity_worst *q = each ? malloc(sizeof *q * (size_t)(maxslot + 1)) : NULL;
    if (!z || (each && !q)) {
        free(z);
        free(q);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: check_between: out of memory");
    }
    double *y = z + maxz;
    tldr_status st = TLDR_OK;
    int base = 0;
    for (int p = 0; p < o->nphases && st == TLDR_OK; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        const tldr_phase_solution *ps = &sol->phases[p];
        const tldr_model *m = ph->model;
        const double *xs = o->x_scale + L->var_z0; /* point 0's scales: the same at every point */
        if (q) memset(q, 0, sizeof *q * (size_t)slots_of(ph, L));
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
                    note(w, iv, q ? q + 2 * i + up : NULL, v, p, k, t, m, TLDR_VAR_STATE, i, up);
                }
                for (int i = 0; i < ph->nu; i++) {
                    v = excess(z[ph->nx + i], ph->u_lo[i], ph->u_hi[i], &up) / xs[ph->nx + i];
                    note(w, iv, q ? q + 2 * (ph->nx + i) + up : NULL, v, p, k, t, m, TLDR_VAR_CONTROL, i, up);
                }
                for (int jj = 0; jj < L->npath; jj++) {
                    const int c = L->path_idx[jj];
                    v = excess(y[ph->nx + c], ph->c_lo[c], ph->c_hi[c], &up) / o->g_scale[L->row_path0 + jj];
                    note(w, iv, q ? q + 2 * (ph->nx + ph->nu + jj) + up : NULL, v, p, k, t, m, TLDR_VAR_OUTPUT, c, up);
                }
            }
        }
        if (q && st == TLDR_OK) collect_each(o, p, q, each, cap, count);
        base += ph->intervals;
    }
    free(q);
    free(z);
    return st;
}

tldr_status tldr_ocp_check_between(tldr_ocp *o, const tldr_solution *sol, int samples, double *per_interval,
                                   tldr_ocp_violation *w, tldr_error *err)
{
    return tldr_ocp_check_between_each(o, sol, samples, per_interval, w, NULL, 0, NULL, err);
}
