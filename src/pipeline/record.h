/* What the pipeline did, for reports: the homotopy, the meshes of the refinement, the warm start. */
#ifndef TLDR_PIPELINE_RECORD_H
#define TLDR_PIPELINE_RECORD_H

#include "ocp/ocp.h"
#include "solver/solver.h"
#include "task/task.h"

#define TLDR_MAX_REFINE 20
#define TLDR_BETWEEN_EACH_MAX 12 /* violated quantities the record keeps (the worst) */

/* Mesh refinement: one entry per mesh solved, [0] the first. */
typedef struct tldr_refine_record {
    int npasses;                            /* re-solves done (0: the first mesh was feasible between points) */
    int intervals[TLDR_MAX_REFINE + 1];     /* total intervals over the phases */
    double worst[TLDR_MAX_REFINE + 1];      /* worst relative violation between points on that mesh */
    int iterations[TLDR_MAX_REFINE + 1];    /* Ipopt iterations of that solve ([0]: the homotopy's total) */
    double objective[TLDR_MAX_REFINE + 1];
    tldr_ocp_violation final;               /* where the last mesh is worst between points */
    tldr_ocp_violation each[TLDR_BETWEEN_EACH_MAX]; /* the last mesh's violated quantities, worst first */
    int neach;
} tldr_refine_record;

/* What the warm start did (a task with a warm_start task). */
typedef struct tldr_warm_record {
    int attempted, solved;    /* the warm task's solve ran / converged */
    int used;                 /* this task started from its solution (and converged from there) */
    double objective, final_time_s;
    int iterations;
    double solve_seconds;
    tldr_solver_timing timing;
    int nphases;
    double phase_duration_s[TLDR_TASK_MAX_PHASES];
    char note[256];           /* why the warm start was not used ("" when it was) */
} tldr_warm_record;

/* Everything the pipeline did, for reports. */
typedef struct tldr_solve_record {
    tldr_solver_result last;  /* the last Ipopt solve (status, message) */
    int iterations;           /* all Ipopt iterations (homotopy and refinement; not the warm task's) */
    double solve_seconds;     /* wall time inside Ipopt, summed the same way */
    tldr_solver_timing timing; /* CPU time of every Ipopt solve of the run (the warm task's and failed attempts'
                                * included) and of our callbacks in them */
    int n_variables, n_constraints; /* the final NLP */
    int nsteps;               /* homotopy steps solved (0: a single solve) */
    double eps[TLDR_TASK_MAX_LADDER];
    int step_iterations[TLDR_TASK_MAX_LADDER]; /* every attempt of the rung, intermediate ones included */
    int step_cuts[TLDR_TASK_MAX_LADDER];       /* intermediate relaxations the rung needed (homotopy.c) */
    double step_tol[TLDR_TASK_MAX_LADDER];     /* Ipopt tol the rung was solved to (solver.homotopy_tol before the
                                                * last rung, solver.tol at it) */
    tldr_refine_record refine;
    tldr_warm_record warm;
} tldr_solve_record;

#endif
