/* A climb's starting point (build_climb.c sets it as the task's initial_guess): the quasi-static climb.
 *
 * The straight lines of the OCP description leave every rod retracted while the sphere pivots, far from anything
 * feasible, and Ipopt may end "locally infeasible" from there. This guess is consistent with the geometry and the
 * statics instead: the roll angle follows a smooth step (zero rate at both ends of each phase), every rod that can
 * reach the lower ground behind the centre stands on it (gap 0), and on the edge the rod needing the least force
 * holds the sphere with the static push of model/consistent_statics.h (lambda, T = mu_t lambda); rates and
 * accelerations are differences of that motion. Bounds are the OCP's business: tldr_ocp_guess_from clamps. */
#include "task/rod_phase.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/constants.h"
#include "model/consistent_implicit.h"
#include "model/consistent_statics.h"

enum { SAMPLES = 60 };

/* smooth step s(u) = 3u^2 - 2u^3 and its derivatives */
static void smoothstep(double u, double *s, double *ds, double *dds)
{
    *s = u * u * (3 - 2 * u);
    *ds = 6 * u * (1 - u);
    *dds = 6 - 12 * u;
}

/* Extension that puts rod i's tip on the lower ground (C_y above it) when the rod points down behind or below the
 * centre and its stroke reaches; else 0. */
static double ground_extension(const tldr_consistent_params *cp, double zeta, double cy)
{
    if (!(zeta > 0 && zeta < 0.5 * TLDR_PI)) return 0.0;
    const double l = cy / cos(zeta) - cp->r;
    return l >= 0 && l <= cp->l_max ? l : 0.0;
}

static tldr_status fill_phase(const tldr_task *t, int p, double t0, tldr_phase_solution *ps, tldr_error *err)
{
    const tldr_consistent_params *cp = &t->rods;
    const tldr_phase *spec = tldr_ocp_phase_const(t->spec, p);
    const tldr_model *m = t->phase[p].model;
    const int K = cp->K, nx = m->nx, nu = m->nu, edge = t->phase[p].support == TLDR_SUPPORT_EDGE;
    const tldr_support_mode mode = edge ? TLDR_SUPPORT_EDGE : TLDR_SUPPORT_ROLL;
    const int np = SAMPLES + 1;
    const double T = isfinite(spec->duration_guess_s) ? spec->duration_guess_s : 5.0;
    const double th_a = edge ? tldr_consistent_edge_theta(cp) : 0.0;
    const double th_b = edge ? th_a + tldr_consistent_edge_phi0(cp) : tldr_consistent_edge_theta(cp);
    double *b = calloc((size_t)np * (size_t)(1 + 2 * nx + nu) + SAMPLES + 1, sizeof(double));
    if (!b) return tldr_error_set(err, TLDR_ERR_NOMEM, "climb guess: out of memory");
    *ps = (tldr_phase_solution){nx, nu, 0, SAMPLES, np, t0, T, b, NULL, NULL, NULL, NULL, NULL};
    ps->mesh = b + np;
    ps->x = ps->mesh + SAMPLES + 1;
    ps->u = ps->x + (size_t)np * nx;
    ps->xdot = ps->u + (size_t)np * nu;
    const int ith = tldr_consistent_implicit_iu_theta_ddot(K, mode);
    for (int q = 0; q < np; q++) {
        const double u01 = (double)q / SAMPLES;
        double s, ds, dds;
        smoothstep(u01, &s, &ds, &dds);
        ps->t[q] = t0 + T * u01;
        ps->mesh[q] = u01;
        double *x = ps->x + (size_t)q * nx, *u = ps->u + (size_t)q * nu;
        x[0] = th_a + (th_b - th_a) * s;
        x[1] = (th_b - th_a) * ds / T;
        u[ith] = (th_b - th_a) * dds / (T * T);
        double cx, cy;
        tldr_consistent_centre(cp, mode, x, &cx, &cy);
        for (int i = 0; i < K; i++) {
            const double zeta = remainder(x[0] + cp->phase + TLDR_TWO_PI * i / K, TLDR_TWO_PI);
            x[tldr_consistent_ix_l(K, i)] = ground_extension(cp, zeta, cy);
        }
        if (edge) { /* the static push that holds the sphere at this pivot angle */
            const double phi = tldr_consistent_edge_phi0(cp) - (x[0] - th_a);
            const tldr_climb_push push = tldr_climb_static_push(cp, phi);
            if (push.rod >= 0) {
                x[tldr_consistent_ix_l(K, push.rod)] = push.extension_m;
                u[tldr_consistent_iu_lambda(K, push.rod)] = push.lambda_N;
                u[tldr_consistent_iu_T(K, push.rod)] = cp->mu_t * push.lambda_N;
            }
        }
    }
    /* rod rates and accelerations by central differences of the extensions; state rates from the motion */
    const double h = T / SAMPLES;
    for (int q = 0; q < np; q++) {
        const int a = q > 0 ? q - 1 : q, c = q < SAMPLES ? q + 1 : q;
        double *x = ps->x + (size_t)q * nx;
        for (int i = 0; i < K; i++) {
            const int il = tldr_consistent_ix_l(K, i);
            x[tldr_consistent_ix_ldot(K, i)] = (ps->x[(size_t)c * nx + il] - ps->x[(size_t)a * nx + il]) / ((c - a) * h);
        }
    }
    for (int q = 0; q < np; q++) {
        const int a = q > 0 ? q - 1 : q, c = q < SAMPLES ? q + 1 : q;
        double *x = ps->x + (size_t)q * nx, *u = ps->u + (size_t)q * nu, *f = ps->xdot + (size_t)q * nx;
        for (int i = 0; i < K; i++) {
            const int iv = tldr_consistent_ix_ldot(K, i);
            u[tldr_consistent_iu_ldd(K, i)] = (ps->x[(size_t)c * nx + iv] - ps->x[(size_t)a * nx + iv]) / ((c - a) * h);
            f[tldr_consistent_ix_l(K, i)] = x[iv];
            f[iv] = u[tldr_consistent_iu_ldd(K, i)];
        }
        f[0] = x[1];
        f[1] = u[ith];
    }
    return TLDR_OK;
}

tldr_status tldr_climb_guess(const tldr_task *t, tldr_solution *out, tldr_error *err)
{
    memset(out, 0, sizeof *out);
    out->transcription = TLDR_TRAPEZOID; /* the guess's own interpolant: quadratic states, linear controls */
    out->phases = calloc((size_t)t->nphases, sizeof *out->phases);
    if (!out->phases) return tldr_error_set(err, TLDR_ERR_NOMEM, "climb guess: out of memory");
    double t0 = 0;
    tldr_status st = TLDR_OK;
    for (int p = 0; p < t->nphases && st == TLDR_OK; p++) {
        out->nphases = p + 1;
        st = fill_phase(t, p, t0, &out->phases[p], err);
        t0 += out->phases[p].duration_s;
    }
    out->final_time_s = t0;
    out->objective = NAN;
    if (st != TLDR_OK) tldr_solution_free(out);
    return st;
}
