/* Shared rod-phase setup for the rod tasks (see build_roll_rods.c for the formulation). */
#include "task/rod_phase.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/constants.h"
#include "model/consistent_implicit.h"
#include "model/product_outputs.h"
#include "model/linear_outputs.h"
#include "model/step_clearance.h"
#include "model/tip_approach.h"

void tldr_rod_params_of(const tldr_problem *p, tldr_consistent_params *cp)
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
    cp->mu_E = p->world.friction.edge;
    cp->x0 = 0.0;
    if (p->task.type == TLDR_TASK_CLIMB) {
        cp->h = p->task.step_height_m;
        /* the sphere meets the edge after its centre travels step_distance: x_e - sqrt(2 r h - h^2) = step_distance */
        cp->x_e = p->task.step_distance_m + sqrt(2.0 * cp->r * cp->h - cp->h * cp->h);
    }
}

/* Stacks the linear outputs defs[0..n) on *top, frees their coefficient block a (owned by the caller until now,
 * whatever happens) and keeps the new model in the task, which then is *top. */
static tldr_status keep_linear_outputs(tldr_task *t, const tldr_model **top, const tldr_linear_output *defs, int n,
                                       double *a, tldr_error *err)
{
    tldr_model made;
    tldr_status st = tldr_linear_outputs_create(&made, *top, defs, n, err);
    free(a);
    if (st != TLDR_OK) return st;
    *top = tldr_task_keep(t, &made, err);
    return *top ? TLDR_OK : err ? err->code : TLDR_ERR_INVALID;
}

/* push_room_i = lambda_i - F_max l_i / TLDR_PUSH_EXTENSION_M <= 0 (bounded in tldr_rod_phase_constraints): a tip
 * pushes with the actuator's full force only once its rod is out of the shell. At l_i = 0 the rod sits on its end
 * stop, flush with the shell: a ground force there is the shell's load, split between the two by their stiffness
 * in a real robot, not by the plan (which would otherwise let a retracted rod carry the weight and lever the sphere
 * from under its contact point). */
static tldr_status push_room(tldr_task *t, const tldr_consistent_params *cp, const tldr_model **top, tldr_error *err)
{
    const tldr_model *in = *top;
    const int nz = tldr_model_nz(in), K = cp->K;
    if (K > TLDR_LINEAR_MAX_OUTPUTS)
        return tldr_error_set(err, TLDR_ERR_INVALID, "push room: %d rods (at most %d)", K, TLDR_LINEAR_MAX_OUTPUTS);
    double *a = calloc((size_t)K * (size_t)nz, sizeof(double));
    if (!a) return tldr_error_set(err, TLDR_ERR_NOMEM, "push room: out of memory");
    tldr_linear_output defs[TLDR_LINEAR_MAX_OUTPUTS];
    for (int i = 0; i < K; i++) {
        double *row = a + (size_t)i * (size_t)nz;
        row[in->nx + tldr_consistent_iu_lambda(K, i)] = 1.0;
        row[tldr_consistent_ix_l(K, i)] = -cp->F_max / TLDR_PUSH_EXTENSION_M;
        defs[i] = (tldr_linear_output){"", "N", row};
        snprintf(defs[i].name, sizeof defs[i].name, "push_room_%d", i);
    }
    return keep_linear_outputs(t, top, defs, K, a, err);
}

