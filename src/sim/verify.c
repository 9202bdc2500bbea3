/* verify.c — the replay's metrics and its one-line verdict (docs/simulation.md, "Verdict").
 *
 * Metrics are gathered at every internal integrator step (so an impact is seen at the integrator's resolution), at
 * the exact instants the root finder locates for contact changes, and from the quadratures (energy terms, time at
 * the force limit). Each criterion that is exceeded yields a candidate reason with the time it started; the verdict
 * names the earliest, because later failures are usually its consequences (a saturated rod lags, then the roll
 * misses its angle). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/constants.h"
#include "sim/sim_internal.h"

static double weight_N(const tldr_sim *sim) { return sim->plant.m_tot * sim->robot.g; }

void sim_verify_begin(tldr_sim *sim)
{
    sim_acc *a = &sim->acc;
    tldr_sim_verification *v = &sim->ver;
    const int found = v->equilibrium_found;
    const double res = v->equilibrium_residual_N;
    memset(a, 0, sizeof *a);
    memset(v, 0, sizeof *v);
    v->equilibrium_found = found;
    v->equilibrium_residual_N = res;
    const int K = sim->plant.K;
    for (int i = 0; i < K; i++) a->track_first_s[i] = a->sat_first_s[i] = a->speed_first_s[i] = NAN;
    a->td_fail_contact = a->td_max_contact = a->spike_contact = -1;
    a->liftoff_fail_s = a->slip_fail_s = a->spike_first_s = NAN;
    a->theta_max_rad = sim->y0[2];
    tldr_plant_com(&sim->plant, sim->y0, &a->xcm_max_m, NULL);
    double g[TLDR_PLANT_MAX_CONTACTS];
    tldr_plant_gaps(&sim->plant, sim->y0, g);
    for (int c = 0; c < sim->nc; c++) a->closed[c] = g[c] < 0.0;
    v->K = K;
    v->force_limit_N = sim->robot.F_max;
    v->speed_limit_mps = sim->robot.v_max;
    v->static_load_N = weight_N(sim);
    v->target_rad = sim->task.target_rad;
    v->t_plan_s = sim->task.t_final_s;
    v->theta_plan_end_rad = NAN;
    v->target_reached_s = v->goal_reached_s = NAN;
    v->x_cm_goal_m = sim->robot.x_e + sim->task.margin_m;
    v->ground_N_min = v->plan_ground_N_min = v->edge_N_min = v->plan_edge_N_min = INFINITY;
    v->ground_N_min_s = v->edge_N_min_s = NAN;
    v->plan_edge_from_s = v->edge_first_contact_s = NAN;
    v->touchdown_s = v->touchdown_peak_N = v->contact_max_s = NAN;
    v->energy0_J = sim->E0_J;
    v->edge_impact_mps = v->edge_impact_peak_N = NAN;
    /* the planned impact is over after about two periods of the robot bouncing on the static contact,
     * 2 pi sqrt(m_tot / k_lin) with k_lin = n m_tot g / delta0 */
    const double gr = sim->robot.g > 0.0 ? sim->robot.g : 1.62;
    a->edge_window_s = 2.0 * TLDR_TWO_PI * sqrt(sim->set.contact.penetration_m / (sim->set.contact.exponent * gr));
}

static void add_interval(tldr_sim_interval *list, int *count, double t0, double t1)
{
    if (*count < TLDR_SIM_MAX_INTERVALS) list[*count] = (tldr_sim_interval){t0, t1};
    (*count)++;
}

static void close_liftoff(tldr_sim *sim, double t1)
{
    sim_acc *a = &sim->acc;
    tldr_sim_verification *v = &sim->ver;
    const double d = t1 - a->lift_t0;
    add_interval(v->liftoff, &v->liftoff_count, a->lift_t0, t1);
    v->liftoff_total_s += d;
    v->liftoff_longest_s = fmax(v->liftoff_longest_s, d);
    if (d > sim->set.verify.liftoff_max_s && isnan(a->liftoff_fail_s)) a->liftoff_fail_s = a->lift_t0;
    a->lifted = 0;
}

static void close_slip(tldr_sim *sim, double t1)
{
    sim_acc *a = &sim->acc;
    tldr_sim_verification *v = &sim->ver;
    add_interval(v->slip, &v->slip_count, a->slip_t0, t1);
    v->slip_total_s += t1 - a->slip_t0;
    a->slipping = 0;
}

