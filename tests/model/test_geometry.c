/* Geometry of a rod on flat ground: pins docs/model.md §5 "Geometry" and §3(b) "Geometric limits", checks the
 * inverse and derivative against each other, and checks that every domain error is reported. */
#include "model/geometry.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"
#include "core/constants.h"


/* A value model.md quotes to a few digits: passes when `got` rounds to the quoted digits (within half a unit of the
 * last quoted digit) AND agrees to 1e-9 relative with `precise`, an independent high-precision evaluation (mpmath,
 * 30 digits) of the same closed form. model.md's 6-digit quotes cannot all be met to 1e-6 relative
 * (e.g. 1.13864 for 1.1386357), so the quote is checked to its own precision and the 1e-9 check carries accuracy. */
static int pin(double got, const char *quoted, double precise, const char *name)
{
    const char *dot = strchr(quoted, '.');
    int dec = dot ? (int)strlen(dot + 1) : 0;
    double q = strtod(quoted, NULL), half = 0.5 * pow(10.0, -dec);
    int ok = isfinite(got) && fabs(got - q) <= half * (1.0 + 1e-9) && fabs(got - precise) <= 1e-9 * fabs(precise);
    return tap_ok(ok, "%s = %.12g (model.md: %s; high-precision %.12g)", name, got, quoted, precise);
}

