/* The energy balance of a rod schedule (rod_phase.h, tldr_rod_energy_report). */
#include "task/rod_phase.h"

#include <math.h>
#include <stdlib.h>

enum { SUB = 20 }; /* samples per interval */

typedef struct phase_cols {
    int energy, power, vt[TLDR_CONSISTENT_MAX_RODS], vn[TLDR_CONSISTENT_MAX_RODS];
} phase_cols;

/* Powers at one sample: actuators, tip friction, tip normal forces [W]; and the energy [J]. */
static tldr_status sample(const tldr_model *m, const phase_cols *pc, int K, const double *x, const double *u, double *y,
                          double *p_act, double *p_tt, double *p_tn, double *E, tldr_error *err)
{
    tldr_status st = m->ops->eval(m, x, u, y, err);
    if (st != TLDR_OK) return st;
    const double *c = y + m->nx;
    *p_act = c[pc->power];
    *p_tt = *p_tn = 0;
    for (int i = 0; i < K; i++) {
        *p_tt += u[tldr_consistent_iu_T(K, i)] * c[pc->vt[i]];
        if (pc->vn[i] >= 0) *p_tn += u[tldr_consistent_iu_lambda(K, i)] * c[pc->vn[i]];
    }
    *E = c[pc->energy];
    return TLDR_OK;
}

tldr_status tldr_rod_energy_report(const tldr_task *t, const tldr_ocp *ocp, const tldr_solution *sol,
                                   tldr_findings *f, tldr_error *err)
{
    (void)ocp;
    const int K = t->rods.K;
    double W_act = 0, W_abs = 0, W_tt = 0, W_tn = 0, impact = 0, E_start = NAN, E_prev = NAN, E_end = NAN;
    double *buf = NULL;
    tldr_status st = TLDR_OK;
    for (int p = 0; p < sol->nphases && st == TLDR_OK; p++) {
        const tldr_model *m = t->phase[p].model;
        phase_cols pc;
        pc.energy = tldr_model_find(m, TLDR_VAR_OUTPUT, "energy");
        pc.power = tldr_model_find(m, TLDR_VAR_OUTPUT, "power");
        int ok = pc.energy >= 0 && pc.power >= 0;
        for (int i = 0; i < K; i++) {
            pc.vt[i] = tldr_task_out(m, "vt_%d", i);
            pc.vn[i] = tldr_task_out(m, "vn_%d", i);
            ok &= pc.vt[i] >= 0;
        }
        if (!ok) return tldr_error_set(err, TLDR_ERR_INVALID, "energy report: phase %d's model lacks energy, power or vt", p);
        free(buf);
        buf = malloc(sizeof(double) * (size_t)(m->nx + m->nu + tldr_model_ny(m)));
        if (!buf) return tldr_error_set(err, TLDR_ERR_NOMEM, "energy report: out of memory");
        double *x = buf, *u = x + m->nx, *y = u + m->nu;
        const tldr_phase_solution *ps = &sol->phases[p];
        double prev[3] = {0, 0, 0}, tprev = 0, E = NAN;
        for (int k = 0; k < ps->intervals && st == TLDR_OK; k++)
            for (int j = (k == 0 ? 0 : 1); j <= SUB && st == TLDR_OK; j++) {
                const double tt = ps->t0_s + ps->duration_s * (ps->mesh[k] + (ps->mesh[k + 1] - ps->mesh[k]) * j / SUB);
                double pw[3];
                if ((st = tldr_solution_eval_phase(sol, p, tt, x, u, err)) != TLDR_OK) break;
                if ((st = sample(m, &pc, K, x, u, y, &pw[0], &pw[1], &pw[2], &E, err)) != TLDR_OK) break;
                if (k == 0 && j == 0) {
                    if (p == 0) E_start = E;
                    else impact += E - E_prev; /* the jump between the phases */
                } else { /* trapezoid rule on the fine grid */
                    const double h = tt - tprev;
                    W_act += 0.5 * h * (pw[0] + prev[0]);
                    W_abs += 0.5 * h * (fabs(pw[0]) + fabs(prev[0]));
                    W_tt += 0.5 * h * (pw[1] + prev[1]);
                    W_tn += 0.5 * h * (pw[2] + prev[2]);
                }
                prev[0] = pw[0], prev[1] = pw[1], prev[2] = pw[2];
                tprev = tt;
            }
        E_prev = E_end = E;
    }
    free(buf);
    if (st != TLDR_OK) return st;
    const double dE = E_end - E_start, residual = dE - W_act - W_tt - W_tn - impact;
    tldr_findings_add(f, "energy", "delta_E_J", dE);
    tldr_findings_add(f, "energy", "actuator_work_J", W_act);
    tldr_findings_add(f, "energy", "tip_friction_work_J", W_tt);
    tldr_findings_add(f, "energy", "tip_normal_work_J", W_tn);
    tldr_findings_add(f, "energy", "impact_J", impact);
    tldr_findings_add(f, "energy", "residual_J", residual);
    tldr_findings_add(f, "energy", "residual_fraction", W_abs > 0 ? residual / W_abs : 0.0);
    return TLDR_OK;
}
