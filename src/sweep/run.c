/* Running a sweep's points: a pool of at most `jobs` child processes, each `tldropt solve` of one point.
 *
 * Why processes: Ipopt with MUMPS is not thread-safe, and a point that crashes (or is killed for its memory) must not
 * take the sweep down. Each child runs in its own process group (a Ctrl-C on the terminal reaches only the sweep,
 * which stops its children and records nothing for them) and dies with its parent (PR_SET_PDEATHSIG), so a killed
 * sweep leaves no solve running that a rerun could duplicate. A point is locked (flock on its .lock file) while it is
 * solved, so concurrent runs into one DIR (shards on a shared file system, or a rerun started by mistake) never solve
 * a point twice.
 *
 * The parent waits with sigtimedwait on SIGCHLD and the stop signals, all blocked for the run: no signal handler and
 * no global state, and no child exit is missed between a reaping pass and the wait. */
/* wait4 (the CPU time of exactly the child reaped) is a BSD extension that glibc declares under _DEFAULT_SOURCE */
#define _DEFAULT_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "sweep/point_state.h"
#include "sweep/sweep_internal.h"

#define MAX_JOBS 256

void tldr_sweep_run_settings_default(tldr_sweep_run_settings *s)
{
    memset(s, 0, sizeof *s);
    s->jobs = 1;
    s->shard_index = 0;
    s->shard_count = 1;
}

typedef struct slot {
    pid_t pid; /* 0: free */
    int point;
    int lock_fd;
    double t0_s;
} slot;

typedef struct pool {
    const tldr_sweep *sw;
    const tldr_sweep_run_settings *set;
    const char *dir;
    tldr_sweep_run_stats *stats;
    sigset_t old_mask;
    slot slots[MAX_JOBS];
    int jobs, running;
    int stopping;      /* the stop signal received, 0 while running */
    int finished;      /* points this run has finished */
    int todo;          /* points this run set out to solve */
    double start_s;
    tldr_status st;    /* the first error of the run (a write that failed, a fork that failed) */
    tldr_error *err;
} pool;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static tldr_status point_dir(const pool *pl, int p, char *out, size_t n, tldr_error *err)
{
    return sweep_path(out, n, err, "%s/points/%s", pl->dir, tldr_sweep_point_id(pl->sw, p));
}

static void progress(pool *pl, int final)
{
    FILE *f = pl->set->progress;
    if (!f) return;
    const tldr_sweep_run_stats *s = pl->stats;
    const int failed = s->not_converged + s->refused + s->errors;
    const double elapsed = now_s() - pl->start_s;
    fprintf(f, "\rsweep %s: %d/%d points done, %d failed, %d running", pl->sw->name,
            s->already_done + pl->finished, s->in_shard, failed, pl->running);
    const int left = pl->todo - pl->finished;
    if (pl->finished > 0 && left > 0) {
        const double eta = elapsed / pl->finished * left;
        if (eta < 120) fprintf(f, ", about %.0f s left  ", eta);
        else fprintf(f, ", about %.0f min left  ", eta / 60);
    } else {
        fputs("                    ", f);
    }
    if (final) fputc('\n', f);
    fflush(f);
}

/* The child: its own process group, dies with the parent, stdin from /dev/null, stdout and stderr into the point's
 * folder, then exec. Only async-signal-safe calls after the fork. */
static void exec_child(const pool *pl, char *const argv[], int out_fd, int err_fd, pid_t parent)
{
    sigprocmask(SIG_SETMASK, &pl->old_mask, NULL);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(126); /* the parent died before the prctl */
    setpgid(0, 0);
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, 0);
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    execv(argv[0], argv);
    static const char msg[] = "tldropt: sweep: cannot run the solve (exec failed)\n";
    if (write(2, msg, sizeof msg - 1) < 0) _exit(127);
    _exit(127);
}

static int open_log(const char *pdir, const char *name)
{
    char path[4500];
    snprintf(path, sizeof path, "%s/%s", pdir, name);
    return open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
}

