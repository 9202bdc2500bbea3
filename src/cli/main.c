/* tldropt command line: parses arguments and calls the application layer (src/app/app.h); nothing else. */
#include <stdio.h>
#include <string.h>

#include "app/app.h"

static const char *usage_text =
    "usage: tldropt <command> [options]\n"
    "\n"
    "Trajectory optimiser for telescopic-rod spherical robots (TLDR).\n"
    "\n"
    "commands:\n"
    "  solve FILE [-o DIR] [--progress] [--no-verify] [--timing]\n"
    "                 solve the problem in FILE (YAML, SI units; see docs/problem-format.md) and write\n"
    "                 schedule.csv, summary.json and SVG plots into DIR (default results/<name>/); rod\n"
    "                 schedules also get their firmware tables and are replayed through the plant, which\n"
    "                 prints a verdict (--no-verify skips it). On a terminal one updating line on stderr\n"
    "                 shows the homotopy step, refinement pass and iteration; --progress prints one line\n"
    "                 per Ipopt iteration instead. --timing prints where the CPU time went (start-up,\n"
    "                 problem file, Ipopt, our callbacks, verification, writing). Ctrl-C (SIGINT) or\n"
    "                 SIGTERM stops the solve cleanly.\n"
    "  export FILE [--rate HZ] [--format header,csv,json] [--schedule DIR] [-o DIR]\n"
    "                 the firmware setpoint tables of FILE's stored schedule (DIR/schedule.csv, default\n"
    "                 results/<name>/) into -o DIR (default <schedule dir>/firmware/); see docs/export-format.md\n"
    "  simulate FILE [--schedule DIR] [--spread friction=0.2,mass=0.05] [--samples N] [--seed K] [--jobs J]\n"
    "                 [-o DIR]  replay FILE's stored schedule through the plant (compliant contacts, actuator\n"
    "                 loops; docs/simulation.md) as the firmware plays it, and with a spread on N perturbed\n"
    "                 robots; writes simulation.csv, verify.svg, summary.json (default <schedule dir>/simulation/)\n"
    "  sweep run SWEEP [-j N] [-o DIR] [--shard I/N] [--retry-failed] [--no-verify]\n"
    "                 solve every point of the design sweep in SWEEP (docs/sweeps.md), N at once (default:\n"
    "                 the number of cores), each in its own process, into DIR/points/ (default\n"
    "                 results/<name>/); resumable; then write DIR/sweep.csv, summary.json and plots.\n"
    "                 --shard I/N runs the points with index = I (mod N) and leaves the table to collect\n"
    "  sweep collect DIR\n"
    "                 DIR/sweep.csv, summary.json and plots from the points' folders (after shards)\n"
    "  sweep slurm SWEEP [--tasks N] [-o DIR] [--no-verify]\n"
    "                 write DIR/slurm/: a Slurm job array of N shards and a collect job after it\n"
    "  check FILE     validate FILE and print the fully defaulted problem, with units\n"
    "  paper [-o DIR] reproduce the numbers of Zevering et al. (2024) (printed vs corrected equations) and\n"
    "                 write its figures as SVG into DIR (default results/paper/)\n"
    "  --help         this text\n"
    "  --version      print the version\n"
    "\n"
    "exit status:\n"
    "  0  solved (or checked / written)\n"
    "  1  the solver did not converge, or the task is infeasible\n"
    "  2  bad input file, bad option or bad usage (messages are FILE:LINE:COL: ...)\n"
    "  3  I/O error (a file could not be read or written)\n"
    "  130, 143  interrupted by SIGINT, SIGTERM (nothing written)\n";

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "tldropt: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(run 'tldropt --help' for usage)\n");
    return 2;
}

static int finish(tldr_status st, const tldr_error *err)
{
    if (st != TLDR_OK) fprintf(stderr, "tldropt: %s\n", err->msg);
    return tldr_status_exit_code(st);
}

