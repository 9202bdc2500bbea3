/* `tldropt solve`: problem file -> task -> pipeline -> result files, and the lines a user reads. */
#include "app/app.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "app/monitor.h"
#include "app/results.h"
#include "app/solver_options.h"
#include "app/stored.h"
#include "core/result_set.h"
#include "io/problem.h"
#include "model/consistent_statics.h"
#include "pipeline/pipeline.h"
#include "task/objective.h"

/* The closing lines: the optimum, the final mesh, how it holds between the points, where the files went. */
static void print_outcome(FILE *out, const tldr_task *t, const tldr_pipeline_result *res, const char *dir,
                          int exported)
{
    if (!out) return;
    const tldr_solution *s = &res->final.solution;
    const tldr_solve_record *rec = &res->record;
    const char *unit = tldr_task_objective_unit(t);
    fprintf(out, "%s: %s, objective %.9g %s", t->info.name, rec->last.status_name, s->objective, unit);
    if (t->objective->kind == TLDR_OBJ_MIN_TIME)
        fprintf(out, " (final time %.6f s + smoothing and idle-tip terms %.3g s)", s->final_time_s,
                s->objective - s->final_time_s);
    else fprintf(out, ", final time %.6f s", s->final_time_s);
    fprintf(out, ", %d iterations, %.2f s CPU in Ipopt of which %.2f s our callbacks (%d intervals over %d phase%s, "
            "%s)\n", rec->iterations, rec->timing.solve_cpu_s, rec->timing.callbacks_cpu_s, tldr_solution_intervals(s),
            s->nphases, s->nphases == 1 ? "" : "s", t->info.transcription);
    const tldr_refine_record *rr = &rec->refine;
    if (rr->npasses)
        fprintf(out, "mesh refined %d times: %d -> %d intervals, objective %.9g -> %.9g\n", rr->npasses,
                rr->intervals[0], rr->intervals[rr->npasses], rr->objective[0], rr->objective[rr->npasses]);
    const double tol = t->solve.refine_tol;
    fprintf(out, "between the points (%d samples per interval): worst violation %.2g of scale%s%s%s\n",
            t->solve.check_samples, rr->final.worst, rr->final.worst > 0 ? ", " : "",
            rr->final.worst > 0 ? rr->final.what : "",
            tol > 0 && rr->final.worst > tol && t->solve.refine_passes == 0
                ? " (transcription.refine_passes > 0 refines the mesh until it is below refine_tol)" : "");
    int above = 0;
    for (int k = 0; k < rr->neach; k++) above += tol > 0 && rr->each[k].worst > tol;
    if (above > 1) { /* the worst is named above; the next ones that exceed refine_tol, so none hides behind it */
        enum { SHOWN = 4 };
        fprintf(out, "  also above refine_tol = %.2g:", tol);
        for (int k = 1; k < above && k <= SHOWN; k++)
            fprintf(out, "%s %s %.2g at %.4g s", k > 1 ? ";" : "", rr->each[k].what, rr->each[k].worst,
                    rr->each[k].t_s);
        if (above > SHOWN + 1)
            fprintf(out, "; and %s%d more (summary.json between_points.quantities)",
                    above == TLDR_BETWEEN_EACH_MAX ? "at least " : "", above - SHOWN - 1); /* the list is capped */
        fprintf(out, "\n");
    }
    fprintf(out, "wrote %s/ (schedule.csv, summary.json, SVG plots%s)\n", dir,
            exported ? ", firmware setpoints" : "");
}

/* --timing: every part of the run, the result files' writing included (summary.json has them up to it). */
static void print_timing(FILE *out, const tldr_pipeline_result *res, const tldr_run_timing *rt, double write_cpu_s)
{
    const tldr_solver_timing *tm = &res->record.timing;
    fprintf(out, "timing (CPU s): start-up %.4f (exec, shared libraries), problem file %.4f, task %.4f, Ipopt %.4f "
                 "(of which our callbacks %.4f), rest of the pipeline %.4f (transcriptions, guesses, checks between "
                 "the points), schedule and firmware table %.4f, verification %.4f, result files %.4f; process %.4f\n",
            rt->startup_cpu_s, rt->load_cpu_s, rt->task_cpu_s, tm->solve_cpu_s, tm->callbacks_cpu_s,
            fmax(0.0, rt->pipeline_cpu_s - tm->solve_cpu_s), rt->export_cpu_s, rt->verify_cpu_s, write_cpu_s,
            rt->process_cpu_s + write_cpu_s);
}

