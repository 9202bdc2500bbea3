/* Scheduled climbs (contact.sequencing scheduled, task climb; src/task/build_climb_scheduled.c), on
 * problems/climb-scheduled.yaml (obstacle.yaml's robot and step, 10 intervals per phase):
 * - the derived schedule: the roll's derived schedule up to the edge angle and a coast into the edge; after the
 *   impact a coast, then the rods that hold the sphere with the least static force, recomputed here from the statics
 *   at another sampling; started at rest on the edge, no coasts around an impact and a clock for the durations;
 * - the solve: converged, only the scheduled rod bears on the ground in each phase and its tip stays on it, the
 *   sphere ends on the top with the centre of mass beyond the edge, the edge carries its margin;
 * - the retry ladder contact.warm_start scheduled for a climb: the scheduled solve first, the contact-implicit one
 *   from its solution (two phases made of seven), converged; ending worse than the schedule it started from, it says
 *   so in a warning. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/constants.h"
#include "model/consistent.h"
#include "model/consistent_statics.h"
#include "solve_util.h"
#include "task/roll_schedule.h"
#include "tap.h"

static int out(const tldr_model *m, const char *name) { return tldr_model_find(m, TLDR_VAR_OUTPUT, name); }

/* The pivot's pushers from the statics at `samples` angles over (0, phi0]: the distinct least-force rods in order. */
static int statics_sequence(const tldr_consistent_params *cp, int samples, int *seq)
{
    int n = 0;
    const double phi0 = tldr_consistent_edge_phi0(cp);
    for (int k = 0; k < samples; k++) {
        const int rod = tldr_climb_static_push(cp, phi0 * (1.0 - (double)k / samples)).rod;
        const int q = rod < 0 ? TLDR_SCHEDULE_NONE : rod;
        if (n == 0 || seq[n - 1] != q) seq[n++] = q;
    }
    return n;
}

static void check_derived(const tldr_problem *p)
{
    tldr_task *t = NULL;
    tldr_error err = {0};
    if (!tap_ok(tldr_task_build(&t, p, &err) == TLDR_OK, "rolling climb: the scheduled task builds (%s)", err.msg))
        return;
    const tldr_consistent_params *cp = &t->rods;
    int want[TLDR_MAX_SCHEDULE + 4], n = 0, nroll = 0;
    tldr_roll_schedule_derive_to(p, tldr_consistent_edge_theta(cp), 0, want, &nroll, &err);
    n = nroll;
    want[n++] = TLDR_SCHEDULE_NONE; /* into the edge */
    nroll = n;
    want[n++] = TLDR_SCHEDULE_NONE; /* out of the impact */
    n += statics_sequence(cp, 5000, want + n);
    int same = t->nschedule == n && t->nphases == n;
    for (int j = 0; same && j < n; j++) same = t->schedule[j] == want[j];
    char got[256] = "";
    for (int j = 0; j < t->nschedule; j++)
        snprintf(got + strlen(got), sizeof got - strlen(got), "%s%d", j ? " " : "", t->schedule[j]);
    tap_ok(same, "rolling climb: derived schedule [%s] (-1 = none): the roll's to the edge, a coast into the edge and "
                 "one out of it, then the statics' pushers (%d entries expected)", got, n);
    tap_ok(n == 7 && want[1] == 0 && want[2] == 9 && want[5] == 9 && want[6] == TLDR_SCHEDULE_NONE,
           "obstacle geometry: coast, rod 0, rod 9, coast | coast, rod 9, coast onto the top");
    int modes = 1;
    for (int j = 0; j < t->nphases; j++)
        modes &= t->phase[j].support == (j < nroll ? TLDR_SUPPORT_ROLL : TLDR_SUPPORT_EDGE);
    tap_ok(modes, "rolling phases then pivot phases (%d + %d)", nroll, t->nphases - nroll);
    tap_ok(t->phase[nroll].entry && strcmp(t->phase[nroll].entry, "edge impact") == 0,
           "the first pivot phase starts with the edge impact");
    tap_ok(t->nladder == 0 && t->nrelaxed == 0 && t->clock_state < 0,
           "a single solve: no relaxation, no homotopy, no clock (min_time)");
    tldr_task_free(t);

    tldr_problem rest = *p; /* started at rest against the edge */
    rest.task.step_distance_m = 0.0;
    if (!tap_ok(tldr_task_build(&t, &rest, &err) == TLDR_OK, "climb from the edge: the scheduled task builds (%s)",
                err.msg))
        return;
    n = statics_sequence(&t->rods, 5000, want);
    same = t->nschedule == n;
    for (int j = 0; same && j < n; j++) same = t->schedule[j] == want[j];
    const tldr_climb_push onset = tldr_climb_static_push(&t->rods, tldr_consistent_edge_phi0(&t->rods));
    tap_ok(same && t->schedule[0] == onset.rod,
           "climb from the edge: the statics' pushers only, the first the onset's rod %d (%d entries)", onset.rod, n);
    tap_ok(t->clock_state >= 0 && t->phase[0].support == TLDR_SUPPORT_EDGE && !t->phase[0].entry,
           "climb from the edge: all pivot phases, a clock state for fixed-time objectives");
    tldr_task_free(t);

    tldr_problem many = *p; /* the climb gallery's earth-16-s20-h75: 16 rods, many pushes */
    many.robot.rods.count = 16;
    many.robot.rods.stroke_m = 0.2;
    many.task.step_height_m = 0.15;
    many.world.gravity_mps2 = 9.81;
    t = NULL;
    const tldr_status built = tldr_task_build(&t, &many, &err);
    tap_ok(built == TLDR_OK && t->nphases >= 10,
           "16 rods, 0.2 m stroke, 0.15 m step: the scheduled task builds (%s; %d phases, %d objective roles)",
           err.msg, t ? t->nphases : 0, t ? t->nroles : 0);
    tldr_task_free(t);
}

