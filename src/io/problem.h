/* The problem description: everything a YAML problem file says, validated, with defaults filled in.
 * SI units everywhere (m, kg, s, N, rad). The file format is documented in docs/problem-format.md. */
#ifndef TLDR_IO_PROBLEM_H
#define TLDR_IO_PROBLEM_H

#include <stdio.h>

#include "core/status.h"

typedef enum tldr_task_type {
    TLDR_TASK_ROLL = 0, /* roll to a target angle on flat ground */
    TLDR_TASK_CLIMB = 1 /* roll to a step, pivot on its edge, end with the centre of mass beyond the edge */
} tldr_task_type;

typedef enum tldr_model_kind {
    TLDR_MODEL_IDEAL_PUSH = 0, /* sphere rolling without slip, horizontal force at the centre */
    TLDR_MODEL_CONSISTENT = 1, /* planar rigid body with K telescopic rods and contact forces (docs/model-consistent.md) */
    TLDR_MODEL_PAPER = 2,      /* the paper's (Zevering et al., 2024) equations as printed (docs/models.md), for comparison only */
    TLDR_MODEL_PAPER_CORRECTED = 3 /* the paper's equations with errata E5-E8 corrected, for comparison only */
} tldr_model_kind;

typedef enum tldr_objective_kind {
    TLDR_OBJ_MIN_TIME = 0,  /* minimise final time (free), horizon = upper bound if given */
    TLDR_OBJ_MIN_EFFORT = 1, /* minimise the integral of the squared actuator force(s) at fixed horizon */
    TLDR_OBJ_MIN_WORK = 2    /* rods: minimise the positive mechanical work of the actuators at fixed horizon */
} tldr_objective_kind;

typedef enum tldr_transcription_kind {
    TLDR_TRANS_TRAPEZOID = 0,
    TLDR_TRANS_HERMITE_SIMPSON = 1
} tldr_transcription_kind;

typedef enum tldr_hessian_kind { TLDR_HESS_EXACT = 0, TLDR_HESS_LIMITED_MEMORY = 1 } tldr_hessian_kind;

/* contact.sequencing: who decides which rod pushes when (rod rolls, model consistent). */
typedef enum tldr_sequencing_kind {
    TLDR_SEQ_IMPLICIT = 0, /* contact-implicit: one phase, complementarity homotopy, the optimiser picks the order */
    TLDR_SEQ_SCHEDULED = 1 /* one phase per schedule entry, durations optimised, no complementarity */
} tldr_sequencing_kind;

/* contact.warm_start: the start point of the contact-implicit solve. */
typedef enum tldr_warm_start_kind {
    TLDR_WARM_NONE = 0,     /* the straight-line guess */
    TLDR_WARM_SCHEDULED = 1 /* the solution of the scheduled problem (same schedule rules) */
} tldr_warm_start_kind;

#define TLDR_MAX_SCHEDULE 32     /* entries in contact.schedule */
#define TLDR_SCHEDULE_NONE (-1)  /* a schedule entry in which no rod touches the ground (coast) */
#define TLDR_HOVER_WEIGHT_DEFAULT 0.05 /* limits.hover_weight */
#define TLDR_TIP_CLEARANCE_DEFAULT_M 4e-3 /* limits.tip_clearance [m] */
#define TLDR_PIVOT_PUSH_START_DEFAULT 0.5 /* limits.pivot_push_start, share of M g */
#define TLDR_REST_PRELOAD_MAX_DEFAULT 0.1 /* limits.rest_preload_max, share of M g */

/* export.formats bits (the same values as TLDR_EXPORT_FORMAT_* of src/export/export.h) */
#define TLDR_PROBLEM_EXPORT_HEADER 1u
#define TLDR_PROBLEM_EXPORT_CSV 2u
#define TLDR_PROBLEM_EXPORT_JSON 4u

/* 1-based position of a key's value in the source file (0,0 when the value is a default). */
typedef struct tldr_src_loc {
    int line, col;
} tldr_src_loc;

/* A section whose keys a later layer interprets (simulate: is the verification plant's, src/sim): kept as flat
 * "a.b" key paths with their scalar text and position, so that layer can check them and the message can point at
 * FILE:LINE:COL. */
#define TLDR_MAX_OPTIONS 96
typedef struct tldr_problem_option {
    char key[64];    /* "contact.penetration" (relative to the section) */
    char value[64];  /* the scalar as written: "5e-4", "auto", "true" */
    tldr_src_loc key_loc, value_loc;
} tldr_problem_option;

typedef struct tldr_problem_options {
    int n;
    tldr_problem_option item[TLDR_MAX_OPTIONS];
} tldr_problem_options;

