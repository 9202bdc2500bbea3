/* The state of one point's folder, DIR/points/<id>/: its result set, its recorded outcome, and what sweep.csv takes
 * from its summary.json. Private to src/sweep. */
#ifndef TLDR_SWEEP_POINT_STATE_H
#define TLDR_SWEEP_POINT_STATE_H

#include "core/status.h"

typedef enum pt_status {
    PT_PENDING = 0,      /* not run yet (or stopped before it finished) */
    PT_SOLVED = 1,       /* exit 0: the result set exists */
    PT_NOT_CONVERGED = 2, /* exit 1 after the solver ran */
    PT_REFUSED = 3,      /* exit 1 before the solver ran: a pre-solve check proved the task infeasible */
    PT_ERROR = 4         /* exit 2 (bad input), 3 (I/O), killed by a signal, or could not start */
} pt_status;

/* "pending", "solved", "not_converged", "refused", "error" (as in sweep.csv and outcome.json). */
const char *pt_status_name(pt_status s);
pt_status pt_status_from_name(const char *name);

typedef struct pt_outcome {
    pt_status status;
    int exit_status;    /* the solve's exit status; -1 when a signal ended it */
    int signal;         /* the signal that ended it, 0 for none */
    char message[1024]; /* the solve's last "tldropt: " line on stderr, without the prefix ("" for none) */
    double cpu_s;       /* user + system CPU of the solve (wait4) */
    double wall_s;
} pt_outcome;

/* 1 when DIR/points/<id>/result is a complete result set. */
int pt_has_result(const char *point_dir);

/* Reads point_dir/outcome.json; *present = 0 (and TLDR_OK) when there is none. */
tldr_status pt_read_outcome(const char *point_dir, pt_outcome *o, int *present, tldr_error *err);

/* Writes point_dir/outcome.json atomically. */
tldr_status pt_write_outcome(const char *point_dir, const char *id, const pt_outcome *o, tldr_error *err);

/* Done: a result set, or a recorded failure (unless retry_failed). */
int pt_done(const char *point_dir, int retry_failed);

/* The outcome of a finished solve from its wait status and its stderr file (point_dir/stderr.txt). */
void pt_classify(const char *point_dir, int wait_status, pt_outcome *o);

/* What sweep.csv takes from result/summary.json. */
typedef struct pt_summary {
    char status[32];          /* "solved", "acceptable" */
    double objective;         /* NAN when absent */
    char objective_unit[24];
    double final_time_s;
    double peak_force_N;      /* the largest rods[i].peak_force_N; NAN without rods */
    char verdict[512];        /* verification.verdict; "" when the solve did not verify */
} pt_summary;

tldr_status pt_read_summary(const char *point_dir, pt_summary *s, tldr_error *err);

#endif
