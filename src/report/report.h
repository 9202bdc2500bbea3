/* Writers of a solve's result files. Each writer is one file of output, a row of one table (writers.c):
 * {file name, applies?, write to a stream}. The app opens every file of a result set and calls the writers that
 * apply; a new output format is one writer file and one row. Writers read the task (names, robot), the pipeline's
 * record and findings, and the schedule (the solution's columns); never the problem. */
#ifndef TLDR_REPORT_REPORT_H
#define TLDR_REPORT_REPORT_H

#include <stdio.h>

#include "export/export.h"
#include "pipeline/pipeline.h"
#include "schedule/schedule.h"
#include "sim/sim.h"

/* Where a solve command's CPU time went besides Ipopt [s], as the app measured it (process CPU, clock()); 0 where
 * not measured. The pipeline's own record has the Ipopt solves and our callbacks within them. */
typedef struct tldr_run_timing {
    double startup_cpu_s;  /* from the process's start to the command: exec, loading the shared libraries */
    double load_cpu_s;     /* reading and checking the problem file and its Ipopt options */
    double task_cpu_s;     /* building the task: models, pre-solve feasibility checks */
    double pipeline_cpu_s; /* the whole pipeline: its Ipopt solves, transcriptions, guesses, checks between points */
    double export_cpu_s;   /* the schedule's columns and the firmware table */
    double verify_cpu_s;   /* the verification replay */
    double process_cpu_s;  /* the process's CPU time when the result files are written, 0: not given */
} tldr_run_timing;

/* What the writers see. */
typedef struct tldr_report {
    const tldr_task *task;
    const tldr_pipeline_result *result; /* solved */
    tldr_schedule *schedule;             /* of result->final */
    const tldr_export_table *exported;  /* the firmware setpoint table, or NULL (not exported) */
    const tldr_sim *sim;                /* the verification's replay, or NULL (not verified) */
    unsigned export_formats;            /* TLDR_EXPORT_FORMAT_* bits to write */
    tldr_run_timing timing;             /* CPU time outside Ipopt, up to writing the files */
} tldr_report;

typedef struct tldr_writer {
    const char *file;                                     /* e.g. "schedule.csv"; NULL: file_name gives it */
    int (*applies)(const tldr_report *r);                  /* NULL: always */
    tldr_status (*write)(const tldr_report *r, FILE *f, tldr_error *err);
    void (*file_name)(const tldr_report *r, char *buf, size_t n); /* for names that depend on the schedule */
} tldr_writer;

/* The file name of writer w for r (into buf, returned). */
const char *tldr_writer_file(const tldr_writer *w, const tldr_report *r, char *buf, size_t n);

/* The table of writers, in the order files are written. */
const tldr_writer *tldr_report_writers(int *count);

/* A one-line title for plots: "<name>: <model>, <objective>, objective <value> <unit>". */
void tldr_report_title(const tldr_report *r, char *buf, size_t n);

/* The writers (one file each). */
tldr_status tldr_write_schedule_csv(const tldr_report *r, FILE *f, tldr_error *err);
tldr_status tldr_write_summary_json(const tldr_report *r, FILE *f, tldr_error *err);
tldr_status tldr_write_reference_json(const tldr_report *r, FILE *f, tldr_error *err);
tldr_status tldr_write_schedule_svg(const tldr_report *r, FILE *f, tldr_error *err);
tldr_status tldr_write_roll_svg(const tldr_report *r, FILE *f, tldr_error *err);
tldr_status tldr_write_rods_svg(const tldr_report *r, FILE *f, tldr_error *err);
tldr_status tldr_write_support_svg(const tldr_report *r, FILE *f, tldr_error *err);
tldr_status tldr_write_motion_svg(const tldr_report *r, FILE *f, tldr_error *err);
/* the firmware export (export_files.c): schedule_<name>.h, setpoints.csv, setpoints.json */
int tldr_report_exports_header(const tldr_report *r);
int tldr_report_exports_csv(const tldr_report *r);
int tldr_report_exports_json(const tldr_report *r);
void tldr_report_header_file_name(const tldr_report *r, char *buf, size_t n);
tldr_status tldr_write_setpoints_header(const tldr_report *r, FILE *f, tldr_error *err);
tldr_status tldr_write_setpoints_csv(const tldr_report *r, FILE *f, tldr_error *err);
tldr_status tldr_write_setpoints_json(const tldr_report *r, FILE *f, tldr_error *err);
/* the verification (sim_files.c): simulation.csv, verify.svg */
int tldr_report_verified(const tldr_report *r);
tldr_status tldr_write_simulation_csv(const tldr_report *r, FILE *f, tldr_error *err);
tldr_status tldr_write_verify_svg(const tldr_report *r, FILE *f, tldr_error *err);

#endif