/* One entry of solver.ipopt (an Ipopt option by name; docs/problem-format.md). The kinds number like the solver
 * layer's tldr_ipopt_kind; the io layer only reads the YAML, the solver layer checks the option against Ipopt. */
#define TLDR_MAX_IPOPT_OPTIONS 32
typedef enum tldr_ipopt_value_kind {
    TLDR_IPOPT_VALUE_STRING = 0,  /* a word or quoted text; YAML true/false become "yes"/"no" */
    TLDR_IPOPT_VALUE_INTEGER = 1, /* a plain decimal integer */
    TLDR_IPOPT_VALUE_NUMBER = 2   /* a plain decimal number with a fraction or exponent */
} tldr_ipopt_value_kind;

typedef struct tldr_problem_ipopt_option {
    char name[64];
    tldr_ipopt_value_kind kind;
    char text[256]; /* STRING */
    long integer;   /* INTEGER */
    double number;  /* NUMBER */
    tldr_src_loc loc; /* the value's position, for FILE:LINE:COL when the solver layer refuses it */
} tldr_problem_ipopt_option;

typedef struct tldr_problem {
    char source_path[4096]; /* the file it came from ("<string>" for parsed text) */
    char name[128];         /* results/<name>/; [A-Za-z0-9._-], default: file basename without extension */

    struct {
        double radius_m;     /* robot.radius, required, > 0 */
        double mass_kg;      /* robot.mass, required, > 0 */
        double inertia_kgm2; /* robot.inertia about the centre, > 0; default 2/5 m r^2 (solid ball) */
        int inertia_given;   /* 1 if the file set it */
        struct {
            int given;              /* 1 if robot.rods is present (then model defaults to consistent) */
            int count;              /* robot.rods.count K, 1..32, default 10 */
            double phase_rad;       /* robot.rods.phase: body angle of rod 0 from the downward vertical, default 0 */
            double moving_mass_kg;  /* robot.rods.moving_mass m_r >= 0, default 0.1 */
            double mass_radius_m;   /* robot.rods.mass_radius rho_0 >= 0 (centre to moving mass at l = 0), default r */
            int mass_radius_given;
            double stroke_m;        /* robot.rods.stroke l_max > 0, required with rods */
            double max_speed_mps;   /* robot.rods.max_speed > 0, default 0.1 */
            double max_accel_mps2;  /* robot.rods.max_accel > 0, default 1.0: bounds the rod acceleration (smooth
                                       setpoints; without it the interpolated speed overshoots between nodes) */
            double max_force_N;     /* robot.rods.max_force > 0, required with rods */
            tldr_src_loc max_force_loc, stroke_loc;
        } rods;
    } robot;

    struct {
        double gravity_mps2; /* world.gravity, > 0; default 9.81 */
        struct {
            double sphere; /* world.friction.sphere mu_s >= 0 (sphere-ground), default 0.5 */
            double tip;    /* world.friction.tip mu_t >= 0 (rod tip-ground), default 0.5 */
            double edge;   /* world.friction.edge mu_E >= 0 (sphere-step edge), default 0.9 */
            tldr_src_loc sphere_loc, tip_loc; /* where sphere / tip were given (0,0 for defaults) */
        } friction;
    } world;

    struct {
        tldr_task_type type;     /* task.type, required: roll */
        double distance_m;       /* task.distance (roll) > 0 [m]; one of distance / target_roll is required */
        tldr_src_loc distance_loc;
        double target_roll_rad;  /* task.target_roll > 0 [rad]; with rods, the roll angle to reach (= distance / r) */
        int target_roll_given;
        int end_at_rest;         /* task.end_at_rest: true (default) = end with zero roll and rod rates */
        int leverage_only;       /* task.leverage_only: true = no rod may touch the ground (roll by shifting mass) */
        double step_height_m;    /* climb: task.step_height h, required, 0 < h < radius */
        double step_distance_m;  /* climb: task.step_distance >= 0, centre travel before the sphere meets the edge
                                    (0 = already touching it), default 0 */
        int arrive_at_rest;      /* climb: task.arrive_at_rest, default false: the sphere may meet the edge moving
                                    (an inelastic impact, angular momentum about the edge conserved); true: it
                                    must arrive at rest */
        double margin_m;         /* climb: task.margin >= 0, how far the centre of mass must end beyond the edge [m]
                                    when the sphere lands on the top, default 0 */
    } task;

    tldr_model_kind model; /* model, default ideal-push */

    struct {
        double max_force_N; /* limits.max_force > 0 [N], required for ideal-push (rods use robot.rods.max_force) */
        tldr_src_loc max_force_loc;
        /* Margins of a rod schedule, so that it survives what the rigid model leaves out (docs/problem-format.md): */
        double min_shell_force;    /* limits.min_shell_force: the shell's normal force while rolling >= this fraction
                                      of the robot's weight M g; default 0.1 */
        double min_edge_force;     /* limits.min_edge_force: the edge's normal force while pivoting >= this fraction
                                      of M g; default 0.1 */
        double friction_margin;    /* limits.friction_margin in [0, 1): friction use |T| / (mu N) <= 1 - margin at the
                                      shell and the edge; default 0.1 */
        double touchdown_speed_mps; /* limits.touchdown_speed >= 0: fastest approach of a rod tip to the ground when it
                                       touches down [m/s]; default 0.02 */
        double touchdown_time_s;   /* limits.touchdown_time > 0: the approach slows as gap / touchdown_time before
                                      touch-down [s]; default 0.1 */
        double force_margin;       /* limits.force_margin in [0, 1): the plan's actuator forces stay within
                                      (1 - margin) max_force, the rest is the actuators' headroom for tracking; 0.1 */
        double speed_margin;       /* limits.speed_margin in [0, 1): the plan's rod speeds within (1 - margin)
                                      max_speed; default 0.1 */
        double rest_preload;       /* limits.rest_preload: a roll that ends at rest ends wedged, a rod tip pressing on
                                      the ground in front and one behind, each side with this share of M g; 0.05 */
        double rest_preload_max;   /* limits.rest_preload_max >= rest_preload: and at most this share, so the wedge
                                      does not lean on the plan's tip friction (docs/problem-format.md); default
                                      min(0.9, max(TLDR_REST_PRELOAD_MAX_DEFAULT, 2 rest_preload)) */
        double hover_weight;       /* limits.hover_weight >= 0: weight of the idle-tip term (an extended tip skimming
                                      the ground while pushing little) added to the objective; default
                                      TLDR_HOVER_WEIGHT_DEFAULT */
        double tip_clearance_m;    /* limits.tip_clearance >= 0: in a leverage-only roll an extended tip stays this
                                      far off the ground [m]; default TLDR_TIP_CLEARANCE_DEFAULT_M */
        double pivot_push_start;   /* limits.pivot_push_start >= 0: in a scheduled climb's pivot a push that begins at a
                                      phase boundary starts with at most this share of M g; default
                                      TLDR_PIVOT_PUSH_START_DEFAULT */
        int pivot_land_first;      /* limits.pivot_land_first: in a climb's pivot a rod pushes at a collocation point
                                      only if its tip was down at the point before (no force ramped in while the tip
                                      is in the air); default 0 */
        tldr_src_loc margin_loc;   /* the last margin key given (0,0: none) */
    } limits;

    tldr_objective_kind objective; /* objective, default min_time */
    double horizon_s;              /* horizon: fixed final time for min_effort (required there), upper bound on the
                                      final time for min_time (default 100 s there) */
    int horizon_given;
    double regularization;         /* regularization >= 0: weight of the rod-acceleration term added to the objective,
                                      w * (objective unit) * integral of sum (ldd_i / a_ref)^2 dt / t_ref, see
                                      docs/problem-format.md; default 1e-4 */
    double jerk_regularization;    /* jerk_regularization >= 0: weight of the rod-acceleration-rate term,
                                      w * (objective unit) * integral of sum (d(ldd_i / a_ref)/ds)^2 ds over each
                                      phase's normalised time s (ocp.h rate_quad); it removes the trapezoid's
                                      odd-even acceleration chatter (at a cost: docs/problem-format.md); default 0 */

    struct {
        double eps_start; /* contact.eps_start: first relaxation of lambda_i gap_i <= eps M g r, default 1e-2 */
        double eps_final; /* contact.eps_final: last relaxation (decades from start to final), default 1e-6 */
        tldr_sequencing_kind sequencing; /* contact.sequencing, default implicit */
        tldr_warm_start_kind warm_start; /* contact.warm_start, default none (implicit sequencing only) */
        int schedule_given;              /* 1 if contact.schedule is a list; 0 for `auto` or absent (derived) */
        int schedule_len;                /* entries in schedule, 1..TLDR_MAX_SCHEDULE when given */
        int schedule[TLDR_MAX_SCHEDULE]; /* pushing rod per phase, 0..count-1, or TLDR_SCHEDULE_NONE (coast) */
        tldr_src_loc sequencing_loc, warm_start_loc, schedule_loc; /* values' positions (0,0 for defaults) */
        tldr_src_loc schedule_item_loc[TLDR_MAX_SCHEDULE];
    } contact;

    /* simulate: settings of the verification replay (docs/simulation.md); checked by src/sim through the app */
    tldr_problem_options simulate;

    /* export: the firmware setpoint tables that solve writes beside the schedule (docs/export-format.md); rods only */
    struct {
        int enabled;              /* export.enabled, default true */
        double rate_hz;           /* export.rate [Hz], 1 .. 100000, default 200 */
        int rate_given;           /* 1: export.rate given (that rate or a refusal); 0: the default, raised to the lowest
                                   * rate that meets every bound when 200 Hz does not */
        unsigned formats;         /* export.formats: bits TLDR_PROBLEM_EXPORT_* (header 1, csv 2, json 4), default all */
        double extension_bound_m; /* export.extension_bound [m], player vs plan, default 5e-5 */
        double velocity_bound_mps; /* export.velocity_bound [m/s], default 1e-3 */
        double force_bound_N;     /* export.force_bound [N], default 0.5 */
        int check_points;         /* export.check_points, comparison times per knot interval, 1 .. 1000, default 20 */
        tldr_src_loc loc;         /* the export: key (0,0: absent) */
    } export_;

    struct {
        tldr_transcription_kind method; /* transcription.method: trapezoid (default) | hermite-simpson */
        int intervals;                  /* transcription.intervals, default 100, 1..100000 */
        /* transcription.refine_tol: after the solve every interval is resampled at 10 sub-steps through the
         * interpolant (always; the worst is reported); with refine_passes > 0, while some bound or path constraint
         * is violated there by more than this fraction of its scale, those intervals are split and the problem
         * re-solved from the interpolated solution. 0: no threshold. Default 1e-4. */
        double refine_tol;
        int refine_passes;              /* transcription.refine_passes: at most this many re-solves, default 0 (check only), 0..20 */
    } transcription;

    struct {
        double tol;                 /* solver.tol, Ipopt's tol, default 1e-9, > 0 */
        double homotopy_tol;        /* solver.homotopy_tol: Ipopt's tol on the homotopy's relaxed rungs before the last,
                                     * default 1e-5 (never tighter than tol) */
        int max_iter;               /* solver.max_iter, default 3000, >= 0 */
        int print_level;            /* solver.print_level, Ipopt's 0..12, default 0 */
        double max_cpu_time_s;      /* solver.max_cpu_time, default 600, > 0 */
        tldr_hessian_kind hessian;  /* solver.hessian: exact (default) | limited-memory */
        int derivative_test;        /* solver.derivative_test: false (default) | true (Ipopt second-order test) */
        int n_ipopt;                /* solver.ipopt: extra Ipopt options in file order (io/problem_ipopt.c) */
        tldr_problem_ipopt_option ipopt[TLDR_MAX_IPOPT_OPTIONS];
    } solver;
} tldr_problem;

