/* Task `roll` with the consistent rod model (mode R), scheduled sequencing: one phase per schedule entry.
 *
 * Phase j, pusher s = entry[j] (or none):
 *   gap_s = 0 (path equality: its tip stays on the ground, so l_s follows theta), lambda_s >= 0, T_s = mu_t lambda_s,
 *   vt_s <= 0 (at gap = 0, vt = -r theta_dot tan^2 zeta: the tip slides backward, where T = +mu_t lambda is the
 *   Coulomb force on the robot; vt <= 0 is theta_dot >= 0);
 *   every other rod: lambda_i = T_i = 0 (control bounds), gap_i >= 0, its tip-cone row dropped (0 = 0).
 * No complementarity, so the relaxed outputs tldr_rod_phase_constraints registers (lamgap_i, lam_vt_i) are unbounded
 * here and the task's relaxed list is cleared: a single solve, no homotopy. Everything else (limits, N_s >= 0, the sphere
 * cone, objective, regulariser, scales) is the contact-implicit roll's, phase by phase. Phases are linked by
 * continuity of every state; a clock state (model/clock_state.h) makes the durations sum to the horizon. */
#include <math.h>
#include <stdio.h>

#include "core/constants.h"
#include "model/clock_state.h"
#include "model/consistent_implicit.h"
#include "task/rod_phase.h"
#include "task/roll_schedule.h"

/* Extension that puts rod `rod`'s tip on flat ground at roll angle theta, clamped to the stroke (used for guesses). */
static double ground_extension(const tldr_consistent_params *cp, int rod, double theta)
{
    double z = remainder(theta + cp->phase + TLDR_TWO_PI * rod / cp->K, TLDR_TWO_PI);
    if (fabs(z) >= 1.5) return cp->l_max;
    return fmin(fmax(cp->r / cos(z) - cp->r, 0.0), cp->l_max);
}

/* Guess of phase j's duration [s]: half the time shared equally, half by roll angle, out of 10 s (min_time, as the
 * contact-implicit roll) or the horizon (fixed-time objectives; the guesses then sum to it). */
static double duration_guess(const tldr_task *t, const tldr_problem *p, const double *b, int j, int n)
{
    const double total = tldr_task_expected_duration(t, fmin(10.0, p->horizon_s));
    return total * (0.5 / n + 0.5 * (b[j + 1] - b[j]) / b[n]);
}

static tldr_status schedule_phase(const tldr_problem *p, const tldr_consistent_params *cp, tldr_task *t,
                                  const tldr_model *m, int j, const int *entry, int n, const double *b,
                                  tldr_error *err)
{
    const int pusher = entry[j], next = j + 1 < n ? entry[j + 1] : TLDR_SCHEDULE_NONE;
    const double target = b[n];
    const int K = cp->K;
    tldr_phase *ph;
    char label[40];
    if (pusher == TLDR_SCHEDULE_NONE) snprintf(label, sizeof label, "coast");
    else snprintf(label, sizeof label, "rod %d pushes", pusher);
    tldr_status st = tldr_task_add_phase(t, m, label, TLDR_SUPPORT_ROLL, p->transcription.intervals, &ph, err);
    if (st != TLDR_OK) return st;
    if ((st = tldr_rod_phase_constraints(p, cp, TLDR_SUPPORT_ROLL, t, j, ph, m, err)) != TLDR_OK) return st;
    t->nrelaxed = 0; /* no complementarity in a scheduled phase: nothing to relax */
    tldr_rod_schedule_bounds(cp, ph, m, pusher, 1); /* gap = 0 gives vt = -r theta_dot tan^2 zeta */
    for (int i = 0; i < K; i++) {
        const int xl = tldr_consistent_ix_l(K, i);
        /* guess: the pusher on the ground, the next one reaching it at the switch, the others retracted */
        ph->x_guess0[xl] = i == pusher ? ground_extension(cp, i, b[j]) : 0.0;
        ph->x_guessf[xl] = i == pusher || i == next ? ground_extension(cp, i, b[j + 1]) : 0.0;
        ph->x_guess0[tldr_consistent_ix_ldot(K, i)] = ph->x_guessf[tldr_consistent_ix_ldot(K, i)] = 0.0;
    }
    tldr_rod_sphere_support(p, cp, ph, m);
    ph->x_scale[0] = fmax(target, 1.0);
    /* durations free in [TLDR_SCHED_MIN_PHASE_S, horizon]; fixed total time through the clock state */
    double t0 = 0.0;
    for (int k = 0; k < j; k++) t0 += duration_guess(t, p, b, k, n);
    const double T = duration_guess(t, p, b, j, n);
    ph->duration_lo_s = TLDR_SCHED_MIN_PHASE_S;
    ph->duration_hi_s = p->horizon_s;
    ph->duration_guess_s = T;
    const int ic = t->clock_state; /* total time <= horizon; = horizon for fixed-time objectives (objective.c) */
    ph->x_lo[ic] = 0.0;
    ph->x_hi[ic] = p->horizon_s;
    ph->x_scale[ic] = p->horizon_s;
    ph->x_guess0[ic] = t0;
    ph->x_guessf[ic] = t0 + T;
    ph->x_guess0[0] = b[j];
    ph->x_guessf[0] = b[j + 1];
    ph->x_guess0[1] = ph->x_guessf[1] = (b[j + 1] - b[j]) / T;
    if (j == 0) { /* from rest, rods retracted */
        for (int i = 0; i < m->nx; i++) ph->x0_lo[i] = ph->x0_hi[i] = 0.0;
    } else if ((st = tldr_ocp_link_all(t->spec, j, err)) != TLDR_OK) {
        return st;
    }
    if (j == n - 1) { /* at the target, at rest if asked */
        ph->xf_lo[0] = ph->xf_hi[0] = target;
        if (p->task.end_at_rest) {
            ph->xf_lo[1] = ph->xf_hi[1] = 0.0;
            for (int i = 0; i < K; i++) ph->xf_lo[tldr_consistent_ix_ldot(K, i)] = ph->xf_hi[tldr_consistent_ix_ldot(K, i)] = 0.0;
            tldr_rod_rest_equilibrium_bounds(cp, ph, m);
        }
    }
    return TLDR_OK;
}

