/* Orchestration of `tldropt solve`: problem -> task OCP -> Ipopt -> results files. */
#ifndef TLDR_APP_SOLVE_H
#define TLDR_APP_SOLVE_H

#include <stdio.h>

#include "io/problem.h"
#include "model/consistent.h"
#include "model/model.h"
#include "ocp/ocp.h"
#include "solver/solver.h"

typedef struct tldr_solve_options {
    const char *outdir; /* NULL: results/<name> */
    FILE *progress;     /* per-iteration progress lines (NULL: none) */
    /* Start from this solution (any mesh, any phase count: see tldr_ocp_guess_from) instead of the task's
     * straight-line guess; NULL: the straight-line guess. Borrowed for the call. */
    const tldr_solution *initial_guess;
} tldr_solve_options;

#define TLDR_MAX_REFINE 20

/* Mesh refinement after the solve (transcription.refine_tol): one entry per mesh solved, [0] the first. */
typedef struct tldr_refine_record {
    int npasses;                            /* re-solves done (0: the first mesh was feasible between points) */
    int intervals[TLDR_MAX_REFINE + 1];     /* total intervals over the phases */
    double worst[TLDR_MAX_REFINE + 1];      /* worst relative violation between points on that mesh */
    int iterations[TLDR_MAX_REFINE + 1];    /* Ipopt iterations of that solve ([0]: the homotopy's total) */
    double objective[TLDR_MAX_REFINE + 1];
    tldr_ocp_violation final;               /* where the last mesh is worst between points */
} tldr_refine_record;

#define TLDR_MAX_RELAXED 256
#define TLDR_MAX_HOMOTOPY 16

/* An output whose upper bound is relaxed to eps * scale during the homotopy (e.g. lambda_i gap_i <= eps M g r). */
typedef struct tldr_relaxed_output {
    int phase, output;
    double scale;
} tldr_relaxed_output;

/* What a scheduled solve did (both modes); tldr_app_solve_scheduled_report fills it. */
typedef struct tldr_scheduled_report {
    int nentries;                       /* schedule used */
    int entry[TLDR_MAX_SCHEDULE];       /* pushing rod per phase, TLDR_SCHEDULE_NONE for a coast */
    int derived;                        /* 1 when derived from the geometry (contact.schedule auto) */
    int solved;                         /* the scheduled solve converged */
    double objective;                   /* its objective (same units as the implicit one) */
    double final_time_s;
    int iterations;                     /* its Ipopt iterations */
    double solve_seconds;               /* its Ipopt wall time */
    double phase_duration_s[TLDR_MAX_SCHEDULE];
    /* implicit + warm_start scheduled only */
    int warm_started;                   /* 1 when the implicit solve started from the scheduled solution */
    char note[256];                     /* why the warm start was not used ("" when it was, or not asked) */
} tldr_scheduled_report;

/* What a solve produced; owns the models, the ocp and the solution. Free with tldr_solve_report_free. */
typedef struct tldr_solve_report {
    tldr_model model;        /* the model the phase uses (may wrap `physics`) */
    tldr_model physics;      /* the wrapped physics model when `model` is a wrapper, else unused */
    tldr_model model_b, physics_b;   /* a second phase's models (climb: pivot on the edge after rolling to it) */
    tldr_model jump;                 /* the jump map between the phases (climb: impact on the edge), if any */
    tldr_model guarded, guarded_b;   /* climbs: the product wrappers that model / model_b (step clearance) wrap */
    int has_rods;                    /* 1 for rod-model tasks; then `rods` holds the robot's parameters */
    tldr_consistent_params rods;
    int climb;                       /* 1 when the task is a climb: rods.x_e and rods.h describe the step */
    char warnings[1024];             /* pre-solve physics warnings ("" if none); the CLI prints them */
    tldr_ocp *ocp;
    int nrelaxed;
    tldr_relaxed_output relaxed[TLDR_MAX_RELAXED];
    int nsteps;                         /* homotopy steps (0: a single solve) */
    double eps[TLDR_MAX_HOMOTOPY];      /* relaxation per step */
    int step_iterations[TLDR_MAX_HOMOTOPY];
    tldr_solution solution; /* valid when solved */
    tldr_solver_result solver;
    int n_variables, n_constraints;
    int solved; /* 1 when Ipopt converged */
    tldr_refine_record refine;
    /* climbs: the deepest a rod tip gets inside the step (app/rod_geometry.h), 0 = never; rod -1 then */
    double step_intrusion_m, step_intrusion_t_s;
    int step_intrusion_rod;
    int has_sched;                   /* contact.sequencing scheduled or contact.warm_start scheduled: sched is set */
    tldr_scheduled_report sched;
} tldr_solve_report;

/* Ipopt settings from the problem's solver keys (and the options' progress stream). */
void tldr_app_solver_settings(const tldr_problem *p, const tldr_solve_options *opt, tldr_solver_settings *ss);

/* Builds the task's OCP from the problem (model, bounds, objective, scaling) into rep->model / rep->ocp. */
tldr_status tldr_app_build_task(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err);

/* Builds, solves and fills rep. TLDR_ERR_NOT_CONVERGED when Ipopt did not converge (rep->solver says why). */
tldr_status tldr_app_solve(const tldr_problem *p, const tldr_solve_options *opt, tldr_solve_report *rep,
                           tldr_error *err);

/* Writes schedule.csv, summary.json and schedule.svg into dir (created if needed), each atomically. */
tldr_status tldr_app_write_results(const tldr_problem *p, const tldr_solve_report *rep, const char *dir,
                                   tldr_error *err);

void tldr_solve_report_free(tldr_solve_report *rep);

#endif
