/* The solve pipeline (pipeline.h). */
#include "pipeline/pipeline.h"

#include "pipeline/steps.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/text.h"

void tldr_pipeline_settings_default(tldr_pipeline_settings *s)
{
    memset(s, 0, sizeof *s);
    s->refine = 1;
}

void tldr_pipeline_solver_settings(const tldr_task *t, const tldr_pipeline_settings *s, tldr_solver_settings *ss)
{
    tldr_solver_settings_default(ss);
    ss->tol = t->solve.tol;
    ss->max_iter = t->solve.max_iter;
    ss->print_level = t->solve.print_level;
    ss->max_cpu_time_s = t->solve.max_cpu_time_s;
    ss->limited_memory = t->solve.limited_memory;
    ss->derivative_test = t->solve.derivative_test;
    ss->progress = s ? s->progress : NULL;
    ss->monitor = s ? s->monitor : NULL;
    ss->monitor_ctx = s ? s->monitor_ctx : NULL;
    ss->ipopt_options = s ? s->ipopt_options : NULL;
    ss->n_ipopt_options = s ? s->n_ipopt_options : 0;
}

void tldr_pipeline_result_free(tldr_pipeline_result *res)
{
    if (!res) return;
    tldr_stage_output_free(&res->final);
    memset(res, 0, sizeof *res);
}

/* The homotopy with its rungs before the last at solver.homotopy_tol; if that does not converge, once more from the
 * same start with every rung at solver.tol. The looser rungs take another path, which on some problems fails where
 * the tight one gets through (docs/ocp.md 5c), so a problem the tight ladder solves is never lost to the speed-up. */
static tldr_status homotopy_tight_on_failure(const tldr_task *t, const tldr_stage_start *from,
                                             const tldr_solver_settings *ss, tldr_pipeline_result *res, tldr_error *err)
{
    const double loose = fmax(ss->tol, t->solve.homotopy_tol);
    if (t->nladder < 2 || loose == ss->tol)
        return tldr_pipeline_homotopy(t, 0, from, ss, ss->tol, &res->final, &res->record, err);
    tldr_solve_record tried = res->record;
    tldr_error lerr = {0};
    tldr_status st = tldr_pipeline_homotopy(t, 0, from, ss, loose, &res->final, &tried, &lerr);
    if (st != TLDR_ERR_NOT_CONVERGED) {
        res->record = tried;
        if (st != TLDR_OK && err) *err = lerr;
        return st;
    }
    tldr_stage_output_free(&res->final);
    res->record.iterations = tried.iterations; /* the failed attempt's effort counts */
    res->record.solve_seconds = tried.solve_seconds;
    res->record.timing = tried.timing;
    tldr_findings_warn(&res->findings, "with the homotopy's rungs before the last at solver.homotopy_tol = %g the "
                                       "solve did not converge (%.200s); re-run with every rung at solver.tol = %g",
                       loose, lerr.msg, ss->tol);
    return tldr_pipeline_homotopy(t, 0, from, ss, ss->tol, &res->final, &res->record, err);
}

/* The homotopy, from the warm task's solution when there is one (then only its last rung: the warm solution is
 * already complementary, and the loose rungs would relax it back to the basin the cold homotopy finds), else cold. */