/* The climb ends rolling on over the top with its last extensions held: the rods ahead of the contact and below the
 * centre (angle from the downward vertical in [-pi/2, 0] at the end) must end flush, and the post-solve check must
 * name such a rod when one is out: forced here to full stroke, with the expected roll before its tip meets the top
 * computed from the geometry (tip height (r + l) cos zeta = r). */
static void check_end_front_rods(solved *rep)
{
    const tldr_task *t = rep->task;
    const tldr_consistent_params *cp = &t->rods;
    tldr_solution *s = &rep->res.final.solution;
    tldr_phase_solution *pl = &s->phases[s->nphases - 1];
    double *xf = pl->x + (size_t)(pl->npoints - 1) * pl->nx;
    double l_ahead = 0, strike_want = INFINITY;
    int ahead = 0, rod_want = -1;
    for (int i = 0; i < cp->K; i++) {
        const double z = remainder(xf[0] + cp->phase + TLDR_TWO_PI * i / cp->K, TLDR_TWO_PI);
        if (z < -0.5 * TLDR_PI || z > 0) continue;
        ahead++;
        l_ahead = fmax(l_ahead, xf[tldr_consistent_ix_l(cp->K, i)]);
        const double strike = fmax(0.0, -z - acos(cp->r / (cp->r + cp->l_max)));
        if (rod_want < 0) { rod_want = i; strike_want = strike; } /* equal extensions: the first rod is named */
    }
    tap_ok(ahead > 0 && l_ahead <= 1e-3 + 1e-9 && solved_finding(&rep->res.findings, "end_front_rod", "rod") == -1 &&
               !strstr(rep->res.findings.warnings, "rolls on"),
           "the %d rods ahead of the contact and below the centre end flush (at most %.3g mm out) and no warning", ahead,
           1e3 * l_ahead);
    for (int i = 0; i < cp->K; i++) xf[tldr_consistent_ix_l(cp->K, i)] = cp->l_max;
    tldr_findings forced = {0};
    tldr_error err = {0};
    const int ok = t->post_solve[1](t, rep->res.final.ocp, s, &forced, &err) == TLDR_OK;
    const double rod = solved_finding(&forced, "end_front_rod", "rod"), strike = solved_finding(&forced, "end_front_rod",
                                                                                   "strikes_after_rad");
    tap_ok(ok && rod == rod_want && fabs(strike - strike_want) < 1e-12 && strstr(forced.warnings, "rolls on"),
           "rods forced to full stroke at the end: rod %.0f named (want %d), its tip meets the top after %.4f rad "
           "(want %.4f) (%s)", rod, rod_want, strike, strike_want, forced.warnings);
}

