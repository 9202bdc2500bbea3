/* src/sweep without solving: grid, zip and Latin hypercube expansion, ranges, the points' problem files, the folder
 * a run prepares (and refuses to mix with a changed sweep), the Slurm scripts, collect on a sweep nothing has run.
 * Usage: test_sweep_points SOURCE_ROOT */
#include "sweep_util.h"

#include <math.h>

#include "io/problem.h"
#include "sweep/sweep.h"
#include "tap.h"

static char scratch[4096];

/* Writes the sweep text to scratch/NAME and loads it; NULL (with the message as a diagnostic) on failure. */
static tldr_sweep *load(const char *name, const char *text, tldr_error *err)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", scratch, name);
    su_write(path, text);
    tldr_sweep *sw = NULL;
    if (tldr_sweep_load(&sw, path, err) != TLDR_OK) tap_diag("%s", err->msg);
    return sw;
}

static tldr_status point_problem(const tldr_sweep *sw, int p, tldr_problem *prob)
{
    char *text = NULL;
    tldr_error err = {0};
    tldr_status st = tldr_sweep_point_text(sw, p, &text, &err);
    if (st == TLDR_OK) st = tldr_problem_parse_string(text, "point", prob, &err);
    if (st != TLDR_OK) tap_diag("%s", err.msg);
    free(text);
    return st;
}

static void grid(const char *base)
{
    char text[8192];
    snprintf(text, sizeof text,
             "name: g\nbase: %s\noverrides:\n  transcription.intervals: 30\n  world.gravity: 1.62\n"
             "axes:\n  robot.mass: [10, 25]\n  limits.max_force: {from: 1, to: 100, steps: 3, scale: log}\n"
             "  task.distance: {from: 0.08, to: 0.12, steps: 3}\n",
             base);
    tldr_error err = {0};
    tldr_sweep *sw = load("grid.yaml", text, &err);
    if (!tap_ok(sw != NULL, "a grid sweep loads")) return;
    tap_ok(tldr_sweep_npoints(sw) == 18 && tldr_sweep_naxes(sw) == 3 && tldr_sweep_get_combine(sw) == TLDR_SWEEP_GRID,
           "2 x 3 x 3 grid: 18 points (got %d)", tldr_sweep_npoints(sw));
    tap_ok(strcmp(tldr_sweep_value(sw, 0, 1), "1") == 0 && strcmp(tldr_sweep_value(sw, 3, 1), "10") == 0 &&
               strcmp(tldr_sweep_value(sw, 6, 1), "100") == 0,
           "log range 1 .. 100 in 3 steps: 1, 10, 100 (got %s, %s, %s)", tldr_sweep_value(sw, 0, 1),
           tldr_sweep_value(sw, 3, 1), tldr_sweep_value(sw, 6, 1));
    tap_ok(strcmp(tldr_sweep_value(sw, 0, 2), "0.08") == 0 && strcmp(tldr_sweep_value(sw, 1, 2), "0.1") == 0 &&
               strcmp(tldr_sweep_value(sw, 2, 2), "0.12") == 0,
           "linear range 0.08 .. 0.12 in 3 steps: 0.08, 0.1, 0.12 at 12 digits (got %s, %s, %s)",
           tldr_sweep_value(sw, 0, 2), tldr_sweep_value(sw, 1, 2), tldr_sweep_value(sw, 2, 2));
    int order = 1;
    for (int p = 0; p < 18; p++) {
        const int i0 = p / 9, i1 = (p / 3) % 3, i2 = p % 3;
        static const char *const m[] = {"10", "25"}, *const f[] = {"1", "10", "100"}, *const d[] = {"0.08", "0.1",
                                                                                                     "0.12"};
        order &= strcmp(tldr_sweep_value(sw, p, 0), m[i0]) == 0 && strcmp(tldr_sweep_value(sw, p, 1), f[i1]) == 0 &&
                 strcmp(tldr_sweep_value(sw, p, 2), d[i2]) == 0;
    }
    tap_ok(order, "grid order: the last axis fastest");
    tap_ok(strcmp(tldr_sweep_point_id(sw, 0), "0000") == 0 && strcmp(tldr_sweep_point_id(sw, 17), "0017") == 0,
           "ids are zero-padded indices");
    tap_ok(strcmp(tldr_sweep_axis_unit(sw, 0), "kg") == 0 && strcmp(tldr_sweep_axis_unit(sw, 1), "N") == 0,
           "axis units from the problem format");
    tldr_problem *prob = malloc(sizeof *prob);
    int all = 1, names = 1;
    for (int p = 0; p < 18 && prob; p++) {
        if (point_problem(sw, p, prob) != TLDR_OK) {
            all = 0;
            continue;
        }
        char want[64];
        snprintf(want, sizeof want, "roll-ideal-%s", tldr_sweep_point_id(sw, p));
        names &= strcmp(prob->name, want) == 0;
        all &= prob->robot.mass_kg == atof(tldr_sweep_value(sw, p, 0)) &&
               prob->limits.max_force_N == atof(tldr_sweep_value(sw, p, 1)) &&
               prob->task.distance_m == atof(tldr_sweep_value(sw, p, 2)) && prob->transcription.intervals == 30 &&
               prob->world.gravity_mps2 == 1.62 && prob->robot.radius_m == 0.4;
    }
    tap_ok(all, "every point's file loads with its values, the overrides (one of them a key the base lacks) and the "
                "base's other keys");
    tap_ok(names, "every point is named <base name>-<id>");
    free(prob);
    tldr_sweep_free(sw);
}

