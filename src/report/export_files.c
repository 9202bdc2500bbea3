/* The firmware export's files (export/export.h writers) as report writers. */
#include "report/report.h"

static int exports(const tldr_report *r, unsigned format) { return r->exported && (r->export_formats & format); }
int tldr_report_exports_header(const tldr_report *r) { return exports(r, TLDR_EXPORT_FORMAT_HEADER); }
int tldr_report_exports_csv(const tldr_report *r) { return exports(r, TLDR_EXPORT_FORMAT_CSV); }
int tldr_report_exports_json(const tldr_report *r) { return exports(r, TLDR_EXPORT_FORMAT_JSON); }

void tldr_report_header_file_name(const tldr_report *r, char *buf, size_t n)
{
    tldr_export_file_name(r->exported, TLDR_EXPORT_FORMAT_HEADER, buf, n);
}

tldr_status tldr_write_setpoints_header(const tldr_report *r, FILE *f, tldr_error *err)
{
    return tldr_export_write_header(r->exported, f, err);
}

tldr_status tldr_write_setpoints_csv(const tldr_report *r, FILE *f, tldr_error *err)
{
    return tldr_export_write_csv(r->exported, f, err);
}

tldr_status tldr_write_setpoints_json(const tldr_report *r, FILE *f, tldr_error *err)
{
    return tldr_export_write_json(r->exported, f, err);
}
