#include <math.h>
#include <string.h>

#include "export/export.h"

void tldr_export_settings_default(tldr_export_settings *s)
{
    s->rate_hz = TLDR_EXPORT_DEFAULT_RATE_HZ;
    s->formats = TLDR_EXPORT_FORMAT_ALL;
    s->extension_bound_m = TLDR_EXPORT_DEFAULT_EXTENSION_BOUND_M;
    s->velocity_bound_mps = TLDR_EXPORT_DEFAULT_VELOCITY_BOUND_MPS;
    s->force_bound_N = TLDR_EXPORT_DEFAULT_FORCE_BOUND_N;
    s->check_points = TLDR_EXPORT_DEFAULT_CHECK_POINTS;
    s->raise_rate = 0;
}

static tldr_status check_bound(double v, const char *key, const char *unit, tldr_error *err)
{
    if (isfinite(v) && v > 0.0) return TLDR_OK;
    return tldr_error_set(err, TLDR_ERR_INPUT, "export %s: %g %s must be a positive number", key, v, unit);
}

tldr_status tldr_export_settings_check(const tldr_export_settings *s, tldr_error *err)
{
    if (!s) return tldr_error_set(err, TLDR_ERR_INVALID, "export settings: NULL");
    if (isnan(s->rate_hz))
        return tldr_error_set(err, TLDR_ERR_INPUT, "export rate: nan Hz is not a number");
    if (!(s->rate_hz >= TLDR_EXPORT_MIN_RATE_HZ && s->rate_hz <= TLDR_EXPORT_MAX_RATE_HZ))
        return tldr_error_set(err, TLDR_ERR_INPUT, "export rate: %g Hz is outside [%g, %g] Hz", s->rate_hz,
                              TLDR_EXPORT_MIN_RATE_HZ, TLDR_EXPORT_MAX_RATE_HZ);
    if (s->formats == 0u || (s->formats & ~(unsigned)TLDR_EXPORT_FORMAT_ALL) != 0u)
        return tldr_error_set(err, TLDR_ERR_INPUT,
                              "export formats: 0x%x is not a non-empty set of header, csv, json", s->formats);
    tldr_status st = check_bound(s->extension_bound_m, "extension_bound", "m", err);
    if (st == TLDR_OK) st = check_bound(s->velocity_bound_mps, "velocity_bound", "m/s", err);
    if (st == TLDR_OK) st = check_bound(s->force_bound_N, "force_bound", "N", err);
    if (st != TLDR_OK) return st;
    if (s->check_points < 1 || s->check_points > 1000)
        return tldr_error_set(err, TLDR_ERR_INPUT, "export check_points: %d is outside [1, 1000]",
                              s->check_points);
    return TLDR_OK;
}

static const struct {
    unsigned bit;
    const char *name;
} format_names[] = {
    {TLDR_EXPORT_FORMAT_HEADER, "header"},
    {TLDR_EXPORT_FORMAT_CSV, "csv"},
    {TLDR_EXPORT_FORMAT_JSON, "json"},
};

const char *tldr_export_format_name(unsigned format)
{
    for (size_t i = 0; i < sizeof format_names / sizeof format_names[0]; i++)
        if (format_names[i].bit == format) return format_names[i].name;
    return NULL;
}

tldr_status tldr_export_formats_parse(const char *list, unsigned *formats, tldr_error *err)
{
    if (!list || !formats) return tldr_error_set(err, TLDR_ERR_INVALID, "export formats: NULL argument");
    unsigned bits = 0;
    const char *p = list;
    for (;;) {
        const char *end = strchr(p, ',');
        size_t n = end ? (size_t)(end - p) : strlen(p);
        unsigned bit = 0;
        for (size_t i = 0; i < sizeof format_names / sizeof format_names[0]; i++)
            if (strlen(format_names[i].name) == n && strncmp(format_names[i].name, p, n) == 0)
                bit = format_names[i].bit;
        if (!bit)
            return tldr_error_set(err, TLDR_ERR_INPUT,
                                  "export formats: unknown format '%.*s' in '%s' (known: header, csv, json)",
                                  (int)(n < 64 ? n : 64), p, list);
        bits |= bit;
        if (!end) break;
        p = end + 1;
    }
    *formats = bits;
    return TLDR_OK;
}
