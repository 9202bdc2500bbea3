/* Test helper: the hand-made push program of synthetic.h. */
#include "synthetic.h"

#include <math.h>
#include <string.h>

#define TWO_PI 6.283185307179586

/* Rolling inertia about the contact point with every rod's point mass (rod 0 at extension l0). */
static double rolling_inertia(const tldr_consistent_params *p, double theta, double l0)
{
    double I = p->I0 + p->M * p->r * p->r;
    for (int i = 0; i < p->K; i++) {
        const double z = theta + p->phase + TWO_PI * i / p->K, rho = p->rho0 + (i == 0 ? l0 : 0.0);
        I += p->m_r * (p->r * p->r + rho * rho - 2.0 * p->r * rho * cos(z));
    }
    return I;
}

/* theta_dd during the push (tip on the ground, massless-rod force balance). */
static double push_accel(const synth *s, double theta)
{
    const tldr_consistent_params *p = &s->p;
    const double z = theta + p->phase, l = p->r / cos(z) - p->r;
    const double lam = s->F_push / (cos(z) + p->mu_t * sin(z));
    return lam * p->r * tan(z) / rolling_inertia(p, theta, l);
}

int synth_build(synth *s)
{
    const tldr_consistent_params *p = &s->p;
    const double r = p->r, z0 = s->theta0 + p->phase, l_touch = r / cos(z0) - r;
    const double m_tot = p->M + p->K * p->m_r, W = m_tot * p->g;
    s->dt = 1e-3;
    s->n = 0;
    double t = 0.0, th = s->theta0, thd = 0.0, l = 0.0;
    int phase = 0; /* 0 touch, 1 push, 2 retract/coast */
    const double acc = 1.0; /* the rod's setpoint acceleration [m/s^2] (a real schedule's rates are continuous) */
    double vs = 0.0;        /* setpoint speed of the touch and retract phases */
    s->t_touch = NAN;
    s->t_push_end = NAN;
    while (s->n < SYNTH_MAX) {
        const int k = s->n++;
        double v = 0.0, F = 0.0, N = W;
        if (phase == 0) {
            if (k) {
                const double v1 = fmin(vs + acc * s->dt, s->v_touch);
                l += 0.5 * (vs + v1) * s->dt;
                vs = v1;
            }
            v = vs;
            if (l >= l_touch) { l = l_touch; phase = 1; s->t_touch = t; }
        }
        if (phase == 1) {
            const double z = th + p->phase;
            l = r / cos(z) - r;
            v = r * sin(z) / (cos(z) * cos(z)) * thd;
            F = s->F_push;
            N = W - F / (cos(z) + p->mu_t * sin(z));
            if (z >= s->zeta_end) { phase = 2; s->t_push_end = t; vs = v; }
        }
        if (phase == 2) {
            if (t > s->t_push_end) {
                const double v1 = fmax(vs - acc * s->dt, -s->v_retract);
                l = fmax(l + 0.5 * (vs + v1) * s->dt, 0.0);
                vs = l > 0.0 ? v1 : 0.0;
            }
            v = vs;
            F = 0.0;
            N = W;
        }
        s->t[k] = t; s->th[k] = th; s->thd[k] = thd; s->l[k] = l; s->v[k] = v; s->F[k] = F; s->N[k] = N;
        if (t >= s->t_final - 1e-12) break;
        /* advance the plan's roll: RK4 while pushing, coasting otherwise */
        if (phase == 1) {
            const double h = s->dt;
            const double k1a = thd, k1b = push_accel(s, th);
            const double k2a = thd + 0.5 * h * k1b, k2b = push_accel(s, th + 0.5 * h * k1a);
            const double k3a = thd + 0.5 * h * k2b, k3b = push_accel(s, th + 0.5 * h * k2a);
            const double k4a = thd + h * k3b, k4b = push_accel(s, th + h * k3a);
            th += h / 6.0 * (k1a + 2 * k2a + 2 * k3a + k4a);
            thd += h / 6.0 * (k1b + 2 * k2b + 2 * k3b + k4b);
        } else if (phase == 2) {
            th += s->dt * thd;
        }
        t += s->dt;
    }
    return (s->n < SYNTH_MAX && !isnan(s->t_push_end)) ? 0 : -1;
}

void synth_task(const synth *s, double margin_rad, tldr_sim_task *task)
{
    memset(task, 0, sizeof *task);
    task->kind = TLDR_SIM_ROLL;
    task->t_final_s = s->t[s->n - 1];
    task->target_rad = s->th[s->n - 1] - margin_rad;
    task->end_at_rest = 0;
    task->theta0_rad = s->theta0;
}

static int locate(const synth *s, double t, double *w)
{
    double x = t / s->dt;
    int k = (int)floor(x);
    if (k < 0) { *w = 0.0; return 0; }
    if (k >= s->n - 1) { *w = 1.0; return s->n - 2; }
    *w = x - k;
    return k;
}

tldr_status synth_setpoints(void *ctx, double t, tldr_sim_setpoint *sp, tldr_error *err)
{
    (void)err;
    const synth *s = ctx;
    double w;
    const int k = locate(s, t, &w);
    for (int i = 0; i < s->p.K; i++) sp[i] = (tldr_sim_setpoint){0.0, 0.0, 0.0};
    sp[0].l_m = (1 - w) * s->l[k] + w * s->l[k + 1];
    sp[0].v_mps = (1 - w) * s->v[k] + w * s->v[k + 1];
    sp[0].F_N = (1 - w) * s->F[k] + w * s->F[k + 1];
    return TLDR_OK;
}

tldr_status synth_plan(void *ctx, double t, tldr_sim_plan_point *p, tldr_error *err)
{
    (void)err;
    const synth *s = ctx;
    double w;
    const int k = locate(s, t, &w);
    memset(p, 0, sizeof *p);
    p->theta_rad = (1 - w) * s->th[k] + w * s->th[k + 1];
    p->theta_dot_radps = (1 - w) * s->thd[k] + w * s->thd[k + 1];
    p->l_m[0] = (1 - w) * s->l[k] + w * s->l[k + 1];
    p->support_N = (1 - w) * s->N[k] + w * s->N[k + 1];
    p->support = TLDR_SUPPORT_ROLL;
    return TLDR_OK;
}
