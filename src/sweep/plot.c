/* The sweep's plots (docs/sweeps.md, "Plots"): for two axes a feasibility map, for one axis the objective and the
 * peak actuator force against the axis.
 *
 * A grid's map is a table of cells, one per pair of values, in the order the sweep lists them: a log range or a
 * list of names reads as well as a linear range, and a point that failed has a cell to say how. A zip or sample has
 * no table, so its map is a scatter over the two (numeric) axes. Solved points take the objective's colour (viridis,
 * low to high), the others a fixed colour per outcome; a solved point whose replay through the plant failed is
 * outlined in red. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/atomic_file.h"
#include "plot/svg.h"
#include "sweep/collect.h"
#include "sweep/sweep_internal.h"

#define TRY(expr)                                                                                                     \
    do {                                                                                                              \
        tldr_status try_st_ = (expr);                                                                                 \
        if (try_st_ != TLDR_OK) return try_st_;                                                                       \
    } while (0)

static const char *const class_fill[] = {"#ffffff", NULL, "#bdbdbd", "#f4b6b6", "#303030"}; /* by pt_status */
static const char *const class_label[] = {"pending", "solved", "did not converge", "refused before solving",
                                          "error"};
static const char *const cell_text[] = {"pending", "", "no conv.", "refused", "error"};
#define VERIFY_FAILED_COLOR "#d62728"