tldr_status tldr_rod_model_stack(tldr_task *t, const tldr_problem *p, const tldr_consistent_params *cp,
                                 tldr_support_mode mode, int step, const tldr_model **top, tldr_error *err)
{
    const int work = p->objective == TLDR_OBJ_MIN_WORK;
    /* mu_s and mu_E enter modes R and E only through the cone outputs: reduced there, they give the margin */
    tldr_consistent_params cone = *cp;
    cone.mu_s *= 1.0 - p->limits.friction_margin;
    cone.mu_E *= 1.0 - p->limits.friction_margin;
    tldr_model made;
    tldr_status st = tldr_consistent_implicit_create(&made, &cone, mode, err);
    if (st != TLDR_OK) return st;
    const tldr_model *physics = tldr_task_keep(t, &made, err);
    if (!physics) return err ? err->code : TLDR_ERR_INVALID;
    const int K = cp->K;
    /* products lambda_i * vt_i (a tip may push only while it sticks or slides backward) */
    tldr_product_def defs[2 * TLDR_CONSISTENT_MAX_RODS];
    for (int i = 0; i < K; i++) {
        defs[i] = (tldr_product_def){{TLDR_VAR_CONTROL, tldr_consistent_iu_lambda(K, i)},
                                     {TLDR_VAR_OUTPUT, tldr_task_out(physics, "vt_%d", i)}, "", "W", 0.0};
        snprintf(defs[i].name, sizeof defs[i].name, "lam_vt_%d", i);
        /* positive mechanical power of actuator i, smoothed over 1e-4 of its largest power F_max v_max: the smoothing
         * adds at most delta/2 per rod (2.5e-4 W for 50 N, 0.1 m/s) to the integrand; sharper fails to converge */
        defs[K + i] = (tldr_product_def){{TLDR_VAR_OUTPUT, tldr_task_out(physics, "F_%d", i)},
                                         {TLDR_VAR_STATE, tldr_consistent_ix_ldot(K, i)}, "", "W",
                                         1e-4 * cp->F_max * cp->v_max};
        snprintf(defs[K + i].name, sizeof defs[K + i].name, "pos_power_%d", i);
    }
    if ((st = tldr_product_model_create(&made, physics, defs, work ? 2 * K : K, err)) != TLDR_OK) return st;
    *top = tldr_task_keep(t, &made, err);
    if (!*top) return err ? err->code : TLDR_ERR_INVALID;
    if (step) {
        if ((st = tldr_step_clearance_create(&made, *top, cp, mode, 1e-3, p->limits.touchdown_time_s,
                                              p->limits.touchdown_speed_mps, err)) != TLDR_OK) return st;
        if (!(*top = tldr_task_keep(t, &made, err))) return err ? err->code : TLDR_ERR_INVALID;
    }
    /* an idle tip pushes less than a small share of the weight (the hover output, penalised by the objective) */
    st = tldr_tip_approach_create(&made, *top, cp, mode, p->limits.touchdown_time_s, p->limits.touchdown_speed_mps,
                                  TLDR_HOVER_FORCE_SHARE * (cp->g > 0 ? cp->M * cp->g : cp->F_max),
                                  p->limits.tip_clearance_m, err);
    if (st != TLDR_OK) return st;
    if (!(*top = tldr_task_keep(t, &made, err))) return err ? err->code : TLDR_ERR_INVALID;
    return push_room(t, cp, top, err);
}

void tldr_rod_step_guard_bounds(const tldr_consistent_params *cp, tldr_phase *ph, const tldr_model *m)
{
    for (int i = 0; i < cp->K; i++) {
        int c = tldr_task_out(m, "step_clear_%d", i), land = tldr_task_out(m, "step_land_%d", i);
        if (c < 0) continue;
        ph->c_lo[c] = 0.0;
        ph->c_scale[c] = cp->r;
        if (land < 0) continue;
        ph->c_lo[land] = 0.0;
        ph->c_scale[land] = cp->v_max;
    }
}

