/* Ipopt 3.11 C-interface glue. Knows only tldr_nlp; see solver.h. */
#include "solver/solver.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <IpStdCInterface.h>
#include <stdint.h>
#include <scotch/scotch.h> /* after stdio.h and stdint.h, which it uses */

#define IPOPT_INF 1e19

typedef struct solve_ctx {
    const tldr_nlp *nlp;
    const tldr_solver_settings *settings;
    tldr_error cb_err;  /* first error raised inside a callback */
    int cb_failed;
    int iterations;
    double inf_pr, inf_du;
    tldr_solver_timing timing;
    tldr_status stopped; /* the monitor's code when it stopped the solve */
    tldr_error stop_err;
} solve_ctx;

static double cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Accumulates one callback's CPU time and count (per callback kind). */
static void charge(double t0, double *seconds, int *count)
{
    *seconds += cpu_seconds() - t0;
    (*count)++;
}

void tldr_solver_timing_add(tldr_solver_timing *a, const tldr_solver_timing *b)
{
    a->solve_cpu_s += b->solve_cpu_s;
    a->callbacks_cpu_s += b->callbacks_cpu_s;
    a->f_cpu_s += b->f_cpu_s;
    a->grad_f_cpu_s += b->grad_f_cpu_s;
    a->g_cpu_s += b->g_cpu_s;
    a->jac_g_cpu_s += b->jac_g_cpu_s;
    a->hess_cpu_s += b->hess_cpu_s;
    a->f_evals += b->f_evals;
    a->grad_f_evals += b->grad_f_evals;
    a->g_evals += b->g_evals;
    a->jac_g_evals += b->jac_g_evals;
    a->hess_evals += b->hess_evals;
}

void tldr_solver_settings_default(tldr_solver_settings *s)
{
    memset(s, 0, sizeof *s);
    s->tol = 1e-9;
    s->acceptable_tol = 1e-6;
    s->max_iter = 3000;
    s->max_cpu_time_s = 600.0;
    s->print_level = 0;
    s->derivative_test_tol = 1e-5;
    s->warm_mu_init = 1e-4;
    s->mumps_pivot_order = 3;
    s->mumps_mem_percent = 100;
    s->mumps_permuting_scaling = 0;
    s->mumps_scaling = 8;
}

const char *tldr_solver_ipopt_message(int st)
{
    switch (st) {
    case Solve_Succeeded: return "optimal solution found";
    case Solved_To_Acceptable_Level: return "solved to the acceptable tolerance only";
    case Infeasible_Problem_Detected: return "the constraints are locally infeasible";
    case Search_Direction_Becomes_Too_Small: return "search direction became too small (check scaling and feasibility)";
    case Diverging_Iterates: return "iterates diverged (an unbounded variable grows without limit)";
    case User_Requested_Stop: return "stopped by a callback (an evaluation failed, or the monitor stopped it)";
    case Feasible_Point_Found: return "a feasible point was found (square problem)";
    case Maximum_Iterations_Exceeded: return "maximum number of iterations exceeded";
    case Restoration_Failed: return "restoration phase failed (the problem may be infeasible)";
    case Error_In_Step_Computation: return "error in the step computation (singular KKT matrix?)";
    case Maximum_CpuTime_Exceeded: return "maximum CPU time exceeded";
    case Not_Enough_Degrees_Of_Freedom: return "not enough degrees of freedom (more equalities than variables)";
    case Invalid_Problem_Definition: return "invalid problem definition";
    case Invalid_Option: return "invalid Ipopt option";
    case Invalid_Number_Detected: return "NaN or Inf in a function or derivative evaluation";
    case Unrecoverable_Exception: return "unrecoverable exception inside Ipopt";
    case NonIpopt_Exception_Thrown: return "non-Ipopt exception (out of memory in MUMPS?)";
    case Insufficient_Memory: return "insufficient memory";
    case Internal_Error: return "internal Ipopt error";
    }
    return "unknown Ipopt status";
}

static void note_cb_error(solve_ctx *c, const tldr_error *e)
{
    if (!c->cb_failed) {
        c->cb_err = *e;
        c->cb_failed = 1;
    }
}

static Bool cb_f(Index n, Number *x, Bool new_x, Number *obj, UserDataPtr ud)
{
    (void)n;
    solve_ctx *c = ud;
    tldr_error e;
    const double t0 = cpu_seconds();
    const tldr_status st = c->nlp->ops->eval_f(c->nlp->ctx, x, new_x, obj, &e);
    charge(t0, &c->timing.f_cpu_s, &c->timing.f_evals);
    if (st != TLDR_OK) { note_cb_error(c, &e); return FALSE; }
    return TRUE;
}

