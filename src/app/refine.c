/* Mesh refinement after a solve (transcription.refine_tol / refine_passes; docs/ocp.md §5d): check between the
 * points, split the offending intervals, rebuild the task on the new meshes and re-solve from the interpolated
 * solution and multipliers, until the worst violation is below the tolerance or the passes run out. */
#include "app/refine.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void free_meshes(tldr_phase_mesh *m, int n)
{
    for (int k = 0; k < n; k++) free(m[k].frac);
}

/* The solution's meshes, with every interval whose worst violation v exceeds tol split into
 * clamp(ceil(sqrt(v / tol)), 2, 4) equal parts (the interpolation error of a smooth arc falls as h^2). */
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

static int total_intervals(const tldr_solution *sol)
{
    int n = 0;
    for (int p = 0; p < sol->nphases; p++) n += sol->phases[p].intervals;
    return n;
}

/* Re-solves on the meshes from the previous solution `prev`, rebuilding rep in place (the phases borrow models that
 * live inside rep, so rep itself must not move). The relaxed outputs stay at the homotopy's last eps. */
static tldr_status resolve_on(const tldr_problem *p, const tldr_solver_settings *ss0, const tldr_phase_mesh *meshes,
                              const tldr_solution *prev, tldr_duals *duals, tldr_solve_report *rep,
                              tldr_solver_result *res, tldr_error *err)
{
    const int nsteps = rep->nsteps;
    const double eps_last = nsteps ? rep->eps[nsteps - 1] : 0;
    tldr_solve_report_free(rep);
    tldr_status st = tldr_app_build_task_meshed(p, meshes, prev->nphases, rep, err);
    if (st != TLDR_OK) return st;
    tldr_nlp nlp;
    st = nsteps ? tldr_app_set_relaxation(rep, eps_last, &nlp, err) : tldr_ocp_nlp(rep->ocp, &nlp, err);
    if (st != TLDR_OK) return st;
    double *x = malloc(sizeof(double) * (size_t)(3 * nlp.n + nlp.m));
    if (!x) return tldr_error_set(err, TLDR_ERR_NOMEM, "refine: out of memory for %d variables", nlp.n);
    double *zl = x + nlp.n, *zu = zl + nlp.n, *lam = zu + nlp.n;
    st = tldr_ocp_guess_from(rep->ocp, prev, x, err);
    tldr_solver_settings ss = *ss0;
    if (duals->nphases) { /* primal and multipliers interpolated from the coarser optimum */
        if (st == TLDR_OK) st = tldr_ocp_duals_guess(rep->ocp, duals, lam, zl, zu, err);
        ss.warm_start = 1;
        ss.warm_mu_init = 1e-6;
    } else { /* no multipliers from the first solve (scheduled mode): the primal guess alone, near the boundary */
        ss.mu_init = 1e-6;
    }
    if (st == TLDR_OK) st = tldr_solver_solve(&nlp, &ss, x, lam, zl, zu, res, err);
    if (st == TLDR_OK) st = tldr_ocp_extract(rep->ocp, x, &rep->solution, err);
    if (st == TLDR_OK) {
        tldr_duals_free(duals);
        st = tldr_ocp_duals_extract(rep->ocp, lam, zl, zu, duals, err);
    }
    rep->n_variables = nlp.n;
    rep->n_constraints = nlp.m;
    free(x);
    return st;
}