/* "FILE [-o DIR] [--progress] ..." style arguments shared by the commands; each command allows some (ALLOW_*). */
enum { ALLOW_PROGRESS = 1, ALLOW_EXPORT = 2, ALLOW_NO_VERIFY = 4, ALLOW_SIMULATE = 8, ALLOW_TIMING = 16 };
typedef struct cmd_args {
    const char *file, *outdir, *schedule, *rate, *format, *spread, *samples, *seed, *jobs;
    int progress, no_verify, timing;
} cmd_args;

static int parse_args(int argc, char **argv, int want_file, int allow, cmd_args *a)
{
    memset(a, 0, sizeof *a);
    for (int i = 0; i < argc; i++) {
        const char **value = NULL;
        if (strcmp(argv[i], "-o") == 0 || strcmp(argv[i], "--output") == 0) value = &a->outdir;
        else if ((allow & (ALLOW_EXPORT | ALLOW_SIMULATE)) && strcmp(argv[i], "--schedule") == 0) value = &a->schedule;
        else if ((allow & ALLOW_SIMULATE) && strcmp(argv[i], "--spread") == 0) value = &a->spread;
        else if ((allow & ALLOW_SIMULATE) && strcmp(argv[i], "--samples") == 0) value = &a->samples;
        else if ((allow & ALLOW_SIMULATE) && strcmp(argv[i], "--seed") == 0) value = &a->seed;
        else if ((allow & ALLOW_SIMULATE) && strcmp(argv[i], "--jobs") == 0) value = &a->jobs;
        else if ((allow & ALLOW_EXPORT) && strcmp(argv[i], "--rate") == 0) value = &a->rate;
        else if ((allow & ALLOW_EXPORT) && strcmp(argv[i], "--format") == 0) value = &a->format;
        if (value) {
            if (i + 1 >= argc) return usage_error("option %s needs a value", argv[i]);
            *value = argv[++i];
        } else if ((allow & ALLOW_PROGRESS) && strcmp(argv[i], "--progress") == 0) {
            a->progress = 1;
        } else if ((allow & ALLOW_NO_VERIFY) && strcmp(argv[i], "--no-verify") == 0) {
            a->no_verify = 1;
        } else if ((allow & ALLOW_TIMING) && strcmp(argv[i], "--timing") == 0) {
            a->timing = 1;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            return usage_error("unknown option '%s'", argv[i]);
        } else if (want_file && !a->file) {
            a->file = argv[i];
        } else {
            return usage_error("unexpected argument '%s'", argv[i]);
        }
    }
    if (want_file && !a->file) return usage_error("%s", "missing problem FILE");
    return 0;
}

static int cmd_check(int argc, char **argv)
{
    cmd_args a;
    int rc = parse_args(argc, argv, 1, 0, &a);
    if (rc) return rc;
    if (a.outdir) return usage_error("%s", "check takes no -o option");
    tldr_error err = {0};
    return finish(tldr_app_check(a.file, stdout, &err), &err);
}

static int cmd_solve(int argc, char **argv)
{
    cmd_args a;
    int rc = parse_args(argc, argv, 1, ALLOW_PROGRESS | ALLOW_NO_VERIFY | ALLOW_TIMING, &a);
    if (rc) return rc;
    tldr_error err = {0};
    const tldr_app_solve_options opt = {a.outdir, a.progress, a.no_verify, a.timing, stdout, stderr};
    return finish(tldr_app_solve(a.file, &opt, &err), &err);
}

static int cmd_export(int argc, char **argv)
{
    cmd_args a;
    int rc = parse_args(argc, argv, 1, ALLOW_EXPORT, &a);
    if (rc) return rc;
    tldr_error err = {0};
    const tldr_app_export_options opt = {a.schedule, a.outdir, a.rate, a.format, stdout};
    return finish(tldr_app_export(a.file, &opt, &err), &err);
}

