/* The writers: setpoints.csv parses back to the table's integers (ticks and events), setpoints.json is valid JSON
 * with the documented key order, the header's metadata and the same integers, output is byte-for-byte stable, and
 * tldr_export_write_files leaves the three files under their documented names. */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "export/export.h"
#include "sources.h"
#include "tap.h"

static char *write_mem(tldr_status (*fn)(const tldr_export_table *, FILE *, tldr_error *), const tldr_export_table *t,
                       size_t *len)
{
    char *buf = NULL;
    FILE *f = open_memstream(&buf, len);
    tldr_status st = fn(t, f, NULL);
    fclose(f);
    if (st != TLDR_OK) {
        free(buf);
        return NULL;
    }
    return buf;
}

/* ---- CSV ---- */

static int col(char **names, int n, const char *want)
{
    for (int i = 0; i < n; i++)
        if (strcmp(names[i], want) == 0) return i;
    return -1;
}

/* Splits one line at commas in place. */
static int split(char *line, char **field, int cap)
{
    int n = 0;
    line[strcspn(line, "\r\n")] = '\0';
    for (char *p = line; n < cap;) {
        field[n++] = p;
        char *c = strchr(p, ',');
        if (!c) break;
        *c = '\0';
        p = c + 1;
    }
    return n;
}

static void test_csv(const tldr_export_table *t)
{
    const tldr_player_table *p = tldr_export_table_player(t);
    const int R = (int)p->rods;
    size_t len;
    char *csv = write_mem(tldr_export_write_csv, t, &len);
    if (!tap_ok(csv != NULL, "CSV written (%zu bytes)", len)) return;
    char *save = NULL, *line = strtok_r(csv, "\n", &save);
    char *names[256], *field[256];
    const int ncol = split(line, names, 256);
    char want[64];
    int c_kind = col(names, ncol, "knot"), c_index = col(names, ncol, "index"), c_tus = col(names, ncol, "t [us]"),
        c_phase = col(names, ncol, "phase"), c_theta = col(names, ncol, "theta [urad]"), c_l[32], c_v[32], c_f[32],
        c_c[32], c_lm[32], c_vm[32], c_fn[32];
    int cols_ok = c_kind == 0 && c_index >= 0 && c_tus >= 0 && c_phase >= 0 && c_theta >= 0 && ncol == 7 + 7 * R;
    for (int r = 0; r < R; r++) {
        snprintf(want, sizeof want, "l_%d [um]", r);
        c_l[r] = col(names, ncol, want);
        snprintf(want, sizeof want, "v_%d [count]", r);
        c_v[r] = col(names, ncol, want);
        snprintf(want, sizeof want, "f_%d [count]", r);
        c_f[r] = col(names, ncol, want);
        snprintf(want, sizeof want, "contact_%d", r);
        c_c[r] = col(names, ncol, want);
        snprintf(want, sizeof want, "l_%d [m]", r);
        c_lm[r] = col(names, ncol, want);
        snprintf(want, sizeof want, "v_%d [m/s]", r);
        c_vm[r] = col(names, ncol, want);
        snprintf(want, sizeof want, "f_%d [N]", r);
        c_fn[r] = col(names, ncol, want);
        cols_ok &= c_l[r] > 0 && c_v[r] > 0 && c_f[r] > 0 && c_c[r] > 0 && c_lm[r] > 0 && c_vm[r] > 0 && c_fn[r] > 0;
    }
    tap_ok(cols_ok, "CSV: one header line with the documented %d columns, units in the names", ncol);
    int rows = 0, ticks = 0, sides = 0, same = 1, si = 1, ordered = 1;
    long prev_t = -1;
    while ((line = strtok_r(NULL, "\n", &save))) {
        if (split(line, field, 256) != ncol) {
            same = 0;
            break;
        }
        rows++;
        const long idx = strtol(field[c_index], NULL, 10), tus = strtol(field[c_tus], NULL, 10);
        ordered &= tus >= prev_t;
        prev_t = tus;
        const int32_t *l;
        const int16_t *v, *f;
        uint32_t contact, phase, t_us;
        int32_t theta;
        if (strcmp(field[c_kind], "tick") == 0) {
            ticks++;
            l = p->l_um + idx * R;
            v = p->v + idx * R;
            f = p->f + idx * R;
            contact = p->contact[idx];
            phase = p->phase[idx];
            theta = p->theta_urad[idx];
            t_us = idx + 1 < (long)p->samples ? (uint32_t)idx * p->tick_us : p->duration_us;
        } else {
            const long rec = idx * 2 + (strcmp(field[c_kind], "after") == 0);
            sides++;
            l = p->event_l_um + rec * R;
            v = p->event_v + rec * R;
            f = p->event_f + rec * R;
            contact = p->event_contact[rec];
            phase = p->event_phase[rec];
            theta = p->event_theta_urad[rec];
            t_us = p->event_t_us[idx];
        }
        uint32_t mask = 0;
        for (int r = 0; r < R; r++) {
            const long lv = strtol(field[c_l[r]], NULL, 10), vv = strtol(field[c_v[r]], NULL, 10),
                       fv = strtol(field[c_f[r]], NULL, 10);
            same &= lv == l[r] && vv == v[r] && fv == f[r];
            if (strtol(field[c_c[r]], NULL, 10)) mask |= 1u << r;
            si &= strtod(field[c_lm[r]], NULL) == l[r] / 1e6 &&
                  strtod(field[c_vm[r]], NULL) == (double)v[r] * p->v_lsb_nmps / 1e9 &&
                  strtod(field[c_fn[r]], NULL) == (double)f[r] * p->f_lsb_uN / 1e6;
        }
        same &= mask == contact && (uint32_t)strtol(field[c_phase], NULL, 10) == phase &&
                strtol(field[c_theta], NULL, 10) == theta && (uint32_t)tus == t_us;
    }
    tap_ok(rows == (int)(p->samples + 2 * p->events) && ticks == (int)p->samples && sides == (int)(2 * p->events),
           "CSV: a row per tick (%d) and two per event (%d)", ticks, sides);
    tap_ok(same, "CSV round trip: parsed, every integer equals the table's (ticks, events, contact bits)");
    tap_ok(si, "CSV: the SI columns read back to exactly count x scale");
    tap_ok(ordered, "CSV: rows in time order");
    free(csv);
}