static void support_sums(const tldr_sim *sim, const double *y, double *ground, double *step)
{
    const tldr_plant_eval *ev = &sim->ev;
    *ground = ev->c[TLDR_PLANT_SHELL_GROUND].N;
    *step = ev->c[TLDR_PLANT_SHELL_STEP].N;
    for (int i = 0; i < sim->plant.K; i++)
        if (y[3 + i] < sim->set.verify.flush_m) {
            *ground += ev->c[tldr_plant_tip_ground(i)].N;
            *step += ev->c[tldr_plant_tip_step(i)].N;
        }
}

static void observe_support(tldr_sim *sim, double t, double dt, const double *y)
{
    sim_acc *a = &sim->acc;
    tldr_sim_verification *v = &sim->ver;
    const tldr_plant_eval *ev = &sim->ev;
    const tldr_sim_verify_settings *vs = &sim->set.verify;
    /* -1: no plan on a climb, any shell support counts */
    const int mode = sim->plan_valid ? (int)sim->plan.support : (sim->task.kind == TLDR_SIM_ROLL ? 0 : -1);
    double gsum, ssum;
    support_sums(sim, y, &gsum, &ssum);
    const int planned_edge = mode == TLDR_SUPPORT_EDGE;
    if (planned_edge && isnan(v->plan_edge_from_s)) v->plan_edge_from_s = t;
    if (ssum > 0.0 && isnan(v->edge_first_contact_s)) v->edge_first_contact_s = t;
    /* A shell that has not met the step yet when the plan starts pivoting is late, not lifted off: until its first
     * contact with the step it is still on its way, and the ground is what carries it (a shell that meets the edge
     * and then falls back to the ground is off its planned support). */
    const int late = planned_edge && isnan(v->edge_first_contact_s);
    const int on_edge = planned_edge && !late;
    const double sup = on_edge ? ssum : gsum + ssum;
    if (sup <= 0.0 && !a->lifted) {
        a->lifted = 1;
        a->lift_t0 = t;
    } else if (sup > 0.0 && a->lifted) {
        close_liftoff(sim, t);
    }
    if (on_edge) {
        if (sup < v->edge_N_min) { v->edge_N_min = sup; v->edge_N_min_s = t; }
        if (sim->plan_valid) v->plan_edge_N_min = fmin(v->plan_edge_N_min, sim->plan.support_N);
    } else {
        if (sup < v->ground_N_min) { v->ground_N_min = sup; v->ground_N_min_s = t; }
        /* while late, the plan's support force is the edge's, not comparable with the ground's */
        if (sim->plan_valid && !late) v->plan_ground_N_min = fmin(v->plan_ground_N_min, sim->plan.support_N);
    }
    /* slip of the supporting shell contact where the plan rolls (R) or pivots (E) */
    if (mode == TLDR_SUPPORT_SLIP) { if (a->slipping) close_slip(sim, t); return; }
    const tldr_plant_contact *cg = &ev->c[TLDR_PLANT_SHELL_GROUND], *cs = &ev->c[TLDR_PLANT_SHELL_STEP];
    double vt = 0.0;
    int touching = 0;
    if (on_edge) { if (cs->N > 0.0) { vt = cs->vt_mps; touching = 1; } }
    else if (cg->N > 0.0) { vt = cg->vt_mps; touching = 1; }
    else if (cs->N > 0.0) { vt = cs->vt_mps; touching = 1; }
    if (touching && fabs(vt) > vs->slip_speed_mps) {
        if (!a->slipping) { a->slipping = 1; a->slip_t0 = t; }
        v->slip_distance_m += fabs(vt) * dt;
        if (v->slip_distance_m > vs->slip_max_m && isnan(a->slip_fail_s)) a->slip_fail_s = a->slip_t0;
    } else if (a->slipping) {
        close_slip(sim, t);
    }
}

