/* Energy invariants of the plant (docs/simulation.md, "Tests"):
 *   - no contacts (weightless flight, and free fall), rods held by their position loops: the energy changes only by the
 *     actuators' work, E_end - E_0 - W_act = integration error, which shrinks with the tolerance;
 *   - rods driven through prescribed sinusoids while the sphere rolls and the tips strike the ground:
 *     E_end - E_0 = actuator work + contact dissipation + friction work, within the stated bound, with both
 *     dissipative terms <= 0. */
#include <math.h>
#include <string.h>

#include "sim/sim.h"
#include "tap.h"

typedef struct waves {
    int K;
    double mean, amp, w;
} waves;

/* rod i: l = mean + amp sin(w t + 2 pi i / K) (amp = 0: held at mean) */
static tldr_status wave_setpoints(void *ctx, double t, tldr_sim_setpoint *sp, tldr_error *err)
{
    (void)err;
    const waves *c = ctx;
    for (int i = 0; i < c->K; i++) {
        const double ph = c->w * t + 6.283185307179586 * i / c->K;
        sp[i] = (tldr_sim_setpoint){c->mean + c->amp * sin(ph), c->amp * c->w * cos(ph), 0.0};
    }
    return TLDR_OK;
}

static const tldr_sim_verification *run(const tldr_consistent_params *p, const tldr_sim_task *task, double rtol,
                                        waves *w, tldr_sim **sim)
{
    tldr_sim_settings s;
    tldr_sim_settings_default(&s);
    s.integrator.rtol = rtol;
    /* the absolute tolerances follow the relative one (scales: 1 cm and 1 m/s) */
    s.integrator.atol_position_m = 1e-2 * rtol;
    s.integrator.atol_velocity_mps = rtol;
    s.settle_s = 0.0;
    tldr_error err = {TLDR_OK, ""};
    *sim = NULL;
    tldr_status st = tldr_sim_create(sim, p, &s, task, &err);
    if (st == TLDR_OK) st = tldr_sim_run(*sim, wave_setpoints, w, NULL, NULL, &err);
    if (!tap_ok(st == TLDR_OK && tldr_sim_get_verification(*sim)->completed, "run at rtol %.0e (%s)", rtol, err.msg))
        return NULL;
    return tldr_sim_get_verification(*sim);
}

static void flight(double g, const char *what)
{
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.g = g;
    p.m_r = 0.3; /* heavy rod masses: their coupling to the spin matters */
    p.phase = 0.1;
    tldr_sim_task task;
    memset(&task, 0, sizeof task);
    task.kind = TLDR_SIM_ROLL;
    task.target_rad = 100.0;
    task.t_final_s = 0.8;
    task.theta_dot0_radps = 3.0;
    task.start_free = 1;
    task.X0_m = 0.0;
    task.Y0_m = 5.0; /* nothing to touch */
    task.X_dot0_mps = 0.2;
    task.Y_dot0_mps = 1.0;
    waves w = {p.K, 0.05, 0.0, 0.0};
    for (int i = 0; i < p.K; i++) task.l0_m[i] = w.mean;
    double res[2] = {0, 0};
    const double rtol[2] = {1e-6, 1e-9};
    for (int k = 0; k < 2; k++) {
        tldr_sim *sim;
        const tldr_sim_verification *v = run(&p, &task, rtol[k], &w, &sim);
        if (!v) { tldr_sim_free(sim); return; }
        const double dE = v->energy_end_J - v->energy0_J;
        res[k] = fabs(dE - v->actuator_work_J);
        tap_diag("%s, rtol %.0e: E0 %.6f J, dE %.3e J, actuator work %.3e J, residual %.3e J (%.1e of E0), contacts %g N",
                 what, rtol[k], v->energy0_J, dE, v->actuator_work_J, res[k], res[k] / v->energy0_J, v->contact_max_N);
        if (k == 0) {
            tap_ok(v->contact_max_N == 0.0 && fabs(v->contact_dissipation_J) == 0.0 && v->friction_work_J == 0.0,
                   "%s: no contact touched", what);
            /* held rods: the loops only absorb the small spin-induced deflection transients */
            tap_ok(fabs(v->actuator_work_J) < 1e-3 * v->energy0_J, "%s: rods held, |W_act| = %.2e J << E0", what,
                   fabs(v->actuator_work_J));
            /* tolerance scale: the error control bounds each step's local error by rtol |y| + atol */
            tap_ok(res[k] < 100.0 * rtol[k] * v->energy0_J, "%s: |dE - W_act| = %.2e J < 100 rtol E0 = %.2e J", what,
                   res[k], 100.0 * rtol[k] * v->energy0_J);
        }
        tldr_sim_free(sim);
    }
    tap_ok(res[1] < 0.1 * res[0], "%s: the energy residual shrinks with the tolerance (%.2e -> %.2e J)", what, res[0],
           res[1]);
}

static void prescribed_rods(void)
{
    tldr_consistent_params p;
    tldr_consistent_params_default(&p); /* Earth, mu_s = mu_t = 0.5 */
    tldr_sim_task task;
    memset(&task, 0, sizeof task);
    task.kind = TLDR_SIM_ROLL;
    task.target_rad = 100.0;
    task.t_final_s = 2.0;
    /* every rod oscillates by +-4.5 cm around 5 cm at 3 rad/s: the tips beneath the sphere strike and push */
    waves w = {p.K, 0.05, 0.045, 3.0};
    for (int i = 0; i < p.K; i++) task.l0_m[i] = w.mean + w.amp * sin(6.283185307179586 * i / p.K);
    const double rtol[2] = {1e-6, 1e-9}, bound[2] = {1e-3, 1e-5};
    for (int k = 0; k < 2; k++) {
        tldr_sim *sim;
        const tldr_sim_verification *v = run(&p, &task, rtol[k], &w, &sim);
        if (!v) { tldr_sim_free(sim); return; }
        const double dE = v->energy_end_J - v->energy0_J;
        const double sum = v->actuator_work_J + v->contact_dissipation_J + v->friction_work_J;
        tap_diag("prescribed rods, rtol %.0e: dE %.6f J, actuator work %.6f J, contact dissipation %.6f J, friction "
                 "work %.6f J, residual %.3e J (%.2e of the scale %.4f J); %d tip touch-downs, largest contact force "
                 "%.1f N", rtol[k], dE, v->actuator_work_J, v->contact_dissipation_J, v->friction_work_J, dE - sum,
                 fabs(dE - sum) / v->energy_scale_J, v->energy_scale_J, v->touchdowns, v->contact_max_N);
        if (k == 0)
            tap_ok(v->touchdowns > 0 && v->contact_dissipation_J < 0.0 && v->friction_work_J < 0.0,
                   "prescribed rods: tips strike the ground (%d touch-downs), dissipation %.4f J and friction work "
                   "%.4f J are losses", v->touchdowns, v->contact_dissipation_J, v->friction_work_J);
        /* stated bounds, relative to the energy scale (max |E - E0| plus the absolute work terms): 1e-3 at the
         * default rtol 1e-6 (the verdict's energy_tol), 1e-5 at rtol 1e-9 */
        tap_ok(fabs(dE - sum) < bound[k] * v->energy_scale_J,
               "prescribed rods, rtol %.0e: dE = W_act + D + W_friction within %.0e of the energy scale (residual "
               "%.2e J)", rtol[k], bound[k], dE - sum);
        tldr_sim_free(sim);
    }
}

int main(void)
{
    flight(0.0, "weightless flight");
    flight(9.81, "free fall");
    prescribed_rods();
    return tap_done();
}
