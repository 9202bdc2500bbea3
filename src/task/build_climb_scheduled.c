/* Task `climb` with a fixed order of pushes (contact.sequencing scheduled): one phase per push, no complementarity.
 *
 * The schedule is derived from the geometry and the statics (contact.schedule auto; a list is refused for climbs):
 *   - rolling to the edge (task.step_distance > 0): the roll's derived schedule up to theta_e, without a brake
 *     (roll_schedule.h), mode R;
 *   - the pivot (mode E): at each pivot angle phi in (0, phi0], sampled at PIVOT_SAMPLES angles, the rod that holds
 *     the sphere with the least actuator force (model/consistent_statics.h: the quasi-static climb); its successive
 *     rods are the pivot's pushers, an angle where no rod reaches the lower ground a coast ("none").
 * Each phase is the contact-implicit climb's phase of its mode (build_climb.c: limits, step guard, shell or edge
 * support, the edge impact between the roll and the pivot) with the contacts of tldr_rod_schedule_bounds: the
 * pusher's tip stays on the ground, the other rods carry nothing. Phases of one mode are linked by continuity of
 * every state; the durations are free (at least TLDR_SCHED_MIN_PHASE_S). Started at the edge, a clock state
 * (model/clock_state.h) lets fixed-time objectives fix the sum of the durations.
 * The guess: the roll angle at the phase boundaries from the schedule (the middle of two pushers' windows while
 * rolling, the statics' switch angles while pivoting), the pusher's tip on the ground at both ends and, on the edge,
 * its static push. */
#include <math.h>
#include <stdio.h>

#include "core/constants.h"
#include "model/clock_state.h"
#include "model/consistent_implicit.h"
#include "model/consistent_statics.h"
#include "task/climb_parts.h"
#include "task/rod_phase.h"
#include "task/roll_schedule.h"

enum { PIVOT_SAMPLES = 400 };

typedef struct climb_schedule {
    int n, nroll;                  /* entries; the first nroll roll to the edge, the others pivot */
    int entry[TLDR_MAX_SCHEDULE];  /* pushing rod or TLDR_SCHEDULE_NONE */
    double b[TLDR_MAX_SCHEDULE + 1]; /* guessed roll angle at the start of entry j, b[n] at the end [rad] */
    double lambda_N[TLDR_MAX_SCHEDULE]; /* pivot entries: the static tip force at their middle angle [N] */
} climb_schedule;

static tldr_status too_long(const tldr_problem *p, tldr_error *err)
{
    return tldr_error_set(err, TLDR_ERR_INPUT, "%s: the derived climb schedule has more than %d entries",
                          p->source_path, TLDR_MAX_SCHEDULE);
}

static tldr_status derive(const tldr_problem *p, const tldr_consistent_params *cp, climb_schedule *s, tldr_error *err)
{
    const double theta_e = tldr_consistent_edge_theta(cp), phi0 = tldr_consistent_edge_phi0(cp);
    s->n = s->nroll = 0;
    if (p->task.step_distance_m > 0) {
        tldr_status st = tldr_roll_schedule_derive_to(p, theta_e, 0, s->entry, &s->nroll, err);
        if (st != TLDR_OK) return st;
        tldr_roll_schedule_boundaries(cp, s->entry, s->nroll, theta_e, s->b);
        if (!p->task.arrive_at_rest && s->entry[s->nroll - 1] != TLDR_SCHEDULE_NONE) {
            /* a coast into the edge: the impact changes the roll rate at once, and a tip on the ground there would
             * be driven into it (the jump map has no tip impulse) */
            if (s->nroll == TLDR_MAX_SCHEDULE)
                return too_long(p, err);
            s->b[s->nroll] = s->b[s->nroll - 1] + 0.8 * (theta_e - s->b[s->nroll - 1]);
            s->entry[s->nroll++] = TLDR_SCHEDULE_NONE;
        }
        s->n = s->nroll;
    }
    s->b[s->n] = theta_e;
    double lo = phi0; /* the pivot angle at which the current entry started */
    for (int k = 0; k < PIVOT_SAMPLES; k++) {
        const double phi = phi0 * (1.0 - (double)k / PIVOT_SAMPLES);
        const int rod = tldr_climb_static_push(cp, phi).rod, q = rod < 0 ? TLDR_SCHEDULE_NONE : rod;
        if (s->n > s->nroll && s->entry[s->n - 1] == q) continue;
        if (s->n == TLDR_MAX_SCHEDULE)
            return too_long(p, err);
        const double at = k == 0 ? phi0 : phi + 0.5 * phi0 / PIVOT_SAMPLES; /* between the two samples */
        if (s->n > s->nroll) {
            s->b[s->n] = theta_e + phi0 - at;
            s->lambda_N[s->n - 1] = tldr_climb_static_push(cp, 0.5 * (lo + at)).lambda_N;
        }
        lo = at;
        s->entry[s->n++] = q;
    }
    s->b[s->n] = theta_e + phi0;
    s->lambda_N[s->n - 1] = tldr_climb_static_push(cp, 0.5 * lo).lambda_N;
    if (s->nroll > 0 && !p->task.arrive_at_rest && s->entry[s->nroll] != TLDR_SCHEDULE_NONE) {
        /* and out of it: after the impact the sphere pivots on its momentum while the first pusher's tip reaches
         * the ground from a rising centre. Either coast may shrink to TLDR_SCHED_MIN_PHASE_S */
        if (s->n == TLDR_MAX_SCHEDULE)
            return too_long(p, err);
        for (int j = s->n; j > s->nroll; j--) {
            s->entry[j] = s->entry[j - 1];
            s->lambda_N[j] = s->lambda_N[j - 1];
            s->b[j + 1] = s->b[j];
        }
        s->entry[s->nroll] = TLDR_SCHEDULE_NONE;
        s->lambda_N[s->nroll] = 0.0;
        s->b[s->nroll + 1] = theta_e + 0.1 * (s->b[s->nroll + 2] - theta_e); /* over a tenth of the pusher's range */
        s->n++;
    }
    return TLDR_OK;
}

