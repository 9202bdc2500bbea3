/* The rod-model plots: roll.svg (theta, theta_dot), rods.svg (l_i, F_i, lambda_i) and support.svg (the support's
 * normal force and friction use), at the collocation points, phases separated by a gap. Every panel of these figures
 * reserves the same legend column, so their time axes line up. */
#include "report/report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "plot/svg.h"

enum { PANEL_W = 820, PANEL_H = 230 };
#define LEGEND_COLUMN_PX 150.0 /* fits a 17-character legend entry */

static const char *const palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                                      "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

static int total_points(const tldr_schedule *s)
{
    int n = 0;
    for (int p = 0; p < tldr_schedule_nphases(s); p++) n += tldr_schedule_npoints(s, p) + 1;
    return n;
}

/* Values of column col over all phases, NaN between phases and where a phase lacks it. */
static int gather(const tldr_schedule *s, int col, double *t, double *v)
{
    int n = 0;
    for (int p = 0; p < tldr_schedule_nphases(s); p++) {
        const int np = tldr_schedule_npoints(s, p);
        for (int q = 0; q < np; q++, n++) {
            t[n] = tldr_schedule_time(s, p, q);
            v[n] = tldr_schedule_value(s, p, q, col);
        }
        t[n] = tldr_schedule_time(s, p, np - 1);
        v[n++] = NAN;
    }
    return n;
}

static tldr_status new_chart(tldr_svg_chart **ch, const char *title, const char *label, const char *unit,
                             tldr_error *err)
{
    tldr_status st = tldr_svg_chart_create(ch, err);
    if (st == TLDR_OK && title) st = tldr_svg_chart_title(*ch, title, err);
    if (st == TLDR_OK) st = tldr_svg_chart_xlabel(*ch, "t", "s", err);
    if (st == TLDR_OK) st = tldr_svg_chart_ylabel(*ch, label, unit, err);
    if (st == TLDR_OK) {
        tldr_svg_chart_legend(*ch, TLDR_SVG_LEGEND_OUTSIDE_RIGHT);
        tldr_svg_chart_legend_width(*ch, LEGEND_COLUMN_PX);
    }
    return st;
}

/* One chart with a series per listed column (fmt with %d for rods, or a plain name with count 1). */
static tldr_status family_chart(const tldr_schedule *s, const char *fmt, int count, const char *label,
                                const char *unit, const char *title, tldr_svg_canvas *cv, double y0, tldr_error *err)
{
    const int np = total_points(s);
    double *t = malloc(sizeof(double) * (size_t)np), *v = malloc(sizeof(double) * (size_t)np);
    tldr_svg_chart *ch = NULL;
    tldr_status st = (t && v) ? new_chart(&ch, title, label, unit, err)
                              : tldr_error_set(err, TLDR_ERR_NOMEM, "plot: out of memory");
    int series = 0;
    for (int i = 0; i < count && st == TLDR_OK; i++) {
        const int col = tldr_schedule_findf(s, fmt, i);
        if (col < 0) continue;
        const int n = gather(s, col, t, v);
        char legend[64];
        if (count > 1) snprintf(legend, sizeof legend, "rod %d", i);
        else snprintf(legend, sizeof legend, "%s", tldr_schedule_column_info(s, col)->name);
        tldr_svg_style sty = {.color = palette[i % 10], .width_px = 1.6};
        st = tldr_svg_chart_add_series(ch, legend, t, v, (size_t)n, &sty, err);
        series++;
    }
    if (st == TLDR_OK && series == 0) st = tldr_error_set(err, TLDR_ERR_INVALID, "plot: no variable '%s'", fmt);
    if (st == TLDR_OK) st = tldr_svg_chart_render(ch, cv, 0, y0, PANEL_W, PANEL_H, err);
    tldr_svg_chart_free(ch);
    free(t);
    free(v);
    return st;
}

static tldr_status finish(tldr_svg_canvas *cv, tldr_status st, FILE *f, tldr_error *err)
{
    if (st == TLDR_OK) st = tldr_svg_canvas_write(cv, f, err);
    tldr_svg_canvas_free(cv);
    return st;
}

tldr_status tldr_write_roll_svg(const tldr_report *r, FILE *f, tldr_error *err)
{
    char title[256];
    tldr_report_title(r, title, sizeof title);
    tldr_svg_canvas *cv;
    tldr_status st = tldr_svg_canvas_create(PANEL_W, 2 * PANEL_H, &cv, err);
    if (st != TLDR_OK) return st;
    st = family_chart(r->schedule, "theta", 1, "roll angle θ", "rad", title, cv, 0, err);
    if (st == TLDR_OK) st = family_chart(r->schedule, "theta_dot", 1, "roll rate dθ/dt", "rad/s", NULL, cv, PANEL_H, err);
    return finish(cv, st, f, err);
}

