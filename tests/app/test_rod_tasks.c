/* Rod tasks end to end (YAML text -> contact-implicit OCP -> homotopy -> mesh refinement -> solution), checked after
 * the fact:
 * - every bound and path constraint holds at the collocation points (1e-6 of its scale), and, resampled here at 10x
 *   the collocation resolution through the transcription's interpolant (independently of the refinement's own
 *   check), within 1e-4 of its scale. States hold their bounds over whole intervals by construction (the
 *   trapezoid bounds its interpolant's Bernstein control point), controls are linear between points, so what the
 *   refinement has to fix are the path outputs (forces, equation-of-motion residual, complementarity products);
 * - the roll reaches its target at rest, and some rod really pushed (sequencing is an output);
 * - a leverage-only roll never has a rod pushing on the ground and still reaches its target;
 * - the rod report (contact intervals, peak forces) agrees with the schedule. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/rod_usage.h"
#include "solve_util.h"
#include "model/consistent.h"
#include "model/consistent_implicit.h"
#include "task/rod_phase.h"
#include "tap.h"

static const char *base_yaml =
    "name: t\n"
    "robot:\n"
    "  radius: 0.4\n"
    "  mass: 25.0\n"
    "  rods: {count: 10, stroke: 0.1, max_speed: 0.1, max_force: 50.0, moving_mass: 0.1}\n"
    "task:\n"
    "  type: roll\n"
    "  target_roll: 0.5\n"
    "  leverage_only: %s\n"
    "horizon: 60\n"
    "regularization: %g\n"
    "transcription:\n"
    "  method: %s\n  intervals: 20\n  refine_passes: %d\n";

typedef struct worst { double between, between_out, at_points; char what_between[128], what_out[128], what_points[128]; } worst;

static void note_kind(worst *w, double viol, double scale, int at_point, int output, const char *what, double t)
{
    double v = viol / scale;
    if (at_point && v > w->at_points) {
        w->at_points = v;
        snprintf(w->what_points, sizeof w->what_points, "%s at t = %.4f s", what, t);
    } else if (!at_point && !output && v > w->between) {
        w->between = v;
        snprintf(w->what_between, sizeof w->what_between, "%s at t = %.4f s", what, t);
    } else if (!at_point && output && v > w->between_out) {
        w->between_out = v;
        snprintf(w->what_out, sizeof w->what_out, "%s at t = %.4f s", what, t);
    }
}

static void note(worst *w, double viol, double scale, int at_point, const char *what, double t)
{
    note_kind(w, viol, scale, at_point, 0, what, t);
}

static void note_out(worst *w, double viol, double scale, int at_point, const char *what, double t)
{
    note_kind(w, viol, scale, at_point, 1, what, t);
}

/* Checks bounds of states, controls and the constrained outputs at t; lower/upper from the OCP phase. */
static void check_at(const solved *rep, double t, int at_point, worst *w)
{
    const tldr_phase *ph = tldr_ocp_phase_const(rep->res.final.ocp, 0);
    const tldr_model *m = tldr_task_phase_model(rep->task, 0);
    double x[64], u[64], y[512];
    int p;
    tldr_error err;
    tldr_solution_eval(&rep->res.final.solution, t, &p, x, u, &err);
    m->ops->eval(m, x, u, y, &err);
    const tldr_consistent_params *cp = &rep->task->rods;
    const double Mg = cp->M * cp->g;
    for (int i = 0; i < m->nx; i++) {
        double sc = i < 2 ? 1.0 : (i < 2 + cp->K ? cp->l_max : cp->v_max);
        note(w, fmax(ph->x_lo[i] - x[i], x[i] - ph->x_hi[i]), sc, at_point, m->ops->var_info(m, TLDR_VAR_STATE, i).name, t);
    }
    for (int i = 0; i < m->nu; i++) {
        double sc = i < cp->K ? 1.0 : Mg;
        note(w, fmax(ph->u_lo[i] - u[i], u[i] - ph->u_hi[i]), sc, at_point, m->ops->var_info(m, TLDR_VAR_CONTROL, i).name, t);
    }
    for (int j = 0; j < m->nc; j++) {
        if (!isfinite(ph->c_lo[j]) && !isfinite(ph->c_hi[j])) continue;
        const char *nm = m->ops->var_info(m, TLDR_VAR_OUTPUT, j).name;
        double sc = strncmp(nm, "gap", 3) == 0 ? cp->r : strncmp(nm, "lamgap", 6) == 0 ? Mg * cp->r
                  : strncmp(nm, "lam_vt", 6) == 0 ? Mg * cp->v_max : strncmp(nm, "F_", 2) == 0 ? cp->F_max
                  : strncmp(nm, "land_", 5) == 0 ? cp->v_max : strncmp(nm, "clear_", 6) == 0 ? cp->r
                  : strncmp(nm, "eom_", 4) == 0 ? Mg * cp->r : Mg;
        double c = y[m->nx + j];
        note_out(w, fmax(ph->c_lo[j] - c, c - ph->c_hi[j]), sc, at_point, nm, t);
    }
}

