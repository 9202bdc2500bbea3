#include "app/rod_geometry.h"

#include <math.h>

#include "model/consistent.h"
#include "core/constants.h"

static int on_edge(const tldr_solve_report *rep, int p)
{
    return tldr_model_find(tldr_ocp_phase(rep->ocp, p)->model, TLDR_VAR_OUTPUT, "R_n") >= 0;
}

void tldr_rod_centre(const tldr_solve_report *rep, int p, const double *x, double *cx, double *cy)
{
    const tldr_consistent_params *cp = &rep->rods;
    if (on_edge(rep, p)) {
        const double phi = tldr_consistent_edge_phi0(cp) - (x[0] - tldr_consistent_edge_theta(cp));
        *cx = cp->x_e - cp->r * sin(phi);
        *cy = cp->h + cp->r * cos(phi);
    } else {
        *cx = cp->x0 + cp->r * x[0];
        *cy = cp->r;
    }
}

void tldr_rod_tip(const tldr_solve_report *rep, int p, const double *x, int i, double *tx, double *ty)
{
    const tldr_consistent_params *cp = &rep->rods;
    double cx, cy;
    tldr_rod_centre(rep, p, x, &cx, &cy);
    const double zeta = x[0] + cp->phase + TLDR_TWO_PI * i / cp->K;
    const double reach = cp->r + x[tldr_consistent_ix_l(cp->K, i)];
    *tx = cx - reach * sin(zeta);
    *ty = cy - reach * cos(zeta);
}

tldr_status tldr_rod_step_intrusion(const tldr_solve_report *rep, int samples, tldr_step_intrusion *out,
                                    tldr_error *err)
{
    *out = (tldr_step_intrusion){0, -1, NAN};
    if (!rep->has_rods || !rep->climb) return TLDR_OK;
    if (samples < 1) return tldr_error_set(err, TLDR_ERR_INVALID, "step check: samples must be >= 1 (got %d)", samples);
    const tldr_consistent_params *cp = &rep->rods;
    const tldr_solution *s = &rep->solution;
    double x[2 * (2 + 2 * TLDR_CONSISTENT_MAX_RODS)];
    for (int p = 0; p < s->nphases; p++) {
        const tldr_phase_solution *ps = &s->phases[p];
        if (ps->nx > (int)(sizeof x / sizeof x[0]))
            return tldr_error_set(err, TLDR_ERR_INVALID, "step check: phase %d has %d states", p, ps->nx);
        for (int k = 0; k < ps->intervals; k++)
            for (int j = 0; j <= samples; j++) {
                const double h = ps->mesh[k + 1] - ps->mesh[k];
                const double t = ps->t0_s + ps->duration_s * (ps->mesh[k] + h * j / samples);
                tldr_status st = tldr_solution_eval_phase(s, p, t, x, NULL, err);
                if (st != TLDR_OK) return st;
                for (int i = 0; i < cp->K; i++) {
                    double tx, ty;
                    tldr_rod_tip(rep, p, x, i, &tx, &ty);
                    const double depth = fmin(tx - cp->x_e, cp->h - ty);
                    if (depth > out->depth_m) *out = (tldr_step_intrusion){depth, i, t};
                }
            }
    }
    return TLDR_OK;
}
