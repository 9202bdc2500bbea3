/* `tldropt sweep run | collect | slurm`: the options read, the sweep loaded, src/sweep called, the lines a user
 * reads. */
#include "app/app.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sweep/sweep.h"

/* A whole number lo..hi from an option's text. */
static tldr_status parse_int(const char *text, const char *option, int lo, int hi, int *out, tldr_error *err)
{
    char *end;
    errno = 0;
    const long v = strtol(text, &end, 10);
    if (end == text || *end || errno || v < lo || v > hi)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s %s: expected a whole number in %d .. %d", option, text, lo, hi);
    *out = (int)v;
    return TLDR_OK;
}

static tldr_status parse_shard(const char *text, int *index, int *count, tldr_error *err)
{
    char buf[64];
    const char *slash = strchr(text, '/');
    if (!slash || snprintf(buf, sizeof buf, "%.*s", (int)(slash - text), text) >= (int)sizeof buf)
        return tldr_error_set(err, TLDR_ERR_INPUT, "--shard %s: expected I/N (shard I of N, 0 <= I < N)", text);
    tldr_status st = parse_int(slash + 1, "--shard N", 1, TLDR_SWEEP_MAX_POINTS, count, err);
    if (st == TLDR_OK) st = parse_int(buf, "--shard I", 0, *count - 1, index, err);
    return st;
}

/* The running executable, which every point re-runs as `tldropt solve`. */
static tldr_status self_exe(char *out, size_t n, tldr_error *err)
{
    const ssize_t k = readlink("/proc/self/exe", out, n - 1);
    if (k <= 0 || (size_t)k >= n - 1)
        return tldr_error_set(err, TLDR_ERR_IO, "sweep: cannot find the tldropt executable (/proc/self/exe): %s",
                              k < 0 ? strerror(errno) : "path too long");
    out[k] = '\0';
    return TLDR_OK;
}

static tldr_status out_dir(const tldr_sweep *sw, const tldr_app_sweep_options *opt, char *dir, size_t n,
                           tldr_error *err)
{
    const int k = opt && opt->outdir ? snprintf(dir, n, "%s", opt->outdir)
                                     : snprintf(dir, n, "results/%s", tldr_sweep_name(sw));
    if (k < 0 || (size_t)k >= n) return tldr_error_set(err, TLDR_ERR_INPUT, "-o: the path is too long");
    if (!dir[0]) return tldr_error_set(err, TLDR_ERR_INPUT, "-o: empty path");
    return TLDR_OK;
}

static void print_totals(FILE *out, const char *name, const char *dir, const tldr_sweep_totals *t)
{
    if (!out) return;
    fprintf(out, "sweep %s: %d points: %d solved", name, t->points, t->solved);
    if (t->verification_failed) fprintf(out, " (%d failed the replay through the plant)", t->verification_failed);
    fprintf(out, ", %d did not converge, %d refused before solving, %d errors, %d pending; %.1f s CPU in the solves\n",
            t->not_converged, t->refused, t->errors, t->pending, t->cpu_s);
    fprintf(out, "wrote %s/ (sweep.csv, summary.json%s%s)\n", dir, t->plots[0][0] ? ", " : "", t->plots[0]);
}

tldr_status tldr_app_sweep_run(const char *path, const tldr_app_sweep_options *opt, tldr_error *err)
{
    tldr_sweep_run_settings s;
    tldr_sweep_run_settings_default(&s);
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    s.jobs = cores > 0 ? (int)(cores < 256 ? cores : 256) : 1;
    tldr_status st = TLDR_OK;
    if (opt && opt->jobs) st = parse_int(opt->jobs, "-j", 1, 256, &s.jobs, err);
    if (st == TLDR_OK && opt && opt->shard) st = parse_shard(opt->shard, &s.shard_index, &s.shard_count, err);
    if (st != TLDR_OK) return st;
    s.retry_failed = opt && opt->retry_failed;
    if (opt && opt->no_verify) s.solve_args[s.nsolve_args++] = "--no-verify";
    FILE *out = opt ? opt->out : NULL, *log = opt ? opt->log : NULL;
    s.progress = log && isatty(fileno(log)) ? log : NULL;
    char exe[PATH_MAX];
    if ((st = self_exe(exe, sizeof exe, err)) != TLDR_OK) return st;
    s.exe = exe;

    tldr_sweep *sw = NULL;
    if ((st = tldr_sweep_load(&sw, path, err)) != TLDR_OK) return st;
    char dir[PATH_MAX];
    st = out_dir(sw, opt, dir, sizeof dir, err);
    const int sharded = s.shard_count > 1;
    if (st == TLDR_OK && out) {
        fprintf(out, "sweep %s: %d points into %s/", tldr_sweep_name(sw), tldr_sweep_npoints(sw), dir);
        if (sharded) fprintf(out, ", shard %d/%d", s.shard_index, s.shard_count);
        fprintf(out, ", %d at once\n", s.jobs);
        fflush(out);
    }
    tldr_sweep_run_stats stats;
    if (st == TLDR_OK) st = tldr_sweep_run(sw, dir, &s, &stats, err);
    if (st == TLDR_OK && out) {
        fprintf(out, "sweep %s: %d points%s, %d done before", tldr_sweep_name(sw), stats.in_shard,
                sharded ? " in the shard" : "", stats.already_done);
        if (stats.busy) fprintf(out, ", %d being solved by another run", stats.busy);
        fprintf(out, "; solved %d now: %d solved, %d did not converge, %d refused before solving, %d errors", stats.ran,
                stats.solved, stats.not_converged, stats.refused, stats.errors);
        if (stats.ran > 0 && stats.wall_s > 0)
            fprintf(out, "; %.1f s, %.2f points per minute at -j %d, %.1f s CPU", stats.wall_s,
                    60.0 * stats.ran / stats.wall_s, s.jobs, stats.cpu_s);
        fputc('\n', out);
    }
    if (st == TLDR_OK && !sharded) {
        tldr_sweep_totals t;
        st = tldr_sweep_collect(dir, &t, err);
        if (st == TLDR_OK) print_totals(out, tldr_sweep_name(sw), dir, &t);
    } else if (st == TLDR_OK && out) {
        fprintf(out, "shard %d/%d done; once every shard is: tldropt sweep collect %s\n", s.shard_index, s.shard_count,
                dir);
    }
    tldr_sweep_free(sw);
    return st;
}

