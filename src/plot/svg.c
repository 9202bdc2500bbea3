/* svg.c — SVG canvas: a growable text buffer of primitives (see svg.h). The chart lives in svg_chart.c. */
#include "plot/svg.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "core/atomic_file.h"
#include "plot/svg_internal.h"

struct tldr_svg_canvas {
    double width, height;
    char *buf;
    size_t len, cap;
    int next_id; /* unique ids for clip paths within this document */
};

tldr_status tldr_svg_canvas_create(double width_px, double height_px, tldr_svg_canvas **out, tldr_error *err)
{
    *out = NULL;
    if (!(width_px > 0.0) || !(height_px > 0.0) || !isfinite(width_px) || !isfinite(height_px))
        return tldr_error_set(err, TLDR_ERR_INVALID, "svg canvas: size %g x %g px must be positive", width_px,
                              height_px);
    tldr_svg_canvas *c = calloc(1, sizeof *c);
    if (!c) return tldr_error_set(err, TLDR_ERR_NOMEM, "svg canvas: out of memory");
    c->width = width_px;
    c->height = height_px;
    *out = c;
    return TLDR_OK;
}

void tldr_svg_canvas_free(tldr_svg_canvas *c)
{
    if (!c) return;
    free(c->buf);
    free(c);
}

int tldr_svg_canvas_new_id(tldr_svg_canvas *c) { return c->next_id++; }

tldr_status tldr_svg_appendf(tldr_svg_canvas *c, tldr_error *err, const char *fmt, ...)
{
    for (;;) {
        size_t room = c->cap - c->len;
        va_list ap;
        va_start(ap, fmt);
        int n = vsnprintf(c->buf ? c->buf + c->len : NULL, c->buf ? room : 0, fmt, ap);
        va_end(ap);
        if (n < 0) return tldr_error_set(err, TLDR_ERR_INVALID, "svg: formatting failed");
        if (c->buf && (size_t)n < room) {
            c->len += (size_t)n;
            return TLDR_OK;
        }
        size_t need = c->len + (size_t)n + 1, cap = c->cap ? c->cap : 4096;
        while (cap < need) cap *= 2;
        char *nb = realloc(c->buf, cap);
        if (!nb) return tldr_error_set(err, TLDR_ERR_NOMEM, "svg: out of memory (%zu bytes)", cap);
        c->buf = nb;
        c->cap = cap;
    }
}

tldr_status tldr_svg_append_escaped(tldr_svg_canvas *c, const char *s, tldr_error *err)
{
    tldr_status st = TLDR_OK;
    for (const char *p = s ? s : ""; *p && st == TLDR_OK; p++) {
        switch (*p) {
        case '&': st = tldr_svg_appendf(c, err, "&amp;"); break;
        case '<': st = tldr_svg_appendf(c, err, "&lt;"); break;
        case '>': st = tldr_svg_appendf(c, err, "&gt;"); break;
        case '"': st = tldr_svg_appendf(c, err, "&quot;"); break;
        case '\'': st = tldr_svg_appendf(c, err, "&apos;"); break;
        default: st = tldr_svg_appendf(c, err, "%c", *p); break;
        }
    }
    return st;
}

/* Colours and dash strings go into attributes unescaped, so accept only a safe character set. */
static int safe_attr(const char *s)
{
    for (; s && *s; s++)
        if (*s == '"' || *s == '<' || *s == '>' || *s == '&') return 0;
    return 1;
}

static tldr_status append_paint(tldr_svg_canvas *c, const tldr_svg_paint *p, int fill_default_none,
                                tldr_error *err)
{
    const char *stroke = p && p->stroke ? p->stroke : "black";
    const char *fill = p && p->fill ? p->fill : (fill_default_none ? "none" : "black");
    double w = p && p->stroke_width_px > 0.0 ? p->stroke_width_px : 1.0;
    if (!safe_attr(stroke) || !safe_attr(fill) || (p && !safe_attr(p->dash)))
        return tldr_error_set(err, TLDR_ERR_INVALID, "svg: colour or dash string contains markup characters");
    tldr_status st = tldr_svg_appendf(c, err, " stroke=\"%s\" stroke-width=\"%.3g\" fill=\"%s\"", stroke, w, fill);
    if (st == TLDR_OK && p && p->dash && *p->dash) st = tldr_svg_appendf(c, err, " stroke-dasharray=\"%s\"", p->dash);
    if (st == TLDR_OK && p && p->opacity > 0.0 && p->opacity < 1.0)
        st = tldr_svg_appendf(c, err, " opacity=\"%.3g\"", p->opacity);
    return st;
}

static tldr_status check_finite(const char *what, int n, const double *v, tldr_error *err)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) return tldr_error_set(err, TLDR_ERR_INVALID, "svg %s: non-finite coordinate", what);
    return TLDR_OK;
}

tldr_status tldr_svg_line(tldr_svg_canvas *c, double x1, double y1, double x2, double y2, const tldr_svg_paint *p,
                          tldr_error *err)
{
    const double v[4] = {x1, y1, x2, y2};
    tldr_status st = check_finite("line", 4, v, err);
    if (st == TLDR_OK)
        st = tldr_svg_appendf(c, err, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"", x1, y1, x2, y2);
    if (st == TLDR_OK) st = append_paint(c, p, 1, err);
    if (st == TLDR_OK) st = tldr_svg_appendf(c, err, "/>\n");
    return st;
}

