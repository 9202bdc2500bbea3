/* Task `roll` with the consistent rod model (mode R: rolling without slip), contact-implicit sequencing.
 *
 * Every rod may touch the ground; which one pushes when is decided by the optimiser through
 *   lambda_i >= 0, gap_i >= 0, lambda_i gap_i <= eps M g r                 (relaxed complementarity, homotopy on eps)
 *   lambda_i(q) gap_i(q +- 1) <= eps M g r                                 (the same with the neighbouring points)
 *   T_i = mu_t lambda_i, lambda_i vt_i <= eps M g v_max                    (tip friction, see below)
 *   |F_i| <= max_force, 0 <= l_i <= stroke, |ldot_i| <= max_speed, |ldd_i| <= max_accel, N_s >= 0,
 *   |T_s| <= mu_s N_s.
 * Tip friction: a tip in contact either sticks (vt = 0) or, while its rod extends, slides backward (vt < 0), when
 * Coulomb friction on the robot is forward, T_i = +mu_t lambda_i (model.md §4.5: exact in the pushing quadrant).
 * The product constraint lambda_i vt_i <= 0 forbids pushing while the tip slides forward, where that law would be
 * wrong; at a sticking tip it takes the cone's edge value (conservative).
 * The physics is the consistent model's implicit form (accelerations are controls, the equation of motion an
 * equality path constraint): its Hessian is block-sparse per rod, which keeps the sparse KKT factorisation cheap.
 * Leverage-only rolls fix lambda_i = T_i = 0: no rod pushes on the ground (a retracted rod passing under the
 * centre still touches it with gap 0 — its tip is flush with the shell, which is what rolls on the ground). */
#include <math.h>
#include <stdio.h>

#include "core/constants.h"
#include "task/rod_phase.h"

/* Rods can push on flat ground only while zeta_i is in (0, zeta_max), zeta_max = acos(r / (r + stroke)); K rods
 * cover K zeta_max of the circle. With less than 2 pi there are gaps where no rod can push: the roll then relies on
 * momentum or leverage there (model.md §3b). A warning, not an error: such rolls are often still feasible. */
static void push_window_warning(const tldr_consistent_params *cp, tldr_task *t)
{
    const double zmax = acos(cp->r / (cp->r + cp->l_max));
    const int need = (int)ceil(TLDR_TWO_PI / zmax - 1e-12);
    if (cp->K >= need) return;
    tldr_task_warn(t, "push windows leave gaps: %d rods with a %.3g m stroke can push over %.0f%% of a revolution "
                      "(zeta_max = %.4f rad each); continuous pushing needs %d rods, so this roll relies on momentum "
                      "or leverage between windows",
                   cp->K, cp->l_max, 100.0 * cp->K * zmax / TLDR_TWO_PI, zmax, need);
}

tldr_status tldr_build_roll_rods(tldr_task *t, const tldr_problem *p, tldr_error *err)
{
    tldr_consistent_params cp;
    tldr_rod_params_of(p, &cp);
    const tldr_model *m;
    tldr_status st = tldr_rod_model_stack(t, p, &cp, TLDR_SUPPORT_ROLL, 0, &m, err);
    if (st != TLDR_OK) return tldr_error_prefix(err, "%s: robot.rods: ", p->source_path);
    t->has_rods = 1;
    t->rods = cp;
    t->post_solve[t->npost++] = tldr_rod_energy_report;
    t->post_solve[t->npost++] = tldr_rod_idle_tip_report;
    const int K = cp.K;
    const double target = p->task.target_roll_given ? p->task.target_roll_rad : p->task.distance_m / cp.r;
    const int stance = p->task.end_at_rest && !p->task.leverage_only;
    int sides = 0;
    if (stance && (st = tldr_rod_rest_stance(t, &cp, target, &m, &sides, err)) != TLDR_OK) return st;
    if (p->task.end_at_rest && (st = tldr_rod_rest_equilibrium(t, &cp, &m, err)) != TLDR_OK) return st;
    tldr_phase *ph;
    if ((st = tldr_task_add_phase(t, m, "roll", TLDR_SUPPORT_ROLL, p->transcription.intervals, &ph, err)) != TLDR_OK)
        return st;
    if ((st = tldr_rod_phase_constraints(p, &cp, TLDR_SUPPORT_ROLL, t, 0, ph, m, err)) != TLDR_OK) return st;
    if (!p->task.leverage_only && (st = tldr_rod_neighbour_contacts(&cp, t, 0, ph, m, TLDR_NEIGHBOUR_BOTH, err)) != TLDR_OK) return st;
    t->target_roll_rad = target;

    /* from rest, rods retracted, to the target roll (at rest if asked) */
    ph->x0_lo[0] = ph->x0_hi[0] = 0.0;
    ph->x0_lo[1] = ph->x0_hi[1] = 0.0;
    ph->xf_lo[0] = ph->xf_hi[0] = target;
    if (p->task.end_at_rest) ph->xf_lo[1] = ph->xf_hi[1] = 0.0;
    ph->x_scale[0] = fmax(target, 1.0);
    for (int i = 0; i < K; i++) {
        int il = tldr_consistent_ix_l(K, i), iv = tldr_consistent_ix_ldot(K, i);
        ph->x0_lo[il] = ph->x0_hi[il] = 0.0;
        ph->x0_lo[iv] = ph->x0_hi[iv] = 0.0;
        if (p->task.end_at_rest) ph->xf_lo[iv] = ph->xf_hi[iv] = 0.0;
    }
    tldr_rod_sphere_support(p, &cp, ph, m);
    if (stance) tldr_rod_rest_stance_bounds(p, &cp, ph, m, sides);
    if (p->task.end_at_rest) tldr_rod_rest_equilibrium_bounds(&cp, ph, m);
    ph->duration_guess_s = fmin(10.0, p->horizon_s); /* for a free final time */
    /* initial guess: a steady roll */
    const double T0 = tldr_task_expected_duration(t, ph->duration_guess_s);
    ph->x_guess0[0] = 0.0;
    ph->x_guessf[0] = target;
    ph->x_guess0[1] = ph->x_guessf[1] = target / T0;
    tldr_task_set_ladder(t, p->contact.eps_start, p->contact.eps_final);
    if (!p->task.leverage_only) push_window_warning(&cp, t);
    return TLDR_OK;
}