tldr_status tldr_app_solve(const char *path, const tldr_app_solve_options *opt, tldr_error *err)
{
    tldr_run_timing timing = {.startup_cpu_s = tldr_app_cpu_s()};
    tldr_problem p;
    tldr_status st = tldr_problem_load(path, &p, err);
    if (st != TLDR_OK) return st;
    char dir[4096];
    if (snprintf(dir, sizeof dir, "%s", opt && opt->outdir ? opt->outdir : "") >= (int)sizeof dir)
        return tldr_error_set(err, TLDR_ERR_INPUT, "-o: the output directory's path is %zu characters long (at most "
                              "%zu)", strlen(opt->outdir), sizeof dir - 1);
    if (!dir[0]) snprintf(dir, sizeof dir, "results/%s", p.name);
    /* before a long solve: a directory that cannot receive the results is refused now, with nothing created */
    if ((st = tldr_output_dir_check(dir, err)) != TLDR_OK) return st;
    FILE *log = opt ? opt->log : NULL;
    tldr_ipopt_option ipopt[TLDR_MAX_IPOPT_OPTIONS];
    int n_ipopt = 0;
    if ((st = tldr_app_ipopt_options(&p, ipopt, &n_ipopt, err)) != TLDR_OK) return st;
    timing.load_cpu_s = tldr_app_cpu_s() - timing.startup_cpu_s;

    tldr_task *t = NULL;
    if ((st = tldr_task_build(&t, &p, err)) != TLDR_OK) return st;
    timing.task_cpu_s = tldr_app_cpu_s() - timing.startup_cpu_s - timing.load_cpu_s;
    tldr_app_monitor mon;
    tldr_app_monitor_begin(&mon, t->info.name, log, !(opt && opt->progress));
    tldr_pipeline_settings ps;
    tldr_pipeline_settings_default(&ps);
    ps.progress = opt && opt->progress ? log : NULL;
    ps.monitor = tldr_app_monitor_iteration;
    ps.monitor_ctx = &mon;
    ps.ipopt_options = ipopt;
    ps.n_ipopt_options = n_ipopt;
    tldr_pipeline_result res;
    const double c_pipeline = tldr_app_cpu_s();
    st = tldr_pipeline_run(t, &ps, &res, err);
    timing.pipeline_cpu_s = tldr_app_cpu_s() - c_pipeline;
    /* a signal that came after the last iteration (checking, verifying): stop before anything is written */
    if (st == TLDR_OK) st = tldr_app_monitor_check(&mon, "after the solve", err);
    tldr_app_monitor_clear(&mon);
    if (log && res.findings.warnings[0]) fprintf(log, "tldropt: warning: %s: %s\n", t->info.name, res.findings.warnings);
    tldr_app_products want;
    memset(&want, 0, sizeof want);
    tldr_app_export_settings(&p, &want.exporting);
    want.write_export = p.export_.enabled;
    want.verify = !(opt && opt->no_verify);
    want.stop = tldr_app_monitor_stop;
    want.stop_ctx = &mon;
    if (st == TLDR_OK) st = tldr_app_sim_settings(&p, &want.simulate, NULL, err);
    tldr_app_outcome outcome;
    if (st == TLDR_OK) st = tldr_app_write_results(t, &res, dir, &want, &timing, &outcome, err);
    const double write_cpu_s = tldr_app_cpu_s() - outcome.timing.process_cpu_s;
    if (st == TLDR_OK) {
        if (log && res.record.last.outcome == TLDR_SOLVED_ACCEPTABLE)
            fprintf(log, "tldropt: warning: %s: converged only to the acceptable tolerance\n", t->info.name);
        FILE *out = opt ? opt->out : NULL;
        print_outcome(out, t, &res, dir, outcome.exported);
        if (out && outcome.exported) tldr_export_budget_print(&outcome.budget, out, "export: ");
        if (out && outcome.verified_run)
            fprintf(out, "verification (replay through the plant, %.2f s CPU): %s\n", outcome.timing.verify_cpu_s,
                    outcome.verification.verdict);
        if (out && opt->timing) print_timing(out, &res, &outcome.timing, write_cpu_s);
    } else if (err && st != TLDR_ERR_INTERRUPTED && st != TLDR_ERR_TERMINATED &&
               (res.record.iterations > 0 || res.record.last.ipopt_status != 0)) {
        const size_t n = strlen(err->msg);
        snprintf(err->msg + n, sizeof err->msg - n, " (%s: nothing written)", t->info.name);
    }
    tldr_app_monitor_end(&mon);
    tldr_pipeline_result_free(&res);
    tldr_task_free(t);
    return st;
}

