/* The application layer: what the commands of the CLI do, end to end. The CLI parses arguments and calls one of
 * these; everything else (loading, building, solving, writing) happens below. Each returns a tldr_status whose
 * tldr_status_exit_code is the process's exit status, and writes user-facing lines to `out` (results) and `log`
 * (warnings, progress); either may be NULL. */
#ifndef TLDR_APP_APP_H
#define TLDR_APP_APP_H

#include <stdio.h>

#include "core/status.h"

typedef struct tldr_app_solve_options {
    const char *outdir; /* NULL: results/<name> */
    int progress;       /* 1: one line per Ipopt iteration on log */
    int no_verify;      /* 1: no replay through the plant (--no-verify) */
    int timing;         /* 1: a closing line on out with the CPU time of each part of the run (--timing) */
    FILE *out, *log;
} tldr_app_solve_options;

/* `tldropt solve FILE`: validates FILE, builds its task, solves it and writes the result files into the output
 * directory (nothing when anything fails). */
tldr_status tldr_app_solve(const char *path, const tldr_app_solve_options *opt, tldr_error *err);

typedef struct tldr_app_export_options {
    const char *schedule_dir; /* the solve's results folder (NULL: results/<name>) */
    const char *outdir;       /* NULL: <schedule_dir>/firmware */
    const char *rate;         /* "--rate HZ" instead of export.rate (NULL: the file's) */
    const char *formats;      /* "--format header,csv,json" instead of export.formats (NULL: the file's) */
    FILE *out;
} tldr_app_export_options;

/* `tldropt export FILE`: the firmware setpoint tables of FILE's stored schedule (its results folder's schedule.csv)
 * at FILE's export settings, or the options', into their own result set. TLDR_ERR_INFEASIBLE when the quantisation
 * budget exceeds a bound (the message gives the numbers and a rate that meets every bound). */
tldr_status tldr_app_export(const char *path, const tldr_app_export_options *opt, tldr_error *err);

typedef struct tldr_app_simulate_options {
    const char *schedule_dir; /* the solve's results folder (NULL: results/<name>) */
    const char *outdir;       /* NULL: <schedule_dir>/simulation */
    const char *spread;       /* "--spread friction=0.2,mass=0.05" (NULL: simulate.spread keys, no spread run unless
                               * one of these four is given) */
    const char *samples, *seed, *jobs;
    FILE *out;
} tldr_app_simulate_options;

/* `tldropt simulate FILE`: FILE's stored schedule replayed through the plant (src/sim) as the firmware plays it, and
 * with a spread, on perturbed robots; a verdict, never an error, when the robot fails. */
tldr_status tldr_app_simulate(const char *path, const tldr_app_simulate_options *opt, tldr_error *err);

typedef struct tldr_app_sweep_options {
    const char *outdir; /* -o DIR (NULL: results/<sweep name>) */
    const char *jobs;   /* run: "-j N", solves at once (NULL: the number of cores) */
    const char *shard;  /* run: "--shard I/N", the points with index = I (mod N) (NULL: all) */
    const char *tasks;  /* slurm: "--tasks N", array tasks (NULL: one per point, at most 1000) */
    int retry_failed;   /* run: 1 solves points with a recorded failure again */
    int no_verify;      /* run, slurm: --no-verify passed to every solve */
    FILE *out, *log;    /* log gets the progress line when it is a terminal */
} tldr_app_sweep_options;

/* `tldropt sweep run SWEEP`: every point of the sweep (or of its shard) not yet done, each `tldropt solve` in a
 * worker process, at most N at once, into DIR/points/<id>/; without --shard then `sweep collect DIR`. A failed point
 * is a result, not an error; the status is an error only for a bad sweep file (or a point that is not a valid
 * problem, found before anything runs), an I/O error, or an interruption (run it again to continue). */
tldr_status tldr_app_sweep_run(const char *path, const tldr_app_sweep_options *opt, tldr_error *err);

/* `tldropt sweep collect DIR`: DIR/sweep.csv, summary.json and the plots from the points' folders. */
tldr_status tldr_app_sweep_collect(const char *dir, const tldr_app_sweep_options *opt, tldr_error *err);

/* `tldropt sweep slurm SWEEP`: DIR prepared and DIR/slurm/ written (a job array of shards and a collect job after
 * it; docs/sweeps.md). */
tldr_status tldr_app_sweep_slurm(const char *path, const tldr_app_sweep_options *opt, tldr_error *err);

/* `tldropt check FILE`: validates FILE and prints the fully defaulted problem (itself a valid problem file). */
tldr_status tldr_app_check(const char *path, FILE *out, tldr_error *err);

/* `tldropt paper`: the paper's numbers (printed vs corrected equations) to out, its figures as SVG into outdir
 * (created if needed; NULL: the table only). */
tldr_status tldr_app_paper(const char *outdir, FILE *out, tldr_error *err);

#endif
