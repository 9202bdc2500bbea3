/* The status line and the signal stop of a running solve (monitor.h). */
#include "app/monitor.h"

#include <string.h>
#include <time.h>
#include <unistd.h>

#define LINE_AFTER_S 1.0   /* a solve shorter than this shows no line */
#define LINE_EVERY_S 0.25  /* redraw at most this often */

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void tldr_app_monitor_begin(tldr_app_monitor *m, const char *name, FILE *log, int show_line)
{
    memset(m, 0, sizeof *m);
    m->name = name;
    m->line = show_line && log && isatty(fileno(log)) ? log : NULL;
    m->t0_s = now_s();
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    m->blocked = sigprocmask(SIG_BLOCK, &stop, &m->old_mask) == 0;
}

tldr_status tldr_app_monitor_check(tldr_app_monitor *m, const char *what, tldr_error *err)
{
    if (!m->blocked) return TLDR_OK;
    sigset_t pending;
    if (sigpending(&pending) != 0) return TLDR_OK;
    if (sigismember(&pending, SIGTERM))
        return tldr_error_set(err, TLDR_ERR_TERMINATED, "%s: terminated (SIGTERM) %s; nothing written", m->name, what);
    if (sigismember(&pending, SIGINT))
        return tldr_error_set(err, TLDR_ERR_INTERRUPTED, "%s: interrupted (SIGINT) %s; nothing written", m->name, what);
    return TLDR_OK;
}

tldr_status tldr_app_monitor_iteration(void *ctx, const tldr_solver_iterate *it, tldr_error *err)
{
    tldr_app_monitor *m = ctx;
    char where[128];
    snprintf(where, sizeof where, "during %s, iteration %d", it->stage[0] ? it->stage : "the solve", it->iteration);
    tldr_status st = tldr_app_monitor_check(m, where, err);
    if (st != TLDR_OK || !m->line) return st;
    const double t = now_s();
    if (t - m->t0_s < LINE_AFTER_S || t - m->shown_s < LINE_EVERY_S) return TLDR_OK;
    m->shown_s = t;
    m->drawn = 1;
    fprintf(m->line, "\r\033[K%s: %s, iteration %d%s (constraint violation %.1e), %.0f s", m->name,
            it->stage[0] ? it->stage : "solving", it->iteration, it->restoration ? " (restoration)" : "", it->inf_pr,
            t - m->t0_s);
    fflush(m->line);
    return TLDR_OK;
}

void tldr_app_monitor_clear(tldr_app_monitor *m)
{
    if (!m->drawn) return;
    fputs("\r\033[K", m->line);
    fflush(m->line);
    m->drawn = 0;
}

tldr_status tldr_app_monitor_stop(void *ctx, const char *what, tldr_error *err)
{
    return tldr_app_monitor_check(ctx, what, err);
}

void tldr_app_monitor_end(tldr_app_monitor *m)
{
    tldr_app_monitor_clear(m);
    if (!m->blocked) return;
    /* a signal this run reported is handled: take it off the pending set, or unblocking would deliver it */
    sigset_t pending, stop;
    sigemptyset(&stop);
    if (sigpending(&pending) == 0) {
        if (sigismember(&pending, SIGINT)) sigaddset(&stop, SIGINT);
        if (sigismember(&pending, SIGTERM)) sigaddset(&stop, SIGTERM);
        const struct timespec zero = {0, 0};
        while (sigtimedwait(&stop, NULL, &zero) > 0) {
        }
    }
    sigprocmask(SIG_SETMASK, &m->old_mask, NULL);
    m->blocked = 0;
}