void sim_verify_observe(tldr_sim *sim, double t, const double *y)
{
    sim_acc *a = &sim->acc;
    tldr_sim_verification *v = &sim->ver;
    const tldr_plant_eval *ev = &sim->ev;
    const tldr_sim_verify_settings *vs = &sim->set.verify;
    const int n = sim->plant.n, K = sim->plant.K;
    const double dt = a->started ? t - a->t_prev : 0.0, tp = sim->task.t_final_s;
    const tldr_sim_setpoint *sp = sim_setpoints(sim, t); /* cached: the run just evaluated the plant at t */
    if (!sp) return;
    for (int i = 0; i < K; i++) {
        const double lr = fmin(fmax(sp[i].l_m, 0.0), sim->robot.l_max), e = fabs(lr - y[3 + i]);
        if (e > v->tracking_max_m[i]) { v->tracking_max_m[i] = e; v->tracking_at_s[i] = t; }
        if (e > vs->tracking_tol_m && isnan(a->track_first_s[i])) a->track_first_s[i] = t;
        v->force_max_N[i] = fmax(v->force_max_N[i], fabs(ev->F[i]));
        const double sp_i = fabs(y[n + 3 + i]);
        v->speed_max_mps[i] = fmax(v->speed_max_mps[i], sp_i);
        if (sp_i > (1.0 + vs->speed_tol) * sim->robot.v_max && isnan(a->speed_first_s[i])) a->speed_first_s[i] = t;
        if (ev->saturated[i] && isnan(a->sat_first_s[i])) a->sat_first_s[i] = t;
    }
    for (int c = 0; c < sim->nc; c++) {
        const double N = ev->c[c].N;
        if (N > v->contact_max_N) {
            v->contact_max_N = N;
            v->contact_max_s = t;
            tldr_plant_contact_name(c, v->contact_max_name, sizeof v->contact_max_name);
        }
        const int impact = c == TLDR_PLANT_SHELL_STEP && a->edge_impacted && t - a->edge_t0_s <= a->edge_window_s;
        if (impact) v->edge_impact_peak_N = fmax(isnan(v->edge_impact_peak_N) ? 0.0 : v->edge_impact_peak_N, N);
        if (!impact && N > a->judged_max_N) { a->judged_max_N = N; a->judged_max_contact = c; a->judged_max_s = t; }
        if (N > vs->spike_factor * weight_N(sim) && isnan(a->spike_first_s) && !impact) {
            a->spike_first_s = t;
            a->spike_contact = c;
        }
        if (a->closed[c]) a->ep_peak_N[c] = fmax(a->ep_peak_N[c], N);
    }
    double T, V, U = ev->U_stop_J;
    tldr_plant_energy(&sim->plant, y, &T, &V);
    for (int c = 0; c < sim->nc; c++) U += ev->c[c].U_J;
    a->E_max_dev_J = fmax(a->E_max_dev_J, fabs(T + V + U - sim->E0_J));
    a->theta_max_rad = fmax(a->theta_max_rad, y[2]);
    double xcm;
    tldr_plant_com(&sim->plant, y, &xcm, NULL);
    a->xcm_max_m = fmax(a->xcm_max_m, xcm);
    if (sim->plan_valid) v->theta_plan_dev_max_rad = fmax(v->theta_plan_dev_max_rad, fabs(y[2] - sim->plan.theta_rad));
    if (isnan(v->theta_plan_end_rad) && t >= tp) /* theta at the plan's end, interpolated inside this step */
        v->theta_plan_end_rad = a->started && t > a->t_prev
                                    ? a->theta_prev + (y[2] - a->theta_prev) * (tp - a->t_prev) / (t - a->t_prev)
                                    : y[2];
    if (t <= tp) {
        observe_support(sim, t, dt, y);
    } else {
        if (a->lifted) close_liftoff(sim, tp);
        if (a->slipping) close_slip(sim, tp);
    }
    const tldr_plant_contact *cg = &ev->c[TLDR_PLANT_SHELL_GROUND], *cs = &ev->c[TLDR_PLANT_SHELL_STEP];
    const double Nmin = 1e-6 * weight_N(sim);
    if (cg->N > Nmin && cg->mu > 0.0) v->friction_use_ground_max = fmax(v->friction_use_ground_max, fabs(cg->T) / (cg->mu * cg->N));
    if (cs->N > Nmin && cs->mu > 0.0) v->friction_use_edge_max = fmax(v->friction_use_edge_max, fabs(cs->T) / (cs->mu * cs->N));
    a->t_prev = t;
    a->theta_prev = y[2];
    a->started = 1;
}

