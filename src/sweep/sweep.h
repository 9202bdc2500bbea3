/* Design sweeps: one problem solved at many points of a grid (or a zip, or a Latin hypercube sample) over any of its
 * keys, each point in its own worker process, resumable and shardable; the points' results collected into one table,
 * a summary and plots. The file format and the folder layout are documented in docs/sweeps.md.
 *
 * A point is an ordinary problem file, DIR/points/<id>/problem.yaml (the base problem with the point's values set),
 * solved by the ordinary command, `tldropt solve DIR/points/<id>/problem.yaml -o DIR/points/<id>/result`, in a child
 * process (fork + exec of the tldropt binary: Ipopt with MUMPS is not thread-safe, and a crashing point must not take
 * the sweep down). The result folder is a result set (core/result_set.h), complete or absent, so a point is done
 * when its result folder or its recorded failure (DIR/points/<id>/outcome.json) exists, and a killed sweep resumes
 * where it stopped.
 *
 * Use:
 *     tldr_sweep *sw;
 *     tldr_sweep_load(&sw, "sweeps/climb.yaml", &err);   // parses, expands, checks every point's problem
 *     tldr_sweep_run_settings rs;
 *     tldr_sweep_run_settings_default(&rs);
 *     rs.exe = "/usr/bin/tldropt";
 *     tldr_sweep_run(sw, "results/climb", &rs, &stats, &err);   // the points of the shard, at most rs.jobs at once
 *     tldr_sweep_collect("results/climb", &totals, &err);       // sweep.csv, summary.json, plots from DIR alone
 *     tldr_sweep_free(sw);
 */
#ifndef TLDR_SWEEP_SWEEP_H
#define TLDR_SWEEP_SWEEP_H

#include <stdio.h>

#include "core/status.h"

#define TLDR_SWEEP_MAX_AXES 8
#define TLDR_SWEEP_MAX_POINTS 100000
#define TLDR_SWEEP_MAX_SOLVE_ARGS 8

typedef struct tldr_sweep tldr_sweep; /* opaque: the parsed, expanded and checked sweep */

typedef enum tldr_sweep_combine {
    TLDR_SWEEP_GRID = 0,  /* every combination of the axes' values, the last axis fastest */
    TLDR_SWEEP_ZIP = 1,   /* the i-th value of every axis together (all axes equally long) */
    TLDR_SWEEP_SAMPLE = 2 /* `samples` points of a Latin hypercube over the axes, from `seed` */
} tldr_sweep_combine;

/* Parses the sweep file at path, reads its base problem, expands the points and checks that every point is a valid
 * problem (loaded from the text that will be its problem file). TLDR_ERR_INPUT with "FILE:LINE:COL: message" for a
 * bad sweep file, and for a point that is not a valid problem "FILE:LINE:COL: point ID (key = value, ...): message",
 * at the place in the sweep file (or its base) that set the offending value; TLDR_ERR_IO when a file cannot be read.
 * *sw is NULL on failure. */
tldr_status tldr_sweep_load(tldr_sweep **sw, const char *path, tldr_error *err);

void tldr_sweep_free(tldr_sweep *sw);

const char *tldr_sweep_name(const tldr_sweep *sw);       /* the sweep's name (results/<name>/) */
const char *tldr_sweep_path(const tldr_sweep *sw);       /* the sweep file as given */
tldr_sweep_combine tldr_sweep_get_combine(const tldr_sweep *sw);
int tldr_sweep_npoints(const tldr_sweep *sw);
int tldr_sweep_naxes(const tldr_sweep *sw);
const char *tldr_sweep_axis_key(const tldr_sweep *sw, int axis);   /* "robot.rods.stroke" */
const char *tldr_sweep_axis_unit(const tldr_sweep *sw, int axis);  /* "m", "" when dimensionless or unknown */
const char *tldr_sweep_point_id(const tldr_sweep *sw, int point);  /* "0007": zero-padded, at least 4 digits */
const char *tldr_sweep_value(const tldr_sweep *sw, int point, int axis); /* the value's text in the point's file */

/* The text of a point's problem file (NUL-terminated; the caller frees it). */
tldr_status tldr_sweep_point_text(const tldr_sweep *sw, int point, char **text, tldr_error *err);

/* Creates DIR/points/ with the plan (plan.json: the points and their values, what collect reads) and each point's
 * folder and problem file, for the points with index = shard_index (mod shard_count) (0 and 1: all). A rerun into the
 * same DIR finds the same files; a plan or problem file that differs from the existing one where that point has
 * results is refused (TLDR_ERR_INPUT: the sweep or its base changed), one without results is rewritten. */
