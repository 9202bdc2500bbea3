/* The verification of a solved rod schedule (verification.h). */
#include "report/verification.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The plan as the replay compares with it, tabulated once: PLAN_SUBSTEPS rows per collocation interval of every
 * phase, linear between rows. The replay asks for the plan after every integrator step (about 42 000 times on
 * problems/obstacle.yaml), and a schedule evaluation runs the phase's whole model stack, every output; evaluating it
 * there was 45 % of the replay's CPU. The comparison (plan deviation, the planned support and its least value,
 * simulation.csv's plan columns) reads a quadratic state interpolant and smooth outputs: between two rows h apart the
 * linear reading is off the full evaluation by at most a h^2 / 8, a the value's second time derivative (measured on
 * the obstacle: 1.7e-6 rad, 1.8 um, 3e-4 N; tests/app/test_verification_plan.c). An obstacle replay took 0.51 s of
 * CPU before the table and 0.29 s with it, the same steps and verdict (docs/simulation.md). */
enum { PLAN_SUBSTEPS = 32, PLAN_THETA = 0, PLAN_THETA_DOT, PLAN_SUPPORT, PLAN_L0 };

typedef struct plan_table {
    int nphases, width;   /* width: values per row, PLAN_L0 + K */
    int first[TLDR_TASK_MAX_PHASES + 1]; /* rows of phase p: first[p] .. first[p + 1] - 1 */
    double t0_s[TLDR_TASK_MAX_PHASES];   /* phase start times */
    double *t_s, *row;    /* one block */
} plan_table;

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
    plan_table plan;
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

/* The full evaluation of what the optimiser planned at t_s in phase p, into one table row. */
static tldr_status plan_row(tldr_verification *v, int p, double t_s, double *row, tldr_error *err)
{
    tldr_status st = tldr_schedule_eval_phase(v->s, p, t_s, v->values, err);
    if (st != TLDR_OK) return st;
    const double *x = v->values;
    row[PLAN_THETA] = x[v->theta];
    row[PLAN_THETA_DOT] = x[v->theta_dot];
    row[PLAN_SUPPORT] = v->N_s >= 0 && isfinite(x[v->N_s]) ? x[v->N_s] : v->R_n >= 0 ? x[v->R_n] : NAN;
    for (int i = 0; i < v->robot.K; i++) row[PLAN_L0 + i] = x[v->l[i]];
    return TLDR_OK;
}

static tldr_status plan_table_build(tldr_verification *v, tldr_error *err)
{
    const tldr_solution *sol = tldr_schedule_solution(v->s);
    plan_table *pt = &v->plan;
    if (sol->nphases > TLDR_TASK_MAX_PHASES)
        return tldr_error_set(err, TLDR_ERR_INVALID, "verification: %d phases, at most %d", sol->nphases,
                              TLDR_TASK_MAX_PHASES);
    pt->nphases = sol->nphases;
    pt->width = PLAN_L0 + v->robot.K;
    pt->first[0] = 0;
    for (int p = 0; p < sol->nphases; p++)
        pt->first[p + 1] = pt->first[p] + PLAN_SUBSTEPS * sol->phases[p].intervals + 1;
    const size_t nrows = (size_t)pt->first[sol->nphases];
    pt->t_s = malloc(sizeof(double) * nrows * (size_t)(1 + pt->width));
    if (!pt->t_s) return tldr_error_set(err, TLDR_ERR_NOMEM, "verification: out of memory for the plan table");
    pt->row = pt->t_s + nrows;
    for (int p = 0; p < sol->nphases; p++) {
        const tldr_phase_solution *ps = &sol->phases[p];
        pt->t0_s[p] = ps->t0_s;
        int r = pt->first[p];
        for (int k = 0; k < ps->intervals; k++)
            for (int j = 0; j < PLAN_SUBSTEPS + (k == ps->intervals - 1); j++, r++) {
                const double f = ps->mesh[k] + (ps->mesh[k + 1] - ps->mesh[k]) * j / PLAN_SUBSTEPS;
                pt->t_s[r] = ps->t0_s + ps->duration_s * f;
                tldr_status st = plan_row(v, p, pt->t_s[r], pt->row + (size_t)r * (size_t)pt->width, err);
                if (st != TLDR_OK) return st;
            }
    }
    return TLDR_OK;
}

/* The plan at t_s from the table: the phase that contains t_s (the later one at a boundary, as
 * tldr_schedule_eval), t_s clamped into it, linear between its rows. */
static int plan_lookup(const plan_table *pt, double t_s, double *out)
{
    int p = 0;
    while (p + 1 < pt->nphases && t_s >= pt->t0_s[p + 1]) p++;
    int lo = pt->first[p], hi = pt->first[p + 1] - 1;
    const double t = fmin(fmax(t_s, pt->t_s[lo]), pt->t_s[hi]);
    while (hi - lo > 1) { /* t_s[lo] <= t <= t_s[hi] */
        const int mid = (lo + hi) / 2;
        if (pt->t_s[mid] <= t) lo = mid;
        else hi = mid;
    }
    const double dt = pt->t_s[hi] - pt->t_s[lo], w = dt > 0 ? (t - pt->t_s[lo]) / dt : 0.0;
    const double *a = pt->row + (size_t)lo * (size_t)pt->width, *b = pt->row + (size_t)hi * (size_t)pt->width;
    for (int c = 0; c < pt->width; c++) out[c] = w == 0.0 ? a[c] : w == 1.0 ? b[c] : a[c] + w * (b[c] - a[c]);
    return p;
}

/* What the optimiser planned at t, from the table. */
static tldr_status plan(void *ctx, double t_s, tldr_sim_plan_point *pp, tldr_error *err)
{
    (void)err;
    const tldr_verification *v = ctx;
    double row[PLAN_L0 + TLDR_SIM_MAX_RODS];
    const int ph = plan_lookup(&v->plan, t_s, row);
    pp->theta_rad = row[PLAN_THETA];
    pp->theta_dot_radps = row[PLAN_THETA_DOT];
    for (int i = 0; i < v->robot.K; i++) pp->l_m[i] = row[PLAN_L0 + i];
    pp->support_N = row[PLAN_SUPPORT];
    pp->phase = ph;
    pp->support = (tldr_support_mode)v->task->phase[ph].support;
    return TLDR_OK;
}

tldr_status tldr_verification_plan_at(const tldr_verification *v, double t_s, tldr_sim_plan_point *pp,
                                      tldr_error *err)
{
    return plan((void *)v, t_s, pp, err);
}

void tldr_verification_free(tldr_verification *v)
{
    if (!v) return;
    tldr_sim_free(v->sim);
    free(v->values);
    free(v->plan.t_s);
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
        st = plan_table_build(v, err);
        if (st == TLDR_OK) st = tldr_sim_create(&v->sim, &v->robot, &v->settings, k, err);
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
