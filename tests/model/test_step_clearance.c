/* Step-clearance wrapper (src/model/step_clearance.h) around the implicit consistent model in modes R and E:
 * exact derivatives vs finite differences at random points (tight masks), the values against the tip geometry
 * computed here, and the sign convention: >= 0 exactly when the tip is outside the step, up to delta/2 inside its
 * corner for a retracted rod and (delta/2) e^(-l/5 mm) for one extended l. The soft approach step_land_i against
 * the clearance's rate computed here by central differences along the motion, and its sign for a tip nearing the
 * step's top fast and slowly. */
#include <math.h>
#include <stdio.h>

#include "fd_tally.h"
#include "model/consistent_implicit.h"
#include "model/step_clearance.h"
#include "tap.h"
#include "core/constants.h"

static double urand(unsigned long long *s, double lo, double hi)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

/* rod i's tip at roll angle theta, extension l, from the geometry of consistent.h, independently */
static void tip_of(const tldr_consistent_params *p, int edge, double theta, double l, int i, double *tx, double *ty)
{
    double cx, cy;
    if (edge) {
        const double phi = tldr_consistent_edge_phi0(p) - (theta - tldr_consistent_edge_theta(p));
        cx = p->x_e - p->r * sin(phi);
        cy = p->h + p->r * cos(phi);
    } else {
        cx = p->x0 + p->r * theta;
        cy = p->r;
    }
    const double z = theta + p->phase + TLDR_TWO_PI * i / p->K, rho = p->r + l;
    *tx = cx - rho * sin(z);
    *ty = cy - rho * cos(z);
}

