/* The export: section (docs/export-format.md "Settings, problem-file keys and the CLI"). */
#include <stdio.h>
#include <string.h>

#include "io/problem_ranges.h"
#include "io/problem_sections.h"

#define TRY(expr)                                                                                                     \
    do {                                                                                                              \
        tldr_status try_st_ = (expr);                                                                                 \
        if (try_st_ != TLDR_OK) return try_st_;                                                                       \
    } while (0)

static const pv_range range_rate = {1.0, 100000.0, "Hz"};
static const pv_range range_extension_bound = {1e-9, 1.0, "m"};
static const pv_range range_velocity_bound = {1e-9, 100.0, "m/s"};
static const pv_range range_force_bound = {1e-9, 1e6, "N"};

static const char *const format_names[] = {"header", "csv", "json"};

void tldr_problem_export_defaults(tldr_problem *p)
{
    p->export_.enabled = 1;
    p->export_.rate_hz = 200.0;
    p->export_.formats = TLDR_PROBLEM_EXPORT_HEADER | TLDR_PROBLEM_EXPORT_CSV | TLDR_PROBLEM_EXPORT_JSON;
    p->export_.extension_bound_m = 5e-5;
    p->export_.velocity_bound_mps = 1e-3;
    p->export_.force_bound_N = 0.5;
    p->export_.check_points = 20;
}

/* formats: a non-empty list of header, csv, json (each at most once). */
static tldr_status load_formats(const pv_ctx *c, const yt_node *key, const yt_node *v, tldr_problem *p)
{
    if (v->kind != YT_SEQUENCE || v->n == 0)
        return pv_fail(c, v->line, v->col, "export.formats must be a non-empty list of header, csv, json, e.g. "
                                           "[header, csv]");
    unsigned bits = 0;
    for (size_t i = 0; i < v->n; i++) {
        const yt_node *it = v->items[i];
        unsigned bit = 0;
        for (unsigned k = 0; k < 3 && it->kind == YT_SCALAR; k++)
            if (strlen(format_names[k]) == it->len && memcmp(format_names[k], it->text, it->len) == 0) bit = 1u << k;
        if (!bit)
            return pv_fail(c, it->line, it->col, "export.formats[%zu]: unknown format %s; accepted: header, csv, json",
                           i, it->kind == YT_SCALAR ? it->text : "(a container)");
        if (bits & bit) return pv_fail(c, it->line, it->col, "export.formats[%zu]: %s is listed twice", i, it->text);
        bits |= bit;
    }
    (void)key;
    p->export_.formats = bits;
    return TLDR_OK;
}

tldr_status tldr_problem_load_export(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"enabled", "rate", "formats", "extension_bound", "velocity_bound",
                                       "force_bound", "check_points"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "export", keys, sizeof keys / sizeof keys[0]));
    p->export_.loc = (tldr_src_loc){key->line, key->col};
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "export", keys, sizeof keys / sizeof keys[0], seen, &k, path));
        const yt_node *kn = map->items[2 * i], *v = map->items[2 * i + 1];
        switch (k) {
        case 0: TRY(pv_bool(c, kn, v, path, &p->export_.enabled)); break;
        case 1:
            TRY(pv_ranged(c, kn, v, path, &range_rate, &p->export_.rate_hz));
            p->export_.rate_given = 1;
            break;
        case 2: TRY(load_formats(c, kn, v, p)); break;
        case 3: TRY(pv_ranged(c, kn, v, path, &range_extension_bound, &p->export_.extension_bound_m)); break;
        case 4: TRY(pv_ranged(c, kn, v, path, &range_velocity_bound, &p->export_.velocity_bound_mps)); break;
        case 5: TRY(pv_ranged(c, kn, v, path, &range_force_bound, &p->export_.force_bound_N)); break;
        default: TRY(pv_int(c, kn, v, path, 1, 1000, &p->export_.check_points)); break;
        }
    }
    return TLDR_OK;
}
