#include "app/rod_plots.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/rod_geometry.h"
#include "model/consistent.h"
#include "plot/svg.h"
#include "core/constants.h"


enum { PANEL_W = 820, PANEL_H = 230, FRAMES = 6 };

static const char *const palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                                      "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

/* Column of a path output or state over all points of phase 0 (rod tasks are single-phase). */
static double value_at(const tldr_phase_solution *ps, tldr_var_kind kind, int idx, int q)
{
    if (kind == TLDR_VAR_STATE) return ps->x[(size_t)q * ps->nx + idx];
    if (kind == TLDR_VAR_CONTROL) return ps->u[(size_t)q * ps->nu + idx];
    return ps->c[(size_t)q * ps->nc + idx];
}

static int find(const tldr_model *m, tldr_var_kind kind, const char *fmt, int i)
{
    char name[64];
    snprintf(name, sizeof name, fmt, i);
    return tldr_model_find(m, kind, name);
}

static const tldr_model *phase_model(const tldr_solve_report *rep, int p)
{
    return tldr_ocp_phase(rep->ocp, p)->model;
}

static int total_points(const tldr_solve_report *rep)
{
    int n = 0;
    for (int p = 0; p < rep->solution.nphases; p++) n += rep->solution.phases[p].npoints + 1;
    return n;
}

tldr_status tldr_rod_usage_of(const tldr_solve_report *rep, double threshold_N, tldr_rod_usage *usage, int K,
                              tldr_error *err)
{
    for (int i = 0; i < K; i++) memset(&usage[i], 0, sizeof usage[i]);
    for (int p = 0; p < rep->solution.nphases; p++) {
        const tldr_model *m = phase_model(rep, p);
        const tldr_phase_solution *ps = &rep->solution.phases[p];
        for (int i = 0; i < K; i++) {
            tldr_rod_usage *u = &usage[i];
            int il = find(m, TLDR_VAR_CONTROL, "lambda_%d", i), iF = find(m, TLDR_VAR_OUTPUT, "F_%d", i);
            int ie = find(m, TLDR_VAR_STATE, "l_%d", i);
            if (il < 0 || iF < 0 || ie < 0)
                return tldr_error_set(err, TLDR_ERR_INVALID, "report: rod %d not in the phase %d model", i, p);
            int on = u->ncontacts > 0 && p > 0 && u->end_s[u->ncontacts - 1] >= ps->t0_s; /* continues across */
            for (int q = 0; q < ps->npoints; q++) {
                double lam = value_at(ps, TLDR_VAR_CONTROL, il, q);
                u->peak_lambda_N = fmax(u->peak_lambda_N, lam);
                u->peak_force_N = fmax(u->peak_force_N, fabs(value_at(ps, TLDR_VAR_OUTPUT, iF, q)));
                u->max_extension_m = fmax(u->max_extension_m, value_at(ps, TLDR_VAR_STATE, ie, q));
                int now = lam > threshold_N;
                if (now && !on && u->ncontacts < TLDR_MAX_CONTACTS) u->start_s[u->ncontacts++] = ps->t[q];
                if (now && u->ncontacts) u->end_s[u->ncontacts - 1] = ps->t[q];
                on = now;
            }
        }
    }
    return TLDR_OK;
}

/* Values of variable `name` (kind) over all phases, NaN between phases and where a phase lacks it. */
static int gather(const tldr_solve_report *rep, tldr_var_kind kind, const char *name, double *t, double *v)
{
    int n = 0, found = 0;
    for (int p = 0; p < rep->solution.nphases; p++) {
        const tldr_phase_solution *ps = &rep->solution.phases[p];
        int idx = tldr_model_find(phase_model(rep, p), kind, name);
        found |= idx >= 0;
        for (int q = 0; q < ps->npoints; q++, n++) {
            t[n] = ps->t[q];
            v[n] = idx >= 0 ? value_at(ps, kind, idx, q) : NAN;
        }
        t[n] = ps->t[ps->npoints - 1];
        v[n++] = NAN;
    }
    return found ? n : 0;
}

