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

/* The phases a[0..k) (one layout, contiguous in time) as one phase: their points in order, each joint once (the
 * later phase's first point is dropped: within a group the states are continuous), the mesh over the whole span. */
static tldr_status concatenate(const tldr_phase_solution *a, int k, tldr_phase_solution *b, tldr_error *err)
{
    *b = a[0];
    int intervals = 0, np = 0;
    double T = 0.0;
    for (int j = 0; j < k; j++) {
        intervals += a[j].intervals;
        np += a[j].npoints - (j > 0);
        T += a[j].duration_s;
    }
    const size_t nx = (size_t)a[0].nx, nu = (size_t)a[0].nu;
    double *block = malloc(sizeof(double) * ((size_t)np + (size_t)intervals + 1 + (size_t)np * (2 * nx + nu)));
    b->t = block;
    if (!block) return tldr_error_set(err, TLDR_ERR_NOMEM, "warm start: out of memory");
    b->intervals = intervals;
    b->npoints = np;
    b->duration_s = T;
    b->mesh = b->t + np;
    b->x = b->mesh + intervals + 1;
    b->xdot = b->x + (size_t)np * nx;
    b->u = b->xdot + (size_t)np * nx;
    size_t q = 0, m = 0;
    for (int j = 0; j < k; j++) {
        for (int i = j > 0; i <= a[j].intervals; i++)
            b->mesh[m++] = T > 0 ? (a[j].t0_s - a[0].t0_s + a[j].mesh[i] * a[j].duration_s) / T : 0.0;
        for (int i = j > 0; i < a[j].npoints; i++, q++) {
            b->t[q] = a[j].t[i];
            memcpy(b->x + q * nx, a[j].x + (size_t)i * nx, sizeof(double) * nx);
            memcpy(b->xdot + q * nx, a[j].xdot + (size_t)i * nx, sizeof(double) * nx);
            memcpy(b->u + q * nu, a[j].u + (size_t)i * nu, sizeof(double) * nu);
        }
    }
    return TLDR_OK;
}

/* src (the warm task wt's solution, models from src_ocp) in the layout of t. One phase in t: every src phase in
 * its model (the solution is then read on its concatenated time axis, tldr_ocp_guess_from). Several (a climb's roll
 * and pivot): src's runs of phases of one support mode, in order, are t's phases, each concatenated. */
static tldr_status map_solution(const tldr_solution *src, const tldr_ocp *src_ocp, const tldr_task *wt,
                                const tldr_task *t, tldr_solution *dst, tldr_error *err)
{
    int group[TLDR_TASK_MAX_PHASES], ng = 0;
    if (src->nphases < 1 || src->nphases > TLDR_TASK_MAX_PHASES)
        return tldr_error_set(err, TLDR_ERR_INVALID, "warm start: %d phases (1..%d)", src->nphases,
                              TLDR_TASK_MAX_PHASES);
    for (int p = 0; p < src->nphases; p++) {
        if (t->nphases > 1 && p > 0 && wt->phase[p].support != wt->phase[p - 1].support) ng++;
        group[p] = t->nphases > 1 ? ng : 0;
    }
    if (t->nphases > 1 && (ng + 1 != t->nphases || wt->phase[0].support != t->phase[0].support))
        return tldr_error_set(err, TLDR_ERR_INVALID, "warm start: the %d phases of the warm solution do not make the %d "
                              "phases of the task", src->nphases, t->nphases);
    *dst = *src;
    tldr_phase_solution *mapped = calloc((size_t)src->nphases, sizeof *mapped);
    if (!mapped) return tldr_error_set(err, TLDR_ERR_NOMEM, "warm start: out of memory");
    dst->phases = mapped;
    dst->nphases = 0;
    tldr_status st = TLDR_OK;
    for (int p = 0; p < src->nphases && st == TLDR_OK; p++) {
        st = map_phase(&src->phases[p], tldr_ocp_phase_const(src_ocp, p)->model, t->phase[group[p]].model, &mapped[p],
                       err);
        dst->nphases = p + 1; /* freeable, whatever was allocated */
    }
    if (st != TLDR_OK || t->nphases == 1) return st;
    tldr_solution merged = *src;
    merged.nphases = 0;
    merged.phases = calloc((size_t)t->nphases, sizeof *merged.phases);
    if (!merged.phases) return tldr_error_set(err, TLDR_ERR_NOMEM, "warm start: out of memory");
    for (int g = 0, first = 0; g < t->nphases && st == TLDR_OK; g++) {
        int last = first;
        while (last < src->nphases && group[last] == g) last++;
        st = concatenate(mapped + first, last - first, &merged.phases[g], err);
        merged.nphases = g + 1;
        first = last;
    }
    tldr_solution_free(dst);
    *dst = merged;
    return st;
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
    st = map_solution(&out.solution, out.ocp, wt, t, guess, err);
    tldr_stage_output_free(&out);
    if (st != TLDR_OK) tldr_solution_free(guess);
    return st;
}