static void finish_episode(tldr_sim *sim, int c)
{
    sim_acc *a = &sim->acc;
    if (c == a->td_max_contact && a->ep_start_s[c] == sim->ver.touchdown_s) sim->ver.touchdown_peak_N = a->ep_peak_N[c];
    if (c == a->td_fail_contact && a->ep_start_s[c] == a->td_fail_s) a->td_fail_peak_N = a->ep_peak_N[c];
    a->closed[c] = 0;
}

void sim_verify_contact_event(tldr_sim *sim, int c, int dir, double t, double speed_mps)
{
    sim_acc *a = &sim->acc;
    tldr_sim_verification *v = &sim->ver;
    if (dir > 0) {
        if (a->closed[c]) finish_episode(sim, c);
        return;
    }
    if (a->closed[c]) finish_episode(sim, c);
    a->closed[c] = 1;
    a->ep_start_s[c] = t;
    a->ep_peak_N[c] = 0.0;
    if (c == TLDR_PLANT_SHELL_STEP && !a->edge_impacted && sim->task.kind == TLDR_SIM_CLIMB && !sim->task.start_on_edge) {
        a->edge_impacted = 1;
        a->edge_t0_s = t;
        v->edge_impact_mps = speed_mps;
    }
    if (c < 2) return; /* shell contacts: judged by lift-off and spikes, not as touch-downs */
    v->touchdowns++;
    if (speed_mps > v->touchdown_max_mps) {
        v->touchdown_max_mps = speed_mps;
        v->touchdown_s = t;
        v->touchdown_peak_N = 0.0;
        a->td_max_contact = c;
        tldr_plant_contact_name(c, v->touchdown_name, sizeof v->touchdown_name);
    }
    if (speed_mps > sim->set.verify.touchdown_max_mps && a->td_fail_contact < 0) {
        a->td_fail_contact = c;
        a->td_fail_s = t;
        a->td_fail_mps = speed_mps;
        a->td_fail_peak_N = 0.0;
    }
}

void sim_verify_goal(tldr_sim *sim, double t)
{
    tldr_sim_verification *v = &sim->ver;
    if (sim->task.kind == TLDR_SIM_ROLL) { if (isnan(v->target_reached_s)) v->target_reached_s = t; }
    else if (isnan(v->goal_reached_s)) v->goal_reached_s = t;
}

/* ---- verdict ------------------------------------------------------------------------------------------------- */

typedef struct verdict_pick {
    double t;
    char msg[TLDR_SIM_VERDICT_LEN];
    double worst;
} verdict_pick;

