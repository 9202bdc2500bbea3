/* Paper-faithful rolls end to end (problems/paper-push.yaml -> contact-implicit OCP on the paper model -> homotopy),
 * checked after the fact at the collocation points:
 * - paper-corrected (the shipped file) and paper (printed) both solve with default settings, reach the target roll
 *   at rest (theta_dot = x_dot = ldot_i = 0), keep 0 <= F_i <= max_force, gap_i >= 0, no lift-off, and push only
 *   where the tip touches the ground: F_i gap_i <= eps_final m g r_m, so gap_i ~ 0 wherever F_i is sizeable;
 * - the consistent model on the same robot and target (same problem, model switched) solves too; its minimum time
 *   is longer than paper-corrected's, because the paper takes the push torque about the centre with I alone
 *   (erratum E4) where the consistent model rolls about the contact point with I_0 + M r^2 (model.md §4);
 * - a leverage-only paper roll never pushes and still reaches the target;
 * - a grip fraction outside [0, 1] is refused with a message naming the key. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "solve_util.h"
#include "model/paper_model.h"
#include "tap.h"

typedef struct run {
    int ok;
    double final_time_s, objective;
    int iterations, nsteps;
} run;

static int out_ix(const tldr_model *m, const char *fmt, int i)
{
    char name[64];
    snprintf(name, sizeof name, fmt, i);
    return tldr_model_find(m, TLDR_VAR_OUTPUT, name);
}

static run solve(const tldr_problem *p, solved *rep, const char *what)
{
    run r = {0, NAN, NAN, 0, 0};
    tldr_status st = solve_problem(p, rep);
    if (st != TLDR_OK) tap_diag("%s: solve: %s", what, rep->err.msg);
    r.ok = st == TLDR_OK && rep->res.solved;
    r.final_time_s = rep->res.final.solution.final_time_s;
    r.objective = rep->res.final.solution.objective;
    r.iterations = rep->res.record.iterations;
    r.nsteps = rep->res.record.nsteps;
    tap_ok(r.ok, "%s: solved (%d iterations over %d homotopy steps, %.2f s)", what, r.iterations, r.nsteps,
           rep->res.record.solve_seconds);
    if (r.ok) {
        char steps[256] = "";
        for (int k = 0; k < rep->res.record.nsteps; k++) {
            size_t n = strlen(steps);
            snprintf(steps + n, sizeof steps - n, " eps %.0e: %d", rep->res.record.eps[k], rep->res.record.step_iterations[k]);
        }
        tap_diag("%s: final time %.6f s, objective %.9f, iterations per step:%s", what, r.final_time_s, r.objective,
                 steps);
    }
    return r;
}

/* Checks a solved paper roll at its collocation points. */
static void check_paper(const tldr_problem *p, const solved *rep, const char *what)
{
    const tldr_model *m = tldr_task_phase_model(rep->task, 0);
    const tldr_paper_model_params *pp = tldr_paper_model_params_of(m);
    tap_ok(pp != NULL, "%s: the phase runs the paper model (%s)", what, m->ops->name);
    if (!pp) return;
    const int K = pp->K;
    const double r = pp->r_m, mg = pp->m * pp->g, Fmax = p->robot.rods.max_force_N;
    const tldr_phase_solution *ps = &rep->res.final.solution.phases[0];
    const double *xf = ps->x + (size_t)(ps->npoints - 1) * ps->nx;
    tap_close(xf[0], p->task.target_roll_rad, 1e-8, "%s: reaches the target roll", what);
    double rest = fmax(fabs(xf[1]), fabs(xf[3]));
    for (int i = 0; i < K; i++) rest = fmax(rest, fabs(xf[tldr_paper_model_ix_ldot(K, i)]));
    tap_ok(rest < 1e-8, "%s: ends at rest (max |theta_dot|, |x_dot|, |ldot_i| = %.2e)", what, rest);

    double F_lo = INFINITY, F_hi = -INFINITY, gap_lo = INFINITY, fgap_hi = -INFINITY, gap_pushing = 0, av_hi = -INFINITY;
    int pushing_rods = 0;
    const int iav = tldr_model_find(m, TLDR_VAR_OUTPUT, "a_v_raw");
    for (int i = 0; i < K; i++) {
        const int iF = tldr_paper_model_iu_F(K, i), ig = out_ix(m, "gap_%d", i), ifg = out_ix(m, "Fgap_%d", i);
        int pushed = 0;
        for (int q = 0; q < ps->npoints; q++) {
            const double F = ps->u[(size_t)q * ps->nu + iF], gap = ps->c[(size_t)q * ps->nc + ig];
            F_lo = fmin(F_lo, F);
            F_hi = fmax(F_hi, F);
            gap_lo = fmin(gap_lo, gap);
            fgap_hi = fmax(fgap_hi, ps->c[(size_t)q * ps->nc + ifg]);
            if (F >= 1e-2 * mg) { /* a sizeable push: its tip must be on the ground */
                pushed = 1;
                gap_pushing = fmax(gap_pushing, gap);
            }
            if (i == 0) av_hi = fmax(av_hi, ps->c[(size_t)q * ps->nc + iav]);
        }
        pushing_rods += pushed;
    }
    const double eps = rep->res.record.eps[rep->res.record.nsteps - 1];
    tap_ok(rep->res.record.nsteps >= 1 && fabs(eps - p->contact.eps_final) <= 1e-9 * p->contact.eps_final,
           "%s: the homotopy ended at eps_final = %.0e", what, eps);
    tap_ok(F_lo >= -1e-8 * mg && F_hi <= Fmax * (1 + 1e-8), "%s: 0 <= F_i <= max_force at the points (%.3g .. %.6g N)",
           what, F_lo, F_hi);
    tap_ok(gap_lo >= -1e-6 * r, "%s: no tip below the ground (min gap %.2e m)", what, gap_lo);
    /* Ipopt meets a bound up to its constraint tolerance: allow 1e-8 of the output's scale m g r_m */
    tap_ok(fgap_hi <= (eps + 1e-8) * mg * r, "%s: F_i gap_i <= eps m g r_m = %.4g N m at the points (max %.4g N m)",
           what, eps * mg * r, fgap_hi);
    tap_ok(pushing_rods >= 1 && gap_pushing <= 1e-4 * r,
           "%s: %d rods pushed, only with the tip on the ground (max gap %.2e m where F_i >= 0.01 m g)", what,
           pushing_rods, gap_pushing);
    tap_ok(av_hi <= 1e-8 * pp->g, "%s: no lift-off (max a_v_raw %.3g m/s^2)", what, av_hi);
}

