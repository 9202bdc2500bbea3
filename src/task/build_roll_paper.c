/* Task `roll` with the paper-faithful model (src/model/paper_model.h), printed or corrected: a comparison roll that
 * uses the paper's (Zevering et al., 2024) equations, errata and all (docs/models.md "Paper-faithful model for the optimiser").
 *
 * As in the consistent rod roll (build_roll_rods.c) the optimiser decides which rod pushes when:
 *   F_i >= 0, gap_i >= 0, F_i gap_i <= eps m g r_m                (relaxed complementarity, homotopy on eps)
 *   0 <= F_i <= max_force, 0 <= l_i <= stroke, |ldot_i| <= max_speed, |ldd_i| <= max_accel,
 *   a_v_raw = sum cos(zeta_i) F_i / m - g <= 0                     (no lift-off, without the a_v smoothing).
 * Here F_i is the paper's F_p: a push that acts only while the tip touches the ground (gap_i = 0), which replaces
 * the paper's kinematic tie l = r_m/cos(zeta) - r_m. The paper has no normal/tangential contact forces, so there
 * are no friction cones: the grip fractions mu_rs, mu_sPole (world.friction.sphere/tip) enter the equations.
 * x and theta are independent double integrators in the paper, so the target is a roll angle and x is free;
 * end_at_rest stops both (theta_dot = x_dot = 0) and the rods. */
#include "task/builder.h"

#include <math.h>
#include <stdio.h>

#include "model/paper_model.h"

static int out_index(const tldr_model *m, const char *fmt, int i)
{
    char name[64];
    snprintf(name, sizeof name, fmt, i);
    return tldr_model_find(m, TLDR_VAR_OUTPUT, name);
}

/* The paper defines mu_rs and mu_sPole as fractions of grip, so values outside [0, 1] have no meaning there. */
static tldr_status grip_fraction(const tldr_problem *p, const char *key, const char *symbol, double v, tldr_error *err)
{
    if (!(v >= 0.0 && v <= 1.0))
        return tldr_error_set(err, TLDR_ERR_INPUT,
                              "%s: %s = %g is outside [0, 1]: model %s reads it as the paper's grip fraction %s",
                              p->source_path, key, v, tldr_model_kind_name(p->model), symbol);
    return TLDR_OK;
}

static tldr_status paper_params_of(const tldr_problem *p, tldr_paper_model_params *pp, tldr_error *err)
{
    tldr_status st;
    if ((st = grip_fraction(p, "world.friction.sphere", "mu_rs", p->world.friction.sphere, err)) != TLDR_OK) return st;
    if ((st = grip_fraction(p, "world.friction.tip", "mu_sPole", p->world.friction.tip, err)) != TLDR_OK) return st;
    if (p->robot.rods.count > TLDR_PAPER_MODEL_MAX_RODS)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: robot.rods.count = %d: model %s takes at most %d rods",
                              p->source_path, p->robot.rods.count, tldr_model_kind_name(p->model),
                              TLDR_PAPER_MODEL_MAX_RODS);
    tldr_paper_model_params_default(pp);
    pp->r_m = p->robot.radius_m;
    pp->m = p->robot.mass_kg;
    pp->I = p->robot.inertia_kgm2;
    pp->g = p->world.gravity_mps2;
    pp->K = p->robot.rods.count;
    pp->phase = p->robot.rods.phase_rad;
    pp->m_lever = p->robot.rods.moving_mass_kg;
    pp->rho0 = p->robot.rods.mass_radius_m;
    pp->mu_rs = p->world.friction.sphere;
    pp->mu_spole = p->world.friction.tip;
    if (pp->g > 0) pp->delta_av = 1e-3 * pp->g; /* only the a_v output uses it; the OCP bounds a_v_raw */
    pp->variant = p->model == TLDR_MODEL_PAPER ? TLDR_PAPER_PRINTED : TLDR_PAPER_CORRECTED;
    return TLDR_OK;
}

/* Bounds and scales of states and controls. */
static void set_variables(const tldr_problem *p, const tldr_paper_model_params *pp, double target, tldr_phase *ph)
{
    const int K = pp->K;
    const double r = pp->r_m, mg = pp->m * pp->g;
    const double l_max = p->robot.rods.stroke_m, v_max = p->robot.rods.max_speed_mps;
    for (int k = 0; k < 4; k++) ph->x0_lo[k] = ph->x0_hi[k] = 0.0; /* theta, theta_dot, x, x_dot: at rest */
    ph->xf_lo[0] = ph->xf_hi[0] = target;
    if (p->task.end_at_rest) {
        ph->xf_lo[1] = ph->xf_hi[1] = 0.0;
        /* In the corrected variant with full grip (mu_rs = 1) every rod term has a_h = r_m omega_dot, so the
         * (linear) collocation defects give x_dot = r_m theta_dot at every point: x_dot(T) = 0 then follows from
         * theta_dot(T) = 0, and imposing it as well makes the constraint Jacobian rank-deficient, which costs Ipopt
         * hundreds of iterations (measured on problems/paper-push.yaml: 762 instead of 333). */
        const int implied = pp->variant == TLDR_PAPER_CORRECTED && pp->mu_rs == 1.0;
        if (!implied) ph->xf_lo[3] = ph->xf_hi[3] = 0.0;
    }
    ph->x_scale[0] = fmax(target, 1.0);
    ph->x_scale[1] = 1.0;
    ph->x_scale[2] = r * fmax(target, 1.0);
    ph->x_scale[3] = r;
    const double a_ref = v_max * v_max / l_max; /* rod acceleration scale, as in task_roll_rods.c */
    for (int i = 0; i < K; i++) {
        const int il = tldr_paper_model_ix_l(K, i), iv = tldr_paper_model_ix_ldot(K, i);
        ph->x_lo[il] = 0.0;
        ph->x_hi[il] = l_max;
        ph->x_lo[iv] = -v_max;
        ph->x_hi[iv] = v_max;
        ph->x_scale[il] = l_max;
        ph->x_scale[iv] = v_max;
        ph->x0_lo[il] = ph->x0_hi[il] = 0.0; /* start retracted and at rest */
        ph->x0_lo[iv] = ph->x0_hi[iv] = 0.0;
        if (p->task.end_at_rest) ph->xf_lo[iv] = ph->xf_hi[iv] = 0.0;
        const int ia = tldr_paper_model_iu_ldd(K, i), iF = tldr_paper_model_iu_F(K, i);
        ph->u_lo[ia] = -p->robot.rods.max_accel_mps2;
        ph->u_hi[ia] = p->robot.rods.max_accel_mps2;
        ph->u_scale[ia] = a_ref;
        ph->u_lo[iF] = 0.0; /* the paper's F_p only pushes */
        ph->u_hi[iF] = p->task.leverage_only ? 0.0 : p->robot.rods.max_force_N;
        ph->u_scale[iF] = mg;
        ph->u_guess[iF] = 0.0;
    }
}

