/* `sweep slurm`: the sweep as a Slurm job array plus a collect job that waits for it (docs/sweeps.md, "Slurm").
 *
 * Each array task is one shard (`sweep run --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT`), so the scheduler
 * spreads the points over its nodes and a task that dies (preempted, out of time) is rerun by resubmitting: the
 * shard's finished points are skipped. Every point's folder and problem file is made here, before submission, so
 * the tasks only read and compare them. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "core/atomic_file.h"
#include "core/result_set.h"
#include "sweep/sweep_internal.h"

#define MAX_DEFAULT_TASKS 1000 /* Slurm's default MaxArraySize is 1001 */

void tldr_sweep_slurm_settings_default(tldr_sweep_slurm_settings *s)
{
    memset(s, 0, sizeof *s);
}

/* A word for sh: single-quoted, each ' written as '\''. */
static void sh_quote(FILE *f, const char *s)
{
    fputc('\'', f);
    for (; *s; s++) {
        if (*s == '\'') fputs("'\\''", f);
        else fputc(*s, f);
    }
    fputc('\'', f);
}

static void write_array(FILE *f, const tldr_sweep *sw, const tldr_sweep_slurm_settings *s, int tasks)
{
    const int per_task = (sw->npoints + tasks - 1) / tasks;
    fprintf(f, "#!/bin/bash\n"
               "# tldropt sweep %s: %d points in %d array tasks; task I solves the points with index = I (mod %d),\n"
               "# about %d each, at most cpus-per-task at once. Written by `tldropt sweep slurm`; the #SBATCH lines\n"
               "# are the resources to edit for your cluster (time: per task, for its points). Submit with\n"
               "# submit.sh, which queues the collect job after this array.\n",
            sw->name, sw->npoints, tasks, tasks, per_task);
    fprintf(f, "#SBATCH --job-name=tldropt-%s\n", sw->name);
    fprintf(f, "#SBATCH --array=0-%d\n", tasks - 1);
    fputs("#SBATCH --ntasks=1\n"
          "#SBATCH --cpus-per-task=1          # solves at once in each task (sweep run -j)\n"
          "#SBATCH --mem-per-cpu=1G\n",
          f);
    fprintf(f, "#SBATCH --time=04:00:00            # per task, for its points (about %d of them)\n", per_task);
    fprintf(f, "#SBATCH --output=%s/slurm-logs/task-%%A_%%a.out\n", s->dir);
    fputs("set -eu\n", f);
    fputs("exec ", f);
    sh_quote(f, s->exe);
    fputs(" sweep run ", f);
    sh_quote(f, s->sweep_path);
    fputs(" -o ", f);
    sh_quote(f, s->dir);
    fputs(" --shard \"$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT\" -j \"${SLURM_CPUS_PER_TASK:-1}\"", f);
    for (int k = 0; k < s->nsolve_args; k++) {
        fputc(' ', f);
        sh_quote(f, s->solve_args[k]);
    }
    fputc('\n', f);
}

static void write_collect(FILE *f, const tldr_sweep *sw, const tldr_sweep_slurm_settings *s)
{
    fprintf(f, "#!/bin/bash\n"
               "# tldropt sweep %s: sweep.csv, summary.json and the plots from the points' folders, once every array\n"
               "# task has finished (submit.sh queues it with --dependency=afterok on the array).\n",
            sw->name);
    fprintf(f, "#SBATCH --job-name=tldropt-%s-collect\n", sw->name);
    fputs("#SBATCH --ntasks=1\n"
          "#SBATCH --cpus-per-task=1\n"
          "#SBATCH --mem-per-cpu=1G\n"
          "#SBATCH --time=00:30:00\n",
          f);
    fprintf(f, "#SBATCH --output=%s/slurm-logs/collect-%%j.out\n", s->dir);
    fputs("set -eu\nexec ", f);
    sh_quote(f, s->exe);
    fputs(" sweep collect ", f);
    sh_quote(f, s->dir);
    fputc('\n', f);
}

static void write_submit(FILE *f)
{
    fputs("#!/bin/sh\n"
          "# Submits the array, then the collect job, which starts once every array task has ended with exit 0\n"
          "# (afterok). Prints both job ids.\n"
          "set -eu\n"
          "here=$(cd \"$(dirname \"$0\")\" && pwd)\n"
          "array=$(sbatch --parsable \"$here/array.sbatch\")\n"
          "array=${array%%;*}\n"
          "collect=$(sbatch --parsable --dependency=afterok:\"$array\" \"$here/collect.sbatch\")\n"
          "collect=${collect%%;*}\n"
          "echo \"array job $array, collect job $collect\"\n",
          f);
}

static tldr_status write_one(tldr_result_set *rs, const char *name, const tldr_sweep *sw,
                             const tldr_sweep_slurm_settings *s, int tasks, tldr_error *err)
{
    FILE *f = NULL;
    tldr_status st = tldr_result_set_open(rs, name, &f, err);
    if (st != TLDR_OK) return st;
    if (strcmp(name, "array.sbatch") == 0) write_array(f, sw, s, tasks);
    else if (strcmp(name, "collect.sbatch") == 0) write_collect(f, sw, s);
    else write_submit(f);
    st = tldr_result_set_close(rs, f, err);
    if (st != TLDR_OK) return st;
    char path[4400];
    st = sweep_path(path, sizeof path, err, "%s/%s", tldr_result_set_path(rs), name);
    if (st == TLDR_OK && chmod(path, 0755) != 0)
        st = tldr_error_set(err, TLDR_ERR_IO, "%s: cannot make it executable", path);
    return st;
}

tldr_status tldr_sweep_slurm_write(const tldr_sweep *sw, const tldr_sweep_slurm_settings *s, int *tasks_out,
                                   tldr_error *err)
{
    if (!sw || !s || !s->exe || !s->sweep_path || !s->dir)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_sweep_slurm_write: NULL argument");
    if (s->exe[0] != '/' || s->sweep_path[0] != '/' || s->dir[0] != '/')
        return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_sweep_slurm_write: the paths must be absolute (the jobs "
                              "run in another working directory)");
    int tasks = s->tasks;
    if (tasks == 0) tasks = sw->npoints < MAX_DEFAULT_TASKS ? sw->npoints : MAX_DEFAULT_TASKS;
    if (tasks < 1 || tasks > sw->npoints)
        return tldr_error_set(err, TLDR_ERR_INPUT, "--tasks %d: the array needs 1 .. %d tasks (one point at least "
                              "each)", s->tasks, sw->npoints);
    tldr_status st = tldr_sweep_prepare(sw, s->dir, 0, 1, err);
    char path[4400];
    if (st == TLDR_OK) st = sweep_path(path, sizeof path, err, "%s/slurm-logs", s->dir);
    if (st == TLDR_OK) st = tldr_mkdir_p(path, err);
    if (st == TLDR_OK) st = sweep_path(path, sizeof path, err, "%s/slurm", s->dir);
    tldr_result_set *rs = NULL;
    if (st == TLDR_OK) st = tldr_result_set_begin(&rs, path, err);
    static const char *const files[] = {"array.sbatch", "collect.sbatch", "submit.sh"};
    for (int k = 0; k < 3 && st == TLDR_OK; k++) st = write_one(rs, files[k], sw, s, tasks, err);
    if (st == TLDR_OK) st = tldr_result_set_commit(&rs, err);
    else tldr_result_set_abort(&rs);
    if (st == TLDR_OK && tasks_out) *tasks_out = tasks;
    return st;
}
