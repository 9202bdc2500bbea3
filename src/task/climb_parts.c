/* Pieces shared by the climb builders (climb_parts.h). The formulation is described in build_climb.c. */
#include "task/climb_parts.h"

#include <math.h>
#include <stdio.h>

#include "core/constants.h"
#include "model/consistent_impact.h"
#include "model/consistent_statics.h"
#include "task/rod_phase.h"

/* Failure hint: a climb from rest at the edge that did not converge is usually short of force at pivot onset. */
static void climb_hint(const tldr_task *t, tldr_error *err)
{
    if (t->nphases < 1 || t->phase[0].support != TLDR_SUPPORT_EDGE) return; /* rolling to the edge, the rods can be
                                                                                placed on the way */
    const tldr_climb_push q = tldr_climb_static_push(&t->rods, tldr_consistent_edge_phi0(&t->rods));
    if (q.rod < 0) return;
    tldr_error_prefix(err, "(climb: the static force to start the pivot from rest is %.1f N with rod %d, "
                           "max_force %.1f N; tip friction %.2f pushes the sphere along the edge) ",
                      q.force_N, q.rod, t->rods.F_max, t->rods.mu_t);
}

/* Rod tips over the step top are not contacts of the model (its gaps are to the lower ground): a schedule that puts
 * a tip inside the step could not be executed. Sampled at 10 sub-steps of every interval through the interpolant;
 * the deepest intrusion (x > x_e and y < h; depth = min(x - x_e, h - y)) is reported, with a warning above 1 um. */
static tldr_status step_check(const tldr_task *t, const tldr_ocp *ocp, const tldr_solution *s, tldr_findings *out,
                              tldr_error *err)
{
    (void)ocp;
    const tldr_consistent_params *cp = &t->rods;
    double depth = 0, at = NAN;
    int worst_rod = -1;
    double x[2 * (2 + 2 * TLDR_CONSISTENT_MAX_RODS)];
    const int samples = 10;
    for (int p = 0; p < s->nphases; p++) {
        const tldr_phase_solution *ps = &s->phases[p];
        if (ps->nx > (int)(sizeof x / sizeof x[0]))
            return tldr_error_set(err, TLDR_ERR_INVALID, "step check: phase %d has %d states", p, ps->nx);
        for (int k = 0; k < ps->intervals; k++)
            for (int j = 0; j <= samples; j++) {
                const double h = ps->mesh[k + 1] - ps->mesh[k];
                const double tt = ps->t0_s + ps->duration_s * (ps->mesh[k] + h * j / samples);
                tldr_status st = tldr_solution_eval_phase(s, p, tt, x, NULL, err);
                if (st != TLDR_OK) return st;
                for (int i = 0; i < cp->K; i++) {
                    double tx, ty;
                    tldr_consistent_tip(cp, (tldr_support_mode)t->phase[p].support, x, i, &tx, &ty);
                    const double d = fmin(tx - cp->x_e, cp->h - ty);
                    if (d > depth) { depth = d; worst_rod = i; at = tt; }
                }
            }
    }
    tldr_findings_add(out, "step_intrusion", "depth_m", depth);
    tldr_findings_add(out, "step_intrusion", "rod", worst_rod);
    if (worst_rod >= 0) tldr_findings_add(out, "step_intrusion", "at_s", at);
    if (depth > 1e-6)
        tldr_findings_warn(out, "rod %d's tip goes %.3g mm into the step at t = %.4g s: the model has no contact with "
                                "the step's top or face, so this schedule cannot be executed as planned",
                           worst_rod, 1e3 * depth, at);
    return TLDR_OK;
}

/* Rod i's angle from the downward vertical at roll angle theta, in (-pi, pi]; < 0: ahead of the contact point. */
static double rod_zeta(const tldr_consistent_params *cp, double theta_rad, int i)
{
    return remainder(theta_rad + cp->phase + 2.0 * TLDR_PI * i / cp->K, 2.0 * TLDR_PI);
}

static int ahead_and_below(double zeta) { return zeta >= -0.5 * TLDR_PI && zeta <= 0.0; }

void tldr_climb_end_front_rods_flush(const tldr_consistent_params *cp, double theta_end_rad, tldr_phase *ph)
{
    for (int i = 0; i < cp->K; i++)
        if (ahead_and_below(rod_zeta(cp, theta_end_rad, i)))
            ph->xf_hi[tldr_consistent_ix_l(cp->K, i)] = TLDR_CLIMB_END_FLUSH_M;
}