/* Fills every field with its default; required fields are left NaN/zero so validation catches them. */
void tldr_problem_defaults(tldr_problem *p);

/* Loads and validates a problem file. On failure returns TLDR_ERR_INPUT (or TLDR_ERR_IO if it cannot be read) and
 * err->msg is "FILE:LINE:COL: message" (1-based line and column of the offending key or value). */
tldr_status tldr_problem_load(const char *path, tldr_problem *p, tldr_error *err);

/* Same, from text in memory; display_name is used as FILE in messages. */
tldr_status tldr_problem_parse_string(const char *text, const char *display_name, tldr_problem *p,
                                      tldr_error *err);

/* Writes the fully defaulted problem as YAML that loads back to the same struct, with units in comments. */
void tldr_problem_print(FILE *out, const tldr_problem *p);

/* Writes the solver.ipopt entries as "  ipopt:" and one "    name: value" line each (nothing when there are none),
 * in a form that loads back to the same options: strings quoted, numbers in the shortest round-trip form with a
 * decimal point or exponent. Meant for the `solver:` block of tldr_problem_print. */
void tldr_problem_print_ipopt(FILE *out, const tldr_problem *p);

/* Names used in the file format ("roll", "ideal-push", "min_time", "trapezoid", ...). */
const char *tldr_task_type_name(tldr_task_type t);
const char *tldr_model_kind_name(tldr_model_kind k);
const char *tldr_objective_kind_name(tldr_objective_kind k);
const char *tldr_transcription_kind_name(tldr_transcription_kind k);
const char *tldr_sequencing_kind_name(tldr_sequencing_kind k);
const char *tldr_warm_start_kind_name(tldr_warm_start_kind k);

#endif
