/* Small SVG writer: a canvas of primitives (line, polyline, circle, rect, text) and a line chart on top of it.
 *
 * Canvas: pixel coordinates, origin top-left, y down. Primitives are appended in drawing order; the canvas is
 * written to a FILE* or atomically to a path (core/atomic_file.h).
 *
 * Chart: series of (x, y) data in user units, with names, colours, dashes and optional markers; axis labels with
 * units ("ζ [rad]"); automatic "nice" ticks (steps 1, 2, 2.5, 5 × 10^k) over the data range or a fixed range;
 * optional reference lines (e.g. a stroke limit) and text/point annotations; a legend; a title. A chart is
 * rendered into a viewport of a canvas, so several charts can share one file (stacked panels), or saved alone.
 * NaN in a series breaks the line (a gap), so one series can hold several disjoint branches.
 *
 * Text is UTF-8 and XML-escaped on output. No globals: all state lives in the objects. Every function that can fail
 * returns a tldr_status with a message; on allocation failure TLDR_ERR_NOMEM.
 */
#ifndef TLDR_PLOT_SVG_H
#define TLDR_PLOT_SVG_H

#include <stddef.h>
#include <stdio.h>

#include "core/status.h"

/* ---- canvas ------------------------------------------------------------------------------------------------ */

typedef struct tldr_svg_canvas tldr_svg_canvas;

typedef enum { TLDR_SVG_ANCHOR_START, TLDR_SVG_ANCHOR_MIDDLE, TLDR_SVG_ANCHOR_END } tldr_svg_anchor;

/* Stroke and fill for primitives. Colours are SVG colour strings ("#1f77b4", "black", "none"); NULL means "none"
 * for fill and "black" for stroke. dash: NULL or an SVG dash array ("6 3"). */
typedef struct tldr_svg_paint {
    const char *stroke;
    double stroke_width_px;
    const char *fill;
    const char *dash;
    double opacity; /* 0 or 1 = opaque */
} tldr_svg_paint;

tldr_status tldr_svg_canvas_create(double width_px, double height_px, tldr_svg_canvas **out, tldr_error *err);
void tldr_svg_canvas_free(tldr_svg_canvas *c);

tldr_status tldr_svg_line(tldr_svg_canvas *c, double x1, double y1, double x2, double y2, const tldr_svg_paint *p,
                          tldr_error *err);
/* Polyline through n points; a point with a non-finite coordinate ends one piece and starts the next. */
tldr_status tldr_svg_polyline(tldr_svg_canvas *c, const double *x, const double *y, size_t n,
                              const tldr_svg_paint *p, tldr_error *err);
tldr_status tldr_svg_circle(tldr_svg_canvas *c, double cx, double cy, double r, const tldr_svg_paint *p,
                            tldr_error *err);
tldr_status tldr_svg_rect(tldr_svg_canvas *c, double x, double y, double w, double h, const tldr_svg_paint *p,
                          tldr_error *err);
/* Text at (x, y) (baseline), font size in px, rotated by rotate_deg about (x, y) (−90 for a y-axis label).
 * color NULL = black. */
tldr_status tldr_svg_text(tldr_svg_canvas *c, double x, double y, const char *text, double font_px,
                          tldr_svg_anchor anchor, double rotate_deg, const char *color, tldr_error *err);

/* Writes the complete document (<svg ...> ... </svg>). */
tldr_status tldr_svg_canvas_write(const tldr_svg_canvas *c, FILE *fp, tldr_error *err);
/* Writes atomically to path (temporary file + rename). */
tldr_status tldr_svg_canvas_save(const tldr_svg_canvas *c, const char *path, tldr_error *err);

/* ---- line chart --------------------------------------------------------------------------------------------- */

typedef struct tldr_svg_chart tldr_svg_chart;

typedef enum {
    TLDR_SVG_MARKER_NONE = 0,
    TLDR_SVG_MARKER_CIRCLE,
    TLDR_SVG_MARKER_SQUARE,
    TLDR_SVG_MARKER_CROSS
} tldr_svg_marker;

