#include "app/plots.h"

#include <stdio.h>
#include <stdlib.h>

#include "plot/svg.h"

enum { SAMPLES_PER_INTERVAL = 10, PANEL_W = 760, PANEL_H = 190 };

/* Samples variable `index` of `kind` (state or control) through the interpolant, and at the points. */
static tldr_status panel(const tldr_solve_report *rep, tldr_var_kind kind, int index, const char *title,
                         tldr_svg_canvas *cv, double y0, tldr_error *err)
{
    const tldr_model *m = &rep->model;
    const tldr_solution *s = &rep->solution;
    tldr_var_info info = m->ops->var_info(m, kind, index);
    int total = 0, npts = 0;
    for (int p = 0; p < s->nphases; p++) {
        total += s->phases[p].intervals * SAMPLES_PER_INTERVAL + 1;
        npts += s->phases[p].npoints;
    }
    double *buf = malloc(sizeof(double) * (size_t)(2 * total + 2 * npts + m->nx + m->nu));
    if (!buf) return tldr_error_set(err, TLDR_ERR_NOMEM, "plot: out of memory");
    double *tx = buf, *vy = tx + total, *px = vy + total, *py = px + npts, *xs = py + npts, *us = xs + m->nx;
    int k = 0, kp = 0;
    tldr_status st = TLDR_OK;
    for (int p = 0; p < s->nphases && st == TLDR_OK; p++) {
        const tldr_phase_solution *ps = &s->phases[p];
        int ns = ps->intervals * SAMPLES_PER_INTERVAL;
        for (int i = 0; i <= ns && st == TLDR_OK; i++) {
            double t = ps->t0_s + ps->duration_s * i / ns;
            int ph;
            st = tldr_solution_eval(s, t, &ph, xs, us, err);
            tx[k] = t;
            vy[k++] = kind == TLDR_VAR_STATE ? xs[index] : us[index];
        }
        for (int q = 0; q < ps->npoints; q++) {
            px[kp] = ps->t[q];
            py[kp++] = kind == TLDR_VAR_STATE ? ps->x[(size_t)q * ps->nx + index] : ps->u[(size_t)q * ps->nu + index];
        }
    }
    tldr_svg_chart *ch = NULL;
    if (st == TLDR_OK) st = tldr_svg_chart_create(&ch, err);
    if (st == TLDR_OK && title) st = tldr_svg_chart_title(ch, title, err);
    if (st == TLDR_OK) st = tldr_svg_chart_xlabel(ch, "t", "s", err);
    if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, info.name, info.unit, err);
    tldr_svg_style line = {.color = "#1f77b4"}, dots = {.color = "#d62728", .marker = TLDR_SVG_MARKER_CIRCLE,
                                                        .no_line = 1, .marker_every = 1 + npts / 60};
    if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, "interpolant", tx, vy, (size_t)k, &line, err);
    if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, "collocation points", px, py, (size_t)kp, &dots, err);
    if (st == TLDR_OK) st = tldr_svg_chart_render(ch, cv, 0, y0, PANEL_W, PANEL_H, err);
    tldr_svg_chart_free(ch);
    free(buf);
    return st;
}

tldr_status tldr_app_plot_schedule(const tldr_solve_report *rep, const char *title, const char *path,
                                   tldr_error *err)
{
    const tldr_model *m = &rep->model;
    const int panels = m->nx + m->nu;
    tldr_svg_canvas *cv;
    tldr_status st = tldr_svg_canvas_create(PANEL_W, (double)PANEL_H * panels, &cv, err);
    if (st != TLDR_OK) return st;
    for (int i = 0; i < panels && st == TLDR_OK; i++) {
        tldr_var_kind kind = i < m->nx ? TLDR_VAR_STATE : TLDR_VAR_CONTROL;
        st = panel(rep, kind, i < m->nx ? i : i - m->nx, i == 0 ? title : NULL, cv, (double)PANEL_H * i, err);
    }
    if (st == TLDR_OK) st = tldr_svg_canvas_save(cv, path, err);
    tldr_svg_canvas_free(cv);
    return st;
}
