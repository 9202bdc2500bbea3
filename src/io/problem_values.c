/* Typed reads of YAML nodes with precise messages; see problem_values.h.
 * The aim is that every typo produces a message naming the full key path, what was expected and what was found. */
#include "io/problem_values.h"

#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "io/scalar.h"

tldr_status pv_fail(const pv_ctx *c, int line, int col, const char *fmt, ...)
{
    char msg[TLDR_ERROR_MSG_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return tldr_error_set(c->err, TLDR_ERR_INPUT, "%s:%d:%d: %s", c->file, line, col, msg);
}

/* Copies scalar text for a message: at most 60 characters, control bytes and quotes escaped, so a hostile or
 * binary value cannot garble the terminal or the one-line message. */
static void quote_text(const char *text, size_t len, char *buf, size_t size)
{
    size_t o = 0;
    for (size_t i = 0; i < len && o + 8 < size; i++) {
        unsigned char ch = (unsigned char)text[i];
        if (i == 60) {
            o += (size_t)snprintf(buf + o, size - o, "...");
            break;
        }
        if (ch < 0x20 || ch == 0x7F || ch == '"' || ch == '\\')
            o += (size_t)snprintf(buf + o, size - o, "\\x%02X", ch);
        else
            buf[o++] = (char)ch;
    }
    buf[o] = '\0';
}

/* Bounded concatenation; a path too long for the buffer is cut, which only shortens a message. */
static void append(char *dst, size_t size, const char *src)
{
    size_t o = strlen(dst);
    while (*src && o + 1 < size) dst[o++] = *src++;
    dst[o] = '\0';
}

/* What the user wrote, for "(got ...)": plain text as is, quoted text in quotes, containers by kind. */
static void describe(const yt_node *v, char *buf, size_t size)
{
    char text[256];
    if (v->kind == YT_MAPPING) {
        snprintf(buf, size, "a mapping");
    } else if (v->kind == YT_SEQUENCE) {
        snprintf(buf, size, "a list");
    } else if (v->plain) {
        quote_text(v->text, v->len, buf, size);
    } else {
        quote_text(v->text, v->len, text, sizeof text);
        snprintf(buf, size, "the quoted string \"%s\"", text);
    }
}

static void list_names(const char *const *names, size_t count, char *buf, size_t size)
{
    size_t o = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < count && o < size; i++)
        o += (size_t)snprintf(buf + o, size - o, "%s%s", i ? ", " : "", names[i]);
}