tldr_status tldr_app_sweep_collect(const char *dir, const tldr_app_sweep_options *opt, tldr_error *err)
{
    tldr_sweep_totals t;
    const tldr_status st = tldr_sweep_collect(dir, &t, err);
    if (st != TLDR_OK) return st;
    print_totals(opt ? opt->out : NULL, t.name, dir, &t);
    return TLDR_OK;
}

/* An absolute path for a file or folder that may not exist yet (the jobs run elsewhere). */
static tldr_status absolute(const char *path, char *out, size_t n, tldr_error *err)
{
    if (path[0] == '/') {
        if (snprintf(out, n, "%s", path) >= (int)n) return tldr_error_set(err, TLDR_ERR_INPUT, "%s: too long", path);
        return TLDR_OK;
    }
    char cwd[PATH_MAX];
    if (!getcwd(cwd, sizeof cwd))
        return tldr_error_set(err, TLDR_ERR_IO, "cannot find the working directory: %s", strerror(errno));
    const char *p = path;
    while (p[0] == '.' && p[1] == '/') p += 2;
    if (snprintf(out, n, "%s/%s", cwd, p) >= (int)n) return tldr_error_set(err, TLDR_ERR_INPUT, "%s: too long", path);
    return TLDR_OK;
}

tldr_status tldr_app_sweep_slurm(const char *path, const tldr_app_sweep_options *opt, tldr_error *err)
{
    tldr_sweep_slurm_settings s;
    tldr_sweep_slurm_settings_default(&s);
    tldr_status st = TLDR_OK;
    if (opt && opt->tasks) st = parse_int(opt->tasks, "--tasks", 1, TLDR_SWEEP_MAX_POINTS, &s.tasks, err);
    if (st != TLDR_OK) return st;
    if (opt && opt->no_verify) s.solve_args[s.nsolve_args++] = "--no-verify";
    char exe[PATH_MAX], sweep_path[PATH_MAX], dir[PATH_MAX], abs_dir[PATH_MAX];
    if ((st = self_exe(exe, sizeof exe, err)) != TLDR_OK) return st;
    tldr_sweep *sw = NULL;
    if ((st = tldr_sweep_load(&sw, path, err)) != TLDR_OK) return st;
    st = out_dir(sw, opt, dir, sizeof dir, err);
    if (st == TLDR_OK) st = absolute(path, sweep_path, sizeof sweep_path, err);
    if (st == TLDR_OK) st = absolute(dir, abs_dir, sizeof abs_dir, err);
    s.exe = exe;
    s.sweep_path = sweep_path;
    s.dir = abs_dir;
    int tasks = 0;
    if (st == TLDR_OK) st = tldr_sweep_slurm_write(sw, &s, &tasks, err);
    FILE *out = opt ? opt->out : NULL;
    if (st == TLDR_OK && out)
        fprintf(out, "sweep %s: %d points in %d array tasks; wrote %s/slurm/ (array.sbatch, collect.sbatch, "
                "submit.sh): edit the #SBATCH lines for your cluster, then run %s/slurm/submit.sh\n",
                tldr_sweep_name(sw), tldr_sweep_npoints(sw), tasks, dir, dir);
    tldr_sweep_free(sw);
    return st;
}