static tldr_status solve_first_mesh(const tldr_task *t, const tldr_pipeline_settings *s, const tldr_solver_settings *ss,
                                    tldr_pipeline_result *res, tldr_error *err)
{
    tldr_solve_record *rec = &res->record;
    if (t->warm_start) {
        tldr_solution guess;
        tldr_solver_settings wss;
        tldr_pipeline_solver_settings(t->warm_start, s, &wss);
        tldr_status st = tldr_pipeline_warm_guess(t, &wss, &guess, &rec->warm, err);
        if (st != TLDR_OK) return st;
        tldr_solver_timing_add(&rec->timing, &rec->warm.timing); /* the CPU split counts every solve of the run */
        if (rec->warm.solved) {
            const tldr_stage_start from = {&guess, NULL, NULL, NULL, NULL, NULL, 0, 0};
            tldr_error werr = {0};
            tldr_solve_record tried = *rec;
            st = tldr_pipeline_homotopy(t, t->nladder > 0 ? t->nladder - 1 : 0, &from, ss, ss->tol, &res->final, &tried,
                                        &werr);
            tldr_solution_free(&guess);
            if (st == TLDR_OK) {
                *rec = tried;
                rec->warm.used = 1;
                const double J = res->final.solution.objective, Jw = rec->warm.objective;
                if (Jw < J - 1e-6 * fabs(J)) /* a local optimum the contact order had found, left for a worse one */
                    tldr_findings_warn(&res->findings, "the scheduled solution that started this solve was better "
                                       "(objective %.9g against %.9g): contact.sequencing: scheduled keeps it", Jw, J);
                return TLDR_OK;
            }
            if (st != TLDR_ERR_NOT_CONVERGED) return tldr_error_set(err, st, "%s", werr.msg);
            rec->timing = tried.timing;
            snprintf(rec->warm.note, sizeof rec->warm.note,
                     "the warm-started implicit solve did not converge (%.150s); solved cold", werr.msg);
            tldr_stage_output_free(&res->final);
        }
    }
    const tldr_stage_start cold = {0};
    if (t->initial_guess) { /* the task's constructed start; its straight lines if the homotopy fails from there */
        tldr_solution guess;
        tldr_status st = t->initial_guess(t, &guess, err);
        if (st != TLDR_OK) return st;
        const tldr_stage_start from = {&guess, NULL, NULL, NULL, NULL, NULL, 0, 0};
        tldr_error gerr = {0};
        st = homotopy_tight_on_failure(t, &from, ss, res, &gerr); /* the failed attempts' effort stays counted */
        tldr_solution_free(&guess);
        if (st == TLDR_OK) return TLDR_OK;
        if (st != TLDR_ERR_NOT_CONVERGED) return tldr_error_set(err, st, "%s", gerr.msg);
        tldr_stage_output_free(&res->final);
        tldr_findings_warn(&res->findings, "from the task's constructed start the solve did not converge (%.200s); "
                                          "retried from the straight-line start", gerr.msg);
    }
    return homotopy_tight_on_failure(t, &cold, ss, res, err);
}

/* Appends to a failed solve's message the constraints its last iterate violates most (which, phase, time). */
static void explain_failure(const tldr_task *t, tldr_stage_output *failed, tldr_error *err)
{
    if (!err || !failed->ocp || !failed->x) return;
    tldr_ocp_violation worst[3];
    int n = 0;
    tldr_error verr = {0};
    if (tldr_ocp_worst_violations(failed->ocp, failed->x, 3, worst, &n, &verr) != TLDR_OK || n == 0) return;
    char buf[TLDR_ERROR_MSG_LEN] = "";
    for (int k = 0; k < n; k++) {
        const tldr_ocp_violation *v = &worst[k];
        char where[96] = "";
        if (v->phase >= 0) snprintf(where, sizeof where, " in phase %d (%s) at t = %.3f s", v->phase,
                                    t->phase[v->phase].label, v->t_s);
        tldr_text_append(buf, sizeof buf, "; ", "%s%s, by %.2g of its scale", v->what, where, v->worst);
    }
    const size_t len = strlen(err->msg);
    snprintf(err->msg + len, sizeof err->msg - len, ". Most violated at the last iterate: %s", buf);
}

tldr_status tldr_pipeline_run(const tldr_task *t, const tldr_pipeline_settings *s, tldr_pipeline_result *res,
                              tldr_error *err)
{
    memset(res, 0, sizeof *res);
    tldr_pipeline_settings defaults;
    if (!s) {
        tldr_pipeline_settings_default(&defaults);
        s = &defaults;
    }
    snprintf(res->findings.warnings, sizeof res->findings.warnings, "%s", t->warnings);
    tldr_solver_settings ss;
    tldr_pipeline_solver_settings(t, s, &ss);
    tldr_status st = solve_first_mesh(t, s, &ss, res, err);
    if (st == TLDR_ERR_NOT_CONVERGED) explain_failure(t, &res->final, err);
    if (st == TLDR_ERR_NOT_CONVERGED && t->failure_hint) t->failure_hint(t, err);
    if (st == TLDR_OK) {
        const double eps = t->nladder ? t->ladder[t->nladder - 1] : NAN;
        st = tldr_pipeline_refine(t, &ss, s->refine ? t->solve.refine_passes : 0, eps, &res->final, &res->record,
                                  &res->findings, err);
    }
    for (int k = 0; k < t->npost && st == TLDR_OK; k++)
        st = t->post_solve[k](t, res->final.ocp, &res->final.solution, &res->findings, err);
    res->record.n_variables = res->final.n;
    res->record.n_constraints = res->final.m;
    res->solved = st == TLDR_OK;
    return st;
}