/* Starts point p in a free slot, unless another run holds its lock or has finished it meanwhile. */
static void launch(pool *pl, int p)
{
    char pdir[4400], problem[4500], result[4500], lock[4500];
    tldr_status st = point_dir(pl, p, pdir, sizeof pdir, pl->err);
    if (st == TLDR_OK) st = sweep_path(problem, sizeof problem, pl->err, "%s/problem.yaml", pdir);
    if (st == TLDR_OK) st = sweep_path(result, sizeof result, pl->err, "%s/result", pdir);
    if (st == TLDR_OK) st = sweep_path(lock, sizeof lock, pl->err, "%s/.lock", pdir);
    if (st != TLDR_OK) {
        pl->st = st;
        return;
    }
    const int lock_fd = open(lock, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (lock_fd < 0) {
        pl->st = tldr_error_set(pl->err, TLDR_ERR_IO, "%s: cannot create: %s", lock, strerror(errno));
        return;
    }
    if (flock(lock_fd, LOCK_EX | LOCK_NB) != 0) { /* another live run is solving it */
        close(lock_fd);
        pl->stats->busy++;
        pl->todo--;
        return;
    }
    if (pt_done(pdir, pl->set->retry_failed)) { /* finished by another run since the list was made */
        close(lock_fd);
        pl->stats->already_done++;
        pl->todo--;
        return;
    }
    const int out_fd = open_log(pdir, "stdout.txt"), err_fd = open_log(pdir, "stderr.txt");
    if (out_fd < 0 || err_fd < 0) {
        pl->st = tldr_error_set(pl->err, TLDR_ERR_IO, "%s: cannot create the solve's logs: %s", pdir, strerror(errno));
        if (out_fd >= 0) close(out_fd);
        if (err_fd >= 0) close(err_fd);
        close(lock_fd);
        return;
    }
    char *argv[6 + TLDR_SWEEP_MAX_SOLVE_ARGS] = {(char *)pl->set->exe, "solve", problem, "-o", result};
    for (int k = 0; k < pl->set->nsolve_args; k++) argv[5 + k] = (char *)pl->set->solve_args[k];
    fflush(NULL); /* the child must not write the parent's buffered output again */
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid == 0) exec_child(pl, argv, out_fd, err_fd, parent);
    close(out_fd);
    close(err_fd);
    if (pid < 0) {
        pl->st = tldr_error_set(pl->err, TLDR_ERR_IO, "sweep: fork failed: %s", strerror(errno));
        close(lock_fd);
        return;
    }
    for (int k = 0; k < pl->jobs; k++)
        if (pl->slots[k].pid == 0) {
            pl->slots[k] = (slot){pid, p, lock_fd, now_s()};
            break;
        }
    pl->running++;
}

/* Records the outcome of a finished child (not when the sweep stopped it). */
static void finish(pool *pl, slot *sl, int status, const struct rusage *ru)
{
    char pdir[4400];
    const int stopped_by_us = pl->stopping && WIFSIGNALED(status);
    if (point_dir(pl, sl->point, pdir, sizeof pdir, NULL) == TLDR_OK && !stopped_by_us) {
        pt_outcome o;
        memset(&o, 0, sizeof o);
        pt_classify(pdir, status, &o);
        o.cpu_s = (double)ru->ru_utime.tv_sec + 1e-6 * (double)ru->ru_utime.tv_usec + (double)ru->ru_stime.tv_sec +
                  1e-6 * (double)ru->ru_stime.tv_usec;
        o.wall_s = now_s() - sl->t0_s;
        tldr_error werr = {0};
        if (pt_write_outcome(pdir, tldr_sweep_point_id(pl->sw, sl->point), &o, &werr) != TLDR_OK &&
            pl->st == TLDR_OK)
            pl->st = tldr_error_set(pl->err, werr.code, "%s", werr.msg);
        tldr_sweep_run_stats *s = pl->stats;
        s->ran++;
        s->cpu_s += o.cpu_s;
        if (o.status == PT_SOLVED) s->solved++;
        else if (o.status == PT_NOT_CONVERGED) s->not_converged++;
        else if (o.status == PT_REFUSED) s->refused++;
        else s->errors++;
        pl->finished++;
    }
    close(sl->lock_fd);
    sl->pid = 0;
    pl->running--;
}

/* Reaps every child that has exited; returns how many. */
static int reap(pool *pl)
{
    int n = 0;
    for (int k = 0; k < pl->jobs; k++) {
        slot *sl = &pl->slots[k];
        if (sl->pid == 0) continue;
        int status = 0;
        struct rusage ru;
        memset(&ru, 0, sizeof ru);
        const pid_t r = wait4(sl->pid, &status, WNOHANG, &ru);
        if (r == sl->pid || (r < 0 && errno == ECHILD)) {
            if (r < 0) status = 255 << 8; /* lost (cannot happen with SIGCHLD at its default): an exit 255, an error */
            finish(pl, sl, status, &ru);
            n++;
        }
    }
    return n;
}

static void stop_children(pool *pl, int sig)
{
    pl->stopping = sig;
    for (int k = 0; k < pl->jobs; k++)
        if (pl->slots[k].pid > 0) kill(pl->slots[k].pid, SIGTERM);
}

/* Waits for a child to exit or a stop signal (at most 1 s with a progress line, to refresh it). */
static void wait_event(pool *pl, const sigset_t *set)
{
    struct timespec ts = {pl->set->progress ? 1 : 30, 0};
    siginfo_t info;
    const int sig = sigtimedwait(set, &info, &ts);
    if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) stop_children(pl, sig);
}

