/* The warm start of a task from another task's solution (contact.warm_start scheduled: the scheduled roll first).
 * The two tasks' models need not share a layout (the scheduled one carries a clock state): the solution is mapped
 * onto this task's states and controls by their names. */
#include "pipeline/steps.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Column j of `to`'s kind in `from`'s layout, by name; -1 if missing. */
static int column_of(const tldr_model *from, const tldr_model *to, tldr_var_kind kind, int j)
{
    return tldr_model_find(from, kind, to->ops->var_info(to, kind, j).name);
}

static tldr_status map_phase(const tldr_phase_solution *a, const tldr_model *from, const tldr_model *to,
                             tldr_phase_solution *b, tldr_error *err)
{
    *b = *a;
    b->nx = to->nx;
    b->nu = to->nu;
    b->nc = 0;
    b->c = NULL;
    const size_t np = (size_t)a->npoints, nx = (size_t)to->nx, nu = (size_t)to->nu;
    /* one block starting at t, as tldr_solution_free expects */
    double *block = malloc(sizeof(double) * (np + (size_t)a->intervals + 1 + np * (2 * nx + nu)));
    b->t = block;
    if (!block) return tldr_error_set(err, TLDR_ERR_NOMEM, "warm start: out of memory");
    b->mesh = b->t + np;
    b->x = b->mesh + a->intervals + 1;
    b->xdot = b->x + np * nx;
    b->u = b->xdot + np * nx;
    memcpy(b->t, a->t, sizeof(double) * np);
    memcpy(b->mesh, a->mesh, sizeof(double) * (size_t)(a->intervals + 1));
    for (int j = 0; j < to->nx; j++) {
        const int i = column_of(from, to, TLDR_VAR_STATE, j);
        if (i < 0)
            return tldr_error_set(err, TLDR_ERR_INVALID, "warm start: state %s is not in the warm task's model",
                                  to->ops->var_info(to, TLDR_VAR_STATE, j).name);
        for (size_t q = 0; q < np; q++) {
            b->x[q * (size_t)to->nx + (size_t)j] = a->x[q * (size_t)a->nx + (size_t)i];
            b->xdot[q * (size_t)to->nx + (size_t)j] = a->xdot[q * (size_t)a->nx + (size_t)i];
        }
    }
    for (int j = 0; j < to->nu; j++) {
        const int i = column_of(from, to, TLDR_VAR_CONTROL, j);
        if (i < 0)
            return tldr_error_set(err, TLDR_ERR_INVALID, "warm start: control %s is not in the warm task's model",
                                  to->ops->var_info(to, TLDR_VAR_CONTROL, j).name);
        for (size_t q = 0; q < np; q++) b->u[q * (size_t)to->nu + (size_t)j] = a->u[q * (size_t)a->nu + (size_t)i];
    }
    return TLDR_OK;
}

/* src's phases (models from src_ocp) in the layout of `to` (one model for every phase). */
static tldr_status map_solution(const tldr_solution *src, const tldr_ocp *src_ocp, const tldr_model *to,
                                tldr_solution *dst, tldr_error *err)
{
    *dst = *src;
    dst->phases = calloc((size_t)src->nphases, sizeof *dst->phases);
    dst->nphases = 0;
    if (!dst->phases) return tldr_error_set(err, TLDR_ERR_NOMEM, "warm start: out of memory");
    for (int p = 0; p < src->nphases; p++) {
        tldr_status st = map_phase(&src->phases[p], tldr_ocp_phase_const(src_ocp, p)->model, to, &dst->phases[p], err);
        dst->nphases = p + 1; /* freeable, whatever was allocated */
        if (st != TLDR_OK) return st;
    }
    return TLDR_OK;
}

tldr_status tldr_pipeline_warm_guess(const tldr_task *t, const tldr_solver_settings *ss, tldr_solution *guess,
                                     tldr_warm_record *w, tldr_error *err)
{
    memset(guess, 0, sizeof *guess);
    memset(w, 0, sizeof *w);
    const tldr_task *wt = t->warm_start;
    w->attempted = 1;
    tldr_stage_output out;
    tldr_error werr = {0};
    tldr_solver_settings wss = *ss;
    wss.stage = "warm start: the scheduled solve";
    tldr_status st = tldr_stage_solve(wt, NULL, NAN, NULL, &wss, &out, &werr);
    w->iterations = out.solver.iterations;
    w->solve_seconds = out.solver.solve_seconds;
    w->timing = out.solver.timing;
    if (st != TLDR_OK) {
        snprintf(w->note, sizeof w->note, "the scheduled solve failed (%.150s); the implicit solve started cold",
                 werr.msg);
        tldr_stage_output_free(&out);
        return st == TLDR_ERR_NOT_CONVERGED ? TLDR_OK : tldr_error_set(err, st, "%s", werr.msg);
    }
    w->solved = 1;
    w->objective = out.solution.objective;
    w->final_time_s = out.solution.final_time_s;
    w->nphases = out.solution.nphases;
    for (int j = 0; j < out.solution.nphases && j < TLDR_TASK_MAX_PHASES; j++)
        w->phase_duration_s[j] = out.solution.phases[j].duration_s;
    st = map_solution(&out.solution, out.ocp, t->phase[0].model, guess, err);
    tldr_stage_output_free(&out);
    if (st != TLDR_OK) tldr_solution_free(guess);
    return st;
}