/* A climb's quasi-static numbers (model/consistent_statics.h), as comments after the problem. */
static void print_climb_statics(FILE *out, const tldr_problem *p, const tldr_task *t)
{
    tldr_climb_statics cs;
    tldr_climb_statics_of(&t->rods, 200, &cs);
    const double F_plan = (1.0 - p->limits.force_margin) * t->rods.F_max;
    fprintf(out, "# climb statics (one rod on the lower ground holds the sphere at each pivot angle; docs/model.md 4.4):\n");
    if (cs.onset.rod >= 0)
        fprintf(out, "#   at onset (phi0 = %.4f rad): rod %d at zeta = %.3f rad, extension %.4f m, needs %.1f N "
                     "(max_force %.1f N, %.1f N for the plan)\n",
                tldr_consistent_edge_phi0(&t->rods), cs.onset.rod, cs.onset.zeta_rad, cs.onset.extension_m,
                cs.onset.force_N, t->rods.F_max, F_plan);
    else
        fprintf(out, "#   at onset no rod reaches the lower ground behind the sphere\n");
    if (isfinite(cs.peak_force_N))
        fprintf(out, "#   the largest static force over the pivot: %.1f N at phi = %.4f rad\n", cs.peak_force_N,
                cs.peak_phi_rad);
    if (!isnan(cs.unreachable_hi_rad))
        fprintf(out, "#   no rod reaches the lower ground for phi in [%.4f, %.4f] rad: the sphere must carry momentum "
                     "through those angles\n", cs.unreachable_lo_rad, cs.unreachable_hi_rad);
    fprintf(out, "#   the edge friction a static pivot needs: %.3f (world.friction.edge %.3f, %.3f after "
                 "friction_margin)\n", cs.edge_friction_needed, t->rods.mu_E, (1.0 - p->limits.friction_margin) * t->rods.mu_E);
}

/* The fixed contact order of a scheduled task (derived or given), one phase per entry, as a comment. */
static void print_schedule(FILE *out, const tldr_task *t)
{
    if (!t->nschedule) return;
    fprintf(out, "# contact schedule (%s), one phase each:", t->schedule_derived ? "derived" : "given");
    for (int j = 0; j < t->nschedule && j < t->nphases; j++) {
        if (t->schedule[j] == TLDR_SCHEDULE_NONE) fprintf(out, " %s", j ? "| none" : "none");
        else fprintf(out, " %s%d", j ? "| " : "", t->schedule[j]);
        fprintf(out, " (%s)", t->phase[j].support == TLDR_SUPPORT_EDGE ? "pivot" : "roll");
    }
    fprintf(out, "\n");
}

tldr_status tldr_app_check(const char *path, FILE *out, tldr_error *err)
{
    tldr_problem p;
    tldr_status st = tldr_problem_load(path, &p, err);
    tldr_sim_settings sim;
    if (st == TLDR_OK) st = tldr_app_sim_settings(&p, &sim, NULL, err); /* simulate: keys are src/sim's to check */
    tldr_ipopt_option ipopt[TLDR_MAX_IPOPT_OPTIONS];
    int n_ipopt = 0;
    if (st == TLDR_OK) st = tldr_app_ipopt_options(&p, ipopt, &n_ipopt, err); /* solver.ipopt: Ipopt's to check */
    if (st == TLDR_OK && out) tldr_problem_print(out, &p);
    const int scheduled = p.contact.sequencing == TLDR_SEQ_SCHEDULED;
    if (st == TLDR_OK && out && (p.task.type == TLDR_TASK_CLIMB || scheduled)) {
        tldr_task *t = NULL;
        tldr_error terr = {0};
        if (tldr_task_build(&t, &p, &terr) == TLDR_OK) {
            if (p.task.type == TLDR_TASK_CLIMB) print_climb_statics(out, &p, t);
            print_schedule(out, t);
        } else {
            fprintf(out, "# %s\n", terr.msg); /* a task the pre-solve checks refuse: say why, as solve would */
        }
        tldr_task_free(t);
    }
    return st;
}