/* One chart with a series per listed variable (fmt with %d for rods, or a plain name with count 1). */
static tldr_status family_chart(const tldr_solve_report *rep, tldr_var_kind kind, const char *fmt, int count,
                                const char *label, const char *unit, const char *title, tldr_svg_canvas *cv,
                                double y0, tldr_error *err)
{
    const int np = total_points(rep);
    double *t = malloc(sizeof(double) * (size_t)np), *v = malloc(sizeof(double) * (size_t)np);
    tldr_svg_chart *ch = NULL;
    tldr_status st = (t && v) ? tldr_svg_chart_create(&ch, err) : tldr_error_set(err, TLDR_ERR_NOMEM, "plot: out of memory");
    if (st == TLDR_OK && title) st = tldr_svg_chart_title(ch, title, err);
    if (st == TLDR_OK) st = tldr_svg_chart_xlabel(ch, "t", "s", err);
    if (st == TLDR_OK) st = tldr_svg_chart_ylabel(ch, label, unit, err);
    if (st == TLDR_OK) tldr_svg_chart_legend(ch, TLDR_SVG_LEGEND_OUTSIDE_RIGHT);
    int series = 0;
    for (int i = 0; i < count && st == TLDR_OK; i++) {
        char name[64], legend[64];
        snprintf(name, sizeof name, fmt, i);
        int n = gather(rep, kind, name, t, v);
        if (n == 0) continue;
        if (count > 1) snprintf(legend, sizeof legend, "rod %d", i);
        else snprintf(legend, sizeof legend, "%s", name);
        tldr_svg_style s = {.color = palette[i % 10], .width_px = 1.6};
        st = tldr_svg_chart_add_series(ch, legend, t, v, (size_t)n, &s, err);
        series++;
    }
    if (st == TLDR_OK && series == 0) st = tldr_error_set(err, TLDR_ERR_INVALID, "plot: no variable '%s'", fmt);
    if (st == TLDR_OK) st = tldr_svg_chart_render(ch, cv, 0, y0, PANEL_W, PANEL_H, err);
    tldr_svg_chart_free(ch);
    free(t);
    free(v);
    return st;
}

static tldr_status save_panels(tldr_svg_canvas *cv, const char *dir, const char *file, tldr_error *err)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    return tldr_svg_canvas_save(cv, path, err);
}

/* Support normal force and friction use: |T_s| / (mu_s N_s) while rolling, |R_t| / (mu_E R_n) on the edge. */
static tldr_status support_chart(const tldr_solve_report *rep, const char *title, tldr_svg_canvas *cv, double y0,
                                 tldr_error *err)
{
    const tldr_consistent_params *cp = &rep->rods;
    const int np = total_points(rep);
    double *t = malloc(sizeof(double) * (size_t)np), *N = malloc(sizeof(double) * (size_t)np);
    double *use = malloc(sizeof(double) * (size_t)np);
    if (!t || !N || !use) { free(t); free(N); free(use); return tldr_error_set(err, TLDR_ERR_NOMEM, "plot: out of memory"); }
    int n = 0;
    for (int p = 0; p < rep->solution.nphases; p++) {
        const tldr_model *m = phase_model(rep, p);
        const tldr_phase_solution *ps = &rep->solution.phases[p];
        int iN = find(m, TLDR_VAR_OUTPUT, "N_s", 0), iT = find(m, TLDR_VAR_OUTPUT, "T_s", 0);
        double mu = cp->mu_s;
        if (iN < 0) { iN = find(m, TLDR_VAR_OUTPUT, "R_n", 0); iT = find(m, TLDR_VAR_OUTPUT, "R_t", 0); mu = cp->mu_E; }
        for (int q = 0; q < ps->npoints; q++, n++) {
            double nv = iN >= 0 ? value_at(ps, TLDR_VAR_OUTPUT, iN, q) : NAN, tv = iT >= 0 ? value_at(ps, TLDR_VAR_OUTPUT, iT, q) : NAN;
            t[n] = ps->t[q];
            N[n] = nv;
            use[n] = (mu > 0 && nv > 0) ? fabs(tv) / (mu * nv) : NAN;
        }
        t[n] = ps->t[ps->npoints - 1];
        N[n] = use[n] = NAN;
        n++;
    }
    tldr_status st = TLDR_OK;
    for (int panel = 0; panel < 2 && st == TLDR_OK; panel++) {
        tldr_svg_chart *ch = NULL;
        st = tldr_svg_chart_create(&ch, err);
        if (st == TLDR_OK && panel == 0 && title) st = tldr_svg_chart_title(ch, title, err);
        if (st == TLDR_OK) st = tldr_svg_chart_xlabel(ch, "t", "s", err);
        if (st == TLDR_OK)
            st = panel == 0 ? tldr_svg_chart_ylabel(ch, "support normal force (N_s rolling, R_n on the edge)", "N", err)
                            : tldr_svg_chart_ylabel(ch, "friction use |T|/(μ N)", NULL, err);
        if (st == TLDR_OK && panel == 1) st = tldr_svg_chart_yrange(ch, 0.0, 1.05, err);
        if (st == TLDR_OK) tldr_svg_chart_legend(ch, TLDR_SVG_LEGEND_NONE);
        tldr_svg_style s = {.color = panel ? "#d62728" : "#1f77b4"};
        if (st == TLDR_OK)
            st = tldr_svg_chart_add_series(ch, panel ? "friction use" : "normal force", t, panel ? use : N, (size_t)n, &s, err);
        if (st == TLDR_OK && panel == 1) st = tldr_svg_chart_add_hline(ch, 1.0, "cone limit", NULL, err);
        if (st == TLDR_OK) st = tldr_svg_chart_render(ch, cv, 0, y0 + panel * PANEL_H, PANEL_W, PANEL_H, err);
        tldr_svg_chart_free(ch);
    }
    free(t); free(N); free(use);
    return st;
}