/* Extension that puts rod i's tip on the lower ground at roll angle theta in `mode`, within the stroke [m]. */
static double ground_extension(const tldr_consistent_params *cp, tldr_support_mode mode, int i, double theta)
{
    double x[2 + 2 * TLDR_CONSISTENT_MAX_RODS] = {theta};
    double cx, cy;
    tldr_consistent_centre(cp, mode, x, &cx, &cy);
    const double zeta = remainder(theta + cp->phase + TLDR_TWO_PI * i / cp->K, TLDR_TWO_PI);
    if (fabs(zeta) >= 0.5 * TLDR_PI) return cp->l_max;
    return fmin(fmax(cy / cos(zeta) - cp->r, 0.0), cp->l_max);
}

/* Guess of entry j's duration [s]: 5 s for the roll to the edge and 5 s for the pivot (the contact-implicit climb's
 * guesses; the horizon when a fixed-time objective fixes it), shared half equally, half by roll angle. */
static double duration_guess(const tldr_task *t, const climb_schedule *s, int j)
{
    const int roll = j < s->nroll, first = roll ? 0 : s->nroll, last = roll ? s->nroll : s->n;
    const double total = tldr_task_expected_duration(t, 5.0), span = s->b[last] - s->b[first];
    return total * (0.5 / (last - first) + 0.5 * (span > 0 ? (s->b[j + 1] - s->b[j]) / span : 0.0));
}

