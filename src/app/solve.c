#include "app/solve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "app/task.h"
#include "solver/homotopy.h"

tldr_status tldr_task_add_relaxed(tldr_solve_report *rep, int phase, int out, double scale, tldr_error *err)
{
    if (rep->nrelaxed >= TLDR_MAX_RELAXED)
        return tldr_error_set(err, TLDR_ERR_INVALID, "task: more than %d relaxed outputs", TLDR_MAX_RELAXED);
    rep->relaxed[rep->nrelaxed++] = (tldr_relaxed_output){phase, out, scale};
    return TLDR_OK;
}

tldr_status tldr_app_build_task(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err)
{
    memset(rep, 0, sizeof *rep);
    tldr_ocp_settings os;
    tldr_ocp_settings_default(&os);
    os.transcription = p->transcription.method == TLDR_TRANS_HERMITE_SIMPSON ? TLDR_HERMITE_SIMPSON : TLDR_TRAPEZOID;
    tldr_status st = tldr_ocp_create(&rep->ocp, &os, err);
    if (st != TLDR_OK) return st;
    switch (p->task.type) {
    case TLDR_TASK_CLIMB: st = tldr_task_climb(p, rep, err); break;
    case TLDR_TASK_ROLL:
        if (p->model == TLDR_MODEL_CONSISTENT) st = tldr_task_roll_rods(p, rep, err);
        else if (p->model == TLDR_MODEL_IDEAL_PUSH) st = tldr_task_roll_ideal_push(p, rep, err);
        else st = tldr_task_roll_paper(p, rep, err);
        break;
    default:
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: unknown task", p->source_path);
    }
    if (st != TLDR_OK) return st;
    return tldr_ocp_build(rep->ocp, err);
}

/* Homotopy step: the relaxed outputs' upper bounds become eps * scale. */
static tldr_status set_relaxation(void *ctx, double eps, tldr_nlp *nlp, tldr_error *err)
{
    tldr_solve_report *rep = ctx;
    for (int k = 0; k < rep->nrelaxed; k++) {
        const tldr_relaxed_output *ro = &rep->relaxed[k];
        tldr_ocp_phase(rep->ocp, ro->phase)->c_hi[ro->output] = eps * ro->scale;
    }
    return tldr_ocp_nlp(rep->ocp, nlp, err);
}

static void solver_settings_of(const tldr_problem *p, const tldr_solve_options *opt, tldr_solver_settings *ss)
{
    tldr_solver_settings_default(ss);
    ss->tol = p->solver.tol;
    ss->max_iter = p->solver.max_iter;
    ss->print_level = p->solver.print_level;
    ss->max_cpu_time_s = p->solver.max_cpu_time_s;
    ss->limited_memory = p->solver.hessian == TLDR_HESS_LIMITED_MEMORY;
    ss->derivative_test = p->solver.derivative_test;
    ss->progress = opt ? opt->progress : NULL;
}

tldr_status tldr_app_solve(const tldr_problem *p, const tldr_solve_options *opt, tldr_solve_report *rep,
                           tldr_error *err)
{
    tldr_status st = tldr_app_build_task(p, rep, err);
    if (st != TLDR_OK) return st;
    tldr_nlp nlp;
    if (rep->nsteps) st = set_relaxation(rep, rep->eps[0], &nlp, err);
    else st = tldr_ocp_nlp(rep->ocp, &nlp, err);
    if (st != TLDR_OK) return st;
    rep->n_variables = nlp.n;
    rep->n_constraints = nlp.m;
    double *x = malloc(sizeof(double) * (size_t)nlp.n);
    if (!x) return tldr_error_set(err, TLDR_ERR_NOMEM, "solve: out of memory for %d variables", nlp.n);
    if ((st = tldr_ocp_initial_guess(rep->ocp, x, err)) != TLDR_OK) { free(x); return st; }

    tldr_solver_settings ss;
    solver_settings_of(p, opt, &ss);
    if (rep->nsteps) {
        tldr_homotopy_result hr;
        st = tldr_solver_homotopy(rep->eps, rep->nsteps, set_relaxation, rep, &ss, x, &hr, err);
        rep->solver = hr.last;
        rep->solver.iterations = hr.total_iterations;
        rep->solver.solve_seconds = hr.total_seconds;
        for (int k = 0; k < rep->nsteps; k++) rep->step_iterations[k] = hr.iterations[k];
    } else {
        st = tldr_solver_solve(&nlp, &ss, x, NULL, NULL, NULL, &rep->solver, err);
    }
    if (st == TLDR_OK) {
        st = tldr_ocp_extract(rep->ocp, x, &rep->solution, err);
        rep->solved = st == TLDR_OK;
    } else if (st == TLDR_ERR_NOT_CONVERGED && p->task.type == TLDR_TASK_CLIMB) {
        tldr_task_climb_hint(p, err);
    }
    free(x);
    return st;
}

void tldr_solve_report_free(tldr_solve_report *rep)
{
    if (!rep) return;
    tldr_solution_free(&rep->solution);
    tldr_ocp_free(rep->ocp);
    tldr_model_destroy(&rep->model);   /* may wrap physics: free the wrapper first */
    tldr_model_destroy(&rep->physics);
    tldr_model_destroy(&rep->jump);
    tldr_model_destroy(&rep->model_b);
    tldr_model_destroy(&rep->physics_b);
    memset(rep, 0, sizeof *rep);
}
