/* Scheduled (fixed-order) contact mode for rod rolls, and its use as a warm start of the contact-implicit solve.
 * The robot of tests/app/test_rod_tasks.c (10 rods, 0.1 m stroke, 50 N, Earth), a 0.5 rad min-time roll to rest.
 * - the derived schedule is what the geometry says (cases worked by hand below, no solve);
 * - scheduled solves (derived and explicit schedules): converged, target reached at rest, only the scheduled rod
 *   pushes in each phase and its gap is 0 there, every bound holds at the collocation points;
 * - the contact-implicit optimum on N intervals against the scheduled one on N per phase: the implicit rolls carry
 *   the neighbour rows (docs/ocp.md 5e: a rod's force starts a mesh interval after its gap closes and ends one before
 *   it opens), so their touch-downs and lift-offs sit on the mesh while the scheduled phases place them exactly;
 *   the scheduled optimum is the better one and the gap is pinned at what was measured;
 * - implicit warm-started from the scheduled solution: converges, iterations with and without (tap_diag), objective
 *   within the measured spread of the cold one. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "model/consistent.h"
#include "solve_util.h"
#include "tap.h"
#include "task/roll_schedule.h"

/* refine_tol 0: the scheduled solve has no mesh refinement, so the implicit one is compared on the same mesh */
static const char *yaml =
    "name: t\n"
    "robot:\n"
    "  radius: 0.4\n"
    "  mass: 25.0\n"
    "  rods: {count: 10, stroke: 0.1, max_speed: 0.1, max_force: 50.0, moving_mass: 0.1}\n"
    "task:\n"
    "  type: roll\n"
    "  target_roll: 0.5\n"
    "horizon: %s\n"
    "objective: %s\n"
    "regularization: 1e-4\n"
    "transcription: {method: trapezoid, intervals: %d, refine_tol: 0}\n"
    "contact: {sequencing: %s, schedule: %s, warm_start: %s}\n";

static const char *objective = "min_time", *horizon = "60";

static int parse(tldr_problem *p, int N, const char *seq, const char *schedule, const char *warm)
{
    char text[1024];
    snprintf(text, sizeof text, yaml, horizon, objective, N, seq, schedule, warm);
    tldr_error err = {0};
    if (tldr_problem_parse_string(text, "sched-test", p, &err) == TLDR_OK) return 1;
    tap_diag("parse: %s", err.msg);
    return 0;
}

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Derived schedules worked by hand. Rod i is straight down (zeta_i = 0) at theta = -(phase + 2 pi i/K) mod 2 pi and
 * can push for zeta_i in (0, zeta_max), zeta_max = acos(0.4/0.5) = 0.6435 rad. K = 10, phase 0: rod 1 is down at
 * theta = -0.6283 (so at the start zeta_1 = 0.6283 < zeta_max: in its window, within reach), rod 0 at 0, rod 9 at
 * 0.6283, rod 8 at 1.2566.
 *   target 0.5: rods 1, 0; rod 1 must extend first (coast); brake rod 9 (0.6283 - 0.5 = 0.128 < zeta_max):
 *                                                                                       [none, 1, 0, 9]
 *   target 1.0: rods 1, 0, 9 (0.628 < 1); brake rod 8 (1.2566 - 1 = 0.257):              [none, 1, 0, 9, 8]
 *   target 1.0, end_at_rest false: no brake:                                             [none, 1, 0, 9]
 *   phase 0.1, target 1.0: rod 0 down at -0.1 (in reach), rod 1 at -0.7283 (zeta_1(0) = 0.728 > zeta_max: out of
 *   reach), rod 9 at 0.5283, brake rod 8 at 1.1566 (0.157):                               [none, 0, 9, 8]
 *   K = 9 (2 pi/9 = 0.698 > zeta_max), target 0.5: rod 1 out of reach at the start, rod 0 straight down (no coast),
 *   brake rod 8 at 0.698 (0.198):                                                         [0, 8] */
