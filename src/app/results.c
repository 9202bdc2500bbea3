/* Result files of a solve: schedule.csv (values at the collocation points) and summary.json. */
#include <math.h>
#include <stdio.h>
#include <string.h>


#include "app/solve.h"
#include "app/plots.h"
#include "app/rod_plots.h"
#include "model/consistent.h"
#include "core/atomic_file.h"

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
        else if (c < 0x20) fprintf(f, "\\u%04x", c);
        else fputc(c, f);
    }
    fputc('"', f);
}

/* JSON has no NaN/Inf: write null instead. */
static void json_number(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.10g", v);
    else fputs("null", f);
}

static void write_schedule(FILE *f, const tldr_solve_report *rep)
{
    const tldr_model *m = &rep->model;
    fprintf(f, "t [s],phase");
    for (int i = 0; i < m->nx; i++) {
        tldr_var_info v = m->ops->var_info(m, TLDR_VAR_STATE, i);
        fprintf(f, ",%s [%s]", v.name, v.unit);
    }
    for (int i = 0; i < m->nu; i++) {
        tldr_var_info v = m->ops->var_info(m, TLDR_VAR_CONTROL, i);
        fprintf(f, ",%s [%s]", v.name, v.unit);
    }
    for (int i = 0; i < m->nc; i++) {
        tldr_var_info v = m->ops->var_info(m, TLDR_VAR_OUTPUT, i);
        fprintf(f, ",%s [%s]", v.name, v.unit);
    }
    fputc('\n', f);
    const tldr_solution *s = &rep->solution;
    for (int p = 0; p < s->nphases; p++) {
        const tldr_phase_solution *ps = &s->phases[p];
        for (int q = 0; q < ps->npoints; q++) {
            fprintf(f, "%.9g,%d", ps->t[q], p);
            for (int i = 0; i < ps->nx; i++) fprintf(f, ",%.9g", ps->x[(size_t)q * ps->nx + i]);
            for (int i = 0; i < ps->nu; i++) fprintf(f, ",%.9g", ps->u[(size_t)q * ps->nu + i]);
            for (int i = 0; i < ps->nc; i++) fprintf(f, ",%.9g", ps->c[(size_t)q * ps->nc + i]);
            fputc('\n', f);
        }
    }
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
static void write_margins(FILE *f, const tldr_solve_report *rep)
{
    enum { MAXK = 48 };
    char names[MAXK][48], units[MAXK][24];
    double worst[MAXK], at[MAXK];
    int eq[MAXK], nk = 0;
    for (int ph = 0; ph < rep->solution.nphases; ph++) {
        const tldr_phase *P = tldr_ocp_phase(rep->ocp, ph);
        const tldr_model *m = P->model;
        const tldr_phase_solution *ps = &rep->solution.phases[ph];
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
    fprintf(f, ",\n  \"constraint_margins\": [");
    for (int k = 0; k < nk; k++)
        fprintf(f, "%s\n    {\"constraint\": \"%s\", \"unit\": \"%s\", \"%s\": %.4g, \"at_s\": %.4f}", k ? "," : "",
                names[k], units[k], eq[k] ? "max_residual" : "min_margin", worst[k], at[k]);
    fprintf(f, "\n  ]");
}

static int total_intervals(const tldr_solution *sol)
{
    int n = 0;
    for (int k = 0; k < sol->nphases; k++) n += sol->phases[k].intervals;
    return n;
}

/* Feasibility between the collocation points and the mesh refinement that led there. */
static void write_between(FILE *f, const tldr_problem *p, const tldr_solve_report *rep)
{
    const tldr_refine_record *rr = &rep->refine;
    fprintf(f, ",\n  \"between_points\": {\"samples_per_interval\": 10, \"tolerance\": %.3g, \"worst\": %.4g",
            p->transcription.refine_tol, rr->final.worst);
    if (rr->final.worst > 0) {
        fprintf(f, ", \"where\": ");
        json_string(f, rr->final.what);
        fprintf(f, ", \"at_s\": %.4f", rr->final.t_s);
    }
    fprintf(f, ", \"meshes\": [");
    for (int k = 0; k <= rr->npasses; k++)
        fprintf(f, "%s{\"intervals\": %d, \"worst\": %.4g, \"objective\": %.10g, \"iterations\": %d}", k ? ", " : "",
                rr->intervals[k], rr->worst[k], rr->objective[k], rr->iterations[k]);
    fprintf(f, "]}");
}

static void write_summary(FILE *f, const tldr_problem *p, const tldr_solve_report *rep)
{
    const tldr_solver_result *r = &rep->solver;
    fprintf(f, "{\n  \"problem\": ");
    json_string(f, p->name);
    fprintf(f, ",\n  \"source\": ");
    json_string(f, p->source_path);
    fprintf(f, ",\n  \"tldropt_version\": ");
    json_string(f, TLDR_VERSION);
    fprintf(f, ",\n  \"status\": ");
    json_string(f, r->status_name);
    fprintf(f, ",\n  \"solver_message\": ");
    json_string(f, tldr_solver_ipopt_message(r->ipopt_status));
    fprintf(f, ",\n  \"model\": ");
    json_string(f, tldr_model_kind_name(p->model));
    fprintf(f, ",\n  \"task\": ");
    json_string(f, tldr_task_type_name(p->task.type));
    fprintf(f, ",\n  \"objective_kind\": ");
    json_string(f, tldr_objective_kind_name(p->objective));
    fprintf(f, ",\n  \"objective_unit\": ");
    json_string(f, p->objective == TLDR_OBJ_MIN_TIME ? "s" : p->objective == TLDR_OBJ_MIN_WORK ? "J" : "N^2 s");
    fprintf(f, ",\n  \"objective\": ");
    json_number(f, rep->solution.objective);
    fprintf(f, ",\n  \"final_time\": ");
    json_number(f, rep->solution.final_time_s);
    fprintf(f, ",\n  \"transcription\": ");
    json_string(f, tldr_transcription_kind_name(p->transcription.method));
    fprintf(f, ",\n  \"intervals\": %d", total_intervals(&rep->solution));
    write_between(f, p, rep);
    if (rep->has_sched) {
        const tldr_scheduled_report *sr = &rep->sched;
        fprintf(f, ",\n  \"scheduled\": {\"schedule\": [");
        for (int k = 0; k < sr->nentries; k++)
            if (sr->entry[k] == TLDR_SCHEDULE_NONE) fprintf(f, "%s\"none\"", k ? ", " : "");
            else fprintf(f, "%s%d", k ? ", " : "", sr->entry[k]);
        fprintf(f, "], \"derived\": %s, \"solved\": %s, \"objective\": %.10g, \"iterations\": %d, "
                   "\"phase_durations_s\": [",
                sr->derived ? "true" : "false", sr->solved ? "true" : "false", sr->objective, sr->iterations);
        for (int k = 0; k < sr->nentries; k++) fprintf(f, "%s%.6g", k ? ", " : "", sr->phase_duration_s[k]);
        fprintf(f, "], \"warm_started\": %s", sr->warm_started ? "true" : "false");
        if (sr->note[0]) {
            fprintf(f, ", \"note\": ");
            json_string(f, sr->note);
        }
        fprintf(f, "}");
    }
    if (rep->climb) {
        fprintf(f, ",\n  \"step_intrusion\": {\"depth_m\": %.4g, \"rod\": %d", rep->step_intrusion_m,
                rep->step_intrusion_rod);
        if (rep->step_intrusion_rod >= 0) fprintf(f, ", \"at_s\": %.4f", rep->step_intrusion_t_s);
        fprintf(f, "}");
    }
    fprintf(f, ",\n  \"nlp_variables\": %d,\n  \"nlp_constraints\": %d", rep->n_variables, rep->n_constraints);
    fprintf(f, ",\n  \"iterations\": %d", r->iterations);
    if (rep->warnings[0]) {
        fprintf(f, ",\n  \"warnings\": ");
        json_string(f, rep->warnings);
    }
    if (rep->nsteps) {
        fprintf(f, ",\n  \"homotopy\": [");
        for (int k = 0; k < rep->nsteps; k++)
            fprintf(f, "%s{\"eps\": %.3g, \"iterations\": %d}", k ? ", " : "", rep->eps[k], rep->step_iterations[k]);
        fprintf(f, "]");
    }
    const tldr_consistent_params *cp = rep->has_rods ? &rep->rods : NULL;
    if (cp) {
        tldr_rod_usage use[TLDR_CONSISTENT_MAX_RODS];
        tldr_error e;
        if (tldr_rod_usage_of(rep, 1e-3 * cp->M * cp->g, use, cp->K, &e) == TLDR_OK) {
            fprintf(f, ",\n  \"contact_threshold_N\": %.6g,\n  \"rods\": [", 1e-3 * cp->M * cp->g);
            for (int i = 0; i < cp->K; i++) {
                fprintf(f, "%s\n    {\"rod\": %d, \"peak_force_N\": %.6g, \"peak_lambda_N\": %.6g, "
                           "\"max_extension_m\": %.6g, \"contacts_s\": [",
                        i ? "," : "", i, use[i].peak_force_N, use[i].peak_lambda_N, use[i].max_extension_m);
                for (int c = 0; c < use[i].ncontacts; c++)
                    fprintf(f, "%s[%.4f, %.4f]", c ? ", " : "", use[i].start_s[c], use[i].end_s[c]);
                fprintf(f, "]}");
            }
            fprintf(f, "\n  ]");
        }
    }
    write_margins(f, rep);
    fprintf(f, ",\n  \"solve_seconds\": ");
    json_number(f, r->solve_seconds);
    fprintf(f, "\n}\n");
}

/* reference.json: only what a re-run reproduces (no timings, no iteration counts), so shipped problems' committed
 * results do not churn. summary.json holds the run-specific figures and is not committed. */
static void write_reference(FILE *f, const tldr_problem *p, const tldr_solve_report *rep)
{
    fprintf(f, "{\n  \"problem\": ");
    json_string(f, p->name);
    fprintf(f, ",\n  \"status\": ");
    json_string(f, rep->solver.status_name);
    fprintf(f, ",\n  \"model\": ");
    json_string(f, tldr_model_kind_name(p->model));
    fprintf(f, ",\n  \"task\": ");
    json_string(f, tldr_task_type_name(p->task.type));
    fprintf(f, ",\n  \"objective_kind\": ");
    json_string(f, tldr_objective_kind_name(p->objective));
    fprintf(f, ",\n  \"objective\": %.12g", rep->solution.objective);
    fprintf(f, ",\n  \"final_time\": %.12g", rep->solution.final_time_s);
    fprintf(f, ",\n  \"transcription\": ");
    json_string(f, tldr_transcription_kind_name(p->transcription.method));
    fprintf(f, ",\n  \"intervals\": %d,\n  \"phases\": %d\n}\n", total_intervals(&rep->solution), rep->solution.nphases);
}

tldr_status tldr_app_write_results(const tldr_problem *p, const tldr_solve_report *rep, const char *dir,
                                   tldr_error *err)
{
    if (!rep->solved) return tldr_error_set(err, TLDR_ERR_INVALID, "results: nothing to write (not solved)");
    tldr_status st = tldr_mkdir_p(dir, err);
    if (st != TLDR_OK) return st;
    char path_csv[4096], path_json[4096], path_ref[4096];
    snprintf(path_csv, sizeof path_csv, "%s/schedule.csv", dir);
    snprintf(path_json, sizeof path_json, "%s/summary.json", dir);
    snprintf(path_ref, sizeof path_ref, "%s/reference.json", dir);
    tldr_atomic_file csv, json, ref;
    if ((st = tldr_atomic_open(&csv, path_csv, err)) != TLDR_OK) return st;
    if ((st = tldr_atomic_open(&json, path_json, err)) != TLDR_OK) { tldr_atomic_abort(&csv); return st; }
    if ((st = tldr_atomic_open(&ref, path_ref, err)) != TLDR_OK) {
        tldr_atomic_abort(&csv);
        tldr_atomic_abort(&json);
        return st;
    }
    write_schedule(csv.fp, rep);
    write_summary(json.fp, p, rep);
    write_reference(ref.fp, p, rep);
    if ((st = tldr_atomic_commit(&csv, err)) != TLDR_OK) { tldr_atomic_abort(&json); tldr_atomic_abort(&ref); return st; }
    if ((st = tldr_atomic_commit(&json, err)) != TLDR_OK) { tldr_atomic_abort(&ref); return st; }
    if ((st = tldr_atomic_commit(&ref, err)) != TLDR_OK) return st;
    char path_svg[4096], title[256];
    snprintf(path_svg, sizeof path_svg, "%s/schedule.svg", dir);
    snprintf(title, sizeof title, "%s: %s, %s, objective %.6g %s", p->name, tldr_model_kind_name(p->model),
             tldr_objective_kind_name(p->objective), rep->solution.objective,
             p->objective == TLDR_OBJ_MIN_TIME ? "s" : p->objective == TLDR_OBJ_MIN_WORK ? "J" : "N^2 s");
    if (rep->has_rods) return tldr_rod_plots_write(rep, title, dir, err);
    return tldr_app_plot_schedule(rep, title, path_svg, err);
}
