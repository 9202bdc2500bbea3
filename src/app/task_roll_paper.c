/* Task `roll` with the paper-faithful model. Placeholder being written (paper-task work). */
#include "app/task.h"

tldr_status tldr_task_roll_paper(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err)
{
    (void)rep;
    return tldr_error_set(err, TLDR_ERR_INPUT, "%s: model %s: roll task not written yet", p->source_path,
                          tldr_model_kind_name(p->model));
}
