/* svg_chart.c — line chart on top of the SVG canvas (see svg.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot/svg.h"
#include "plot/svg_internal.h"

typedef struct chart_style {
    char *color;
    char *dash; /* NULL = solid */
    double width;
    tldr_svg_marker marker;
    int every;
    int no_line;
} chart_style;

typedef struct series {
    char *name;
    double *x, *y;
    size_t n;
    chart_style st;
} series;

typedef struct refline {
    int vertical;
    double v;
    char *label;
    chart_style st;
} refline;

typedef struct note {
    double x, y;
    char *text;
    int dot;
} note;

struct tldr_svg_chart {
    char *title, *xlabel, *ylabel;
    int has_xr, has_yr;
    double xr[2], yr[2];
    tldr_svg_legend_pos legend;
    double legend_min_w; /* reserved legend column beside the plot (OUTSIDE_RIGHT) [px] */
    series *s;
    size_t ns;
    refline *r;
    size_t nr;
    note *notes;
    size_t nn;
    int palette_next;
};

static const char *const PALETTE[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                      "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
#define NPALETTE (sizeof PALETTE / sizeof PALETTE[0])

static char *dup_str(const char *s)
{
    if (!s) return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

static int safe_attr(const char *s)
{
    for (; s && *s; s++)
        if (*s == '"' || *s == '<' || *s == '>' || *s == '&') return 0;
    return 1;
}

tldr_status tldr_svg_chart_create(tldr_svg_chart **out, tldr_error *err)
{
    *out = calloc(1, sizeof **out);
    if (!*out) return tldr_error_set(err, TLDR_ERR_NOMEM, "svg chart: out of memory");
    return TLDR_OK;
}

static void free_style(chart_style *st)
{
    free(st->color);
    free(st->dash);
}

void tldr_svg_chart_free(tldr_svg_chart *ch)
{
    if (!ch) return;
    free(ch->title);
    free(ch->xlabel);
    free(ch->ylabel);
    for (size_t i = 0; i < ch->ns; i++) {
        free(ch->s[i].name);
        free(ch->s[i].x);
        free(ch->s[i].y);
        free_style(&ch->s[i].st);
    }
    for (size_t i = 0; i < ch->nr; i++) {
        free(ch->r[i].label);
        free_style(&ch->r[i].st);
    }
    for (size_t i = 0; i < ch->nn; i++) free(ch->notes[i].text);
    free(ch->s);
    free(ch->r);
    free(ch->notes);
    free(ch);
}

static tldr_status set_str(char **dst, const char *label, const char *unit, tldr_error *err)
{
    size_t n = strlen(label ? label : "") + strlen(unit ? unit : "") + 4;
    char *s = malloc(n);
    if (!s) return tldr_error_set(err, TLDR_ERR_NOMEM, "svg chart: out of memory");
    if (unit && *unit) snprintf(s, n, "%s [%s]", label ? label : "", unit);
    else snprintf(s, n, "%s", label ? label : "");
    free(*dst);
    *dst = s;
    return TLDR_OK;
}

tldr_status tldr_svg_chart_title(tldr_svg_chart *ch, const char *title, tldr_error *err)
{
    return set_str(&ch->title, title, NULL, err);
}

tldr_status tldr_svg_chart_xlabel(tldr_svg_chart *ch, const char *label, const char *unit, tldr_error *err)
{
    return set_str(&ch->xlabel, label, unit, err);
}

tldr_status tldr_svg_chart_ylabel(tldr_svg_chart *ch, const char *label, const char *unit, tldr_error *err)
{
    return set_str(&ch->ylabel, label, unit, err);
}

static tldr_status set_range(double *r, int *has, const char *axis, double lo, double hi, tldr_error *err)
{
    if (!isfinite(lo) || !isfinite(hi) || !(lo < hi))
        return tldr_error_set(err, TLDR_ERR_INVALID, "svg chart: %s range [%g, %g] needs finite lo < hi", axis, lo,
                              hi);
    r[0] = lo;
    r[1] = hi;
    *has = 1;
    return TLDR_OK;
}

tldr_status tldr_svg_chart_xrange(tldr_svg_chart *ch, double lo, double hi, tldr_error *err)
{
    return set_range(ch->xr, &ch->has_xr, "x", lo, hi, err);
}

tldr_status tldr_svg_chart_yrange(tldr_svg_chart *ch, double lo, double hi, tldr_error *err)
{
    return set_range(ch->yr, &ch->has_yr, "y", lo, hi, err);
}

void tldr_svg_chart_legend(tldr_svg_chart *ch, tldr_svg_legend_pos pos) { ch->legend = pos; }

void tldr_svg_chart_legend_width(tldr_svg_chart *ch, double min_px) { ch->legend_min_w = min_px > 0 ? min_px : 0; }

static tldr_status make_style(tldr_svg_chart *ch, const tldr_svg_style *in, const char *def_color,
                              const char *def_dash, double def_width, chart_style *out, tldr_error *err)
{
    memset(out, 0, sizeof *out);
    const char *color = in && in->color ? in->color : def_color;
    if (!color) color = PALETTE[ch->palette_next++ % NPALETTE];
    const char *dash = in ? in->dash : def_dash;
    if (!safe_attr(color) || !safe_attr(dash))
        return tldr_error_set(err, TLDR_ERR_INVALID, "svg chart: colour or dash contains markup characters");
    out->color = dup_str(color);
    out->dash = dash && *dash ? dup_str(dash) : NULL;
    out->width = in && in->width_px > 0.0 ? in->width_px : def_width;
    out->marker = in ? in->marker : TLDR_SVG_MARKER_NONE;
    out->every = in && in->marker_every > 1 ? in->marker_every : 1;
    out->no_line = in ? in->no_line : 0;
    if (!out->color || (dash && *dash && !out->dash)) {
        free_style(out);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "svg chart: out of memory");
    }
    if ((int)out->marker < 0 || out->marker > TLDR_SVG_MARKER_CROSS) {
        free_style(out);
        return tldr_error_set(err, TLDR_ERR_INVALID, "svg chart: unknown marker %d", (int)out->marker);
    }
    return TLDR_OK;
}

tldr_status tldr_svg_chart_add_series(tldr_svg_chart *ch, const char *name, const double *x, const double *y,
                                      size_t n, const tldr_svg_style *style, tldr_error *err)
{
    if (!x || !y || n == 0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "svg chart: series '%s' has no points", name ? name : "");
    series *grown = realloc(ch->s, (ch->ns + 1) * sizeof *grown);
    if (!grown) return tldr_error_set(err, TLDR_ERR_NOMEM, "svg chart: out of memory");
    ch->s = grown;
    series *s = &ch->s[ch->ns];
    memset(s, 0, sizeof *s);
    tldr_status st = make_style(ch, style, NULL, NULL, 2.0, &s->st, err);
    if (st != TLDR_OK) return st;
    s->name = name && *name ? dup_str(name) : NULL;
    s->x = malloc(n * sizeof *s->x);
    s->y = malloc(n * sizeof *s->y);
    if (!s->x || !s->y || (name && *name && !s->name)) {
        free(s->x);
        free(s->y);
        free(s->name);
        free_style(&s->st);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "svg chart: out of memory");
    }
    memcpy(s->x, x, n * sizeof *x);
    memcpy(s->y, y, n * sizeof *y);
    s->n = n;
    ch->ns++;
    return TLDR_OK;
}

