/* What a running solve shows and how it stops: a status line on a terminal, and SIGINT/SIGTERM turned into a clean
 * stop at the next Ipopt iteration.
 *
 * The signals are blocked while the monitor is active (sigprocmask) and polled with sigpending: no handler and no
 * global flag. A pending SIGINT gives TLDR_ERR_INTERRUPTED (exit status 130), SIGTERM TLDR_ERR_TERMINATED (143);
 * the caller then writes nothing. */
#ifndef TLDR_APP_MONITOR_H
#define TLDR_APP_MONITOR_H

#include <signal.h>
#include <stdio.h>

#include "solver/solver.h"

typedef struct tldr_app_monitor {
    const char *name;      /* the problem's name, first on the line */
    FILE *line;            /* the terminal the status line goes to, or NULL (not a terminal, or --progress) */
    double t0_s, shown_s;  /* when the monitor began and last drew the line (monotonic clock) */
    int drawn;             /* a status line is on the terminal */
    sigset_t old_mask;
    int blocked;
} tldr_app_monitor;

/* Blocks SIGINT and SIGTERM; the status line goes to `log` when show_line and log is a terminal. */
void tldr_app_monitor_begin(tldr_app_monitor *m, const char *name, FILE *log, int show_line);

/* TLDR_OK, or the code of a pending SIGINT / SIGTERM with a message saying what stopped. */
tldr_status tldr_app_monitor_check(tldr_app_monitor *m, const char *what, tldr_error *err);

/* The solver's per-iteration callback (solver.h); ctx is the monitor. */
tldr_status tldr_app_monitor_iteration(void *ctx, const tldr_solver_iterate *it, tldr_error *err);

/* Clears the status line (before other lines are printed); the monitor may draw it again. */
void tldr_app_monitor_clear(tldr_app_monitor *m);

/* tldr_app_monitor_check as a callback (ctx: the monitor). */
tldr_status tldr_app_monitor_stop(void *ctx, const char *what, tldr_error *err);

/* Clears the status line, takes the signals it reported off the pending set and restores the signal mask. */
void tldr_app_monitor_end(tldr_app_monitor *m);

#endif
