/* motion.svg: a filmstrip of the motion — FRAMES snapshots side by side, each to the same scale, with the ground,
 * the step (climbs), the sphere, its rods (tips pushing in red) and the time. Each frame is centred on the sphere;
 * the x of its centre is printed. */
#include "report/report.h"

#include <math.h>
#include <stdio.h>

#include "core/constants.h"
#include "plot/svg.h"

enum { FRAMES = 6 };

tldr_status tldr_write_motion_svg(const tldr_report *r, FILE *f, tldr_error *err)
{
    const tldr_task *task = r->task;
    const tldr_consistent_params *cp = &task->rods;
    const int K = cp->K;
    const double fw = 220, fh = 240, scale = 160.0 / (2 * (cp->r + cp->l_max)); /* px per m */
    char title[256];
    tldr_report_title(r, title, sizeof title);
    tldr_svg_canvas *cv;
    tldr_status st = tldr_svg_canvas_create(fw * FRAMES, fh + 40, &cv, err);
    if (st != TLDR_OK) return st;
    st = tldr_svg_text(cv, 10, 22, title, 15, TLDR_SVG_ANCHOR_START, 0, NULL, err);
    const tldr_solution *s = tldr_schedule_solution(r->schedule);
    double x[2 * (2 + 2 * TLDR_CONSISTENT_MAX_RODS)], u[4 * TLDR_CONSISTENT_MAX_RODS + 4];
    const tldr_svg_paint ground = {"#555555", 2, NULL, NULL, 0}, shell = {"#1f77b4", 2, "#dbe9f6", NULL, 0};
    const tldr_svg_paint rod = {"#333333", 2.5, NULL, NULL, 0}, push = {"#d62728", 3.5, NULL, NULL, 0};
    const tldr_svg_paint frame = {"#cccccc", 1, NULL, "4 3", 0};
    const int ilam0 = tldr_consistent_iu_lambda(K, 0);
    for (int k = 0; k < FRAMES && st == TLDR_OK; k++) {
        const double t = s->final_time_s * k / (FRAMES - 1);
        int ph;
        st = tldr_solution_eval(s, t, &ph, x, u, err);
        if (st != TLDR_OK) break;
        const tldr_support_mode mode = (tldr_support_mode)task->phase[ph].support;
        const double theta = x[0];
        double cx_m, cy_m;
        tldr_consistent_centre(cp, mode, x, &cx_m, &cy_m);
        const double ox = fw * k + fw / 2, gy = 40 + fh - 20; /* frame centre x, ground y [px] */
        const double cy = gy - cy_m * scale;
        if (task->climb) { /* the step, to scale, clipped to the frame */
            const tldr_svg_paint step = {"#555555", 1.5, "#bbbbbb", NULL, 0};
            const double sx = ox + (cp->x_e - cx_m) * scale, right = fw * (k + 1) - 8, left = fmax(sx, fw * k + 8);
            if (sx < right && (st = tldr_svg_rect(cv, left, gy - cp->h * scale, right - left, cp->h * scale, &step,
                                                  err)) != TLDR_OK)
                break;
        }
        if ((st = tldr_svg_rect(cv, fw * k + 4, 40, fw - 8, fh - 4, &frame, err)) != TLDR_OK) break;
        if ((st = tldr_svg_line(cv, fw * k + 8, gy, fw * (k + 1) - 8, gy, &ground, err)) != TLDR_OK) break;
        if ((st = tldr_svg_circle(cv, ox, cy, cp->r * scale, &shell, err)) != TLDR_OK) break;
        for (int i = 0; i < K && st == TLDR_OK; i++) {
            const double zeta = theta + cp->phase + TLDR_TWO_PI * i / K;
            double tx, ty;
            tldr_consistent_tip(cp, mode, x, i, &tx, &ty); /* world frame, y up */
            const double x1 = ox - cp->r * 0.55 * sin(zeta) * scale, y1 = cy + cp->r * 0.55 * cos(zeta) * scale;
            const double x2 = ox + (tx - cx_m) * scale, y2 = cy - (ty - cy_m) * scale;
            const int pushing = u[ilam0 + i] > 1e-3 * cp->M * cp->g;
            st = tldr_svg_line(cv, x1, y1, x2, y2, pushing ? &push : &rod, err);
        }
        /* a mark on the shell shows the roll */
        const double mx = ox + cp->r * scale * sin(theta), my = cy - cp->r * scale * cos(theta);
        const tldr_svg_paint dot = {"#1f77b4", 1, "#1f77b4", NULL, 0};
        if (st == TLDR_OK) st = tldr_svg_circle(cv, mx, my, 3, &dot, err);
        char label[96];
        snprintf(label, sizeof label, "t = %.2f s, x = %.3f m", t, fabs(cx_m) < 5e-4 ? 0.0 : cx_m); /* no "-0.000" */
        if (st == TLDR_OK) st = tldr_svg_text(cv, ox, 60, label, 12, TLDR_SVG_ANCHOR_MIDDLE, 0, NULL, err);
    }
    if (st == TLDR_OK)
        st = tldr_svg_text(cv, 10, fh + 34, "red: rod pushing on the ground (contact force > 0.001 M g); scale: "
                                            "sphere radius to scale", 11, TLDR_SVG_ANCHOR_START, 0, "#555555", err);
    if (st == TLDR_OK) st = tldr_svg_canvas_write(cv, f, err);
    tldr_svg_canvas_free(cv);
    return st;
}
