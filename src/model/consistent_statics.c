/* Quasi-static climbing (consistent_statics.h). */
#include "model/consistent_statics.h"

#include <math.h>

#include "core/constants.h"

tldr_climb_push tldr_climb_static_push(const tldr_consistent_params *p, double phi)
{
    const double phi0 = tldr_consistent_edge_phi0(p), theta = tldr_consistent_edge_theta(p) + (phi0 - phi);
    const double r = p->r, h = p->h, yc = h + r * cos(phi), m_tot = p->M + p->K * p->m_r;
    const double moment = m_tot * p->g * r * sin(phi); /* of the weight about the edge, backward */
    tldr_climb_push best = {-1, NAN, NAN, NAN, INFINITY, NAN, NAN, INFINITY};
    for (int i = 0; i < p->K; i++) {
        const double zeta = remainder(theta + p->phase + TLDR_TWO_PI * i / p->K, TLDR_TWO_PI);
        if (!(zeta > 0 && zeta < 0.5 * TLDR_PI)) continue; /* only rods behind and below the centre push forward */
        const double l = yc / cos(zeta) - r;
        if (l < 0 || l > p->l_max) continue; /* cannot reach the lower ground */
        const double arm = r * sin(phi) + yc * tan(zeta) - p->mu_t * h;
        if (arm <= 0) continue;
        const double lam = moment / arm, F = lam * (cos(zeta) + p->mu_t * sin(zeta));
        if (F >= best.force_N) continue;
        const double T = p->mu_t * lam, Rx = -T, Ry = m_tot * p->g - lam;
        const double Rn = -Rx * sin(phi) + Ry * cos(phi), Rt = Rx * cos(phi) + Ry * sin(phi);
        best = (tldr_climb_push){i, zeta, l, lam, F, Rn, Rt, Rn > 0 ? fabs(Rt) / Rn : INFINITY};
    }
    return best;
}

void tldr_climb_statics_of(const tldr_consistent_params *p, int samples, tldr_climb_statics *out)
{
    const double phi0 = tldr_consistent_edge_phi0(p);
    if (samples < 2) samples = 2;
    out->onset = tldr_climb_static_push(p, phi0);
    out->peak_force_N = -INFINITY;
    out->peak_phi_rad = NAN;
    out->edge_friction_needed = 0;
    out->unreachable_lo_rad = out->unreachable_hi_rad = NAN;
    for (int k = 0; k < samples; k++) {
        const double phi = phi0 * (double)(samples - k) / samples; /* phi0 down to phi0 / samples (phi = 0 is free) */
        const tldr_climb_push q = tldr_climb_static_push(p, phi);
        if (q.rod < 0) {
            if (isnan(out->unreachable_hi_rad)) out->unreachable_hi_rad = phi;
            out->unreachable_lo_rad = phi;
            out->peak_force_N = INFINITY;
            continue;
        }
        if (q.force_N > out->peak_force_N) {
            out->peak_force_N = q.force_N;
            out->peak_phi_rad = phi;
        }
        if (q.edge_friction > out->edge_friction_needed) out->edge_friction_needed = q.edge_friction;
    }
}