static void zip_and_inline(void)
{
    tldr_error err = {0};
    tldr_sweep *sw = load("zip.yaml",
                          "base:\n  robot: {radius: 0.4, mass: 25}\n  task: {type: roll, distance: 1}\n"
                          "  limits: {max_force: 10}\ncombine: zip\naxes:\n  robot.mass: [10, 20, 30]\n"
                          "  limits.max_force: [1, 2, 3]\n",
                          &err);
    if (!tap_ok(sw != NULL, "a zip over an inline base loads")) return;
    tap_ok(tldr_sweep_npoints(sw) == 3 && strcmp(tldr_sweep_value(sw, 2, 0), "30") == 0 &&
               strcmp(tldr_sweep_value(sw, 2, 1), "3") == 0 && strcmp(tldr_sweep_name(sw), "zip") == 0,
           "zip pairs the i-th values; the name defaults to the file's");
    tldr_problem prob;
    tap_ok(point_problem(sw, 1, &prob) == TLDR_OK && strcmp(prob.name, "zip-0001") == 0 && prob.robot.mass_kg == 20,
           "an inline base's points are named after the sweep");
    tldr_sweep_free(sw);
}

/* Each axis' strata are used exactly once; the same seed gives the same sample, another seed another. */
static void latin_hypercube(void)
{
    const char *fmt = "base:\n  robot: {radius: 0.4, mass: 25}\n  task: {type: roll, distance: 1}\n"
                      "  limits: {max_force: 10}\ncombine: sample\nsamples: 20\nseed: %d\naxes:\n"
                      "  robot.mass: {from: 5, to: 45}\n  limits.max_force: {from: 1, to: 100, scale: log}\n"
                      "  task.distance: [0.5, 1, 2, 4]\n";
    char text[1024];
    tldr_error err = {0};
    snprintf(text, sizeof text, fmt, 7);
    tldr_sweep *a = load("lhs.yaml", text, &err), *b = load("lhs.yaml", text, &err);
    snprintf(text, sizeof text, fmt, 8);
    tldr_sweep *c = load("lhs.yaml", text, &err);
    if (!tap_ok(a && b && c, "Latin hypercube samples load")) goto done;
    int used_m[20] = {0}, used_f[20] = {0}, used_d[4] = {0}, inside = 1, same = 1, differs = 0;
    for (int p = 0; p < 20; p++) {
        const double m = atof(tldr_sweep_value(a, p, 0)), f = atof(tldr_sweep_value(a, p, 1));
        inside &= m >= 5 && m <= 45 && f >= 1 && f <= 100;
        const int km = (int)floor((m - 5) / 40 * 20), kf = (int)floor(log(f) / log(100) * 20);
        if (km >= 0 && km < 20) used_m[km]++;
        if (kf >= 0 && kf < 20) used_f[kf]++;
        const double d = atof(tldr_sweep_value(a, p, 2));
        used_d[d == 0.5 ? 0 : d == 1 ? 1 : d == 2 ? 2 : 3]++;
        for (int ax = 0; ax < 3; ax++) {
            same &= strcmp(tldr_sweep_value(a, p, ax), tldr_sweep_value(b, p, ax)) == 0;
            differs |= strcmp(tldr_sweep_value(a, p, ax), tldr_sweep_value(c, p, ax)) != 0;
        }
    }
    int strata = 1;
    for (int k = 0; k < 20; k++) strata &= used_m[k] == 1 && used_f[k] == 1;
    tap_ok(tldr_sweep_npoints(a) == 20 && inside, "20 samples inside their ranges");
    tap_ok(strata, "every stratum of each range used once (log strata for the log range)");
    tap_ok(used_d[0] == 5 && used_d[1] == 5 && used_d[2] == 5 && used_d[3] == 5,
           "a list axis gets each of its 4 values 5 times (%d %d %d %d)", used_d[0], used_d[1], used_d[2], used_d[3]);
    tap_ok(same && differs, "the same seed gives the same sample, another seed another");
done:
    tldr_sweep_free(a);
    tldr_sweep_free(b);
    tldr_sweep_free(c);
}

