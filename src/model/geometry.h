/* Rod–ground contact geometry of one telescopic rod in the rolling plane (docs/models.md, "Geometry").
 *
 * Conventions (docs/model.md §0): ζ [rad] is the rod angle from the downward vertical, positive in the sense of
 * forward roll; the rod's unit vector is u(ζ) = (−sin ζ, −cos ζ) with x forward, y up. The rod leaves the shell at
 * distance r from the centre and its tip is at distance r + l. The tip touches flat ground when
 * (r + l) cos ζ = y_c, where y_c is the height of the sphere centre above that ground (y_c = r when the sphere
 * itself stands on the same ground; y_c = r + h when the sphere sits on a step of height h).
 *
 * Error convention: every function that can leave its domain returns a tldr_status (TLDR_OK, or
 * TLDR_ERR_INVALID with a message naming the function and the offending value) and writes its result through an
 * out-pointer only on success. Nothing here returns NaN or silently clamps. No allocation, no state.
 */
#ifndef TLDR_MODEL_GEOMETRY_H
#define TLDR_MODEL_GEOMETRY_H

#include "core/status.h"

typedef struct tldr_geometry {
    double r;     /* sphere radius; the rod leaves the shell at this distance from the centre [m], > 0 */
    double y_c;   /* height of the sphere centre above the ground the tip touches [m], > 0 */
    double l_max; /* rod stroke: largest extension beyond the shell [m], >= 0 */
} tldr_geometry;

/* Flat ground: y_c = r. */
tldr_geometry tldr_geometry_flat(double r_m, double l_max_m);

/* Checks r > 0, y_c > 0, l_max >= 0, all finite. */
tldr_status tldr_geometry_check(const tldr_geometry *g, tldr_error *err);

/* Contact extension (Eq:lWithZeta, generalised): l(ζ) = y_c / cos ζ − r [m].
 * Domain: |ζ| < π/2 (the tip must point below the horizontal) and l(ζ) >= 0 (the tip cannot be inside the shell;
 * this can only fail when y_c < r). */
tldr_status tldr_geo_extension(const tldr_geometry *g, double zeta_rad, double *l_m, tldr_error *err);

/* Inverse of tldr_geo_extension on the pushing branch ζ >= 0: ζ(l) = arccos(y_c / (r + l)) [rad].
 * Domain: l >= 0 and r + l >= y_c (a rod shorter than the centre height cannot reach the ground). */
tldr_status tldr_geo_angle(const tldr_geometry *g, double l_m, double *zeta_rad, tldr_error *err);

/* dl/dζ at contact = y_c sin ζ / cos² ζ [m/rad]. Domain: |ζ| < π/2. */
tldr_status tldr_geo_dl_dzeta(const tldr_geometry *g, double zeta_rad, double *dl_dzeta_m_per_rad,
                              tldr_error *err);

/* Reach: largest contact angle the stroke allows, ζ_max = arccos(y_c / (r + l_max)) [rad].
 * Domain: r + l_max >= y_c (otherwise the rod never reaches the ground: TLDR_ERR_INVALID). */
tldr_status tldr_geo_reach(const tldr_geometry *g, double *zeta_max_rad, tldr_error *err);

/* Geometric rate limit: the fastest ζ̇ at which a rod extending at l̇ keeps its tip on the ground,
 * ζ̇_geo = l̇ / (dl/dζ) = l̇ cos² ζ / (y_c sin ζ) [rad/s] (= l̇ cos²ζ/(r sin ζ) on flat ground).
 * Domain: 0 < |ζ| < π/2 (at ζ = 0, dl/dζ = 0 and the limit is unbounded). The sign follows l̇ / sin ζ. */
tldr_status tldr_geo_rate_limit(const tldr_geometry *g, double zeta_rad, double ldot_m_s, double *zeta_dot_rad_s,
                                tldr_error *err);

/* Horizontal tip velocity while the tip stays in contact and the sphere rolls without slip on its own support
 * (centre speed r θ̇; ζ̇ = θ̇ for a body-fixed rod). From docs/model.md §4.1, v_t = (r − (r + l) cos ζ) θ̇ − sin ζ l̇,
 * and at contact (r + l) cos ζ = y_c, l̇ = (dl/dζ) θ̇:
 *     v_t = (r − y_c − y_c tan² ζ) θ̇        [m/s]     (flat ground: −r tan² ζ θ̇ = −sin ζ l̇)
 * Negative = the tip slides backward. Domain: |ζ| < π/2. */
tldr_status tldr_geo_tip_slip_from_rate(const tldr_geometry *g, double zeta_rad, double theta_dot_rad_s,
                                        double *v_tip_m_s, tldr_error *err);

/* Same velocity expressed through the extension rate, v_t = −sin ζ l̇ + (r − y_c) l̇ / (dl/dζ) [m/s].
 * Domain: |ζ| < π/2, and ζ != 0 unless y_c = r (at ζ = 0 a rod at contact cannot extend while rolling). */
tldr_status tldr_geo_tip_slip_from_ldot(const tldr_geometry *g, double zeta_rad, double ldot_m_s,
                                        double *v_tip_m_s, tldr_error *err);

/* Minimum number of equally spaced rods in the rolling plane for continuous pushing: only rods with ζ in
 * (0, ζ_max) can push, so the spacing 2π/K must not exceed ζ_max: K = ⌈2π / ζ_max⌉ (a ratio within 1e-12 of an
 * integer counts as that integer). Domain: as tldr_geo_reach, and ζ_max > 0 (l_max > y_c − r). */
tldr_status tldr_geo_min_rods(const tldr_geometry *g, int *k_min, tldr_error *err);

#endif