static tldr_status add_refline(tldr_svg_chart *ch, int vertical, double v, const char *label,
                               const tldr_svg_style *style, tldr_error *err)
{
    if (!isfinite(v)) return tldr_error_set(err, TLDR_ERR_INVALID, "svg chart: reference line at %g", v);
    refline *grown = realloc(ch->r, (ch->nr + 1) * sizeof *grown);
    if (!grown) return tldr_error_set(err, TLDR_ERR_NOMEM, "svg chart: out of memory");
    ch->r = grown;
    refline *r = &ch->r[ch->nr];
    memset(r, 0, sizeof *r);
    tldr_status st = make_style(ch, style, "#555555", "6 4", 1.5, &r->st, err);
    if (st != TLDR_OK) return st;
    r->vertical = vertical;
    r->v = v;
    r->label = label && *label ? dup_str(label) : NULL;
    if (label && *label && !r->label) {
        free_style(&r->st);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "svg chart: out of memory");
    }
    ch->nr++;
    return TLDR_OK;
}

tldr_status tldr_svg_chart_add_vline(tldr_svg_chart *ch, double x, const char *label, const tldr_svg_style *style,
                                     tldr_error *err)
{
    return add_refline(ch, 1, x, label, style, err);
}

tldr_status tldr_svg_chart_add_hline(tldr_svg_chart *ch, double y, const char *label, const tldr_svg_style *style,
                                     tldr_error *err)
{
    return add_refline(ch, 0, y, label, style, err);
}