typedef enum {
    TLDR_SVG_LEGEND_TOP_RIGHT = 0,
    TLDR_SVG_LEGEND_TOP_LEFT,
    TLDR_SVG_LEGEND_BOTTOM_RIGHT,
    TLDR_SVG_LEGEND_BOTTOM_LEFT,
    TLDR_SVG_LEGEND_NONE,
    TLDR_SVG_LEGEND_OUTSIDE_RIGHT /* beside the plot area, which narrows to make room */
} tldr_svg_legend_pos;

/* Style of a series or reference line. color NULL = next colour of the chart's palette; width 0 = 2 px;
 * dash NULL = solid; marker_every 0 or 1 = a marker at every point, k = every k-th point. */
typedef struct tldr_svg_style {
    const char *color;
    double width_px;
    const char *dash;
    tldr_svg_marker marker;
    int marker_every;
    int no_line; /* 1 = markers only */
} tldr_svg_style;

tldr_status tldr_svg_chart_create(tldr_svg_chart **out, tldr_error *err);
void tldr_svg_chart_free(tldr_svg_chart *ch);

/* Title, axis labels. unit may be NULL (no brackets); label "ζ", unit "rad" renders "ζ [rad]". Strings are copied. */
tldr_status tldr_svg_chart_title(tldr_svg_chart *ch, const char *title, tldr_error *err);
tldr_status tldr_svg_chart_xlabel(tldr_svg_chart *ch, const char *label, const char *unit, tldr_error *err);
tldr_status tldr_svg_chart_ylabel(tldr_svg_chart *ch, const char *label, const char *unit, tldr_error *err);

/* Fixed axis ranges (lo < hi, finite); without them the range is the data range extended to the nearest ticks. */
tldr_status tldr_svg_chart_xrange(tldr_svg_chart *ch, double lo, double hi, tldr_error *err);
tldr_status tldr_svg_chart_yrange(tldr_svg_chart *ch, double lo, double hi, tldr_error *err);

void tldr_svg_chart_legend(tldr_svg_chart *ch, tldr_svg_legend_pos pos);
/* With TLDR_SVG_LEGEND_OUTSIDE_RIGHT: reserve at least min_px for the legend column, so that the panels of one
 * figure (and of related figures) get plot areas of the same width whatever their legends say. */
void tldr_svg_chart_legend_width(tldr_svg_chart *ch, double min_px);

/* Adds a series (data copied). name NULL or "" = not listed in the legend (e.g. extra orbits of a family).
 * style NULL = defaults. n >= 1; non-finite values make gaps. */
tldr_status tldr_svg_chart_add_series(tldr_svg_chart *ch, const char *name, const double *x, const double *y,
                                      size_t n, const tldr_svg_style *style, tldr_error *err);

/* Reference line across the plot at x = value (vertical) or y = value (horizontal), with an optional label (listed
 * in the legend when non-empty). Default style: grey, dashed. Ignored by the automatic range. */
tldr_status tldr_svg_chart_add_vline(tldr_svg_chart *ch, double x, const char *label, const tldr_svg_style *style,
                                     tldr_error *err);
tldr_status tldr_svg_chart_add_hline(tldr_svg_chart *ch, double y, const char *label, const tldr_svg_style *style,
                                     tldr_error *err);

/* Text at data coordinates (x, y), drawn 4 px right of and above the point; with a small dot when dot != 0. */
tldr_status tldr_svg_chart_add_note(tldr_svg_chart *ch, double x, double y, const char *text, int dot,
                                    tldr_error *err);

/* Draws the chart into the viewport (x, y, w, h) px of a canvas (w >= 200, h >= 150). */
tldr_status tldr_svg_chart_render(const tldr_svg_chart *ch, tldr_svg_canvas *c, double x, double y, double w,
                                  double h, tldr_error *err);

/* Renders into a new canvas of w × h px and writes it atomically to path. */
tldr_status tldr_svg_chart_save(const tldr_svg_chart *ch, const char *path, double w, double h, tldr_error *err);

/* "Nice" ticks for [lo, hi] with about `target` intervals (target >= 2): step = {1, 2, 2.5, 5} × 10^k;
 * first = first multiple of step >= lo (within round-off), count = number of ticks <= hi. Exposed for tests. */
tldr_status tldr_svg_nice_ticks(double lo, double hi, int target, double *first, double *step, int *count,
                                tldr_error *err);

#endif
