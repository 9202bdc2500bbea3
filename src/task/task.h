/* The task object: everything an optimal-control problem is made of, built once from a problem file.
 *
 * A task owns its models (the physics of each phase and the wrappers stacked on it: product outputs, step
 * clearance, a clock), the OCP description (src/ocp: phases with bounds, scales, guesses, links and jump maps; not
 * transcribed — the pipeline transcribes a copy on every mesh it solves), the relaxed outputs of a complementarity
 * homotopy and its ladder of relaxations, the objective (applied once from a row of src/task/objective.c), the
 * settings of the solve, and a few hooks (a hint for a failed solve, reports after a solve). Builders fill a task
 * from a problem; they are rows of one table (registry.c), {task type, model kind, sequencing, builder}. The
 * problem (src/io) is read only by the builders: nothing downstream of tldr_task_build sees it.
 *
 * A task is created on the heap and never moves, so the models inside it can point at one another and the OCP
 * phases can borrow them. Free with tldr_task_free. */
#ifndef TLDR_TASK_TASK_H
#define TLDR_TASK_TASK_H

#include "io/problem.h"
#include "model/consistent.h"
#include "model/model.h"
#include "ocp/ocp.h"

#define TLDR_TASK_MAX_PHASES 32  /* a scheduled roll has one phase per schedule entry (TLDR_MAX_SCHEDULE) */
#define TLDR_TASK_MAX_MODELS 160 /* physics, wrappers and jump maps over all phases */
#define TLDR_TASK_MAX_RELAXED 256
#define TLDR_TASK_MAX_LADDER 16
#define TLDR_TASK_MAX_ROLES 4096 /* up to 4 per rod and phase: 32 rods over 32 scheduled phases */
#define TLDR_TASK_MAX_FINDINGS 32

/* What a variable means to an objective (objective.c): builders declare roles, objectives weight them. */
typedef enum tldr_role {
    TLDR_ROLE_ACTUATOR_FORCE = 0, /* an actuator's force [N] (min_effort integrates the sum of squares) */
    TLDR_ROLE_POSITIVE_POWER = 1, /* an actuator's positive mechanical power [W] (min_work integrates the sum) */
    TLDR_ROLE_SMOOTHED = 2,       /* a control kept smooth by the regulariser (rod accelerations) */
    TLDR_ROLE_HOVER = 3           /* a dimensionless output whose time integral the objective penalises (idle tips) */
} tldr_role;

typedef struct tldr_task_role {
    int phase;
    tldr_role role;
    tldr_var_kind kind; /* state, control or output of the phase's model */
    int index;
    double scale; /* reference magnitude: the force limit [N], the largest power [W], the acceleration scale */
} tldr_task_role;

/* An output whose upper bound is relaxed to eps * scale during the homotopy (e.g. lambda_i gap_i <= eps M g r). */
typedef struct tldr_relaxed_output {
    int phase, output;
    double scale;
} tldr_relaxed_output;

typedef struct tldr_task_phase {
    char label[40];           /* what the phase is: "roll", "pivot on the edge", "rod 3 pushes", "coast" */
    int support;              /* tldr_support_mode of a consistent-model phase; -1 for other models */
    const tldr_model *model;  /* the top of the phase's model stack: the model its OCP phase uses */
    const char *entry;        /* how it starts from the phase before: NULL (continuous) or an event ("edge impact") */
} tldr_task_phase;

/* A number a post-solve hook found, reported in summary.json as "group": {"key": value, ...}. */
typedef struct tldr_finding {
    char group[32], key[32];
    double value;
} tldr_finding;

typedef struct tldr_findings {
    int n;
    tldr_finding item[TLDR_TASK_MAX_FINDINGS];
    char warnings[1024]; /* "" if none; "; "-separated */
} tldr_findings;

