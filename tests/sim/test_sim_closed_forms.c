/* The plant against closed forms of rigid mechanics (docs/simulation.md, "Tests"):
 *   1. a single rod pushing with a constant force F from a frictionless tip rolls the sphere by the energy integral
 *      theta_dot^2 = 2 F (l(zeta) - l(zeta0)) / (I0 + M r^2), l(zeta) = r / cos(zeta) - r (massless rod, tip on the
 *      ground, rolling without slip; the static shell friction does no work);
 *   2. the bare sphere rolling into the step edge with high edge friction keeps the fraction
 *      1 - M r h / (I0 + M r^2) of its roll rate (angular momentum about the edge conserved in the impact).
 * The plant is compliant and its friction is smooth, so both hold only approximately; the tolerances are stated. */
#include <math.h>
#include <string.h>

#include "sim/sim.h"
#include "tap.h"

typedef struct push {
    double F_N;
} push;

static tldr_status push_setpoints(void *ctx, double t, tldr_sim_setpoint *sp, tldr_error *err)
{
    (void)t; (void)err;
    const push *p = ctx;
    sp[0] = (tldr_sim_setpoint){0.0, 0.0, p->F_N};
    return TLDR_OK;
}

static tldr_status hold_setpoints(void *ctx, double t, tldr_sim_setpoint *sp, tldr_error *err)
{
    (void)ctx; (void)t; (void)err;
    sp[0] = (tldr_sim_setpoint){0.0, 0.0, 0.0};
    return TLDR_OK;
}

static void push_energy_integral(void)
{
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.K = 1;
    p.phase = 0.15;  /* zeta0: the rod points down and back */
    p.m_r = 1e-3;    /* light: the closed form is for a massless rod */
    p.mu_t = 0.0;    /* frictionless tip: the push is along the ground normal */
    p.mu_s = 1.0;    /* the shell rolls */
    p.v_max = 2.0;   /* no speed limit in the way */
    p.l_max = 0.12;
    tldr_sim_settings s;
    tldr_sim_settings_default(&s);
    s.actuator.force_only = 1;
    s.settle_s = 0.0;
    tldr_sim_task task;
    memset(&task, 0, sizeof task);
    task.kind = TLDR_SIM_ROLL;
    task.target_rad = 10.0; /* not reached: the run ends at t_final */
    task.t_final_s = 1.2;
    task.l0_m[0] = p.r / cos(p.phase) - p.r; /* tip on the ground */
    push ctx = {30.0};
    tldr_sim *sim = NULL;
    tldr_error err = {TLDR_OK, ""};
    tldr_status st = tldr_sim_create(&sim, &p, &s, &task, &err);
    if (st == TLDR_OK) st = tldr_sim_run(sim, push_setpoints, &ctx, NULL, NULL, &err);
    if (!tap_ok(st == TLDR_OK, "constant push: run (%s)", err.msg)) { tldr_sim_free(sim); return; }
    double y[8], y0[8];
    tldr_sim_final_state(sim, y, &err);
    tldr_sim_initial_state(sim, y0, &err);
    const double zeta = y[2] + p.phase, Ic = p.I0 + p.M * p.r * p.r;
    const double l_geo = p.r / cos(zeta) - p.r, l0 = p.r / cos(p.phase) - p.r;
    const double want = sqrt(2.0 * ctx.F_N * (l_geo - l0) / Ic);
    tap_diag("constant push: rolled %.4f rad, rod extended %.5f m (rigid geometry %.5f m)", y[2], y[3], l_geo);
    tap_ok(y[2] > 0.3 && y[3] < p.l_max, "constant push: the sphere rolls %.3f rad with the tip on the ground", y[2]);
    /* 1 %: the rods's mass (1e-3 kg), contact compliance (0.5 mm against 0.07 m of stroke) and creep of the smooth
     * friction law at the shell (v_eps = 1 mm/s) */
    tap_close(y[4 + 2], want, 0.01, "constant push: roll rate against the energy integral sqrt(2 F dl / (I0 + M r^2))");
    const tldr_sim_verification *v = tldr_sim_get_verification(sim);
    tap_ok(fabs(v->actuator_work_J - ctx.F_N * (y[3] - y0[3])) < 1e-4 * v->actuator_work_J,
           "constant push: actuator work quadrature %.7f J = F (l - l0) = %.7f J", v->actuator_work_J,
           ctx.F_N * (y[3] - y0[3]));
    tldr_sim_free(sim);
}

