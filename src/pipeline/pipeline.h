/* The solve pipeline of a task: warm start (another task's solution), the homotopy on the complementarity
 * relaxation, mesh refinement until the schedule holds between the collocation points, the task's post-solve
 * reports. Each step is a loop over one solve stage (stage.h).
 *
 *     task ──► [warm start: the warm task's stage, mapped by variable names]
 *          ──► homotopy: a stage per relaxation eps_k, each warm-started from the last (same mesh)
 *          ──► refinement: check between the points, split the offending intervals, a stage on the new meshes
 *              from the interpolated solution and multipliers, until below tolerance or out of passes
 *          ──► post-solve hook (e.g. a climb's step-intrusion check) ──► result */
#ifndef TLDR_PIPELINE_PIPELINE_H
#define TLDR_PIPELINE_PIPELINE_H

#include <stdio.h>

#include "pipeline/record.h"
#include "pipeline/stage.h"

typedef struct tldr_pipeline_settings {
    FILE *progress;  /* one line per Ipopt iteration (NULL: none) */
    int refine;      /* 1 (default): refine as the task says; 0: check between the points only */
    /* called after every Ipopt iteration of every stage, with the stage's label ("homotopy step 2 of 5",
     * "refinement pass 1 (82 intervals)", "warm start (scheduled)"); may stop the run (solver.h) */
    tldr_solver_monitor_fn monitor;
    void *monitor_ctx;
    const tldr_ipopt_option *ipopt_options; /* solver.ipopt, checked (tldr_solver_check_options); borrowed */
    int n_ipopt_options;
} tldr_pipeline_settings;

void tldr_pipeline_settings_default(tldr_pipeline_settings *s);

/* The outcome. Owns the final stage (its ocp and solution). Free with tldr_pipeline_result_free. */
typedef struct tldr_pipeline_result {
    int solved;               /* 1: final.solution is the answer */
    tldr_stage_output final;  /* the last converged stage */
    tldr_solve_record record;
    tldr_findings findings;   /* the task's post-solve findings and every warning of the solve */
} tldr_pipeline_result;

/* Runs the pipeline on t. TLDR_ERR_NOT_CONVERGED when a solve did not converge (the message names the step and
 * carries the task's hint); res->record says how far it got. res must be freed on every return. */
tldr_status tldr_pipeline_run(const tldr_task *t, const tldr_pipeline_settings *s, tldr_pipeline_result *res,
                              tldr_error *err);

void tldr_pipeline_result_free(tldr_pipeline_result *res);

/* The solver settings of a task's first solve (its solver keys, and s's progress stream). */
void tldr_pipeline_solver_settings(const tldr_task *t, const tldr_pipeline_settings *s, tldr_solver_settings *ss);

#endif