static void check_derived(void)
{
    static const struct { const char *extra; int n, want[5]; } cases[] = {
        {"task: {type: roll, target_roll: 0.5}", 4, {TLDR_SCHEDULE_NONE, 1, 0, 9}},
        {"task: {type: roll, target_roll: 1.0}", 5, {TLDR_SCHEDULE_NONE, 1, 0, 9, 8}},
        {"task: {type: roll, target_roll: 1.0, end_at_rest: false}", 4, {TLDR_SCHEDULE_NONE, 1, 0, 9}},
        {"task: {type: roll, target_roll: 1.0}\nrobot: {radius: 0.4, mass: 25, rods: {count: 10, stroke: 0.1, "
         "max_force: 50, phase: 0.1}}", 4, {TLDR_SCHEDULE_NONE, 0, 9, 8}},
        {"task: {type: roll, target_roll: 0.5}\nrobot: {radius: 0.4, mass: 25, rods: {count: 9, stroke: 0.1, "
         "max_force: 50}}", 2, {0, 8}},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        char text[512];
        const char *robot = strstr(cases[c].extra, "robot:") ? "" : "robot: {radius: 0.4, mass: 25, rods: {count: 10, "
                                                                     "stroke: 0.1, max_force: 50}}\n";
        snprintf(text, sizeof text, "%s%s\ncontact: {sequencing: scheduled}\n", robot, cases[c].extra);
        tldr_problem p;
        tldr_error err = {0};
        int e[TLDR_MAX_SCHEDULE], n = 0, same = 0;
        if (tldr_problem_parse_string(text, "derive", &p, &err) == TLDR_OK &&
            tldr_roll_schedule_derive(&p, e, &n, &err) == TLDR_OK) {
            same = n == cases[c].n;
            for (int j = 0; same && j < n; j++) same = e[j] == cases[c].want[j];
        }
        char got[128] = "";
        for (int j = 0, o = 0; j < n && o < 100; j++) o += snprintf(got + o, sizeof got - (size_t)o, "%d ", e[j]);
        tap_ok(same, "derived schedule case %zu: got [%s] (-1 = none) %s", c, got, err.msg);
    }
}

/* Worst violation (relative to the quantity's scale) of every finite bound at every collocation point, per phase's
 * own bounds; and the scheduled-contact pattern: non-pushers exactly lambda = 0, pusher gap 0. */
typedef struct sched_check {
    double worst_bound;  /* relative */
    char what[96];
    double lam_other;    /* largest lambda of a rod not scheduled in that phase [N] */
    double gap_pusher;   /* largest |gap| of the pusher [m] */
    double lam_pusher;   /* largest lambda of any pusher [N] */
} sched_check;

static void note(sched_check *c, double viol, double scale, const char *name, int phase, int q)
{
    if (viol / scale > c->worst_bound) {
        c->worst_bound = viol / scale;
        snprintf(c->what, sizeof c->what, "%s in phase %d point %d", name, phase, q);
    }
}

