#include "app/solve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/ideal_push.h"

/* Task `roll` with the ideal pusher: from rest at x = 0 to rest at x = distance, |F| <= max_force. */
static tldr_status build_roll_ideal_push(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err)
{
    tldr_ideal_push_params mp = {p->robot.radius_m, p->robot.mass_kg, p->robot.inertia_kgm2};
    tldr_status st = tldr_ideal_push_create(&rep->model, &mp, err);
    if (st != TLDR_OK) return st;

    tldr_ocp_settings os;
    tldr_ocp_settings_default(&os);
    os.transcription = p->transcription.method == TLDR_TRANS_HERMITE_SIMPSON ? TLDR_HERMITE_SIMPSON : TLDR_TRAPEZOID;
    if ((st = tldr_ocp_create(&rep->ocp, &os, err)) != TLDR_OK) return st;
    tldr_phase *ph;
    if ((st = tldr_ocp_add_phase(rep->ocp, &rep->model, p->transcription.intervals, &ph, err)) != TLDR_OK) return st;

    const double D = p->task.distance_m, F = p->limits.max_force_N;
    ph->x0_lo[0] = ph->x0_hi[0] = 0.0; /* x [m] */
    ph->x0_lo[1] = ph->x0_hi[1] = 0.0; /* v [m/s] */
    ph->xf_lo[0] = ph->xf_hi[0] = D;
    ph->xf_lo[1] = ph->xf_hi[1] = 0.0;
    ph->u_lo[0] = -F;
    ph->u_hi[0] = F;
    if (p->objective == TLDR_OBJ_MIN_TIME) {
        ph->mayer_duration = 1.0;
        ph->duration_lo_s = 0.0;
        ph->duration_hi_s = p->horizon_s;
    } else {
        ph->duration_lo_s = ph->duration_hi_s = p->horizon_s;
        ph->lag_quad[rep->model.nx + 0] = 1.0; /* integral of F^2 [N^2 s] */
    }
    return TLDR_OK;
}

tldr_status tldr_app_build_task(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err)
{
    memset(rep, 0, sizeof *rep);
    tldr_status st;
    switch (p->task.type) {
    case TLDR_TASK_ROLL:
        if (p->model != TLDR_MODEL_IDEAL_PUSH)
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s: model '%s' is not available for task roll",
                                  p->source_path, tldr_model_kind_name(p->model));
        st = build_roll_ideal_push(p, rep, err);
        break;
    default:
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: unknown task", p->source_path);
    }
    if (st != TLDR_OK) return st;
    return tldr_ocp_build(rep->ocp, err);
}

tldr_status tldr_app_solve(const tldr_problem *p, const tldr_solve_options *opt, tldr_solve_report *rep,
                           tldr_error *err)
{
    tldr_status st = tldr_app_build_task(p, rep, err);
    if (st != TLDR_OK) return st;
    tldr_nlp nlp;
    if ((st = tldr_ocp_nlp(rep->ocp, &nlp, err)) != TLDR_OK) return st;
    rep->n_variables = nlp.n;
    rep->n_constraints = nlp.m;
    double *x = malloc(sizeof(double) * (size_t)nlp.n);
    if (!x) return tldr_error_set(err, TLDR_ERR_NOMEM, "solve: out of memory for %d variables", nlp.n);
    if ((st = tldr_ocp_initial_guess(rep->ocp, x, err)) != TLDR_OK) { free(x); return st; }

    tldr_solver_settings ss;
    tldr_solver_settings_default(&ss);
    ss.tol = p->solver.tol;
    ss.max_iter = p->solver.max_iter;
    ss.print_level = p->solver.print_level;
    ss.max_cpu_time_s = p->solver.max_cpu_time_s;
    ss.limited_memory = p->solver.hessian == TLDR_HESS_LIMITED_MEMORY;
    ss.derivative_test = p->solver.derivative_test;
    ss.progress = opt ? opt->progress : NULL;

    st = tldr_solver_solve(&nlp, &ss, x, NULL, NULL, NULL, &rep->solver, err);
    if (st == TLDR_OK) {
        st = tldr_ocp_extract(rep->ocp, x, &rep->solution, err);
        rep->solved = st == TLDR_OK;
    }
    free(x);
    return st;
}

void tldr_solve_report_free(tldr_solve_report *rep)
{
    if (!rep) return;
    tldr_solution_free(&rep->solution);
    tldr_ocp_free(rep->ocp);
    tldr_model_destroy(&rep->model);
    memset(rep, 0, sizeof *rep);
}
