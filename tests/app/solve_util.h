/* Test helper: a problem solved through the task builder and the pipeline, as `tldropt solve` does. */
#ifndef TLDR_TESTS_SOLVE_UTIL_H
#define TLDR_TESTS_SOLVE_UTIL_H

#include <math.h>
#include <string.h>

#include "pipeline/pipeline.h"
#include "task/task.h"

typedef struct solved {
    tldr_task *task;
    tldr_pipeline_result res;
    tldr_status st;
    tldr_error err;
} solved;

/* Builds p's task and runs the pipeline (default settings); s->st says how it went, s->err.msg why. */
static inline tldr_status solve_problem(const tldr_problem *p, solved *s)
{
    memset(s, 0, sizeof *s);
    s->st = tldr_task_build(&s->task, p, &s->err);
    if (s->st == TLDR_OK) s->st = tldr_pipeline_run(s->task, NULL, &s->res, &s->err);
    return s->st;
}

static inline void solved_free(solved *s)
{
    tldr_pipeline_result_free(&s->res);
    tldr_task_free(s->task);
    memset(s, 0, sizeof *s);
}

/* The solution, the final ocp, phase 0's model. */
static inline const tldr_solution *solved_solution(const solved *s) { return &s->res.final.solution; }

/* The value of a post-solve finding (summary.json's "group": {"key": value}); NaN when it was not reported. */
static inline double solved_finding(const tldr_findings *f, const char *group, const char *key)
{
    for (int k = 0; k < f->n; k++)
        if (strcmp(f->item[k].group, group) == 0 && strcmp(f->item[k].key, key) == 0) return f->item[k].value;
    return NAN;
}

#endif