static void check_solution(const solved *rep, sched_check *c)
{
    memset(c, 0, sizeof *c);
    const tldr_model *m = tldr_task_phase_model(rep->task, 0);
    const tldr_consistent_params *cp = &rep->task->rods;
    const int K = cp->K;
    const double Mg = cp->M * cp->g;
    for (int j = 0; j < rep->res.final.solution.nphases; j++) {
        const tldr_phase_solution *ps = &rep->res.final.solution.phases[j];
        const tldr_phase *ph = tldr_ocp_phase_const(rep->res.final.ocp, j);
        const int s = rep->task->schedule[j];
        for (int q = 0; q < ps->npoints; q++) {
            const double *x = ps->x + (size_t)q * ps->nx, *u = ps->u + (size_t)q * ps->nu, *y = ps->c + (size_t)q * ps->nc;
            for (int i = 0; i < m->nx; i++) {
                double sc = i < 2 ? 1.0 : (i < 2 + K ? cp->l_max : cp->v_max);
                note(c, fmax(ph->x_lo[i] - x[i], x[i] - ph->x_hi[i]), sc, m->ops->var_info(m, TLDR_VAR_STATE, i).name, j, q);
            }
            for (int i = 0; i < m->nu; i++) {
                double sc = i < K ? 1.0 : (i < 3 * K ? Mg : cp->g / cp->r); /* ldd [m/s^2], forces, theta_ddot */
                note(c, fmax(ph->u_lo[i] - u[i], u[i] - ph->u_hi[i]), sc, m->ops->var_info(m, TLDR_VAR_CONTROL, i).name, j, q);
            }
            for (int o = 0; o < m->nc; o++) {
                if (!isfinite(ph->c_lo[o]) && !isfinite(ph->c_hi[o])) continue;
                const char *nm = m->ops->var_info(m, TLDR_VAR_OUTPUT, o).name;
                double sc = strncmp(nm, "gap", 3) == 0 ? cp->r : strncmp(nm, "vt_", 3) == 0 ? cp->v_max
                          : strncmp(nm, "F_", 2) == 0 ? cp->F_max : strncmp(nm, "eom", 3) == 0 ? Mg * cp->r : Mg;
                note(c, fmax(ph->c_lo[o] - y[o], y[o] - ph->c_hi[o]), sc, nm, j, q);
            }
            for (int i = 0; i < K; i++) {
                const double lam = u[tldr_consistent_iu_lambda(K, i)];
                if (i == s) {
                    char nm[16];
                    snprintf(nm, sizeof nm, "gap_%d", i);
                    c->gap_pusher = fmax(c->gap_pusher, fabs(y[tldr_model_find(m, TLDR_VAR_OUTPUT, nm)]));
                    c->lam_pusher = fmax(c->lam_pusher, lam);
                } else {
                    c->lam_other = fmax(c->lam_other, fabs(lam));
                }
            }
        }
    }
}

/* Which rods pushed when: per phase, its pusher, duration, peak lambda and when that phase ran. */
static void diag_phases(const char *label, const solved *rep)
{
    const int K = rep->task->rods.K;
    const int *entry = rep->task->schedule;
    for (int j = 0; j < rep->res.final.solution.nphases; j++) {
        const tldr_phase_solution *ps = &rep->res.final.solution.phases[j];
        double peak = 0, th0 = ps->x[0], th1 = ps->x[(size_t)(ps->npoints - 1) * ps->nx];
        for (int q = 0; q < ps->npoints && entry[j] >= 0; q++)
            peak = fmax(peak, ps->u[(size_t)q * ps->nu + tldr_consistent_iu_lambda(K, entry[j])]);
        tap_diag("%s: phase %d rod %2d  t = [%.4f, %.4f] s  theta = [%.4f, %.4f] rad  peak lambda %.2f N", label, j,
                 entry[j], ps->t0_s, ps->t0_s + ps->duration_s, th0, th1, peak);
    }
}

static int solve_scheduled(const char *label, const char *schedule, int N, solved *rep)
{
    tldr_problem p;
    memset(rep, 0, sizeof *rep);
    if (!parse(&p, N, "scheduled", schedule, "none")) return 0;
    double t0 = wall();
    tldr_status st = solve_problem(&p, rep);
    double dt = wall() - t0;
    if (!tap_ok(st == TLDR_OK && rep->res.solved, "%s: solved (%d phases, %d iterations, %.2f s wall)", label,
                rep->task ? rep->task->nschedule : 0, rep->res.record.iterations, dt))
        tap_diag("%s", rep->err.msg);
    if (st != TLDR_OK) return 0;
    const tldr_solution *s = &rep->res.final.solution;
    const tldr_phase_solution *last = &s->phases[s->nphases - 1];
    const double *xf = last->x + (size_t)(last->npoints - 1) * last->nx;
    tap_ok(s->nphases == rep->task->nschedule, "%s: one phase per schedule entry (%d)", label, s->nphases);
    tap_close(xf[0], 0.5, 1e-8, "%s: reaches the target roll", label);
    tap_ok(fabs(xf[1]) < 1e-8, "%s: ends at rest (theta_dot %.2e)", label, xf[1]);
    sched_check c;
    check_solution(rep, &c);
    tap_ok(c.worst_bound <= 1e-6, "%s: every bound holds at the points (worst %.2e of scale: %s)", label,
           c.worst_bound, c.what);
    tap_ok(c.lam_other == 0.0, "%s: only the scheduled rod has lambda > 0 in each phase (others: %.3g N)", label,
           c.lam_other);
    /* 1e-7 m: Ipopt's tolerance on the scaled gap equality (measured 1.4e-8 m with the push-room rows) */
    tap_ok(c.gap_pusher <= 1e-7, "%s: the scheduled rod's gap is 0 in its phase (worst %.2e m)", label, c.gap_pusher);
    tap_ok(c.lam_pusher > 1.0, "%s: the scheduled rods did push (peak %.2f N)", label, c.lam_pusher);
    tap_diag("%s: objective %.9f, final time %.6f s, %d iterations, %.2f s Ipopt", label, s->objective,
             s->final_time_s, rep->res.record.iterations, rep->res.record.solve_seconds);
    diag_phases(label, rep);
    return 1;
}

