/* Result files: the report's writers into one result set (core/result_set.h). */
#include "app/results.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

#include "core/result_set.h"
#include "report/export_plan.h"
#include "report/report.h"
#include "report/verification.h"

double tldr_app_cpu_s(void) { return (double)clock() / CLOCKS_PER_SEC; }

/* The writers that apply, each into one file of a new set at dir. */
static tldr_status write_set(const tldr_report *r, const char *dir, const tldr_app_products *want, tldr_error *err)
{
    tldr_result_set *rs = NULL;
    tldr_status st = tldr_result_set_begin(&rs, dir, err);
    int n;
    const tldr_writer *w = tldr_report_writers(&n);
    for (int k = 0; k < n && st == TLDR_OK; k++) {
        if (w[k].applies && !w[k].applies(r)) continue;
        char file[256];
        FILE *f = NULL;
        tldr_writer_file(&w[k], r, file, sizeof file);
        if ((st = tldr_result_set_open(rs, file, &f, err)) != TLDR_OK) break;
        st = w[k].write(r, f, err);
        if (st != TLDR_OK) tldr_error_prefix(err, "%s/%s: ", dir, file);
        const tldr_status cst = tldr_result_set_close(rs, f, err);
        if (st == TLDR_OK) st = cst;
    }
    if (st == TLDR_OK && want && want->stop) st = want->stop(want->stop_ctx, "while writing the results", err);
    if (st == TLDR_OK) return tldr_result_set_commit(&rs, err);
    tldr_result_set_abort(&rs);
    return st;
}

tldr_status tldr_app_write_results(const tldr_task *t, const tldr_pipeline_result *res, const char *dir,
                                   const tldr_app_products *want, const tldr_run_timing *before,
                                   tldr_app_outcome *outcome, tldr_error *err)
{
    memset(outcome, 0, sizeof *outcome);
    if (before) outcome->timing = *before;
    const double c_export = tldr_app_cpu_s();
    if (!res->solved) return tldr_error_set(err, TLDR_ERR_INVALID, "results: nothing to write (not solved)");
    tldr_report r = {.task = t, .result = res};
    tldr_export_plan *plan = NULL;
    tldr_export_table *table = NULL;
    tldr_verification *v = NULL;
    tldr_schedule *schedule = NULL;
    tldr_status st = tldr_schedule_create(&schedule, res->final.ocp, &res->final.solution, err);
    r.schedule = schedule;
    /* the firmware table: written when export.enabled, and what the plant replays (the player reads it) */
    if (st == TLDR_OK && t->has_rods && want && (want->write_export || want->verify)) {
        st = tldr_export_plan_create(&plan, t, r.schedule, err);
        if (st == TLDR_OK) st = tldr_export_build(&table, tldr_export_plan_source(plan), &want->exporting, err);
        if (st != TLDR_OK) tldr_error_prefix(err, "export: ");
        if (st == TLDR_OK && want->write_export) {
            r.exported = table;
            r.export_formats = want->exporting.formats;
            outcome->exported = 1;
            outcome->budget = *tldr_export_table_budget(table);
        }
        if (st == TLDR_OK && want->verify) {
            const double c0 = tldr_app_cpu_s();
            outcome->timing.export_cpu_s = c0 - c_export;
            st = tldr_verification_create(&v, t, r.schedule, table, &want->simulate, err);
            if (st == TLDR_OK) st = tldr_verification_run(v, err);
            if (st == TLDR_OK) {
                r.sim = tldr_verification_sim(v);
                outcome->verified_run = 1;
                outcome->verification = *tldr_sim_get_verification(r.sim);
                outcome->timing.verify_cpu_s = tldr_app_cpu_s() - c0;
            }
        }
    }
    outcome->timing.process_cpu_s = tldr_app_cpu_s();
    if (!outcome->verified_run) outcome->timing.export_cpu_s = outcome->timing.process_cpu_s - c_export;
    r.timing = outcome->timing;
    if (st == TLDR_OK) st = write_set(&r, dir, want, err);
    tldr_verification_free(v);
    tldr_export_table_free(table);
    tldr_export_plan_free(plan);
    tldr_schedule_free(schedule);
    return st;
}
