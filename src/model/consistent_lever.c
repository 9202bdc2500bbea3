/* consistent_lever.c — leverage-onset friction of the consistent model (docs/model-consistent.md, "Leverage").
 *
 * The paper's leverage analysis (Eq:testPotiveA, "0.012") asks how much grip a sphere needs so that shifting a
 * rod mass forward rolls it forward. In the consistent model rolling is a constraint; the friction it needs is
 * the sphere reaction T_s, and Coulomb's law allows it while |T_s| <= mu_s N_s. The onset friction is therefore
 * max |T_s|/N_s along the roll. With the rod locked and no tip contact the only non-conservative force is static
 * friction, which does no work while rolling, so theta_dot(theta) follows from energy conservation:
 *     1/2 M_thth(theta) theta_dot^2 + V(theta) = V(theta_0)  (start at rest).
 * M_thth and V come from the model's own outputs (kinetic at theta_dot = 1 is M_thth/2), T_s and N_s from its
 * outputs too, so this function checks nothing by itself: the tests check it against a CVODES integration. */
#include "model/consistent.h"

#include <math.h>
#include "core/constants.h"


typedef struct lever_ctx {
    tldr_model m;
    double V0; /* potential energy at the start [J] */
} lever_ctx;

/* |T_s|/N_s at rod angle theta (rod 0 at phase 0, so zeta = theta); *Ns returns N_s [N]. */
static tldr_status ratio_at(const lever_ctx *c, double theta, double *ratio, double *Ns, tldr_error *err)
{
    double x[4] = {theta, 0.0, 0.0, 0.0}, u[3] = {0.0, 0.0, 0.0}, V, half_M;
    tldr_status st = tldr_consistent_energy(&c->m, x, &V, NULL, err);
    if (st) return st;
    x[1] = 1.0;
    if ((st = tldr_consistent_energy(&c->m, x, NULL, &half_M, err))) return st;
    x[1] = sqrt(fmax(0.0, (c->V0 - V) / half_M)); /* 1/2 (2 half_M) thd^2 = V0 - V */
    double Ts, N;
    if ((st = tldr_consistent_support_force(&c->m, x, u, &Ts, &N, err))) return st;
    *Ns = N;
    *ratio = fabs(Ts) / N;
    return TLDR_OK;
}

tldr_status tldr_consistent_leverage_onset_friction(double r, double M, double I0, double g, double m_lever,
                                                    double r_c, double dzeta0, double *mu_out, double *zeta_at,
                                                    tldr_error *err)
{
    const char *fn = "tldr_consistent_leverage_onset_friction";
    if (!mu_out) return tldr_error_set(err, TLDR_ERR_INVALID, "%s: NULL output", fn);
    if (!(g > 0) || !(m_lever > 0) || !(r_c > 0) || !(dzeta0 > 0 && dzeta0 < TLDR_PI))
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "%s: need g > 0 (%g), m_lever > 0 (%g kg), r_c > 0 (%g m), 0 < dzeta0 < pi (%g rad)",
                              fn, g, m_lever, r_c, dzeta0);
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.r = r;
    p.M = M;
    p.I0 = I0;
    p.g = g;
    p.K = 1;
    p.phase = 0.0;
    p.m_r = m_lever;
    p.rho0 = r_c; /* rod locked at l = 0 with its mass at r_c */
    p.h = 0.5 * r;
    p.c_r = 0.0;
    lever_ctx c;
    tldr_status st = tldr_consistent_model_create(&c.m, &p, TLDR_SUPPORT_ROLL, err);
    if (st) {
        tldr_error_prefix(err, "%s: ", fn);
        return st;
    }

    const double th0 = TLDR_PI + dzeta0, th1 = 2.0 * TLDR_PI;
    double x0[4] = {th0, 0.0, 0.0, 0.0};
    if ((st = tldr_consistent_energy(&c.m, x0, &c.V0, NULL, err))) goto done;

    enum { NGRID = 20000 };
    double best = -1.0, best_th = th0, ratio, Ns;
    int best_k = 0;
    for (int k = 0; k <= NGRID; k++) {
        double th = th0 + (th1 - th0) * k / NGRID;
        if ((st = ratio_at(&c, th, &ratio, &Ns, err))) goto done;
        if (!(Ns > 0)) {
            st = tldr_error_set(err, TLDR_ERR_INFEASIBLE, "%s: N_s = %g N <= 0 at zeta = %g rad (the sphere hops)",
                                fn, Ns, th);
            goto done;
        }
        if (ratio > best) { best = ratio; best_th = th; best_k = k; }
    }
    /* golden-section refinement on the bracketing grid cells (the ratio is smooth and unimodal there) */
    double a = th0 + (th1 - th0) * (best_k > 0 ? best_k - 1 : 0) / NGRID;
    double b = th0 + (th1 - th0) * (best_k < NGRID ? best_k + 1 : NGRID) / NGRID;
    const double gr = 0.5 * (sqrt(5.0) - 1.0);
    double c1 = b - gr * (b - a), c2 = a + gr * (b - a), f1, f2;
    if ((st = ratio_at(&c, c1, &f1, &Ns, err)) || (st = ratio_at(&c, c2, &f2, &Ns, err))) goto done;
    for (int it = 0; it < 80 && b - a > 1e-13; it++) {
        if (f1 > f2) {
            b = c2; c2 = c1; f2 = f1; c1 = b - gr * (b - a);
            if ((st = ratio_at(&c, c1, &f1, &Ns, err))) goto done;
        } else {
            a = c1; c1 = c2; f1 = f2; c2 = a + gr * (b - a);
            if ((st = ratio_at(&c, c2, &f2, &Ns, err))) goto done;
        }
    }
    if (f1 > best) { best = f1; best_th = c1; }
    if (f2 > best) { best = f2; best_th = c2; }
    *mu_out = best;
    if (zeta_at) *zeta_at = best_th;
done:
    tldr_model_destroy(&c.m);
    return st;
}