tldr_status tldr_write_rods_svg(const tldr_report *r, FILE *f, tldr_error *err)
{
    const int K = r->task->rods.K;
    char title[256];
    tldr_report_title(r, title, sizeof title);
    tldr_svg_canvas *cv;
    tldr_status st = tldr_svg_canvas_create(PANEL_W, 3 * PANEL_H, &cv, err);
    if (st != TLDR_OK) return st;
    st = family_chart(r->schedule, "l_%d", K, "extension l_i", "m", title, cv, 0, err);
    if (st == TLDR_OK) st = family_chart(r->schedule, "F_%d", K, "actuator force F_i", "N", NULL, cv, PANEL_H, err);
    if (st == TLDR_OK)
        st = family_chart(r->schedule, "lambda_%d", K, "tip normal force λ_i", "N", NULL, cv, 2 * PANEL_H, err);
    return finish(cv, st, f, err);
}

/* Support normal force and friction use: N_s and |T_s| / (mu_s N_s) while rolling, R_n and |R_t| / (mu_E R_n) on the
 * edge, each as its own series. */
tldr_status tldr_write_support_svg(const tldr_report *r, FILE *f, tldr_error *err)
{
    const tldr_consistent_params *cp = &r->task->rods;
    const tldr_schedule *s = r->schedule;
    const int np = total_points(s);
    double *t = malloc(sizeof(double) * (size_t)np * 5);
    if (!t) return tldr_error_set(err, TLDR_ERR_NOMEM, "plot: out of memory");
    double *N[2] = {t + np, t + 2 * np}, *use[2] = {t + 3 * np, t + 4 * np};
    const char *normal[2] = {"N_s", "R_n"}, *tangential[2] = {"T_s", "R_t"};
    const double mu[2] = {cp->mu_s, cp->mu_E};
    int present[2] = {0, 0}, n = 0;
    for (int p = 0; p < tldr_schedule_nphases(s); p++) {
        for (int q = 0; q <= tldr_schedule_npoints(s, p); q++, n++) {
            const int end = q == tldr_schedule_npoints(s, p); /* a gap between phases */
            t[n] = tldr_schedule_time(s, p, end ? q - 1 : q);
            for (int k = 0; k < 2; k++) {
                const int iN = tldr_schedule_find(s, normal[k]), iT = tldr_schedule_find(s, tangential[k]);
                const double nv = !end && iN >= 0 ? tldr_schedule_value(s, p, q, iN) : NAN;
                const double tv = !end && iT >= 0 ? tldr_schedule_value(s, p, q, iT) : NAN;
                N[k][n] = nv;
                use[k][n] = (mu[k] > 0 && nv > 0) ? fabs(tv) / (mu[k] * nv) : NAN;
                present[k] |= isfinite(nv);
            }
        }
    }
    char title[256];
    tldr_report_title(r, title, sizeof title);
    const char *series[2][2] = {{"N_s rolling", "R_n on the edge"}, {"sphere cone", "edge cone"}};
    const char *colors[2] = {"#1f77b4", "#d62728"};
    tldr_svg_canvas *cv = NULL;
    tldr_status st = tldr_svg_canvas_create(PANEL_W, 2 * PANEL_H, &cv, err);
    for (int panel = 0; panel < 2 && st == TLDR_OK; panel++) {
        tldr_svg_chart *ch = NULL;
        st = panel == 0 ? new_chart(&ch, title, "support normal force", "N", err)
                        : new_chart(&ch, NULL, "friction use |T|/(μ N)", NULL, err);
        if (st == TLDR_OK && panel == 1) st = tldr_svg_chart_yrange(ch, 0.0, 1.05, err);
        for (int k = 0; k < 2 && st == TLDR_OK; k++) {
            if (!present[k]) continue;
            tldr_svg_style sty = {.color = colors[k]};
            st = tldr_svg_chart_add_series(ch, series[panel][k], t, panel ? use[k] : N[k], (size_t)n, &sty, err);
        }
        if (st == TLDR_OK && panel == 1) st = tldr_svg_chart_add_hline(ch, 1.0, "cone limit", NULL, err);
        if (st == TLDR_OK) st = tldr_svg_chart_render(ch, cv, 0, panel * PANEL_H, PANEL_W, PANEL_H, err);
        tldr_svg_chart_free(ch);
    }
    free(t);
    return cv ? finish(cv, st, f, err) : st;
}