static Bool cb_grad_f(Index n, Number *x, Bool new_x, Number *grad, UserDataPtr ud)
{
    (void)n;
    solve_ctx *c = ud;
    tldr_error e;
    const double t0 = cpu_seconds();
    const tldr_status st = c->nlp->ops->eval_grad_f(c->nlp->ctx, x, new_x, grad, &e);
    charge(t0, &c->timing.grad_f_cpu_s, &c->timing.grad_f_evals);
    if (st != TLDR_OK) { note_cb_error(c, &e); return FALSE; }
    return TRUE;
}

static Bool cb_g(Index n, Number *x, Bool new_x, Index m, Number *g, UserDataPtr ud)
{
    (void)n;
    solve_ctx *c = ud;
    if (m == 0) return TRUE;
    tldr_error e;
    const double t0 = cpu_seconds();
    const tldr_status st = c->nlp->ops->eval_g(c->nlp->ctx, x, new_x, g, &e);
    charge(t0, &c->timing.g_cpu_s, &c->timing.g_evals);
    if (st != TLDR_OK) { note_cb_error(c, &e); return FALSE; }
    return TRUE;
}

static Bool cb_jac_g(Index n, Number *x, Bool new_x, Index m, Index nele, Index *row, Index *col, Number *values,
                     UserDataPtr ud)
{
    (void)n; (void)m;
    solve_ctx *c = ud;
    if (!values) {
        if (nele > 0) { /* an NLP without constraints may leave its Jacobian arrays NULL */
            memcpy(row, c->nlp->jac_row, (size_t)nele * sizeof *row);
            memcpy(col, c->nlp->jac_col, (size_t)nele * sizeof *col);
        }
        return TRUE;
    }
    if (nele == 0) return TRUE;
    tldr_error e;
    const double t0 = cpu_seconds();
    const tldr_status st = c->nlp->ops->eval_jac_g(c->nlp->ctx, x, new_x, values, &e);
    charge(t0, &c->timing.jac_g_cpu_s, &c->timing.jac_g_evals);
    if (st != TLDR_OK) { note_cb_error(c, &e); return FALSE; }
    return TRUE;
}

static Bool cb_h(Index n, Number *x, Bool new_x, Number sigma, Index m, Number *lambda, Bool new_lambda, Index nele,
                 Index *row, Index *col, Number *values, UserDataPtr ud)
{
    (void)n; (void)m;
    solve_ctx *c = ud;
    if (!values) {
        if (nele > 0) {
            memcpy(row, c->nlp->hess_row, (size_t)nele * sizeof *row);
            memcpy(col, c->nlp->hess_col, (size_t)nele * sizeof *col);
        }
        return TRUE;
    }
    tldr_error e;
    const double t0 = cpu_seconds();
    const tldr_status st = c->nlp->ops->eval_h(c->nlp->ctx, x, new_x, sigma, lambda, new_lambda, values, &e);
    charge(t0, &c->timing.hess_cpu_s, &c->timing.hess_evals);
    if (st != TLDR_OK) {
        note_cb_error(c, &e);
        return FALSE;
    }
    return TRUE;
}

static Bool cb_iter(Index alg_mod, Index iter, Number obj, Number inf_pr, Number inf_du, Number mu, Number d_norm,
                    Number reg, Number alpha_du, Number alpha_pr, Index ls, UserDataPtr ud)
{
    (void)d_norm; (void)reg; (void)alpha_du; (void)ls;
    solve_ctx *c = ud;
    c->iterations = iter;
    c->inf_pr = inf_pr;
    c->inf_du = inf_du;
    if (c->settings->progress)
        fprintf(c->settings->progress, "iter %4d%s  objective %+.8e  inf_pr %.2e  inf_du %.2e  mu %.1e  step %.2e\n",
                iter, alg_mod ? "r" : " ", obj, inf_pr, inf_du, mu, alpha_pr);
    if (c->settings->monitor) {
        const tldr_solver_iterate it = {c->settings->stage ? c->settings->stage : "", iter, alg_mod != 0, obj,
                                        inf_pr, inf_du, mu};
        const tldr_status st = c->settings->monitor(c->settings->monitor_ctx, &it, &c->stop_err);
        if (st != TLDR_OK) {
            c->stopped = st;
            return FALSE;
        }
    }
    return TRUE;
}