tldr_status tldr_svg_chart_add_note(tldr_svg_chart *ch, double x, double y, const char *text, int dot,
                                    tldr_error *err)
{
    if (!isfinite(x) || !isfinite(y)) return tldr_error_set(err, TLDR_ERR_INVALID, "svg chart: note at (%g, %g)", x, y);
    note *grown = realloc(ch->notes, (ch->nn + 1) * sizeof *grown);
    if (!grown) return tldr_error_set(err, TLDR_ERR_NOMEM, "svg chart: out of memory");
    ch->notes = grown;
    note *nt = &ch->notes[ch->nn];
    nt->x = x;
    nt->y = y;
    nt->dot = dot;
    nt->text = dup_str(text ? text : "");
    if (!nt->text) return tldr_error_set(err, TLDR_ERR_NOMEM, "svg chart: out of memory");
    ch->nn++;
    return TLDR_OK;
}

tldr_status tldr_svg_nice_ticks(double lo, double hi, int target, double *first, double *step, int *count,
                                tldr_error *err)
{
    if (!isfinite(lo) || !isfinite(hi) || !(lo < hi) || target < 2)
        return tldr_error_set(err, TLDR_ERR_INVALID, "svg ticks: range [%g, %g] with %d intervals", lo, hi, target);
    const double raw = (hi - lo) / target, mag = pow(10.0, floor(log10(raw))), f = raw / mag;
    const double nice = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 2.5 ? 2.5 : f <= 5.0 ? 5.0 : 10.0;
    const double s = nice * mag;
    const double f0 = ceil(lo / s - 1e-9) * s;
    *step = s;
    *first = fabs(f0) < 1e-12 * s ? 0.0 : f0;
    *count = (int)floor((hi - *first) / s + 1e-9) + 1;
    return TLDR_OK;
}

/* Decimals needed to print multiples of step exactly (0.25 → 2, 2.5 → 1, 50 → 0). */
static int tick_decimals(double step)
{
    for (int d = 0; d < 10; d++) {
        double v = step * pow(10.0, d);
        if (fabs(v - round(v)) < 1e-6 * fmax(1.0, v)) return d;
    }
    return 10;
}

/* Number of displayed characters of a UTF-8 string (combining marks counted too; good enough for box sizes). */
static size_t utf8_len(const char *s)
{
    size_t n = 0;
    for (; s && *s; s++)
        if (((unsigned char)*s & 0xC0) != 0x80) n++;
    return n;
}

/* Range of one axis: fixed, or the data range extended to the enclosing ticks. */
static tldr_status axis_range(const tldr_svg_chart *ch, int is_x, double *lo, double *hi, tldr_error *err)
{
    if (is_x ? ch->has_xr : ch->has_yr) {
        *lo = is_x ? ch->xr[0] : ch->yr[0];
        *hi = is_x ? ch->xr[1] : ch->yr[1];
        return TLDR_OK;
    }
    double a = INFINITY, b = -INFINITY;
    for (size_t i = 0; i < ch->ns; i++)
        for (size_t k = 0; k < ch->s[i].n; k++) {
            double x = ch->s[i].x[k], y = ch->s[i].y[k];
            if (!isfinite(x) || !isfinite(y)) continue;
            double v = is_x ? x : y;
            a = fmin(a, v);
            b = fmax(b, v);
        }
    if (!(a <= b)) { a = 0.0; b = 1.0; }
    if (a == b) {
        double pad = a == 0.0 ? 1.0 : 0.1 * fabs(a);
        a -= pad;
        b += pad;
    }
    double first, step;
    int count;
    tldr_status st = tldr_svg_nice_ticks(a, b, 6, &first, &step, &count, err);
    if (st != TLDR_OK) return st;
    *lo = floor(a / step + 1e-9) * step;
    *hi = ceil(b / step - 1e-9) * step;
    return TLDR_OK;
}

typedef struct frame {
    double px, py, pw, ph; /* plot area in canvas px */
    double x0, x1, y0, y1; /* data ranges */
} frame;

