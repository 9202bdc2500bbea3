/* Where the sphere and its rod tips are in the world frame (x forward, y up, the lower ground at y = 0), by support
 * mode (consistent.h). Reports, plots and checks use it; the dynamics have their own (generated) geometry. */
#include "model/consistent.h"

#include <math.h>

#include "core/constants.h"

void tldr_consistent_centre(const tldr_consistent_params *p, tldr_support_mode mode, const double *x, double *cx_m,
                            double *cy_m)
{
    if (mode == TLDR_SUPPORT_EDGE) {
        const double phi = tldr_consistent_edge_phi0(p) - (x[0] - tldr_consistent_edge_theta(p));
        *cx_m = p->x_e - p->r * sin(phi);
        *cy_m = p->h + p->r * cos(phi);
    } else if (mode == TLDR_SUPPORT_SLIP) {
        *cx_m = x[tldr_consistent_ix_x(p->K)];
        *cy_m = p->r;
    } else {
        *cx_m = p->x0 + p->r * x[0];
        *cy_m = p->r;
    }
}

void tldr_consistent_tip(const tldr_consistent_params *p, tldr_support_mode mode, const double *x, int i,
                         double *tx_m, double *ty_m)
{
    double cx, cy;
    tldr_consistent_centre(p, mode, x, &cx, &cy);
    const double zeta = x[0] + p->phase + TLDR_TWO_PI * i / p->K;
    const double reach = p->r + x[tldr_consistent_ix_l(p->K, i)];
    *tx_m = cx - reach * sin(zeta);
    *ty_m = cy - reach * cos(zeta);
}
