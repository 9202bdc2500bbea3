/* The writer table (report.h). */
#include "report/report.h"
#include "task/objective.h"

#include <stdio.h>

static int rod_task(const tldr_report *r) { return r->task->has_rods; }
static int other_task(const tldr_report *r) { return !r->task->has_rods; }

static const tldr_writer writers[] = {
    {"schedule.csv", NULL, tldr_write_schedule_csv},
    {"summary.json", NULL, tldr_write_summary_json},
    {"reference.json", NULL, tldr_write_reference_json},
    {"schedule.svg", other_task, tldr_write_schedule_svg},
    {"roll.svg", rod_task, tldr_write_roll_svg},
    {"rods.svg", rod_task, tldr_write_rods_svg},
    {"support.svg", rod_task, tldr_write_support_svg},
    {"motion.svg", rod_task, tldr_write_motion_svg},
};

const tldr_writer *tldr_report_writers(int *count)
{
    *count = (int)(sizeof writers / sizeof writers[0]);
    return writers;
}

void tldr_report_title(const tldr_report *r, char *buf, size_t n)
{
    snprintf(buf, n, "%s: %s, %s, objective %.6g %s", r->task->info.name, r->task->info.model_kind,
             tldr_task_objective_name(r->task), r->result->final.solution.objective, tldr_task_objective_unit(r->task));
}
