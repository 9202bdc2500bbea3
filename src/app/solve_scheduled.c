/* Scheduled contact mode: build + solve, and the warm start of the contact-implicit solve (solve_scheduled.h). */
#include "app/solve_scheduled.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "solver/solver.h"

/* The schedule: the file's, or derived from the geometry. */
static tldr_status schedule_of(const tldr_problem *p, tldr_scheduled_report *sr, tldr_error *err)
{
    sr->derived = !p->contact.schedule_given;
    if (!sr->derived) {
        sr->nentries = p->contact.schedule_len;
        memcpy(sr->entry, p->contact.schedule, sizeof(int) * (size_t)sr->nentries);
        return TLDR_OK;
    }
    return tldr_schedule_derive(p, sr->entry, &sr->nentries, err);
}

/* (a): the scheduled OCP, built and solved into rep. */
static tldr_status solve_scheduled(const tldr_problem *p, const tldr_solve_options *opt, tldr_solve_report *rep,
                                   tldr_scheduled_report *sr, tldr_error *err)
{
    memset(rep, 0, sizeof *rep);
    tldr_status st = schedule_of(p, sr, err);
    if (st != TLDR_OK) return st;
    tldr_ocp_settings os;
    tldr_ocp_settings_default(&os);
    os.transcription = p->transcription.method == TLDR_TRANS_HERMITE_SIMPSON ? TLDR_HERMITE_SIMPSON : TLDR_TRAPEZOID;
    if ((st = tldr_ocp_create(&rep->ocp, &os, err)) != TLDR_OK) return st;
    if ((st = tldr_task_roll_scheduled(p, sr->entry, sr->nentries, rep, err)) != TLDR_OK) return st;
    if ((st = tldr_ocp_build(rep->ocp, err)) != TLDR_OK) return st;
    tldr_nlp nlp;
    if ((st = tldr_ocp_nlp(rep->ocp, &nlp, err)) != TLDR_OK) return st;
    rep->n_variables = nlp.n;
    rep->n_constraints = nlp.m;
    double *x = malloc(sizeof(double) * (size_t)nlp.n);
    if (!x) return tldr_error_set(err, TLDR_ERR_NOMEM, "scheduled solve: out of memory for %d variables", nlp.n);
    st = tldr_ocp_initial_guess(rep->ocp, x, err);
    tldr_solver_settings ss;
    tldr_app_solver_settings(p, opt, &ss);
    if (st == TLDR_OK) st = tldr_solver_solve(&nlp, &ss, x, NULL, NULL, NULL, &rep->solver, err);
    if (st == TLDR_OK) {
        st = tldr_ocp_extract(rep->ocp, x, &rep->solution, err);
        rep->solved = st == TLDR_OK;
    }
    free(x);
    sr->solved = rep->solved;
    sr->iterations = rep->solver.iterations;
    sr->solve_seconds = rep->solver.solve_seconds;
    if (rep->solved) {
        sr->objective = rep->solution.objective;
        sr->final_time_s = rep->solution.final_time_s;
        for (int j = 0; j < rep->solution.nphases && j < TLDR_MAX_SCHEDULE; j++)
            sr->phase_duration_s[j] = rep->solution.phases[j].duration_s;
    } else if (st != TLDR_OK) {
        tldr_error_prefix(err, "scheduled solve (%d phases): ", sr->nentries);
    }
    return st;
}

/* A view of a scheduled solution without its clock state (the last state, task_roll_scheduled.c), for the
 * implicit solve's guess, which needs the same states: x and xdot copied without the last column, everything else
 * borrowed. Free with view_free. */
static tldr_status view_without_clock(const tldr_solution *src, tldr_solution *dst, tldr_error *err)
{
    *dst = *src;
    dst->phases = calloc((size_t)src->nphases, sizeof *dst->phases);
    if (!dst->phases) return tldr_error_set(err, TLDR_ERR_NOMEM, "warm start: out of memory");
    for (int j = 0; j < src->nphases; j++) {
        const tldr_phase_solution *a = &src->phases[j];
        tldr_phase_solution *b = &dst->phases[j];
        *b = *a;
        b->nx = a->nx - 1;
        b->x = malloc(sizeof(double) * (size_t)a->npoints * (size_t)b->nx);
        b->xdot = malloc(sizeof(double) * (size_t)a->npoints * (size_t)b->nx);
        if (!b->x || !b->xdot) {
            free(b->x);
            free(b->xdot);
            b->x = b->xdot = NULL;
            dst->nphases = j;
            return tldr_error_set(err, TLDR_ERR_NOMEM, "warm start: out of memory (phase %d)", j);
        }
        for (int q = 0; q < a->npoints; q++) {
            memcpy(b->x + (size_t)q * b->nx, a->x + (size_t)q * a->nx, sizeof(double) * (size_t)b->nx);
            memcpy(b->xdot + (size_t)q * b->nx, a->xdot + (size_t)q * a->nx, sizeof(double) * (size_t)b->nx);
        }
    }
    return TLDR_OK;
}