/* An end at rest is an equilibrium of the rods held where they stopped: the final point's roll and rod
 * accelerations are zero (without it the leverage roll ended with theta_ddot = -0.049 rad/s^2 and rolled on). */
static void final_equilibrium(const solved *rep, const char *what)
{
    const tldr_phase_solution *ps = &rep->res.final.solution.phases[0];
    const double *uf = ps->u + (size_t)(ps->npoints - 1) * ps->nu;
    double acc = fabs(uf[tldr_consistent_implicit_iu_theta_ddot(10, TLDR_SUPPORT_ROLL)]), ldd = 0;
    for (int i = 0; i < 10; i++) ldd = fmax(ldd, fabs(uf[tldr_consistent_iu_ldd(10, i)]));
    tap_ok(acc < 1e-8 && ldd < 1e-8, "%s: ends in equilibrium (final theta_ddot %.1e rad/s^2, largest ldd %.1e m/s^2)",
           what, acc, ldd);
}

static const char *method = "trapezoid";
static double reg = 1e-4;
static int passes = 8; /* the refinement stops once below 1e-4; the 0.5 rad roll took 7 (6 left 1.3e-4 of scale) */

static int solve(const char *leverage, tldr_problem *p, solved *rep)
{
    char text[2048];
    snprintf(text, sizeof text, base_yaml, leverage, reg, method, passes);
    tldr_error err = {0};
    if (tldr_problem_parse_string(text, "rod-test", p, &err) != TLDR_OK) {
        tap_diag("parse: %s", err.msg);
        return 0;
    }
    tldr_status st = solve_problem(p, rep);
    if (st != TLDR_OK) tap_diag("solve: %s", rep->err.msg);
    return st == TLDR_OK;
}

static void resample_check(const solved *rep, const char *what)
{
    const tldr_phase_solution *ps = &rep->res.final.solution.phases[0];
    worst w = {0, 0, 0, "", "", ""};
    for (int q = 0; q < ps->npoints; q++) check_at(rep, ps->t[q], 1, &w);
    for (int k = 0; k < ps->intervals; k++) /* the mesh may be non-uniform after refinement */
        for (int j = 0; j <= 10; j++)
            check_at(rep, ps->t0_s + ps->duration_s * (ps->mesh[k] + (ps->mesh[k + 1] - ps->mesh[k]) * j / 10.0),
                     j == 0 || j == 10, &w);
    const tldr_refine_record *rr = &rep->res.record.refine;
    for (int i = 0; i <= rr->npasses; i++)
        tap_diag("%s: mesh %d: %d intervals, worst between points %.3e, %d iterations, objective %.9f", what, i,
                 rr->intervals[i], rr->worst[i], rr->iterations[i], rr->objective[i]);
    tap_diag("%s: worst relative violation between points: states/controls %.2e (%s), outputs %.2e (%s); at points "
             "%.2e (%s)", what, w.between, w.what_between, w.between_out, w.what_out, w.at_points, w.what_points);
    tap_ok(w.at_points <= 1e-6, "%s: constraints hold at the collocation points (worst %.2e of scale)", what, w.at_points);
    tap_ok(w.between <= 1e-6, "%s: state/control bounds hold between the points (worst %.2e of scale)", what,
           w.between);
    tap_ok(w.between_out <= 1e-4, "%s: path constraints within 1e-4 of scale at 10x resolution (worst %.2e)", what,
           w.between_out);
    tap_ok(fabs(rr->worst[rr->npasses] - fmax(w.between, w.between_out)) <= 1e-6 + 0.05 * rr->worst[rr->npasses],
           "%s: the report's worst between points (%.3e) agrees with this resampling", what, rr->worst[rr->npasses]);
}