static void edge_impact(double penetration_m, double tol)
{
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.K = 1;
    p.phase = 3.14159265358979323846; /* the one rod points up, retracted: a bare sphere */
    p.m_r = 1e-4;
    p.g = 1.62;   /* the Moon: the sphere stays on the edge after the impact (g cos phi > r theta_dot^2) */
    p.mu_s = 0.0; /* a frictionless ground: it adds no impulse while the compliant impact lasts; rolling persists */
    p.mu_E = 5.0; /* the edge does not let the shell slide */
    p.h = 0.06;
    const double r = p.r, h = p.h, d = sqrt(2 * r * h - h * h), thd0 = 1.0;
    p.x_e = 0.0 + d + 0.002; /* the shell starts 2 mm of travel before the edge */
    tldr_sim_settings s;
    tldr_sim_settings_default(&s);
    s.contact.penetration_m = penetration_m;
    s.settle_s = 0.0;
    tldr_sim_task task;
    memset(&task, 0, sizeof task);
    task.kind = TLDR_SIM_CLIMB;
    task.t_final_s = 0.25;
    task.theta_dot0_radps = thd0;
    tldr_sim *sim = NULL;
    tldr_error err = {TLDR_OK, ""};
    tldr_status st = tldr_sim_create(&sim, &p, &s, &task, &err);
    if (st == TLDR_OK) st = tldr_sim_run(sim, hold_setpoints, NULL, NULL, NULL, &err);
    if (!tap_ok(st == TLDR_OK, "edge impact: run (%s)", err.msg)) { tldr_sim_free(sim); return; }
    double y[8];
    tldr_sim_final_state(sim, y, &err);
    /* after the impact the sphere pivots on the edge, a conservative motion: back out the rate it had at phi0 */
    const double IE = p.I0 + p.M * r * r, phi0 = acos((r - h) / r);
    const double phim = atan2(p.x_e - y[0], y[1] - h), thdm = y[4 + 2];
    const double thd_plus = sqrt(thdm * thdm + 2.0 * p.M * p.g * r * (cos(phim) - cos(phi0)) / IE);
    const double want = 1.0 - p.M * r * h / IE;
    const tldr_sim_verification *v = tldr_sim_get_verification(sim);
    tap_diag("edge impact (penetration %.0e m): pivot angle %.4f rad at t = %.2f s, rate %.5f rad/s, rate at phi0 %.5f; "
             "shell on the ground %s, largest edge force %.1f N", penetration_m, phim, v->t_end_s, thdm, thd_plus,
             y[1] - h > 0 ? "no longer" : "still", v->contact_max_N);
    tap_ok(phim < phi0 && phim > phi0 - 0.3, "edge impact: the sphere pivots on the edge (phi %.4f < phi0 %.4f)", phim,
           phi0);
    tap_close(thd_plus / thd0, want, tol, "edge impact (penetration %.0e m): kept roll-rate fraction vs 1 - M r h / (I0 + M r^2)",
              penetration_m);
    tldr_sim_free(sim);
}

int main(void)
{
    push_energy_integral();
    /* default contact (0.5 mm static penetration): the impact lasts tens of ms, a few percent off the rigid law */
    edge_impact(5e-4, 0.03);
    /* a ten times stiffer contact shortens the impact: closer to the rigid law */
    edge_impact(5e-5, 0.01);
    return tap_done();
}
