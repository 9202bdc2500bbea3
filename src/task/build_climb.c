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

#include "task/climb_parts.h"
#include "task/rod_phase.h"


tldr_status tldr_build_climb(tldr_task *t, const tldr_problem *p, tldr_error *err)
{
    tldr_consistent_params cp;
    tldr_rod_params_of(p, &cp);
    const double theta_e = tldr_consistent_edge_theta(&cp), phi0 = tldr_consistent_edge_phi0(&cp);
    tldr_status st = tldr_climb_presolve_checks(p, &cp, err);
    if (st != TLDR_OK) return st;
    if ((st = tldr_climb_task_setup(t, p, &cp, err)) != TLDR_OK) return st;
    t->initial_guess = tldr_climb_guess;
    const int rolls = p->task.step_distance_m > 0;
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
        tldr_climb_start_retracted_at_rest(ph, cp.K);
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
    if (p->limits.pivot_land_first &&
        (st = tldr_rod_neighbour_contacts(&cp, t, phase, ph, mdl, TLDR_NEIGHBOUR_BEFORE, err)) != TLDR_OK)
        return st;
    if ((st = tldr_climb_edge_support(p, &cp, ph, mdl, 1, err)) != TLDR_OK) return st;
    if (rolls) {
        if ((st = tldr_climb_link_edge(t, p, &cp, phase, err)) != TLDR_OK) return st;
    } else {
        /* A rod must already bear on the ground when the pivot starts: nothing else holds the sphere against its
         * weight's moment about the edge (the lower ground is left at once), and a retracted rod is centimetres
         * off it. */
        tldr_climb_start_at_edge_at_rest(&cp, ph);
    }
    ph->duration_guess_s = 5.0;
    ph->x_guess0[0] = theta_e;
    ph->x_guessf[0] = theta_e + phi0;
    ph->x_guess0[1] = ph->x_guessf[1] = phi0 / 5.0;
    tldr_task_set_ladder(t, p->contact.eps_start, p->contact.eps_final);
    return TLDR_OK;
}