tldr_status tldr_rod_phase_constraints(const tldr_problem *p, const tldr_consistent_params *cp, tldr_support_mode mode,
                                       tldr_task *t, int phase, tldr_phase *ph, const tldr_model *m, tldr_error *err)
{
    const int K = cp->K;
    const double r = cp->r, Mg = cp->M * cp->g;
    const int lever = p->task.leverage_only;
    tldr_status st = TLDR_OK;
    ph->x_scale[0] = 1.0;
    ph->x_scale[1] = 1.0;
    /* the actuators' headroom: the plan leaves limits.force_margin of the force and speed_margin of the speed to
     * the rods' tracking loops */
    const double v_plan = (1.0 - p->limits.speed_margin) * cp->v_max, F_plan = (1.0 - p->limits.force_margin) * cp->F_max;
    for (int i = 0; i < K; i++) {
        int il = tldr_consistent_ix_l(K, i), iv = tldr_consistent_ix_ldot(K, i);
        ph->x_lo[il] = 0.0;
        ph->x_hi[il] = cp->l_max;
        ph->x_lo[iv] = -v_plan;
        ph->x_hi[iv] = v_plan;
    }
    /* controls: ldd_i, lambda_i, T_i, then the acceleration theta_ddot */
    const double lam_max = 10.0 * Mg; /* far above any useful push; keeps the NLP bounded */
    const double a_ref = cp->v_max * cp->v_max / cp->l_max;
    for (int i = 0; i < K; i++) {
        int ia = tldr_consistent_iu_ldd(K, i), il = tldr_consistent_iu_lambda(K, i), it = tldr_consistent_iu_T(K, i);
        ph->u_scale[ia] = a_ref;
        ph->u_lo[ia] = -p->robot.rods.max_accel_mps2;
        ph->u_hi[ia] = p->robot.rods.max_accel_mps2;
        ph->u_lo[il] = 0.0;
        ph->u_hi[il] = lever ? 0.0 : lam_max;
        ph->u_lo[it] = lever ? 0.0 : -cp->mu_t * lam_max;
        ph->u_hi[it] = lever ? 0.0 : cp->mu_t * lam_max;
        ph->u_scale[il] = ph->u_scale[it] = Mg;
        ph->u_guess[il] = ph->u_guess[it] = 0.0;
    }
    const int ith = tldr_consistent_implicit_iu_theta_ddot(K, mode), ie = tldr_consistent_implicit_ic_eom_theta();
    ph->u_scale[ith] = cp->g / r;
    ph->u_guess[ith] = 0.0;
    ph->c_lo[ie] = ph->c_hi[ie] = 0.0; /* the equation of motion */
    ph->c_scale[ie] = Mg * r;
    /* per-rod path outputs */
    for (int i = 0; i < K; i++) {
        int g = tldr_task_out(m, "gap_%d", i), F = tldr_task_out(m, "F_%d", i), lg = tldr_task_out(m, "lamgap_%d", i);
        int tc = tldr_task_out(m, "tip_cone_m_%d", i), lv = tldr_task_out(m, "lam_vt_%d", i);
        ph->c_lo[g] = 0.0;
        ph->c_scale[g] = r;
        ph->c_lo[F] = -F_plan;
        ph->c_hi[F] = F_plan;
        ph->c_backoff[F] = TLDR_FORCE_BACKOFF * F_plan;
        if (lever) continue;
        ph->c_lo[tc] = ph->c_hi[tc] = 0.0; /* T_i = mu_t lambda_i */
        ph->c_scale[tc] = Mg;
        ph->c_hi[lg] = 1.0; /* set per homotopy step */
        ph->c_scale[lg] = Mg * r;
        if ((st = tldr_task_add_relaxed(t, phase, lg, Mg * r, err)) != TLDR_OK) return st;
        /* lambda_i vt_i <= eps keeps the friction law T = +mu_t lambda on the side where it holds (a pushing tip
         * slides backward or sticks). Without tip friction (mu_t = 0, T = 0) the sliding direction does not matter,
         * and the product would only add a complementarity the optimiser must respect for nothing. */
        if (cp->mu_t == 0) continue;
        ph->c_hi[lv] = 1.0;
        ph->c_scale[lv] = Mg * cp->v_max;
        if ((st = tldr_task_add_relaxed(t, phase, lv, Mg * cp->v_max, err)) != TLDR_OK) return st;
    }
    /* soft touch-downs: land_i = vn_i + v_touch + gap_i / tau >= 0; and in a leverage-only roll, where no tip may
     * bear on the ground, extended tips clear of it: clear_i >= 0 (src/model/tip_approach.h) */
    for (int i = 0; i < K; i++) {
        const int land = tldr_task_out(m, "land_%d", i), clear = tldr_task_out(m, "clear_%d", i);
        if (land >= 0) {
            ph->c_lo[land] = 0.0;
            ph->c_scale[land] = cp->v_max;
        }
        if (clear >= 0 && lever) {
            ph->c_lo[clear] = 0.0;
            ph->c_scale[clear] = r;
        }
        const int room = tldr_task_out(m, "push_room_%d", i);
        if (room >= 0 && !lever) {
            ph->c_hi[room] = 0.0;
            ph->c_scale[room] = Mg;
        }
    }
    /* what the objectives weight (objective.c): actuator forces, positive powers, the rod accelerations */
    for (int i = 0; i < K && st == TLDR_OK; i++) {
        st = tldr_task_add_role(t, phase, TLDR_ROLE_ACTUATOR_FORCE, TLDR_VAR_OUTPUT, tldr_task_out(m, "F_%d", i),
                                cp->F_max, err);
        const int hv = tldr_task_out(m, "hover_%d", i);
        if (st == TLDR_OK && hv >= 0 && p->limits.hover_weight > 0 && !lever)
            st = tldr_task_add_role(t, phase, TLDR_ROLE_HOVER, TLDR_VAR_OUTPUT, hv, 1.0, err);
        const int pw = tldr_task_out(m, "pos_power_%d", i);
        if (st == TLDR_OK && pw >= 0)
            st = tldr_task_add_role(t, phase, TLDR_ROLE_POSITIVE_POWER, TLDR_VAR_OUTPUT, pw, cp->F_max * cp->v_max,
                                    err);
        if (st == TLDR_OK)
            st = tldr_task_add_role(t, phase, TLDR_ROLE_SMOOTHED, TLDR_VAR_CONTROL, tldr_consistent_iu_ldd(K, i), a_ref,
                                    err);
    }
    ph->duration_scale_s = 10.0; /* for a free duration */
    return st;
}