static void prepared_folder(const char *base)
{
    char text[8192], dir[4200], path[8400];
    snprintf(text, sizeof text, "name: prep\nbase: %s\naxes:\n  robot.mass: [10, 25]\n", base);
    tldr_error err = {0};
    tldr_sweep *sw = load("prep.yaml", text, &err);
    if (!tap_ok(sw != NULL, "a one-axis sweep loads")) return;
    snprintf(dir, sizeof dir, "%s/prep-out", scratch);
    tap_ok(sw && tldr_sweep_prepare(sw, dir, 0, 1, &err) == TLDR_OK, "prepare makes the folder");
    snprintf(path, sizeof path, "%s/points/0001/problem.yaml", dir);
    char *first = su_read(path);
    snprintf(path, sizeof path, "%s/points/plan.json", dir);
    char *plan = su_read(path);
    tap_ok(first && strstr(first, "mass: 25") && plan && strstr(plan, "\"robot.mass\"") && strstr(plan, "\"0001\""),
           "the plan and each point's problem file are written");
    tap_ok(tldr_sweep_prepare(sw, dir, 0, 1, &err) == TLDR_OK, "preparing again is a no-op");
    tldr_sweep_free(sw);

    /* a changed sweep: rewritten while no point has results, refused once one has */
    snprintf(text, sizeof text, "name: prep\nbase: %s\naxes:\n  robot.mass: [10, 26]\n", base);
    sw = load("prep.yaml", text, &err);
    tap_ok(sw && tldr_sweep_prepare(sw, dir, 0, 1, &err) == TLDR_OK, "a changed sweep without results is rewritten");
    snprintf(path, sizeof path, "%s/points/0001/outcome.json", dir);
    su_write(path, "{\"status\": \"refused\"}\n");
    tldr_sweep_free(sw);
    snprintf(text, sizeof text, "name: prep\nbase: %s\naxes:\n  robot.mass: [10, 27]\n", base);
    sw = load("prep.yaml", text, &err);
    err.msg[0] = '\0';
    tap_ok(sw && tldr_sweep_prepare(sw, dir, 0, 1, &err) == TLDR_ERR_INPUT && strstr(err.msg, "has results"),
           "a changed sweep over points with results is refused: %s", err.msg);

    tldr_sweep_totals t;
    const tldr_status cst = tldr_sweep_collect(dir, &t, &err);
    tap_ok(cst == TLDR_OK && t.points == 2 && t.refused == 1 && t.pending == 1,
           "collect counts a recorded outcome and a pending point (%d refused, %d pending)", t.refused, t.pending);
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    char *csv = su_read(path);
    tap_ok(csv && strstr(csv, "point,robot.mass [kg],status,objective,objective_unit,final_time [s],peak_force [N],"
                              "verification,cpu [s]\n") &&
               strstr(csv, "\n0000,10,pending,") && strstr(csv, "\n0001,26,refused,"),
           "sweep.csv: a header with units, a row per point");
    snprintf(path, sizeof path, "%s/axis.svg", dir);
    tap_ok(su_exists(path) && strcmp(t.plots[0], "axis.svg") == 0, "one axis: axis.svg");
    free(csv);

    char foreign[4200];
    if (!sw) return;
    snprintf(foreign, sizeof foreign, "%s/foreign", scratch);
    mkdir(foreign, 0777);
    snprintf(path, sizeof path, "%s/notes.txt", foreign);
    su_write(path, "mine\n");
    tap_ok(sw && tldr_sweep_prepare(sw, foreign, 0, 1, &err) == TLDR_ERR_INPUT && strstr(err.msg, "no sweep in it"),
           "a folder with other files is refused: %s", err.msg);
    tap_ok(tldr_sweep_collect(foreign, &t, &err) == TLDR_ERR_INPUT && strstr(err.msg, "not a sweep's folder"),
           "collect refuses a folder without a plan");
    free(first);
    free(plan);
    tldr_sweep_free(sw);
}