static double map_x(const frame *f, double x)
{
    double v = f->px + (x - f->x0) / (f->x1 - f->x0) * f->pw;
    return fmax(-1e6, fmin(1e6, v)); /* keep far-off points finite; the clip path hides them */
}

static double map_y(const frame *f, double y)
{
    double v = f->py + f->ph - (y - f->y0) / (f->y1 - f->y0) * f->ph;
    return fmax(-1e6, fmin(1e6, v));
}

#define TRY(call)                               \
    do {                                        \
        st = (call);                            \
        if (st != TLDR_OK) goto done;           \
    } while (0)

static tldr_status draw_marker(tldr_svg_canvas *c, tldr_svg_marker m, double x, double y, const char *color,
                               tldr_error *err)
{
    tldr_svg_paint p = {color, 1.5, color, NULL, 0.0};
    switch (m) {
    case TLDR_SVG_MARKER_CIRCLE: return tldr_svg_circle(c, x, y, 3.5, &p, err);
    case TLDR_SVG_MARKER_SQUARE: return tldr_svg_rect(c, x - 3.5, y - 3.5, 7.0, 7.0, &p, err);
    case TLDR_SVG_MARKER_CROSS: {
        tldr_status st = tldr_svg_line(c, x - 4, y - 4, x + 4, y + 4, &p, err);
        return st == TLDR_OK ? tldr_svg_line(c, x - 4, y + 4, x + 4, y - 4, &p, err) : st;
    }
    default: return TLDR_OK;
    }
}

static tldr_status draw_axes(const tldr_svg_chart *ch, tldr_svg_canvas *c, const frame *f, tldr_error *err)
{
    tldr_status st = TLDR_OK;
    const tldr_svg_paint grid = {"#dddddd", 1.0, NULL, NULL, 0.0}, axis = {"black", 1.0, NULL, NULL, 0.0};
    double ytick_px = 0.0; /* the widest y tick label: the rotated y label goes left of it */
    for (int is_x = 1; is_x >= 0; is_x--) {
        double lo = is_x ? f->x0 : f->y0, hi = is_x ? f->x1 : f->y1, first, step;
        int count;
        TRY(tldr_svg_nice_ticks(lo, hi, is_x ? 8 : 6, &first, &step, &count, err));
        int dec = tick_decimals(step);
        for (int i = 0; i < count; i++) {
            double v = first + i * step;
            if (fabs(v) < 1e-9 * step) v = 0.0;
            char lab[64];
            snprintf(lab, sizeof lab, "%.*f", dec, v);
            if (is_x) {
                double X = map_x(f, v);
                TRY(tldr_svg_line(c, X, f->py, X, f->py + f->ph, &grid, err));
                TRY(tldr_svg_line(c, X, f->py + f->ph, X, f->py + f->ph + 5, &axis, err));
                TRY(tldr_svg_text(c, X, f->py + f->ph + 19, lab, 12, TLDR_SVG_ANCHOR_MIDDLE, 0, NULL, err));
            } else {
                double Y = map_y(f, v);
                TRY(tldr_svg_line(c, f->px, Y, f->px + f->pw, Y, &grid, err));
                TRY(tldr_svg_line(c, f->px - 5, Y, f->px, Y, &axis, err));
                TRY(tldr_svg_text(c, f->px - 8, Y + 4, lab, 12, TLDR_SVG_ANCHOR_END, 0, NULL, err));
                ytick_px = fmax(ytick_px, 7.0 * (double)strlen(lab));
            }
        }
    }
    TRY(tldr_svg_rect(c, f->px, f->py, f->pw, f->ph, &axis, err));
    if (ch->xlabel)
        TRY(tldr_svg_text(c, f->px + f->pw / 2, f->py + f->ph + 40, ch->xlabel, 14, TLDR_SVG_ANCHOR_MIDDLE, 0, NULL,
                          err));
    if (ch->ylabel) {
        /* the rotated label must stay within its own panel (about the plot height plus its margins), or it runs
         * into the panel above or below: a long label gets a smaller font */
        const double chars = (double)utf8_len(ch->ylabel), room = f->ph + 40.0;
        const double font = chars * 0.58 * 14.0 > room ? fmax(8.0, room / (0.58 * chars)) : 14.0;
        const double x = fmin(f->px - 52, f->px - 8 - ytick_px - 0.5 * font - 4); /* clear of the tick labels */
        TRY(tldr_svg_text(c, x, f->py + f->ph / 2, ch->ylabel, font, TLDR_SVG_ANCHOR_MIDDLE, -90, NULL, err));
    }
done:
    return st;
}