/* ---- JSON ---- */

static const char *ws(const char *s)
{
    while (*s == ' ' || *s == '\n' || *s == '\t' || *s == '\r') s++;
    return s;
}

/* A recursive-descent JSON checker: returns the end of one value, NULL if malformed. */
static const char *value(const char *s, int depth)
{
    s = ws(s);
    if (depth > 32) return NULL;
    if (*s == '{' || *s == '[') {
        const char close = *s == '{' ? '}' : ']';
        const int obj = *s == '{';
        s = ws(s + 1);
        if (*s == close) return s + 1;
        for (;;) {
            if (obj) {
                s = value(s, depth + 1);
                if (!s || s[-1] != '"') return NULL; /* keys are strings */
                s = ws(s);
                if (*s++ != ':') return NULL;
            }
            s = value(s, depth + 1);
            if (!s) return NULL;
            s = ws(s);
            if (*s == close) return s + 1;
            if (*s++ != ',') return NULL;
        }
    }
    if (*s == '"') {
        for (s++; *s && *s != '"'; s++)
            if (*s == '\\') s++;
        return *s == '"' ? s + 1 : NULL;
    }
    if (strncmp(s, "true", 4) == 0 || strncmp(s, "null", 4) == 0) return s + 4;
    if (strncmp(s, "false", 5) == 0) return s + 5;
    char *end;
    strtod(s, &end);
    return end > s && (*s == '-' || isdigit((unsigned char)*s)) ? end : NULL;
}

/* Reads n integers following "key": (brackets and commas skipped). */
static int read_ints(const char *json, const char *key, long *out, size_t n)
{
    char k[64];
    snprintf(k, sizeof k, "\n  \"%s\": ", key);
    const char *s = strstr(json, k);
    if (!s) return 0;
    s += strlen(k);
    for (size_t i = 0; i < n; i++) {
        while (*s == '[' || *s == ']' || *s == ',' || *s == ' ' || *s == '\n') s++;
        char *end;
        out[i] = strtol(s, &end, 10);
        if (end == s) return 0;
        s = end;
    }
    return 1;
}