/* viridis at six stops, linearly interpolated: t = 0 low objective, 1 high */
static void viridis(double t, char *out, size_t n)
{
    static const double stop[6][3] = {{68, 1, 84}, {65, 68, 135}, {42, 120, 142}, {34, 168, 132}, {122, 209, 81},
                                      {253, 231, 37}};
    t = isfinite(t) ? fmin(1.0, fmax(0.0, t)) : 0.5;
    const double x = t * 5.0;
    int k = (int)x;
    if (k > 4) k = 4;
    const double f = x - k;
    int rgb[3];
    for (int c = 0; c < 3; c++) rgb[c] = (int)lround(stop[k][c] + f * (stop[k + 1][c] - stop[k][c]));
    snprintf(out, n, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
}

static int light(const char *hex)
{
    unsigned r, g, b;
    if (sscanf(hex, "#%2x%2x%2x", &r, &g, &b) != 3) return 1;
    return 0.299 * r + 0.587 * g + 0.114 * b > 140;
}

typedef struct objective_range {
    double lo, hi;
    char unit[24];
    int any;
} objective_range;

static objective_range range_of(const sweep_plan *plan, const sweep_row *rows)
{
    objective_range r = {INFINITY, -INFINITY, "", 0};
    for (int p = 0; p < plan->npoints; p++)
        if (rows[p].status == PT_SOLVED && isfinite(rows[p].sum.objective)) {
            r.lo = fmin(r.lo, rows[p].sum.objective);
            r.hi = fmax(r.hi, rows[p].sum.objective);
            snprintf(r.unit, sizeof r.unit, "%s", rows[p].sum.objective_unit);
            r.any = 1;
        }
    return r;
}

static double shade(const objective_range *r, double v) { return r->hi > r->lo ? (v - r->lo) / (r->hi - r->lo) : 0.5; }

static void axis_label(const sweep_plan_axis *a, char *out, size_t n)
{
    if (a->unit[0]) snprintf(out, n, "%s [%s]", a->key, a->unit);
    else snprintf(out, n, "%s", a->key);
}

/* The colour bar and the outcome swatches, in a column from (x, y). */
static tldr_status legend(tldr_svg_canvas *cv, double x, double y, const objective_range *r, const int *present,
                          int verify_failed, tldr_error *err)
{
    if (r->any) {
        char title[64];
        snprintf(title, sizeof title, "objective%s%s%s", r->unit[0] ? " [" : "", r->unit, r->unit[0] ? "]" : "");
        TRY(tldr_svg_text(cv, x, y, title, 12, TLDR_SVG_ANCHOR_START, 0, NULL, err));
        const int slices = 40;
        const double h = 150, w = 18;
        for (int k = 0; k < slices; k++) {
            char c[16];
            viridis(1.0 - (k + 0.5) / slices, c, sizeof c);
            const tldr_svg_paint p = {.stroke = "none", .fill = c};
            TRY(tldr_svg_rect(cv, x, y + 10 + k * h / slices, w, h / slices + 0.5, &p, err));
        }
        char lo[32], hi[32];
        snprintf(hi, sizeof hi, "%.4g", r->hi);
        snprintf(lo, sizeof lo, "%.4g", r->lo);
        TRY(tldr_svg_text(cv, x + w + 6, y + 20, hi, 11, TLDR_SVG_ANCHOR_START, 0, NULL, err));
        TRY(tldr_svg_text(cv, x + w + 6, y + 10 + h, lo, 11, TLDR_SVG_ANCHOR_START, 0, NULL, err));
        y += h + 40;
    }
    for (int s = 0; s < 5; s++) {
        if (s == PT_SOLVED || !present[s]) continue;
        const tldr_svg_paint p = {.stroke = "#606060", .stroke_width_px = 1, .fill = class_fill[s],
                                  .dash = s == PT_PENDING ? "3 2" : NULL};
        TRY(tldr_svg_rect(cv, x, y - 11, 18, 14, &p, err));
        TRY(tldr_svg_text(cv, x + 26, y, class_label[s], 12, TLDR_SVG_ANCHOR_START, 0, NULL, err));
        y += 22;
    }
    if (verify_failed) {
        const tldr_svg_paint p = {.stroke = VERIFY_FAILED_COLOR, .stroke_width_px = 3, .fill = "none"};
        TRY(tldr_svg_rect(cv, x, y - 11, 18, 14, &p, err));
        TRY(tldr_svg_text(cv, x + 26, y, "solved, replay failed", 12, TLDR_SVG_ANCHOR_START, 0, NULL, err));
    }
    return TLDR_OK;
}

static int find_value(const sweep_plan_axis *a, const char *v)
{
    for (int k = 0; k < a->nvalues; k++)
        if (strcmp(a->values[k], v) == 0) return k;
    return -1;
}

static tldr_status grid_map(const sweep_plan *plan, const sweep_row *rows, tldr_svg_canvas **out, tldr_error *err)
{
    const sweep_plan_axis *ax = &plan->axis[0], *ay = &plan->axis[1];
    const int nx = ax->nvalues, ny = ay->nvalues;
    const double cw = fmin(110, fmax(48, 640.0 / nx)), chh = fmin(80, fmax(30, 420.0 / ny));
    const double left = 130, top = 60, bottom = 70, right = 240;
    char title[600], xl[200], yl[200];
    axis_label(ax, xl, sizeof xl);
    axis_label(ay, yl, sizeof yl);
    snprintf(title, sizeof title, "sweep %s: outcome and objective over %s and %s", plan->name, ax->key, ay->key);
    /* wide enough for the title at about 8 px a character (15 px sans) */
    const double W = fmax(left + nx * cw + right, 8.0 * (double)strlen(title) + 40);
    const double H = fmax(top + ny * chh + bottom, 330);
    TRY(tldr_svg_canvas_create(W, H, out, err));
    tldr_svg_canvas *cv = *out;
    TRY(tldr_svg_text(cv, W / 2, 28, title, 15, TLDR_SVG_ANCHOR_MIDDLE, 0, NULL, err));
    const objective_range r = range_of(plan, rows);
    int present[5] = {0}, verify_failed = 0;
    for (int p = 0; p < plan->npoints; p++) {
        const int ix = find_value(ax, plan->values[p * 2]), iy = find_value(ay, plan->values[p * 2 + 1]);
        if (ix < 0 || iy < 0) continue;
        const sweep_row *row = &rows[p];
        const double x = left + ix * cw, y = top + (ny - 1 - iy) * chh;
        char fill[16], text[32];
        snprintf(text, sizeof text, "%s", cell_text[row->status]);
        if (row->status == PT_SOLVED) {
            viridis(shade(&r, row->sum.objective), fill, sizeof fill);
            snprintf(text, sizeof text, "%.4g", row->sum.objective);
        } else {
            snprintf(fill, sizeof fill, "%s", class_fill[row->status]);
        }
        present[row->status] = 1;
        const tldr_svg_paint cell = {.stroke = "#ffffff", .stroke_width_px = 2, .fill = fill};
        TRY(tldr_svg_rect(cv, x, y, cw, chh, &cell, err));
        if (row->status == PT_PENDING) {
            const tldr_svg_paint dashed = {.stroke = "#909090", .stroke_width_px = 1, .fill = "none", .dash = "3 2"};
            TRY(tldr_svg_rect(cv, x + 3, y + 3, cw - 6, chh - 6, &dashed, err));
        }
        if (sweep_row_verification_failed(row)) {
            const tldr_svg_paint red = {.stroke = VERIFY_FAILED_COLOR, .stroke_width_px = 3, .fill = "none"};
            TRY(tldr_svg_rect(cv, x + 3, y + 3, cw - 6, chh - 6, &red, err));
            verify_failed = 1;
        }
        TRY(tldr_svg_text(cv, x + cw / 2, y + chh / 2 + 4, text, 11, TLDR_SVG_ANCHOR_MIDDLE, 0,
                          light(fill) ? "#000000" : "#ffffff", err));
    }
    for (int i = 0; i < nx; i++)
        TRY(tldr_svg_text(cv, left + (i + 0.5) * cw, top + ny * chh + 18, ax->values[i], 11, TLDR_SVG_ANCHOR_MIDDLE, 0,
                          NULL, err));
    for (int j = 0; j < ny; j++)
        TRY(tldr_svg_text(cv, left - 8, top + (ny - 1 - j + 0.5) * chh + 4, ay->values[j], 11, TLDR_SVG_ANCHOR_END, 0,
                          NULL, err));
    TRY(tldr_svg_text(cv, left + nx * cw / 2, top + ny * chh + 48, xl, 13, TLDR_SVG_ANCHOR_MIDDLE, 0, NULL, err));
    TRY(tldr_svg_text(cv, 30, top + ny * chh / 2, yl, 13, TLDR_SVG_ANCHOR_MIDDLE, -90, NULL, err));
    return legend(cv, left + nx * cw + 30, top + 10, &r, present, verify_failed, err);
}

/* Every value of axis a as a number (1), or not all numbers (0). */
static int numeric_axis(const sweep_plan *plan, int a, double *x)
{
    for (int p = 0; p < plan->npoints; p++) {
        const char *s = plan->values[p * plan->naxes + a];
        char *end;
        x[p] = strtod(s, &end);
        if (end == s || *end || !isfinite(x[p])) return 0;
    }
    return 1;
}

static tldr_status pad_range(double lo, double hi, double *a, double *b)
{
    const double pad = hi > lo ? 0.05 * (hi - lo) : (lo != 0 ? 0.1 * fabs(lo) : 1.0);
    *a = lo - pad;
    *b = hi + pad;
    return TLDR_OK;
}

static tldr_status scatter_map(const sweep_plan *plan, const sweep_row *rows, const double *x, const double *y,
                               tldr_svg_canvas **out, tldr_error *err)
{
    const double W = 900, H = 560, chart_w = 640;
    TRY(tldr_svg_canvas_create(W, H, out, err));
    tldr_svg_chart *ch = NULL;
    tldr_status st = tldr_svg_chart_create(&ch, err);
    char title[400], xl[200], yl[200];
    snprintf(title, sizeof title, "sweep %s: outcome and objective", plan->name);
    axis_label(&plan->axis[0], xl, sizeof xl);
    axis_label(&plan->axis[1], yl, sizeof yl);
    if (st == TLDR_OK) st = tldr_svg_chart_title(ch, title, err);
    if (st == TLDR_OK) st = tldr_svg_chart_xlabel(ch, xl, NULL, err);
    if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, yl, NULL, err);
    double lo = INFINITY, hi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (int p = 0; p < plan->npoints; p++) {
        lo = fmin(lo, x[p]);
        hi = fmax(hi, x[p]);
        ylo = fmin(ylo, y[p]);
        yhi = fmax(yhi, y[p]);
    }
    double a, b;
    pad_range(lo, hi, &a, &b);
    if (st == TLDR_OK) st = tldr_svg_chart_xrange(ch, a, b, err);
    pad_range(ylo, yhi, &a, &b);
    if (st == TLDR_OK) st = tldr_svg_chart_yrange(ch, a, b, err);
    tldr_svg_chart_legend(ch, TLDR_SVG_LEGEND_NONE);
    const objective_range r = range_of(plan, rows);
    int present[5] = {0}, verify_failed = 0;
    static const tldr_svg_marker marker[] = {TLDR_SVG_MARKER_SQUARE, TLDR_SVG_MARKER_CIRCLE, TLDR_SVG_MARKER_CROSS,
                                             TLDR_SVG_MARKER_SQUARE, TLDR_SVG_MARKER_CROSS};
    for (int p = 0; p < plan->npoints && st == TLDR_OK; p++) {
        const sweep_row *row = &rows[p];
        char c[16];
        if (row->status == PT_SOLVED) viridis(shade(&r, row->sum.objective), c, sizeof c);
        else snprintf(c, sizeof c, "%s", row->status == PT_PENDING ? "#909090" : row->status == PT_REFUSED
                                                                               ? "#e06666" : class_fill[row->status]);
        present[row->status] = 1;
        if (sweep_row_verification_failed(row)) {
            verify_failed = 1;
            const tldr_svg_style ring = {.color = VERIFY_FAILED_COLOR, .marker = TLDR_SVG_MARKER_SQUARE, .no_line = 1};
            st = tldr_svg_chart_add_series(ch, NULL, &x[p], &y[p], 1, &ring, err);
        }
        const tldr_svg_style sty = {.color = c, .marker = marker[row->status], .no_line = 1};
        if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, NULL, &x[p], &y[p], 1, &sty, err);
    }
    if (st == TLDR_OK) st = tldr_svg_chart_render(ch, *out, 0, 0, chart_w, H, err);
    tldr_svg_chart_free(ch);
    if (st == TLDR_OK) st = legend(*out, chart_w + 30, 70, &r, present, verify_failed, err);
    return st;
}

