/* One solve stage (stage.h). */
#include "pipeline/stage.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void tldr_stage_output_free(tldr_stage_output *out)
{
    if (!out) return;
    tldr_solution_free(&out->solution);
    tldr_ocp_free(out->ocp);
    free(out->x); /* one block: x, z_lo, z_hi, lambda */
    memset(out, 0, sizeof *out);
}

/* The task's description transcribed on the meshes at relaxation eps. */
static tldr_status transcribe(const tldr_task *t, const tldr_phase_mesh *meshes, double eps, tldr_ocp **ocp,
                              tldr_error *err)
{
    tldr_status st = tldr_ocp_copy(t->spec, ocp, err);
    const int np = tldr_ocp_num_phases(t->spec);
    for (int p = 0; meshes && p < np && st == TLDR_OK; p++)
        st = tldr_ocp_set_mesh(*ocp, p, meshes[p].intervals, meshes[p].frac, err);
    for (int k = 0; k < t->nrelaxed && st == TLDR_OK; k++) {
        const tldr_relaxed_output *ro = &t->relaxed[k];
        tldr_ocp_phase(*ocp, ro->phase)->c_hi[ro->output] = eps * ro->scale;
    }
    /* The back-offs (ocp.h c_backoff) make the final plan hold its margins between the points; a relaxation the
     * homotopy only passes through is solved without them, so the path to the last rung is the one the margins'
     * bounds alone give (with them on every rung, gallery climbs that solve ended locally infeasible mid-ladder). */
    if (st == TLDR_OK && t->nladder > 0 && !(eps <= t->ladder[t->nladder - 1]))
        for (int p = 0; p < np; p++) {
            tldr_phase *ph = tldr_ocp_phase(*ocp, p);
            for (int i = 0; i < ph->nc; i++) ph->c_backoff[i] = 0;
        }
    if (st == TLDR_OK) st = tldr_ocp_build(*ocp, err);
    return st;
}

tldr_status tldr_stage_solve(const tldr_task *t, const tldr_phase_mesh *meshes, double eps,
                             const tldr_stage_start *start, const tldr_solver_settings *ss, tldr_stage_output *out,
                             tldr_error *err)
{
    memset(out, 0, sizeof *out);
    static const tldr_stage_start cold = {0};
    if (!start) start = &cold;
    tldr_status st = transcribe(t, meshes, eps, &out->ocp, err);
    tldr_nlp nlp;
    if (st == TLDR_OK) st = tldr_ocp_nlp(out->ocp, &nlp, err);
    if (st != TLDR_OK) return st;
    out->n = nlp.n;
    out->m = nlp.m;
    out->x = malloc(sizeof(double) * (size_t)(3 * nlp.n + nlp.m + 1));
    if (!out->x) return tldr_error_set(err, TLDR_ERR_NOMEM, "solve: out of memory for %d variables", nlp.n);
    out->z_lo = out->x + nlp.n;
    out->z_hi = out->z_lo + nlp.n;
    out->lambda = out->z_hi + nlp.n;
    memset(out->z_lo, 0, sizeof(double) * (size_t)(2 * nlp.n + nlp.m));
    if (start->x) {
        if (start->n != nlp.n || start->m != nlp.m)
            return tldr_error_set(err, TLDR_ERR_INVALID, "solve stage: the start has %d variables and %d constraints, "
                                  "the NLP %d and %d", start->n, start->m, nlp.n, nlp.m);
        memcpy(out->x, start->x, sizeof(double) * (size_t)nlp.n);
        if (start->lambda) memcpy(out->lambda, start->lambda, sizeof(double) * (size_t)nlp.m);
        if (start->z_lo) memcpy(out->z_lo, start->z_lo, sizeof(double) * (size_t)nlp.n);
        if (start->z_hi) memcpy(out->z_hi, start->z_hi, sizeof(double) * (size_t)nlp.n);
    } else if (start->guess) {
        st = tldr_ocp_guess_from(out->ocp, start->guess, out->x, err);
    } else {
        st = tldr_ocp_initial_guess(out->ocp, out->x, err);
    }
    if (st == TLDR_OK && start->duals && start->duals->nphases)
        st = tldr_ocp_duals_guess(out->ocp, start->duals, out->lambda, out->z_lo, out->z_hi, err);
    if (st != TLDR_OK) return st;
    st = tldr_solver_solve(&nlp, ss, out->x, out->lambda, out->z_lo, out->z_hi, &out->solver, err);
    if (st != TLDR_OK) return st;
    st = tldr_ocp_extract(out->ocp, out->x, &out->solution, err);
    out->solved = st == TLDR_OK;
    return st;
}

tldr_status tldr_stage_duals(const tldr_stage_output *out, tldr_duals *d, tldr_error *err)
{
    return tldr_ocp_duals_extract(out->ocp, out->lambda, out->z_lo, out->z_hi, d, err);
}
