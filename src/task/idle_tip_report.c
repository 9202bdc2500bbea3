/* Post-solve hook of rod tasks: how much idle-tip time the schedule kept and what it cost in the objective.
 *
 * hover_i (src/model/tip_approach.h) is near 1 while an extended tip skims the ground pushing little. The objective
 * adds w * unit * integral sum_i hover_i dt (objective.c); this reports the integral [s] and that term in the
 * objective's unit, so the split of the objective is visible (for min_time the printed "regularisation" part holds
 * it). Trapezoid rule over the collocation points, the transcription's own quadrature of a linear Lagrange term. */
#include <math.h>

#include "task/rod_phase.h"

tldr_status tldr_rod_idle_tip_report(const tldr_task *t, const tldr_ocp *ocp, const tldr_solution *sol,
                                     tldr_findings *f, tldr_error *err)
{
    (void)err;
    double integral_s = 0.0, cost = 0.0;
    for (int p = 0; p < sol->nphases; p++) {
        const tldr_model *m = t->phase[p].model;
        const tldr_phase *spec = tldr_ocp_phase_const(ocp, p);
        const tldr_phase_solution *ps = &sol->phases[p];
        for (int i = 0; i < t->rods.K; i++) {
            const int o = tldr_task_out(m, "hover_%d", i);
            if (o < 0 || !spec) continue;
            double s = 0.0;
            for (int q = 0; q + 1 < ps->npoints; q++)
                s += 0.5 * (ps->c[(size_t)q * ps->nc + o] + ps->c[(size_t)(q + 1) * ps->nc + o]) * (ps->t[q + 1] - ps->t[q]);
            integral_s += s;
            cost += spec->lag_lin[spec->nx + spec->nu + o] * s;
        }
    }
    tldr_findings_add(f, "idle_tips", "hover_integral_s", integral_s);
    tldr_findings_add(f, "idle_tips", "objective_term", cost);
    return TLDR_OK;
}
