/* Sweeps solved through the built tldropt, on the ideal pusher (milliseconds a point):
 *  - a 2 x 2 x 2 grid over mass, inertia and force bound: every point's minimum time equals its closed form
 *    2 sqrt(D M_eff / F_max), M_eff = M + I / r^2;
 *  - the outcomes: a point that cannot reach the distance in the horizon does not converge, a climb whose stroke is
 *    below the step is refused before solving, a solve killed by a signal is an error, and none of them stops the
 *    sweep; the options reach every solve; --retry-failed solves the failures again;
 *  - collect's table, totals and the feasibility map.
 * Usage: test_sweep_ideal TLDROPT SOURCE_ROOT */
#include "sweep_util.h"

#include <math.h>

#include "sweep/sweep.h"
#include "tap.h"

static char scratch[4096];
static const char *tldropt;

static tldr_sweep *load(const char *name, const char *text)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", scratch, name);
    su_write(path, text);
    tldr_sweep *sw = NULL;
    tldr_error err = {0};
    if (tldr_sweep_load(&sw, path, &err) != TLDR_OK) tap_diag("%s", err.msg);
    return sw;
}

static tldr_status run(const tldr_sweep *sw, const char *dir, const char *exe, int jobs, int retry,
                       tldr_sweep_run_stats *stats, tldr_error *err)
{
    tldr_sweep_run_settings s;
    tldr_sweep_run_settings_default(&s);
    s.exe = exe;
    s.jobs = jobs;
    s.retry_failed = retry;
    s.solve_args[s.nsolve_args++] = "--no-verify";
    return tldr_sweep_run(sw, dir, &s, stats, err);
}

static void closed_form(const char *root)
{
    char text[8192], dir[4200], path[4400];
    snprintf(text, sizeof text,
             "name: ideal\nbase: %s/problems/roll-ideal.yaml\noverrides:\n  horizon: 20\n"
             "  transcription.intervals: 200\naxes:\n  robot.mass: [10, 25]\n  robot.inertia: [0.5, 1.6]\n"
             "  limits.max_force: [10, 20]\n",
             root);
    tldr_sweep *sw = load("ideal.yaml", text);
    if (!tap_ok(sw != NULL, "the closed-form grid loads")) return;
    snprintf(dir, sizeof dir, "%s/ideal-out", scratch);
    tldr_error err = {0};
    tldr_sweep_run_stats stats;
    tldr_status st = run(sw, dir, tldropt, 2, 0, &stats, &err);
    tap_ok(st == TLDR_OK && stats.ran == 8 && stats.solved == 8 && stats.cpu_s > 0,
           "8 points solved at -j 2 (%s; %.3f s CPU in the solves)", st == TLDR_OK ? "ok" : err.msg, stats.cpu_s);
    tldr_sweep_totals t;
    st = tldr_sweep_collect(dir, &t, &err);
    tap_ok(st == TLDR_OK && t.solved == 8 && t.points == 8 && t.plots[0][0] == '\0',
           "collect: 8 solved, no plot for three axes");
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    char *csv = su_read(path);
    int rows = 0, close = 1;
    double worst = 0;
    for (const char *line = csv ? strchr(csv, '\n') : NULL; line && line[1]; line = strchr(line + 1, '\n')) {
        char f[6][64];
        for (int k = 0; k < 6; k++) su_csv_field(line + 1, k, f[k], sizeof f[k]);
        const double M = atof(f[1]), I = atof(f[2]), F = atof(f[3]), T = atof(f[5]);
        const double want = 2.0 * sqrt(1.0 * (M + I / (0.4 * 0.4)) / F);
        const double rel = fabs(T - want) / want;
        worst = fmax(worst, rel);
        close &= strcmp(f[4], "solved") == 0 && rel < 1e-4;
        rows++;
    }
    tap_ok(rows == 8 && close, "every point's minimum time is 2 sqrt(D (M + I/r^2) / F_max) within 1e-4 (worst %.2g)",
           worst);
    free(csv);
    snprintf(path, sizeof path, "%s/summary.json", dir);
    char *summary = su_read(path);
    tap_ok(summary && strstr(summary, "\"solved\": 8") &&
               strstr(summary, "\"values\": {\"robot.mass\": \"10\", \"robot.inertia\": \"0.5\", "
                               "\"limits.max_force\": \"20\"}"),
           "summary.json: the totals, and the fastest point is the lightest with the largest force");
    free(summary);
    tldr_sweep_free(sw);
}

/* A stand-in for tldropt that logs its arguments and is killed (as by the OOM killer) on the point named in
 * its crash file. */
static void write_wrapper(const char *path, const char *log, const char *crash)
{
    char text[16384];
    snprintf(text, sizeof text,
             "#!/bin/sh\necho \"$*\" >> '%s'\n"
             "if [ -s '%s' ]; then case \"$2\" in *\"$(cat '%s')\"*) kill -KILL $$ ;; esac; fi\n"
             "exec '%s' \"$@\"\n",
             log, crash, crash, tldropt);
    su_write(path, text);
    chmod(path, 0755);
}

