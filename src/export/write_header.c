/* schedule_<name>.h: the table as C99 static const arrays and one tldr_player_table (docs/export-format.md). */
#include <ctype.h>
#include <string.h>

#include "export/table.h"

/* A C string literal: quotes, backslashes and anything outside printable ASCII escaped (octal, 3 digits). */
static void c_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
        else if (c < 0x20 || c >= 0x7f || c == '?') fprintf(f, "\\%03o", c); /* '?': no trigraphs */
        else fputc(c, f);
    }
    fputc('"', f);
}

static void upper(const char *s, char *out, size_t n)
{
    size_t i = 0;
    for (; s[i] && i + 1 < n; i++) out[i] = (char)toupper((unsigned char)s[i]);
    out[i] = '\0';
}

/* One row of `per` values per line, each line starting with its row index as a comment. */
static void array_i32(FILE *f, const char *id, const char *field, const int32_t *a, uint32_t rows, uint32_t per)
{
    fprintf(f, "static const int32_t %s_%s[%uu * %uu] = {\n", id, field, (unsigned)rows, (unsigned)per);
    for (uint32_t i = 0; i < rows; i++) {
        fprintf(f, "    /* %u */", (unsigned)i);
        for (uint32_t j = 0; j < per; j++) fprintf(f, " %ld,", (long)a[i * per + j]);
        fputc('\n', f);
    }
    fputs("};\n", f);
}

static void array_i16(FILE *f, const char *id, const char *field, const int16_t *a, uint32_t rows, uint32_t per)
{
    fprintf(f, "static const int16_t %s_%s[%uu * %uu] = {\n", id, field, (unsigned)rows, (unsigned)per);
    for (uint32_t i = 0; i < rows; i++) {
        fprintf(f, "    /* %u */", (unsigned)i);
        for (uint32_t j = 0; j < per; j++) fprintf(f, " %d,", (int)a[i * per + j]);
        fputc('\n', f);
    }
    fputs("};\n", f);
}

/* Ten values a line, decimal or (contact masks) hexadecimal. */
static void array_u32(FILE *f, const char *id, const char *field, const uint32_t *a, uint32_t n, int hex)
{
    fprintf(f, "static const uint32_t %s_%s[%uu] = {", id, field, (unsigned)n);
    for (uint32_t i = 0; i < n; i++) {
        if (i % 10 == 0) fputs("\n   ", f);
        if (hex) fprintf(f, " 0x%08xu,", (unsigned)a[i]);
        else fprintf(f, " %uu,", (unsigned)a[i]);
    }
    fputs("\n};\n", f);
}

static void array_s32(FILE *f, const char *id, const char *field, const int32_t *a, uint32_t n)
{
    fprintf(f, "static const int32_t %s_%s[%uu] = {", id, field, (unsigned)n);
    for (uint32_t i = 0; i < n; i++) {
        if (i % 10 == 0) fputs("\n   ", f);
        fprintf(f, " %ld,", (long)a[i]);
    }
    fputs("\n};\n", f);
}

static void array_u8(FILE *f, const char *id, const char *field, const uint8_t *a, uint32_t n)
{
    fprintf(f, "static const uint8_t %s_%s[%uu] = {", id, field, (unsigned)n);
    for (uint32_t i = 0; i < n; i++) {
        if (i % 20 == 0) fputs("\n   ", f);
        fprintf(f, " %u,", (unsigned)a[i]);
    }
    fputs("\n};\n", f);
}