void tldr_rod_schedule_bounds(const tldr_consistent_params *cp, tldr_phase *ph, const tldr_model *m, int pusher,
                              int slide_back)
{
    const int K = cp->K;
    const double Mg = cp->M * cp->g;
    for (int i = 0; i < K; i++) {
        const int lg = tldr_task_out(m, "lamgap_%d", i), lv = tldr_task_out(m, "lam_vt_%d", i);
        const int tc = tldr_task_out(m, "tip_cone_m_%d", i), g = tldr_task_out(m, "gap_%d", i);
        const int vt = tldr_task_out(m, "vt_%d", i);
        const int il = tldr_consistent_iu_lambda(K, i), it = tldr_consistent_iu_T(K, i);
        ph->c_lo[lg] = ph->c_lo[lv] = -INFINITY;
        ph->c_hi[lg] = ph->c_hi[lv] = INFINITY;
        if (i == pusher) {
            ph->c_lo[g] = ph->c_hi[g] = 0.0;
            if (slide_back) {
                ph->c_hi[vt] = 0.0;
                ph->c_scale[vt] = cp->v_max;
            }
            ph->u_guess[il] = 0.1 * Mg; /* a light push; the solver finds the real one */
            ph->u_guess[it] = cp->mu_t * ph->u_guess[il];
        } else {
            ph->u_lo[il] = ph->u_hi[il] = 0.0;
            ph->u_lo[it] = ph->u_hi[it] = 0.0;
            ph->c_lo[tc] = -INFINITY;
            ph->c_hi[tc] = INFINITY;
        }
    }
}

tldr_status tldr_rod_neighbour_contacts(const tldr_consistent_params *cp, tldr_task *t, int phase,
                                        const tldr_phase *ph, const tldr_model *m, tldr_neighbour_sides sides,
                                        tldr_error *err)
{
    for (int i = 0; i < cp->K; i++) {
        const int g = tldr_task_out(m, "gap_%d", i), lg = tldr_task_out(m, "lamgap_%d", i);
        tldr_status st = tldr_ocp_add_neighbour_product(t->spec, phase, ph->nx + tldr_consistent_iu_lambda(cp->K, i),
                                                        g, lg, sides, err);
        if (st != TLDR_OK) return st;
    }
    return TLDR_OK;
}

void tldr_rod_sphere_support(const tldr_problem *p, const tldr_consistent_params *cp, tldr_phase *ph,
                             const tldr_model *m)
{
    const double Mg = cp->M * cp->g;
    const int ns = tldr_task_out(m, "N_s", 0), cm = tldr_task_out(m, "sphere_cone_m", 0);
    const int cpi = tldr_task_out(m, "sphere_cone_p", 0);
    ph->c_lo[cm] = ph->c_lo[cpi] = 0.0;
    ph->c_lo[ns] = p->limits.min_shell_force * Mg;
    ph->c_scale[ns] = ph->c_scale[cm] = ph->c_scale[cpi] = Mg;
}

