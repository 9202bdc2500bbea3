/* Writing a solve's result files (private to src/app). */
#ifndef TLDR_APP_RESULTS_H
#define TLDR_APP_RESULTS_H

#include "export/export.h"
#include "pipeline/pipeline.h"
#include "report/report.h"
#include "sim/sim.h"

/* What a rod task's results include besides the schedule, and how. */
typedef struct tldr_app_products {
    tldr_export_settings exporting; /* the firmware table (built for every rod task: the verification plays it) */
    int write_export;               /* 1: its files go into the set */
    int verify;                     /* 1: replay it through the plant (src/sim) and write the verification */
    tldr_sim_settings simulate;
    /* asked just before the set replaces dir (NULL: never stops): not TLDR_OK abandons it, writing nothing */
    tldr_status (*stop)(void *ctx, const char *what, tldr_error *err);
    void *stop_ctx;
} tldr_app_products;

/* What came out of them, for the closing lines. */
typedef struct tldr_app_outcome {
    int exported, verified_run;
    tldr_export_budget budget;
    tldr_sim_verification verification;
    tldr_run_timing timing; /* the caller's parts, with the schedule, firmware table, verification and process added */
} tldr_app_outcome;

/* The process's CPU time so far [s] (clock(): user and system, from the process's start). */
double tldr_app_cpu_s(void);

/* Every applicable writer of src/report/writers.c into dir as one result set. For rod tasks the firmware table is
 * built first (a quantisation budget beyond its bounds fails the whole write, TLDR_ERR_INFEASIBLE) and, with
 * want->verify, replayed through the plant; a failed verdict is a result, not an error. `before` (may be NULL) holds
 * the CPU times measured before the call (start-up, problem file, task, pipeline); summary.json reports them. */
tldr_status tldr_app_write_results(const tldr_task *t, const tldr_pipeline_result *res, const char *dir,
                                   const tldr_app_products *want, const tldr_run_timing *before,
                                   tldr_app_outcome *outcome, tldr_error *err);

#endif
