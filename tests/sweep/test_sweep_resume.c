/* A sweep killed midway (SIGKILL, no chance to clean up) and run again ends with the same sweep.csv as an
 * uninterrupted run (CPU seconds aside), and no point finished before the kill is solved again: its result set and
 * outcome file are the same files (inodes) after the rerun, and the log of every solve started lists it once. At
 * most one solve per worker can have been cut short by the kill; those are the only points started twice.
 * Usage: test_sweep_resume TLDROPT SOURCE_ROOT */
#include "sweep_util.h"

#include <signal.h>
#include <sys/wait.h>
#include <time.h>

#include "sweep/sweep.h"
#include "tap.h"

#define NPOINTS 30
#define JOBS 2

static char scratch[4096];

static tldr_status run(const tldr_sweep *sw, const char *dir, const char *exe, tldr_sweep_run_stats *stats,
                       tldr_error *err)
{
    tldr_sweep_run_settings s;
    tldr_sweep_run_settings_default(&s);
    s.exe = exe;
    s.jobs = JOBS;
    return tldr_sweep_run(sw, dir, &s, stats, err);
}

static int outcomes(const char *dir)
{
    int n = 0;
    for (int p = 0; p < NPOINTS; p++) {
        char path[8400];
        snprintf(path, sizeof path, "%s/points/%04d/outcome.json", dir, p);
        n += su_exists(path);
    }
    return n;
}

static ino_t inode(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? st.st_ino : 0;
}

static void sleep_ms(int ms)
{
    const struct timespec ts = {ms / 1000, (long)(ms % 1000) * 1000000L};
    nanosleep(&ts, NULL);
}

int main(int argc, char **argv)
{
    if (argc < 3 || su_scratch(scratch, sizeof scratch, "sweep-resume") != 0) {
        tap_ok(0, "usage: test_sweep_resume TLDROPT SOURCE_ROOT");
        return tap_done();
    }
    char text[8192], path[8400], wrapper[4400], log[4400], ref[4400], dir[4400];
    snprintf(text, sizeof text,
             "name: resume\nbase: %s/problems/roll-ideal.yaml\noverrides:\n  horizon: 20\n"
             "  transcription.intervals: 30\naxes:\n  robot.mass: [10, 15, 20, 25, 30, 35]\n"
             "  limits.max_force: {from: 10, to: 20, steps: 5}\n",
             argv[2]);
    snprintf(path, sizeof path, "%s/resume.yaml", scratch);
    su_write(path, text);
    tldr_sweep *sw = NULL;
    tldr_error err = {0};
    if (!tap_ok(tldr_sweep_load(&sw, path, &err) == TLDR_OK && tldr_sweep_npoints(sw) == NPOINTS,
                "a %d-point sweep loads", NPOINTS))
        return tap_done();

    /* every solve started is logged; a short sleep keeps the run long enough to be killed midway */
    snprintf(wrapper, sizeof wrapper, "%s/wrapper.sh", scratch);
    snprintf(log, sizeof log, "%s/started.log", scratch);
    snprintf(text, sizeof text, "#!/bin/sh\necho \"$2\" >> '%s'\nsleep 0.03\nexec '%s' \"$@\"\n", log, argv[1]);
    su_write(wrapper, text);
    chmod(wrapper, 0755);

    snprintf(ref, sizeof ref, "%s/uninterrupted", scratch);
    tldr_sweep_run_stats stats;
    tldr_status st = run(sw, ref, argv[1], &stats, &err);
    tap_ok(st == TLDR_OK && stats.solved == NPOINTS && tldr_sweep_collect(ref, NULL, &err) == TLDR_OK,
           "the uninterrupted run solves all %d points", NPOINTS);

    snprintf(dir, sizeof dir, "%s/killed", scratch);
    fflush(NULL);
    const pid_t pid = fork();
    if (pid == 0) _exit(run(sw, dir, wrapper, NULL, NULL) == TLDR_OK ? 0 : 1);
    int done = 0;
    for (int waited = 0; waited < 20000 && (done = outcomes(dir)) < 8; waited += 2) sleep_ms(2);
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    sleep_ms(100); /* the solves die with their parent (PR_SET_PDEATHSIG) */
    int finished[NPOINTS] = {0}, nfinished = 0;
    ino_t result_ino[NPOINTS] = {0}, outcome_ino[NPOINTS] = {0};
    for (int p = 0; p < NPOINTS; p++) {
        snprintf(path, sizeof path, "%s/points/%04d/result/.tldropt-results", dir, p);
        finished[p] = su_exists(path);
        nfinished += finished[p];
        snprintf(path, sizeof path, "%s/points/%04d/result", dir, p);
        result_ino[p] = inode(path);
        snprintf(path, sizeof path, "%s/points/%04d/outcome.json", dir, p);
        outcome_ino[p] = inode(path);
    }
    tap_ok(WIFSIGNALED(status) && nfinished >= 8 && nfinished < NPOINTS,
           "killed midway: %d of %d points finished", nfinished, NPOINTS);

    st = run(sw, dir, wrapper, &stats, &err);
    tap_ok(st == TLDR_OK && stats.already_done == nfinished && stats.ran == NPOINTS - nfinished &&
               stats.solved == NPOINTS - nfinished,
           "the rerun skips the %d finished points and solves the other %d (%d skipped, %d solved)", nfinished,
           NPOINTS - nfinished, stats.already_done, stats.ran);
    int kept = 1;
    for (int p = 0; p < NPOINTS; p++) {
        if (!finished[p]) continue;
        snprintf(path, sizeof path, "%s/points/%04d/result", dir, p);
        kept &= inode(path) == result_ino[p];
        snprintf(path, sizeof path, "%s/points/%04d/outcome.json", dir, p);
        kept &= !outcome_ino[p] || inode(path) == outcome_ino[p];
    }
    tap_ok(kept, "no finished point was solved again (its result set and outcome are the same files)");
    char *started = su_read(log);
    int once = 1, twice = 0, all = 1;
    for (int p = 0; p < NPOINTS; p++) {
        char needle[64];
        snprintf(needle, sizeof needle, "/points/%04d/problem.yaml\n", p);
        int n = 0;
        for (const char *s = started; s && (s = strstr(s, needle)); s++) n++;
        all &= n >= 1;
        if (finished[p]) once &= n == 1;
        twice += n == 2;
        once &= n <= 2;
    }
    tap_ok(started && all && once && twice <= JOBS,
           "every point started; each finished one once; %d cut short by the kill and started again (at most %d)",
           twice, JOBS);
    free(started);

    tldr_sweep_totals t;
    st = tldr_sweep_collect(dir, &t, &err);
    snprintf(path, sizeof path, "%s/sweep.csv", ref);
    char *a = su_read(path);
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    char *b = su_read(path);
    char *ca = a ? su_without_last_column(a) : NULL, *cb = b ? su_without_last_column(b) : NULL;
    tap_ok(st == TLDR_OK && t.solved == NPOINTS && ca && cb && strcmp(ca, cb) == 0,
           "killed + rerun gives the uninterrupted run's sweep.csv (CPU seconds aside)");
    free(a);
    free(b);
    free(ca);
    free(cb);
    tldr_sweep_free(sw);
    su_rm_rf(scratch);
    return tap_done();
}
