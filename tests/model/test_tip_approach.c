/* Tip-approach wrapper (src/model/tip_approach.h) around the implicit consistent model in modes R and E: exact
 * derivatives vs finite differences at random points (tight masks), and the values against the geometry computed
 * here: vn_i is the time derivative of the tip height (a central difference of gap along the state's motion), and
 * land_i = vn_i + v_touch + gap_i / tau. */
#include <math.h>
#include <stdio.h>

#include "core/constants.h"
#include "fd_tally.h"
#include "model/consistent_implicit.h"
#include "model/tip_approach.h"
#include "tap.h"

static double urand(unsigned long long *s, double lo, double hi)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

/* Tip height above y = 0 from the geometry of consistent.h, independently of the wrapper. */
static double tip_height(const tldr_consistent_params *p, int edge, const double *x, int i)
{
    const double cy = edge ? p->h + p->r * cos(tldr_consistent_edge_phi0(p) - (x[0] - tldr_consistent_edge_theta(p)))
                           : p->r;
    const double z = x[0] + p->phase + TLDR_TWO_PI * i / p->K;
    return cy - (p->r + x[tldr_consistent_ix_l(p->K, i)]) * cos(z);
}

int main(void)
{
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.K = 5;
    p.phase = 0.3;
    p.h = 0.06;
    p.x_e = 0.5;
    const double tau = 0.05, vt = 0.01, Fh = 2.0, gc = 3e-3; /* gc: clearance, unlike the hover gap */
    unsigned long long s = 7;
    for (int mode = 0; mode < 2; mode++) {
        const tldr_support_mode sm = mode ? TLDR_SUPPORT_EDGE : TLDR_SUPPORT_ROLL;
        const char *name = mode ? "E" : "R";
        tldr_model inner, m;
        tldr_error err = {0};
        if (tldr_consistent_implicit_create(&inner, &p, sm, &err) != TLDR_OK ||
            tldr_tip_approach_create(&m, &inner, &p, sm, tau, vt, Fh, gc, &err) != TLDR_OK) {
            tap_ok(0, "mode %s: create (%s)", name, err.msg);
            continue;
        }
        tap_ok(m.nc == inner.nc + 4 * p.K && tldr_model_find(&m, TLDR_VAR_OUTPUT, "vn_2") == inner.nc + 2 &&
                   tldr_model_find(&m, TLDR_VAR_OUTPUT, "land_2") == inner.nc + p.K + 2 &&
                   tldr_model_find(&m, TLDR_VAR_OUTPUT, "clear_2") == inner.nc + 2 * p.K + 2 &&
                   tldr_model_find(&m, TLDR_VAR_OUTPUT, "hover_2") == inner.nc + 3 * p.K + 2,
               "mode %s: vn_i, land_i, clear_i and hover_i appended after the inner outputs", name);
        fd_tally t;
        fd_tally_init(&t, &m);
        double x[64] = {0}, u[64] = {0}, w[256], y[256], xp[64], xm[64];
        double worst_vn = 0, worst_land = 0, worst_clear = 0, worst_hover = 0, hover_max = 0;
        for (int trial = 0; trial < 200; trial++) {
            x[0] = mode ? tldr_consistent_edge_theta(&p) + urand(&s, -0.2, 0.6) : urand(&s, -1, 2);
            for (int i = 1; i < m.nx; i++) x[i] = urand(&s, -0.5, 0.5);
            for (int i = 0; i < p.K; i++) x[tldr_consistent_ix_l(p.K, i)] = urand(&s, 0, 0.1);
            for (int i = 0; i < m.nu; i++) u[i] = urand(&s, -5, 5);
            /* lambda_i >= 0 (its bound), small enough for hover_i to matter; gaps near the ground in half the trials */
            for (int i = 0; i < p.K; i++) u[tldr_consistent_iu_lambda(p.K, i)] = urand(&s, 0, 4);
            for (int i = 0; i < tldr_model_ny(&m); i++) w[i] = urand(&s, -1, 1);
            /* the hover Gaussian is 2 mm wide: with its third derivatives ~ 1/g_c^3 a 1e-6 step truncates the
             * Hessian at ~2e-6; 2e-7 brings that 25x down (roundoff is still far below) */
            fd_tally_point(&t, &m, x, u, w, 2e-7);
            m.ops->eval(&m, x, u, y, &err);
            /* d gap / dt along xdot = (theta_dot, ., ldot_i, .): positions moved by +-h times their rates */
            const double h = 1e-6;
            for (int k = 0; k < m.nx; k++) xp[k] = xm[k] = x[k];
            xp[0] += h * x[1];
            xm[0] -= h * x[1];
            for (int i = 0; i < p.K; i++) {
                const int il = tldr_consistent_ix_l(p.K, i), iv = tldr_consistent_ix_ldot(p.K, i);
                xp[il] = x[il] + h * x[iv];
                xm[il] = x[il] - h * x[iv];
            }
            for (int i = 0; i < p.K; i++) {
                const double rate = (tip_height(&p, mode, xp, i) - tip_height(&p, mode, xm, i)) / (2 * h);
                const double vn = y[m.nx + inner.nc + i], land = y[m.nx + inner.nc + p.K + i];
                worst_vn = fmax(worst_vn, fabs(vn - rate));
                worst_land = fmax(worst_land, fabs(land - (vn + vt + tip_height(&p, mode, x, i) / tau)));
                const double l = x[tldr_consistent_ix_l(p.K, i)], clear = y[m.nx + inner.nc + 2 * p.K + i];
                worst_clear = fmax(worst_clear, fabs(clear - (tip_height(&p, mode, x, i) -
                                                              gc * (1 - exp(-l / TLDR_TIP_CLEAR_LENGTH_M)))));
                const double g = tip_height(&p, mode, x, i) / TLDR_HOVER_GAP_M, lam = u[tldr_consistent_iu_lambda(p.K, i)];
                const double hv = y[m.nx + inner.nc + 3 * p.K + i];
                worst_hover = fmax(worst_hover, fabs(hv - (1 - exp(-l / TLDR_TIP_CLEAR_LENGTH_M)) * exp(-g * g) * exp(-lam / Fh)));
                hover_max = fmax(hover_max, hv);
            }
        }
        tap_ok(t.fails == 0 && t.jmax < 1e-6, "mode %s: Jacobian vs FD, worst %.2e (200 points)", name, t.jmax);
        tap_ok(t.hmax < 1e-6, "mode %s: Hessian vs FD, worst %.2e", name, t.hmax);
        tap_ok(t.viol == 0, "mode %s: no nonzero outside the masks (%d)", name, t.viol);
        tap_ok(worst_vn < 1e-8, "mode %s: vn_i is d gap_i/dt of the geometry (worst %.1e m/s)", name, worst_vn);
        tap_ok(worst_land < 1e-12, "mode %s: land_i = vn_i + v_touch + gap_i / tau (worst %.1e m/s)", name, worst_land);
        tap_ok(worst_hover < 1e-14 && hover_max > 0.05,
               "mode %s: hover_i = (1 - exp(-l_i / l_s)) exp(-(gap_i / g_h)^2) exp(-lambda_i / F_h) (worst %.1e, "
               "largest %.2f)", name, worst_hover, hover_max);
        tap_ok(worst_clear < 1e-14, "mode %s: clear_i = gap_i - g_c (1 - exp(-l_i / l_s)) (worst %.1e m)", name,
               worst_clear);
        fd_tally_free(&t);
        tldr_model_destroy(&m);
        tldr_model_destroy(&inner);
    }
    tldr_model bad, inner;
    tldr_error err = {0};
    tldr_consistent_implicit_create(&inner, &p, TLDR_SUPPORT_ROLL, &err);
    tap_ok(tldr_tip_approach_create(&bad, &inner, &p, TLDR_SUPPORT_ROLL, 0.0, vt, Fh, gc, &err) == TLDR_ERR_INVALID,
           "tau_land 0 refused: %s", err.msg);
    tap_ok(tldr_tip_approach_create(&bad, &inner, &p, TLDR_SUPPORT_ROLL, tau, vt, Fh, -1e-3, &err) == TLDR_ERR_INVALID,
           "a negative clearance refused: %s", err.msg);
    tldr_model_destroy(&inner);
    return tap_done();
}
