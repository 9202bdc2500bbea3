/* The selected formats into a results folder, each file atomically. */
#include <string.h>

#include "core/atomic_file.h"
#include "export/table.h"

char *tldr_export_file_name(const tldr_export_table *t, unsigned format, char *buf, size_t n)
{
    switch (format) {
    case TLDR_EXPORT_FORMAT_HEADER: snprintf(buf, n, "schedule_%s.h", t->ident); break;
    case TLDR_EXPORT_FORMAT_CSV: snprintf(buf, n, "setpoints.csv"); break;
    case TLDR_EXPORT_FORMAT_JSON: snprintf(buf, n, "setpoints.json"); break;
    default: snprintf(buf, n, "%s", ""); break;
    }
    return buf;
}

typedef tldr_status (*writer_fn)(const tldr_export_table *, FILE *, tldr_error *);

tldr_status tldr_export_write_files(const tldr_export_table *t, unsigned formats, const char *dir,
                                    tldr_error *err)
{
    static const struct {
        unsigned format;
        writer_fn write;
    } writers[] = {
        {TLDR_EXPORT_FORMAT_HEADER, tldr_export_write_header},
        {TLDR_EXPORT_FORMAT_CSV, tldr_export_write_csv},
        {TLDR_EXPORT_FORMAT_JSON, tldr_export_write_json},
    };
    if (formats == 0u || (formats & ~(unsigned)TLDR_EXPORT_FORMAT_ALL) != 0u)
        return tldr_error_set(err, TLDR_ERR_INVALID, "export: formats 0x%x are not a set of header, csv, json",
                              formats);
    tldr_status st = tldr_mkdir_p(dir, err);
    if (st != TLDR_OK) return st;
    for (size_t i = 0; i < sizeof writers / sizeof writers[0]; i++) {
        if (!(formats & writers[i].format)) continue;
        char name[TLDR_EXPORT_NAME_LEN + 16], path[4096];
        tldr_export_file_name(t, writers[i].format, name, sizeof name);
        if ((size_t)snprintf(path, sizeof path, "%s/%s", dir, name) >= sizeof path)
            return tldr_error_set(err, TLDR_ERR_IO, "export: path %s/%s is too long", dir, name);
        tldr_atomic_file af;
        st = tldr_atomic_open(&af, path, err);
        if (st != TLDR_OK) return st;
        st = writers[i].write(t, af.fp, err);
        if (st != TLDR_OK) {
            tldr_atomic_abort(&af);
            return st;
        }
        st = tldr_atomic_commit(&af, err);
        if (st != TLDR_OK) return st;
    }
    return TLDR_OK;
}