int main(void)
{
    tldr_error err;
    const tldr_geometry g = tldr_geometry_flat(0.4, 0.1);
    double v = 0.0;

    /* l(30°) = r (sec 30° − 1) */
    tap_ok(tldr_geo_extension(&g, TLDR_PI / 6.0, &v, &err) == TLDR_OK, "extension at 30 deg succeeds");
    pin(v, "0.0618802", 0.061880215351700612, "l(30 deg) [m]");

    /* Reach ζ_max = arccos(0.8) */
    double zmax = 0.0;
    tap_ok(tldr_geo_reach(&g, &zmax, &err) == TLDR_OK, "reach succeeds");
    pin(zmax, "0.6435011", 0.64350110879328439, "zeta_max [rad]");
    pin(zmax * 180.0 / TLDR_PI, "36.8699", 36.869897645844021, "zeta_max [deg]");
    tap_close(tan(zmax), 0.75, 1e-12, "tan zeta_max (tip 0.30 m behind the centre)");

    /* Inverse: ζ(l_max) = ζ_max, and round trip at several angles */
    tap_ok(tldr_geo_angle(&g, 0.1, &v, &err) == TLDR_OK, "angle(l_max) succeeds");
    tap_close(v, zmax, 1e-14, "angle(l_max) = zeta_max");
    double worst = 0.0;
    for (int i = 0; i <= 20; i++) {
        double z = 1.4 * i / 20.0, l = 0.0, z2 = 0.0;
        if (tldr_geo_extension(&g, z, &l, &err) != TLDR_OK || tldr_geo_angle(&g, l, &z2, &err) != TLDR_OK) {
            worst = INFINITY;
            break;
        }
        worst = fmax(worst, fabs(z2 - z));
    }
    tap_ok(worst < 1e-7, "angle(extension(zeta)) = zeta on [0, 1.4] rad (max err %.3g rad)", worst);

    /* dl/dζ at ζ_max, and against a central difference of l(ζ) */
    tap_ok(tldr_geo_dl_dzeta(&g, zmax, &v, &err) == TLDR_OK, "dl/dzeta succeeds");
    pin(v, "0.375", 0.375, "dl/dzeta(zeta_max) [m/rad]");
    {
        double h = 1e-5, lp = 0.0, lm = 0.0, d = 0.0;
        tldr_geo_extension(&g, 0.5 + h, &lp, &err);
        tldr_geo_extension(&g, 0.5 - h, &lm, &err);
        tldr_geo_dl_dzeta(&g, 0.5, &d, &err);
        tap_close(d, (lp - lm) / (2.0 * h), 1e-8, "dl/dzeta(0.5) matches central difference");
    }

    /* Rate limit ζ̇_geo = l̇ cos²ζ / (r sin ζ) */
    tap_ok(tldr_geo_rate_limit(&g, zmax, 1.0, &v, &err) == TLDR_OK, "rate limit succeeds");
    pin(v, "2.6666667", 2.6666666666666667, "zeta_dot_geo(zeta_max) per unit l_dot [1/m]");
    const double deg[3] = {10.0, 20.0, 30.0}, want[3] = {1.396, 0.645, 0.375}; /* §3(b), 3 digits quoted */
    for (int i = 0; i < 3; i++) {
        tldr_geo_rate_limit(&g, deg[i] * TLDR_PI / 180.0, 0.1, &v, &err);
        tap_close(v, want[i], 5e-3, "zeta_dot_geo(%g deg) for l_dot = 0.1 m/s (model.md quotes 3 digits)", deg[i]);
    }

    /* Tip slip at contact: −r tan²ζ θ̇ = −sin ζ l̇ */
    tap_ok(tldr_geo_tip_slip_from_rate(&g, zmax, 1.0, &v, &err) == TLDR_OK, "tip slip from rate succeeds");
    pin(v, "-0.225", -0.225, "tip slip at zeta_max per unit theta_dot [m/rad]");
    {
        double ldot = 0.05, zd = 0.0, v1 = 0.0, v2 = 0.0;
        tldr_geo_rate_limit(&g, 0.5, ldot, &zd, &err);
        tldr_geo_tip_slip_from_rate(&g, 0.5, zd, &v1, &err);
        tldr_geo_tip_slip_from_ldot(&g, 0.5, ldot, &v2, &err);
        tap_close(v2, -sin(0.5) * ldot, 1e-14, "tip slip from l_dot = -sin(zeta) l_dot on flat ground");
        tap_close(v1, v2, 1e-12, "tip slip: theta_dot form equals l_dot form at zeta = 0.5");
    }
    {
        /* Centre on a step (y_c = r + h): both forms still agree */
        tldr_geometry s = {0.4, 0.5, 0.3};
        double ldot = 0.05, zd = 0.0, v1 = 0.0, v2 = 0.0;
        tldr_geo_rate_limit(&s, 0.7, ldot, &zd, &err);
        tldr_geo_tip_slip_from_rate(&s, 0.7, zd, &v1, &err);
        tldr_geo_tip_slip_from_ldot(&s, 0.7, ldot, &v2, &err);
        tap_close(v1, v2, 1e-12, "tip slip forms agree for a centre 0.5 m above the tip ground");
        double l = 0.0;
        tldr_geo_extension(&s, 0.7, &l, &err);
        tap_close(l, 0.5 / cos(0.7) - 0.4, 1e-14, "step: l = y_c/cos(zeta) - r");
    }

    /* Minimum rod count ⌈2π/ζ_max⌉ */
    int k = 0;
    tldr_status st = tldr_geo_min_rods(&g, &k, &err);
    tap_ok(st == TLDR_OK && k == 10, "K_min = 10 for l_max = 0.1 m (got %d)", k);
    const tldr_geometry g2 = tldr_geometry_flat(0.4, 0.2);
    st = tldr_geo_min_rods(&g2, &k, &err);
    tap_ok(st == TLDR_OK && k == 8, "K_min = 8 for l_max = 0.2 m (got %d)", k);
    {
        /* exact hand-over: ζ_max = 2π/6 = 60°, r + l_max = 2 r → K = 6, not 7 */
        const tldr_geometry g6 = tldr_geometry_flat(0.4, 0.4);
        st = tldr_geo_min_rods(&g6, &k, &err);
        tap_ok(st == TLDR_OK && k == 6, "K_min = 6 when zeta_max = 60 deg (got %d)", k);
    }

    /* Domain errors are reported with a message, never silent */
    tap_ok(tldr_geo_extension(&g, TLDR_PI / 2.0, &v, &err) == TLDR_ERR_INVALID && strstr(err.msg, "zeta"),
           "extension at pi/2 rejected: %s", err.msg);
    tap_ok(tldr_geo_extension(&g, -2.0, &v, &err) == TLDR_ERR_INVALID, "extension at -2 rad rejected");
    tap_ok(tldr_geo_extension(&g, NAN, &v, &err) == TLDR_ERR_INVALID, "extension at NaN rejected");
    tap_ok(tldr_geo_angle(&g, -0.01, &v, &err) == TLDR_ERR_INVALID && strstr(err.msg, "l = "),
           "angle for l < 0 rejected: %s", err.msg);
    {
        tldr_geometry high = {0.4, 0.6, 0.1}; /* centre 0.6 m above ground, reach only 0.5 m */
        tap_ok(tldr_geo_angle(&high, 0.1, &v, &err) == TLDR_ERR_INVALID, "angle unreachable rejected: %s", err.msg);
        tap_ok(tldr_geo_reach(&high, &v, &err) == TLDR_ERR_INVALID, "reach unreachable rejected: %s", err.msg);
        tap_ok(tldr_geo_min_rods(&high, &k, &err) == TLDR_ERR_INVALID, "min rods unreachable rejected");
        tldr_geometry sunk = {0.4, 0.3, 0.1}; /* y_c < r: small angles would need l < 0 */
        tap_ok(tldr_geo_extension(&sunk, 0.1, &v, &err) == TLDR_ERR_INVALID, "l < 0 at contact rejected: %s",
               err.msg);
    }
    tap_ok(tldr_geo_rate_limit(&g, 0.0, 0.1, &v, &err) == TLDR_ERR_INVALID, "rate limit at zeta = 0 rejected");
    tap_ok(tldr_geo_dl_dzeta(&g, 1.6, &v, &err) == TLDR_ERR_INVALID, "dl/dzeta beyond pi/2 rejected");
    tap_ok(tldr_geo_tip_slip_from_rate(&g, 1.6, 1.0, &v, &err) == TLDR_ERR_INVALID, "tip slip beyond pi/2 rejected");
    {
        tldr_geometry bad = {-0.4, 0.4, 0.1};
        tap_ok(tldr_geo_extension(&bad, 0.1, &v, &err) == TLDR_ERR_INVALID && strstr(err.msg, "radius"),
               "negative radius rejected: %s", err.msg);
        const tldr_geometry zero = tldr_geometry_flat(0.4, 0.0);
        tap_ok(tldr_geo_min_rods(&zero, &k, &err) == TLDR_ERR_INVALID, "l_max = 0: no rod can push (rejected)");
    }
    {
        /* outputs untouched on error */
        double sentinel = 12345.0;
        tldr_geo_extension(&g, 2.0, &sentinel, &err);
        tap_ok(sentinel == 12345.0, "output untouched on domain error");
    }
    return tap_done();
}