void tldr_climb_pivot_push_start(const tldr_problem *p, const tldr_consistent_params *cp, tldr_phase *ph, int pusher)
{
    if (pusher < 0 || pusher >= cp->K) return;
    const int il = tldr_consistent_iu_lambda(cp->K, pusher);
    ph->u0_hi[il] = fmax(ph->u_lo[il], p->limits.pivot_push_start * cp->M * cp->g);
}

/* The end of a climb held as the sphere rolls on over the top (tldr_climb_end_front_rods_flush says why): the rod
 * ahead of the contact and below the centre that ends farthest out, and how much farther the sphere rolls before
 * its tip meets the top (|zeta| - acos(r / (r + l)); 0 if it is already down). Warns above 1.1 times the flush
 * length: a rod at the scheduled climb's bound within the solver's tolerance is flush. */
static tldr_status end_front_rods_check(const tldr_task *t, const tldr_ocp *ocp, const tldr_solution *s,
                                        tldr_findings *out, tldr_error *err)
{
    (void)ocp;
    (void)err;
    const tldr_consistent_params *cp = &t->rods;
    const tldr_phase_solution *pl = &s->phases[s->nphases - 1];
    const double *xf = pl->x + (size_t)(pl->npoints - 1) * pl->nx;
    int worst = -1;
    double l_worst = 1.1 * TLDR_CLIMB_END_FLUSH_M, zeta_worst = 0;
    for (int i = 0; i < cp->K; i++) {
        const double zeta = rod_zeta(cp, xf[0], i), l = xf[tldr_consistent_ix_l(cp->K, i)];
        if (ahead_and_below(zeta) && l > l_worst) { worst = i; l_worst = l; zeta_worst = zeta; }
    }
    tldr_findings_add(out, "end_front_rod", "rod", worst);
    if (worst < 0) return TLDR_OK;
    const double strike = fmax(0.0, fabs(zeta_worst) - acos(cp->r / (cp->r + l_worst)));
    tldr_findings_add(out, "end_front_rod", "extension_m", l_worst);
    tldr_findings_add(out, "end_front_rod", "strikes_after_rad", strike);
    tldr_findings_warn(out, "rod %d ends %.3g mm out, %.2f rad ahead of the contact: held there as the sphere rolls on "
                            "over the top, its tip meets the top after %.2f rad more", worst, 1e3 * l_worst,
                       -zeta_worst, strike);
    return TLDR_OK;
}

tldr_status tldr_climb_presolve_checks(const tldr_problem *p, const tldr_consistent_params *cp, tldr_error *err)
{
    if (!(cp->l_max > cp->h))
        return tldr_error_set(err, TLDR_ERR_INFEASIBLE,
                              "%s: climb impossible: robot.rods.stroke = %g m must exceed task.step_height = %g m "
                              "(the last push comes from a centre at height radius + step_height)",
                              p->source_path, cp->l_max, cp->h);
    if (p->task.step_distance_m > 0) return TLDR_OK; /* rods can be placed while rolling to the edge */
    const tldr_climb_push q = tldr_climb_static_push(cp, tldr_consistent_edge_phi0(cp));
    const double F_plan = (1.0 - p->limits.force_margin) * cp->F_max, F = q.force_N, zeta = q.zeta_rad;
    const int rod = q.rod;
    if (rod < 0)
        return tldr_error_set(err, TLDR_ERR_INFEASIBLE,
                              "%s: climb impossible from rest at the edge: no rod reaches the ground behind the sphere "
                              "at pivot onset (stroke %g m, %d rods, phase %g rad)",
                              p->source_path, cp->l_max, cp->K, cp->phase);
    if (F > F_plan)
        return tldr_error_set(err, TLDR_ERR_INFEASIBLE,
                              "%s:%d:%d: climb impossible from rest at the edge: starting the pivot needs at least %.1f N "
                              "(rod %d at zeta = %.3f rad, step %.3g m, gravity %.3g m/s^2, tip friction %.2f), but "
                              "robot.rods.max_force is %.1f N (%.1f N for the plan after limits.force_margin %.2g)",
                              p->source_path, p->robot.rods.max_force_loc.line, p->robot.rods.max_force_loc.col, F,
                              rod, zeta, cp->h, cp->g, cp->mu_t, cp->F_max, F_plan, p->limits.force_margin);
    return TLDR_OK;
}

