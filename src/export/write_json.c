/* setpoints.json: the header's metadata and arrays for tooling, fixed key order, one sample per line
 * (docs/export-format.md). */
#include "core/json.h"
#include "export/table.h"

static void key(FILE *f, int indent, const char *k)
{
    fprintf(f, "%*s\"%s\": ", indent, "", k);
}

static void key_u(FILE *f, int indent, const char *k, unsigned long v)
{
    key(f, indent, k);
    fprintf(f, "%lu,\n", v);
}

static void key_num(FILE *f, int indent, const char *k, double v)
{
    key(f, indent, k);
    tldr_json_number(f, v);
    fputs(",\n", f);
}

static void row_i32(FILE *f, const int32_t *a, uint32_t n)
{
    fputc('[', f);
    for (uint32_t i = 0; i < n; i++) fprintf(f, i ? ", %ld" : "%ld", (long)a[i]);
    fputc(']', f);
}

static void row_i16(FILE *f, const int16_t *a, uint32_t n)
{
    fputc('[', f);
    for (uint32_t i = 0; i < n; i++) fprintf(f, i ? ", %d" : "%d", (int)a[i]);
    fputc(']', f);
}

/* A [rows][per] array, one row per line. */
static void matrix_i32(FILE *f, const char *k, const int32_t *a, uint32_t rows, uint32_t per, int last)
{
    key(f, 2, k);
    fputs("[\n", f);
    for (uint32_t i = 0; i < rows; i++) {
        fputs("    ", f);
        row_i32(f, a + (size_t)i * per, per);
        fputs(i + 1 < rows ? ",\n" : "\n", f);
    }
    fputs(last ? "  ]\n" : "  ],\n", f);
}

static void matrix_i16(FILE *f, const char *k, const int16_t *a, uint32_t rows, uint32_t per, int last)
{
    key(f, 2, k);
    fputs("[\n", f);
    for (uint32_t i = 0; i < rows; i++) {
        fputs("    ", f);
        row_i16(f, a + (size_t)i * per, per);
        fputs(i + 1 < rows ? ",\n" : "\n", f);
    }
    fputs(last ? "  ]\n" : "  ],\n", f);
}

static void list_u32(FILE *f, const char *k, const uint32_t *a, uint32_t n)
{
    key(f, 2, k);
    fputc('[', f);
    for (uint32_t i = 0; i < n; i++) fprintf(f, i ? ", %lu" : "%lu", (unsigned long)a[i]);
    fputs("],\n", f);
}

static void event_side(FILE *f, const tldr_player_table *p, uint32_t e, uint32_t side)
{
    const uint32_t rec = e * 2 + side, R = p->rods;
    fprintf(f, "      \"%s\": {\"phase\": %u, \"contact\": %lu, \"theta_urad\": %ld, \"l_um\": ",
            side ? "after" : "before", (unsigned)p->event_phase[rec], (unsigned long)p->event_contact[rec],
            (long)p->event_theta_urad[rec]);
    row_i32(f, p->event_l_um + rec * R, R);
    fputs(", \"v\": ", f);
    row_i16(f, p->event_v + rec * R, R);
    fputs(", \"f\": ", f);
    row_i16(f, p->event_f + rec * R, R);
    fputs(side ? "}\n" : "},\n", f);
}

tldr_status tldr_export_write_json(const tldr_export_table *t, FILE *f, tldr_error *err)
{
    const tldr_player_table *p = &t->player;
    const uint32_t R = p->rods, N = p->samples, E = p->events;
    fputs("{\n", f);
    key(f, 2, "format");
    fputs("\"tldropt setpoints\",\n", f);
    key_u(f, 2, "format_version", p->format_version);
    key(f, 2, "name");
    tldr_json_string(f, t->name);
    fputs(",\n", f);
    key(f, 2, "identifier");
    tldr_json_string(f, t->ident);
    fputs(",\n", f);
    key_u(f, 2, "rods", R);
    key_u(f, 2, "samples", N);
    key_num(f, 2, "rate_hz", 1e6 / p->tick_us);
    key_u(f, 2, "tick_us", p->tick_us);
    key_u(f, 2, "duration_us", p->duration_us);
    key_num(f, 2, "t0_s", t->t0_s);
    key_num(f, 2, "tf_s", t->tf_s);
    key_u(f, 2, "l_lsb_um", 1);
    key_u(f, 2, "v_lsb_nmps", p->v_lsb_nmps);
    key_u(f, 2, "f_lsb_uN", p->f_lsb_uN);
    key_u(f, 2, "theta_lsb_urad", 1);
    key_num(f, 2, "l_max_m", t->l_max_m);
    key_num(f, 2, "v_max_mps", t->v_max_mps);
    key_num(f, 2, "f_max_N", t->f_max_N);
    key(f, 2, "crc32");
    fprintf(f, "\"0x%08x\",\n", (unsigned)p->crc32);
    key(f, 2, "quantisation");
    tldr_export_budget_write_json(&t->budget, f, 2);
    fputs(",\n", f);
    key(f, 2, "events");
    fputs(E ? "[\n" : "[],\n", f);
    for (uint32_t e = 0; e < E; e++) {
        fputs("    {\n      \"what\": ", f);
        tldr_json_string(f, p->event_what[e]);
        fputs(",\n      \"t_s\": ", f);
        tldr_json_number(f, t->event_t_s[e]);
        fprintf(f, ",\n      \"t_us\": %lu,\n      \"tick\": %lu,\n", (unsigned long)p->event_t_us[e],
                (unsigned long)p->event_tick[e]);
        event_side(f, p, e, 0);
        event_side(f, p, e, 1);
        fputs(e + 1 < E ? "    },\n" : "    }\n  ],\n", f);
    }
    key(f, 2, "phase");
    fputc('[', f);
    for (uint32_t i = 0; i < N; i++) fprintf(f, i ? ", %u" : "%u", (unsigned)p->phase[i]);
    fputs("],\n", f);
    list_u32(f, "contact", p->contact, N);
    key(f, 2, "theta_urad");
    row_i32(f, p->theta_urad, N);
    fputs(",\n", f);
    matrix_i32(f, "l_um", p->l_um, N, R, 0);
    matrix_i16(f, "v", p->v, N, R, 0);
    matrix_i16(f, "f", p->f, N, R, 1);
    fputs("}\n", f);
    if (ferror(f)) return tldr_error_set(err, TLDR_ERR_IO, "export: writing setpoints.json failed");
    return TLDR_OK;
}
