/* The writer table (report.h). */
#include "report/report.h"
#include "task/objective.h"

#include <stdio.h>

static int rod_task(const tldr_report *r) { return r->task->has_rods; }
static int other_task(const tldr_report *r) { return !r->task->has_rods; }

static const tldr_writer writers[] = {
    {"schedule.csv", NULL, tldr_write_schedule_csv, NULL},
    {"summary.json", NULL, tldr_write_summary_json, NULL},
    {"reference.json", NULL, tldr_write_reference_json, NULL},
    {"schedule.svg", other_task, tldr_write_schedule_svg, NULL},
    {"roll.svg", rod_task, tldr_write_roll_svg, NULL},
    {"rods.svg", rod_task, tldr_write_rods_svg, NULL},
    {"support.svg", rod_task, tldr_write_support_svg, NULL},
    {"motion.svg", rod_task, tldr_write_motion_svg, NULL},
    {NULL, tldr_report_exports_header, tldr_write_setpoints_header, tldr_report_header_file_name},
    {"setpoints.csv", tldr_report_exports_csv, tldr_write_setpoints_csv, NULL},
    {"setpoints.json", tldr_report_exports_json, tldr_write_setpoints_json, NULL},
    {"simulation.csv", tldr_report_verified, tldr_write_simulation_csv, NULL},
    {"verify.svg", tldr_report_verified, tldr_write_verify_svg, NULL},
};

const tldr_writer *tldr_report_writers(int *count)
{
    *count = (int)(sizeof writers / sizeof writers[0]);
    return writers;
}

const char *tldr_writer_file(const tldr_writer *w, const tldr_report *r, char *buf, size_t n)
{
    if (w->file_name) w->file_name(r, buf, n);
    else snprintf(buf, n, "%s", w->file);
    return buf;
}

void tldr_report_title(const tldr_report *r, char *buf, size_t n)
{
    snprintf(buf, n, "%s: %s, %s, objective %.6g %s", r->task->info.name, r->task->info.model_kind,
             tldr_task_objective_name(r->task), r->result->final.solution.objective, tldr_task_objective_unit(r->task));
}
