/* Ipopt options from the problem file (solver.ipopt): which names are the tool's own, and a check of the rest
 * against Ipopt's option list.
 *
 * Ipopt 3.11's C interface has no way to ask for an option's type or range, but its setters answer the question:
 * AddIpopt{Str,Int,Num}Option return false for an unknown name, a value of the wrong type, a number outside the
 * registered range or a string that is not one of the valid settings (checked against 3.11.9). They also print the
 * reason on stdout, whatever print_level says; the check captures that text for the error message and keeps it out
 * of the tool's own output. */
#include "solver/solver.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <IpStdCInterface.h>

typedef struct reserved_option {
    const char *name, *why;
} reserved_option;

/* Set by the solver glue from tldr_solver_settings, or fixed because results must not depend on anything but the
 * problem file. */
static const reserved_option reserved[] = {
    {"tol", "set solver.tol"},
    {"max_iter", "set solver.max_iter"},
    {"print_level", "set solver.print_level"},
    {"max_cpu_time", "set solver.max_cpu_time"},
    {"hessian_approximation", "set solver.hessian"},
    {"derivative_test", "set solver.derivative_test"},
    {"linear_solver", "set solver.linear_solver (only mumps exists in Debian's Ipopt; ma97 would abort the process)"},
    {"option_file_name", "the tool ignores ipopt.opt files so that results depend on the problem file only"},
    {"sb", "the tool keeps Ipopt's banner off (its output must stay machine-readable)"},
    {"nlp_scaling_method", "the transcription supplies the NLP scaling (user-scaling, docs/ocp.md section 5); tol "
                           "is relative to it"},
    {"warm_start_same_structure", "every solve creates a new Ipopt problem, so there is no structure to reuse"},
    {"warm_start_target_mu", "Ipopt 3.11 crashes with a segmentation fault on its first warm re-solve with a "
                             "positive value (its warm-start code assumes dense vectors; measured on "
                             "problems/obstacle.yaml), and the tool keeps Ipopt's default 0"},
};

/* Accepted, but the homotopy and mesh refinement choose them per solve (warm re-solves). */
static const char *const per_solve[] = {"warm_start_init_point", "warm_start_bound_push",
                                        "warm_start_mult_bound_push", "mu_init"};

const char *tldr_solver_option_reserved(const char *name)
{
    for (size_t k = 0; k < sizeof reserved / sizeof reserved[0]; k++)
        if (strcmp(name, reserved[k].name) == 0) return reserved[k].why;
    return NULL;
}

const char *tldr_solver_option_warning(const char *name)
{
    for (size_t k = 0; k < sizeof per_solve / sizeof per_solve[0]; k++)
        if (strcmp(name, per_solve[k]) == 0)
            return "the homotopy and mesh refinement set this option for their warm re-solves; the value given here "
                   "replaces theirs in every solve, cold or warm";
    return NULL;
}

/* Callbacks of the throw-away problem: never called (the problem is not solved). */
static Bool no_f(Index n, Number *x, Bool nx, Number *f, UserDataPtr u)
{
    (void)n; (void)x; (void)nx; (void)u;
    *f = 0;
    return FALSE;
}
static Bool no_g(Index n, Number *x, Bool nx, Index m, Number *g, UserDataPtr u)
{
    (void)n; (void)x; (void)nx; (void)m; (void)g; (void)u;
    return FALSE;
}
static Bool no_grad(Index n, Number *x, Bool nx, Number *g, UserDataPtr u)
{
    (void)n; (void)x; (void)nx; (void)g; (void)u;
    return FALSE;
}
static Bool no_jac(Index n, Number *x, Bool nx, Index m, Index ne, Index *r, Index *c, Number *v, UserDataPtr u)
{
    (void)n; (void)x; (void)nx; (void)m; (void)ne; (void)r; (void)c; (void)v; (void)u;
    return FALSE;
}
static Bool no_h(Index n, Number *x, Bool nx, Number s, Index m, Number *l, Bool nl, Index ne, Index *r, Index *c,
                 Number *v, UserDataPtr u)
{
    (void)n; (void)x; (void)nx; (void)s; (void)m; (void)l; (void)nl; (void)ne; (void)r; (void)c; (void)v; (void)u;
    return FALSE;
}

/* Sends stdout to a temporary file while Ipopt speaks (fd 1 itself: Ipopt's journal holds its own FILE *stdout). */
typedef struct stdout_capture {
    FILE *tmp;
    int saved_fd;
} stdout_capture;

static void capture_begin(stdout_capture *c)
{
    fflush(stdout);
    c->tmp = tmpfile();
    c->saved_fd = c->tmp ? dup(STDOUT_FILENO) : -1;
    if (c->saved_fd >= 0 && dup2(fileno(c->tmp), STDOUT_FILENO) < 0) {
        close(c->saved_fd);
        c->saved_fd = -1;
    }
}