/* A stop signal already pending (they are blocked for the run) stops the children. */
static void check_stop(pool *pl)
{
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    sigaddset(&stop, SIGHUP);
    const struct timespec zero = {0, 0};
    siginfo_t info;
    const int sig = sigtimedwait(&stop, &info, &zero);
    if (sig > 0) stop_children(pl, sig);
}

static tldr_status check_settings(const tldr_sweep *sw, const char *dir, const tldr_sweep_run_settings *s,
                                  tldr_error *err)
{
    if (!sw || !dir || !s || !s->exe) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_sweep_run: NULL argument");
    if (s->jobs < 1 || s->jobs > MAX_JOBS)
        return tldr_error_set(err, TLDR_ERR_INPUT, "-j %d: the number of solves at once must be 1 .. %d", s->jobs,
                              MAX_JOBS);
    if (s->shard_count < 1 || s->shard_index < 0 || s->shard_index >= s->shard_count)
        return tldr_error_set(err, TLDR_ERR_INPUT, "--shard %d/%d: I must be in 0 .. N-1", s->shard_index,
                              s->shard_count);
    if (s->nsolve_args < 0 || s->nsolve_args > TLDR_SWEEP_MAX_SOLVE_ARGS)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_sweep_run: %d solve arguments", s->nsolve_args);
    if (access(s->exe, X_OK) != 0)
        return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot run the solver: %s", s->exe, strerror(errno));
    return TLDR_OK;
}

/* The points of the shard that are not done, in index order. */
static tldr_status list_todo(pool *pl, int **todo, tldr_error *err)
{
    const tldr_sweep_run_settings *s = pl->set;
    *todo = malloc(((size_t)pl->sw->npoints / (size_t)s->shard_count + 1) * sizeof **todo);
    if (!*todo) return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory");
    for (int p = s->shard_index; p < pl->sw->npoints; p += s->shard_count) {
        char pdir[4400];
        tldr_status st = point_dir(pl, p, pdir, sizeof pdir, err);
        if (st != TLDR_OK) return st;
        pl->stats->in_shard++;
        if (pt_done(pdir, s->retry_failed)) pl->stats->already_done++;
        else (*todo)[pl->todo++] = p;
    }
    return TLDR_OK;
}

tldr_status tldr_sweep_run(const tldr_sweep *sw, const char *dir, const tldr_sweep_run_settings *s,
                           tldr_sweep_run_stats *stats, tldr_error *err)
{
    tldr_sweep_run_stats local;
    if (!stats) stats = &local;
    memset(stats, 0, sizeof *stats);
    tldr_status st = check_settings(sw, dir, s, err);
    if (st == TLDR_OK) st = tldr_sweep_prepare(sw, dir, s->shard_index, s->shard_count, err);
    if (st != TLDR_OK) return st;
    pool pl = {.sw = sw, .set = s, .dir = dir, .stats = stats, .jobs = s->jobs, .err = err};
    int *todo = NULL;
    st = list_todo(&pl, &todo, err);
    if (st != TLDR_OK || pl.todo == 0) {
        free(todo);
        return st;
    }
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGCHLD);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    /* SIGCHLD at its default action: with SIG_IGN (inherited from a careless parent) children would be reaped by
     * the kernel and their CPU time lost */
    struct sigaction dfl = {.sa_handler = SIG_DFL}, old_chld;
    sigemptyset(&dfl.sa_mask);
    sigaction(SIGCHLD, &dfl, &old_chld);
    sigprocmask(SIG_BLOCK, &set, &pl.old_mask);
    pl.start_s = now_s();
    int next = 0;
    const int total = pl.todo;
    for (;;) {
        while (!pl.stopping && pl.st == TLDR_OK && pl.running < pl.jobs && next < total) launch(&pl, todo[next++]);
        if (pl.running == 0) break;
        progress(&pl, 0);
        if (reap(&pl) == 0) wait_event(&pl, &set);
        else if (!pl.stopping) check_stop(&pl); /* children keep exiting: a stop must not wait for a quiet moment */
    }
    stats->wall_s = now_s() - pl.start_s;
    progress(&pl, 1);
    if (!pl.stopping) check_stop(&pl); /* one that arrived with the last exit */
    sigprocmask(SIG_SETMASK, &pl.old_mask, NULL);
    sigaction(SIGCHLD, &old_chld, NULL);
    free(todo);
    if (pl.st != TLDR_OK) return pl.st;
    if (pl.stopping)
        return tldr_error_set(err, TLDR_ERR_IO, "sweep %s interrupted (%s): %d of %d points of the shard done; run the "
                              "same command again to continue", sw->name, strsignal(pl.stopping),
                              stats->already_done + stats->ran, stats->in_shard);
    return TLDR_OK;
}
