/* Solutions in OCP terms and the interpolant consistent with each transcription. */
#include "ocp/ocp_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void tldr_solution_free(tldr_solution *sol)
{
    if (!sol) return;
    for (int p = 0; p < sol->nphases; p++) free(sol->phases[p].t); /* one block per phase, starting at t */
    free(sol->phases);
    memset(sol, 0, sizeof *sol);
}

tldr_status tldr_ocp_extract(tldr_ocp *o, const double *xn, tldr_solution *sol, tldr_error *err)
{
    memset(sol, 0, sizeof *sol);
    if (!o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: extract before build");
    tldr_status st = tldr_ocp_eval_points(o, xn, 1, 0, err);
    if (st != TLDR_OK) return st;
    sol->phases = calloc((size_t)o->nphases, sizeof *sol->phases);
    if (!sol->phases) return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory (solution)");
    sol->nphases = o->nphases;
    sol->transcription = o->settings.transcription;
    double t0 = 0;
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        tldr_phase_solution *ps = &sol->phases[p];
        const size_t np = (size_t)L->npoints;
        ps->nx = ph->nx; ps->nu = ph->nu; ps->nc = ph->nc;
        ps->intervals = ph->intervals;
        ps->npoints = L->npoints;
        ps->t0_s = t0;
        ps->duration_s = xn[L->var_T];
        double *b = malloc(sizeof(double) * (np * (size_t)(1 + 2 * ph->nx + ph->nu + ph->nc) + (size_t)ph->intervals + 1));
        if (!b) { tldr_solution_free(sol); return tldr_error_set(err, TLDR_ERR_NOMEM, "ocp: out of memory (solution)"); }
        ps->t = b;
        ps->x = ps->t + np;
        ps->u = ps->x + np * ph->nx;
        ps->c = ps->u + np * ph->nu;
        ps->xdot = ps->c + np * ph->nc;
        ps->mesh = ps->xdot + np * ph->nx;
        ps->mesh[0] = 0;
        for (int k = 0; k < ph->intervals; k++) ps->mesh[k + 1] = ps->mesh[k] + L->hfrac[k];
        ps->mesh[ph->intervals] = 1.0;
        for (size_t q = 0; q < np; q++) {
            const double *z = xn + L->var_z0 + q * (size_t)L->nz, *y = L->y + q * (size_t)L->ny;
            ps->t[q] = t0 + ps->duration_s * L->sfrac[q];
            memcpy(ps->x + q * ph->nx, z, sizeof(double) * (size_t)ph->nx);
            if (ph->nu) memcpy(ps->u + q * ph->nu, z + ph->nx, sizeof(double) * (size_t)ph->nu);
            memcpy(ps->xdot + q * ph->nx, y, sizeof(double) * (size_t)ph->nx);
            if (ph->nc) memcpy(ps->c + q * ph->nc, y + ph->nx, sizeof(double) * (size_t)ph->nc);
        }
        t0 += ps->duration_s;
    }
    sol->final_time_s = t0;
    double f = NAN;
    st = tldr_ocp_nlp_ops.eval_f(o, xn, 0, &f, err);
    sol->objective = f;
    if (st != TLDR_OK) tldr_solution_free(sol);
    return st;
}

tldr_status tldr_ocp_pack(const tldr_ocp *o, const tldr_solution *sol, double *xn, tldr_error *err)
{
    if (!o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: pack before build");
    if (sol->nphases != o->nphases || sol->transcription != o->settings.transcription)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: pack: solution has %d phases (ocp %d) or another transcription",
                              sol->nphases, o->nphases);
    for (int p = 0; p < o->nphases; p++) {
        const phase_layout *L = &o->lay[p];
        const tldr_phase_solution *ps = &sol->phases[p];
        if (ps->npoints != L->npoints || ps->nx != o->phases[p].nx || ps->nu != o->phases[p].nu)
            return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: pack: phase %d mesh or dimensions differ", p);
        xn[L->var_T] = ps->duration_s;
        for (int q = 0; q < L->npoints; q++) {
            double *z = xn + L->var_z0 + (size_t)q * L->nz;
            memcpy(z, ps->x + (size_t)q * ps->nx, sizeof(double) * (size_t)ps->nx);
            if (ps->nu) memcpy(z + ps->nx, ps->u + (size_t)q * ps->nu, sizeof(double) * (size_t)ps->nu);
        }
    }
    return TLDR_OK;
}

/* The interval k containing fraction sigma of the phase (the later one at a boundary): mesh[k] <= sigma. */
static int interval_of(const tldr_phase_solution *ps, double sigma)
{
    int lo = 0, hi = ps->intervals - 1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (ps->mesh[mid] <= sigma) lo = mid;
        else hi = mid - 1;
    }
    return lo;
}

tldr_status tldr_solution_eval(const tldr_solution *sol, double t, int *phase, double *x, double *u, tldr_error *err)
{
    if (sol->nphases <= 0) return tldr_error_set(err, TLDR_ERR_INVALID, "solution: empty");
    int p = 0;
    while (p + 1 < sol->nphases && t >= sol->phases[p + 1].t0_s) p++;
    if (phase) *phase = p;
    return tldr_solution_eval_phase(sol, p, t, x, u, err);
}

