#include "app/solve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "app/refine.h"
#include "app/rod_geometry.h"
#include "app/solve_scheduled.h"
#include "app/task.h"
#include "solver/homotopy.h"

tldr_status tldr_task_add_relaxed(tldr_solve_report *rep, int phase, int out, double scale, tldr_error *err)
{
    if (rep->nrelaxed >= TLDR_MAX_RELAXED)
        return tldr_error_set(err, TLDR_ERR_INVALID, "task: more than %d relaxed outputs", TLDR_MAX_RELAXED);
    rep->relaxed[rep->nrelaxed++] = (tldr_relaxed_output){phase, out, scale};
    return TLDR_OK;
}

tldr_status tldr_app_build_task_meshed(const tldr_problem *p, const tldr_phase_mesh *meshes, int nmeshes,
                                       tldr_solve_report *rep, tldr_error *err)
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
        if (p->model == TLDR_MODEL_CONSISTENT && p->contact.sequencing == TLDR_SEQ_SCHEDULED) {
            int entry[TLDR_MAX_SCHEDULE], n = p->contact.schedule_len;
            if (p->contact.schedule_given) memcpy(entry, p->contact.schedule, sizeof entry);
            else st = tldr_schedule_derive(p, entry, &n, err);
            if (st == TLDR_OK) st = tldr_task_roll_scheduled(p, entry, n, rep, err);
        } else if (p->model == TLDR_MODEL_CONSISTENT) st = tldr_task_roll_rods(p, rep, err);
        else if (p->model == TLDR_MODEL_IDEAL_PUSH) st = tldr_task_roll_ideal_push(p, rep, err);
        else st = tldr_task_roll_paper(p, rep, err);
        break;
    default:
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: unknown task", p->source_path);
    }
    if (st != TLDR_OK) return st;
    for (int k = 0; k < nmeshes && k < tldr_ocp_num_phases(rep->ocp); k++)
        if ((st = tldr_ocp_set_mesh(rep->ocp, k, meshes[k].intervals, meshes[k].frac, err)) != TLDR_OK) return st;
    return tldr_ocp_build(rep->ocp, err);
}

tldr_status tldr_app_build_task(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err)
{
    return tldr_app_build_task_meshed(p, NULL, 0, rep, err);
}

tldr_status tldr_app_set_relaxation(void *ctx, double eps, tldr_nlp *nlp, tldr_error *err)
{
    tldr_solve_report *rep = ctx;
    for (int k = 0; k < rep->nrelaxed; k++) {
        const tldr_relaxed_output *ro = &rep->relaxed[k];
        tldr_ocp_phase(rep->ocp, ro->phase)->c_hi[ro->output] = eps * ro->scale;
    }
    return tldr_ocp_nlp(rep->ocp, nlp, err);
}


/* Rod tips over the step top are not contacts of the model (its gaps are to the lower ground): a schedule that puts
 * a tip inside the step could not be executed. Sampled like the between-points check; a warning, with the numbers. */
static tldr_status check_step(tldr_solve_report *rep, tldr_error *err)
{
    tldr_step_intrusion si;
    tldr_status st = tldr_rod_step_intrusion(rep, 10, &si, err);
    if (st != TLDR_OK) return st;
    rep->step_intrusion_m = si.depth_m;
    rep->step_intrusion_rod = si.rod;
    rep->step_intrusion_t_s = si.t_s;
    if (si.depth_m > 1e-6) {
        size_t n = strlen(rep->warnings);
        snprintf(rep->warnings + n, sizeof rep->warnings - n,
                 "%srod %d's tip goes %.3g mm into the step at t = %.4g s: the model has no contact with the step's "
                 "top or face, so this schedule cannot be executed as planned",
                 n ? "; " : "", si.rod, 1e3 * si.depth_m, si.t_s);
    }
    return TLDR_OK;
}

void tldr_app_solver_settings(const tldr_problem *p, const tldr_solve_options *opt, tldr_solver_settings *ss)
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

/* Scheduled contact mode, or the implicit one warm-started from it (app/solve_scheduled.h). The warm-started
 * implicit solve goes through tldr_app_solve (with warm_start none), which checks and refines it; a purely scheduled
 * solution is checked between the points here. */
