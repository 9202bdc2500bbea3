/* The verbs builders use to fill a task (builder.h). */
#include "task/builder.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/text.h"
#include "task/objective.h"

const tldr_model *tldr_task_keep(tldr_task *t, tldr_model *m, tldr_error *err)
{
    if (t->nmodels == TLDR_TASK_MAX_MODELS) {
        tldr_model_destroy(m);
        tldr_error_set(err, TLDR_ERR_INVALID, "task: more than %d models", TLDR_TASK_MAX_MODELS);
        return NULL;
    }
    tldr_model *slot = &t->models[t->nmodels++];
    *slot = *m;
    memset(m, 0, sizeof *m);
    return slot;
}

tldr_status tldr_task_add_phase(tldr_task *t, const tldr_model *model, const char *label, int support,
                                int intervals, tldr_phase **ph, tldr_error *err)
{
    if (t->nphases == TLDR_TASK_MAX_PHASES)
        return tldr_error_set(err, TLDR_ERR_INVALID, "task: more than %d phases", TLDR_TASK_MAX_PHASES);
    tldr_status st = tldr_ocp_add_phase(t->spec, model, intervals, ph, err);
    if (st != TLDR_OK) return st;
    tldr_task_phase *tp = &t->phase[t->nphases++];
    snprintf(tp->label, sizeof tp->label, "%s", label);
    tp->support = support;
    tp->model = model;
    return TLDR_OK;
}

tldr_status tldr_task_add_relaxed(tldr_task *t, int phase, int out, double scale, tldr_error *err)
{
    if (t->nrelaxed >= TLDR_TASK_MAX_RELAXED)
        return tldr_error_set(err, TLDR_ERR_INVALID, "task: more than %d relaxed outputs", TLDR_TASK_MAX_RELAXED);
    t->relaxed[t->nrelaxed++] = (tldr_relaxed_output){phase, out, scale};
    return TLDR_OK;
}

tldr_status tldr_task_add_role(tldr_task *t, int phase, tldr_role role, tldr_var_kind kind, int index, double scale,
                               tldr_error *err)
{
    if (index < 0) return tldr_error_set(err, TLDR_ERR_INVALID, "task: phase %d: role %d on a missing variable", phase, role);
    if (t->nroles >= TLDR_TASK_MAX_ROLES)
        return tldr_error_set(err, TLDR_ERR_INVALID, "task: more than %d objective roles", TLDR_TASK_MAX_ROLES);
    t->role[t->nroles++] = (tldr_task_role){phase, role, kind, index, scale};
    return TLDR_OK;
}

void tldr_task_set_ladder(tldr_task *t, double eps_start, double eps_final)
{
    t->nladder = 0;
    if (!t->nrelaxed) return;
    double e = eps_start;
    while (t->nladder < TLDR_TASK_MAX_LADDER && e >= eps_final * (1 - 1e-9)) {
        t->ladder[t->nladder++] = e;
        e /= 10.0;
    }
}

double tldr_task_expected_duration(const tldr_task *t, double typical_s)
{
    return t->objective->fixed_horizon ? t->horizon_s : typical_s;
}

void tldr_task_warn(tldr_task *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    tldr_text_vappend(t->warnings, sizeof t->warnings, "; ", fmt, ap);
    va_end(ap);
}

int tldr_task_out(const tldr_model *m, const char *fmt, int i)
{
    char name[64];
    snprintf(name, sizeof name, fmt, i);
    return tldr_model_find(m, TLDR_VAR_OUTPUT, name);
}
