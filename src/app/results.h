/* Writing a solve's result files (private to src/app). */
#ifndef TLDR_APP_RESULTS_H
#define TLDR_APP_RESULTS_H

#include "export/export.h"
#include "pipeline/pipeline.h"

/* Every applicable writer of src/report/writers.c into dir (created if needed). With `exporting` (rod tasks), the
 * firmware setpoint table is built first (a quantisation budget beyond its bounds fails the whole write,
 * TLDR_ERR_INFEASIBLE) and written in its formats. *budget (may be NULL) receives the export's budget. */
tldr_status tldr_app_write_results(const tldr_task *t, const tldr_pipeline_result *res, const char *dir,
                                   const tldr_export_settings *exporting, tldr_export_budget *budget,
                                   tldr_error *err);

#endif