/* Levenshtein distance, for "did you mean"; long strings are never close to our short key names. */
static size_t edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 63 || lb > 63) return 64;
    size_t row[64];
    for (size_t j = 0; j <= lb; j++) row[j] = j;
    for (size_t i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t up = row[j];
            size_t best = diag + (a[i - 1] != b[j - 1]);
            if (up + 1 < best) best = up + 1;
            if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

/* " (did you mean \"x\"?)" when one candidate is within two edits (and shorter edits than its length), else "". */
static void suggest(const char *text, const name_table *a, const name_table *b, char *buf, size_t size)
{
    const char *best = NULL;
    size_t best_d = 3;
    const name_table *tables[2] = {a, b};
    for (int t = 0; t < 2; t++) {
        if (!tables[t]) continue;
        for (size_t i = 0; i < tables[t]->count; i++) {
            const char *cand = tables[t]->names[i];
            size_t d = edit_distance(text, cand);
            if (d < best_d && d < strlen(cand)) {
                best = cand;
                best_d = d;
            }
        }
    }
    if (best)
        snprintf(buf, size, " (did you mean \"%s\"?)", best);
    else
        buf[0] = '\0';
}

tldr_status pv_section(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path,
                       const char *const *keys, size_t nkeys)
{
    if (value->kind == YT_MAPPING) return TLDR_OK;
    char list[256], got[300];
    list_names(keys, nkeys, list, sizeof list);
    if (yt_is_null(value))
        return pv_fail(c, key->line, key->col, "%s has no value; expected a mapping with keys %s", path, list);
    describe(value, got, sizeof got);
    return pv_fail(c, value->line, value->col, "%s must be a mapping with keys %s (got %s)", path, list, got);
}

tldr_status pv_key(const pv_ctx *c, const yt_node *map, size_t pair, const char *parent, const char *const *keys,
                   size_t nkeys, const yt_node **seen, size_t *index, char *path)
{
    const yt_node *key = map->items[2 * pair];
    const char *where = parent[0] ? parent : "the top level";
    /* quoted keys are refused as well: "mass" and mass would be two spellings of one key, and a quoted key can
     * hold characters (spaces, NUL, newlines) that no key has */
    if (key->kind != YT_SCALAR || yt_is_null(key) || !key->plain) {
        char got[300];
        describe(key, got, sizeof got);
        return pv_fail(c, key->line, key->col, "keys in %s must be plain words (got %s as a key)", where,
                       key->kind == YT_SCALAR && key->plain ? "an empty key" : got);
    }
    char shown[256];
    quote_text(key->text, key->len, shown, sizeof shown);
    path[0] = '\0';
    append(path, PV_PATH_LEN, parent);
    if (parent[0]) append(path, PV_PATH_LEN, ".");
    append(path, PV_PATH_LEN, shown);

    for (size_t i = 0; i < pair; i++) {
        const yt_node *prev = map->items[2 * i];
        if (prev->kind == YT_SCALAR && prev->len == key->len && memcmp(prev->text, key->text, key->len) == 0)
            return pv_fail(c, key->line, key->col, "duplicate key %s (first given at %d:%d)", path, prev->line,
                           prev->col);
    }
    for (size_t i = 0; i < nkeys; i++) {
        if (strlen(keys[i]) == key->len && strcmp(keys[i], key->text) == 0) {
            *index = i;
            seen[i] = key;
            return TLDR_OK;
        }
    }
    char list[256], hint[96];
    list_names(keys, nkeys, list, sizeof list);
    name_table table = {keys, nkeys};
    suggest(key->text, &table, NULL, hint, sizeof hint);
    return pv_fail(c, key->line, key->col, "unknown key %s%s; accepted keys in %s: %s", path, hint, where, list);
}

/* Shared front part of the scalar readers: a missing value points at the key, a container or quoted string at
 * the value. Returns TLDR_OK when value is a plain, non-null scalar. */
static tldr_status want_plain(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path,
                              const char *expected)
{
    if (yt_is_null(value)) return pv_fail(c, key->line, key->col, "%s has no value; expected %s", path, expected);
    if (value->kind == YT_SCALAR && value->plain) return TLDR_OK;
    char got[300];
    describe(value, got, sizeof got);
    return pv_fail(c, value->line, value->col, "%s must be %s (got %s%s)", path, expected, got,
                   value->kind == YT_SCALAR ? "; remove the quotes" : "");
}

tldr_status pv_number(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path, const char *unit,
                      double *out)
{
    char expected[64], got[300];
    snprintf(expected, sizeof expected, "a number%s%s", unit ? " in " : "", unit ? unit : "");
    tldr_status st = want_plain(c, key, value, path, expected);
    if (st != TLDR_OK) return st;
    describe(value, got, sizeof got);
    switch (scalar_number(value->text, value->len, out)) {
    case SCALAR_OK: return TLDR_OK;
    case SCALAR_NON_FINITE:
        return pv_fail(c, value->line, value->col, "%s must be a finite number (got %s)", path, got);
    case SCALAR_OUT_OF_RANGE:
        return pv_fail(c, value->line, value->col, "%s is too large for a double (got %s)", path, got);
    case SCALAR_LEADING_ZERO:
        return pv_fail(c, value->line, value->col,
                       "%s must be written without leading zeros (got %s, which YAML 1.1 reads as octal)", path, got);
    default:
        /* "25 kg", "3 m": the unit is fixed by the key, so only the number belongs there */
        if (unit && strchr(value->text, ' '))
            return pv_fail(c, value->line, value->col, "%s must be %s (got %s; write the number only, in %s)", path,
                           expected, got, unit);
        return pv_fail(c, value->line, value->col, "%s must be %s (got %s)", path, expected, got);
    }
}

tldr_status pv_ranged(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path,
                      const pv_range *r, double *out)
{
    double x;
    tldr_status st = pv_number(c, key, value, path, r->unit, &x);
    if (st != TLDR_OK) return st;
    if (x >= r->lo && x <= r->hi) {
        *out = x;
        return TLDR_OK;
    }
    char got[300];
    describe(value, got, sizeof got);
    const char *sp = r->unit ? " " : "", *unit = r->unit ? r->unit : "";
    if (r->lo > 0 && x <= 0) return pv_fail(c, value->line, value->col, "%s must be > 0%s%s (got %s)", path, sp, unit, got);
    if (r->lo == 0 && x < 0) return pv_fail(c, value->line, value->col, "%s must be >= 0%s%s (got %s)", path, sp, unit, got);
    return pv_fail(c, value->line, value->col, "%s must be in the range %.10g .. %.10g%s%s (got %s)", path, r->lo, r->hi,
                   sp, unit, got);
}

tldr_status pv_int(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path, int lo, int hi,
                   int *out)
{
    char range[64], got[300];
    if (hi == INT_MAX)
        snprintf(range, sizeof range, "an integer >= %d", lo);
    else
        snprintf(range, sizeof range, "an integer in %d..%d", lo, hi);
    tldr_status st = want_plain(c, key, value, path, range);
    if (st != TLDR_OK) return st;
    describe(value, got, sizeof got);
    long v = 0;
    switch (scalar_integer(value->text, value->len, &v)) {
    case SCALAR_OK:
        if (v < lo || v > hi) break;
        *out = (int)v;
        return TLDR_OK;
    case SCALAR_NON_FINITE:
    case SCALAR_OUT_OF_RANGE: break;
    case SCALAR_LEADING_ZERO:
        return pv_fail(c, value->line, value->col,
                       "%s must be written without leading zeros (got %s, which YAML 1.1 reads as octal)", path, got);
    case SCALAR_NOT_INTEGER:
        return pv_fail(c, value->line, value->col, "%s must be an integer, not a fraction or exponent (got %s)", path,
                       got);
    case SCALAR_NOT_NUMBER: return pv_fail(c, value->line, value->col, "%s must be %s (got %s)", path, range, got);
    }
    return pv_fail(c, value->line, value->col, "%s must be %s (got %s)", path, range, got);
}

tldr_status pv_bool(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path, int *out)
{
    const char *expected = "true or false";
    tldr_status st = want_plain(c, key, value, path, expected);
    if (st != TLDR_OK) return st;
    if (strlen(value->text) == value->len && scalar_bool(value->text, out)) return TLDR_OK;
    char got[300];
    describe(value, got, sizeof got);
    return pv_fail(c, value->line, value->col, "%s must be %s (got %s)", path, expected, got);
}

static int find_name(const name_table *t, const yt_node *v)
{
    for (size_t i = 0; t && i < t->count; i++)
        if (strlen(t->names[i]) == v->len && strcmp(t->names[i], v->text) == 0) return (int)i;
    return -1;
}

tldr_status pv_enum(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path,
                    const name_table *table, const name_table *planned, int *out)
{
    char list[256], later[256], got[300], hint[96];
    list_names(table->names, table->count, list, sizeof list);
    later[0] = '\0';
    if (planned) {
        char names[200];
        list_names(planned->names, planned->count, names, sizeof names);
        snprintf(later, sizeof later, " (%s will come in a later version)", names);
    }
    if (yt_is_null(value))
        return pv_fail(c, key->line, key->col, "%s has no value; accepted: %s", path, list);
    if (value->kind != YT_SCALAR) {
        describe(value, got, sizeof got);
        return pv_fail(c, value->line, value->col, "%s must be one of %s (got %s)", path, list, got);
    }
    int idx = find_name(table, value);
    if (idx >= 0) {
        *out = idx;
        return TLDR_OK;
    }
    char shown[256];
    quote_text(value->text, value->len, shown, sizeof shown);
    if (find_name(planned, value) >= 0)
        return pv_fail(c, value->line, value->col,
                       "%s \"%s\" is not yet available for solve in this version (it will come in a later version); "
                       "available: %s",
                       path, shown, list);
    suggest(value->text, table, planned, hint, sizeof hint);
    return pv_fail(c, value->line, value->col, "unknown %s \"%s\"%s; accepted: %s%s", path, shown, hint, list, later);
}

const char *pv_name_problem(const char *name, size_t len, size_t out_size)
{
    if (len == 0) return "is empty";
    if (len >= out_size) return "is too long (at most 127 characters)";
    if (strlen(name) != len) return "contains a NUL character";
    for (size_t i = 0; i < len; i++) {
        char ch = name[i];
        int ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '.' ||
                 ch == '_' || ch == '-';
        if (!ok) return "may only contain letters, digits, '.', '_' and '-' (it names the results/<name>/ folder)";
    }
    if (strcmp(name, ".") == 0 || strcmp(name, "..") == 0) return "must not be \".\" or \"..\"";
    return NULL;
}

tldr_status pv_name(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path, char *out,
                    size_t out_size)
{
    char got[300];
    if (yt_is_null(value))
        return pv_fail(c, key->line, key->col, "%s has no value; expected a name such as roll-1", path);
    if (value->kind != YT_SCALAR) {
        describe(value, got, sizeof got);
        return pv_fail(c, value->line, value->col, "%s must be a string (got %s)", path, got);
    }
    const char *why = pv_name_problem(value->text, value->len, out_size);
    if (why) {
        char shown[256];
        quote_text(value->text, value->len, shown, sizeof shown);
        return pv_fail(c, value->line, value->col, "%s \"%s\" %s", path, shown, why);
    }
    memcpy(out, value->text, value->len + 1);
    return TLDR_OK;
}