tldr_status tldr_app_refine_mesh(const tldr_problem *p, const tldr_solver_settings *ss, tldr_duals *duals,
                                 tldr_solve_report *rep, tldr_error *err)
{
    tldr_refine_record rec;
    memset(&rec, 0, sizeof rec);
    const double tol = p->transcription.refine_tol;
    int nint = total_intervals(&rep->solution);
    double *viol = malloc(sizeof(double) * (size_t)nint);
    if (!viol) return tldr_error_set(err, TLDR_ERR_NOMEM, "refine: out of memory");
    tldr_status st = tldr_ocp_check_between(rep->ocp, &rep->solution, 10, viol, &rec.final, err);
    rec.intervals[0] = nint;
    rec.worst[0] = rec.final.worst;
    rec.iterations[0] = rep->solver.iterations;
    rec.objective[0] = rep->solution.objective;
    /* what the rebuilds reset: the homotopy's record and the total effort */
    const int nsteps = rep->nsteps;
    double eps[TLDR_MAX_HOMOTOPY];
    int step_its[TLDR_MAX_HOMOTOPY];
    memcpy(eps, rep->eps, sizeof eps);
    memcpy(step_its, rep->step_iterations, sizeof step_its);
    int total_its = rep->solver.iterations;
    double total_s = rep->solver.solve_seconds;
    char failure[512] = "";
    while (st == TLDR_OK && tol > 0 && rec.final.worst > tol && rec.npasses < p->transcription.refine_passes &&
           rec.npasses < TLDR_MAX_REFINE) {
        tldr_phase_mesh meshes[8], old[8];
        const int np = rep->solution.nphases;
        if (np > 8) {
            st = tldr_error_set(err, TLDR_ERR_INVALID, "refine: %d phases (at most 8 are refined)", np);
            break;
        }
        if ((st = split_meshes(&rep->solution, viol, tol, meshes, err)) != TLDR_OK) break;
        for (int k = 0; k < np; k++) {
            const tldr_phase_solution *ps = &rep->solution.phases[k];
            old[k].intervals = ps->intervals;
            old[k].frac = malloc(sizeof(double) * (size_t)(ps->intervals + 1));
            if (old[k].frac) memcpy(old[k].frac, ps->mesh, sizeof(double) * (size_t)(ps->intervals + 1));
            else st = tldr_error_set(err, TLDR_ERR_NOMEM, "refine: out of memory");
        }
        tldr_solution prev = rep->solution; /* taken over: rep is rebuilt */
        memset(&rep->solution, 0, sizeof rep->solution);
        tldr_solver_result res;
        memset(&res, 0, sizeof res);
        tldr_error e2 = {0};
        if (st == TLDR_OK) {
            rep->nsteps = nsteps;
            memcpy(rep->eps, eps, sizeof eps);
            st = resolve_on(p, ss, meshes, &prev, duals, rep, &res, &e2);
        }
        total_its += res.iterations;
        total_s += res.solve_seconds;
        if (st == TLDR_OK) {
            rec.npasses++;
            nint = total_intervals(&rep->solution);
            double *nv = realloc(viol, sizeof(double) * (size_t)nint);
            if (!nv) st = tldr_error_set(err, TLDR_ERR_NOMEM, "refine: out of memory");
            else viol = nv;
            if (st == TLDR_OK) st = tldr_ocp_check_between(rep->ocp, &rep->solution, 10, viol, &rec.final, err);
            rec.intervals[rec.npasses] = nint;
            rec.worst[rec.npasses] = rec.final.worst;
            rec.iterations[rec.npasses] = res.iterations;
            rec.objective[rec.npasses] = rep->solution.objective;
            rep->solver = res;
            tldr_solution_free(&prev);
        } else {
            /* keep the last good mesh and solution: rebuild it (deterministic) and hand the solution back */
            snprintf(failure, sizeof failure, "mesh refinement pass %d (%d intervals) did not converge (%.300s); the "
                     "schedule is from the previous mesh", rec.npasses + 1, total_intervals(&prev), e2.msg);
            tldr_solution_free(&rep->solution);
            tldr_solve_report_free(rep);
            st = tldr_app_build_task_meshed(p, old, np, rep, err);
            if (st == TLDR_OK) {
                rep->solution = prev;
                rep->solved = 1;
            } else {
                tldr_solution_free(&prev);
            }
            free_meshes(meshes, np);
            free_meshes(old, np);
            break;
        }
        free_meshes(meshes, np);
        free_meshes(old, np);
    }
    free(viol);
    rep->nsteps = nsteps;
    memcpy(rep->eps, eps, sizeof eps);
    memcpy(rep->step_iterations, step_its, sizeof step_its);
    rep->solver.iterations = total_its;
    rep->solver.solve_seconds = total_s;
    rep->refine = rec;
    rep->solved = st == TLDR_OK;
    if (st == TLDR_OK && failure[0]) {
        size_t n = strlen(rep->warnings);
        snprintf(rep->warnings + n, sizeof rep->warnings - n, "%s%s", n ? "; " : "", failure);
    } else if (st == TLDR_OK && tol > 0 && rec.final.worst > tol && p->transcription.refine_passes > 0) {
        size_t n = strlen(rep->warnings);
        snprintf(rep->warnings + n, sizeof rep->warnings - n,
                 "%sbetween the collocation points the schedule violates a constraint by %.2g of its scale (%s at "
                 "t = %.4g s), above transcription.refine_tol = %.2g after %d refinement passes",
                 n ? "; " : "", rec.final.worst, rec.final.what, rec.final.t_s, tol, rec.npasses);
    }
    return st;
}