static int count_lines(const char *text, const char *needle)
{
    int n = 0;
    for (const char *p = text; p && (p = strstr(p, needle)); p++) n++;
    return n;
}

static void outcomes(const char *root)
{
    char text[8192], dir[4200], path[4400], wrapper[4400], log[4400], crash[4400];
    snprintf(wrapper, sizeof wrapper, "%s/wrapper.sh", scratch);
    snprintf(log, sizeof log, "%s/solves.log", scratch);
    snprintf(crash, sizeof crash, "%s/crash", scratch);
    write_wrapper(wrapper, log, crash);
    su_write(crash, "points/0005/problem.yaml");
    snprintf(text, sizeof text,
             "name: outcomes\nbase: %s/problems/roll-ideal.yaml\noverrides:\n  transcription.intervals: 20\n"
             "axes:\n  limits.max_force: [0.5, 10, 20]\n  robot.mass: [10, 25]\n",
             root);
    tldr_sweep *sw = load("outcomes.yaml", text);
    if (!tap_ok(sw != NULL, "the outcomes sweep loads")) return;
    snprintf(dir, sizeof dir, "%s/outcomes-out", scratch);
    tldr_error err = {0};
    tldr_sweep_run_stats stats;
    tldr_status st = run(sw, dir, wrapper, 2, 0, &stats, &err);
    tap_ok(st == TLDR_OK && stats.ran == 6 && stats.solved == 3 && stats.not_converged == 2 && stats.errors == 1,
           "failed points do not stop the sweep: 3 solved, 2 not converged (0.5 N cannot roll 1 m in 4 s), 1 killed "
           "(%s)", st == TLDR_OK ? "ok" : err.msg);
    snprintf(path, sizeof path, "%s/points/0005/outcome.json", dir);
    char *o = su_read(path);
    tap_ok(o && strstr(o, "\"status\": \"error\"") && strstr(o, "\"signal\": 9"), "the killed point: error, signal 9");
    free(o);
    snprintf(path, sizeof path, "%s/points/0000/outcome.json", dir);
    o = su_read(path);
    tap_ok(o && strstr(o, "\"status\": \"not_converged\"") && strstr(o, "locally infeasible"),
           "not converged, with the solver's message");
    free(o);
    snprintf(path, sizeof path, "%s/points/0000/stderr.txt", dir);
    tap_ok(su_exists(path), "the solve's stderr is kept in the point's folder");
    char *l = su_read(log);
    tap_ok(l && count_lines(l, "solve ") == 6 && count_lines(l, "--no-verify") == 6,
           "each point solved once, with the options passed through");
    free(l);
    tldr_sweep_totals t;
    st = tldr_sweep_collect(dir, &t, &err);
    snprintf(path, sizeof path, "%s/map.svg", dir);
    char *map = su_read(path);
    tap_ok(st == TLDR_OK && strcmp(t.plots[0], "map.svg") == 0 && map && strstr(map, "did not converge") &&
               strstr(map, ">error<") && strstr(map, "</svg>"),
           "two axes: map.svg with the outcomes");
    free(map);

    /* the failures again, once the crash is gone */
    su_write(crash, "");
    st = run(sw, dir, wrapper, 2, 0, &stats, &err);
    tap_ok(st == TLDR_OK && stats.ran == 0 && stats.already_done == 6, "a rerun solves nothing: failures are results");
    st = run(sw, dir, wrapper, 2, 1, &stats, &err);
    tap_ok(st == TLDR_OK && stats.ran == 3 && stats.solved == 1 && stats.not_converged == 2,
           "--retry-failed solves the 3 failures again: the killed point now solves");
    tldr_sweep_free(sw);

    snprintf(text, sizeof text, "name: refused\nbase: %s/problems/obstacle.yaml\naxes:\n"
                                "  robot.rods.stroke: [0.04, 0.05]\n", root);
    sw = load("refused.yaml", text);
    snprintf(dir, sizeof dir, "%s/refused-out", scratch);
    st = sw ? run(sw, dir, tldropt, 2, 0, &stats, &err) : TLDR_ERR_INPUT;
    tap_ok(st == TLDR_OK && stats.refused == 2, "a climb with a stroke below the step is refused before solving");
    snprintf(path, sizeof path, "%s/points/0001/outcome.json", dir);
    o = su_read(path);
    tap_ok(o && strstr(o, "\"status\": \"refused\"") && strstr(o, "climb impossible"), "with the check's message");
    free(o);
    tldr_sweep_free(sw);
}

int main(int argc, char **argv)
{
    if (argc < 3 || su_scratch(scratch, sizeof scratch, "sweep-ideal") != 0) {
        tap_ok(0, "usage: test_sweep_ideal TLDROPT SOURCE_ROOT");
        return tap_done();
    }
    tldropt = argv[1];
    closed_form(argv[2]);
    outcomes(argv[2]);
    su_rm_rf(scratch);
    return tap_done();
}