tldr_status tldr_solution_eval_phase(const tldr_solution *sol, int p, double t, double *x, double *u, tldr_error *err)
{
    if (p < 0 || p >= sol->nphases)
        return tldr_error_set(err, TLDR_ERR_INVALID, "solution: no phase %d (has %d)", p, sol->nphases);
    const tldr_phase_solution *ps = &sol->phases[p];
    const int nx = ps->nx, nu = ps->nu;
    const double T = ps->duration_s;
    const double tau_p = fmin(fmax(t - ps->t0_s, 0.0), T);
    const int k = interval_of(ps, T > 0 ? tau_p / T : 0);
    const double h = T * (ps->mesh[k + 1] - ps->mesh[k]);
    const double tau = fmax(tau_p - T * ps->mesh[k], 0.0);
    const double s = h > 0 ? fmin(tau / h, 1.0) : 0; /* fraction of the interval */
    if (sol->transcription == TLDR_TRAPEZOID) {
        const double *xa = ps->x + (size_t)k * nx, *fa = ps->xdot + (size_t)k * nx, *fb = fa + nx;
        if (x)
            for (int i = 0; i < nx; i++) x[i] = xa[i] + fa[i] * tau + 0.5 * tau * s * (fb[i] - fa[i]);
        if (u) {
            const double *ua = ps->u + (size_t)k * nu, *ub = ua + nu;
            for (int i = 0; i < nu; i++) u[i] = ua[i] + s * (ub[i] - ua[i]);
        }
    } else {
        const int a = 2 * k, m = a + 1, b = a + 2;
        const double *xa = ps->x + (size_t)a * nx;
        const double *fa = ps->xdot + (size_t)a * nx, *fm = ps->xdot + (size_t)m * nx, *fb = ps->xdot + (size_t)b * nx;
        if (x)
            for (int i = 0; i < nx; i++)
                x[i] = xa[i] + h * (fa[i] * s + 0.5 * (-3 * fa[i] + 4 * fm[i] - fb[i]) * s * s +
                                    (1.0 / 3.0) * (2 * fa[i] - 4 * fm[i] + 2 * fb[i]) * s * s * s);
        if (u) {
            const double *ua = ps->u + (size_t)a * nu, *um = ps->u + (size_t)m * nu, *ub = ps->u + (size_t)b * nu;
            /* quadratic Lagrange interpolation through s = 0, 1/2, 1 */
            const double la = 2 * (s - 0.5) * (s - 1), lm = -4 * s * (s - 1), lb = 2 * s * (s - 0.5);
            for (int i = 0; i < nu; i++) u[i] = la * ua[i] + lm * um[i] + lb * ub[i];
        }
    }
    return TLDR_OK;
}

static double clampd(double v, double lo, double hi) { return fmin(fmax(v, lo), hi); }

tldr_status tldr_ocp_guess_from(tldr_ocp *o, const tldr_solution *src, double *xn, tldr_error *err)
{
    if (!o->built) return tldr_error_set(err, TLDR_ERR_INVALID, "ocp: guess_from before build");
    const int same = src->nphases == o->nphases;
    if (!same && o->nphases != 1)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "ocp: guess_from: a %d-phase solution cannot start a %d-phase problem (same count, or one)",
                              src->nphases, o->nphases);
    tldr_status st = tldr_ocp_initial_guess(o, xn, err); /* refreshes the bounds */
    if (st != TLDR_OK) return st;
    for (int p = 0; p < o->nphases; p++) {
        const tldr_phase *ph = &o->phases[p];
        const phase_layout *L = &o->lay[p];
        for (int sp = same ? p : 0; sp < (same ? p + 1 : src->nphases); sp++)
            if (src->phases[sp].nx != ph->nx || src->phases[sp].nu != ph->nu)
                return tldr_error_set(err, TLDR_ERR_INVALID,
                                      "ocp: guess_from: solution phase %d has nx %d, nu %d; phase %d has %d, %d", sp,
                                      src->phases[sp].nx, src->phases[sp].nu, p, ph->nx, ph->nu);
        const double t0 = same ? src->phases[p].t0_s : 0.0;
        const double T = same ? src->phases[p].duration_s : src->final_time_s;
        xn[L->var_T] = clampd(T, o->x_lo[L->var_T], o->x_hi[L->var_T]);
        for (int q = 0; q < L->npoints; q++) {
            double *z = xn + L->var_z0 + (size_t)q * L->nz;
            const double t = t0 + T * L->sfrac[q];
            st = same ? tldr_solution_eval_phase(src, p, t, z, z + ph->nx, err)
                      : tldr_solution_eval(src, t, NULL, z, z + ph->nx, err);
            if (st != TLDR_OK) return tldr_error_prefix(err, "ocp: guess_from: ");
            const double *lo = o->x_lo + L->var_z0 + (size_t)q * L->nz, *hi = o->x_hi + L->var_z0 + (size_t)q * L->nz;
            for (int i = 0; i < L->nz; i++) z[i] = clampd(z[i], lo[i], hi[i]);
        }
    }
    return TLDR_OK;
}