static double to_ipopt_bound(double b)
{
    if (b >= IPOPT_INF || isinf(b)) return b > 0 ? IPOPT_INF : -IPOPT_INF;
    if (b <= -IPOPT_INF) return -IPOPT_INF;
    return b;
}

/* The extra options (solver.ipopt), after the tool's own so that they win; *refused: the first one Ipopt refused. */
static int set_extra_options(IpoptProblem p, const tldr_solver_settings *s, const char **refused)
{
    for (int k = 0; k < s->n_ipopt_options; k++) {
        const tldr_ipopt_option *o = &s->ipopt_options[k];
        int ok = 0;
        if (tldr_solver_option_reserved(o->name)) ok = 0;
        else if (o->kind == TLDR_IPOPT_STRING) ok = AddIpoptStrOption(p, (char *)o->name, (char *)o->text);
        else if (o->kind == TLDR_IPOPT_INTEGER) ok = AddIpoptIntOption(p, (char *)o->name, (Index)o->integer);
        else ok = AddIpoptNumOption(p, (char *)o->name, o->number);
        if (!ok) {
            *refused = o->name;
            return 0;
        }
    }
    return 1;
}

/* Options that must hold for reproducible results, whatever the user's environment says. */
static int set_options(IpoptProblem p, const tldr_solver_settings *s, int has_scaling, const char *deriv_file)
{
    int ok = 1;
    ok &= AddIpoptStrOption(p, "option_file_name", ""); /* an ipopt.opt in the cwd must not change results */
    ok &= AddIpoptStrOption(p, "sb", "yes");
    ok &= AddIpoptStrOption(p, "linear_solver", "mumps");
    ok &= AddIpoptIntOption(p, "mumps_pivot_order", s->mumps_pivot_order);
    ok &= AddIpoptIntOption(p, "mumps_mem_percent", s->mumps_mem_percent);
    ok &= AddIpoptIntOption(p, "mumps_permuting_scaling", s->mumps_permuting_scaling);
    ok &= AddIpoptIntOption(p, "mumps_scaling", s->mumps_scaling);
    ok &= AddIpoptNumOption(p, "tol", s->tol);
    ok &= AddIpoptNumOption(p, "acceptable_tol", s->acceptable_tol);
    ok &= AddIpoptIntOption(p, "max_iter", s->max_iter);
    ok &= AddIpoptNumOption(p, "max_cpu_time", s->max_cpu_time_s);
    ok &= AddIpoptIntOption(p, "print_level", s->print_level);
    ok &= AddIpoptStrOption(p, "hessian_approximation", s->limited_memory ? "limited-memory" : "exact");
    ok &= AddIpoptStrOption(p, "nlp_scaling_method", has_scaling ? "user-scaling" : "none");
    if (s->warm_start) {
        ok &= AddIpoptStrOption(p, "warm_start_init_point", "yes");
        ok &= AddIpoptNumOption(p, "warm_start_bound_push", 1e-9);
        ok &= AddIpoptNumOption(p, "warm_start_mult_bound_push", 1e-9);
        ok &= AddIpoptNumOption(p, "mu_init", s->warm_mu_init);
    } else if (s->mu_init > 0) {
        ok &= AddIpoptNumOption(p, "mu_init", s->mu_init);
    }
    if (deriv_file) {
        ok &= AddIpoptStrOption(p, "derivative_test", s->limited_memory ? "first-order" : "second-order");
        ok &= AddIpoptNumOption(p, "derivative_test_tol", s->derivative_test_tol);
        ok &= AddIpoptNumOption(p, "derivative_test_perturbation", 1e-7);
        ok &= OpenIpoptOutputFile(p, (char *)deriv_file, 5);
    }
    return ok;
}