static int load(const char *dir, tldr_problem *p)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/paper-push.yaml", dir);
    tldr_error err = {0};
    tldr_status st = tldr_problem_load(path, p, &err);
    tap_ok(st == TLDR_OK, "problems/paper-push.yaml loads%s%s", st == TLDR_OK ? "" : ": ", st == TLDR_OK ? "" : err.msg);
    return st == TLDR_OK;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "problems";
    tldr_problem base;
    if (!load(dir, &base)) return tap_done();
    tap_ok(base.model == TLDR_MODEL_PAPER_CORRECTED && base.task.target_roll_given && base.task.end_at_rest,
           "the shipped problem is a paper-corrected roll to rest");
    solved rep;

    tldr_problem p = base;
    run corr = solve(&p, &rep, "paper-corrected");
    if (corr.ok) check_paper(&p, &rep, "paper-corrected");
    solved_free(&rep);

    p = base;
    p.model = TLDR_MODEL_PAPER;
    run prin = solve(&p, &rep, "paper (printed)");
    if (prin.ok) check_paper(&p, &rep, "paper (printed)");
    solved_free(&rep);

    p = base;
    p.model = TLDR_MODEL_CONSISTENT; /* same robot, friction coefficients, target, horizon and mesh */
    p.transcription.refine_passes = 0; /* the comparison is on the shipped mesh; refining this contact-implicit roll
                                        * takes 1556 iterations (79 s) and does not change the conclusion */
    run cons = solve(&p, &rep, "consistent");
    if (cons.ok) {
        const tldr_phase_solution *ps = &rep.res.final.solution.phases[0];
        tap_close(ps->x[(size_t)(ps->npoints - 1) * ps->nx], p.task.target_roll_rad, 1e-8,
                  "consistent: reaches the target roll");
    }
    solved_free(&rep);

    if (corr.ok && prin.ok && cons.ok) {
        tap_diag("minimum time to %.3g rad at rest: paper-corrected %.6f s, paper %.6f s, consistent %.6f s", base.task.target_roll_rad,
                 corr.final_time_s, prin.final_time_s, cons.final_time_s);
        tap_diag("ratios: paper-corrected / consistent = %.4f, paper / consistent = %.4f, paper / paper-corrected = %.4f",
                 corr.final_time_s / cons.final_time_s, prin.final_time_s / cons.final_time_s,
                 prin.final_time_s / corr.final_time_s);
        int finite = 1;
        const double T[3] = {corr.final_time_s, prin.final_time_s, cons.final_time_s};
        for (int k = 0; k < 3; k++) finite &= isfinite(T[k]) && T[k] > 0 && T[k] < base.horizon_s;
        tap_ok(finite, "all three final times are positive, finite and inside the horizon");
        tap_ok(corr.final_time_s < cons.final_time_s,
               "paper-corrected rolls faster than consistent (%.4f s < %.4f s): push torque about the centre "
               "with I only (E4)", corr.final_time_s, cons.final_time_s);
    }

    /* leverage only: no homotopy (no rod may push), shifting the rod masses rolls the robot */
    p = base;
    p.task.leverage_only = 1;
    run lev = solve(&p, &rep, "paper-corrected, leverage only");
    if (lev.ok) {
        const tldr_phase_solution *ps = &rep.res.final.solution.phases[0];
        double F_abs = 0;
        for (int q = 0; q < ps->npoints; q++)
            for (int i = 0; i < p.robot.rods.count; i++)
                F_abs = fmax(F_abs, fabs(ps->u[(size_t)q * ps->nu + tldr_paper_model_iu_F(p.robot.rods.count, i)]));
        tap_ok(F_abs == 0.0 && rep.res.record.nsteps == 0, "leverage only: no rod pushes (max |F_i| %.3g N), no homotopy", F_abs);
        tap_close(ps->x[(size_t)(ps->npoints - 1) * ps->nx], p.task.target_roll_rad, 1e-8,
                  "leverage only: reaches the target roll (in %.4f s)", lev.final_time_s);
        if (corr.ok) tap_ok(lev.final_time_s > corr.final_time_s, "leverage only is slower than pushing");
    }
    solved_free(&rep);

    /* grip fractions outside the paper's [0, 1] */
    const char *keys[2] = {"world.friction.sphere", "world.friction.tip"};
    for (int k = 0; k < 2; k++) {
        p = base;
        if (k == 0) p.world.friction.sphere = 1.5;
        else p.world.friction.tip = -0.1;
        tldr_error err = {0};
        tldr_task *t = NULL;
        tldr_status st = tldr_task_build(&t, &p, &err);
        tap_ok(st == TLDR_ERR_INPUT && strstr(err.msg, keys[k]) != NULL, "%s out of [0, 1] is refused: %s", keys[k],
               err.msg);
        tldr_task_free(t);
    }
    return tap_done();
}
