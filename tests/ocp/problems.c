/* Known-optima problems. Indices: the double integrator has y = (p, v, a, av), the brachistochrone
 * y = (x, y, v, theta), the ideal pusher y = (x, v, F, theta_roll) — lag_quad/lag_lin index this y. */
#include "problems.h"

#include <math.h>
#include "core/constants.h"


static void fix_initial(tldr_phase *ph, int i, double v) { ph->x0_lo[i] = ph->x0_hi[i] = v; }
static void fix_final(tldr_phase *ph, int i, double v) { ph->xf_lo[i] = ph->xf_hi[i] = v; }

/* Block move. Pontryagin: a is linear in t; the boundary conditions give p = 3t^2 - 2t^3, v = 6t - 6t^2,
 * a = 6 - 12t, and J = int_0^1 (6 - 12t)^2 dt = 12. */
tldr_status prob_block_move(tldr_ocp *o, int N, void *ctx, tldr_error *err)
{
    tldr_phase *ph;
    tldr_status st = tldr_ocp_add_phase(o, ctx, N, &ph, err);
    if (st != TLDR_OK) return st;
    ph->duration_lo_s = ph->duration_hi_s = 1.0;
    fix_initial(ph, 0, 0); fix_initial(ph, 1, 0);
    fix_final(ph, 0, 1); fix_final(ph, 1, 0);
    ph->lag_quad[2] = 1.0;
    return TLDR_OK;
}

/* The block move with its control pinned to 0 at the first and the last point (u0 and uf bounds): the path
 * bounds elsewhere stay open, so only those two points move. */
tldr_status prob_block_move_pinned(tldr_ocp *o, int N, void *ctx, tldr_error *err)
{
    tldr_status st = prob_block_move(o, N, ctx, err);
    if (st != TLDR_OK) return st;
    tldr_phase *ph = tldr_ocp_phase(o, 0);
    ph->u0_lo[0] = ph->u0_hi[0] = 0.0;
    ph->uf_lo[0] = ph->uf_hi[0] = 0.0;
    return TLDR_OK;
}

/* Bryson–Denham (Bryson & Ho, sec. 3.11), l <= 1/6: the state constraint p <= l is active on [3l, 1 - 3l].
 * On [0, 3l]: a = -(2/(3l))(1 - t/(3l)), v = (1 - t/(3l))^2, p = l (1 - (1 - t/(3l))^3), mirrored on [1 - 3l, 1],
 * a = 0 on the arc. J = 1/2 * 2 * int_0^{3l} a^2 dt = (4 / (9 l^2)) * l = 4 / (9 l). The control has corners at
 * the junctions, which is why the convergence is not smooth. */
tldr_status prob_bryson_denham(tldr_ocp *o, int N, void *ctx, tldr_error *err)
{
    tldr_phase *ph;
    tldr_status st = tldr_ocp_add_phase(o, ctx, N, &ph, err);
    if (st != TLDR_OK) return st;
    ph->duration_lo_s = ph->duration_hi_s = 1.0;
    fix_initial(ph, 0, 0); fix_initial(ph, 1, 1);
    fix_final(ph, 0, 0); fix_final(ph, 1, -1);
    ph->x_hi[0] = BRYSON_DENHAM_L;
    ph->lag_quad[2] = 0.5;
    return TLDR_OK;
}

/* Minimum time, -2 <= a <= 1. Bang-bang with one switch: a = 1 for t1, then a = -2 for t2 = t1/2 (v back to 0);
 * distance t1^2/2 + t1 t2 - t2^2 = 3 t1^2 / 4 = 300 -> t1 = 20, T = 30 s. */
