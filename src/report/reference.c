/* reference.json: only what a re-run reproduces (no timings, no iteration counts), so the shipped problems'
 * committed results do not churn. */
#include "report/report.h"
#include "task/objective.h"

#include "core/json.h"

tldr_status tldr_write_reference_json(const tldr_report *r, FILE *f, tldr_error *err)
{
    (void)err;
    const tldr_task *t = r->task;
    const tldr_solution *sol = &r->result->final.solution;
    fprintf(f, "{\n  \"problem\": ");
    tldr_json_string(f, t->info.name);
    fprintf(f, ",\n  \"status\": ");
    tldr_json_string(f, r->result->record.last.status_name);
    fprintf(f, ",\n  \"model\": ");
    tldr_json_string(f, t->info.model_kind);
    fprintf(f, ",\n  \"task\": ");
    tldr_json_string(f, t->info.task_kind);
    fprintf(f, ",\n  \"objective_kind\": ");
    tldr_json_string(f, tldr_task_objective_name(t));
    fprintf(f, ",\n  \"objective\": %.12g", sol->objective);
    fprintf(f, ",\n  \"final_time\": %.12g", sol->final_time_s);
    fprintf(f, ",\n  \"transcription\": ");
    tldr_json_string(f, t->info.transcription);
    fprintf(f, ",\n  \"intervals\": %d,\n  \"phases\": %d\n}\n", tldr_solution_intervals(sol), sol->nphases);
    return TLDR_OK;
}
