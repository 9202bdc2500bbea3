/* paper_figures.c — the two SVG figures of `tldropt paper` (see app/paper.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "report/paper.h"
#include "model/geometry.h"
#include "model/paper.h"
#include "plot/svg.h"
#include "core/constants.h"

#define NS 241 /* samples per branch */

/* Upper branch of the orbit with energy H over [za, zb], lower branch back, separated by a NaN gap (or closing the
 * curve when `closed`). Points where the orbit does not exist are NaN. Sampling is denser near the ends, where a
 * librating orbit turns (ζ̇ ~ √distance). Writes 2 NS + 1 points. */
static tldr_status orbit(double A, double H, double za, double zb, int closed, double *x, double *y,
                         tldr_error *err)
{
    for (int i = 0; i < NS; i++) {
        double zeta = za + (zb - za) * 0.5 * (1.0 - cos(TLDR_PI * i / (NS - 1))), zd;
        tldr_error e2;
        if (tldr_paper_ode_orbit_rate(A, H, zeta, &zd, &e2) != TLDR_OK)
            zd = A * cos(zeta) - H < 1e-9 * A ? 0.0 : NAN; /* round-off at a turning point: ζ̇ = 0 */
        x[i] = zeta;
        y[i] = zd;
        x[2 * NS - i] = zeta;
        y[2 * NS - i] = -zd;
    }
    x[NS] = NAN; /* gap between the branches unless the curve is closed */
    y[NS] = NAN;
    if (closed) {
        x[NS] = zb;
        y[NS] = 0.0;
    }
    (void)err;
    return TLDR_OK;
}

static tldr_status portrait_panel(tldr_svg_canvas *cv, double A, double y0, const char *title, tldr_error *err)
{
    const tldr_geometry g = tldr_geometry_flat(0.4, 0.1);
    double x[2 * NS + 1], y[2 * NS + 1], zmax = 0.0, zd = 0.0, t = 0.0;
    tldr_svg_chart *ch = NULL;
    tldr_status st = tldr_geo_reach(&g, &zmax, err);
    if (st == TLDR_OK) st = tldr_svg_chart_create(&ch, err);
    if (st != TLDR_OK) return st;
    const tldr_svg_style sep = {"#d62728", 2.5, NULL, TLDR_SVG_MARKER_NONE, 0, 0};
    const tldr_svg_style rot = {"#1f77b4", 1.3, NULL, TLDR_SVG_MARKER_NONE, 0, 0};
    const tldr_svg_style lib = {"#2ca02c", 1.3, NULL, TLDR_SVG_MARKER_NONE, 0, 0};
    const tldr_svg_style push = {"#000000", 3.5, NULL, TLDR_SVG_MARKER_NONE, 0, 0};
    if (st == TLDR_OK) st = tldr_svg_chart_title(ch, title, err);
    if (st == TLDR_OK) st = tldr_svg_chart_xlabel(ch, "rod angle ζ", "rad", err);
    if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, "rate dζ/dt", "rad/s", err);
    if (st == TLDR_OK) st = tldr_svg_chart_xrange(ch, 0.0, 2.0 * TLDR_PI, err);
    tldr_svg_chart_legend(ch, TLDR_SVG_LEGEND_OUTSIDE_RIGHT);
    /* separatrix H = A through the saddles (0, 0) and (2π, 0) */
    if (st == TLDR_OK) st = orbit(A, A, 0.0, 2.0 * TLDR_PI, 0, x, y, err);
    if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, "separatrix H = A", x, y, 2 * NS + 1, &sep, err);
    /* rotating orbits H > A */
    const double qs[2] = {1.6, 2.5};
    for (int i = 0; i < 2 && st == TLDR_OK; i++) {
        st = orbit(A, A * qs[i], 0.0, 2.0 * TLDR_PI, 0, x, y, err);
        if (st == TLDR_OK)
            st = tldr_svg_chart_add_series(ch, i == 0 ? "rotating orbits H > A" : NULL, x, y, 2 * NS + 1, &rot, err);
    }
    /* librating orbits H = A cos ζ0 < A around the centre (π, 0) */
    const double z0s[4] = {TLDR_PI / 3.0, TLDR_PI / 2.0, 2.0 * TLDR_PI / 3.0, 5.0 * TLDR_PI / 6.0};
    for (int i = 0; i < 4 && st == TLDR_OK; i++) {
        st = orbit(A, A * cos(z0s[i]), z0s[i], 2.0 * TLDR_PI - z0s[i], 1, x, y, err);
        if (st == TLDR_OK)
            st = tldr_svg_chart_add_series(ch, i == 0 ? "librating orbits H < A" : NULL, x, y, 2 * NS + 1, &lib, err);
    }
    /* the pushing stroke: from rest at ζ0 = 0.1 rad up to ζ_max */
    for (int i = 0; i < NS && st == TLDR_OK; i++) {
        x[i] = 0.1 + (zmax - 0.1) * i / (NS - 1);
        st = tldr_paper_ode_from_rest(A, 0.1, x[i], &y[i], NULL, err);
    }
    if (st == TLDR_OK)
        st = tldr_svg_chart_add_series(ch, "push from rest at ζ0 = 0.1 rad to ζ_max", x, y, NS, &push, err);
    if (st == TLDR_OK) st = tldr_paper_ode_from_rest(A, 0.1, zmax, &zd, &t, err);
    char note[128];
    snprintf(note, sizeof note, "t = %.4f s, dζ/dt = %.4f rad/s", t, zd);
    if (st == TLDR_OK) st = tldr_svg_chart_add_note(ch, zmax, zd, note, 1, err);
    if (st == TLDR_OK) st = tldr_svg_chart_add_vline(ch, zmax, "stroke limit ζ_max = 0.6435 rad", NULL, err);
    if (st == TLDR_OK) st = tldr_svg_chart_render(ch, cv, 0.0, y0, 1100.0, 430.0, err);
    tldr_svg_chart_free(ch);
    return st;
}

