/* summary.json: what the solve did and found (docs/problem-format.md "Outputs"). Run-specific figures (timings,
 * iterations) live here; reference.json holds only what a re-run reproduces. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/json.h"
#include "report/report.h"
#include "task/objective.h"
#include "report/rod_usage.h"

static void key(FILE *f, const char *k)
{
    fprintf(f, ",\n  ");
    tldr_json_string(f, k);
    fputs(": ", f);
}

static void key_string(FILE *f, const char *k, const char *v)
{
    key(f, k);
    tldr_json_string(f, v);
}

/* "F_3" -> "F" (rod index stripped), so margins are reported per kind of constraint. */
static void base_name(const char *name, char *out, size_t n)
{
    snprintf(out, n, "%s", name);
    char *u = strrchr(out, '_');
    if (u && u[1]) {
        char *q = u + 1;
        while (*q >= '0' && *q <= '9') q++;
        if (*q == '\0') *u = '\0';
    }
}

/* Smallest distance to its bounds of every bounded path output, per kind, over all collocation points
 * (negative = violated); equalities report their largest residual instead. */
static void write_margins(FILE *f, const tldr_ocp *ocp, const tldr_solution *sol)
{
    enum { MAXK = 48 };
    char names[MAXK][48], units[MAXK][24];
    double worst[MAXK], at[MAXK];
    int eq[MAXK], nk = 0;
    for (int ph = 0; ph < sol->nphases; ph++) {
        const tldr_phase *P = tldr_ocp_phase_const(ocp, ph);
        const tldr_model *m = P->model;
        const tldr_phase_solution *ps = &sol->phases[ph];
        for (int j = 0; j < ps->nc; j++) {
            if (!isfinite(P->c_lo[j]) && !isfinite(P->c_hi[j])) continue;
            tldr_var_info vi = m->ops->var_info(m, TLDR_VAR_OUTPUT, j);
            char b[48];
            base_name(vi.name, b, sizeof b);
            int k = 0;
            while (k < nk && strcmp(names[k], b) != 0) k++;
            if (k == nk) {
                if (nk == MAXK) continue;
                snprintf(names[k], sizeof names[k], "%s", b);
                snprintf(units[k], sizeof units[k], "%s", vi.unit);
                eq[k] = P->c_lo[j] == P->c_hi[j];
                worst[k] = eq[k] ? 0.0 : INFINITY;
                at[k] = 0.0;
                nk++;
            }
            for (int q = 0; q < ps->npoints; q++) {
                double c = ps->c[(size_t)q * ps->nc + j];
                if (eq[k]) {
                    if (fabs(c - P->c_lo[j]) > worst[k]) { worst[k] = fabs(c - P->c_lo[j]); at[k] = ps->t[q]; }
                } else {
                    double mg = fmin(c - P->c_lo[j], P->c_hi[j] - c);
                    if (mg < worst[k]) { worst[k] = mg; at[k] = ps->t[q]; }
                }
            }
        }
    }
    if (!nk) return;
    key(f, "constraint_margins");
    fputc('[', f);
    for (int k = 0; k < nk; k++)
        fprintf(f, "%s\n    {\"constraint\": \"%s\", \"unit\": \"%s\", \"%s\": %.4g, \"at_s\": %.4f}", k ? "," : "",
                names[k], units[k], eq[k] ? "max_residual" : "min_margin", worst[k], at[k]);
    fprintf(f, "\n  ]");
}

/* Feasibility between the collocation points and the mesh refinement that led there. */
static void write_between(FILE *f, const tldr_task *t, const tldr_refine_record *rr)
{
    key(f, "between_points");
    fprintf(f, "{\"samples_per_interval\": %d, \"tolerance\": %.3g, \"worst\": %.4g", t->solve.check_samples,
            t->solve.refine_tol, rr->final.worst);
    if (rr->final.worst > 0) {
        fprintf(f, ", \"where\": ");
        tldr_json_string(f, rr->final.what);
        fprintf(f, ", \"at_s\": %.4f", rr->final.t_s);
    }
    fprintf(f, ", \"quantities\": [");
    for (int k = 0; k < rr->neach; k++) {
        fprintf(f, "%s{\"what\": ", k ? ", " : "");
        tldr_json_string(f, rr->each[k].what);
        fprintf(f, ", \"worst\": %.4g, \"at_s\": %.4f, \"phase\": %d}", rr->each[k].worst, rr->each[k].t_s,
                rr->each[k].phase);
    }
    fprintf(f, "], \"meshes\": [");
    for (int k = 0; k <= rr->npasses; k++)
        fprintf(f, "%s{\"intervals\": %d, \"worst\": %.4g, \"objective\": %.10g, \"iterations\": %d}", k ? ", " : "",
                rr->intervals[k], rr->worst[k], rr->objective[k], rr->iterations[k]);
    fprintf(f, "]}");
}