static void candidate(verdict_pick *p, double t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static void candidate(verdict_pick *p, double t, const char *fmt, ...)
{
    if (!(t < p->t)) return;
    p->t = t;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(p->msg, sizeof p->msg, fmt, ap);
    va_end(ap);
}

static void ratio(verdict_pick *p, double value, double limit)
{
    double r = limit > 0.0 ? value / limit : (value > 0.0 ? INFINITY : 0.0);
    if (isfinite(value) && r > p->worst) p->worst = r;
}

static void rod_criteria(tldr_sim *sim, verdict_pick *p)
{
    const sim_acc *a = &sim->acc;
    const tldr_sim_verification *v = &sim->ver;
    const tldr_sim_verify_settings *vs = &sim->set.verify;
    const double vlim = (1.0 + vs->speed_tol) * sim->robot.v_max;
    for (int i = 0; i < sim->plant.K; i++) {
        ratio(p, v->tracking_max_m[i], vs->tracking_tol_m);
        ratio(p, v->saturated_s[i], vs->saturation_max_s);
        ratio(p, v->speed_max_mps[i], vlim);
        if (!isnan(a->track_first_s[i]))
            candidate(p, a->track_first_s[i], "rod %d tracking error reaches %.1f mm at t = %.2f s (limit %.1f mm)", i,
                      1e3 * v->tracking_max_m[i], v->tracking_at_s[i], 1e3 * vs->tracking_tol_m);
        if (v->saturated_s[i] > vs->saturation_max_s)
            candidate(p, a->sat_first_s[i], "rod %d at its force limit %.0f N for %.3f s from t = %.2f s (limit %.3f s)",
                      i, sim->robot.F_max, v->saturated_s[i], a->sat_first_s[i], vs->saturation_max_s);
        if (!isnan(a->speed_first_s[i]))
            candidate(p, a->speed_first_s[i], "rod %d moves at %.3f m/s from t = %.2f s (limit %.3f m/s)", i,
                      v->speed_max_mps[i], a->speed_first_s[i], vlim);
    }
}

static void contact_criteria(tldr_sim *sim, verdict_pick *p)
{
    const sim_acc *a = &sim->acc;
    const tldr_sim_verification *v = &sim->ver;
    const tldr_sim_verify_settings *vs = &sim->set.verify;
    ratio(p, v->touchdown_max_mps, vs->touchdown_max_mps);
    ratio(p, a->judged_max_N, vs->spike_factor * v->static_load_N);
    ratio(p, v->liftoff_longest_s, vs->liftoff_max_s);
    ratio(p, v->slip_distance_m, vs->slip_max_m);
    if (a->td_fail_contact >= 0) {
        const int c = a->td_fail_contact, i = (c - 2) / 2;
        candidate(p, a->td_fail_s, "rod %d touches down at %.2f m/s (limit %.2f m/s) at t = %.2f s on the %s, "
                  "contact force peak %.0f N", i, a->td_fail_mps, vs->touchdown_max_mps, a->td_fail_s,
                  (c - 2) % 2 ? "step" : "ground", a->td_fail_peak_N);
    }
    if (!isnan(a->spike_first_s)) {
        char name[32], where[32];
        tldr_plant_contact_name(a->spike_contact, name, sizeof name);
        tldr_plant_contact_name(a->judged_max_contact, where, sizeof where);
        candidate(p, a->spike_first_s, "contact force spike on %s from t = %.2f s, largest %.0f N (%s at t = %.2f s; "
                  "limit %.1f x weight = %.0f N)", name, a->spike_first_s, a->judged_max_N, where, a->judged_max_s,
                  vs->spike_factor, vs->spike_factor * v->static_load_N);
    }
    if (!isnan(a->liftoff_fail_s))
        candidate(p, a->liftoff_fail_s, "shell lifts off its planned support at t = %.2f s for up to %.3f s "
                  "(limit %.3f s; %d lift-offs, %.3f s in all)", a->liftoff_fail_s, v->liftoff_longest_s,
                  vs->liftoff_max_s, v->liftoff_count, v->liftoff_total_s);
    if (!isnan(a->slip_fail_s))
        candidate(p, a->slip_fail_s, "shell slips %.1f mm where the plan rolls, from t = %.2f s (limit %.1f mm)",
                  1e3 * v->slip_distance_m, a->slip_fail_s, 1e3 * vs->slip_max_m);
}

static void goal_criteria(tldr_sim *sim, verdict_pick *p)
{
    const tldr_sim_verification *v = &sim->ver;
    const tldr_sim_verify_settings *vs = &sim->set.verify;
    const double te = v->t_end_s;
    if (sim->task.kind == TLDR_SIM_ROLL) {
        if (sim->task.end_at_rest) {
            ratio(p, fabs(v->theta_error_rad), vs->angle_tol_rad);
            ratio(p, fabs(v->theta_dot_end_radps), vs->rate_tol_radps);
            if (fabs(v->theta_error_rad) > vs->angle_tol_rad)
                candidate(p, te, "final roll angle %.4f rad misses the target %.4f rad by %+.4f rad at t = %.2f s "
                          "(limit %.3f rad)", v->theta_end_rad, v->target_rad, v->theta_error_rad, te, vs->angle_tol_rad);
            else if (fabs(v->theta_dot_end_radps) > vs->rate_tol_radps)
                candidate(p, te, "not at rest: roll rate %.3f rad/s at t = %.2f s (limit %.3f rad/s)",
                          v->theta_dot_end_radps, te, vs->rate_tol_radps);
        } else {
            const double miss = v->target_rad - sim->acc.theta_max_rad;
            ratio(p, fmax(miss, 0.0), vs->angle_tol_rad);
            if (miss > vs->angle_tol_rad)
                candidate(p, te, "roll angle reaches only %.4f rad by t = %.2f s, target %.4f rad (limit %.3f rad)",
                          sim->acc.theta_max_rad, te, v->target_rad, vs->angle_tol_rad);
        }
    } else if (!v->climbed) {
        p->worst = fmax(p->worst, 2.0);
        candidate(p, te, "climb not completed at t = %.2f s: centre of mass at x = %.3f m (goal %.3f m), shell %s",
                  te, v->x_cm_end_m, v->x_cm_goal_m, v->on_top ? "on the top" : "not resting on the top");
    }
}

static double total_energy_at(tldr_sim *sim, const double *y)
{
    double T, V, U = sim->ev.U_stop_J;
    tldr_plant_energy(&sim->plant, y, &T, &V);
    for (int c = 0; c < sim->nc; c++) U += sim->ev.c[c].U_J;
    return T + V + U;
}

void sim_verify_finish(tldr_sim *sim, double t_stop, const double *y, const double *quad, int completed,
                       const char *stop_reason)
{
    sim_acc *a = &sim->acc;
    tldr_sim_verification *v = &sim->ver;
    const tldr_sim_verify_settings *vs = &sim->set.verify;
    const int n = sim->plant.n;
    const double tp = sim->task.t_final_s;
    if (a->lifted) close_liftoff(sim, fmin(t_stop, tp));
    if (a->slipping) close_slip(sim, fmin(t_stop, tp));
    for (int c = 0; c < sim->nc; c++)
        if (a->closed[c]) finish_episode(sim, c);
    v->completed = completed;
    v->t_end_s = t_stop;
    v->theta_end_rad = y[2];
    v->theta_dot_end_radps = y[n + 2];
    v->theta_error_rad = y[2] - sim->task.target_rad;
    tldr_plant_com(&sim->plant, y, &v->x_cm_end_m, NULL);
    /* sim->ev holds the evaluation at the last step, t_stop */
    const tldr_plant_contact *cg = &sim->ev.c[TLDR_PLANT_SHELL_GROUND], *cs = &sim->ev.c[TLDR_PLANT_SHELL_STEP];
    v->on_top = sim->task.kind == TLDR_SIM_CLIMB && cs->N > 0.0 && cg->N == 0.0 && y[0] >= sim->robot.x_e;
    v->climbed = v->on_top && v->x_cm_end_m >= v->x_cm_goal_m;
    v->energy_end_J = total_energy_at(sim, y);
    v->actuator_work_J = quad[0];
    v->contact_dissipation_J = quad[1];
    v->friction_work_J = quad[2];
    v->energy_residual_J = (v->energy_end_J - v->energy0_J) - (quad[0] + quad[1] + quad[2]);
    v->energy_scale_J = a->E_max_dev_J + fabs(quad[0]) + fabs(quad[1]) + fabs(quad[2]) +
                        1e-6 * v->static_load_N * sim->robot.r;
    for (int i = 0; i < sim->plant.K; i++) v->saturated_s[i] = quad[3 + i];
    if (!isfinite(v->ground_N_min)) v->ground_N_min = NAN;
    if (!isfinite(v->edge_N_min)) v->edge_N_min = NAN;
    if (!isfinite(v->plan_ground_N_min)) v->plan_ground_N_min = NAN;
    if (!isfinite(v->plan_edge_N_min)) v->plan_edge_N_min = NAN;

    verdict_pick p = {INFINITY, "", 0.0};
    rod_criteria(sim, &p);
    contact_criteria(sim, &p);
    if (completed) {
        goal_criteria(sim, &p);
        ratio(&p, fabs(v->energy_residual_J), vs->energy_tol * v->energy_scale_J);
        if (fabs(v->energy_residual_J) > vs->energy_tol * v->energy_scale_J)
            candidate(&p, t_stop, "energy balance residual %.3g J is %.2g of the energy scale %.3g J (limit %.2g): "
                      "the integration is not accurate enough (tighten simulate.integrator.rtol)",
                      v->energy_residual_J, fabs(v->energy_residual_J) / v->energy_scale_J, v->energy_scale_J,
                      vs->energy_tol);
    } else {
        p.worst = INFINITY;
        candidate(&p, t_stop, "%s", stop_reason);
    }
    v->worst_ratio = p.worst;
    v->verified = isinf(p.t) && p.t > 0;
    if (v->verified) snprintf(v->verdict, sizeof v->verdict, "verified");
    else snprintf(v->verdict, sizeof v->verdict, "failed: %.*s", (int)(sizeof v->verdict - 9), p.msg);
}