static void test_json(const tldr_export_table *t)
{
    const tldr_player_table *p = tldr_export_table_player(t);
    size_t len, len2;
    char *json = write_mem(tldr_export_write_json, t, &len), *again = write_mem(tldr_export_write_json, t, &len2);
    if (!tap_ok(json && again, "JSON written (%zu bytes)", len)) return;
    const char *end = value(json, 0);
    tap_ok(end && *ws(end) == '\0', "JSON: one valid value");
    tap_ok(len == len2 && memcmp(json, again, len) == 0, "JSON: writing twice gives the same bytes");
    static const char *const order[] = {
        "format", "format_version", "name", "identifier", "rods", "samples", "rate_hz", "tick_us", "duration_us",
        "t0_s", "tf_s", "l_lsb_um", "v_lsb_nmps", "f_lsb_uN", "theta_lsb_urad", "l_max_m", "v_max_mps", "f_max_N",
        "crc32", "quantisation", "events", "phase", "contact", "theta_urad", "l_um", "v", "f"};
    const char *at = json;
    int in_order = 1;
    for (size_t i = 0; i < sizeof order / sizeof order[0]; i++) {
        char k[64];
        snprintf(k, sizeof k, "\n  \"%s\": ", order[i]);
        const char *q = strstr(at, k);
        in_order &= q != NULL;
        if (q) at = q;
    }
    tap_ok(in_order, "JSON: the top-level keys in the documented order");
    char crc[32];
    snprintf(crc, sizeof crc, "\"crc32\": \"0x%08x\"", (unsigned)p->crc32);
    long meta[6];
    tap_ok(strstr(json, crc) && read_ints(json, "tick_us", meta, 1) && meta[0] == (long)p->tick_us &&
               read_ints(json, "v_lsb_nmps", meta + 1, 1) && meta[1] == (long)p->v_lsb_nmps &&
               read_ints(json, "f_lsb_uN", meta + 2, 1) && meta[2] == (long)p->f_lsb_uN &&
               read_ints(json, "format_version", meta + 3, 1) && meta[3] == (long)TLDR_PLAYER_FORMAT_VERSION,
           "JSON: version, tick, scales and CRC as in the header");
    const size_t n = (size_t)p->samples * p->rods;
    long *a = malloc(n * sizeof *a);
    int same = read_ints(json, "l_um", a, n);
    for (size_t i = 0; same && i < n; i++) same &= a[i] == p->l_um[i];
    int same_v = read_ints(json, "v", a, n);
    for (size_t i = 0; same_v && i < n; i++) same_v &= a[i] == p->v[i];
    int same_f = read_ints(json, "f", a, n);
    for (size_t i = 0; same_f && i < n; i++) same_f &= a[i] == p->f[i];
    int same_c = read_ints(json, "contact", a, p->samples);
    for (size_t i = 0; same_c && i < p->samples; i++) same_c &= (uint32_t)a[i] == p->contact[i];
    tap_ok(same && same_v && same_f && same_c, "JSON: the arrays hold the table's integers");
    char ev[64];
    snprintf(ev, sizeof ev, "\"t_us\": %u,\n      \"tick\": %u,", (unsigned)p->event_t_us[0],
             (unsigned)p->event_tick[0]);
    tap_ok(strstr(json, ev) && strstr(json, "\"what\": \"phase boundary\""), "JSON: events with time, tick, name");
    free(a);
    free(json);
    free(again);
}

static void test_files(const tldr_export_table *t)
{
    char dir[] = "/tmp/tldr_export_files_XXXXXX";
    if (!tap_ok(mkdtemp(dir) != NULL, "a temporary folder")) return;
    char sub[256], path[512];
    snprintf(sub, sizeof sub, "%s/results/smooth10", dir);
    tldr_error err = {0};
    tldr_status st = tldr_export_write_files(t, TLDR_EXPORT_FORMAT_ALL, sub, &err);
    tap_ok(st == TLDR_OK, "write_files: header, CSV and JSON into a new folder %s", st ? err.msg : "");
    static const char *const names[3] = {"schedule_smooth10.h", "setpoints.csv", "setpoints.json"};
    int present = 0;
    for (int i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/%s", sub, names[i]);
        present += access(path, R_OK) == 0;
        unlink(path);
    }
    tap_ok(present == 3, "write_files: %s, %s, %s", names[0], names[1], names[2]);
    char name[64];
    tap_ok(strcmp(tldr_export_file_name(t, TLDR_EXPORT_FORMAT_HEADER, name, sizeof name), names[0]) == 0,
           "file name of the header format");
    rmdir(sub);
    snprintf(path, sizeof path, "%s/results", dir);
    rmdir(path);
    rmdir(dir);
}

int main(void)
{
    tldr_export_source src;
    tldr_export_settings set;
    tldr_export_table *t = NULL;
    smooth10_source(&src);
    tldr_export_settings_default(&set);
    set.rate_hz = 100;
    if (tap_ok(tldr_export_build(&t, &src, &set, NULL) == TLDR_OK, "smooth10 at 100 Hz")) {
        test_csv(t);
        test_json(t);
        test_files(t);
    }
    tldr_export_table_free(t);
    return tap_done();
}