static void check_solve(const tldr_problem *p)
{
    solved rep;
    const tldr_status st = solve_problem(p, &rep);
    tap_ok(st == TLDR_OK, "scheduled climb solved (%s; %d iterations, objective %.9f)", rep.err.msg,
           rep.res.record.iterations, rep.res.final.solution.objective);
    if (st != TLDR_OK) {
        solved_free(&rep);
        return;
    }
    const tldr_task *t = rep.task;
    const tldr_solution *s = solved_solution(&rep);
    const tldr_consistent_params *cp = &t->rods;
    const int K = cp->K;
    const double Mg = cp->M * cp->g;
    double lam_other = 0.0, gap_pusher = 0.0, lam_pusher = 0.0, rn_min = INFINITY, start_max = 0.0;
    int starts = 0;
    for (int j = 0; j < s->nphases; j++) {
        const tldr_phase_solution *ps = &s->phases[j];
        const tldr_model *m = tldr_task_phase_model(t, j);
        const int pusher = t->schedule[j], rn = out(m, "R_n");
        if (j > 0 && pusher >= 0 && t->phase[j].support == TLDR_SUPPORT_EDGE) { /* a push taking over in the pivot */
            start_max = fmax(start_max, ps->u[tldr_consistent_iu_lambda(K, pusher)]);
            starts++;
        }
        for (int q = 0; q < ps->npoints; q++) {
            const double *u = ps->u + (size_t)q * ps->nu, *c = ps->c + (size_t)q * ps->nc;
            for (int i = 0; i < K; i++) {
                const double lam = u[tldr_consistent_iu_lambda(K, i)];
                char name[32];
                snprintf(name, sizeof name, "gap_%d", i);
                if (i == pusher) {
                    gap_pusher = fmax(gap_pusher, fabs(c[out(m, name)]));
                    lam_pusher = fmax(lam_pusher, lam);
                } else {
                    lam_other = fmax(lam_other, fabs(lam));
                }
            }
            if (rn >= 0) rn_min = fmin(rn_min, c[rn]);
        }
    }
    tap_ok(lam_other == 0.0, "only the scheduled rod bears on the ground in each phase (others: %.3g N)", lam_other);
    tap_ok(gap_pusher <= 1e-7, "the scheduled rod's tip stays on the ground in its phase (worst gap %.2e m)",
           gap_pusher);
    tap_ok(lam_pusher > 0.1 * Mg, "the scheduled rods push (peak %.2f N)", lam_pusher);
    /* the cap binds (uncapped, rod 9 started with 32.7 N = 0.81 M g) */
    const double cap = p->limits.pivot_push_start * Mg;
    tap_ok(starts >= 1 && start_max <= cap + 1e-6 * Mg && start_max >= cap - 1e-3 * Mg,
           "a push taking over in the pivot starts at limits.pivot_push_start M g at most, and the cap binds (%d such "
           "starts, the largest %.3f N, cap %.3f N)", starts, start_max, cap);
    tap_ok(rn_min >= t->rods.M * t->rods.g * p->limits.min_edge_force - 1e-6 * Mg,
           "the edge carries at least limits.min_edge_force of the weight (min R_n %.4g N)", rn_min);
    const int last = s->nphases - 1;
    const tldr_phase_solution *pl = &s->phases[last];
    const double *xf = pl->x + (size_t)(pl->npoints - 1) * pl->nx;
    const double phi_end = tldr_consistent_edge_phi0(cp) - (xf[0] - tldr_consistent_edge_theta(cp));
    const double xcm = pl->c[(size_t)(pl->npoints - 1) * pl->nc + out(tldr_task_phase_model(t, last), "x_cm")];
    tap_ok(fabs(phi_end) < 1e-8 && xcm >= cp->x_e - 1e-7,
           "ends on the top (phi = %.2e rad) with the centre of mass beyond the edge (x_cm - x_e = %.3g m)", phi_end,
           xcm - cp->x_e);
    check_end_front_rods(&rep);
    /* measured: 3.57914698 s in 117 iterations with the soft approach to the step (3.57914230 s in 121 before it,
     * 3.57264569 s without the between-points back-off of the force ceiling and the edge cones, 3.50795514 s without
     * the push-start cap either; the contact-implicit obstacle.yaml: 3.69157178 s) */
    tap_ok(fabs(s->objective - 3.57914698) < 1e-5 * 3.57914698, "objective %.9f s (measured 3.57914698 s)",
           s->objective);
    solved_free(&rep);

    tldr_problem warm = *p;
    warm.contact.sequencing = TLDR_SEQ_IMPLICIT;
    warm.contact.warm_start = TLDR_WARM_SCHEDULED;
    const tldr_status wst = solve_problem(&warm, &rep);
    const tldr_warm_record *w = &rep.res.record.warm;
    tap_ok(wst == TLDR_OK && w->attempted && w->solved && w->used && w->nphases == 7 &&
               rep.res.final.solution.nphases == 2,
           "warm_start scheduled: the 7-phase scheduled solution starts the 2-phase implicit climb, which converges "
           "(%s; %d + %d iterations, objective %.6f s after %.6f s scheduled)", rep.err.msg, w->iterations,
           rep.res.record.iterations, rep.res.final.solution.objective, w->objective);
    const double J = rep.res.final.solution.objective;
    const int worse = wst == TLDR_OK && w->objective < J - 1e-6 * fabs(J);
    const char *said = "the scheduled solution that started this solve was better";
    const int warned = strstr(rep.res.findings.warnings, said) != NULL;
    tap_ok(worse && warned, "the implicit climb ends worse than its scheduled start, and a warning says so (%s)",
           rep.res.findings.warnings);
    solved_free(&rep);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_climb_schedule PROBLEMS_DIR");
        return tap_done();
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/climb-scheduled.yaml", argv[1]);
    tldr_problem p;
    tldr_error err = {0};
    if (!tap_ok(tldr_problem_load(path, &p, &err) == TLDR_OK, "%s loads (%s)", path, err.msg)) return tap_done();
    check_derived(&p);
    check_solve(&p);
    return tap_done();
}
