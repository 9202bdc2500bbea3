/* sim_plot.c — verify.svg: planned (dashed) vs simulated (solid) roll angle, rod extensions and support forces.
 *
 * Three stacked panels of the same width share the time axis. Legends sit in a column right of the panels (drawn
 * here, not by the chart, so that every panel keeps the same plot width), and the y labels are short enough to stay
 * inside their own panel's height. The shell's forces include flush feet, like the verdict's support. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/svg.h"
#include "sim/sim_internal.h"

#define PLOT_W 980.0
#define LEGEND_W 200.0
#define PANEL_H 270.0

static const char *const ROD_COLORS[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                         "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
#define NROD_COLORS (sizeof ROD_COLORS / sizeof ROD_COLORS[0])

typedef struct legend_entry {
    const char *color;
    const char *dash;
    char text[48];
} legend_entry;

static tldr_status draw_legend(tldr_svg_canvas *cv, double y0, const legend_entry *e, int n, tldr_error *err)
{
    tldr_status st = TLDR_OK;
    const double x = PLOT_W - LEGEND_W + 8.0;
    for (int k = 0; k < n && st == TLDR_OK; k++) {
        const double y = y0 + 22.0 + 18.0 * k;
        tldr_svg_paint p = {e[k].color, 2.0, NULL, e[k].dash, 0.0};
        st = tldr_svg_line(cv, x, y - 4.0, x + 26.0, y - 4.0, &p, err);
        if (st == TLDR_OK) st = tldr_svg_text(cv, x + 32.0, y, e[k].text, 12, TLDR_SVG_ANCHOR_START, 0, NULL, err);
    }
    return st;
}

/* Column c of every row into buf (NaN where the value is missing). */
static void column(const tldr_sim *sim, int c, double *buf)
{
    for (size_t r = 0; r < sim->nrows; r++) buf[r] = sim->rows[r * (size_t)sim->ncols + (size_t)c];
}