tldr_status tldr_svg_polyline(tldr_svg_canvas *c, const double *x, const double *y, size_t n,
                              const tldr_svg_paint *p, tldr_error *err)
{
    tldr_status st = TLDR_OK;
    int open = 0; /* inside a <path d="..."> whose current piece has at least one point */
    size_t pts = 0;
    for (size_t i = 0; i < n && st == TLDR_OK; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i])) {
            pts = 0;
            continue;
        }
        if (!open) {
            st = tldr_svg_appendf(c, err, "<path d=\"");
            open = 1;
        }
        if (st == TLDR_OK) st = tldr_svg_appendf(c, err, "%s%.2f %.2f ", pts == 0 ? "M" : "L", x[i], y[i]);
        pts++;
    }
    if (st == TLDR_OK && open) {
        st = tldr_svg_appendf(c, err, "\" stroke-linejoin=\"round\"");
        if (st == TLDR_OK) st = append_paint(c, p, 1, err);
        if (st == TLDR_OK) st = tldr_svg_appendf(c, err, "/>\n");
    }
    return st;
}

tldr_status tldr_svg_circle(tldr_svg_canvas *c, double cx, double cy, double r, const tldr_svg_paint *p,
                            tldr_error *err)
{
    const double v[3] = {cx, cy, r};
    tldr_status st = check_finite("circle", 3, v, err);
    if (st == TLDR_OK && r < 0.0) st = tldr_error_set(err, TLDR_ERR_INVALID, "svg circle: radius %g < 0", r);
    if (st == TLDR_OK) st = tldr_svg_appendf(c, err, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"", cx, cy, r);
    if (st == TLDR_OK) st = append_paint(c, p, 1, err);
    if (st == TLDR_OK) st = tldr_svg_appendf(c, err, "/>\n");
    return st;
}

tldr_status tldr_svg_rect(tldr_svg_canvas *c, double x, double y, double w, double h, const tldr_svg_paint *p,
                          tldr_error *err)
{
    const double v[4] = {x, y, w, h};
    tldr_status st = check_finite("rect", 4, v, err);
    if (st == TLDR_OK && (w < 0.0 || h < 0.0))
        st = tldr_error_set(err, TLDR_ERR_INVALID, "svg rect: size %g x %g < 0", w, h);
    if (st == TLDR_OK)
        st = tldr_svg_appendf(c, err, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"", x, y, w, h);
    if (st == TLDR_OK) st = append_paint(c, p, 1, err);
    if (st == TLDR_OK) st = tldr_svg_appendf(c, err, "/>\n");
    return st;
}

tldr_status tldr_svg_text(tldr_svg_canvas *c, double x, double y, const char *text, double font_px,
                          tldr_svg_anchor anchor, double rotate_deg, const char *color, tldr_error *err)
{
    static const char *const anchors[] = {"start", "middle", "end"};
    const double v[4] = {x, y, font_px, rotate_deg};
    tldr_status st = check_finite("text", 4, v, err);
    if (st != TLDR_OK) return st;
    if ((int)anchor < 0 || anchor > TLDR_SVG_ANCHOR_END)
        return tldr_error_set(err, TLDR_ERR_INVALID, "svg text: unknown anchor %d", (int)anchor);
    if (color && !safe_attr(color))
        return tldr_error_set(err, TLDR_ERR_INVALID, "svg text: colour contains markup characters");
    st = tldr_svg_appendf(c, err,
                          "<text x=\"%.2f\" y=\"%.2f\" font-family=\"DejaVu Sans, Arial, sans-serif\" "
                          "font-size=\"%.3g\" text-anchor=\"%s\" fill=\"%s\"",
                          x, y, font_px, anchors[anchor], color ? color : "black");
    if (st == TLDR_OK && rotate_deg != 0.0)
        st = tldr_svg_appendf(c, err, " transform=\"rotate(%.3g %.2f %.2f)\"", rotate_deg, x, y);
    if (st == TLDR_OK) st = tldr_svg_appendf(c, err, ">");
    if (st == TLDR_OK) st = tldr_svg_append_escaped(c, text, err);
    if (st == TLDR_OK) st = tldr_svg_appendf(c, err, "</text>\n");
    return st;
}

tldr_status tldr_svg_canvas_write(const tldr_svg_canvas *c, FILE *fp, tldr_error *err)
{
    if (!c || !fp) return tldr_error_set(err, TLDR_ERR_INVALID, "svg write: NULL canvas or file");
    int ok = fprintf(fp,
                     "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                     "viewBox=\"0 0 %.0f %.0f\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                     c->width, c->height, c->width, c->height) > 0;
    if (ok && c->len) ok = fwrite(c->buf, 1, c->len, fp) == c->len;
    if (ok) ok = fputs("</svg>\n", fp) >= 0;
    if (!ok || ferror(fp)) return tldr_error_set(err, TLDR_ERR_IO, "svg write: output error");
    return TLDR_OK;
}

tldr_status tldr_svg_canvas_save(const tldr_svg_canvas *c, const char *path, tldr_error *err)
{
    tldr_atomic_file f;
    tldr_status st = tldr_atomic_open(&f, path, err);
    if (st != TLDR_OK) return st;
    st = tldr_svg_canvas_write(c, f.fp, err);
    if (st != TLDR_OK) {
        tldr_atomic_abort(&f);
        return tldr_error_prefix(err, "%s: ", path);
    }
    return tldr_atomic_commit(&f, err);
}