static tldr_status add_entry(tldr_task *t, const tldr_problem *p, const tldr_consistent_params *cp,
                             const tldr_model *roll_m, const tldr_model *edge_m, const climb_schedule *s, int j,
                             double t0, tldr_error *err)
{
    const int K = cp->K, roll = j < s->nroll, pusher = s->entry[j];
    const int next = j + 1 < s->n ? s->entry[j + 1] : TLDR_SCHEDULE_NONE;
    const tldr_support_mode mode = roll ? TLDR_SUPPORT_ROLL : TLDR_SUPPORT_EDGE;
    const tldr_model *m = roll ? roll_m : edge_m;
    const double theta_e = tldr_consistent_edge_theta(cp);
    char label[48];
    if (pusher == TLDR_SCHEDULE_NONE) snprintf(label, sizeof label, "%s: coast", roll ? "roll" : "pivot");
    else snprintf(label, sizeof label, "%s: rod %d pushes", roll ? "roll" : "pivot", pusher);
    tldr_phase *ph;
    tldr_status st = tldr_task_add_phase(t, m, label, mode, p->transcription.intervals, &ph, err);
    if (st != TLDR_OK) return st;
    if ((st = tldr_rod_phase_constraints(p, cp, mode, t, j, ph, m, err)) != TLDR_OK) return st;
    t->nrelaxed = 0; /* no complementarity in a scheduled phase: nothing to relax */
    /* on the edge a planted tip may slide either way; the direction matters only for tip friction */
    tldr_rod_schedule_bounds(cp, ph, m, pusher, roll || cp->mu_t != 0);
    if (!roll && j > 0) tldr_climb_pivot_push_start(p, cp, ph, pusher);
    if (roll) {
        tldr_rod_step_guard_bounds(cp, ph, m);
        tldr_rod_sphere_support(p, cp, ph, m);
        ph->x_scale[0] = fmax(theta_e, 1.0);
        if (j == 0) tldr_climb_start_retracted_at_rest(ph, K);
        else if ((st = tldr_ocp_link_all(t->spec, j, err)) != TLDR_OK) return st;
        if (j == s->nroll - 1) {
            ph->xf_lo[0] = ph->xf_hi[0] = theta_e;
            ph->xf_lo[1] = 0.0; /* rolling forward (or at rest) into the edge */
            if (p->task.arrive_at_rest) ph->xf_hi[1] = 0.0;
        }
    } else {
        if ((st = tldr_climb_edge_support(p, cp, ph, m, j == s->n - 1, err)) != TLDR_OK) return st;
        if (j == s->n - 1) tldr_climb_end_front_rods_flush(cp, theta_e + tldr_consistent_edge_phi0(cp), ph);
        if (j > s->nroll) st = tldr_ocp_link_all(t->spec, j, err);
        else if (s->nroll > 0) st = tldr_climb_link_edge(t, p, cp, j, err);
        else tldr_climb_start_at_edge_at_rest(cp, ph);
        if (st != TLDR_OK) return st;
        if (pusher != TLDR_SCHEDULE_NONE) {
            ph->u_guess[tldr_consistent_iu_lambda(K, pusher)] = s->lambda_N[j];
            ph->u_guess[tldr_consistent_iu_T(K, pusher)] = cp->mu_t * s->lambda_N[j];
        }
    }
    for (int i = 0; i < K; i++) { /* the pusher on the ground, the next one reaching it at the switch */
        const int xl = tldr_consistent_ix_l(K, i);
        ph->x_guess0[xl] = i == pusher ? ground_extension(cp, mode, i, s->b[j]) : 0.0;
        ph->x_guessf[xl] = i == pusher || i == next ? ground_extension(cp, mode, i, s->b[j + 1]) : 0.0;
        ph->x_guess0[tldr_consistent_ix_ldot(K, i)] = ph->x_guessf[tldr_consistent_ix_ldot(K, i)] = 0.0;
    }
    const double T = duration_guess(t, s, j);
    ph->duration_lo_s = TLDR_SCHED_MIN_PHASE_S;
    ph->duration_hi_s = p->horizon_s;
    ph->duration_guess_s = T;
    ph->x_guess0[0] = s->b[j];
    ph->x_guessf[0] = s->b[j + 1];
    ph->x_guess0[1] = ph->x_guessf[1] = (s->b[j + 1] - s->b[j]) / T;
    const int ic = t->clock_state; /* total time <= horizon; = horizon for fixed-time objectives (objective.c) */
    if (ic >= 0) {
        ph->x_lo[ic] = 0.0;
        ph->x_hi[ic] = p->horizon_s;
        ph->x_scale[ic] = p->horizon_s;
        ph->x_guess0[ic] = t0;
        ph->x_guessf[ic] = t0 + T;
        if (j == 0) ph->x0_lo[ic] = ph->x0_hi[ic] = 0.0;
    }
    return TLDR_OK;
}

tldr_status tldr_build_climb_scheduled(tldr_task *t, const tldr_problem *p, tldr_error *err)
{
    tldr_consistent_params cp;
    tldr_rod_params_of(p, &cp);
    tldr_status st = tldr_climb_presolve_checks(p, &cp, err);
    if (st != TLDR_OK) return st;
    if (p->contact.schedule_given)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: a climb's contact schedule is derived from its statics; "
                              "give contact.schedule: auto", p->source_path);
    if ((st = tldr_climb_task_setup(t, p, &cp, err)) != TLDR_OK) return st;
    climb_schedule s;
    if ((st = derive(p, &cp, &s, err)) != TLDR_OK) return st;
    const tldr_model *roll_m = NULL, *edge_m = NULL;
    if (s.nroll > 0 && (st = tldr_rod_model_stack(t, p, &cp, TLDR_SUPPORT_ROLL, 1, &roll_m, err)) != TLDR_OK)
        return tldr_error_prefix(err, "%s: robot.rods: ", p->source_path);
    if ((st = tldr_rod_model_stack(t, p, &cp, TLDR_SUPPORT_EDGE, 1, &edge_m, err)) != TLDR_OK)
        return tldr_error_prefix(err, "%s: robot.rods: ", p->source_path);
    if (s.nroll == 0) { /* the clock (the edge impact's map knows no clock, and a rolling climb is min_time anyway) */
        tldr_model made;
        if ((st = tldr_clock_model_create(&made, edge_m, err)) != TLDR_OK) return st;
        if (!(edge_m = tldr_task_keep(t, &made, err))) return err ? err->code : TLDR_ERR_INVALID;
        t->clock_state = edge_m->nx - 1;
    }
    t->nschedule = s.n;
    for (int j = 0; j < s.n; j++) t->schedule[j] = s.entry[j];
    t->schedule_derived = 1;
    double t0 = 0.0;
    for (int j = 0; j < s.n; j++) {
        st = add_entry(t, p, &cp, roll_m, edge_m, &s, j, t0, err);
        if (st != TLDR_OK) return tldr_error_prefix(err, "scheduled climb phase %d (rod %d): ", j, s.entry[j]);
        t0 += duration_guess(t, &s, j);
    }
    t->nrelaxed = 0;
    t->nladder = 0;
    return TLDR_OK;
}