static int cmd_simulate(int argc, char **argv)
{
    cmd_args a;
    int rc = parse_args(argc, argv, 1, ALLOW_SIMULATE, &a);
    if (rc) return rc;
    tldr_error err = {0};
    const tldr_app_simulate_options opt = {a.schedule, a.outdir, a.spread, a.samples, a.seed, a.jobs, stdout};
    return finish(tldr_app_simulate(a.file, &opt, &err), &err);
}

static int cmd_paper(int argc, char **argv)
{
    cmd_args a;
    int rc = parse_args(argc, argv, 0, 0, &a);
    if (rc) return rc;
    tldr_error err = {0};
    return finish(tldr_app_paper(a.outdir ? a.outdir : "results/paper", stdout, &err), &err);
}

/* tldropt sweep run|collect|slurm ...: each subcommand takes one file (or folder) and its own options. */
static int cmd_sweep(int argc, char **argv)
{
    if (argc < 1) return usage_error("%s", "sweep needs a subcommand: run, collect or slurm");
    const char *sub = argv[0];
    const int run = strcmp(sub, "run") == 0, collect = strcmp(sub, "collect") == 0, slurm = strcmp(sub, "slurm") == 0;
    if (!run && !collect && !slurm) return usage_error("unknown sweep subcommand '%s' (run, collect, slurm)", sub);
    tldr_app_sweep_options opt;
    memset(&opt, 0, sizeof opt);
    opt.out = stdout;
    opt.log = stderr;
    const char *file = NULL;
    for (int i = 1; i < argc; i++) {
        const char **value = NULL;
        const char *a = argv[i];
        if (!collect && (strcmp(a, "-o") == 0 || strcmp(a, "--output") == 0)) value = &opt.outdir;
        else if (run && (strcmp(a, "-j") == 0 || strcmp(a, "--jobs") == 0)) value = &opt.jobs;
        else if (run && strcmp(a, "--shard") == 0) value = &opt.shard;
        else if (slurm && strcmp(a, "--tasks") == 0) value = &opt.tasks;
        if (value) {
            if (i + 1 >= argc) return usage_error("option %s needs a value", a);
            *value = argv[++i];
        } else if (run && strcmp(a, "--retry-failed") == 0) {
            opt.retry_failed = 1;
        } else if (!collect && strcmp(a, "--no-verify") == 0) {
            opt.no_verify = 1;
        } else if (a[0] == '-' && a[1] != '\0') {
            return usage_error("unknown option '%s'", a);
        } else if (!file) {
            file = a;
        } else {
            return usage_error("unexpected argument '%s'", a);
        }
    }
    if (!file) return usage_error("%s", collect ? "sweep collect needs the sweep's DIR" : "missing SWEEP file");
    tldr_error err = {0};
    if (run) return finish(tldr_app_sweep_run(file, &opt, &err), &err);
    if (collect) return finish(tldr_app_sweep_collect(file, &opt, &err), &err);
    return finish(tldr_app_sweep_slurm(file, &opt, &err), &err);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs(usage_text, stderr);
        return 2;
    }
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
        fputs(usage_text, stdout);
        return 0;
    }
    if (strcmp(cmd, "--version") == 0) {
        printf("tldropt %s\n", TLDR_VERSION);
        return 0;
    }
    if (strcmp(cmd, "solve") == 0) return cmd_solve(argc - 2, argv + 2);
    if (strcmp(cmd, "check") == 0) return cmd_check(argc - 2, argv + 2);
    if (strcmp(cmd, "export") == 0) return cmd_export(argc - 2, argv + 2);
    if (strcmp(cmd, "simulate") == 0) return cmd_simulate(argc - 2, argv + 2);
    if (strcmp(cmd, "paper") == 0) return cmd_paper(argc - 2, argv + 2);
    if (strcmp(cmd, "sweep") == 0) return cmd_sweep(argc - 2, argv + 2);
    return usage_error("unknown command '%s'", cmd);
}
