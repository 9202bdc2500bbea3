/* The pipeline's loops over the solve stage (private to src/pipeline). */
#ifndef TLDR_PIPELINE_STEPS_H
#define TLDR_PIPELINE_STEPS_H

#include <stdio.h>

#include "pipeline/record.h"
#include "pipeline/stage.h"

/* The homotopy from ladder rung `first` (0: all of it) on the task's first meshes, started from `start`; a task
 * without relaxed outputs is one stage. The rungs before the last are solved to Ipopt tol max(ss->tol, rung_tol),
 * the last to ss->tol. *out holds the last converged stage (or the failed one). */
tldr_status tldr_pipeline_homotopy(const tldr_task *t, int first, const tldr_stage_start *start,
                                   const tldr_solver_settings *ss, double rung_tol, tldr_stage_output *out,
                                   tldr_solve_record *rec, tldr_error *err);

/* Checks *cur between the points and, while it violates a constraint there by more than the task's refine_tol and
 * passes remain, refines (docs/ocp.md §5d). *cur becomes the last converged mesh; a pass that fails leaves it and
 * adds a warning. rec->refine records every mesh; rec's totals grow. */
tldr_status tldr_pipeline_refine(const tldr_task *t, const tldr_solver_settings *ss, int passes, double eps,
                                 tldr_stage_output *cur, tldr_solve_record *rec, tldr_findings *f, tldr_error *err);

/* Solves the task's warm-start task (with its own solver settings ss) and maps its solution onto the task's variables
 * (by name) into *guess (free with tldr_solution_free). TLDR_OK with w->solved = 0 and a note when the warm solve
 * does not converge. */
tldr_status tldr_pipeline_warm_guess(const tldr_task *t, const tldr_solver_settings *ss, tldr_solution *guess,
                                     tldr_warm_record *w, tldr_error *err);

#endif