/* Filmstrip: FRAMES snapshots side by side, each to the same scale, with the ground, the sphere, its rods (tip
 * contacts marked) and the time. Each frame is centred on the sphere; the x of its centre is printed. */
static tldr_status filmstrip(const tldr_solve_report *rep, const char *title, const char *path, tldr_error *err)
{
    if (!rep->has_rods) return tldr_error_set(err, TLDR_ERR_INVALID, "motion plot: not a rod-model solution");
    const tldr_consistent_params *cp = &rep->rods;
    const int K = cp->K;
    const double fw = 220, fh = 240, scale = 160.0 / (2 * (cp->r + cp->l_max)); /* px per m */
    tldr_svg_canvas *cv;
    tldr_status st = tldr_svg_canvas_create(fw * FRAMES, fh + 40, &cv, err);
    if (st != TLDR_OK) return st;
    if (title) st = tldr_svg_text(cv, 10, 22, title, 15, TLDR_SVG_ANCHOR_START, 0, NULL, err);
    const tldr_solution *s = &rep->solution;
    double x[64];
    const int nx = rep->model.nx;
    const tldr_svg_paint ground = {"#555555", 2, NULL, NULL, 0}, shell = {"#1f77b4", 2, "#dbe9f6", NULL, 0};
    const tldr_svg_paint rod = {"#333333", 2.5, NULL, NULL, 0}, push = {"#d62728", 3.5, NULL, NULL, 0};
    const tldr_svg_paint frame = {"#cccccc", 1, NULL, "4 3", 0};
    const int ilam0 = tldr_consistent_iu_lambda(K, 0);
    (void)nx;
    for (int f = 0; f < FRAMES && st == TLDR_OK; f++) {
        double t = s->final_time_s * f / (FRAMES - 1), u[128];
        int ph;
        st = tldr_solution_eval(s, t, &ph, x, u, err);
        if (st != TLDR_OK) break;
        const double theta = x[0];
        double cx_m, cy_m;
        tldr_rod_centre(rep, ph, x, &cx_m, &cy_m);
        const double ox = fw * f + fw / 2, gy = 40 + fh - 20; /* frame centre x, ground y [px] */
        const double cy = gy - cy_m * scale;
        if (rep->climb) { /* the step, to scale, clipped to the frame */
            const tldr_svg_paint step = {"#555555", 1.5, "#bbbbbb", NULL, 0};
            double sx = ox + (cp->x_e - cx_m) * scale, right = fw * (f + 1) - 8;
            if (sx < right && (st = tldr_svg_rect(cv, fmax(sx, fw * f + 8), gy - cp->h * scale, right - fmax(sx, fw * f + 8),
                                                  cp->h * scale, &step, err)) != TLDR_OK) break;
        }
        if ((st = tldr_svg_rect(cv, fw * f + 4, 40, fw - 8, fh - 4, &frame, err)) != TLDR_OK) break;
        if ((st = tldr_svg_line(cv, fw * f + 8, gy, fw * (f + 1) - 8, gy, &ground, err)) != TLDR_OK) break;
        if ((st = tldr_svg_circle(cv, ox, cy, cp->r * scale, &shell, err)) != TLDR_OK) break;
        for (int i = 0; i < K && st == TLDR_OK; i++) {
            double zeta = theta + cp->phase + 2 * TLDR_PI * i / K, tx, ty;
            tldr_rod_tip(rep, ph, x, i, &tx, &ty); /* world frame, y up */
            double x1 = ox - cp->r * 0.55 * sin(zeta) * scale, y1 = cy + cp->r * 0.55 * cos(zeta) * scale;
            double x2 = ox + (tx - cx_m) * scale, y2 = cy - (ty - cy_m) * scale;
            int pushing = u[ilam0 + i] > 1e-3 * cp->M * cp->g;
            st = tldr_svg_line(cv, x1, y1, x2, y2, pushing ? &push : &rod, err);
        }
        /* a mark on the shell shows the roll */
        double mx = ox + cp->r * scale * sin(theta), my = cy + cp->r * scale * cos(theta) * -1.0;
        const tldr_svg_paint dot = {"#1f77b4", 1, "#1f77b4", NULL, 0};
        if (st == TLDR_OK) st = tldr_svg_circle(cv, mx, my, 3, &dot, err);
        char label[96];
        snprintf(label, sizeof label, "t = %.2f s, x = %.3f m", t, fabs(cx_m) < 5e-4 ? 0.0 : cx_m); /* no "-0.000" */
        if (st == TLDR_OK) st = tldr_svg_text(cv, ox, 60, label, 12, TLDR_SVG_ANCHOR_MIDDLE, 0, NULL, err);
    }
    if (st == TLDR_OK)
        st = tldr_svg_text(cv, 10, fh + 34, "red: rod pushing on the ground (contact force > 0.001 M g); scale: sphere radius to scale",
                           11, TLDR_SVG_ANCHOR_START, 0, "#555555", err);
    if (st == TLDR_OK) st = tldr_svg_canvas_save(cv, path, err);
    tldr_svg_canvas_free(cv);
    return st;
}