tldr_status tldr_rod_rest_stance(tldr_task *t, const tldr_consistent_params *cp, double theta, const tldr_model **top,
                                 int *sides, tldr_error *err)
{
    *sides = 0;
    const tldr_model *in = *top;
    const int nz = tldr_model_nz(in), K = cp->K;
    const double zmax = acos(cp->r / (cp->r + cp->l_max));
    double *a = calloc(2 * (size_t)nz, sizeof(double));
    if (!a) return tldr_error_set(err, TLDR_ERR_NOMEM, "rest stance: out of memory");
    double lever[2] = {0.0, 0.0}; /* the longest tan|zeta| on each side */
    for (int i = 0; i < K; i++) {
        const double zeta = remainder(theta + cp->phase + TLDR_TWO_PI * i / K, TLDR_TWO_PI);
        const int side = zeta > -zmax && zeta < 0 ? 0 : zeta > 0 && zeta < zmax ? 1 : -1;
        if (side < 0) continue;
        a[(size_t)side * nz + in->nx + tldr_consistent_iu_lambda(K, i)] = 1.0;
        *sides |= 1 << side;
        lever[side] = fmax(lever[side], tan(fabs(zeta)));
    }
    if (lever[0] > lever[1]) *sides |= TLDR_STANCE_FRONT_LONGER;
    const tldr_linear_output defs[2] = {{"stance_front", "N", a}, {"stance_back", "N", a + nz}};
    return keep_linear_outputs(t, top, defs, 2, a, err);
}

void tldr_rod_rest_stance_bounds(const tldr_problem *p, const tldr_consistent_params *cp, tldr_phase *ph,
                                 const tldr_model *m, int sides)
{
    const double Mg = cp->M * cp->g;
    const char *names[2] = {"stance_front", "stance_back"};
    for (int k = 0; k < 2; k++) {
        const int o = tldr_model_find(m, TLDR_VAR_OUTPUT, names[k]);
        if (o < 0 || !(sides & (1 << k))) continue; /* no rod reaches the ground on that side */
        ph->cf_lo[o] = p->limits.rest_preload * Mg;
        if (k == !(sides & TLDR_STANCE_FRONT_LONGER)) ph->cf_hi[o] = p->limits.rest_preload_max * Mg; /* rod_phase.h */
        ph->c_scale[o] = Mg;
    }
}

tldr_status tldr_rod_rest_equilibrium(tldr_task *t, const tldr_consistent_params *cp, const tldr_model **top,
                                      tldr_error *err)
{
    const tldr_model *in = *top;
    const int nz = tldr_model_nz(in), K = cp->K, n = K + 1;
    if (n > TLDR_LINEAR_MAX_OUTPUTS)
        return tldr_error_set(err, TLDR_ERR_INVALID, "rest equilibrium: %d rods (at most %d)", K,
                              TLDR_LINEAR_MAX_OUTPUTS - 1);
    double *a = calloc((size_t)n * (size_t)nz, sizeof(double));
    if (!a) return tldr_error_set(err, TLDR_ERR_NOMEM, "rest equilibrium: out of memory");
    tldr_linear_output defs[TLDR_LINEAR_MAX_OUTPUTS];
    defs[0] = (tldr_linear_output){"rest_theta_ddot", "rad/s^2", a};
    a[in->nx + tldr_consistent_implicit_iu_theta_ddot(K, TLDR_SUPPORT_ROLL)] = 1.0;
    for (int i = 0; i < K; i++) {
        double *row = a + (size_t)(1 + i) * (size_t)nz;
        row[in->nx + tldr_consistent_iu_ldd(K, i)] = 1.0;
        defs[1 + i] = (tldr_linear_output){"", "m/s^2", row};
        snprintf(defs[1 + i].name, sizeof defs[1 + i].name, "rest_ldd_%d", i);
    }
    return keep_linear_outputs(t, top, defs, n, a, err);
}

void tldr_rod_rest_equilibrium_bounds(const tldr_consistent_params *cp, tldr_phase *ph, const tldr_model *m)
{
    const int o = tldr_model_find(m, TLDR_VAR_OUTPUT, "rest_theta_ddot");
    if (o < 0) return;
    ph->cf_lo[o] = ph->cf_hi[o] = 0.0;
    ph->c_scale[o] = cp->g > 0.0 ? cp->g / cp->r : 1.0;
    const double a_ref = cp->v_max * cp->v_max / cp->l_max; /* the rods' acceleration scale (docs/ocp.md) */
    for (int i = 0; i < cp->K; i++) {
        ph->cf_lo[o + 1 + i] = ph->cf_hi[o + 1 + i] = 0.0;
        ph->c_scale[o + 1 + i] = a_ref;
    }
}