/* The fixed contact schedule: this task's (contact.sequencing scheduled) or its warm start's. */
static void write_scheduled(FILE *f, const tldr_task *t, const tldr_solve_record *rec, const tldr_solution *sol)
{
    const tldr_task *st = t->nschedule ? t : t->warm_start;
    if (!st || !st->nschedule) return;
    const int own = st == t;
    key(f, "scheduled");
    fprintf(f, "{\"schedule\": [");
    for (int k = 0; k < st->nschedule; k++)
        if (st->schedule[k] == TLDR_SCHEDULE_NONE) fprintf(f, "%s\"none\"", k ? ", " : "");
        else fprintf(f, "%s%d", k ? ", " : "", st->schedule[k]);
    const int solved = own ? 1 : rec->warm.solved;
    fprintf(f, "], \"derived\": %s, \"solved\": %s, \"objective\": %.10g, \"iterations\": %d, \"phase_durations_s\": [",
            st->schedule_derived ? "true" : "false", solved ? "true" : "false",
            own ? sol->objective : rec->warm.objective, own ? rec->iterations : rec->warm.iterations);
    const int n = own ? sol->nphases : rec->warm.nphases;
    for (int k = 0; k < n; k++)
        fprintf(f, "%s%.6g", k ? ", " : "", own ? sol->phases[k].duration_s : rec->warm.phase_duration_s[k]);
    fprintf(f, "], \"warm_started\": %s", rec->warm.used ? "true" : "false");
    if (rec->warm.note[0]) {
        fprintf(f, ", \"note\": ");
        tldr_json_string(f, rec->warm.note);
    }
    fprintf(f, "}");
}

/* The post-solve findings, one object per group in order of first appearance. */
static void write_findings(FILE *f, const tldr_findings *fd)
{
    for (int i = 0; i < fd->n; i++) {
        int first = 1;
        for (int k = 0; k < i && first; k++) first = strcmp(fd->item[k].group, fd->item[i].group) != 0;
        if (!first) continue;
        key(f, fd->item[i].group);
        fputc('{', f);
        int n = 0;
        for (int k = i; k < fd->n; k++) {
            if (strcmp(fd->item[k].group, fd->item[i].group) != 0) continue;
            fprintf(f, "%s", n++ ? ", " : "");
            tldr_json_string(f, fd->item[k].key);
            fputs(": ", f);
            tldr_json_number(f, fd->item[k].value);
        }
        fputc('}', f);
    }
}

static void write_rods(FILE *f, const tldr_report *r, tldr_error *err)
{
    const tldr_consistent_params *cp = &r->task->rods;
    tldr_rod_usage use[TLDR_CONSISTENT_MAX_RODS];
    const double threshold = 1e-3 * cp->M * cp->g;
    if (tldr_rod_usage_of(r->schedule, cp->K, threshold, use, err) != TLDR_OK) return;
    key(f, "contact_threshold_N");
    fprintf(f, "%.6g", threshold);
    key(f, "contact_gap_tol_m"); /* peak_lambda_N counts points within this of the ground, distant_* the others */
    fprintf(f, "%.6g", TLDR_TOUCHDOWN_GAP_M);
    key(f, "rods");
    fputc('[', f);
    for (int i = 0; i < cp->K; i++) {
        fprintf(f, "%s\n    {\"rod\": %d, \"peak_force_N\": %.6g, \"peak_lambda_N\": %.6g, \"max_extension_m\": %.6g, "
                   "\"distant_lambda_N\": %.6g, \"distant_gap_m\": %.6g, \"distant_at_s\": %.6g, "
                   "\"touchdowns\": %d, \"touchdown_speed_mps\": %.6g, \"contacts_s\": [",
                i ? "," : "", i, use[i].peak_force_N, use[i].peak_lambda_N, use[i].max_extension_m,
                use[i].distant_lambda_N, use[i].distant_gap_m, use[i].distant_at_s, use[i].ntouchdowns,
                use[i].touchdown_speed_mps);
        for (int c = 0; c < use[i].ncontacts; c++)
            fprintf(f, "%s[%.4f, %.4f]", c ? ", " : "", use[i].start_s[c], use[i].end_s[c]);
        fprintf(f, "]}");
    }
    fprintf(f, "\n  ]");
}

/* One "name": seconds member of the timing object. */
static void timing_member(FILE *f, const char *name, double seconds)
{
    fprintf(f, ", \"%s\": ", name);
    tldr_json_number(f, seconds);
}