static void view_free(tldr_solution *v)
{
    for (int j = 0; v->phases && j < v->nphases; j++) {
        free(v->phases[j].x);
        free(v->phases[j].xdot);
    }
    free(v->phases);
    memset(v, 0, sizeof *v);
}

tldr_status tldr_app_solve_scheduled_report(const tldr_problem *p, const tldr_solve_options *opt,
                                            tldr_solve_report *rep, tldr_scheduled_report *sr_out, tldr_error *err)
{
    tldr_scheduled_report local;
    tldr_scheduled_report *sr = sr_out ? sr_out : &local;
    memset(sr, 0, sizeof *sr);
    if (p->task.type != TLDR_TASK_ROLL)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: scheduled contact mode is for task roll (got %s)",
                              p->source_path, tldr_task_type_name(p->task.type));
    if (p->contact.sequencing == TLDR_SEQ_SCHEDULED) return solve_scheduled(p, opt, rep, sr, err);
    if (p->contact.warm_start != TLDR_WARM_SCHEDULED)
        return tldr_error_set(err, TLDR_ERR_INVALID, "%s: tldr_app_solve_scheduled needs contact.sequencing scheduled "
                              "or contact.warm_start scheduled", p->source_path);

    /* (b) the scheduled problem first, then the implicit one from its solution. The copies say which solve is
     * which, so that a dispatch on these keys inside tldr_app_solve cannot come back here. */
    memset(rep, 0, sizeof *rep); /* freeable on every path below */
    tldr_problem ps = *p, pi = *p;
    ps.contact.sequencing = TLDR_SEQ_SCHEDULED;
    ps.contact.warm_start = TLDR_WARM_NONE;
    pi.contact.warm_start = TLDR_WARM_NONE;
    tldr_solve_report sched;
    tldr_error serr = {0};
    tldr_status st = solve_scheduled(&ps, opt, &sched, sr, &serr);
    tldr_solve_options o = {0};
    if (opt) o = *opt;
    if (st == TLDR_OK) {
        /* The scheduled solution is exactly complementary (lambda_i gap_i = 0, lambda_i vt_i <= 0 at every point),
         * so the implicit solve starts at the final relaxation: the loose homotopy steps would only relax it away
         * again, back to the basin the cold homotopy finds (measured, docs/model-consistent.md). */
        pi.contact.eps_start = pi.contact.eps_final;
        tldr_solution view = {0}; /* without the scheduled model's clock state */
        tldr_error werr = {0};
        st = view_without_clock(&sched.solution, &view, &werr);
        o.initial_guess = &view;
        if (st == TLDR_OK) st = tldr_app_solve(&pi, &o, rep, &werr);
        view_free(&view);
        if (st == TLDR_OK) {
            sr->warm_started = 1;
            tldr_solve_report_free(&sched);
            return TLDR_OK;
        }
        snprintf(sr->note, sizeof sr->note, "the warm-started implicit solve did not converge (%.150s); solved cold",
                 werr.msg);
        tldr_solve_report_free(rep);
    } else {
        snprintf(sr->note, sizeof sr->note, "the scheduled solve failed (%.150s); the implicit solve started cold",
                 serr.msg);
    }
    tldr_solve_report_free(&sched);
    pi.contact.eps_start = p->contact.eps_start;
    o.initial_guess = NULL;
    return tldr_app_solve(&pi, &o, rep, err);
}

tldr_status tldr_app_solve_scheduled(const tldr_problem *p, const tldr_solve_options *opt, tldr_solve_report *rep,
                                     tldr_error *err)
{
    return tldr_app_solve_scheduled_report(p, opt, rep, NULL, err);
}