static tldr_status draw_data(const tldr_svg_chart *ch, tldr_svg_canvas *c, const frame *f, tldr_error *err)
{
    tldr_status st = TLDR_OK;
    double *X = NULL, *Y = NULL;
    for (size_t i = 0; i < ch->nr; i++) {
        const refline *r = &ch->r[i];
        tldr_svg_paint p = {r->st.color, r->st.width, NULL, r->st.dash, 0.0};
        if (r->vertical) TRY(tldr_svg_line(c, map_x(f, r->v), f->py, map_x(f, r->v), f->py + f->ph, &p, err));
        else TRY(tldr_svg_line(c, f->px, map_y(f, r->v), f->px + f->pw, map_y(f, r->v), &p, err));
    }
    for (size_t i = 0; i < ch->ns; i++) {
        const series *s = &ch->s[i];
        free(X);
        free(Y);
        X = malloc(s->n * sizeof *X);
        Y = malloc(s->n * sizeof *Y);
        if (!X || !Y) {
            st = tldr_error_set(err, TLDR_ERR_NOMEM, "svg chart: out of memory");
            goto done;
        }
        for (size_t k = 0; k < s->n; k++) {
            int ok = isfinite(s->x[k]) && isfinite(s->y[k]);
            X[k] = ok ? map_x(f, s->x[k]) : NAN;
            Y[k] = ok ? map_y(f, s->y[k]) : NAN;
        }
        tldr_svg_paint p = {s->st.color, s->st.width, NULL, s->st.dash, 0.0};
        if (!s->st.no_line) TRY(tldr_svg_polyline(c, X, Y, s->n, &p, err));
        if (s->st.marker != TLDR_SVG_MARKER_NONE)
            for (size_t k = 0; k < s->n; k += (size_t)s->st.every)
                if (isfinite(X[k])) TRY(draw_marker(c, s->st.marker, X[k], Y[k], s->st.color, err));
    }
    for (size_t i = 0; i < ch->nn; i++) {
        const note *nt = &ch->notes[i];
        double x = map_x(f, nt->x), y = map_y(f, nt->y);
        if (nt->dot) {
            tldr_svg_paint p = {"black", 1.0, "black", NULL, 0.0};
            TRY(tldr_svg_circle(c, x, y, 3.0, &p, err));
        }
        TRY(tldr_svg_text(c, x + 4, y - 4, nt->text, 11, TLDR_SVG_ANCHOR_START, 0, NULL, err));
    }
done:
    free(X);
    free(Y);
    return st;
}

#define LEGEND_ROW_H 18.0

/* Legend box size in px (0 x 0 when nothing is listed). Text width is estimated at 6.2 px per character (12 px sans-serif). */
static void legend_size(const tldr_svg_chart *ch, double *w, double *h)
{
    size_t rows = 0, maxlen = 0;
    for (size_t i = 0; i < ch->ns; i++)
        if (ch->s[i].name) { rows++; maxlen = utf8_len(ch->s[i].name) > maxlen ? utf8_len(ch->s[i].name) : maxlen; }
    for (size_t i = 0; i < ch->nr; i++)
        if (ch->r[i].label) { rows++; maxlen = utf8_len(ch->r[i].label) > maxlen ? utf8_len(ch->r[i].label) : maxlen; }
    *w = rows ? 44.0 + 6.2 * (double)maxlen : 0.0;
    *h = rows ? 8.0 + LEGEND_ROW_H * (double)rows : 0.0;
}