/* Objective and peak force against the one axis, failed points as vertical lines. */
static tldr_status axis_plot(const sweep_plan *plan, const sweep_row *rows, tldr_svg_canvas **out, tldr_error *err)
{
    const int n = plan->npoints;
    double *x = malloc(3 * (size_t)n * sizeof *x);
    if (!x) return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep plot: out of memory");
    double *obj = x + n, *force = x + 2 * n;
    const int numeric = numeric_axis(plan, 0, x);
    char xl[240];
    axis_label(&plan->axis[0], xl, sizeof xl);
    if (!numeric) {
        for (int p = 0; p < n; p++) x[p] = p;
        snprintf(xl + strlen(xl), sizeof xl - strlen(xl), ": point index");
    }
    int any_force = 0;
    for (int p = 0; p < n; p++) {
        obj[p] = rows[p].status == PT_SOLVED ? rows[p].sum.objective : NAN;
        force[p] = rows[p].status == PT_SOLVED ? rows[p].sum.peak_force_N : NAN;
        any_force |= isfinite(force[p]);
    }
    const objective_range r = range_of(plan, rows);
    const int panels = any_force ? 2 : 1;
    const double W = 820, PH = 300;
    tldr_status st = tldr_svg_canvas_create(W, panels * PH, out, err);
    double lo = INFINITY, hi = -INFINITY;
    for (int p = 0; p < n; p++) {
        lo = fmin(lo, x[p]);
        hi = fmax(hi, x[p]);
    }
    for (int panel = 0; panel < panels && st == TLDR_OK; panel++) {
        tldr_svg_chart *ch = NULL;
        st = tldr_svg_chart_create(&ch, err);
        char title[300], ylabel[64];
        snprintf(title, sizeof title, "sweep %s", plan->name);
        snprintf(ylabel, sizeof ylabel, "%s", panel ? "peak actuator force" : "objective");
        if (st == TLDR_OK && panel == 0) st = tldr_svg_chart_title(ch, title, err);
        if (st == TLDR_OK) st = tldr_svg_chart_xlabel(ch, xl, NULL, err);
        if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, ylabel, panel ? "N" : (r.unit[0] ? r.unit : NULL), err);
        double a, b;
        pad_range(lo, hi, &a, &b);
        if (st == TLDR_OK) st = tldr_svg_chart_xrange(ch, a, b, err);
        tldr_svg_chart_legend(ch, TLDR_SVG_LEGEND_OUTSIDE_RIGHT);
        tldr_svg_chart_legend_width(ch, 170);
        const tldr_svg_style sty = {.color = panel ? "#d62728" : "#1f77b4", .marker = TLDR_SVG_MARKER_CIRCLE};
        if (st == TLDR_OK)
            st = tldr_svg_chart_add_series(ch, panel ? "peak force" : "objective", x, panel ? force : obj, (size_t)n,
                                           &sty, err);
        int labelled[5] = {0};
        for (int p = 0; p < n && st == TLDR_OK; p++) {
            const pt_status s = rows[p].status;
            if (s == PT_SOLVED) continue;
            const tldr_svg_style line = {.color = s == PT_REFUSED ? "#e06666" : "#909090",
                                         .dash = s == PT_PENDING ? "2 3" : "6 3", .width_px = 1.2};
            st = tldr_svg_chart_add_vline(ch, x[p], labelled[s]++ ? NULL : class_label[s], &line, err);
        }
        if (st == TLDR_OK) st = tldr_svg_chart_render(ch, *out, 0, panel * PH, W, PH, err);
        tldr_svg_chart_free(ch);
    }
    free(x);
    return st;
}