tldr_status tldr_build_roll_scheduled(tldr_task *t, const tldr_problem *p, tldr_error *err)
{
    int entry[TLDR_MAX_SCHEDULE], n = p->contact.schedule_len;
    tldr_status st = TLDR_OK;
    if (p->contact.schedule_given) for (int j = 0; j < n; j++) entry[j] = p->contact.schedule[j];
    else st = tldr_roll_schedule_derive(p, entry, &n, err);
    if (st != TLDR_OK) return st;
    if (n < 1 || n > TLDR_MAX_SCHEDULE)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: contact.schedule: %d entries (1..%d)", p->source_path, n,
                              TLDR_MAX_SCHEDULE);
    tldr_consistent_params cp;
    tldr_rod_params_of(p, &cp);
    for (int j = 0; j < n; j++)
        if (entry[j] != TLDR_SCHEDULE_NONE && (entry[j] < 0 || entry[j] >= cp.K))
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s: contact.schedule[%d] = %d is not a rod (0..%d)",
                                  p->source_path, j, entry[j], cp.K - 1);
    /* the contact-implicit roll's model stack, wrapped with the clock */
    const tldr_model *rods;
    st = tldr_rod_model_stack(t, p, &cp, TLDR_SUPPORT_ROLL, 0, &rods, err);
    if (st != TLDR_OK) return tldr_error_prefix(err, "%s: robot.rods: ", p->source_path);
    tldr_model made;
    if ((st = tldr_clock_model_create(&made, rods, err)) != TLDR_OK) return st;
    const tldr_model *m = tldr_task_keep(t, &made, err);
    if (!m) return err ? err->code : TLDR_ERR_INVALID;
    if (p->task.end_at_rest && (st = tldr_rod_rest_equilibrium(t, &cp, &m, err)) != TLDR_OK) return st;
    t->clock_state = m->nx - 1;
    t->has_rods = 1;
    t->rods = cp;
    t->post_solve[t->npost++] = tldr_rod_energy_report;
    t->post_solve[t->npost++] = tldr_rod_idle_tip_report;
    t->nschedule = n;
    for (int j = 0; j < n; j++) t->schedule[j] = entry[j];
    t->schedule_derived = !p->contact.schedule_given;
    const double target = p->task.target_roll_given ? p->task.target_roll_rad : p->task.distance_m / cp.r;
    t->target_roll_rad = target;
    double b[TLDR_MAX_SCHEDULE + 1];
    tldr_roll_schedule_boundaries(&cp, entry, n, target, b);
    for (int j = 0; j < n; j++) {
        st = schedule_phase(p, &cp, t, m, j, entry, n, b, err);
        if (st != TLDR_OK) return tldr_error_prefix(err, "scheduled phase %d (rod %d): ", j, entry[j]);
    }
    t->nrelaxed = 0;
    t->nladder = 0;
    return TLDR_OK;
}