/* Path outputs: gaps, relaxed complementarity, no lift-off. */
static tldr_status set_outputs(const tldr_problem *p, const tldr_paper_model_params *pp, tldr_task *t,
                               const tldr_model *m, tldr_phase *ph, tldr_error *err)
{
    const double r = pp->r_m, mg = pp->m * pp->g;
    for (int i = 0; i < pp->K; i++) {
        const int g = out_index(m, "gap_%d", i), fg = out_index(m, "Fgap_%d", i);
        if (g < 0 || fg < 0)
            return tldr_error_set(err, TLDR_ERR_INVALID, "task roll (paper): model %s lacks gap_%d/Fgap_%d",
                                  m->ops->name, i, i);
        ph->c_lo[g] = 0.0;
        ph->c_scale[g] = r;
        if (!p->task.leverage_only) {
            ph->c_hi[fg] = 1.0; /* replaced by eps m g r at each homotopy step */
            ph->c_scale[fg] = mg * r;
            tldr_status st = tldr_task_add_relaxed(t, 0, fg, mg * r, err);
            if (st != TLDR_OK) return st;
        }
    }
    const int av = tldr_model_find(m, TLDR_VAR_OUTPUT, "a_v_raw");
    if (av < 0) return tldr_error_set(err, TLDR_ERR_INVALID, "task roll (paper): model %s lacks a_v_raw", m->ops->name);
    if (!p->task.leverage_only) { /* with F = 0 it is -g: nothing to bound */
        ph->c_hi[av] = 0.0;
        ph->c_scale[av] = pp->g > 0 ? pp->g : 1.0;
    }
    return TLDR_OK;
}

tldr_status tldr_build_roll_paper(tldr_task *t, const tldr_problem *p, tldr_error *err)
{
    tldr_paper_model_params pp;
    tldr_status st = paper_params_of(p, &pp, err);
    if (st != TLDR_OK) return st;
    tldr_model made;
    if ((st = tldr_paper_model_create(&made, &pp, err)) != TLDR_OK)
        return tldr_error_prefix(err, "%s: robot.rods: ", p->source_path);
    const tldr_model *m = tldr_task_keep(t, &made, err);
    if (!m) return err ? err->code : TLDR_ERR_INVALID;
    const int K = pp.K;

    tldr_phase *ph;
    if ((st = tldr_task_add_phase(t, m, "roll", -1, p->transcription.intervals, &ph, err)) != TLDR_OK) return st;
    const double r = pp.r_m;
    const double target = p->task.target_roll_given ? p->task.target_roll_rad : p->task.distance_m / r;
    t->target_roll_rad = target;
    set_variables(p, &pp, target, ph);
    if ((st = set_outputs(p, &pp, t, m, ph, err)) != TLDR_OK) return st;

    /* what the objectives weight: the pushes F_p (effort) and the rod accelerations (the regulariser) */
    const double a_ref = p->robot.rods.max_speed_mps * p->robot.rods.max_speed_mps / p->robot.rods.stroke_m;
    for (int i = 0; i < K && st == TLDR_OK; i++) {
        st = tldr_task_add_role(t, 0, TLDR_ROLE_ACTUATOR_FORCE, TLDR_VAR_CONTROL, tldr_paper_model_iu_F(K, i),
                                p->robot.rods.max_force_N, err);
        if (st == TLDR_OK)
            st = tldr_task_add_role(t, 0, TLDR_ROLE_SMOOTHED, TLDR_VAR_CONTROL, tldr_paper_model_iu_ldd(K, i), a_ref,
                                    err);
    }
    if (st != TLDR_OK) return st;
    ph->duration_guess_s = fmin(10.0, p->horizon_s); /* for a free final time */
    ph->duration_scale_s = 10.0;

    /* initial guess: a steady roll (theta linear, x following it as if rolling) */
    const double T0 = tldr_task_expected_duration(t, ph->duration_guess_s);
    ph->x_guess0[0] = 0.0;
    ph->x_guessf[0] = target;
    ph->x_guess0[1] = ph->x_guessf[1] = target / T0;
    ph->x_guess0[2] = 0.0;
    ph->x_guessf[2] = r * target;
    ph->x_guess0[3] = ph->x_guessf[3] = r * target / T0;
    tldr_task_set_ladder(t, p->contact.eps_start, p->contact.eps_final);
    return TLDR_OK;
}
