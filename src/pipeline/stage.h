/* One solve stage: a task transcribed on given meshes at a given relaxation, solved from a given start.
 *
 *     solve_stage(task, meshes, relaxation, start) -> solution, multipliers, solver record
 *
 * Every stage transcribes its own copy of the task's OCP description (tldr_ocp_copy), so the task never changes and
 * stages can differ in mesh and relaxation. The homotopy (a ladder of relaxations on one mesh), the mesh refinement
 * (one relaxation on finer meshes) and the scheduled warm start (another task's solution as the start) are loops
 * over this stage (pipeline.c). */
#ifndef TLDR_PIPELINE_STAGE_H
#define TLDR_PIPELINE_STAGE_H

#include "ocp/ocp.h"
#include "solver/solver.h"
#include "task/task.h"

/* Phase p's mesh: `intervals` intervals at fractions frac[0..intervals] of its duration (NULL: uniform). */
typedef struct tldr_phase_mesh {
    int intervals;
    double *frac;
} tldr_phase_mesh;

/* Where a stage starts (every member may be NULL/0: the task's straight-line guess, no multipliers). */
typedef struct tldr_stage_start {
    const tldr_solution *guess; /* any mesh, same variables (tldr_ocp_guess_from) */
    const tldr_duals *duals;    /* multipliers per unit time, any mesh (tldr_ocp_duals_guess) */
    /* The NLP vectors of a previous stage on the same meshes (a homotopy step): used as they are. n and m must
     * match this stage's NLP. */
    const double *x, *lambda, *z_lo, *z_hi;
    int n, m;
} tldr_stage_start;

/* What a stage produced. Owns everything; free with tldr_stage_output_free. */
typedef struct tldr_stage_output {
    tldr_ocp *ocp;             /* the transcribed copy (its bounds at this stage's relaxation) */
    int n, m;                  /* NLP size */
    double *x, *lambda, *z_lo, *z_hi; /* the last iterate and its multipliers (NLP vectors) */
    tldr_solver_result solver;
    int solved;                /* converged: solution is valid */
    tldr_solution solution;
} tldr_stage_output;

/* meshes: one per phase of the task, or NULL for the description's own. eps: the relaxation of the task's relaxed
 * outputs (their upper bounds become eps * scale); ignored when the task has none. TLDR_ERR_NOT_CONVERGED when Ipopt
 * did not converge (out->solver says why; out->x holds the last iterate). On any return out must be freed. */
tldr_status tldr_stage_solve(const tldr_task *t, const tldr_phase_mesh *meshes, double eps,
                             const tldr_stage_start *start, const tldr_solver_settings *ss, tldr_stage_output *out,
                             tldr_error *err);

/* The stage's multipliers per unit time (for the next mesh). */
tldr_status tldr_stage_duals(const tldr_stage_output *out, tldr_duals *d, tldr_error *err);

void tldr_stage_output_free(tldr_stage_output *out);

#endif