tldr_status tldr_paper_phase_portrait(FILE *f, tldr_error *err)
{
    tldr_svg_canvas *cv = NULL;
    tldr_status st = tldr_svg_canvas_create(1100.0, 860.0, &cv, err);
    if (st == TLDR_OK)
        st = portrait_panel(cv, 10.0, 0.0, "Phase portrait of ζ'' = A sin ζ (Eq:aDotOmegaNoSlip), A = 10 1/s²", err);
    if (st == TLDR_OK)
        st = portrait_panel(cv, 0.15, 430.0, "Phase portrait of ζ'' = A sin ζ (Eq:aDotOmegaNoSlip), A = 0.15 1/s²",
                            err);
    if (st == TLDR_OK) st = tldr_svg_canvas_write(cv, f, err);
    tldr_svg_canvas_free(cv);
    return st;
}

/* ζ where the rising separatrix meets the falling geometric limit on (0, ζ_max], or NAN if it does not. */
static double crossing(double A, double ldot, const tldr_geometry *g, double zmax)
{
    double lo = 1e-6, hi = zmax, sep = 0.0, geo = 0.0;
    tldr_error e;
    tldr_paper_ode_separatrix(A, hi, &sep, &e);
    tldr_geo_rate_limit(g, hi, ldot, &geo, &e);
    if (sep < geo) return NAN; /* the stroke limit comes first */
    for (int it = 0; it < 200; it++) {
        double mid = 0.5 * (lo + hi);
        tldr_paper_ode_separatrix(A, mid, &sep, &e);
        tldr_geo_rate_limit(g, mid, ldot, &geo, &e);
        if (sep < geo) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

tldr_status tldr_paper_force_vs_geometry(FILE *f, tldr_error *err)
{
    const tldr_geometry g = tldr_geometry_flat(0.4, 0.1);
    const double A = 0.15, ldots[4] = {0.02, 0.05, 0.1, 0.5};
    const char *colors[4] = {"#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd"};
    double x[NS], y[NS], zmax = 0.0;
    tldr_svg_chart *ch = NULL;
    tldr_status st = tldr_geo_reach(&g, &zmax, err);
    if (st == TLDR_OK) st = tldr_svg_chart_create(&ch, err);
    if (st != TLDR_OK) return st;
    if (st == TLDR_OK)
        st = tldr_svg_chart_title(ch, "Force solution vs geometric rate limit (r = 0.4 m, l_max = 0.1 m, flat ground)",
                                  err);
    if (st == TLDR_OK) st = tldr_svg_chart_xlabel(ch, "rod angle ζ", "rad", err);
    if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, "rate dζ/dt", "rad/s", err);
    if (st == TLDR_OK) st = tldr_svg_chart_xrange(ch, 0.0, 0.8, err);
    if (st == TLDR_OK) st = tldr_svg_chart_yrange(ch, 0.0, 2.0, err);
    tldr_svg_chart_legend(ch, TLDR_SVG_LEGEND_OUTSIDE_RIGHT);
    for (int k = 0; k < 4 && st == TLDR_OK; k++) {
        /* ζ̇_geo = l̇ cos²ζ / (r sin ζ) exists only while the rod reaches the ground, ζ ≤ ζ_max */
        for (int i = 0; i < NS && st == TLDR_OK; i++) {
            x[i] = zmax * (0.002 + 0.998 * i / (NS - 1.0));
            st = tldr_geo_rate_limit(&g, x[i], ldots[k], &y[i], err);
        }
        char name[96];
        snprintf(name, sizeof name, "geometric limit, dl/dt = %.2f m/s", ldots[k]);
        tldr_svg_style s = {colors[k], 2.0, NULL, TLDR_SVG_MARKER_NONE, 0, 0};
        if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, name, x, y, NS, &s, err);
    }
    for (int i = 0; i < NS && st == TLDR_OK; i++) {
        x[i] = 0.8 * i / (NS - 1.0);
        st = tldr_paper_ode_separatrix(A, x[i], &y[i], err);
    }
    const tldr_svg_style sep = {"#d62728", 3.0, NULL, TLDR_SVG_MARKER_NONE, 0, 0};
    if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, "force solution (separatrix), A = 0.15 1/s²", x, y, NS, &sep, err);
    if (st == TLDR_OK) st = tldr_svg_chart_add_vline(ch, zmax, "stroke limit ζ_max = 0.6435 rad", NULL, err);
    for (int k = 0; k < 4 && st == TLDR_OK; k++) {
        double zc = crossing(A, ldots[k], &g, zmax), zd = 0.0;
        if (!isfinite(zc)) continue;
        st = tldr_paper_ode_separatrix(A, zc, &zd, err);
        char note[64];
        snprintf(note, sizeof note, "%.1f°", zc * 180.0 / TLDR_PI);
        if (st == TLDR_OK) st = tldr_svg_chart_add_note(ch, zc, zd, note, 1, err);
    }
    if (st == TLDR_OK) {
        double sep_max = 0.0, geo1 = 0.0;
        st = tldr_paper_ode_separatrix(A, zmax, &sep_max, err);
        if (st == TLDR_OK) st = tldr_geo_rate_limit(&g, zmax, 1.0, &geo1, err);
        char note[128];
        snprintf(note, sizeof note, "dl/dt ≥ %.4f m/s: the stroke limit binds", sep_max / geo1);
        if (st == TLDR_OK) st = tldr_svg_chart_add_note(ch, 0.2, 1.85, note, 0, err);
    }
    tldr_svg_canvas *cv = NULL;
    if (st == TLDR_OK) st = tldr_svg_canvas_create(1100.0, 560.0, &cv, err);
    if (st == TLDR_OK) st = tldr_svg_chart_render(ch, cv, 0.0, 0.0, 1100.0, 560.0, err);
    if (st == TLDR_OK) st = tldr_svg_canvas_write(cv, f, err);
    tldr_svg_canvas_free(cv);
    tldr_svg_chart_free(ch);
    return st;
}