tldr_status tldr_export_write_header(const tldr_export_table *t, FILE *f, tldr_error *err)
{
    const tldr_player_table *p = &t->player;
    const tldr_export_budget *b = &t->budget;
    const char *id = t->ident;
    const uint32_t R = p->rods, N = p->samples, E = p->events;
    char ID[TLDR_EXPORT_NAME_LEN];
    upper(id, ID, sizeof ID);

    fprintf(f, "/* schedule_%s.h: rod setpoint table %s for tldr_player.h (tldropt export, format %u).\n", id, id,
            (unsigned)p->format_version);
    fprintf(f, " * %u rods, %u samples at %g Hz (tick %u us) over %u us of the plan (t = %.9g .. %.9g s), %u "
            "events.\n", (unsigned)R, (unsigned)N, b->rate_hz, (unsigned)p->tick_us, (unsigned)p->duration_us,
            t->t0_s, t->tf_s, (unsigned)E);
    fprintf(f, " * Units: extension um (int32); velocity %u nm/s per count (int16); force %u uN per count (int16);\n"
            " * roll angle urad (int32). Arrays are sample-major, [sample * rods + rod]; event records come in pairs\n"
            " * (0: just before the event, 1: just after), [(event * 2 + side) * rods + rod].\n",
            (unsigned)p->v_lsb_nmps, (unsigned)p->f_lsb_uN);
    fprintf(f, " * Player vs plan at %d times: extension %.3g um, velocity %.3g mm/s, force %.3g N\n"
            " * (bounds %.3g um, %.3g mm/s, %.3g N).\n", b->points, b->extension_max_um, b->velocity_max_mmps,
            b->force_max_N, b->extension_bound_um, b->velocity_bound_mmps, b->force_bound_N);
    fprintf(f, " * Everything here is static: include this file in one .c file, and play it with\n"
            " *     tldr_player player;  tldr_player_init(&player, &%s_table);\n"
            " * Format: tldropt's docs/export-format.md. Generated: an edit breaks the CRC. */\n", id);
    fprintf(f, "#ifndef SCHEDULE_%s_H\n#define SCHEDULE_%s_H\n\n#include <stdint.h>\n\n#include \"tldr_player.h\"\n\n",
            ID, ID);
    fprintf(f, "#define %s_FORMAT_VERSION %uu\n", ID, (unsigned)p->format_version);
    fprintf(f, "#define %s_RODS %uu\n", ID, (unsigned)R);
    fprintf(f, "#define %s_SAMPLES %uu\n", ID, (unsigned)N);
    fprintf(f, "#define %s_EVENTS %uu\n", ID, (unsigned)E);
    fprintf(f, "#define %s_TICK_US %uu\n", ID, (unsigned)p->tick_us);
    fprintf(f, "#define %s_DURATION_US %uu\n", ID, (unsigned)p->duration_us);
    fprintf(f, "#define %s_L_LSB_UM 1u       /* extension: um per count */\n", ID);
    fprintf(f, "#define %s_V_LSB_NMPS %uu   /* velocity: nm/s per count */\n", ID, (unsigned)p->v_lsb_nmps);
    fprintf(f, "#define %s_F_LSB_UN %uu     /* force: uN per count */\n", ID, (unsigned)p->f_lsb_uN);
    fprintf(f, "#define %s_THETA_LSB_URAD 1u /* roll angle: urad per count */\n", ID);
    fprintf(f, "#define %s_CRC32 0x%08xu\n\n", ID, (unsigned)p->crc32);

    array_i32(f, id, "l_um", p->l_um, N, R);
    array_i16(f, id, "v", p->v, N, R);
    array_i16(f, id, "f", p->f, N, R);
    array_s32(f, id, "theta_urad", p->theta_urad, N);
    array_u32(f, id, "contact", p->contact, N, 1);
    array_u8(f, id, "phase", p->phase, N);
    if (E > 0) {
        array_u32(f, id, "event_t_us", p->event_t_us, E, 0);
        array_u32(f, id, "event_tick", p->event_tick, E, 0);
        array_u8(f, id, "event_phase", p->event_phase, 2 * E);
        array_u32(f, id, "event_contact", p->event_contact, 2 * E, 1);
        array_s32(f, id, "event_theta_urad", p->event_theta_urad, 2 * E);
        array_i32(f, id, "event_l_um", p->event_l_um, 2 * E, R);
        array_i16(f, id, "event_v", p->event_v, 2 * E, R);
        array_i16(f, id, "event_f", p->event_f, 2 * E, R);
        fprintf(f, "static const char *const %s_event_what[%uu] = {\n", id, (unsigned)E);
        for (uint32_t e = 0; e < E; e++) {
            fputs("    ", f);
            c_string(f, p->event_what[e]);
            fputs(",\n", f);
        }
        fputs("};\n", f);
    }

    fprintf(f, "\nstatic const tldr_player_table %s_table = {\n", id);
    fprintf(f, "    .format_version = %s_FORMAT_VERSION,\n    .crc32 = %s_CRC32,\n", ID, ID);
    fprintf(f, "    .rods = %s_RODS,\n    .samples = %s_SAMPLES,\n    .events = %s_EVENTS,\n", ID, ID, ID);
    fprintf(f, "    .tick_us = %s_TICK_US,\n    .duration_us = %s_DURATION_US,\n", ID, ID);
    fprintf(f, "    .v_lsb_nmps = %s_V_LSB_NMPS,\n    .f_lsb_uN = %s_F_LSB_UN,\n", ID, ID);
    static const char *const tick_fields[] = {"l_um", "v", "f", "theta_urad", "contact", "phase"};
    for (size_t i = 0; i < sizeof tick_fields / sizeof tick_fields[0]; i++)
        fprintf(f, "    .%s = %s_%s,\n", tick_fields[i], id, tick_fields[i]);
    static const char *const event_fields[] = {"event_t_us",       "event_tick", "event_phase", "event_contact",
                                               "event_theta_urad", "event_l_um", "event_v",     "event_f",
                                               "event_what"};
    for (size_t i = 0; i < sizeof event_fields / sizeof event_fields[0]; i++) {
        if (E > 0) fprintf(f, "    .%s = %s_%s,\n", event_fields[i], id, event_fields[i]);
        else fprintf(f, "    .%s = 0,\n", event_fields[i]);
    }
    fputs("    .name = ", f);
    c_string(f, t->name);
    fputs(",\n};\n\n#endif\n", f);
    if (ferror(f)) return tldr_error_set(err, TLDR_ERR_IO, "export: writing schedule_%s.h failed", id);
    return TLDR_OK;
}
