/* Task `roll` with the consistent rod model (mode R: rolling without slip), contact-implicit sequencing.
 *
 * Every rod may touch the ground; which one pushes when is decided by the optimiser through
 *   lambda_i >= 0, gap_i >= 0, lambda_i gap_i <= eps M g r                 (relaxed complementarity, homotopy on eps)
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
#include "app/task.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/consistent.h"
#include "model/consistent_implicit.h"
#include "model/product_outputs.h"


static int out_index(const tldr_model *m, const char *fmt, int i)
{
    char name[64];
    snprintf(name, sizeof name, fmt, i);
    return tldr_model_find(m, TLDR_VAR_OUTPUT, name);
}

static void consistent_params_of(const tldr_problem *p, tldr_consistent_params *cp)
{
    tldr_consistent_params_default(cp);
    cp->r = p->robot.radius_m;
    cp->M = p->robot.mass_kg;
    cp->I0 = p->robot.inertia_kgm2;
    cp->g = p->world.gravity_mps2;
    cp->K = p->robot.rods.count;
    cp->phase = p->robot.rods.phase_rad;
    cp->m_r = p->robot.rods.moving_mass_kg;
    cp->rho0 = p->robot.rods.mass_radius_m;
    cp->l_max = p->robot.rods.stroke_m;
    cp->v_max = p->robot.rods.max_speed_mps;
    cp->F_max = p->robot.rods.max_force_N;
    cp->mu_s = p->world.friction.sphere;
    cp->mu_t = p->world.friction.tip;
}

tldr_status tldr_task_roll_rods(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err)
{
    tldr_consistent_params cp;
    consistent_params_of(p, &cp);
    tldr_status st = tldr_consistent_implicit_create(&rep->physics, &cp, TLDR_SUPPORT_ROLL, err);
    if (st != TLDR_OK) return tldr_error_prefix(err, "%s: robot.rods: ", p->source_path);
    rep->has_rods = 1;
    rep->rods = cp;
    const int K = cp.K;
    const tldr_model *phy = &rep->physics;

    /* products lambda_i * vt_i (tip may push only while sticking or sliding backward) */
    tldr_product_def defs[TLDR_CONSISTENT_MAX_RODS];
    for (int i = 0; i < K; i++) {
        defs[i] = (tldr_product_def){{TLDR_VAR_CONTROL, tldr_consistent_iu_lambda(K, i)},
                                     {TLDR_VAR_OUTPUT, out_index(phy, "vt_%d", i)}, "", "W"};
        snprintf(defs[i].name, sizeof defs[i].name, "lam_vt_%d", i);
    }
    if ((st = tldr_product_model_create(&rep->model, phy, defs, K, err)) != TLDR_OK) return st;
    const tldr_model *m = &rep->model;

    tldr_phase *ph;
    if ((st = tldr_ocp_add_phase(rep->ocp, m, p->transcription.intervals, &ph, err)) != TLDR_OK) return st;
    const double r = cp.r, Mg = cp.M * cp.g;
    const double target = p->task.target_roll_given ? p->task.target_roll_rad : p->task.distance_m / r;

    /* states: theta, theta_dot, l_i, ldot_i */
    ph->x0_lo[0] = ph->x0_hi[0] = 0.0;
    ph->x0_lo[1] = ph->x0_hi[1] = 0.0;
    ph->xf_lo[0] = ph->xf_hi[0] = target;
    if (p->task.end_at_rest) ph->xf_lo[1] = ph->xf_hi[1] = 0.0;
    ph->x_scale[0] = fmax(target, 1.0);
    ph->x_scale[1] = 1.0;
    for (int i = 0; i < K; i++) {
        int il = tldr_consistent_ix_l(K, i), iv = tldr_consistent_ix_ldot(K, i);
        ph->x_lo[il] = 0.0;
        ph->x_hi[il] = cp.l_max;
        ph->x_lo[iv] = -cp.v_max;
        ph->x_hi[iv] = cp.v_max;
        ph->x0_lo[il] = ph->x0_hi[il] = 0.0; /* start retracted and at rest */
        ph->x0_lo[iv] = ph->x0_hi[iv] = 0.0;
        if (p->task.end_at_rest) ph->xf_lo[iv] = ph->xf_hi[iv] = 0.0;
    }
    /* controls: ldd_i, lambda_i, T_i */
    const double lam_max = 10.0 * Mg; /* far above any useful push; keeps the NLP bounded */
    const double a_ref = cp.v_max * cp.v_max / cp.l_max;
    for (int i = 0; i < K; i++) {
        int ia = tldr_consistent_iu_ldd(K, i), il = tldr_consistent_iu_lambda(K, i), it = tldr_consistent_iu_T(K, i);
        ph->u_scale[ia] = a_ref;
        ph->u_lo[ia] = -p->robot.rods.max_accel_mps2;
        ph->u_hi[ia] = p->robot.rods.max_accel_mps2;
        ph->u_lo[il] = 0.0;
        ph->u_hi[il] = p->task.leverage_only ? 0.0 : lam_max;
        ph->u_lo[it] = p->task.leverage_only ? 0.0 : -cp.mu_t * lam_max;
        ph->u_hi[it] = p->task.leverage_only ? 0.0 : cp.mu_t * lam_max;
        ph->u_scale[il] = ph->u_scale[it] = Mg;
        ph->u_guess[il] = ph->u_guess[it] = 0.0;
    }
    /* path outputs */
    for (int i = 0; i < K; i++) {
        int g = out_index(m, "gap_%d", i), F = out_index(m, "F_%d", i), lg = out_index(m, "lamgap_%d", i);
        int tc = out_index(m, "tip_cone_m_%d", i), lv = out_index(m, "lam_vt_%d", i);
        ph->c_lo[g] = 0.0;
        ph->c_scale[g] = r;
        ph->c_lo[F] = -cp.F_max;
        ph->c_hi[F] = cp.F_max;
        if (!p->task.leverage_only) {
            ph->c_lo[tc] = ph->c_hi[tc] = 0.0; /* T_i = mu_t lambda_i */
            ph->c_scale[tc] = Mg;
            ph->c_hi[lg] = 1.0; /* set per homotopy step */
            ph->c_scale[lg] = Mg * r;
            ph->c_hi[lv] = 1.0;
            ph->c_scale[lv] = Mg * cp.v_max;
            if ((st = tldr_task_add_relaxed(rep, 0, lg, Mg * r, err)) != TLDR_OK) return st;
            if ((st = tldr_task_add_relaxed(rep, 0, lv, Mg * cp.v_max, err)) != TLDR_OK) return st;
        }
    }
    /* the equation of motion, and its acceleration control */
    const int ia = tldr_consistent_implicit_iu_theta_ddot(K, TLDR_SUPPORT_ROLL);
    const int ie = tldr_consistent_implicit_ic_eom_theta();
    ph->c_lo[ie] = ph->c_hi[ie] = 0.0;
    ph->c_scale[ie] = Mg * r;
    ph->u_scale[ia] = cp.g / r;
    ph->u_guess[ia] = 0.0;
    int ns = out_index(m, "N_s", 0), cm = out_index(m, "sphere_cone_m", 0), cpi = out_index(m, "sphere_cone_p", 0);
    ph->c_lo[ns] = 0.0;
    ph->c_lo[cm] = 0.0;
    ph->c_lo[cpi] = 0.0;
    ph->c_scale[ns] = ph->c_scale[cm] = ph->c_scale[cpi] = Mg;

    /* objective */
    double unit;
    if (p->objective == TLDR_OBJ_MIN_TIME) {
        ph->mayer_duration = 1.0;
        ph->duration_lo_s = 0.0;
        ph->duration_hi_s = p->horizon_s;
        ph->duration_guess_s = fmin(10.0, p->horizon_s);
        ph->duration_scale_s = 10.0;
        unit = 1.0; /* s */
    } else {
        ph->duration_lo_s = ph->duration_hi_s = p->horizon_s;
        for (int i = 0; i < K; i++) ph->lag_quad[m->nx + m->nu + out_index(m, "F_%d", i)] = 1.0; /* N^2 s */
        unit = cp.F_max * cp.F_max;
    }
    /* regulariser: w * unit * integral sum (ldd_i / a_ref)^2 dt / (1 s) */
    for (int i = 0; i < K; i++)
        ph->lag_quad[m->nx + tldr_consistent_iu_ldd(K, i)] = p->regularization * unit / (a_ref * a_ref);
    /* initial guess: a steady roll */
    const double T0 = isfinite(ph->duration_guess_s) ? ph->duration_guess_s : p->horizon_s;
    ph->x_guess0[0] = 0.0;
    ph->x_guessf[0] = target;
    ph->x_guess0[1] = ph->x_guessf[1] = target / T0;

    /* homotopy: decades from eps_start to eps_final */
    if (rep->nrelaxed) {
        double e = p->contact.eps_start;
        rep->nsteps = 0;
        while (rep->nsteps < TLDR_MAX_HOMOTOPY && e >= p->contact.eps_final * (1 - 1e-9)) {
            rep->eps[rep->nsteps++] = e;
            e /= 10.0;
        }
    }
    return TLDR_OK;
}
