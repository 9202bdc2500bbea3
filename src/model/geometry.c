/* geometry.c — rod–ground contact geometry (see geometry.h for conventions and domains). */
#include "model/geometry.h"

#include <math.h>
#include "core/constants.h"

#define HALF_PI 1.57079632679489661923

tldr_geometry tldr_geometry_flat(double r_m, double l_max_m)
{
    tldr_geometry g = {r_m, r_m, l_max_m};
    return g;
}

tldr_status tldr_geometry_check(const tldr_geometry *g, tldr_error *err)
{
    if (!g) return tldr_error_set(err, TLDR_ERR_INVALID, "geometry: NULL geometry");
    if (!isfinite(g->r) || g->r <= 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "geometry: sphere radius r = %g m must be > 0", g->r);
    if (!isfinite(g->y_c) || g->y_c <= 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "geometry: centre height y_c = %g m must be > 0", g->y_c);
    if (!isfinite(g->l_max) || g->l_max < 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "geometry: stroke l_max = %g m must be >= 0", g->l_max);
    return TLDR_OK;
}

/* Common angle check: the tip must point below the horizontal to reach flat ground. */
static tldr_status check_zeta(const char *fn, double zeta, tldr_error *err)
{
    if (!isfinite(zeta) || fabs(zeta) >= HALF_PI)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "%s: rod angle zeta = %g rad outside (-pi/2, pi/2): the tip cannot reach the ground",
                              fn, zeta);
    return TLDR_OK;
}

tldr_status tldr_geo_extension(const tldr_geometry *g, double zeta, double *l, tldr_error *err)
{
    tldr_status st;
    if ((st = tldr_geometry_check(g, err)) != TLDR_OK) return st;
    if ((st = check_zeta("geo_extension", zeta, err)) != TLDR_OK) return st;
    double v = g->y_c / cos(zeta) - g->r;
    if (v < 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "geo_extension: contact at zeta = %g rad needs l = %g m < 0 (tip inside the shell)",
                              zeta, v);
    *l = v;
    return TLDR_OK;
}

tldr_status tldr_geo_angle(const tldr_geometry *g, double l, double *zeta, tldr_error *err)
{
    tldr_status st;
    if ((st = tldr_geometry_check(g, err)) != TLDR_OK) return st;
    if (!isfinite(l) || l < 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "geo_angle: extension l = %g m must be >= 0", l);
    if (g->r + l < g->y_c)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "geo_angle: rod of reach r + l = %g m cannot touch ground %g m below the centre",
                              g->r + l, g->y_c);
    *zeta = acos(g->y_c / (g->r + l));
    return TLDR_OK;
}

tldr_status tldr_geo_dl_dzeta(const tldr_geometry *g, double zeta, double *d, tldr_error *err)
{
    tldr_status st;
    if ((st = tldr_geometry_check(g, err)) != TLDR_OK) return st;
    if ((st = check_zeta("geo_dl_dzeta", zeta, err)) != TLDR_OK) return st;
    double c = cos(zeta);
    *d = g->y_c * sin(zeta) / (c * c);
    return TLDR_OK;
}

tldr_status tldr_geo_reach(const tldr_geometry *g, double *zeta_max, tldr_error *err)
{
    tldr_status st;
    if ((st = tldr_geometry_check(g, err)) != TLDR_OK) return st;
    if (g->r + g->l_max < g->y_c)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "geo_reach: full stroke r + l_max = %g m cannot touch ground %g m below the centre",
                              g->r + g->l_max, g->y_c);
    *zeta_max = acos(g->y_c / (g->r + g->l_max));
    return TLDR_OK;
}

tldr_status tldr_geo_rate_limit(const tldr_geometry *g, double zeta, double ldot, double *zeta_dot,
                                tldr_error *err)
{
    tldr_status st;
    if ((st = tldr_geometry_check(g, err)) != TLDR_OK) return st;
    if ((st = check_zeta("geo_rate_limit", zeta, err)) != TLDR_OK) return st;
    if (zeta == 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "geo_rate_limit: at zeta = 0 dl/dzeta = 0, the geometric rate limit is unbounded");
    if (!isfinite(ldot))
        return tldr_error_set(err, TLDR_ERR_INVALID, "geo_rate_limit: extension rate %g m/s not finite", ldot);
    double c = cos(zeta);
    *zeta_dot = ldot * c * c / (g->y_c * sin(zeta));
    return TLDR_OK;
}

tldr_status tldr_geo_tip_slip_from_rate(const tldr_geometry *g, double zeta, double theta_dot, double *v,
                                        tldr_error *err)
{
    tldr_status st;
    if ((st = tldr_geometry_check(g, err)) != TLDR_OK) return st;
    if ((st = check_zeta("geo_tip_slip_from_rate", zeta, err)) != TLDR_OK) return st;
    double t = tan(zeta);
    *v = (g->r - g->y_c - g->y_c * t * t) * theta_dot;
    return TLDR_OK;
}

tldr_status tldr_geo_tip_slip_from_ldot(const tldr_geometry *g, double zeta, double ldot, double *v,
                                        tldr_error *err)
{
    tldr_status st;
    if ((st = tldr_geometry_check(g, err)) != TLDR_OK) return st;
    if ((st = check_zeta("geo_tip_slip_from_ldot", zeta, err)) != TLDR_OK) return st;
    double s = sin(zeta), c = cos(zeta);
    double rolling = 0.0; /* (r − y_c) θ̇, with θ̇ = l̇ / (dl/dζ); zero on flat ground */
    if (g->r != g->y_c) {
        if (zeta == 0.0)
            return tldr_error_set(err, TLDR_ERR_INVALID,
                                  "geo_tip_slip_from_ldot: at zeta = 0 with y_c != r the roll rate is undefined");
        rolling = (g->r - g->y_c) * ldot * c * c / (g->y_c * s);
    }
    *v = -s * ldot + rolling;
    return TLDR_OK;
}

tldr_status tldr_geo_min_rods(const tldr_geometry *g, int *k_min, tldr_error *err)
{
    double zmax = 0.0;
    tldr_status st = tldr_geo_reach(g, &zmax, err);
    if (st != TLDR_OK) return st;
    if (zmax <= 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "geo_min_rods: reach zeta_max = 0 (l_max = %g m, y_c - r = %g m): no rod can push",
                              g->l_max, g->y_c - g->r);
    double ratio = TLDR_TWO_PI / zmax;
    if (ratio > 1e6)
        return tldr_error_set(err, TLDR_ERR_INVALID, "geo_min_rods: reach %g rad needs more than 1e6 rods", zmax);
    /* A spacing exactly equal to ζ_max suffices (hand-over at the boundary), so tolerate round-off. */
    *k_min = (int)ceil(ratio * (1.0 - 1e-12));
    return TLDR_OK;
}