static tldr_status draw_legend(const tldr_svg_chart *ch, tldr_svg_canvas *c, const frame *f, tldr_error *err)
{
    tldr_status st = TLDR_OK;
    if (ch->legend == TLDR_SVG_LEGEND_NONE) return TLDR_OK;
    double w, h;
    legend_size(ch, &w, &h);
    if (w == 0.0) return TLDR_OK;
    const double row_h = LEGEND_ROW_H;
    int right = ch->legend == TLDR_SVG_LEGEND_TOP_RIGHT || ch->legend == TLDR_SVG_LEGEND_BOTTOM_RIGHT;
    int top = ch->legend == TLDR_SVG_LEGEND_TOP_RIGHT || ch->legend == TLDR_SVG_LEGEND_TOP_LEFT ||
              ch->legend == TLDR_SVG_LEGEND_OUTSIDE_RIGHT;
    double x = right ? f->px + f->pw - w - 8 : f->px + 8, y = top ? f->py + 8 : f->py + f->ph - h - 8;
    if (ch->legend == TLDR_SVG_LEGEND_OUTSIDE_RIGHT) x = f->px + f->pw + 12;
    const tldr_svg_paint box = {"#999999", 1.0, "white", NULL, 0.9};
    TRY(tldr_svg_rect(c, x, y, w, h, &box, err));
    double yy = y + 4 + row_h / 2;
    for (int pass = 0; pass < 2; pass++) {
        size_t n = pass == 0 ? ch->ns : ch->nr;
        for (size_t i = 0; i < n; i++) {
            const char *label = pass == 0 ? ch->s[i].name : ch->r[i].label;
            const chart_style *cs = pass == 0 ? &ch->s[i].st : &ch->r[i].st;
            if (!label) continue;
            tldr_svg_paint p = {cs->color, cs->width, NULL, cs->dash, 0.0};
            if (!cs->no_line) TRY(tldr_svg_line(c, x + 6, yy, x + 32, yy, &p, err));
            if (cs->marker != TLDR_SVG_MARKER_NONE) TRY(draw_marker(c, cs->marker, x + 19, yy, cs->color, err));
            TRY(tldr_svg_text(c, x + 38, yy + 4, label, 12, TLDR_SVG_ANCHOR_START, 0, NULL, err));
            yy += row_h;
        }
    }
done:
    return st;
}

tldr_status tldr_svg_chart_render(const tldr_svg_chart *ch, tldr_svg_canvas *c, double x, double y, double w,
                                  double h, tldr_error *err)
{
    tldr_status st = TLDR_OK;
    if (!isfinite(x) || !isfinite(y) || !(w >= 200.0) || !(h >= 150.0) || !isfinite(w) || !isfinite(h))
        return tldr_error_set(err, TLDR_ERR_INVALID, "svg chart: viewport %g x %g px too small (>= 200 x 150)", w, h);
    const double top = ch->title ? 34.0 : 12.0;
    frame f = {x + 72.0, y + top, w - 72.0 - 18.0, h - top - 56.0, 0, 0, 0, 0};
    if (ch->legend == TLDR_SVG_LEGEND_OUTSIDE_RIGHT) {
        double lw, lh;
        legend_size(ch, &lw, &lh);
        if (lw < ch->legend_min_w) lw = ch->legend_min_w;
        if (lw > 0.0) f.pw -= lw + 12.0;
        if (f.pw < 100.0)
            return tldr_error_set(err, TLDR_ERR_INVALID, "svg chart: viewport %g px too narrow for the legend", w);
    }
    TRY(axis_range(ch, 1, &f.x0, &f.x1, err));
    TRY(axis_range(ch, 0, &f.y0, &f.y1, err));
    if (ch->title) TRY(tldr_svg_text(c, f.px + f.pw / 2, y + 22, ch->title, 15, TLDR_SVG_ANCHOR_MIDDLE, 0, NULL, err));
    TRY(draw_axes(ch, c, &f, err));
    int id = tldr_svg_canvas_new_id(c);
    TRY(tldr_svg_appendf(c, err,
                         "<clipPath id=\"plot%d\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"/>"
                         "</clipPath>\n<g clip-path=\"url(#plot%d)\">\n",
                         id, f.px, f.py, f.pw, f.ph, id));
    TRY(draw_data(ch, c, &f, err));
    TRY(tldr_svg_appendf(c, err, "</g>\n"));
    TRY(draw_legend(ch, c, &f, err));
done:
    return st;
}

tldr_status tldr_svg_chart_save(const tldr_svg_chart *ch, const char *path, double w, double h, tldr_error *err)
{
    tldr_svg_canvas *c = NULL;
    tldr_status st = tldr_svg_canvas_create(w, h, &c, err);
    if (st == TLDR_OK) st = tldr_svg_chart_render(ch, c, 0.0, 0.0, w, h, err);
    if (st == TLDR_OK) st = tldr_svg_canvas_save(c, path, err);
    tldr_svg_canvas_free(c);
    return st;
}