static tldr_status solve_scheduled(const tldr_problem *p, const tldr_solve_options *opt, tldr_solve_report *rep,
                                   tldr_error *err)
{
    tldr_scheduled_report sr;
    memset(&sr, 0, sizeof sr);
    tldr_status st = tldr_app_solve_scheduled_report(p, opt, rep, &sr, err);
    if (st == TLDR_OK && p->contact.sequencing == TLDR_SEQ_SCHEDULED) { /* check and refine as tldr_app_solve does */
        tldr_solver_settings ss;
        tldr_app_solver_settings(p, opt, &ss);
        tldr_duals none;
        memset(&none, 0, sizeof none);
        st = tldr_app_refine_mesh(p, &ss, &none, rep, err);
        tldr_duals_free(&none);
    }
    rep->has_sched = 1;
    rep->sched = sr;
    return st;
}

tldr_status tldr_app_solve(const tldr_problem *p, const tldr_solve_options *opt, tldr_solve_report *rep,
                           tldr_error *err)
{
    if (p->task.type == TLDR_TASK_ROLL && p->model == TLDR_MODEL_CONSISTENT &&
        (p->contact.sequencing == TLDR_SEQ_SCHEDULED || p->contact.warm_start == TLDR_WARM_SCHEDULED))
        return solve_scheduled(p, opt, rep, err);
    tldr_status st = tldr_app_build_task(p, rep, err);
    if (st != TLDR_OK) return st;
    tldr_nlp nlp;
    if (rep->nsteps) st = tldr_app_set_relaxation(rep, rep->eps[0], &nlp, err);
    else st = tldr_ocp_nlp(rep->ocp, &nlp, err);
    if (st != TLDR_OK) return st;
    rep->n_variables = nlp.n;
    rep->n_constraints = nlp.m;
    double *x = malloc(sizeof(double) * (size_t)(3 * nlp.n + nlp.m));
    if (!x) return tldr_error_set(err, TLDR_ERR_NOMEM, "solve: out of memory for %d variables", nlp.n);
    double *zl = x + nlp.n, *zu = zl + nlp.n, *lam = zu + nlp.n; /* the final multipliers, for mesh refinement */
    if (opt && opt->initial_guess) st = tldr_ocp_guess_from(rep->ocp, opt->initial_guess, x, err);
    else st = tldr_ocp_initial_guess(rep->ocp, x, err);
    if (st != TLDR_OK) { free(x); return st; }

    tldr_solver_settings ss;
    tldr_app_solver_settings(p, opt, &ss);
    if (rep->nsteps) {
        tldr_homotopy_result hr;
        st = tldr_solver_homotopy_duals(rep->eps, rep->nsteps, tldr_app_set_relaxation, rep, &ss, x, lam, zl, zu, &hr, err);
        rep->solver = hr.last;
        rep->solver.iterations = hr.total_iterations;
        rep->solver.solve_seconds = hr.total_seconds;
        for (int k = 0; k < rep->nsteps; k++) rep->step_iterations[k] = hr.iterations[k];
    } else {
        st = tldr_solver_solve(&nlp, &ss, x, lam, zl, zu, &rep->solver, err);
    }
    if (st == TLDR_OK) {
        st = tldr_ocp_extract(rep->ocp, x, &rep->solution, err);
        rep->solved = st == TLDR_OK;
        tldr_duals duals;
        memset(&duals, 0, sizeof duals);
        if (st == TLDR_OK) st = tldr_ocp_duals_extract(rep->ocp, lam, zl, zu, &duals, err);
        if (st == TLDR_OK) st = tldr_app_refine_mesh(p, &ss, &duals, rep, err);
        tldr_duals_free(&duals);
        if (st == TLDR_OK) st = check_step(rep, err);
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
    tldr_model_destroy(&rep->model);   /* may wrap guarded, which wraps physics: outermost first */
    tldr_model_destroy(&rep->guarded);
    tldr_model_destroy(&rep->physics);
    tldr_model_destroy(&rep->jump);
    tldr_model_destroy(&rep->model_b);
    tldr_model_destroy(&rep->guarded_b);
    tldr_model_destroy(&rep->physics_b);
    memset(rep, 0, sizeof *rep);
}