/* Restores stdout and copies what was written (whitespace runs collapsed, Ipopt's "###" lines dropped) to text. */
static void capture_end(stdout_capture *c, char *text, size_t size)
{
    text[0] = '\0';
    fflush(stdout);
    if (c->saved_fd >= 0) {
        dup2(c->saved_fd, STDOUT_FILENO);
        close(c->saved_fd);
    }
    if (!c->tmp) return;
    rewind(c->tmp);
    char line[512];
    size_t n = 0;
    while (fgets(line, sizeof line, c->tmp) && n + 1 < size) {
        if (strncmp(line, "###", 3) == 0) continue;
        for (char *s = line; *s && n + 1 < size; s++) {
            int space = *s == ' ' || *s == '\t' || *s == '\n' || *s == '\r';
            if (space && (n == 0 || text[n - 1] == ' ')) continue;
            text[n++] = space ? ' ' : *s;
        }
    }
    while (n > 0 && text[n - 1] == ' ') n--;
    text[n] = '\0';
    fclose(c->tmp);
}

static const char *kind_name(tldr_ipopt_kind k)
{
    return k == TLDR_IPOPT_STRING ? "string" : k == TLDR_IPOPT_INTEGER ? "integer" : "number";
}

/* Sets one option on p with Ipopt's reply in said. An integer refused because the option is a number option
 * ("... of type Number, not of type Integer") is set as a number instead: Ipopt's number options accept 1. */
static int try_set(IpoptProblem p, tldr_ipopt_option *o, char *said, size_t size)
{
    stdout_capture cap;
    capture_begin(&cap);
    int ok = 0;
    switch (o->kind) {
    case TLDR_IPOPT_STRING: ok = AddIpoptStrOption(p, (char *)o->name, (char *)o->text); break;
    case TLDR_IPOPT_NUMBER: ok = AddIpoptNumOption(p, (char *)o->name, o->number); break;
    case TLDR_IPOPT_INTEGER: ok = AddIpoptIntOption(p, (char *)o->name, (Index)o->integer); break;
    }
    capture_end(&cap, said, size);
    if (ok || o->kind != TLDR_IPOPT_INTEGER || !strstr(said, "not of type Integer")) return ok;
    capture_begin(&cap);
    ok = AddIpoptNumOption(p, (char *)o->name, (double)o->integer);
    capture_end(&cap, said, size);
    if (ok) {
        o->kind = TLDR_IPOPT_NUMBER;
        o->number = (double)o->integer;
    }
    return ok;
}

static void value_text(const tldr_ipopt_option *o, char *buf, size_t size)
{
    if (o->kind == TLDR_IPOPT_STRING) snprintf(buf, size, "\"%s\"", o->text ? o->text : "");
    else if (o->kind == TLDR_IPOPT_INTEGER) snprintf(buf, size, "%ld", o->integer);
    else snprintf(buf, size, "%.15g", o->number);
}

tldr_status tldr_solver_check_options(tldr_ipopt_option *opts, int nopts, int *failed, tldr_error *err)
{
    if (failed) *failed = -1;
    if (nopts <= 0) return TLDR_OK;
    for (int k = 0; k < nopts; k++) { /* refusals that need no Ipopt */
        tldr_ipopt_option *o = &opts[k];
        const char *why = o->name ? tldr_solver_option_reserved(o->name) : "no name";
        char v[64];
        value_text(o, v, sizeof v);
        if (!why && o->kind == TLDR_IPOPT_NUMBER && !isfinite(o->number)) why = "the value must be a finite number";
        if (!why && o->kind == TLDR_IPOPT_INTEGER && (o->integer < INT_MIN || o->integer > INT_MAX))
            why = "the integer does not fit Ipopt's Index (int)";
        if (!why && o->kind == TLDR_IPOPT_STRING && !o->text) why = "no value";
        if (why) {
            if (failed) *failed = k;
            return tldr_error_set(err, TLDR_ERR_INPUT, "Ipopt option %s = %s is not accepted here: %s",
                                  o->name ? o->name : "(null)", v, why);
        }
    }
    Number lo = 0, hi = 1;
    IpoptProblem p = CreateIpoptProblem(1, &lo, &hi, 0, NULL, NULL, 0, 0, 0, no_f, no_g, no_grad, no_jac, no_h);
    if (!p) return tldr_error_set(err, TLDR_ERR_NOMEM, "solver: cannot create an Ipopt problem to check options");
    tldr_status st = TLDR_OK;
    for (int k = 0; k < nopts && st == TLDR_OK; k++) {
        tldr_ipopt_option *o = &opts[k];
        const tldr_ipopt_kind given = o->kind;
        char said[600];
        if (!try_set(p, o, said, sizeof said)) {
            char v[64];
            value_text(o, v, sizeof v);
            if (failed) *failed = k;
            st = tldr_error_set(err, TLDR_ERR_INPUT, "Ipopt refused option %s = %s (given as %s): %s", o->name, v,
                                kind_name(given), said[0] ? said : "no reason given");
        }
    }
    FreeIpoptProblem(p);
    return st;
}