tldr_status prob_min_time_di(tldr_ocp *o, int N, void *ctx, tldr_error *err)
{
    tldr_phase *ph;
    tldr_status st = tldr_ocp_add_phase(o, ctx, N, &ph, err);
    if (st != TLDR_OK) return st;
    ph->duration_lo_s = 1.0;
    ph->duration_hi_s = 100.0;
    ph->duration_guess_s = 40.0;
    fix_initial(ph, 0, 0); fix_initial(ph, 1, 0);
    fix_final(ph, 0, 300); fix_final(ph, 1, 0);
    ph->u_lo[0] = -2.0;
    ph->u_hi[0] = 1.0;
    ph->x_scale[1] = 20.0; /* m/s: the peak speed's order, no bound to infer it from */
    ph->mayer_duration = 1.0;
    return TLDR_OK;
}

/* Two phases. Any admissible control of this split is admissible for prob_min_time_di, whose unique optimum
 * (a = 1 then a = -2, switch at 20 s) is itself admissible here with the phase boundary at the switch, so
 * T0* = 20 s, T1* = 10 s, T* = 30 s; any other split forces a coast (a = 0) and is slower. The state links make
 * (p, v) continuous across the switch. Within each phase a is constant, p quadratic and v linear in t, which
 * both transcriptions integrate exactly: the discrete optimum equals the continuous one for every N. */
tldr_status prob_two_phase_min_time(tldr_ocp *o, int N, void *ctx, tldr_error *err)
{
    tldr_phase *ph[2];
    for (int k = 0; k < 2; k++) {
        tldr_status st = tldr_ocp_add_phase(o, ctx, N, &ph[k], err);
        if (st != TLDR_OK) return st;
        ph[k]->duration_lo_s = 1.0;
        ph[k]->duration_hi_s = 60.0;
        ph[k]->duration_guess_s = 20.0;
        ph[k]->mayer_duration = 1.0;
        ph[k]->x_scale[0] = 300.0; /* m: the same scale in both phases keeps the link rows alike */
        ph[k]->x_scale[1] = 20.0;  /* m/s */
    }
    fix_initial(ph[0], 0, 0); fix_initial(ph[0], 1, 0);
    ph[0]->u_lo[0] = 0.0; ph[0]->u_hi[0] = 1.0;
    ph[0]->x_guessf[0] = 150.0; ph[0]->x_guessf[1] = 15.0;
    ph[1]->x_guess0[0] = 150.0; ph[1]->x_guess0[1] = 15.0;
    fix_final(ph[1], 0, 300); fix_final(ph[1], 1, 0);
    ph[1]->u_lo[0] = -2.0; ph[1]->u_hi[0] = 0.0;
    return tldr_ocp_link_all(o, 1, err);
}

tldr_status prob_brachistochrone(tldr_ocp *o, int N, void *ctx, tldr_error *err)
{
    tldr_phase *ph;
    tldr_status st = tldr_ocp_add_phase(o, ctx, N, &ph, err);
    if (st != TLDR_OK) return st;
    ph->duration_lo_s = 0.05;
    ph->duration_hi_s = 10.0;
    ph->duration_guess_s = 1.0;
    for (int i = 0; i < 3; i++) fix_initial(ph, i, 0);
    fix_final(ph, 0, BRACH_TARGET_M);
    fix_final(ph, 1, BRACH_TARGET_M);
    /* The optimal heading runs from 0 (straight down) to theta_f/2 ~ 1.2 rad; keep the bounds loose so that no
     * bound is active, not even at t = 0. */
    ph->u_lo[0] = -TLDR_PI / 2;
    ph->u_hi[0] = TLDR_PI / 2;
    ph->u_guess[0] = TLDR_PI / 4;
    ph->x_guessf[2] = sqrt(2 * BRACH_G * BRACH_TARGET_M); /* energy: v = sqrt(2 g y) */
    ph->mayer_duration = 1.0;
    return TLDR_OK;
}

