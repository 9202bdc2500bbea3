/* The objective table (objective.h). A new objective is one row here. */
#include "task/objective.h"

#include <math.h>
#include <stddef.h>

static const tldr_objective_row rows[] = {
    {TLDR_OBJ_MIN_TIME, "min_time", "s", "final time (free, at most the horizon)", 1.0, 0, 0, TLDR_ROLE_ACTUATOR_FORCE, 0,
     TLDR_UNIT_ONE},
    {TLDR_OBJ_MIN_EFFORT, "min_effort", "N^2 s", "integral of the squared actuator forces at a fixed horizon", 0.0, 1, 1,
     TLDR_ROLE_ACTUATOR_FORCE, 1, TLDR_UNIT_ROLE_SQUARED},
    {TLDR_OBJ_MIN_WORK, "min_work", "J", "positive mechanical work of the actuators at a fixed horizon", 0.0, 1, 1,
     TLDR_ROLE_POSITIVE_POWER, 0, TLDR_UNIT_ROLE},
};

const char *tldr_task_objective_name(const tldr_task *t) { return t->objective->name; }
const char *tldr_task_objective_unit(const tldr_task *t) { return t->objective->unit; }

const tldr_objective_row *tldr_objective_row_of(tldr_objective_kind kind)
{
    for (size_t k = 0; k < sizeof rows / sizeof rows[0]; k++)
        if (rows[k].kind == kind) return &rows[k];
    return NULL;
}

/* Offset of a role's variable in y = (x, u, c), the vector the OCP's integrand weights index. */
static int y_index(const tldr_phase *ph, const tldr_task_role *r)
{
    return r->kind == TLDR_VAR_STATE ? r->index : r->kind == TLDR_VAR_CONTROL ? ph->nx + r->index
                                                                             : ph->nx + ph->nu + r->index;
}

static tldr_status apply_durations(tldr_task *t, const tldr_objective_row *row, tldr_error *err)
{
    const int n = tldr_ocp_num_phases(t->spec);
    if (!row->fixed_horizon) {
        for (int p = 0; p < n; p++) {
            tldr_phase *ph = tldr_ocp_phase(t->spec, p);
            ph->mayer_duration = row->duration_weight;
            ph->duration_hi_s = t->horizon_s;
        }
        return TLDR_OK;
    }
    if (n == 1) {
        tldr_phase *ph = tldr_ocp_phase(t->spec, 0);
        ph->duration_lo_s = ph->duration_hi_s = t->horizon_s;
        ph->duration_guess_s = NAN; /* a builder's guess and scale are for a free duration */
        ph->duration_scale_s = 0.0;
        return TLDR_OK;
    }
    if (t->clock_state < 0)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: objective %s fixes the final time, which this %d-phase task "
                              "cannot do (no clock across its phases); use min_time", t->info.source, row->name, n);
    /* the durations are free, the clock reaches the horizon at the end */
    for (int p = 0; p < n; p++) tldr_ocp_phase(t->spec, p)->duration_scale_s = t->horizon_s / n;
    tldr_ocp_phase(t->spec, n - 1)->xf_lo[t->clock_state] = t->horizon_s;
    return TLDR_OK;
}

tldr_status tldr_objective_apply(tldr_task *t, tldr_error *err)
{
    const tldr_objective_row *row = t->objective;
    tldr_status st = apply_durations(t, row, err);
    if (st != TLDR_OK) return st;
    double unit = 1.0; /* the objective's reference magnitude (regulariser weights are relative to it) */
    int carried = 0;
    for (int k = 0; k < t->nroles; k++) {
        const tldr_task_role *r = &t->role[k];
        if (!row->integrand || r->role != row->role) continue;
        tldr_phase *ph = tldr_ocp_phase(t->spec, r->phase);
        if (row->squared) ph->lag_quad[y_index(ph, r)] = 1.0;
        else ph->lag_lin[y_index(ph, r)] = 1.0;
        unit = row->unit_scale == TLDR_UNIT_ROLE_SQUARED ? r->scale * r->scale
             : row->unit_scale == TLDR_UNIT_ROLE         ? r->scale
                                                         : 1.0;
        carried++;
    }
    if (row->integrand && !carried)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: objective %s needs %s, which model %s does not provide",
                              t->info.source, row->name,
                              row->role == TLDR_ROLE_POSITIVE_POWER ? "the actuators' mechanical power"
                                                                    : "actuator forces",
                              t->info.model_kind);
    /* regulariser: w * unit * integral (u / scale)^2 dt / (1 s), and its rate in normalised time (ocp.h rate_quad) */
    for (int k = 0; k < t->nroles; k++) {
        const tldr_task_role *r = &t->role[k];
        if (r->role != TLDR_ROLE_SMOOTHED) continue;
        tldr_phase *ph = tldr_ocp_phase(t->spec, r->phase);
        const double s2 = r->scale * r->scale;
        ph->lag_quad[y_index(ph, r)] = t->regularization * unit / s2;
        if (r->kind == TLDR_VAR_CONTROL) ph->rate_quad[r->index] = t->jerk_regularization * unit / s2;
    }
    /* idle tips near the ground: w * unit * integral hover_i dt / (1 s) (src/model/tip_approach.h) */
    for (int k = 0; k < t->nroles; k++) {
        const tldr_task_role *r = &t->role[k];
        if (r->role != TLDR_ROLE_HOVER) continue;
        tldr_phase *ph = tldr_ocp_phase(t->spec, r->phase);
        ph->lag_lin[y_index(ph, r)] += t->hover_weight * unit / r->scale;
    }
    return TLDR_OK;
}