/* Appends a finding (silently dropped beyond TLDR_TASK_MAX_FINDINGS) or a warning. */
void tldr_findings_add(tldr_findings *f, const char *group, const char *key, double value);
void tldr_findings_warn(tldr_findings *f, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Names of the task for reports (static strings from the problem's enums, copies of its name and path). */
typedef struct tldr_task_info {
    char name[128];          /* results/<name>/ */
    char source[4096];       /* the problem file */
    const char *task_kind;   /* "roll", "climb" */
    const char *model_kind;  /* "consistent", "ideal-push", ... */
    const char *transcription; /* "trapezoid", "hermite-simpson" */
    const char *sequencing;  /* "implicit", "scheduled" (rod tasks), or "" */
} tldr_task_info;

/* How the solve runs (from the problem's solver and transcription keys). */
typedef struct tldr_task_solve_settings {
    double tol;            /* solver.tol (Ipopt's tol on the scaled NLP) */
    double homotopy_tol;   /* solver.homotopy_tol: the tol of every relaxed solve before the homotopy's last rung */
    int max_iter;          /* solver.max_iter, per solve */
    int print_level;       /* solver.print_level (Ipopt's 0..12) */
    double max_cpu_time_s; /* solver.max_cpu_time, per solve */
    int limited_memory;    /* solver.hessian limited-memory */
    int derivative_test;   /* solver.derivative_test */
    double refine_tol;   /* transcription.refine_tol: 0 = no threshold */
    int refine_passes;   /* transcription.refine_passes */
    int check_samples;   /* sub-steps per interval of the check between the points (10) */
} tldr_task_solve_settings;

typedef struct tldr_task tldr_task;

/* Hooks (may be NULL). */
typedef void (*tldr_task_failure_hint)(const tldr_task *t, tldr_error *err); /* prefixes a failed solve's message */
typedef tldr_status (*tldr_task_post_solve)(const tldr_task *t, const tldr_ocp *ocp, const tldr_solution *sol,
                                            tldr_findings *out, tldr_error *err);
/* A constructed starting point in the task's variables (any mesh; free with tldr_solution_free). */
typedef tldr_status (*tldr_task_guess)(const tldr_task *t, tldr_solution *out, tldr_error *err);

struct tldr_objective_row; /* objective.h */

struct tldr_task {
    tldr_task_info info;
    tldr_task_solve_settings solve;
    tldr_ocp *spec; /* the OCP description on the first meshes; copied and transcribed by the pipeline */
    int nphases;
    tldr_task_phase phase[TLDR_TASK_MAX_PHASES];
    int nmodels; /* owned models, in creation order (an inner model before its wrappers) */
    tldr_model models[TLDR_TASK_MAX_MODELS];

    const struct tldr_objective_row *objective;
    double horizon_s;            /* the objective's horizon: an upper bound on the final time, or the fixed one */
    double regularization;       /* weights of the smoothing terms (problem keys regularization, jerk_...) */
    double jerk_regularization;
    double hover_weight;         /* limits.hover_weight: the idle-tip term's weight (objective.c) */
    int clock_state;             /* -1, or the index of a clock state in every phase (model/clock_state.h) */
    int nroles;
    tldr_task_role role[TLDR_TASK_MAX_ROLES];

    int nrelaxed;
    tldr_relaxed_output relaxed[TLDR_TASK_MAX_RELAXED];
    int nladder;                        /* homotopy steps; 0 = a single solve */
    double ladder[TLDR_TASK_MAX_LADDER]; /* eps per step */

    /* Rod robots (model consistent): the parameters reports, checks and the simulator need; has_rods 0 otherwise */
    int has_rods;
    tldr_consistent_params rods;
    int climb;        /* a climb: rods.x_e and rods.h describe the step */
    double margin_m;  /* a climb's final centre-of-mass margin beyond the edge */
    double target_roll_rad; /* a roll's target angle (NAN for climbs) */
    int end_at_rest;

    /* Scheduled contact mode: one phase per entry, the pushing rod or TLDR_SCHEDULE_NONE */
    int nschedule;
    int schedule[TLDR_MAX_SCHEDULE];
    int schedule_derived;

    /* A task whose solution is this task's starting point (contact.warm_start scheduled): solved first, then this
     * task from its solution at the last relaxation only; NULL if none. Owned. */
    tldr_task *warm_start;

    tldr_task_failure_hint failure_hint;
    /* A starting point better than the straight lines of the description (e.g. a climb's quasi-static pivot); the
     * pipeline starts from it and falls back to the straight lines when the homotopy fails from it. NULL: none. */
    tldr_task_guess initial_guess;
    int npost;
    tldr_task_post_solve post_solve[6]; /* run in order after a solve */
    char warnings[1024]; /* pre-solve physics warnings ("" if none) */
};

/* Builds the task of a validated problem: looks up the builder of (task type, model, sequencing), runs it, applies
 * the objective. TLDR_ERR_INPUT when no builder handles the combination, TLDR_ERR_INFEASIBLE when a pre-solve
 * check proves it impossible (with the physical numbers in the message). */
tldr_status tldr_task_build(tldr_task **out, const tldr_problem *p, tldr_error *err);

void tldr_task_free(tldr_task *t);

/* Phase p's model (the top of its stack). */
const tldr_model *tldr_task_phase_model(const tldr_task *t, int p);

#endif