static void slurm_scripts(const char *base)
{
    char text[8192], dir[4200], path[8400];
    snprintf(text, sizeof text, "name: cluster\nbase: %s\naxes:\n  robot.mass: [10, 20, 30, 40, 50]\n", base);
    tldr_error err = {0};
    tldr_sweep *sw = load("cluster.yaml", text, &err);
    if (!tap_ok(sw != NULL, "a five-point sweep loads")) return;
    snprintf(dir, sizeof dir, "%s/cluster-out", scratch);
    snprintf(path, sizeof path, "%s/cluster.yaml", scratch);
    tldr_sweep_slurm_settings s;
    tldr_sweep_slurm_settings_default(&s);
    s.exe = "/opt/tldr/bin/tldropt";
    s.sweep_path = path;
    s.dir = dir;
    s.tasks = 2;
    s.solve_args[s.nsolve_args++] = "--no-verify";
    int tasks = 0;
    tap_ok(sw && tldr_sweep_slurm_write(sw, &s, &tasks, &err) == TLDR_OK && tasks == 2, "slurm scripts written");
    snprintf(path, sizeof path, "%s/slurm/array.sbatch", dir);
    char *array = su_read(path);
    struct stat st;
    tap_ok(array && strstr(array, "#SBATCH --array=0-1\n") &&
               strstr(array, "--shard \"$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT\"") &&
               strstr(array, "exec '/opt/tldr/bin/tldropt' sweep run '") && strstr(array, " '--no-verify'\n") &&
               stat(path, &st) == 0 && (st.st_mode & 0100),
           "array.sbatch: --array=0-(N-1), one shard per task, the solve options, executable");
    free(array);
    snprintf(path, sizeof path, "%s/slurm/submit.sh", dir);
    char *submit = su_read(path);
    tap_ok(submit && strstr(submit, "--dependency=afterok:\"$array\""), "submit.sh queues collect afterok");
    free(submit);
    snprintf(path, sizeof path, "%s/points/0004/problem.yaml", dir);
    tap_ok(su_exists(path), "every point's folder is prepared before submission");
    s.tasks = 6;
    tap_ok(tldr_sweep_slurm_write(sw, &s, &tasks, &err) == TLDR_ERR_INPUT, "more tasks than points are refused");
    s.tasks = 0;
    s.dir = "relative/dir";
    tap_ok(tldr_sweep_slurm_write(sw, &s, &tasks, &err) == TLDR_ERR_INVALID, "relative paths are refused");
    tldr_sweep_free(sw);
}

int main(int argc, char **argv)
{
    if (argc < 2 || su_scratch(scratch, sizeof scratch, "sweep-points") != 0) {
        tap_ok(0, "usage: test_sweep_points SOURCE_ROOT (and a scratch folder)");
        return tap_done();
    }
    char base[4200];
    snprintf(base, sizeof base, "%s/problems/roll-ideal.yaml", argv[1]);
    grid(base);
    zip_and_inline();
    latin_hypercube();
    prepared_folder(base);
    slurm_scripts(base);
    su_rm_rf(scratch);
    return tap_done();
}