static tldr_status panel(const tldr_sim *sim, tldr_svg_canvas *cv, double y0, int which, double *t, double *a,
                         double *b, tldr_error *err)
{
    const int K = sim->plant.K;
    const size_t nr = sim->nrows;
    tldr_svg_chart *ch = NULL;
    legend_entry leg[2 * TLDR_SIM_MAX_RODS + 4];
    int nl = 0;
    tldr_status st = tldr_svg_chart_create(&ch, err);
    if (st == TLDR_OK) st = tldr_svg_chart_xlabel(ch, "t", "s", err);
    if (st == TLDR_OK) tldr_svg_chart_legend(ch, TLDR_SVG_LEGEND_NONE);
    if (st == TLDR_OK) st = tldr_svg_chart_xrange(ch, 0.0, fmax(sim->ver.t_end_s, 1e-3), err);
    if (which == 0) {
        if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, "roll angle θ", "rad", err);
        tldr_svg_style sim_s = {.color = "#1f77b4"}, plan_s = {.color = "#000000", .dash = "6 4"};
        column(sim, sim_col_q(sim) + 2, a);
        column(sim, sim_col_extra(sim) + SIM_X_THETA_PLAN, b);
        if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, "sim", t, a, nr, &sim_s, err);
        if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, "plan", t, b, nr, &plan_s, err);
        if (st == TLDR_OK && sim->task.kind == TLDR_SIM_ROLL)
            st = tldr_svg_chart_add_hline(ch, sim->task.target_rad, "target", NULL, err);
        leg[nl++] = (legend_entry){"#1f77b4", NULL, "simulated θ"};
        leg[nl++] = (legend_entry){"#000000", "6 4", "planned θ"};
        if (sim->task.kind == TLDR_SIM_ROLL) leg[nl++] = (legend_entry){"#999999", "6 3", "target"};
    } else if (which == 1) {
        if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, "rod extension l", "m", err);
        int shown = 0;
        double top = 0.0;
        for (int i = 0; i < K && st == TLDR_OK; i++) {
            column(sim, sim_col_q(sim) + 3 + i, a);
            column(sim, sim_col_extra(sim) + SIM_X_LPLAN + i, b);
            double mx = 0.0;
            for (size_t r = 0; r < nr; r++) {
                if (isfinite(a[r])) mx = fmax(mx, a[r]);
                if (isfinite(b[r])) mx = fmax(mx, b[r]);
            }
            if (mx < 1e-3) continue; /* rods that stay retracted would only clutter the panel */
            top = fmax(top, mx);
            const char *col = ROD_COLORS[i % NROD_COLORS];
            tldr_svg_style ss = {.color = col, .width_px = 1.6}, ps = {.color = col, .width_px = 1.2, .dash = "5 3"};
            st = tldr_svg_chart_add_series(ch, "", t, a, nr, &ss, err);
            if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, "", t, b, nr, &ps, err);
            legend_entry e = {col, NULL, ""};
            snprintf(e.text, sizeof e.text, "rod %d", i);
            leg[nl++] = e;
            shown++;
        }
        if (!shown && st == TLDR_OK) { /* keep an empty panel readable */
            for (size_t r = 0; r < nr; r++) a[r] = 0.0;
            tldr_svg_style ss = {.color = "#cccccc"};
            st = tldr_svg_chart_add_series(ch, "", t, a, nr, &ss, err);
            leg[nl++] = (legend_entry){"#cccccc", NULL, "all rods retracted"};
        }
        leg[nl++] = (legend_entry){"#333333", NULL, "simulated"};
        leg[nl++] = (legend_entry){"#333333", "5 3", "planned"};
        if (top > 0.5 * sim->robot.l_max && st == TLDR_OK) { /* the stroke only where it is in view */
            st = tldr_svg_chart_add_hline(ch, sim->robot.l_max, "stroke", NULL, err);
            leg[nl++] = (legend_entry){"#999999", "6 3", "stroke"};
        }
    } else {
        if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, "normal force", "N", err);
        /* shell on the ground, shell on the step, all rod tips together, and the planned support force */
        double *c = malloc(sizeof(double) * (nr ? nr : 1));
        if (!c) st = tldr_error_set(err, TLDR_ERR_NOMEM, "verify.svg: out of memory");
        /* a flush foot (rod retracted to less than verify.flush) is part of the shell, as in the verdict's support */
        for (size_t r = 0; r < nr && st == TLDR_OK; r++) {
            const double *row = &sim->rows[r * (size_t)sim->ncols];
            double tips = 0.0;
            a[r] = row[sim_col_contact(sim, TLDR_PLANT_SHELL_GROUND)];
            b[r] = row[sim_col_contact(sim, TLDR_PLANT_SHELL_STEP)];
            for (int i = 0; i < K; i++) {
                const double ng = row[sim_col_contact(sim, tldr_plant_tip_ground(i))];
                const double ns = row[sim_col_contact(sim, tldr_plant_tip_step(i))];
                if (row[sim_col_q(sim) + 3 + i] < sim->set.verify.flush_m) { a[r] += ng; b[r] += ns; }
                else tips += ng + ns;
            }
            c[r] = tips;
        }
        tldr_svg_style g_s = {.color = "#1f77b4"}, s_s = {.color = "#2ca02c"}, t_s = {.color = "#d62728", .width_px = 1.4};
        tldr_svg_style p_s = {.color = "#000000", .dash = "6 4"};
        if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, "", t, a, nr, &g_s, err);
        if (st == TLDR_OK && sim->plant.has_step) st = tldr_svg_chart_add_series(ch, "", t, b, nr, &s_s, err);
        if (st == TLDR_OK) st = tldr_svg_chart_add_series(ch, "", t, c, nr, &t_s, err);
        if (st == TLDR_OK) {
            column(sim, sim_col_extra(sim) + SIM_X_SUPPORT_PLAN, a);
            st = tldr_svg_chart_add_series(ch, "", t, a, nr, &p_s, err);
        }
        free(c);
        leg[nl++] = (legend_entry){"#1f77b4", NULL, "shell on ground"};
        if (sim->plant.has_step) leg[nl++] = (legend_entry){"#2ca02c", NULL, "shell on step"};
        leg[nl++] = (legend_entry){"#d62728", NULL, "extended rod tips"};
        leg[nl++] = (legend_entry){"#000000", "6 4", "planned support"};
    }
    if (st == TLDR_OK) st = tldr_svg_chart_render(ch, cv, 0.0, y0, PLOT_W - LEGEND_W, PANEL_H, err);
    tldr_svg_chart_free(ch);
    if (st == TLDR_OK) st = draw_legend(cv, y0, leg, nl, err);
    return st;
}

