/* Writing a solve's result files (private to src/app). */
#ifndef TLDR_APP_RESULTS_H
#define TLDR_APP_RESULTS_H

#include "pipeline/pipeline.h"

/* Every applicable writer of src/report/writers.c into dir (created if needed). */
tldr_status tldr_app_write_results(const tldr_task *t, const tldr_pipeline_result *res, const char *dir,
                                   tldr_error *err);

#endif
