/* Task object lifetime, findings and accessors (task.h). */
#include "task/task.h"

#include "core/text.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


void tldr_task_free(tldr_task *t)
{
    if (!t) return;
    tldr_task_free(t->warm_start);
    tldr_ocp_free(t->spec);
    for (int k = t->nmodels - 1; k >= 0; k--) tldr_model_destroy(&t->models[k]); /* wrappers before what they wrap */
    free(t);
}









void tldr_findings_warn(tldr_findings *f, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    tldr_text_vappend(f->warnings, sizeof f->warnings, "; ", fmt, ap);
    va_end(ap);
}

void tldr_findings_add(tldr_findings *f, const char *group, const char *key, double value)
{
    if (f->n == TLDR_TASK_MAX_FINDINGS) return;
    tldr_finding *x = &f->item[f->n++];
    snprintf(x->group, sizeof x->group, "%s", group);
    snprintf(x->key, sizeof x->key, "%s", key);
    x->value = value;
}



const tldr_model *tldr_task_phase_model(const tldr_task *t, int p)
{
    return p >= 0 && p < t->nphases ? t->phase[p].model : NULL;
}