tldr_status tldr_rod_plots_write(const tldr_solve_report *rep, const char *title, const char *dir, tldr_error *err)
{
    const tldr_consistent_params *cp = rep->has_rods ? &rep->rods : NULL;
    if (!cp) return tldr_error_set(err, TLDR_ERR_INVALID, "rod plots: not a consistent-model solution");
    const int K = cp->K;
    tldr_svg_canvas *cv;
    tldr_status st = tldr_svg_canvas_create(PANEL_W, 2 * PANEL_H, &cv, err);
    if (st != TLDR_OK) return st;
    st = family_chart(rep, TLDR_VAR_STATE, "theta", 1, "roll angle θ", "rad", title, cv, 0, err);
    if (st == TLDR_OK) st = family_chart(rep, TLDR_VAR_STATE, "theta_dot", 1, "roll rate dθ/dt", "rad/s", NULL, cv, PANEL_H, err);
    if (st == TLDR_OK) st = save_panels(cv, dir, "roll.svg", err);
    tldr_svg_canvas_free(cv);
    if (st != TLDR_OK) return st;

    if ((st = tldr_svg_canvas_create(PANEL_W, 3 * PANEL_H, &cv, err)) != TLDR_OK) return st;
    st = family_chart(rep, TLDR_VAR_STATE, "l_%d", K, "extension l_i", "m", title, cv, 0, err);
    if (st == TLDR_OK) st = family_chart(rep, TLDR_VAR_OUTPUT, "F_%d", K, "actuator force F_i", "N", NULL, cv, PANEL_H, err);
    if (st == TLDR_OK)
        st = family_chart(rep, TLDR_VAR_CONTROL, "lambda_%d", K, "tip normal force λ_i", "N", NULL, cv, 2 * PANEL_H, err);
    if (st == TLDR_OK) st = save_panels(cv, dir, "rods.svg", err);
    tldr_svg_canvas_free(cv);
    if (st != TLDR_OK) return st;

    if ((st = tldr_svg_canvas_create(PANEL_W, 2 * PANEL_H, &cv, err)) != TLDR_OK) return st;
    st = support_chart(rep, title, cv, 0, err);
    if (st == TLDR_OK) st = save_panels(cv, dir, "support.svg", err);
    tldr_svg_canvas_free(cv);
    if (st != TLDR_OK) return st;

    char path[4096];
    snprintf(path, sizeof path, "%s/motion.svg", dir);
    return filmstrip(rep, title, path, err);
}
