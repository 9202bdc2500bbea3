/* `tldropt export`: a stored schedule's firmware tables, at the problem's export settings or the command line's. */
#include "app/app.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/stored.h"
#include "core/result_set.h"
#include "export/export.h"
#include "report/export_plan.h"

tldr_status tldr_app_export(const char *path, const tldr_app_export_options *opt, tldr_error *err)
{
    tldr_stored s;
    tldr_status st = tldr_stored_load(&s, path, opt ? opt->schedule_dir : NULL, err);
    tldr_export_settings es;
    char out[4200];
    if (st == TLDR_OK) {
        tldr_app_export_settings(&s.problem, &es);
        if (opt && opt->rate) {
            char *end;
            es.rate_hz = strtod(opt->rate, &end);
            es.raise_rate = 0; /* --rate: exactly that rate, or the refusal that says which would do */
            if (end == opt->rate || *end)
                st = tldr_error_set(err, TLDR_ERR_INPUT, "--rate: not a number of Hz: '%s'", opt->rate);
        }
        if (st == TLDR_OK && opt && opt->formats) st = tldr_export_formats_parse(opt->formats, &es.formats, err);
        if (st == TLDR_OK) st = tldr_export_settings_check(&es, err);
        if (snprintf(out, sizeof out, "%s", opt && opt->outdir ? opt->outdir : "") >= (int)sizeof out)
            st = tldr_error_set(err, TLDR_ERR_INPUT, "-o: path too long");
        if (!out[0]) snprintf(out, sizeof out, "%s/firmware", s.dir);
    }
    if (st == TLDR_OK && !s.task->has_rods)
        st = tldr_error_set(err, TLDR_ERR_INPUT, "%s: model %s has no rods: nothing to export", path,
                            s.task->info.model_kind);
    if (st == TLDR_OK) st = tldr_output_dir_check(out, err);
    tldr_export_plan *plan = NULL;
    tldr_export_table *table = NULL;
    if (st == TLDR_OK) st = tldr_export_plan_create(&plan, s.task, s.schedule, err);
    if (st == TLDR_OK) st = tldr_export_build(&table, tldr_export_plan_source(plan), &es, err);
    /* the tables as one result set of their own */
    tldr_result_set *rs = NULL;
    if (st == TLDR_OK) st = tldr_result_set_begin(&rs, out, err);
    for (unsigned bit = 1; bit <= TLDR_EXPORT_FORMAT_JSON && st == TLDR_OK; bit <<= 1) {
        if (!(es.formats & bit)) continue;
        char name[256];
        FILE *f = NULL;
        tldr_export_file_name(table, bit, name, sizeof name);
        if ((st = tldr_result_set_open(rs, name, &f, err)) != TLDR_OK) break;
        st = bit == TLDR_EXPORT_FORMAT_HEADER ? tldr_export_write_header(table, f, err)
           : bit == TLDR_EXPORT_FORMAT_CSV    ? tldr_export_write_csv(table, f, err)
                                              : tldr_export_write_json(table, f, err);
        const tldr_status cst = tldr_result_set_close(rs, f, err);
        if (st == TLDR_OK) st = cst;
    }
    if (st == TLDR_OK) st = tldr_result_set_commit(&rs, err);
    else tldr_result_set_abort(&rs);
    if (st == TLDR_OK && opt && opt->out) {
        tldr_export_budget_print(tldr_export_table_budget(table), opt->out, "export: ");
        fprintf(opt->out, "wrote %s/ (firmware setpoints of %s/schedule.csv)\n", out, s.dir);
    }
    tldr_export_table_free(table);
    tldr_export_plan_free(plan);
    tldr_stored_free(&s);
    return st;
}