tldr_status tldr_climb_task_setup(tldr_task *t, const tldr_problem *p, const tldr_consistent_params *cp,
                                  tldr_error *err)
{
    if (p->task.step_distance_m > 0 && p->objective != TLDR_OBJ_MIN_TIME)
        return tldr_error_set(err, TLDR_ERR_INPUT,
                              "%s: objective %s with task.step_distance > 0 is not supported yet (the two phases would "
                              "need a shared fixed horizon); use min_time, or start at the edge (step_distance: 0)",
                              p->source_path, tldr_objective_kind_name(p->objective));
    t->has_rods = 1;
    t->rods = *cp;
    t->climb = 1;
    t->margin_m = p->task.margin_m;
    t->failure_hint = climb_hint;
    t->post_solve[t->npost++] = step_check;
    t->post_solve[t->npost++] = end_front_rods_check;
    t->post_solve[t->npost++] = tldr_rod_energy_report;
    t->post_solve[t->npost++] = tldr_rod_idle_tip_report;
    return TLDR_OK;
}

void tldr_climb_start_retracted_at_rest(tldr_phase *ph, int K)
{
    ph->x0_lo[0] = ph->x0_hi[0] = 0.0;
    ph->x0_lo[1] = ph->x0_hi[1] = 0.0;
    for (int i = 0; i < K; i++) {
        int il = tldr_consistent_ix_l(K, i), iv = tldr_consistent_ix_ldot(K, i);
        ph->x0_lo[il] = ph->x0_hi[il] = 0.0;
        ph->x0_lo[iv] = ph->x0_hi[iv] = 0.0;
    }
}

void tldr_climb_start_at_edge_at_rest(const tldr_consistent_params *cp, tldr_phase *ph)
{
    ph->x0_lo[0] = ph->x0_hi[0] = tldr_consistent_edge_theta(cp);
    ph->x0_lo[1] = ph->x0_hi[1] = 0.0;
    for (int i = 0; i < cp->K; i++) {
        const int iv = tldr_consistent_ix_ldot(cp->K, i);
        ph->x0_lo[iv] = ph->x0_hi[iv] = 0.0;
    }
}

tldr_status tldr_climb_edge_support(const tldr_problem *p, const tldr_consistent_params *cp, tldr_phase *ph,
                                    const tldr_model *m, int last, tldr_error *err)
{
    const double theta_e = tldr_consistent_edge_theta(cp), phi0 = tldr_consistent_edge_phi0(cp);
    const double Mg = cp->M * cp->g;
    tldr_rod_step_guard_bounds(cp, ph, m);
    ph->x_lo[0] = theta_e;        /* phi <= phi0: otherwise the sphere is back on the lower ground */
    ph->x_hi[0] = theta_e + phi0; /* phi >= 0: at phi = 0 the sphere lands on the top */
    ph->x_scale[0] = fmax(theta_e + phi0, 1.0);
    const int rn = tldr_task_out(m, "R_n", 0), em = tldr_task_out(m, "edge_cone_m", 0);
    const int ep = tldr_task_out(m, "edge_cone_p", 0), sc = tldr_task_out(m, "sphere_clear", 0);
    const int xc = tldr_task_out(m, "x_cm", 0);
    if (rn < 0 || em < 0 || ep < 0 || sc < 0 || xc < 0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "climb: the edge model lacks R_n, edge cones, sphere_clear or x_cm");
    ph->c_lo[em] = ph->c_lo[ep] = 0.0; /* the cones carry limits.friction_margin (rod_phase.h) */
    ph->c_backoff[em] = ph->c_backoff[ep] = TLDR_EDGE_CONE_BACKOFF * Mg;
    ph->c_lo[rn] = p->limits.min_edge_force * Mg; /* the edge carries the sphere, with a margin */
    ph->c_scale[rn] = ph->c_scale[em] = ph->c_scale[ep] = Mg;
    ph->c_lo[sc] = 0.0;
    ph->c_scale[sc] = cp->r;
    ph->c_scale[xc] = cp->r;
    if (last) {
        ph->xf_lo[0] = ph->xf_hi[0] = theta_e + phi0; /* phi = 0: on the top */
        ph->xf_lo[1] = 0.0;                           /* still moving forward (or at rest) */
        ph->cf_lo[xc] = cp->x_e + p->task.margin_m;
    }
    return TLDR_OK;
}

tldr_status tldr_climb_link_edge(tldr_task *t, const tldr_problem *p, const tldr_consistent_params *cp, int phase,
                                 tldr_error *err)
{
    if (p->task.arrive_at_rest) return tldr_ocp_link_all(t->spec, phase, err);
    tldr_model made;
    tldr_status st = tldr_consistent_impact_map_create(&made, cp, err);
    if (st != TLDR_OK) return st;
    const tldr_model *jump = tldr_task_keep(t, &made, err);
    if (!jump) return err ? err->code : TLDR_ERR_INVALID;
    if ((st = tldr_ocp_link_map(t->spec, phase, jump, err)) != TLDR_OK) return st;
    t->phase[phase].entry = "edge impact";
    return TLDR_OK;
}
