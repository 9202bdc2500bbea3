/* Result files: the report's writers into one result set (core/result_set.h). */
#include "app/results.h"

#include <stdio.h>

#include "core/result_set.h"
#include "report/export_plan.h"
#include "report/report.h"

tldr_status tldr_app_write_results(const tldr_task *t, const tldr_pipeline_result *res, const char *dir,
                                   const tldr_export_settings *exporting, tldr_export_budget *budget,
                                   tldr_error *err)
{
    if (!res->solved) return tldr_error_set(err, TLDR_ERR_INVALID, "results: nothing to write (not solved)");
    tldr_report r = {t, res, NULL, NULL, 0};
    tldr_export_plan *plan = NULL;
    tldr_export_table *table = NULL;
    tldr_status st = tldr_schedule_create(&r.schedule, res->final.ocp, &res->final.solution, err);
    if (st == TLDR_OK && exporting && t->has_rods) {
        st = tldr_export_plan_create(&plan, t, r.schedule, err);
        if (st == TLDR_OK) st = tldr_export_build(&table, tldr_export_plan_source(plan), exporting, err);
        if (st == TLDR_OK && budget) *budget = *tldr_export_table_budget(table);
        r.exported = table;
        r.export_formats = exporting->formats;
        if (st != TLDR_OK) tldr_error_prefix(err, "export: ");
    }
    /* every file into one result set: DIR is the old set until the commit swaps the new one in whole */
    tldr_result_set *rs = NULL;
    if (st == TLDR_OK) st = tldr_result_set_begin(&rs, dir, err);
    int n;
    const tldr_writer *w = tldr_report_writers(&n);
    for (int k = 0; k < n && st == TLDR_OK; k++) {
        if (w[k].applies && !w[k].applies(&r)) continue;
        char file[256];
        FILE *f = NULL;
        tldr_writer_file(&w[k], &r, file, sizeof file);
        if ((st = tldr_result_set_open(rs, file, &f, err)) != TLDR_OK) break;
        st = w[k].write(&r, f, err);
        if (st != TLDR_OK) tldr_error_prefix(err, "%s/%s: ", dir, file);
        const tldr_status cst = tldr_result_set_close(rs, f, err);
        if (st == TLDR_OK) st = cst;
    }
    if (st == TLDR_OK) st = tldr_result_set_commit(&rs, err);
    else tldr_result_set_abort(&rs);
    tldr_export_table_free(table);
    tldr_export_plan_free(plan);
    tldr_schedule_free(r.schedule);
    return st;
}
