#include "app/plots.h"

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
    tldr_var_kind kind;
    int first, count; /* consecutive indices of that kind */
} group;

static int make_groups(const tldr_model *m, group *g)
{
    int ng = 0;
    for (int kind = TLDR_VAR_STATE; kind <= TLDR_VAR_CONTROL; kind++) {
        int n = kind == TLDR_VAR_STATE ? m->nx : m->nu;
        for (int i = 0; i < n; i++) {
            char b[48];
            base_of(m->ops->var_info(m, (tldr_var_kind)kind, i).name, b, sizeof b);
            if (ng && g[ng - 1].kind == (tldr_var_kind)kind && strcmp(g[ng - 1].base, b) == 0 &&
                g[ng - 1].first + g[ng - 1].count == i) {
                g[ng - 1].count++;
            } else if (ng < MAX_GROUPS) {
                snprintf(g[ng].base, sizeof g[ng].base, "%s", b);
                g[ng].kind = (tldr_var_kind)kind;
                g[ng].first = i;
                g[ng].count = 1;
                ng++;
            }
        }
    }
    return ng;
}

/* One panel: the interpolant sampled 10 times per interval (lines) and, for a single variable, the collocation
 * points (markers). */
static tldr_status panel(const tldr_solve_report *rep, const group *gr, const char *title, tldr_svg_canvas *cv,
                         double y0, tldr_error *err)
{
    const tldr_model *m = &rep->model;
    const tldr_solution *s = &rep->solution;
    tldr_var_info info = m->ops->var_info(m, gr->kind, gr->first);
    int total = 0, npts = 0;
    for (int p = 0; p < s->nphases; p++) {
        total += s->phases[p].intervals * SAMPLES_PER_INTERVAL + 1;
        npts += s->phases[p].npoints;
    }
    double *buf = malloc(sizeof(double) * (size_t)(2 * total + 2 * npts + m->nx + m->nu));
    if (!buf) return tldr_error_set(err, TLDR_ERR_NOMEM, "plot: out of memory");
    double *tx = buf, *vy = tx + total, *px = vy + total, *py = px + npts, *xs = py + npts, *us = xs + m->nx;
    tldr_svg_chart *ch = NULL;
    tldr_status st = tldr_svg_chart_create(&ch, err);
    if (st == TLDR_OK && title) st = tldr_svg_chart_title(ch, title, err);
    if (st == TLDR_OK) st = tldr_svg_chart_xlabel(ch, "t", "s", err);
    if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, gr->count > 1 ? gr->base : info.name, info.unit, err);
    if (st == TLDR_OK && gr->count > 1) tldr_svg_chart_legend(ch, TLDR_SVG_LEGEND_OUTSIDE_RIGHT);
    for (int v = 0; v < gr->count && st == TLDR_OK; v++) {
        const int index = gr->first + v;
        int k = 0, kp = 0;
        for (int p = 0; p < s->nphases && st == TLDR_OK; p++) {
            const tldr_phase_solution *ps = &s->phases[p];
            int ns = ps->intervals * SAMPLES_PER_INTERVAL;
            for (int i = 0; i <= ns && st == TLDR_OK; i++) {
                double t = ps->t0_s + ps->duration_s * i / ns;
                int ph;
                st = tldr_solution_eval(s, t, &ph, xs, us, err);
                tx[k] = t;
                vy[k++] = gr->kind == TLDR_VAR_STATE ? xs[index] : us[index];
            }
            for (int q = 0; q < ps->npoints; q++) {
                px[kp] = ps->t[q];
                py[kp++] = gr->kind == TLDR_VAR_STATE ? ps->x[(size_t)q * ps->nx + index] : ps->u[(size_t)q * ps->nu + index];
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

tldr_status tldr_app_plot_schedule(const tldr_solve_report *rep, const char *title, const char *path,
                                   tldr_error *err)
{
    group g[MAX_GROUPS];
    const int panels = make_groups(&rep->model, g);
    tldr_svg_canvas *cv;
    tldr_status st = tldr_svg_canvas_create(PANEL_W, (double)PANEL_H * panels, &cv, err);
    if (st != TLDR_OK) return st;
    for (int i = 0; i < panels && st == TLDR_OK; i++)
        st = panel(rep, &g[i], i == 0 ? title : NULL, cv, (double)PANEL_H * i, err);
    if (st == TLDR_OK) st = tldr_svg_canvas_save(cv, path, err);
    tldr_svg_canvas_free(cv);
    return st;
}
