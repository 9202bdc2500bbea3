/* The verification of a solved rod schedule (verification.h). */
#include "report/verification.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct tldr_verification {
    const tldr_task *task;
    tldr_schedule *s;
    tldr_player player;
    tldr_consistent_params robot;
    tldr_sim_settings settings;
    tldr_sim_task simtask;
    tldr_sim *sim;
    int theta, theta_dot, l[TLDR_SIM_MAX_RODS], N_s, R_n;
    double *values;
};

/* What the firmware plays at t: the player's integer outputs in SI. */
static tldr_status setpoints(void *ctx, double t_s, tldr_sim_setpoint *sp, tldr_error *err)
{
    const tldr_verification *v = ctx;
    const double us = t_s <= 0 ? 0 : t_s * 1e6;
    tldr_player_output out;
    if (tldr_player_step(&v->player, (uint32_t)fmin(us + 0.5, 4294967295.0), &out) != TLDR_PLAYER_OK)
        return tldr_error_set(err, TLDR_ERR_INVALID, "verification: the player refused t = %.6f s", t_s);
    tldr_export_sample smp;
    tldr_export_output_to_sample(&out, v->robot.K, &smp);
    for (int i = 0; i < v->robot.K; i++) sp[i] = (tldr_sim_setpoint){smp.l_m[i], smp.ldot_mps[i], smp.force_N[i]};
    return TLDR_OK;
}

/* What the optimiser planned at t. */
static tldr_status plan(void *ctx, double t_s, tldr_sim_plan_point *pp, tldr_error *err)
{
    tldr_verification *v = ctx;
    int ph = 0;
    tldr_status st = tldr_schedule_eval(v->s, t_s, v->values, &ph, err);
    if (st != TLDR_OK) return st;
    const double *x = v->values;
    pp->theta_rad = x[v->theta];
    pp->theta_dot_radps = x[v->theta_dot];
    for (int i = 0; i < v->robot.K; i++) pp->l_m[i] = x[v->l[i]];
    pp->support_N = v->N_s >= 0 && isfinite(x[v->N_s]) ? x[v->N_s] : v->R_n >= 0 ? x[v->R_n] : NAN;
    pp->phase = ph;
    pp->support = (tldr_support_mode)v->task->phase[ph].support;
    return TLDR_OK;
}

void tldr_verification_free(tldr_verification *v)
{
    if (!v) return;
    tldr_sim_free(v->sim);
    free(v->values);
    free(v);
}

const tldr_sim *tldr_verification_sim(const tldr_verification *v) { return v->sim; }

tldr_status tldr_verification_create(tldr_verification **out, const tldr_task *t, tldr_schedule *s,
                                     const tldr_export_table *table, const tldr_sim_settings *settings,
                                     tldr_error *err)
{
    *out = NULL;
    if (!t->has_rods) return tldr_error_set(err, TLDR_ERR_INVALID, "verification: %s has no rods", t->info.name);
    tldr_verification *v = calloc(1, sizeof *v);
    if (!v) return tldr_error_set(err, TLDR_ERR_NOMEM, "verification: out of memory");
    v->task = t;
    v->s = s;
    v->robot = t->rods;
    v->settings = *settings;
    v->values = malloc(sizeof(double) * (size_t)tldr_schedule_ncolumns(s));
    tldr_status st = v->values ? TLDR_OK : tldr_error_set(err, TLDR_ERR_NOMEM, "verification: out of memory");
    if (st == TLDR_OK && tldr_player_init(&v->player, tldr_export_table_player(table)) != TLDR_PLAYER_OK)
        st = tldr_error_set(err, TLDR_ERR_INVALID, "verification: the player refused the table");
    v->theta = tldr_schedule_find(s, "theta");
    v->theta_dot = tldr_schedule_find(s, "theta_dot");
    v->N_s = tldr_schedule_find(s, "N_s");
    v->R_n = tldr_schedule_find(s, "R_n");
    int ok = v->theta >= 0 && v->theta_dot >= 0;
    for (int i = 0; i < t->rods.K; i++) ok &= (v->l[i] = tldr_schedule_findf(s, "l_%d", i)) >= 0;
    if (st == TLDR_OK && !ok) st = tldr_error_set(err, TLDR_ERR_INVALID, "verification: the schedule lacks theta or l_i");
    /* the task: where the plan starts and what it promises */
    const tldr_solution *sol = tldr_schedule_solution(s);
    tldr_sim_task *k = &v->simtask;
    k->kind = t->climb ? TLDR_SIM_CLIMB : TLDR_SIM_ROLL;
    k->target_rad = t->climb ? 0.0 : t->target_roll_rad; /* climbs are judged by where the centre of mass ends */
    k->end_at_rest = t->end_at_rest;
    k->margin_m = t->margin_m;
    k->t_final_s = sol->final_time_s;
    k->start_on_edge = t->climb && t->phase[0].support == TLDR_SUPPORT_EDGE;
    if (st == TLDR_OK) st = tldr_schedule_eval_phase(s, 0, 0.0, v->values, err);
    if (st == TLDR_OK) {
        k->theta0_rad = v->values[v->theta];
        k->theta_dot0_radps = v->values[v->theta_dot];
        for (int i = 0; i < t->rods.K; i++) {
            k->l0_m[i] = v->values[v->l[i]];
            const int ld = tldr_schedule_findf(s, "ldot_%d", i);
            k->ldot0_mps[i] = ld >= 0 ? v->values[ld] : 0.0;
        }
        st = tldr_sim_create(&v->sim, &v->robot, &v->settings, k, err);
    }
    if (st != TLDR_OK) {
        tldr_verification_free(v);
        return tldr_error_prefix(err, "verification: ");
    }
    *out = v;
    return TLDR_OK;
}

tldr_status tldr_verification_run(tldr_verification *v, tldr_error *err)
{
    return tldr_sim_run(v->sim, setpoints, v, plan, v, err);
}

tldr_status tldr_verification_spread(tldr_verification *v, const tldr_sim_spread_settings *spread,
                                     tldr_sim_spread_result **out, tldr_error *err)
{
    return tldr_sim_spread_run(&v->robot, &v->settings, &v->simtask, spread, setpoints, v, plan, v, out, err);
}