double cycloid_time(double x_m, double y_m, double g, double *theta_rad, double *radius_m)
{
    if (!(x_m > 0) || !(y_m > 0) || !(g > 0)) return NAN;
    /* h(th) = (th - sin th) / (1 - cos th) rises monotonically from 0 (th -> 0+) to +inf (th -> 2 pi-) */
    const double ratio = x_m / y_m;
    double lo = 1e-9, hi = 2 * TLDR_PI - 1e-9;
    while (hi - lo > 1e-12) {
        const double mid = 0.5 * (lo + hi);
        if ((mid - sin(mid)) / (1 - cos(mid)) < ratio) lo = mid;
        else hi = mid;
    }
    const double th = 0.5 * (lo + hi), R = y_m / (1 - cos(th));
    if (theta_rad) *theta_rad = th;
    if (radius_m) *radius_m = R;
    return th * sqrt(R / g);
}

/* Ideal pusher, m_eff v' = F. Min time with |F| <= F_max: bang-bang switching at half the distance,
 * D/2 = (F_max / m_eff) (T/2)^2 / 2 -> T* = 2 sqrt(D m_eff / F_max). Min effort at fixed T: the block move
 * scaled, F = m_eff a with a = (D / T^2)(6 - 12 t/T), J* = int F^2 = 12 m_eff^2 D^2 / T^3. */
tldr_status prob_ideal_push(tldr_ocp *o, int N, void *ctx, tldr_error *err)
{
    const ideal_push_task *task = ctx;
    tldr_phase *ph;
    tldr_status st = tldr_ocp_add_phase(o, task->model, N, &ph, err);
    if (st != TLDR_OK) return st;
    fix_initial(ph, 0, 0); fix_initial(ph, 1, 0);
    fix_final(ph, 0, task->distance_m); fix_final(ph, 1, 0);
    ph->x_scale[1] = task->distance_m; /* m/s over a ~1 s-scale move */
    if (task->min_time) {
        const double t_guess = 2 * sqrt(task->distance_m * task->m_eff_kg / task->force_max_N);
        ph->duration_lo_s = 0.1 * t_guess;
        ph->duration_hi_s = 10 * t_guess;
        ph->duration_guess_s = 1.5 * t_guess;
        ph->u_lo[0] = -task->force_max_N;
        ph->u_hi[0] = task->force_max_N;
        ph->mayer_duration = 1.0;
    } else {
        ph->duration_lo_s = ph->duration_hi_s = task->duration_s;
        ph->u_scale[0] = task->m_eff_kg * task->distance_m / (task->duration_s * task->duration_s);
        ph->lag_quad[2] = 1.0;
    }
    return TLDR_OK;
}

/* Block move with every output-row feature of the transcription switched on, to exercise the assembled Hessian
 * through the nonlinear output c = a v (power per unit mass, m^2/s^3): objective int (a^2 + 0.5 a v + 0.1 (a v)^2),
 * path bound a v <= 2 (active: the unconstrained optimum peaks near 2.3), final bound |a v| <= 1 (inactive,
 * v(1) = 0). The linear term integrates to [v^2 / 2] = 0 for a rest-to-rest move, but the discrete objective only
 * approximates that. No closed-form optimum: used for derivative tests and self-convergence. The guesses keep
 * a and v away from 0 so that every Hessian term is numerically nonzero at the derivative test's point. */
tldr_status prob_block_move_power(tldr_ocp *o, int N, void *ctx, tldr_error *err)
{
    tldr_status st = prob_block_move(o, N, ctx, err);
    if (st != TLDR_OK) return st;
    tldr_phase *ph = tldr_ocp_phase(o, tldr_ocp_num_phases(o) - 1);
    ph->lag_lin[3] = 0.5;
    ph->lag_quad[3] = 0.1;
    ph->c_hi[0] = 2.0;
    ph->cf_lo[0] = -1.0;
    ph->cf_hi[0] = 1.0;
    ph->x_guess0[1] = ph->x_guessf[1] = 0.7;
    ph->u_guess[0] = 1.3;
    return TLDR_OK;
}
