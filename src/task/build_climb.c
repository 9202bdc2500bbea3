/* Task `climb`: the sphere rolls to a step (mode R, only if task.step_distance > 0), then pivots on its edge
 * (mode E) until its centre of mass is task.margin beyond the edge, after which gravity tips it onto the top.
 *
 * Phases and what joins them:
 *   R (optional): from rest at theta = 0, rods retracted, to theta_e (the roll angle at which the sphere touches the
 *      edge). Meeting the edge with speed is an inelastic no-slip impact: angular momentum about the edge is
 *      conserved (model.md §4.4, src/model/consistent_impact.h), a jump map from R's last state to E's first;
 *      with task.arrive_at_rest the sphere must arrive at rest and the states are continuous instead.
 *   E: pivot angle phi = phi0 - (theta - theta_e) from phi0 down to >= 0 (phi = 0: the sphere touches the top);
 *      the sphere must stay off the lower ground (sphere_clear >= 0), the edge must push (R_n >= min_edge_force
 *      M g) within its friction cone (|R_t| <= (1 - friction_margin) mu_E R_n); rods push on the LOWER ground behind the step only (gap_i is measured to
 *      y = 0; a forward rod reaching over the step top is not modelled and must be checked in the motion plot).
 *   End: phi = 0 (the sphere lands on the top: climbed), theta_dot >= 0, and x_cm >= x_e + margin. Ending
 *      earlier (phi > 0) with the CoM beyond the edge is impossible with light rods: the rods' mass shift is
 *      m_r sum rho_i sin zeta_i / m_tot, a few mm, against r sin phi (model.md §4.4).
 * Contact sequencing, tip friction and limits are those of the roll (rod_phase.c). After a solve the tips are
 * checked against the step between the points (step_check).
 *
 * Pre-solve physics checks turn hopeless climbs into clear messages (exit 1):
 *   - stroke > step height: the last push, as phi -> 0, comes from a centre at height r + h (model.md §4.4);
 *   - the static force needed at pivot onset: from rest, the rods' push must balance the weight's moment about the
 *     edge, M g r sin(phi0), through lambda = m_tot g r sin phi0 / (r sin phi0 + (h + r cos phi0) tan zeta - mu_t h)
 *     and F = lambda (cos zeta + mu_t sin zeta) for a massless rod at zeta (model.md §4.4, tip friction included);
 *     the best rod that reaches the ground must need F <= max_force. */
#include <math.h>
#include <stdio.h>

#include "core/constants.h"
#include "model/consistent_impact.h"
#include "model/consistent_statics.h"
#include "task/rod_phase.h"