static tldr_status save(tldr_svg_canvas *cv, const char *dir, const char *name, tldr_error *err)
{
    char path[4400];
    tldr_status st = sweep_path(path, sizeof path, err, "%s/%s", dir, name);
    tldr_atomic_file af;
    if (st == TLDR_OK) st = tldr_atomic_open(&af, path, err);
    if (st != TLDR_OK) return st;
    st = tldr_svg_canvas_write(cv, af.fp, err);
    if (st != TLDR_OK) {
        tldr_atomic_abort(&af);
        return st;
    }
    return tldr_atomic_commit(&af, err);
}

tldr_status sweep_plots_write(const sweep_plan *plan, const sweep_row *rows, const char *dir, char names[2][32],
                              tldr_error *err)
{
    names[0][0] = names[1][0] = '\0';
    tldr_svg_canvas *cv = NULL;
    tldr_status st = TLDR_OK;
    const char *name = NULL;
    if (plan->naxes == 1) {
        name = "axis.svg";
        st = axis_plot(plan, rows, &cv, err);
    } else if (plan->naxes == 2 && plan->combine == TLDR_SWEEP_GRID) {
        name = "map.svg";
        st = grid_map(plan, rows, &cv, err);
    } else if (plan->naxes == 2) {
        double *xy = malloc(2 * (size_t)plan->npoints * sizeof *xy);
        if (!xy) return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep plot: out of memory");
        if (numeric_axis(plan, 0, xy) && numeric_axis(plan, 1, xy + plan->npoints)) {
            name = "map.svg";
            st = scatter_map(plan, rows, xy, xy + plan->npoints, &cv, err);
        }
        free(xy);
    }
    if (st == TLDR_OK && name && cv) st = save(cv, dir, name, err);
    if (st == TLDR_OK && name) snprintf(names[0], sizeof names[0], "%s", name);
    tldr_svg_canvas_free(cv);
    return st;
}