tldr_status tldr_sweep_prepare(const tldr_sweep *sw, const char *dir, int shard_index, int shard_count,
                               tldr_error *err);

/* ---- running -------------------------------------------------------------------------------------------------- */

typedef struct tldr_sweep_run_settings {
    const char *exe;  /* the tldropt executable each point runs (`EXE solve FILE -o DIR ...`); required */
    int jobs;         /* solves at once (>= 1); default 1 */
    int shard_index;  /* run the points with index = shard_index (mod shard_count); default 0 of 1 */
    int shard_count;
    int retry_failed; /* 1: a point with a recorded failure is solved again; default 0 (failures are results) */
    const char *solve_args[TLDR_SWEEP_MAX_SOLVE_ARGS]; /* appended to every solve's command line ("--no-verify") */
    int nsolve_args;
    FILE *progress;   /* NULL (default): quiet; else a line "points done / total, failures, time left" rewritten in
                       * place (for a terminal) */
} tldr_sweep_run_settings;

void tldr_sweep_run_settings_default(tldr_sweep_run_settings *s);

/* What a run did (its shard only). */
typedef struct tldr_sweep_run_stats {
    int in_shard;        /* points of the shard */
    int already_done;    /* found done and skipped */
    int ran;             /* solved (or attempted) by this run */
    int busy;            /* left alone: another live run holds their lock */
    int solved, not_converged, refused, errors; /* outcomes of the points this run solved */
    double wall_s;       /* from the first launch to the last exit */
    double cpu_s;        /* user + system CPU of the solves (wait4's rusage) */
} tldr_sweep_run_stats;

/* Prepares DIR (tldr_sweep_prepare for the shard) and solves every point of the shard that is not done, at most
 * s->jobs at once. A failed point (exit 1 not converged or refused before solving, 2 bad input, 3 I/O, killed by a
 * signal) is recorded in its outcome.json and never stops the sweep; TLDR_OK once every point of the shard is done.
 * On SIGINT, SIGTERM or SIGHUP the running solves are stopped (and not recorded) and TLDR_ERR_IO says how far it
 * got; running the same command again continues. Points another live run is solving (their lock is held) are left to
 * it. */
tldr_status tldr_sweep_run(const tldr_sweep *sw, const char *dir, const tldr_sweep_run_settings *s,
                           tldr_sweep_run_stats *stats, tldr_error *err);

/* ---- collecting ----------------------------------------------------------------------------------------------- */

typedef struct tldr_sweep_totals {
    char name[128];          /* the sweep's */
    int points, solved, not_converged, refused, errors, pending;
    int verification_failed; /* solved points whose replay through the plant failed */
    double cpu_s;            /* of the points with a recorded CPU time */
    char plots[2][32];       /* the SVG files written ("map.svg", "axis.svg"); "" for none */
} tldr_sweep_totals;

/* From DIR alone (its plan and the points' folders, whoever ran them): DIR/sweep.csv (one row per point: axis values,
 * status, objective, final time, peak actuator force, verification verdict, CPU seconds), DIR/summary.json (the
 * totals) and the plots: for two axes map.svg (feasibility map, objective as colour), for one axis axis.svg (objective
 * and peak force against the axis). Each file is written atomically. Points not yet done are rows with status
 * "pending". */
tldr_status tldr_sweep_collect(const char *dir, tldr_sweep_totals *totals, tldr_error *err);

/* ---- Slurm ---------------------------------------------------------------------------------------------------- */

typedef struct tldr_sweep_slurm_settings {
    const char *exe;        /* absolute path of tldropt on the cluster's nodes; required */
    const char *sweep_path; /* absolute path of the sweep file; required */
    const char *dir;        /* absolute path of the output folder; required */
    int tasks;              /* array tasks (1 .. points); 0 (default): one per point, at most 1000 */
    const char *solve_args[TLDR_SWEEP_MAX_SOLVE_ARGS];
    int nsolve_args;
} tldr_sweep_slurm_settings;

void tldr_sweep_slurm_settings_default(tldr_sweep_slurm_settings *s);

/* Prepares DIR (every point) and writes DIR/slurm/ as one result set: array.sbatch (`--array=0-(N-1)`, each task
 * `sweep run --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`), collect.sbatch (`sweep collect DIR`) and
 * submit.sh (submits the array, then the collect job with --dependency=afterok on it). The scripts' #SBATCH lines are
 * the resources a user edits. *tasks_out (may be NULL) gets the number of array tasks. */
tldr_status tldr_sweep_slurm_write(const tldr_sweep *sw, const tldr_sweep_slurm_settings *s, int *tasks_out,
                                   tldr_error *err);

#endif