int main(void)
{
    const int N = 25;
    check_derived();

    solved rep;
    double obj_auto = NAN, obj_09 = NAN, obj_coast = NAN;
    int it_sched = 0;
    if (solve_scheduled("scheduled auto", "auto", N, &rep)) {
        const tldr_task *t = rep.task;
        tap_ok(t->schedule_derived && t->nschedule == 4 && t->schedule[0] == TLDR_SCHEDULE_NONE &&
                   t->schedule[1] == 1 && t->schedule[2] == 0 && t->schedule[3] == 9,
               "the solve used the derived schedule [none, 1, 0, 9]");
        obj_auto = rep.res.final.solution.objective;
    }
    solved_free(&rep);
    /* without the early push of rod 1 (already in its window at the start), braking with rod 9 in front */
    if (solve_scheduled("scheduled [0, 9]", "[0, 9]", N, &rep)) obj_09 = rep.res.final.solution.objective;
    solved_free(&rep);
    /* the same, braking by leverage only (a coast) */
    if (solve_scheduled("scheduled [0, none]", "[0, none]", N, &rep)) obj_coast = rep.res.final.solution.objective;
    solved_free(&rep);
    tap_ok(obj_auto < obj_09 && obj_09 < obj_coast, "rod 1's early push and a braking rod both pay: %.4f < %.4f < "
           "%.4f s", obj_auto, obj_09, obj_coast);

    /* contact-implicit, cold (full homotopy) and warm-started from the derived schedule's solution */
    tldr_problem p;
    double obj_cold = NAN, obj_warm = NAN;
    int it_cold = 0, it_warm = 0;
    if (parse(&p, N, "implicit", "auto", "none")) {
        double t0 = wall();
        tldr_status st = solve_problem(&p, &rep);
        tap_ok(st == TLDR_OK, "implicit cold: solved (%d iterations over %d homotopy steps, %.2f s wall) %s",
               rep.res.record.iterations, rep.res.record.nsteps, wall() - t0, st == TLDR_OK ? "" : rep.err.msg);
        if (st == TLDR_OK) obj_cold = rep.res.final.solution.objective, it_cold = rep.res.record.iterations;
        solved_free(&rep);
    }
    if (parse(&p, N, "implicit", "auto", "scheduled")) {
        double t0 = wall();
        tldr_status st = solve_problem(&p, &rep);
        const tldr_warm_record *w = &rep.res.record.warm;
        tap_ok(st == TLDR_OK && w->used && rep.res.record.nsteps == 1,
               "implicit warm: one solve at eps_final from the scheduled solution (%d + %d iterations, %.2f s wall) "
               "%s %s", w->iterations, rep.res.record.iterations, wall() - t0, st == TLDR_OK ? "" : rep.err.msg,
               w->note);
        if (st == TLDR_OK)
            obj_warm = rep.res.final.solution.objective, it_warm = rep.res.record.iterations, it_sched = w->iterations;
        solved_free(&rep);
    }
    tap_diag("objectives [s]: scheduled auto %.9f, [0, 9] %.9f, [0, none] %.9f; implicit cold %.9f (%d iterations), "
             "implicit warm %.9f (%d iterations + %d scheduled)", obj_auto, obj_09, obj_coast, obj_cold, it_cold,
             obj_warm, it_warm, it_sched);
    /* Measured at N = 25 (SCOTCH ordering): scheduled 3.061770 s (655 iterations), implicit cold 3.838325 (+25.4 %),
     * warm 3.735688 (-2.7 % against the cold one). N = 25 because at N = 20 the scheduled solve's local optimum
     * depends on MUMPS's ordering of the KKT system: AMD and AMF 3.073129 s, QAMD 3.287078, SCOTCH 4.138693 (a 1.73 s
     * coast backwards first); at N = 15 and 25 AMD and SCOTCH end at the same optimum (3.098976, 3.061770), at N = 30
     * AMD at 3.610954 and SCOTCH at 3.052798. Measured before at N = 20 with AMD (with the idle-tip term, the push
     * room and the force ceiling's back-off): scheduled 3.073129 s (902 iterations), implicit cold 3.886769
     * (+26.5 %), warm 4.099510 (+5.5 % over the cold one: from the scheduled solution, whose switches fall between
     * this mesh's points, Ipopt ends in another local optimum); without the back-off 3.065249, 3.880477, 4.098956; with a back-off of 5e-3 instead of 1e-2 the scheduled solve
     * ends at 4.438740 s, coasting backwards for 1.9 s (docs/ocp.md 5d). Before those rows: 2.988948, 3.621968 (+21 %),
     * 4.039059; on the same 80 intervals as the scheduled solve the implicit cold optimum was 3.095539 s (+3.6 %):
     * the gap is mostly the mesh quantisation of the switches. Pinned: scheduled <= implicit cold <= 1.30
     * scheduled, warm <= 1.40 scheduled (measured +34 %) and within 1.15 of cold. */
    tap_ok(obj_auto <= obj_cold * (1 + 1e-3) && obj_cold <= 1.30 * obj_auto,
           "scheduled %.6f <= implicit cold %.6f <= 1.30 scheduled", obj_auto, obj_cold);
    tap_ok(obj_auto <= obj_warm * (1 + 1e-3) && obj_warm <= 1.40 * obj_auto,
           "scheduled %.6f <= implicit warm %.6f <= 1.40 scheduled", obj_auto, obj_warm);
    tap_ok(obj_warm <= obj_cold * 1.15, "implicit warm %.6f within 1.15 of cold %.6f (%+.2e)", obj_warm, obj_cold,
           obj_warm / obj_cold - 1);

    /* min_effort at a fixed 4 s: the scheduled durations are free but sum to the horizon (the clock state) */
    objective = "min_effort";
    horizon = "4.0";
    const int Ne = 12;
    double e_sched = NAN;
    if (solve_scheduled("min_effort scheduled auto", "auto", Ne, &rep)) {
        const tldr_solution *so = &rep.res.final.solution;
        double sum = 0;
        for (int j = 0; j < so->nphases; j++) sum += so->phases[j].duration_s;
        tap_close(sum, 4.0, 1e-9, "min_effort scheduled: the %d durations sum to the horizon", so->nphases);
        e_sched = so->objective;
    }
    solved_free(&rep);
    double e_cold = NAN, e_warm = NAN;
    int ie_cold = 0, ie_warm = 0, ie_sched = 0;
    if (parse(&p, Ne, "implicit", "auto", "none")) {
        tldr_status st = solve_problem(&p, &rep);
        tap_ok(st == TLDR_OK, "min_effort implicit cold: solved (%d iterations) %s", rep.res.record.iterations,
               st == TLDR_OK ? "" : rep.err.msg);
        if (st == TLDR_OK) e_cold = rep.res.final.solution.objective, ie_cold = rep.res.record.iterations;
        solved_free(&rep);
    }
    if (parse(&p, Ne, "implicit", "auto", "scheduled")) {
        tldr_status st = solve_problem(&p, &rep);
        const tldr_warm_record *w = &rep.res.record.warm;
        tap_ok(st == TLDR_OK && w->used, "min_effort implicit warm: solved from the scheduled solution (%d + %d "
               "iterations) %s %s", w->iterations, rep.res.record.iterations, st == TLDR_OK ? "" : rep.err.msg, w->note);
        if (st == TLDR_OK)
            e_warm = rep.res.final.solution.objective, ie_warm = rep.res.record.iterations, ie_sched = w->iterations;
        solved_free(&rep);
    }
    tap_diag("min_effort [N^2 s]: scheduled %.9f, implicit cold %.9f (%d iterations), warm %.9f (%d + %d scheduled)",
             e_sched, e_cold, ie_cold, e_warm, ie_warm, ie_sched);
    /* Measured at Ne = 12 (h = 0.33 s): scheduled 352.39 N^2 s, implicit 3052.25, the neighbour rows leaving few
     * points where a rod may push; on 48 intervals the implicit optimum is 599.10. */
    tap_ok(e_sched <= e_cold * (1 + 1e-3) && e_cold <= 10 * e_sched,
           "min_effort: scheduled %.6f <= implicit %.6f <= 10 scheduled", e_sched, e_cold);
    tap_ok(e_warm <= e_cold * (1 + 1e-3), "min_effort: warm %.6f no worse than cold %.6f by more than 1e-3 rel (%+.2e)",
           e_warm, e_cold, e_warm / e_cold - 1);
    tap_ok(ie_warm + ie_sched < ie_cold, "min_effort: the warm start needs fewer iterations, scheduled included "
           "(%d + %d < %d)", ie_sched, ie_warm, ie_cold);
    /* scheduled, then mesh refinement until every constraint holds within 1e-4 of its scale between the points
     * (measured from 25 intervals per phase: 7 passes, 100 -> 182 intervals, 9.8e-5, objective 3.06177 -> 3.05861 s;
     * from 20 with AMD: 11 passes, 80 -> 191 intervals, 9.1e-5, objective 3.07313 -> 3.05766 s, 91 s CPU; the worst is not
     * monotone: 1.1e-4 after 8 passes, 2.4e-4 after 9. Before the force ceiling's back-off: 9 passes, 80 -> 202,
     * 9.9e-5, 3.06525 -> 3.05026 s, 103 s CPU; before the push-room and idle-tip rows: 6 passes, 80 -> 140,
     * 2.98895 -> 2.97710 s) */
    {
        const char *refined = "robot: {radius: 0.4, mass: 25, rods: {count: 10, stroke: 0.1, max_force: 50}}\n"
                              "task: {type: roll, target_roll: 0.5}\nhorizon: 60\n"
                              "contact: {sequencing: scheduled}\ntranscription: {intervals: 25, refine_passes: 14}\n";
        tldr_problem pr;
        tldr_error e2 = {0};
        int okp = tldr_problem_parse_string(refined, "refined", &pr, &e2) == TLDR_OK;
        memset(&rep, 0, sizeof rep);
        tldr_status st = okp ? solve_problem(&pr, &rep) : TLDR_ERR_INPUT;
        if (okp) e2 = rep.err;
        const tldr_refine_record *rr = &rep.res.record.refine;
        tap_ok(st == TLDR_OK && rep.task->nschedule && rep.task->schedule_derived && rr->npasses >= 1 &&
                   rr->final.worst <= 1e-4,
               "scheduled + refinement: %d passes, %d -> %d intervals, worst between points %.2e of scale (%s)",
               rr->npasses, rr->intervals[0], rr->intervals[rr->npasses], rr->final.worst,
               st == TLDR_OK ? rr->final.what : e2.msg);
        if (st == TLDR_OK)
            tap_ok(fabs(rr->objective[rr->npasses] - rr->objective[0]) < 1e-2 * rr->objective[0],
                   "the refined schedule's objective stays within 1%% (%.6f -> %.6f s)", rr->objective[0],
                   rr->objective[rr->npasses]);
        solved_free(&rep);
    }
    return tap_done();
}