int main(int argc, char **argv)
{
    if (argc > 1) method = argv[1];
    if (argc > 2) reg = atof(argv[2]);
    if (argc > 3) passes = atoi(argv[3]);
    tldr_problem p;
    solved rep;
    /* contact-implicit roll */
    int ok = solve("false", &p, &rep);
    tap_ok(ok, "rod roll 0.5 rad: solved (%d iterations over %d homotopy steps, %.2f s)", rep.res.record.iterations,
           rep.res.record.nsteps, rep.res.record.solve_seconds);
    if (ok) {
        const tldr_phase_solution *ps = &rep.res.final.solution.phases[0];
        const double *xf = ps->x + (size_t)(ps->npoints - 1) * ps->nx;
        tap_close(xf[0], 0.5, 1e-8, "reaches the target roll");
        tap_ok(fabs(xf[1]) < 1e-8, "ends at rest (theta_dot = %.2e)", xf[1]);
        tap_diag("final time %.6f s, objective %.9f", rep.res.final.solution.final_time_s, rep.res.final.solution.objective);
        resample_check(&rep, "rod roll");
        tldr_rod_usage use[TLDR_CONSISTENT_MAX_RODS];
        tldr_error err;
        const double thr = 1e-3 * 25.0 * 9.81;
        tldr_schedule *sch = NULL;
        tldr_status sst = tldr_schedule_create(&sch, rep.res.final.ocp, &rep.res.final.solution, &err);
        if (sst == TLDR_OK) sst = tldr_rod_usage_of(sch, 10, thr, use, &err);
        tldr_schedule_free(sch);
        tap_ok(sst == TLDR_OK, "rod usage from the schedule (%s)", sst == TLDR_OK ? "" : err.msg);
        int pushing = 0;
        double peak = 0;
        for (int i = 0; i < 10; i++) {
            pushing += use[i].ncontacts > 0;
            peak = fmax(peak, use[i].peak_force_N);
        }
        tap_ok(pushing >= 1, "%d rods pushed at some time: the optimiser chose the sequence", pushing);
        /* soft touch-downs at the points: -vn_i <= touchdown_speed + gap / touchdown_time (0.02 m/s, 0.1 s) at a
         * gap of at most TLDR_TOUCHDOWN_GAP_M */
        int landings = 0;
        double v_td = 0;
        for (int i = 0; i < 10; i++) {
            landings += use[i].ntouchdowns;
            v_td = fmax(v_td, use[i].touchdown_speed_mps);
        }
        tap_ok(landings >= 1 && v_td <= 0.02 + TLDR_TOUCHDOWN_GAP_M / 0.1 + 1e-6,
               "%d touch-downs reported, the fastest at %.4f m/s", landings, v_td);
        tap_ok(peak <= 50.0 * (1 + 1e-6), "peak actuator force %.4f N within max_force", peak);
        /* a rod pushes with at most max_force * l / 0.3 mm: none carries load from inside the shell */
        double room = -INFINITY, room_t = 0;
        for (int q = 0; q < ps->npoints; q++)
            for (int i = 0; i < 10; i++) {
                const double lam = ps->u[(size_t)q * ps->nu + tldr_consistent_iu_lambda(10, i)];
                const double l = ps->x[(size_t)q * ps->nx + tldr_consistent_ix_l(10, i)];
                if (lam - 50.0 * l / TLDR_PUSH_EXTENSION_M > room) {
                    room = lam - 50.0 * l / TLDR_PUSH_EXTENSION_M;
                    room_t = ps->t[q];
                }
            }
        tap_ok(room <= 1e-6 * 25.0 * 9.81, "no push from a retracted rod: lambda_i - F_max l_i / 0.3 mm <= %.2g N at "
               "t = %.3f s", room, room_t);
        final_equilibrium(&rep, "rod roll");
        /* wedged at the end: the tips in front of the contact point and those behind it each press with at least
         * limits.rest_preload of the weight (default 0.05), the side with the longer lever with at most
         * rest_preload_max (0.1) */
        const double zmax = acos(0.4 / 0.5), Mg = 25.0 * 9.81, *uf = ps->u + (size_t)(ps->npoints - 1) * ps->nu;
        double side[2] = {0.0, 0.0}, lever[2] = {0.0, 0.0};
        for (int i = 0; i < 10; i++) {
            const double zeta = remainder(xf[0] + 2.0 * acos(-1.0) * i / 10.0, 2.0 * acos(-1.0));
            if (fabs(zeta) >= zmax || zeta == 0.0) continue;
            side[zeta > 0] += uf[tldr_consistent_iu_lambda(10, i)];
            lever[zeta > 0] = fmax(lever[zeta > 0], tan(fabs(zeta)));
        }
        const int light = lever[1] >= lever[0];
        tap_ok(side[0] >= 0.05 * Mg - 1e-6 && side[1] >= 0.05 * Mg - 1e-6 && side[light] <= 0.1 * Mg + 1e-6,
               "ends wedged: front %.2f N (lever tan %.3f), back %.2f N (%.3f); each at least %.2f N, the longer "
               "lever's at most %.2f N", side[0], lever[0], side[1], lever[1], 0.05 * Mg, 0.1 * Mg);
    }
    solved_free(&rep);

    /* leverage-only roll */
    ok = solve("true", &p, &rep);
    tap_ok(ok, "leverage-only roll 0.5 rad: solved (%d iterations, %.2f s)", rep.res.record.iterations,
           rep.res.record.solve_seconds);
    if (ok) {
        const tldr_phase_solution *ps = &rep.res.final.solution.phases[0];
        double lam_max = 0;
        for (int q = 0; q < ps->npoints; q++)
            for (int i = 0; i < 10; i++) lam_max = fmax(lam_max, ps->u[(size_t)q * ps->nu + tldr_consistent_iu_lambda(10, i)]);
        tap_ok(lam_max == 0.0, "no rod ever pushes on the ground (max lambda %.3g N)", lam_max);
        tap_close(ps->x[(size_t)(ps->npoints - 1) * ps->nx], 0.5, 1e-8, "leverage alone reaches the target roll");
        tap_diag("leverage: final time %.6f s", rep.res.final.solution.final_time_s);
        final_equilibrium(&rep, "leverage roll");
        resample_check(&rep, "leverage roll");
    }
    solved_free(&rep);

    /* min_work (regulariser and idle-tip term off): the objective is the smoothed positive actuator work; the exact positive work of the schedule
     * (trapezoid rule over the points, the transcription's own quadrature) lies between it minus the smoothing
     * bias (at most K delta/2 T) and it */
    {
        const char *work = "robot: {radius: 0.4, mass: 25, rods: {count: 10, stroke: 0.1, max_force: 50}}\n"
                           "task: {type: roll, target_roll: 0.5}\nobjective: min_work\nhorizon: 4.0\n"
                           "regularization: 0\nlimits: {hover_weight: 0}\ntranscription: {intervals: 16}\n";
        tldr_error err = {0};
        int okp = tldr_problem_parse_string(work, "work", &p, &err) == TLDR_OK;
        int oks = okp && solve_problem(&p, &rep) == TLDR_OK;
        tap_ok(oks, "min_work roll solved (%s; %d iterations)", okp ? rep.err.msg : err.msg, rep.res.record.iterations);
        if (oks) {
            const tldr_phase_solution *ps = &rep.res.final.solution.phases[0];
            const tldr_model *m = tldr_task_phase_model(rep.task, 0);
            double W = 0;
            for (int q = 0; q + 1 < ps->npoints; q++)
                for (int i = 0; i < 10; i++) {
                    char nm[16];
                    snprintf(nm, sizeof nm, "F_%d", i);
                    int iF = tldr_model_find(m, TLDR_VAR_OUTPUT, nm), iv = tldr_consistent_ix_ldot(10, i);
                    double a = fmax(0, ps->c[(size_t)q * ps->nc + iF] * ps->x[(size_t)q * ps->nx + iv]);
                    double b = fmax(0, ps->c[(size_t)(q + 1) * ps->nc + iF] * ps->x[(size_t)(q + 1) * ps->nx + iv]);
                    W += 0.5 * (a + b) * (ps->t[q + 1] - ps->t[q]);
                }
            const double bias = 10 * 0.5 * 1e-4 * 50 * 0.1 * 4.0;
            tap_diag("min_work: objective %.6f J, exact positive work %.6f J, smoothing bias bound %.4f J",
                     rep.res.final.solution.objective, W, bias);
            tap_ok(W <= rep.res.final.solution.objective + 1e-9 && W >= rep.res.final.solution.objective - bias - 1e-9 && W > 0,
                   "exact positive work %.5f J within [objective - bias, objective] = [%.5f, %.5f]", W,
                   rep.res.final.solution.objective - bias, rep.res.final.solution.objective);
        }
        solved_free(&rep);
    }

    /* a robot with too few rods for continuous pushing gets the pre-solve warning with the numbers */
    {
        const char *few = "robot: {radius: 0.4, mass: 25, rods: {count: 6, stroke: 0.1, max_force: 50}}\n"
                          "task: {type: roll, target_roll: 0.2}\ntranscription: {intervals: 10}\nhorizon: 60\n";
        tldr_error err = {0};
        if (tldr_problem_parse_string(few, "few", &p, &err) == TLDR_OK) {
            tldr_task *t = NULL;
            tldr_status st = tldr_task_build(&t, &p, &err);
            tap_ok(st == TLDR_OK && strstr(t->warnings, "6 rods") && strstr(t->warnings, "needs 10 rods"),
                   "6 rods, 0.1 m stroke: push-window warning (%s)", st == TLDR_OK ? t->warnings : err.msg);
            tldr_task_free(t);
        } else {
            tap_ok(0, "parse: %s", err.msg);
        }
    }
    return tap_done();
}