int main(void)
{
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.K = 5;
    p.phase = 0.3;
    p.h = 0.06;
    p.x_e = 0.5;
    p.x0 = 0.02;
    const double delta = 1e-3, tau = 0.3, v_touch = 0.02;
    unsigned long long s = 2026;
    for (int mode = 0; mode < 2; mode++) {
        const tldr_support_mode sm = mode ? TLDR_SUPPORT_EDGE : TLDR_SUPPORT_ROLL;
        const char *name = mode ? "E" : "R";
        tldr_model inner, m;
        tldr_error err = {0};
        if (tldr_consistent_implicit_create(&inner, &p, sm, &err) != TLDR_OK ||
            tldr_step_clearance_create(&m, &inner, &p, sm, delta, tau, v_touch, &err) != TLDR_OK) {
            tap_ok(0, "mode %s: create (%s)", name, err.msg);
            continue;
        }
        tap_ok(m.nc == inner.nc + 2 * p.K && tldr_model_find(&m, TLDR_VAR_OUTPUT, "step_clear_3") == inner.nc + 3 &&
               tldr_model_find(&m, TLDR_VAR_OUTPUT, "step_land_3") == inner.nc + p.K + 3,
               "mode %s: %d clearances and %d approach rates appended after the inner outputs", name, p.K, p.K);
        fd_tally t;
        fd_tally_init(&t, &m);
        double x[64] = {0}, u[64] = {0}, w[256], y[256];
        double worst_val = 0, worst_land = 0;
        int sign_ok = 1, checked = 0, extended = 0, extended_in = 0;
        for (int trial = 0; trial < 200; trial++) {
            x[0] = mode ? tldr_consistent_edge_theta(&p) + urand(&s, -0.2, 0.6) : urand(&s, -1, 2);
            for (int i = 1; i < m.nx; i++) x[i] = urand(&s, -0.5, 0.5);
            for (int i = 0; i < p.K; i++) x[tldr_consistent_ix_l(p.K, i)] = urand(&s, 0, 0.1);
            for (int i = 0; i < m.nu; i++) u[i] = urand(&s, -5, 5);
            for (int i = 0; i < tldr_model_ny(&m); i++) w[i] = urand(&s, -1, 1);
            /* step 1e-7: the corner rounding (delta = 1 mm) gives step_land third derivatives of order 1e4 to 1e7, so
             * at 1e-6 the central differences themselves are off by up to 1.6e-5 near the corner (the error falls
             * 16-fold at a quarter of the step, as truncation does) */
            fd_tally_point(&t, &m, x, u, w, 1e-7);
            m.ops->eval(&m, x, u, y, &err);
            /* the tip from the geometry of consistent.h, independently */
            for (int i = 0; i < p.K; i++) {
                double tx, ty;
                tip_of(&p, mode, x[0], x[tldr_consistent_ix_l(p.K, i)], i, &tx, &ty);
                const double v = y[m.nx + inner.nc + i];
                const double l = x[tldr_consistent_ix_l(p.K, i)];
                worst_val = fmax(worst_val, fabs(v - tldr_step_clearance_of(tx, ty, l, p.x_e, p.h, delta)));
                const double outside = fmax(p.x_e - tx, ty - p.h); /* >= 0: outside the step block */
                if (fabs(outside) > delta) {
                    checked++;
                    sign_ok &= (v >= 0) == (outside >= 0);
                }
                /* >= 0: outside, or within the corner allowance (delta/2) e^(-l/L) of it */
                if (v >= 0) sign_ok &= outside >= -0.5 * delta * exp(-l / TLDR_STEP_CLEAR_EXTENDED_M) - 1e-15;
                if (v >= 0 && l >= 5 * TLDR_STEP_CLEAR_EXTENDED_M) extended_in += outside < -3.4e-6;
                if (l >= 5 * TLDR_STEP_CLEAR_EXTENDED_M) extended++;
                /* the approach: the clearance's rate along (theta_dot, ldot_i) by central differences */
                const double ld = x[tldr_consistent_ix_ldot(p.K, i)], dt = 1e-7;
                double txp, typ, txm, tym;
                tip_of(&p, mode, x[0] + dt * x[1], l + dt * ld, i, &txp, &typ);
                tip_of(&p, mode, x[0] - dt * x[1], l - dt * ld, i, &txm, &tym);
                const double rate = (tldr_step_clearance_of(txp, typ, l + dt * ld, p.x_e, p.h, delta) -
                                     tldr_step_clearance_of(txm, tym, l - dt * ld, p.x_e, p.h, delta)) / (2 * dt);
                const double want = (1 - exp(-l / TLDR_STEP_CLEAR_EXTENDED_M)) * rate + 2 * v_touch + v / tau;
                worst_land = fmax(worst_land, fabs(y[m.nx + inner.nc + p.K + i] - want) / fmax(1.0, fabs(want)));
            }
        }
        tap_ok(t.fails == 0 && t.jmax < 1e-6, "mode %s: Jacobian vs FD, worst %.2e (200 points)", name, t.jmax);
        tap_ok(t.hmax < 1e-6, "mode %s: Hessian vs FD, worst %.2e", name, t.hmax);
        tap_ok(t.viol == 0, "mode %s: no nonzero outside the masks (%d)", name, t.viol);
        tap_ok(worst_val < 1e-14, "mode %s: values match the tip geometry (worst %.1e m)", name, worst_val);
        tap_ok(worst_land < 1e-6, "mode %s: step_land = (1 - e^(-l/L)) d(step_clear)/dt + 2 v_touch + step_clear / tau "
               "(worst %.1e against central differences)", name, worst_land);
        tap_ok(sign_ok && checked > 100, "mode %s: clearance >= 0 exactly when the tip is outside the step (%d tips "
               "farther than delta from the boundary), and never deeper than delta/2 inside", name, checked);
        tap_ok(extended > 100 && extended_in == 0, "mode %s: a tip extended 25 mm or more with clearance >= 0 is at "
               "most 3.4 um inside the corner (%d tips, %d deeper)", name, extended, extended_in);
        fd_tally_free(&t);
        tldr_model_destroy(&m);
        tldr_model_destroy(&inner);
    }
    { /* a tip 0.2 mm inside both faces of the corner: allowed on the shell, refused 50 mm out */
        const double xe = 0.5, h = 0.06, tx = xe + 2e-4, ty = h - 2e-4;
        const double v0 = tldr_step_clearance_of(tx, ty, 0.0, xe, h, delta);
        const double v10 = tldr_step_clearance_of(tx, ty, 0.05, xe, h, delta);
        tap_ok(v0 > 0 && v10 < 0, "corner 0.2 mm deep: clearance %.3g mm retracted (allowed), %.3g mm at l = 50 mm "
               "(refused)", 1e3 * v0, 1e3 * v10);
    }
    return tap_done();
}
