/* The builder table and tldr_task_build (task.h). A new task type or model is one builder file and one row here. */
#include "task/builder.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "task/objective.h"

#define ANY_SEQUENCING (-1)

static const struct builder_row {
    tldr_task_type task;
    tldr_model_kind model;
    int sequencing; /* tldr_sequencing_kind, or ANY_SEQUENCING */
    tldr_task_builder build;
} builders[] = {
    {TLDR_TASK_ROLL, TLDR_MODEL_IDEAL_PUSH, ANY_SEQUENCING, tldr_build_roll_ideal_push},
    {TLDR_TASK_ROLL, TLDR_MODEL_PAPER, ANY_SEQUENCING, tldr_build_roll_paper},
    {TLDR_TASK_ROLL, TLDR_MODEL_PAPER_CORRECTED, ANY_SEQUENCING, tldr_build_roll_paper},
    {TLDR_TASK_ROLL, TLDR_MODEL_CONSISTENT, TLDR_SEQ_IMPLICIT, tldr_build_roll_rods},
    {TLDR_TASK_ROLL, TLDR_MODEL_CONSISTENT, TLDR_SEQ_SCHEDULED, tldr_build_roll_scheduled},
    {TLDR_TASK_CLIMB, TLDR_MODEL_CONSISTENT, TLDR_SEQ_IMPLICIT, tldr_build_climb},
    {TLDR_TASK_CLIMB, TLDR_MODEL_CONSISTENT, TLDR_SEQ_SCHEDULED, tldr_build_climb_scheduled},
};

static const struct builder_row *find_builder(const tldr_problem *p)
{
    for (size_t k = 0; k < sizeof builders / sizeof builders[0]; k++) {
        const struct builder_row *b = &builders[k];
        if (b->task == p->task.type && b->model == p->model &&
            (b->sequencing == ANY_SEQUENCING || b->sequencing == (int)p->contact.sequencing))
            return b;
    }
    return NULL;
}

static void solve_settings_of(const tldr_problem *p, tldr_task_solve_settings *s)
{
    s->tol = p->solver.tol;
    s->homotopy_tol = p->solver.homotopy_tol;
    s->max_iter = p->solver.max_iter;
    s->print_level = p->solver.print_level;
    s->max_cpu_time_s = p->solver.max_cpu_time_s;
    s->limited_memory = p->solver.hessian == TLDR_HESS_LIMITED_MEMORY;
    s->derivative_test = p->solver.derivative_test;
    s->refine_tol = p->transcription.refine_tol;
    s->refine_passes = p->transcription.refine_passes;
    s->check_samples = 10;
}

static tldr_status create(tldr_task **out, const tldr_problem *p, tldr_error *err)
{
    tldr_task *t = calloc(1, sizeof *t);
    if (!t) return tldr_error_set(err, TLDR_ERR_NOMEM, "task: out of memory");
    snprintf(t->info.name, sizeof t->info.name, "%s", p->name);
    snprintf(t->info.source, sizeof t->info.source, "%s", p->source_path);
    t->info.task_kind = tldr_task_type_name(p->task.type);
    t->info.model_kind = tldr_model_kind_name(p->model);
    t->info.transcription = tldr_transcription_kind_name(p->transcription.method);
    t->info.sequencing = p->model == TLDR_MODEL_CONSISTENT ? tldr_sequencing_kind_name(p->contact.sequencing) : "";
    solve_settings_of(p, &t->solve);
    t->objective = tldr_objective_row_of(p->objective);
    t->horizon_s = p->horizon_s;
    t->regularization = p->regularization;
    t->jerk_regularization = p->jerk_regularization;
    t->hover_weight = p->limits.hover_weight;
    t->clock_state = -1;
    t->target_roll_rad = NAN;
    t->end_at_rest = p->task.end_at_rest;
    *out = t;
    if (!t->objective) return tldr_error_set(err, TLDR_ERR_INPUT, "%s: unknown objective", p->source_path);
    tldr_ocp_settings os;
    tldr_ocp_settings_default(&os);
    os.transcription = p->transcription.method == TLDR_TRANS_HERMITE_SIMPSON ? TLDR_HERMITE_SIMPSON : TLDR_TRAPEZOID;
    return tldr_ocp_create(&t->spec, &os, err);
}

/* contact.warm_start scheduled: the same roll with a fixed contact order is solved first (its own task); its
 * solution is exactly complementary, so this task then starts at its last relaxation. */
static tldr_status build_warm_start(tldr_task *t, const tldr_problem *p, tldr_error *err)
{
    tldr_problem sched = *p;
    sched.contact.sequencing = TLDR_SEQ_SCHEDULED;
    sched.contact.warm_start = TLDR_WARM_NONE;
    tldr_status st = tldr_task_build(&t->warm_start, &sched, err);
    if (st != TLDR_OK) tldr_error_prefix(err, "the scheduled warm start: ");
    return st;
}

tldr_status tldr_task_build(tldr_task **out, const tldr_problem *p, tldr_error *err)
{
    *out = NULL;
    const struct builder_row *b = find_builder(p);
    if (!b)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: task %s with model %s and contact.sequencing %s is not "
                              "supported", p->source_path, tldr_task_type_name(p->task.type),
                              tldr_model_kind_name(p->model), tldr_sequencing_kind_name(p->contact.sequencing));
    tldr_task *t = NULL;
    tldr_status st = create(&t, p, err);
    if (st == TLDR_OK) st = b->build(t, p, err);
    if (st == TLDR_OK) st = tldr_objective_apply(t, err);
    if (st == TLDR_OK && p->contact.warm_start == TLDR_WARM_SCHEDULED) st = build_warm_start(t, p, err);
    if (st != TLDR_OK) {
        tldr_task_free(t);
        return st;
    }
    *out = t;
    return TLDR_OK;
}
