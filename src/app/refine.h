/* Mesh refinement and what it needs from the solve orchestration (private to src/app). */
#ifndef TLDR_APP_REFINE_H
#define TLDR_APP_REFINE_H

#include "app/solve.h"

/* One phase's mesh: `intervals` intervals at fractions frac[0..intervals] of its duration. */
typedef struct tldr_phase_mesh {
    int intervals;
    double *frac;
} tldr_phase_mesh;

/* Builds the task into rep (zeroed first); meshes[0..nmeshes-1] (may be NULL) replace the phases' uniform meshes. */
tldr_status tldr_app_build_task_meshed(const tldr_problem *p, const tldr_phase_mesh *meshes, int nmeshes,
                                       tldr_solve_report *rep, tldr_error *err);

/* Homotopy update (solver/homotopy.h): the relaxed outputs' upper bounds become eps * scale; fills *nlp. ctx: rep. */
tldr_status tldr_app_set_relaxation(void *ctx, double eps, tldr_nlp *nlp, tldr_error *err);

/* rep holds a solved task and duals its final multipliers (from tldr_ocp_duals_extract; zero phases: none). While
 * the worst violation between the points exceeds transcription.refine_tol and passes remain, refines and re-solves.
 * On return rep holds the refined task, or after a failed re-solve the last good one again, with a warning;
 * rep->refine records every mesh. */
tldr_status tldr_app_refine_mesh(const tldr_problem *p, const tldr_solver_settings *ss, tldr_duals *duals,
                                 tldr_solve_report *rep, tldr_error *err);

#endif
