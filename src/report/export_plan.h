/* A solved rod schedule as the export's plan (export/export.h tldr_export_source): per rod the extension, its rate,
 * the actuator force and whether the tip is expected on the ground (lambda_i > 1e-3 M g, the report's contact
 * threshold), the roll angle and phase; the phase boundaries as events (a climb's edge impact named so), every
 * collocation point as a candidate knot. Reads the schedule through the transcription's interpolant, except over an
 * interval where a tip lands from the air: there the rod's force is held at its airborne value and steps at the
 * landing point, an event "touch-down" (docs/export-format.md). */
#ifndef TLDR_REPORT_EXPORT_PLAN_H
#define TLDR_REPORT_EXPORT_PLAN_H

#include "export/export.h"
#include "schedule/schedule.h"
#include "task/task.h"

typedef struct tldr_export_plan tldr_export_plan;

/* The task must have rods; t and s are borrowed (must outlive the plan). */
tldr_status tldr_export_plan_create(tldr_export_plan **out, const tldr_task *t, tldr_schedule *s, tldr_error *err);
const tldr_export_source *tldr_export_plan_source(const tldr_export_plan *p);
void tldr_export_plan_free(tldr_export_plan *p);

#endif