/* The heading: the title, then the verdict wrapped at spaces into lines of at most `width` characters. */
static int heading_lines(const char *title, const char *verdict, char lines[][160], int max_lines)
{
    int nl = 0;
    if (title && *title) snprintf(lines[nl++], 160, "%s", title);
    const size_t width = 120;
    const char *s = verdict;
    while (*s && nl < max_lines) {
        size_t len = strlen(s), cut = len;
        if (len > width) {
            cut = width;
            while (cut > 0 && s[cut] != ' ') cut--;
            if (cut == 0) cut = width;
        }
        snprintf(lines[nl++], 160, "%.*s", (int)cut, s);
        s += cut;
        while (*s == ' ') s++;
    }
    return nl;
}

/* verify.svg into a stream (out) or a file (path). */
static tldr_status plot(const tldr_sim *sim, FILE *out, const char *path, const char *title, tldr_error *err)
{
    if (!sim || (!path && !out)) return tldr_error_set(err, TLDR_ERR_INVALID, "verify.svg: NULL argument");
    if (!sim->ran || sim->nrows == 0) return tldr_error_set(err, TLDR_ERR_INVALID, "verify.svg: no run yet");
    const size_t nr = sim->nrows;
    char lines[5][160];
    const int nl = heading_lines(title, sim->ver.verdict, lines, 5);
    const double head_h = 12.0 + 18.0 * nl;
    double *t = malloc(sizeof(double) * nr), *a = malloc(sizeof(double) * nr), *b = malloc(sizeof(double) * nr);
    tldr_svg_canvas *cv = NULL;
    tldr_status st = (!t || !a || !b) ? tldr_error_set(err, TLDR_ERR_NOMEM, "verify.svg: out of memory") : TLDR_OK;
    if (st == TLDR_OK) st = tldr_svg_canvas_create(PLOT_W, head_h + 3 * PANEL_H, &cv, err);
    if (st == TLDR_OK) column(sim, 0, t);
    for (int k = 0; k < nl && st == TLDR_OK; k++) {
        const int is_title = title && *title && k == 0;
        const char *color = is_title ? NULL : (sim->ver.verified ? "#2ca02c" : "#d62728");
        st = tldr_svg_text(cv, 12.0, 20.0 + 18.0 * k, lines[k], is_title ? 15 : 13, TLDR_SVG_ANCHOR_START, 0, color,
                           err);
    }
    for (int k = 0; k < 3 && st == TLDR_OK; k++) st = panel(sim, cv, head_h + k * PANEL_H, k, t, a, b, err);
    if (st == TLDR_OK) st = out ? tldr_svg_canvas_write(cv, out, err) : tldr_svg_canvas_save(cv, path, err);
    tldr_svg_canvas_free(cv);
    free(t);
    free(a);
    free(b);
    return st;
}

tldr_status tldr_sim_plot(const tldr_sim *sim, const char *path, const char *title, tldr_error *err)
{
    return plot(sim, NULL, path, title, err);
}

tldr_status tldr_sim_plot_write(const tldr_sim *sim, FILE *f, const char *title, tldr_error *err)
{
    return plot(sim, f, NULL, title, err);
}
