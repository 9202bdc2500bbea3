/* schedule.svg: a stacked panel per state and control of the schedule over time — per-rod variables ("l_0",
 * "l_1", ...) share one panel — the transcription's interpolant sampled 10 times per interval as lines, and for
 * single variables the collocation points as markers. */
#include "report/report.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/svg.h"

enum { SAMPLES_PER_INTERVAL = 10, PANEL_W = 760, PANEL_H = 230, MAX_GROUPS = 32 }; /* 230 px: a 10-rod legend fits */

static const char *const palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                                      "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

/* Variables named "<base>_<digits>" (one per rod) share a panel; others get their own. */
static void base_of(const char *name, char *out, size_t n)
{
    snprintf(out, n, "%s", name);
    char *u = strrchr(out, '_');
    if (!u || !u[1]) return;
    for (const char *q = u + 1; *q; q++)
        if (*q < '0' || *q > '9') return;
    *u = '\0';
}

typedef struct group {
    char base[48];
    int first, count; /* consecutive schedule columns */
} group;

static int make_groups(const tldr_schedule *s, group *g)
{
    int ng = 0;
    for (int j = 0; j < tldr_schedule_ncolumns(s); j++) {
        const tldr_schedule_column *c = tldr_schedule_column_info(s, j);
        if (c->kind == TLDR_VAR_OUTPUT) continue;
        char b[48];
        base_of(c->name, b, sizeof b);
        if (ng && strcmp(g[ng - 1].base, b) == 0 && g[ng - 1].first + g[ng - 1].count == j &&
            tldr_schedule_column_info(s, g[ng - 1].first)->kind == c->kind) {
            g[ng - 1].count++;
        } else if (ng < MAX_GROUPS) {
            snprintf(g[ng].base, sizeof g[ng].base, "%s", b);
            g[ng].first = j;
            g[ng].count = 1;
            ng++;
        }
    }
    return ng;
}

static tldr_status panel(tldr_schedule *s, const group *gr, const char *title, tldr_svg_canvas *cv, double y0,
                         tldr_error *err)
{
    const tldr_solution *sol = tldr_schedule_solution(s);
    const tldr_schedule_column *info = tldr_schedule_column_info(s, gr->first);
    int total = 0, npts = 0;
    for (int p = 0; p < sol->nphases; p++) {
        total += sol->phases[p].intervals * SAMPLES_PER_INTERVAL + 1;
        npts += sol->phases[p].npoints;
    }
    const int nc = tldr_schedule_ncolumns(s);
    double *buf = malloc(sizeof(double) * (size_t)(2 * total + 2 * npts + nc));
    if (!buf) return tldr_error_set(err, TLDR_ERR_NOMEM, "plot: out of memory");
    double *tx = buf, *vy = tx + total, *px = vy + total, *py = px + npts, *vals = py + npts;
    tldr_svg_chart *ch = NULL;
    tldr_status st = tldr_svg_chart_create(&ch, err);
    if (st == TLDR_OK && title) st = tldr_svg_chart_title(ch, title, err);
    if (st == TLDR_OK) st = tldr_svg_chart_xlabel(ch, "t", "s", err);
    if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, gr->count > 1 ? gr->base : info->name, info->unit, err);
    if (st == TLDR_OK && gr->count > 1) tldr_svg_chart_legend(ch, TLDR_SVG_LEGEND_OUTSIDE_RIGHT);
    for (int v = 0; v < gr->count && st == TLDR_OK; v++) {
        const int col = gr->first + v;
        int k = 0, kp = 0;
        for (int p = 0; p < sol->nphases && st == TLDR_OK; p++) {
            const tldr_phase_solution *ps = &sol->phases[p];
            const int ns = ps->intervals * SAMPLES_PER_INTERVAL;
            for (int i = 0; i <= ns && st == TLDR_OK; i++) {
                const double t = ps->t0_s + ps->duration_s * i / ns;
                st = tldr_schedule_eval(s, t, vals, NULL, err);
                tx[k] = t;
                vy[k++] = vals[col];
            }
            for (int q = 0; q < ps->npoints; q++) {
                px[kp] = ps->t[q];
                py[kp++] = tldr_schedule_value(s, p, q, col);
            }
        }
        char name[64];
        if (gr->count > 1) snprintf(name, sizeof name, "rod %d", v);
        else snprintf(name, sizeof name, "interpolant");
        tldr_svg_style line = {.color = palette[v % 10]};
        if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, name, tx, vy, (size_t)k, &line, err);
        if (st == TLDR_OK && gr->count == 1) {
            tldr_svg_style dots = {.color = "#d62728", .marker = TLDR_SVG_MARKER_CIRCLE, .no_line = 1,
                                   .marker_every = 1 + npts / 60};
            st = tldr_svg_chart_add_series(ch, "collocation points", px, py, (size_t)kp, &dots, err);
        }
    }
    if (st == TLDR_OK) st = tldr_svg_chart_render(ch, cv, 0, y0, PANEL_W, PANEL_H, err);
    tldr_svg_chart_free(ch);
    free(buf);
    return st;
}

tldr_status tldr_write_schedule_svg(const tldr_report *r, FILE *f, tldr_error *err)
{
    group g[MAX_GROUPS];
    const int panels = make_groups(r->schedule, g);
    char title[256];
    tldr_report_title(r, title, sizeof title);
    tldr_svg_canvas *cv;
    tldr_status st = tldr_svg_canvas_create(PANEL_W, (double)PANEL_H * panels, &cv, err);
    if (st != TLDR_OK) return st;
    for (int i = 0; i < panels && st == TLDR_OK; i++)
        st = panel(r->schedule, &g[i], i == 0 ? title : NULL, cv, (double)PANEL_H * i, err);
    if (st == TLDR_OK) st = tldr_svg_canvas_write(cv, f, err);
    tldr_svg_canvas_free(cv);
    return st;
}