/* Where the CPU time went: every Ipopt solve of the run (homotopy, refinement, warm task, failed attempts), of it
 * our NLP callbacks and Ipopt's own work (linear algebra), the verification replay, and the rest of the process up
 * to the moment the files are written (tool_cpu_s), split into its parts: the process's start-up (exec and the
 * shared libraries), the problem file, the task, the pipeline besides its solves, the schedule and firmware table. */
static void write_timing(FILE *f, const tldr_report *r)
{
    const tldr_solver_timing *tm = &r->result->record.timing;
    const tldr_run_timing *rt = &r->timing;
    key(f, "timing");
    fprintf(f, "{\"solve_cpu_s\": ");
    tldr_json_number(f, tm->solve_cpu_s);
    timing_member(f, "callbacks_cpu_s", tm->callbacks_cpu_s);
    timing_member(f, "ipopt_cpu_s", tm->solve_cpu_s - tm->callbacks_cpu_s);
    timing_member(f, "verification_cpu_s", rt->verify_cpu_s);
    if (rt->process_cpu_s > 0) {
        timing_member(f, "process_cpu_s", rt->process_cpu_s);
        timing_member(f, "tool_cpu_s", fmax(0.0, rt->process_cpu_s - tm->solve_cpu_s - rt->verify_cpu_s));
        timing_member(f, "startup_cpu_s", rt->startup_cpu_s);
        timing_member(f, "load_cpu_s", rt->load_cpu_s);
        timing_member(f, "task_cpu_s", rt->task_cpu_s);
        timing_member(f, "pipeline_other_cpu_s", fmax(0.0, rt->pipeline_cpu_s - tm->solve_cpu_s));
        timing_member(f, "export_cpu_s", rt->export_cpu_s);
    }
    fprintf(f, ", \"evaluations\": {\"f\": %d, \"grad_f\": %d, \"g\": %d, \"jac_g\": %d, \"hess\": %d}}",
            tm->f_evals, tm->grad_f_evals, tm->g_evals, tm->jac_g_evals, tm->hess_evals);
}

tldr_status tldr_write_summary_json(const tldr_report *r, FILE *f, tldr_error *err)
{
    const tldr_task *t = r->task;
    const tldr_solve_record *rec = &r->result->record;
    const tldr_solution *sol = &r->result->final.solution;
    fprintf(f, "{\n  \"problem\": ");
    tldr_json_string(f, t->info.name);
    key_string(f, "source", t->info.source);
    key_string(f, "tldropt_version", TLDR_VERSION);
    key_string(f, "status", rec->last.status_name);
    key_string(f, "solver_message", tldr_solver_ipopt_message(rec->last.ipopt_status));
    key_string(f, "model", t->info.model_kind);
    key_string(f, "task", t->info.task_kind);
    key_string(f, "objective_kind", tldr_task_objective_name(t));
    key_string(f, "objective_unit", tldr_task_objective_unit(t));
    key(f, "objective");
    tldr_json_number(f, sol->objective);
    key(f, "final_time");
    tldr_json_number(f, sol->final_time_s);
    key_string(f, "transcription", t->info.transcription);
    key(f, "intervals");
    fprintf(f, "%d", tldr_solution_intervals(sol));
    write_between(f, t, &rec->refine);
    write_scheduled(f, t, rec, sol);
    write_findings(f, &r->result->findings);
    fprintf(f, ",\n  \"nlp_variables\": %d,\n  \"nlp_constraints\": %d", rec->n_variables, rec->n_constraints);
    fprintf(f, ",\n  \"iterations\": %d", rec->iterations);
    if (r->result->findings.warnings[0]) key_string(f, "warnings", r->result->findings.warnings);
    if (rec->nsteps) {
        key(f, "homotopy");
        fputc('[', f);
        for (int k = 0; k < rec->nsteps; k++)
            fprintf(f, "%s{\"eps\": %.3g, \"tol\": %.3g, \"iterations\": %d, \"intermediate\": %d}", k ? ", " : "",
                    rec->eps[k], rec->step_tol[k], rec->step_iterations[k], rec->step_cuts[k]);
        fputc(']', f);
    }
    if (t->has_rods) write_rods(f, r, err);
    write_margins(f, r->result->final.ocp, sol);
    if (r->sim) { /* the replay through the plant (docs/simulation.md) */
        fputs(",\n  ", f);
        tldr_sim_write_verification_json(r->sim, f, err);
    }
    if (r->exported) { /* the firmware table's quantisation budget (docs/export-format.md) */
        key(f, "export");
        tldr_export_budget_write_json(tldr_export_table_budget(r->exported), f, 2);
    }
    key(f, "solve_seconds");
    tldr_json_number(f, rec->solve_seconds);
    write_timing(f, r);
    fprintf(f, "\n}\n");
    return TLDR_OK;
}
