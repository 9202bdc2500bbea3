/* tldropt command line: parses arguments and calls the app layer; nothing else. */
#include <stdio.h>
#include <string.h>

#include "app/paper.h"
#include "app/solve.h"
#include "io/problem.h"

static const char *usage_text =
    "usage: tldropt <command> [options]\n"
    "\n"
    "Trajectory optimiser for telescopic-rod spherical robots (TLDR).\n"
    "\n"
    "commands:\n"
    "  solve FILE [-o DIR] [--progress]\n"
    "                 solve the problem in FILE (YAML, SI units; see docs/problem-format.md) and write\n"
    "                 schedule.csv, summary.json and SVG plots into DIR (default results/<name>/).\n"
    "                 --progress prints one line per Ipopt iteration on stderr.\n"
    "  check FILE     validate FILE and print the fully defaulted problem, with units\n"
    "  paper [-o DIR] reproduce the seed paper's numbers (printed vs corrected equations) and write its\n"
    "                 figures as SVG into DIR (default results/paper/)\n"
    "  --help         this text\n"
    "  --version      print the version\n"
    "\n"
    "exit status:\n"
    "  0  solved (or checked / written)\n"
    "  1  the solver did not converge, or the task is infeasible\n"
    "  2  bad input file, bad option or bad usage (messages are FILE:LINE:COL: ...)\n"
    "  3  I/O error (a file could not be read or written)\n";

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "tldropt: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(run 'tldropt --help' for usage)\n");
    return 2;
}

static int report(const tldr_error *err)
{
    fprintf(stderr, "tldropt: %s\n", err->msg);
    return tldr_status_exit_code(err->code);
}

/* Parses "FILE [-o DIR] [--progress]" style arguments shared by the commands. */
typedef struct cmd_args {
    const char *file, *outdir;
    int progress;
} cmd_args;

static int parse_args(int argc, char **argv, int want_file, int allow_progress, cmd_args *a)
{
    memset(a, 0, sizeof *a);
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 || strcmp(argv[i], "--output") == 0) {
            if (i + 1 >= argc) return usage_error("option %s needs a directory", argv[i]);
            a->outdir = argv[++i];
        } else if (allow_progress && strcmp(argv[i], "--progress") == 0) {
            a->progress = 1;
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
    tldr_problem p;
    tldr_error err = {0};
    if (tldr_problem_load(a.file, &p, &err) != TLDR_OK) return report(&err);
    tldr_problem_print(stdout, &p);
    return 0;
}

static int cmd_solve(int argc, char **argv)
{
    cmd_args a;
    int rc = parse_args(argc, argv, 1, 1, &a);
    if (rc) return rc;
    tldr_problem p;
    tldr_error err = {0};
    if (tldr_problem_load(a.file, &p, &err) != TLDR_OK) return report(&err);

    char dir[4096];
    if (a.outdir) snprintf(dir, sizeof dir, "%s", a.outdir);
    else snprintf(dir, sizeof dir, "results/%s", p.name);

    tldr_solve_options opt = {.outdir = dir, .progress = a.progress ? stderr : NULL};
    tldr_solve_report rep;
    tldr_status st = tldr_app_solve(&p, &opt, &rep, &err);
    if (rep.warnings[0]) fprintf(stderr, "tldropt: warning: %s: %s\n", p.name, rep.warnings);
    if (st == TLDR_OK) st = tldr_app_write_results(&p, &rep, dir, &err);
    if (st != TLDR_OK) {
        rc = report(&err);
        if (rep.solver.iterations > 0 || rep.solver.ipopt_status != 0)
            fprintf(stderr, "tldropt: %s: nothing written\n", p.name);
        tldr_solve_report_free(&rep);
        return rc;
    }
    if (rep.solver.outcome == TLDR_SOLVED_ACCEPTABLE)
        fprintf(stderr, "tldropt: warning: %s: converged only to the acceptable tolerance\n", p.name);
    printf("%s: %s, objective %.9g %s, final time %.6f s, %d iterations, %.3f s (N = %d, %s)\n", p.name,
           rep.solver.status_name, rep.solution.objective, p.objective == TLDR_OBJ_MIN_TIME ? "s" : p.objective == TLDR_OBJ_MIN_WORK ? "J" : "N^2 s",
           rep.solution.final_time_s, rep.solver.iterations, rep.solver.solve_seconds, p.transcription.intervals,
           tldr_transcription_kind_name(p.transcription.method));
    const tldr_refine_record *rr = &rep.refine;
    if (rr->npasses)
        printf("mesh refined %d times: %d -> %d intervals, objective %.9g -> %.9g\n", rr->npasses, rr->intervals[0],
               rr->intervals[rr->npasses], rr->objective[0], rr->objective[rr->npasses]);
    printf("between the points (10 samples per interval): worst violation %.2g of scale%s%s%s\n", rr->final.worst,
           rr->final.worst > 0 ? ", " : "", rr->final.worst > 0 ? rr->final.what : "",
           p.transcription.refine_tol > 0 && rr->final.worst > p.transcription.refine_tol &&
                   p.transcription.refine_passes == 0
               ? " (transcription.refine_passes > 0 refines the mesh until it is below refine_tol)" : "");
    printf("wrote %s/ (schedule.csv, summary.json, SVG plots)\n", dir);
    tldr_solve_report_free(&rep);
    return 0;
}

static int cmd_paper(int argc, char **argv)
{
    cmd_args a;
    int rc = parse_args(argc, argv, 0, 0, &a);
    if (rc) return rc;
    tldr_error err = {0};
    if (tldr_app_paper(a.outdir ? a.outdir : "results/paper", stdout, &err) != TLDR_OK) return report(&err);
    return 0;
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
    if (strcmp(cmd, "paper") == 0) return cmd_paper(argc - 2, argv + 2);
    return usage_error("unknown command '%s'", cmd);
}