/* Counts the errors the derivative checker wrote to its output file. */
static tldr_status count_derivative_errors(const char *path, int *errors, tldr_error *err)
{
    FILE *fp = fopen(path, "r");
    if (!fp) return tldr_error_set(err, TLDR_ERR_IO, "derivative test: cannot read Ipopt output %s", path);
    char line[1024];
    int found = 0;
    *errors = 0;
    while (fgets(line, sizeof line, fp)) {
        int k;
        if (strstr(line, "No errors detected by derivative checker")) { found = 1; *errors = 0; }
        else if (sscanf(line, "Derivative checker detected %d error", &k) == 1) { found = 1; *errors = k; }
    }
    fclose(fp);
    if (!found)
        return tldr_error_set(err, TLDR_ERR_IO, "derivative test: Ipopt printed no verdict in %s", path);
    return TLDR_OK;
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static tldr_solver_outcome outcome_of(int st)
{
    switch (st) {
    case Solve_Succeeded: return TLDR_SOLVED;
    case Solved_To_Acceptable_Level: return TLDR_SOLVED_ACCEPTABLE;
    case Infeasible_Problem_Detected: return TLDR_INFEASIBLE;
    case Maximum_Iterations_Exceeded:
    case Maximum_CpuTime_Exceeded: return TLDR_ITERATION_LIMIT;
    default: return TLDR_SOLVER_FAILED;
    }
}

static const char *outcome_name(tldr_solver_outcome o)
{
    static const char *names[] = {"solved", "acceptable", "infeasible", "iteration_limit", "failed"};
    return names[o];
}

tldr_status tldr_solver_solve(const tldr_nlp *nlp, const tldr_solver_settings *s, double *x, double *lambda,
                              double *z_lo, double *z_hi, tldr_solver_result *res, tldr_error *err)
{
    memset(res, 0, sizeof *res);
    res->derivative_test_errors = -1;
    res->outcome = TLDR_SOLVER_FAILED;
    res->status_name = outcome_name(res->outcome);
    if (nlp->n <= 0 || nlp->m < 0 || !nlp->ops)
        return tldr_error_set(err, TLDR_ERR_INVALID, "solver: invalid NLP (n = %d, m = %d)", nlp->n, nlp->m);
    if (!(s->tol > 0) || s->max_iter < 0 || s->print_level < 0 || s->print_level > 12)
        return tldr_error_set(err, TLDR_ERR_INVALID, "solver: invalid settings (tol %g, max_iter %d, print_level %d)",
                              s->tol, s->max_iter, s->print_level);

    const int n = nlp->n, m = nlp->m;
    double *buf = malloc(sizeof(double) * (size_t)(2 * n + 2 * m + 3 * n + m + 1));
    if (!buf) return tldr_error_set(err, TLDR_ERR_NOMEM, "solver: out of memory for %d variables", n);
    double *xl = buf, *xu = xl + n, *gl = xu + n, *gu = gl + m, *zl = gu + m, *zu = zl + n, *xs = zu + n,
           *lam = xs + n;
    for (int i = 0; i < n; i++) { xl[i] = to_ipopt_bound(nlp->x_lo[i]); xu[i] = to_ipopt_bound(nlp->x_hi[i]); }
    for (int i = 0; i < m; i++) { gl[i] = to_ipopt_bound(nlp->g_lo[i]); gu[i] = to_ipopt_bound(nlp->g_hi[i]); }

    IpoptProblem p = CreateIpoptProblem(n, xl, xu, m, gl, gu, nlp->nnz_jac, nlp->nnz_hess, 0, cb_f, cb_g,
                                        cb_grad_f, cb_jac_g, cb_h);
    if (!p) {
        free(buf);
        return tldr_error_set(err, TLDR_ERR_INVALID, "solver: Ipopt rejected the problem (bounds or sizes)");
    }

    int has_scaling = nlp->x_scale || nlp->g_scale || (nlp->obj_scale != 0 && nlp->obj_scale != 1);
    if (has_scaling) {
        double *gs = malloc(sizeof(double) * (size_t)(m + 1));
        if (!gs) {
            FreeIpoptProblem(p);
            free(buf);
            return tldr_error_set(err, TLDR_ERR_NOMEM, "solver: out of memory for %d constraint scales", m);
        }
        for (int i = 0; i < n; i++) xs[i] = nlp->x_scale ? 1.0 / nlp->x_scale[i] : 1.0;
        for (int i = 0; i < m; i++) gs[i] = nlp->g_scale ? 1.0 / nlp->g_scale[i] : 1.0;
        SetIpoptProblemScaling(p, nlp->obj_scale != 0 ? nlp->obj_scale : 1.0, xs, gs);
        free(gs);
    }

    /* Ipopt writes the derivative checker's report to a file it opens by name: create that file first with
     * mkstemp (O_EXCL, a name nobody can predict or plant a symlink at), so Ipopt only ever truncates our own. */
    char deriv_path[4096] = "";
    if (s->derivative_test) {
        const char *tmpdir = getenv("TMPDIR");
        snprintf(deriv_path, sizeof deriv_path, "%s/tldropt-derivtest-XXXXXX", tmpdir && tmpdir[0] ? tmpdir : "/tmp");
        int fd = mkstemp(deriv_path);
        if (fd < 0) {
            FreeIpoptProblem(p);
            free(buf);
            return tldr_error_set(err, TLDR_ERR_IO, "derivative test: cannot create a file for Ipopt's report (%s): %s",
                                  deriv_path, strerror(errno));
        }
        close(fd);
    }
    if (!set_options(p, s, has_scaling, s->derivative_test ? deriv_path : NULL)) {
        if (s->derivative_test) remove(deriv_path);
        FreeIpoptProblem(p);
        free(buf);
        return tldr_error_set(err, TLDR_ERR_INVALID, "solver: an Ipopt option was refused");
    }
    const char *refused = NULL;
    if (!set_extra_options(p, s, &refused)) {
        FreeIpoptProblem(p);
        free(buf);
        return tldr_error_set(err, TLDR_ERR_INPUT,
                              "solver: Ipopt refused option %s (check options with tldr_solver_check_options first)",
                              refused);
    }

    solve_ctx ctx = {.nlp = nlp, .settings = s};
    SetIntermediateCallback(p, cb_iter);
    if (s->warm_start && lambda) memcpy(lam, lambda, sizeof(double) * (size_t)m);
    else memset(lam, 0, sizeof(double) * (size_t)m);
    for (int i = 0; i < n; i++) {
        zl[i] = (s->warm_start && z_lo) ? z_lo[i] : 0.0;
        zu[i] = (s->warm_start && z_hi) ? z_hi[i] : 0.0;
    }

    /* SCOTCH 7 (MUMPS's ordering, mumps_pivot_order 3) reads its thread count from the environment at every
     * ordering and by default orders with one thread per core, whose interleaving changes the ordering from run to
     * run (problems/leverage.yaml: 113 to 197 iterations over four runs of the same binary and file). One thread
     * makes it reproducible, whatever the caller's environment says. Its random generator starts from a fixed seed
     * but runs on from one ordering to the next: reset, a solve does not depend on the solves before it in the
     * process (a homotopy's rungs, a test's second solve: 107 and then 118 iterations without the reset). */
    if (setenv("SCOTCH_PTHREAD_NUMBER", "1", 1) != 0) {
        FreeIpoptProblem(p);
        free(buf);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "solver: cannot set SCOTCH_PTHREAD_NUMBER (%s)", strerror(errno));
    }
    SCOTCH_randomReset();
    double obj = NAN;
    const double t0 = now_seconds(), c0 = cpu_seconds();
    int st = IpoptSolve(p, x, NULL, &obj, lam, zl, zu, &ctx);
    ctx.timing.solve_cpu_s = cpu_seconds() - c0;
    res->solve_seconds = now_seconds() - t0;
    FreeIpoptProblem(p);
    ctx.timing.callbacks_cpu_s = ctx.timing.f_cpu_s + ctx.timing.grad_f_cpu_s + ctx.timing.g_cpu_s +
                                 ctx.timing.jac_g_cpu_s + ctx.timing.hess_cpu_s;
    res->timing = ctx.timing;

    res->ipopt_status = st;
    res->outcome = outcome_of(st);
    res->status_name = outcome_name(res->outcome);
    res->iterations = ctx.iterations;
    res->objective = obj;
    res->inf_pr = ctx.inf_pr;
    res->inf_du = ctx.inf_du;
    if (lambda) memcpy(lambda, lam, sizeof(double) * (size_t)m);
    if (z_lo) memcpy(z_lo, zl, sizeof(double) * (size_t)n);
    if (z_hi) memcpy(z_hi, zu, sizeof(double) * (size_t)n);
    free(buf);

    tldr_status rc = TLDR_OK;
    if (s->derivative_test) {
        rc = count_derivative_errors(deriv_path, &res->derivative_test_errors, err);
        remove(deriv_path);
        if (rc != TLDR_OK) return rc;
    }
    if (res->outcome == TLDR_SOLVED || res->outcome == TLDR_SOLVED_ACCEPTABLE) return TLDR_OK;
    if (ctx.stopped != TLDR_OK)
        return tldr_error_set(err, ctx.stopped, "%s", ctx.stop_err.msg);
    if (ctx.cb_failed)
        return tldr_error_set(err, TLDR_ERR_NOT_CONVERGED, "solver: %s after %d iterations; first evaluation error: %s",
                              tldr_solver_ipopt_message(st), ctx.iterations, ctx.cb_err.msg);
    return tldr_error_set(err, TLDR_ERR_NOT_CONVERGED, "solver: %s after %d iterations (Ipopt status %d)",
                          tldr_solver_ipopt_message(st), ctx.iterations, st);
}