/* Failure hint: a climb from rest at the edge that did not converge is usually short of force at pivot onset. */
static void climb_hint(const tldr_task *t, tldr_error *err)
{
    if (t->nphases != 1) return; /* rolling to the edge, the rods can be placed on the way */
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

static tldr_status presolve_checks(const tldr_problem *p, const tldr_consistent_params *cp, double theta_e,
                                   tldr_error *err)
{
    if (!(cp->l_max > cp->h))
        return tldr_error_set(err, TLDR_ERR_INFEASIBLE,
                              "%s: climb impossible: robot.rods.stroke = %g m must exceed task.step_height = %g m "
                              "(the last push comes from a centre at height radius + step_height)",
                              p->source_path, cp->l_max, cp->h);
    if (p->task.step_distance_m > 0) return TLDR_OK; /* rods can be placed while rolling to the edge */
    (void)theta_e;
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

static void rods_start_retracted_at_rest(tldr_phase *ph, int K)
{
    ph->x0_lo[1] = ph->x0_hi[1] = 0.0;
    for (int i = 0; i < K; i++) {
        int il = tldr_consistent_ix_l(K, i), iv = tldr_consistent_ix_ldot(K, i);
        ph->x0_lo[il] = ph->x0_hi[il] = 0.0;
        ph->x0_lo[iv] = ph->x0_hi[iv] = 0.0;
    }
}

tldr_status tldr_build_climb(tldr_task *t, const tldr_problem *p, tldr_error *err)
{
    tldr_consistent_params cp;
    tldr_rod_params_of(p, &cp);
    const double theta_e = tldr_consistent_edge_theta(&cp), phi0 = tldr_consistent_edge_phi0(&cp);
    tldr_status st = presolve_checks(p, &cp, theta_e, err);
    if (st != TLDR_OK) return st;
    t->has_rods = 1;
    t->rods = cp;
    t->climb = 1;
    t->margin_m = p->task.margin_m;
    t->failure_hint = climb_hint;
    t->initial_guess = tldr_climb_guess;
    t->post_solve[t->npost++] = step_check;
    t->post_solve[t->npost++] = tldr_rod_energy_report;
    t->post_solve[t->npost++] = tldr_rod_idle_tip_report;
    const int K = cp.K, rolls = p->task.step_distance_m > 0;
    if (rolls && p->objective != TLDR_OBJ_MIN_TIME)
        return tldr_error_set(err, TLDR_ERR_INPUT,
                              "%s: objective %s with task.step_distance > 0 is not supported yet (the two phases would "
                              "need a shared fixed horizon); use min_time, or start at the edge (step_distance: 0)",
                              p->source_path, tldr_objective_kind_name(p->objective));
    const double Mg = cp.M * cp.g;
    int phase = 0;

    if (rolls) { /* phase R: roll to the edge */
        const tldr_model *m;
        if ((st = tldr_rod_model_stack(t, p, &cp, TLDR_SUPPORT_ROLL, 1, &m, err)) != TLDR_OK)
            return tldr_error_prefix(err, "%s: robot.rods: ", p->source_path);
        tldr_phase *ph;
        st = tldr_task_add_phase(t, m, "roll to the edge", TLDR_SUPPORT_ROLL, p->transcription.intervals, &ph, err);
        if (st != TLDR_OK) return st;
        if ((st = tldr_rod_phase_constraints(p, &cp, TLDR_SUPPORT_ROLL, t, phase, ph, m, err)) != TLDR_OK) return st;
        tldr_rod_step_guard_bounds(&cp, ph, m);
        ph->x0_lo[0] = ph->x0_hi[0] = 0.0;
        rods_start_retracted_at_rest(ph, K);
        ph->xf_lo[0] = ph->xf_hi[0] = theta_e;
        ph->xf_lo[1] = 0.0; /* rolling forward (or at rest) into the edge */
        if (p->task.arrive_at_rest) ph->xf_hi[1] = 0.0;
        ph->x_scale[0] = fmax(theta_e, 1.0);
        tldr_rod_sphere_support(p, &cp, ph, m);
        ph->duration_guess_s = 5.0;
        ph->x_guess0[0] = 0.0;
        ph->x_guessf[0] = theta_e;
        ph->x_guess0[1] = ph->x_guessf[1] = theta_e / 5.0;
        phase++;
    }

    /* phase E: pivot on the edge */
    const tldr_model *mdl;
    if ((st = tldr_rod_model_stack(t, p, &cp, TLDR_SUPPORT_EDGE, 1, &mdl, err)) != TLDR_OK)
        return tldr_error_prefix(err, "%s: robot.rods: ", p->source_path);
    tldr_phase *ph;
    st = tldr_task_add_phase(t, mdl, "pivot on the edge", TLDR_SUPPORT_EDGE, p->transcription.intervals, &ph, err);
    if (st != TLDR_OK) return st;
    if ((st = tldr_rod_phase_constraints(p, &cp, TLDR_SUPPORT_EDGE, t, phase, ph, mdl, err)) != TLDR_OK) return st;
    tldr_rod_step_guard_bounds(&cp, ph, mdl);
    if (p->limits.pivot_land_first &&
        (st = tldr_rod_neighbour_contacts(&cp, t, phase, ph, mdl, TLDR_NEIGHBOUR_BEFORE, err)) != TLDR_OK)
        return st;
    ph->x_lo[0] = theta_e;        /* phi <= phi0: otherwise the sphere is back on the lower ground */
    ph->x_hi[0] = theta_e + phi0; /* phi >= 0: at phi = 0 the sphere lands on the top */
    ph->x_scale[0] = fmax(theta_e + phi0, 1.0);
    if (rolls && p->task.arrive_at_rest) {
        if ((st = tldr_ocp_link_all(t->spec, phase, err)) != TLDR_OK) return st;
    } else if (rolls) {
        tldr_model made;
        if ((st = tldr_consistent_impact_map_create(&made, &cp, err)) != TLDR_OK) return st;
        const tldr_model *jump = tldr_task_keep(t, &made, err);
        if (!jump) return err ? err->code : TLDR_ERR_INVALID;
        if ((st = tldr_ocp_link_map(t->spec, phase, jump, err)) != TLDR_OK) return st;
        t->phase[phase].entry = "edge impact";
    } else {
        /* from rest at the edge: the sphere at rest, the rods at rest wherever the plan sets them. A rod must
         * already bear on the ground when the pivot starts: nothing else holds the sphere against its weight's
         * moment about the edge (the lower ground is left at once), and a retracted rod is centimetres off it.
         * The robot sets its rods while it still rests on the lower ground, before the plan's t = 0. */
        ph->x0_lo[0] = ph->x0_hi[0] = theta_e;
        ph->x0_lo[1] = ph->x0_hi[1] = 0.0;
        for (int i = 0; i < K; i++) {
            const int iv = tldr_consistent_ix_ldot(K, i);
            ph->x0_lo[iv] = ph->x0_hi[iv] = 0.0;
        }
    }
    ph->xf_lo[0] = ph->xf_hi[0] = theta_e + phi0; /* phi = 0: on the top */
    ph->xf_lo[1] = 0.0;                           /* still moving forward (or at rest) */
    int rn = tldr_task_out(mdl, "R_n", 0), em = tldr_task_out(mdl, "edge_cone_m", 0), ep = tldr_task_out(mdl, "edge_cone_p", 0);
    int sc = tldr_task_out(mdl, "sphere_clear", 0), xc = tldr_task_out(mdl, "x_cm", 0);
    if (rn < 0 || em < 0 || ep < 0 || sc < 0 || xc < 0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "climb: the edge model lacks R_n, edge cones, sphere_clear or x_cm");
    ph->c_lo[em] = ph->c_lo[ep] = 0.0; /* the cones carry limits.friction_margin (rod_phase.h) */
    ph->c_lo[rn] = p->limits.min_edge_force * Mg; /* the edge carries the sphere, with a margin */
    ph->c_scale[rn] = ph->c_scale[em] = ph->c_scale[ep] = Mg;
    ph->c_lo[sc] = 0.0;
    ph->c_scale[sc] = cp.r;
    ph->cf_lo[xc] = cp.x_e + p->task.margin_m;
    ph->c_scale[xc] = cp.r;
    ph->duration_guess_s = 5.0;
    ph->x_guess0[0] = theta_e;
    ph->x_guessf[0] = theta_e + phi0;
    ph->x_guess0[1] = ph->x_guessf[1] = phi0 / 5.0;
    tldr_task_set_ladder(t, p->contact.eps_start, p->contact.eps_final);
    return TLDR_OK;
}
