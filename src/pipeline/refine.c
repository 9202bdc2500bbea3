/* Mesh refinement (docs/ocp.md §5d): check between the points, split the offending intervals, re-solve on the new
 * meshes from the interpolated solution and multipliers, until the worst violation is below the tolerance or the
 * passes run out. */
#include "pipeline/steps.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void free_meshes(tldr_phase_mesh *m, int n)
{
    for (int k = 0; k < n; k++) free(m[k].frac);
}

/* Every interval whose worst violation v exceeds tol is split into clamp(ceil(sqrt(v / tol)), 2, 4) equal parts
 * (the interpolation error of a smooth arc falls as h^2). */
static int parts_of(double v, double tol) { return v > tol ? (int)fmin(4, fmax(2, ceil(sqrt(v / tol)))) : 1; }

static tldr_status split_meshes(const tldr_solution *sol, const double *viol, double tol, tldr_phase_mesh *out,
                                tldr_error *err)
{
    const double *v = viol;
    for (int p = 0; p < sol->nphases; p++) {
        const tldr_phase_solution *ps = &sol->phases[p];
        int n = 0;
        for (int k = 0; k < ps->intervals; k++) n += parts_of(v[k], tol);
        out[p].intervals = n;
        out[p].frac = malloc(sizeof(double) * (size_t)(n + 1));
        if (!out[p].frac) {
            free_meshes(out, p);
            return tldr_error_set(err, TLDR_ERR_NOMEM, "refine: out of memory (%d intervals)", n);
        }
        int j = 0;
        for (int k = 0; k < ps->intervals; k++) {
            const int parts = parts_of(v[k], tol);
            for (int i = 0; i < parts; i++)
                out[p].frac[j++] = ps->mesh[k] + (ps->mesh[k + 1] - ps->mesh[k]) * i / parts;
        }
        out[p].frac[n] = 1.0;
        v += ps->intervals;
    }
    return TLDR_OK;
}


/* Worst violation between the points of cur, per interval into *viol (reallocated to the interval count), and per
 * quantity into rr->each. */
static tldr_status check(const tldr_task *t, tldr_stage_output *cur, double **viol, tldr_refine_record *rr,
                         tldr_error *err)
{
    const int nint = tldr_solution_intervals(&cur->solution);
    double *nv = realloc(*viol, sizeof(double) * (size_t)(nint + 1));
    if (!nv) return tldr_error_set(err, TLDR_ERR_NOMEM, "refine: out of memory (%d intervals)", nint);
    *viol = nv;
    return tldr_ocp_check_between_each(cur->ocp, &cur->solution, t->solve.check_samples, nv, &rr->final, rr->each,
                                       TLDR_BETWEEN_EACH_MAX, &rr->neach, err);
}

tldr_status tldr_pipeline_refine(const tldr_task *t, const tldr_solver_settings *ss0, int passes, double eps,
                                 tldr_stage_output *cur, tldr_solve_record *rec, tldr_findings *f, tldr_error *err)
{
    tldr_refine_record *rr = &rec->refine;
    memset(rr, 0, sizeof *rr);
    const double tol = t->solve.refine_tol;
    double *viol = NULL;
    tldr_status st = check(t, cur, &viol, rr, err);
    rr->intervals[0] = tldr_solution_intervals(&cur->solution);
    rr->worst[0] = rr->final.worst;
    rr->iterations[0] = rec->iterations;
    rr->objective[0] = cur->solution.objective;
    tldr_duals duals;
    memset(&duals, 0, sizeof duals);
    char failure[512] = "";
    if (st == TLDR_OK && tol > 0 && rr->final.worst > tol && passes > 0) st = tldr_stage_duals(cur, &duals, err);
    while (st == TLDR_OK && tol > 0 && rr->final.worst > tol && rr->npasses < passes && rr->npasses < TLDR_MAX_REFINE) {
        const int np = cur->solution.nphases;
        tldr_phase_mesh meshes[TLDR_TASK_MAX_PHASES];
        if ((st = split_meshes(&cur->solution, viol, tol, meshes, err)) != TLDR_OK) break;
        /* primal and multipliers interpolated from the coarser optimum, restarted near its barrier parameter */
        tldr_solver_settings ss = *ss0;
        char label[64];
        int nnew = 0;
        for (int p = 0; p < np; p++) nnew += meshes[p].intervals;
        snprintf(label, sizeof label, "refinement pass %d (%d intervals)", rr->npasses + 1, nnew);
        ss.stage = label;
        ss.warm_start = 1;
        ss.warm_mu_init = 1e-6;
        const tldr_stage_start from = {&cur->solution, &duals, NULL, NULL, NULL, NULL, 0, 0};
        tldr_stage_output next;
        tldr_error e2 = {0};
        tldr_status sst = tldr_stage_solve(t, meshes, eps, &from, &ss, &next, &e2);
        free_meshes(meshes, np);
        rec->iterations += next.solver.iterations;
        rec->solve_seconds += next.solver.solve_seconds;
        tldr_solver_timing_add(&rec->timing, &next.solver.timing);
        if (sst == TLDR_ERR_INTERRUPTED || sst == TLDR_ERR_TERMINATED) { /* stopped, not failed: nothing is kept */
            tldr_stage_output_free(&next);
            st = tldr_error_set(err, sst, "%s", e2.msg);
            break;
        }
        if (sst != TLDR_OK) {
            snprintf(failure, sizeof failure, "mesh refinement pass %d (%d intervals) did not converge (%.300s); the "
                     "schedule is from the previous mesh", rr->npasses + 1, tldr_solution_intervals(&cur->solution),
                     e2.msg);
            tldr_stage_output_free(&next);
            break;
        }
        tldr_stage_output_free(cur);
        *cur = next;
        rec->last = cur->solver;
        rr->npasses++;
        st = check(t, cur, &viol, rr, err);
        rr->intervals[rr->npasses] = tldr_solution_intervals(&cur->solution);
        rr->worst[rr->npasses] = rr->final.worst;
        rr->iterations[rr->npasses] = cur->solver.iterations;
        rr->objective[rr->npasses] = cur->solution.objective;
        tldr_duals_free(&duals);
        if (st == TLDR_OK && rr->final.worst > tol && rr->npasses < passes) st = tldr_stage_duals(cur, &duals, err);
    }
    tldr_duals_free(&duals);
    free(viol);
    if (st != TLDR_OK) return st;
    if (failure[0]) tldr_findings_warn(f, "%s", failure);
    else if (tol > 0 && rr->final.worst > tol && passes > 0)
        tldr_findings_warn(f, "between the collocation points the schedule violates a constraint by %.2g of its scale "
                              "(%s at t = %.4g s), above transcription.refine_tol = %.2g after %d refinement passes",
                           rr->final.worst, rr->final.what, rr->final.t_s, tol, rr->npasses);
    return TLDR_OK;
}
