/* The sweep file: name, base, overrides, axes, combine, samples, seed (docs/sweeps.md). Every message is
 * "FILE:LINE:COL: ..." at the key or value it is about; the first problem in document order is the one reported. */
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/text.h"
#include "io/problem_keys.h"
#include "sweep/sweep_internal.h"

#define TRY(expr)                                                                                                     \
    do {                                                                                                              \
        tldr_status try_st_ = (expr);                                                                                 \
        if (try_st_ != TLDR_OK) return try_st_;                                                                       \
    } while (0)

tldr_status sweep_fail(const tldr_sweep *sw, int line, int col, tldr_error *err, const char *fmt, ...)
{
    char msg[TLDR_ERROR_MSG_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return tldr_error_set(err, TLDR_ERR_INPUT, "%s:%d:%d: %s", sw->path, line, col, msg);
}

void sweep_format_number(double v, char *buf, size_t n) { snprintf(buf, n, "%.12g", v); }

static const char *const top_keys[] = {"name", "base", "overrides", "axes", "combine", "samples", "seed"};
enum { K_NAME, K_BASE, K_OVERRIDES, K_AXES, K_COMBINE, K_SAMPLES, K_SEED, K_COUNT };

static const char *kind_name(const yt_node *n)
{
    if (yt_is_null(n)) return "nothing";
    return n->kind == YT_MAPPING ? "a mapping" : n->kind == YT_SEQUENCE ? "a list" : "a single value";
}

/* A key path as problem files spell their keys: words of [A-Za-z0-9_] joined by single dots. */
static tldr_status check_key_path(const tldr_sweep *sw, const yt_node *k, const char *what, tldr_error *err)
{
    if (k->kind != YT_SCALAR || !k->plain || yt_is_null(k))
        return sweep_fail(sw, k->line, k->col, err, "%s keys must be plain problem key paths such as "
                          "robot.rods.stroke", what);
    if (k->len >= SWEEP_KEY_LEN)
        return sweep_fail(sw, k->line, k->col, err, "%s key is longer than %d characters", what, SWEEP_KEY_LEN - 1);
    int word = 0;
    for (size_t i = 0; i <= k->len; i++) {
        const char ch = i < k->len ? k->text[i] : '.';
        if (ch == '.') {
            if (!word)
                return sweep_fail(sw, k->line, k->col, err, "%s key '%s' has an empty part: keys are words joined "
                                  "by single dots (robot.rods.stroke)", what, k->text);
            word = 0;
        } else if ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_') {
            word = 1;
        } else {
            return sweep_fail(sw, k->line, k->col, err, "%s key '%s' may only hold letters, digits, '_' and dots",
                              what, k->text);
        }
    }
    if (strcmp(k->text, "name") == 0)
        return sweep_fail(sw, k->line, k->col, err, "the sweep names every point itself (<base name>-<id>); %s "
                          "cannot set name", what);
    return TLDR_OK;
}

/* The keys of a mapping: plain, known, not repeated; seen[k] = the key node of known key k. */
static tldr_status check_keys(const tldr_sweep *sw, const yt_node *map, const char *where, const char *const *keys,
                              int nkeys, const yt_node **seen, tldr_error *err)
{
    for (size_t i = 0; i + 1 < map->n; i += 2) {
        const yt_node *k = map->items[i];
        int found = -1;
        for (int j = 0; j < nkeys && k->kind == YT_SCALAR; j++)
            if (k->plain && strcmp(k->text, keys[j]) == 0) found = j;
        if (found < 0) {
            char list[256] = "";
            for (int j = 0; j < nkeys; j++) tldr_text_append(list, sizeof list, ", ", "%s", keys[j]);
            return sweep_fail(sw, k->line, k->col, err, "unknown key '%s' in %s (accepted: %s)",
                              k->kind == YT_SCALAR ? k->text : "?", where, list);
        }
        if (seen[found])
            return sweep_fail(sw, k->line, k->col, err, "duplicate key %s in %s (first at line %d)", keys[found],
                              where, seen[found]->line);
        seen[found] = k;
    }
    return TLDR_OK;
}

static const yt_node *value_of(const yt_node *map, const yt_node *key)
{
    for (size_t i = 0; i + 1 < map->n; i += 2)
        if (map->items[i] == key) return map->items[i + 1];
    return NULL;
}

/* "ten (not a decimal number)", "\"10\" (quoted: remove the quotes)", "a list" */
static void describe_bad(const yt_node *v, const char *why, char *out, size_t n)
{
    if (v->kind == YT_SCALAR && !yt_is_null(v)) snprintf(out, n, "%s%.60s%s (%s)", v->plain ? "" : "\"", v->text,
                                                          v->plain ? "" : "\"", why);
    else snprintf(out, n, "%s", why);
}

static tldr_status read_long(const tldr_sweep *sw, const yt_node *v, const char *what, long lo, long hi, long *out,
                             tldr_error *err)
{
    const char *why = yt_read_integer(v, out);
    char got[160];
    if (why) {
        describe_bad(v, why, got, sizeof got);
        return sweep_fail(sw, v->line, v->col, err, "%s must be a whole number, got %s", what, got);
    }
    if (*out < lo || *out > hi) {
        if (hi == LONG_MAX)
            return sweep_fail(sw, v->line, v->col, err, "%s must be a whole number >= %ld (got %ld)", what, lo, *out);
        return sweep_fail(sw, v->line, v->col, err, "%s must be in %ld .. %ld (got %ld)", what, lo, hi, *out);
    }
    return TLDR_OK;
}

static tldr_status read_double(const tldr_sweep *sw, const yt_node *v, const char *what, double *out,
                               tldr_error *err)
{
    const char *why = yt_read_number(v, out);
    char got[160];
    if (!why) return TLDR_OK;
    describe_bad(v, why, got, sizeof got);
    return sweep_fail(sw, v->line, v->col, err, "%s must be a number, got %s", what, got);
}

static tldr_status add_value(sweep_axis *a, const char *text, int plain, int line, int col, tldr_error *err)
{
    sweep_value *v = &a->values[a->nvalues];
    v->text = strdup(text);
    if (!v->text) return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory");
    v->plain = plain;
    v->line = line;
    v->col = col;
    a->nvalues++;
    return TLDR_OK;
}

static tldr_status parse_list(const tldr_sweep *sw, sweep_axis *a, const yt_node *seq, tldr_error *err)
{
    if (seq->n == 0) return sweep_fail(sw, seq->line, seq->col, err, "axis %s has an empty list of values", a->key);
    if (seq->n > TLDR_SWEEP_MAX_POINTS)
        return sweep_fail(sw, seq->line, seq->col, err, "axis %s has %zu values (at most %d)", a->key, seq->n,
                          TLDR_SWEEP_MAX_POINTS);
    a->values = calloc(seq->n, sizeof *a->values);
    if (!a->values) return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory");
    for (size_t i = 0; i < seq->n; i++) {
        const yt_node *v = seq->items[i];
        if (v->kind != YT_SCALAR || yt_is_null(v))
            return sweep_fail(sw, v->line, v->col, err, "axis %s: value %zu is %s; an axis' values are single values "
                              "such as 0.08", a->key, i + 1, kind_name(v));
        if (strlen(v->text) != v->len)
            return sweep_fail(sw, v->line, v->col, err, "axis %s: value %zu holds a NUL character", a->key, i + 1);
        for (size_t j = 0; j < i; j++)
            if (strcmp(a->values[j].text, v->text) == 0)
                return sweep_fail(sw, v->line, v->col, err, "axis %s: value %s is listed twice (first at line %d)",
                                  a->key, v->text, a->values[j].line);
        TRY(add_value(a, v->text, v->plain, v->line, v->col, err));
    }
    return TLDR_OK;
}

/* {from, to, steps, scale}: steps values from `from` to `to` (both included), evenly spaced or, with scale: log, in
 * equal ratios. A sample draws from [from, to] instead, so it takes no steps. */
static tldr_status parse_range(const tldr_sweep *sw, sweep_axis *a, const yt_node *map, tldr_error *err)
{
    static const char *const keys[] = {"from", "to", "steps", "scale"};
    const yt_node *seen[4] = {0};
    char where[SWEEP_KEY_LEN + 16];
    snprintf(where, sizeof where, "axis %s", a->key);
    TRY(check_keys(sw, map, where, keys, 4, seen, err));
    if (!seen[0] || !seen[1])
        return sweep_fail(sw, map->line, map->col, err, "axis %s: a range needs from and to", a->key);
    char what[SWEEP_KEY_LEN + 32];
    snprintf(what, sizeof what, "axis %s: from", a->key);
    TRY(read_double(sw, value_of(map, seen[0]), what, &a->from, err));
    snprintf(what, sizeof what, "axis %s: to", a->key);
    TRY(read_double(sw, value_of(map, seen[1]), what, &a->to, err));
    a->is_range = 1;
    if (seen[3]) {
        const yt_node *v = value_of(map, seen[3]);
        if (v->kind == YT_SCALAR && strcmp(v->text, "log") == 0) a->log_scale = 1;
        else if (!(v->kind == YT_SCALAR && strcmp(v->text, "linear") == 0))
            return sweep_fail(sw, v->line, v->col, err, "axis %s: scale must be linear or log (got %s)", a->key,
                              v->kind == YT_SCALAR ? v->text : kind_name(v));
    }
    if (a->log_scale && !(a->from > 0 && a->to > 0)) {
        const yt_node *v = value_of(map, seen[a->from > 0 ? 1 : 0]);
        return sweep_fail(sw, v->line, v->col, err, "axis %s: a log range needs from > 0 and to > 0 (got %g .. %g)",
                          a->key, a->from, a->to);
    }
    if (sw->combine == TLDR_SWEEP_SAMPLE) {
        if (seen[2])
            return sweep_fail(sw, seen[2]->line, seen[2]->col, err, "axis %s: steps is for grid and zip; a sample "
                              "draws `samples` values from the range", a->key);
        return TLDR_OK; /* values are drawn by sweep_expand */
    }
    if (!seen[2])
        return sweep_fail(sw, map->line, map->col, err, "axis %s: a range needs steps (how many values from `from` "
                          "to `to`)", a->key);
    long steps;
    snprintf(what, sizeof what, "axis %s: steps", a->key);
    TRY(read_long(sw, value_of(map, seen[2]), what, 1, TLDR_SWEEP_MAX_POINTS, &steps, err));
    if (steps == 1 && a->from != a->to)
        return sweep_fail(sw, seen[2]->line, seen[2]->col, err, "axis %s: steps 1 gives one value, but from and to "
                          "differ (use steps >= 2, or a list)", a->key);
    a->values = calloc((size_t)steps, sizeof *a->values);
    if (!a->values) return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory");
    for (long k = 0; k < steps; k++) {
        const double f = steps > 1 ? (double)k / (double)(steps - 1) : 0.0;
        double x = a->log_scale ? a->from * pow(a->to / a->from, f) : a->from + (a->to - a->from) * f;
        if (k == steps - 1) x = a->to; /* the end exactly as written */
        char text[40];
        sweep_format_number(x, text, sizeof text);
        for (int j = 0; j < a->nvalues; j++)
            if (strcmp(a->values[j].text, text) == 0)
                return sweep_fail(sw, map->line, map->col, err, "axis %s: steps %ld are too many for %g .. %g: two "
                                  "values print alike at 12 digits (%s)", a->key, steps, a->from, a->to, text);
        TRY(add_value(a, text, 1, map->line, map->col, err));
    }
    return TLDR_OK;
}

static tldr_status parse_axes(tldr_sweep *sw, const yt_node *key, const yt_node *axes, tldr_error *err)
{
    sw->axes_line = key->line;
    sw->axes_col = key->col;
    if (axes->kind != YT_MAPPING || axes->n == 0)
        return sweep_fail(sw, axes->line, axes->col, err, "axes must be a mapping of problem keys to their values, "
                          "e.g. robot.rods.stroke: [0.08, 0.1] (got %s)", kind_name(axes));
    if (axes->n / 2 > TLDR_SWEEP_MAX_AXES)
        return sweep_fail(sw, axes->items[2 * TLDR_SWEEP_MAX_AXES]->line, axes->items[2 * TLDR_SWEEP_MAX_AXES]->col,
                          err, "a sweep has at most %d axes", TLDR_SWEEP_MAX_AXES);
    for (size_t i = 0; i + 1 < axes->n; i += 2) {
        const yt_node *k = axes->items[i], *v = axes->items[i + 1];
        TRY(check_key_path(sw, k, "an axis", err));
        for (int j = 0; j < sw->naxes; j++)
            if (strcmp(sw->axis[j].key, k->text) == 0)
                return sweep_fail(sw, k->line, k->col, err, "duplicate axis %s (first at line %d)", k->text,
                                  sw->axis[j].line);
        sweep_axis *a = &sw->axis[sw->naxes++];
        snprintf(a->key, sizeof a->key, "%s", k->text);
        snprintf(a->unit, sizeof a->unit, "%s", tldr_problem_key_unit(k->text));
        a->line = k->line;
        a->col = k->col;
        if (v->kind == YT_SEQUENCE) TRY(parse_list(sw, a, v, err));
        else if (v->kind == YT_MAPPING) TRY(parse_range(sw, a, v, err));
        else
            return sweep_fail(sw, v->line, v->col, err, "axis %s needs a list of values ([0.08, 0.1]) or a range "
                              "({from: 0.08, to: 0.12, steps: 3}); got %s", a->key, kind_name(v));
    }
    /* a key set by one axis and also under another (robot.rods and robot.rods.stroke) would make the order matter */
    for (int i = 0; i < sw->naxes; i++)
        for (int j = 0; j < sw->naxes; j++) {
            const size_t n = strlen(sw->axis[i].key);
            if (i != j && strncmp(sw->axis[i].key, sw->axis[j].key, n) == 0 && sw->axis[j].key[n] == '.')
                return sweep_fail(sw, sw->axis[j].line, sw->axis[j].col, err, "axis %s lies inside axis %s",
                                  sw->axis[j].key, sw->axis[i].key);
        }
    return TLDR_OK;
}

static tldr_status parse_overrides(tldr_sweep *sw, const yt_node *ov, tldr_error *err)
{
    if (ov->kind != YT_MAPPING)
        return sweep_fail(sw, ov->line, ov->col, err, "overrides must be a mapping of problem keys to values, e.g. "
                          "transcription.refine_passes: 0 (got %s)", kind_name(ov));
    for (size_t i = 0; i + 1 < ov->n; i += 2) {
        const yt_node *k = ov->items[i];
        TRY(check_key_path(sw, k, "an override", err));
        for (size_t j = 0; j < i; j += 2)
            if (strcmp(ov->items[j]->text, k->text) == 0)
                return sweep_fail(sw, k->line, k->col, err, "duplicate override %s (first at line %d)", k->text,
                                  ov->items[j]->line);
    }
    sw->overrides = yt_copy(ov, ORIGIN_SWEEP);
    if (!sw->overrides) return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory");
    return TLDR_OK;
}

/* An override and an axis on the same key (or one inside the other) would leave it unclear which one wins. */
static tldr_status check_overlap(const tldr_sweep *sw, tldr_error *err)
{
    for (size_t i = 0; sw->overrides && i + 1 < sw->overrides->n; i += 2) {
        const yt_node *k = sw->overrides->items[i];
        for (int a = 0; a < sw->naxes; a++) {
            const char *x = k->text, *y = sw->axis[a].key;
            const size_t nx = strlen(x), ny = strlen(y), n = nx < ny ? nx : ny;
            if (strncmp(x, y, n) == 0 && (x[n] == '\0' || x[n] == '.') && (y[n] == '\0' || y[n] == '.'))
                return sweep_fail(sw, k->line, k->col, err, "override %s overlaps axis %s (line %d): set each key in "
                                  "one place", x, y, sw->axis[a].line);
        }
    }
    return TLDR_OK;
}

/* The stem of a path's last component ("problems/obstacle.yaml" -> "obstacle"). */
static void file_stem(const char *path, char *out, size_t n)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    const size_t len = dot && dot != base ? (size_t)(dot - base) : strlen(base);
    snprintf(out, n, "%.*s", (int)(len < n ? len : n - 1), base);
}

static tldr_status load_base_file(tldr_sweep *sw, const yt_node *v, tldr_error *err)
{
    if (v->len == 0 || strlen(v->text) != v->len)
        return sweep_fail(sw, v->line, v->col, err, "base must name a problem file or hold the problem itself");
    /* relative to the sweep file's folder, so a sweep runs the same from any working directory */
    const char *slash = strrchr(sw->path, '/');
    int n;
    if (v->text[0] == '/' || !slash) n = snprintf(sw->base_path, sizeof sw->base_path, "%s", v->text);
    else n = snprintf(sw->base_path, sizeof sw->base_path, "%.*s/%s", (int)(slash - sw->path), sw->path, v->text);
    if (n < 0 || (size_t)n >= sizeof sw->base_path)
        return sweep_fail(sw, v->line, v->col, err, "base: the path is too long");
    char *text = NULL;
    size_t len = 0;
    tldr_status st = tldr_text_file_read(sw->base_path, "base problem file", &text, &len, err);
    if (st != TLDR_OK) return tldr_error_prefix(err, "%s:%d:%d: base: ", sw->path, v->line, v->col);
    int dl, dc;
    st = yt_parse(text, len, sw->base_path, &sw->base, &dl, &dc, err);
    free(text);
    if (st != TLDR_OK) return st;
    if (!sw->base || sw->base->kind != YT_MAPPING)
        return sweep_fail(sw, v->line, v->col, err, "base: %s does not hold a problem (its top level is %s)",
                          sw->base_path, sw->base ? kind_name(sw->base) : "empty");
    const yt_node *name = yt_mapping_get(sw->base, "name");
    if (name && name->kind == YT_SCALAR && !yt_is_null(name))
        snprintf(sw->base_name, sizeof sw->base_name, "%s", name->text);
    else file_stem(sw->base_path, sw->base_name, sizeof sw->base_name);
    return TLDR_OK;
}

static tldr_status parse_base(tldr_sweep *sw, const yt_node *v, tldr_error *err)
{
    if (v->kind == YT_SCALAR && !yt_is_null(v)) return load_base_file(sw, v, err);
    if (v->kind != YT_MAPPING || v->n == 0)
        return sweep_fail(sw, v->line, v->col, err, "base must be a problem file's path (relative to the sweep file) "
                          "or the problem itself as a mapping (got %s)", kind_name(v));
    sw->base = yt_copy(v, ORIGIN_SWEEP);
    if (!sw->base) return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory");
    const yt_node *name = yt_mapping_get(v, "name");
    snprintf(sw->base_name, sizeof sw->base_name, "%s",
             name && name->kind == YT_SCALAR && !yt_is_null(name) ? name->text : sw->name);
    return TLDR_OK;
}

static tldr_status parse_combine(tldr_sweep *sw, const yt_node *v, tldr_error *err)
{
    static const char *const names[] = {"grid", "zip", "sample"};
    for (int i = 0; i < 3; i++)
        if (v->kind == YT_SCALAR && v->plain && strcmp(v->text, names[i]) == 0) {
            sw->combine = (tldr_sweep_combine)i;
            return TLDR_OK;
        }
    return sweep_fail(sw, v->line, v->col, err, "combine must be grid, zip or sample (got %s)",
                      v->kind == YT_SCALAR ? v->text : kind_name(v));
}

static tldr_status parse_name(tldr_sweep *sw, const yt_node *v, tldr_error *err)
{
    if (v->kind != YT_SCALAR || yt_is_null(v) || strlen(v->text) != v->len)
        return sweep_fail(sw, v->line, v->col, err, "name must be a name such as climb-map");
    const char *why = tldr_problem_name_problem(v->text);
    if (why) return sweep_fail(sw, v->line, v->col, err, "name \"%.100s\" %s", v->text, why);
    snprintf(sw->name, sizeof sw->name, "%s", v->text);
    sw->name_line = v->line;
    sw->name_col = v->col;
    return TLDR_OK;
}

/* The YAML reader's messages speak of problem files ("YAML anchors ... are not supported in problem files"). */
static tldr_status sweep_file_message(tldr_status st, tldr_error *err)
{
    char *at = err ? strstr(err->msg, " in problem files") : NULL;
    if (!at) return st;
    char tail[TLDR_ERROR_MSG_LEN];
    snprintf(tail, sizeof tail, "%s", at + strlen(" in problem files"));
    snprintf(at, sizeof err->msg - (size_t)(at - err->msg), " in sweep files%s", tail);
    return st;
}

tldr_status sweep_parse_file(tldr_sweep *sw, const char *text, size_t len, tldr_error *err)
{
    yt_node *root = NULL;
    int dl, dc;
    tldr_status pst = yt_parse(text, len, sw->path, &root, &dl, &dc, err);
    if (pst != TLDR_OK) return sweep_file_message(pst, err);
    tldr_status st = TLDR_OK;
    const yt_node *seen[K_COUNT] = {0};
    if (!root || yt_is_null(root))
        st = sweep_fail(sw, dl, dc, err, "the sweep file is empty; it needs base: and axes:");
    else if (root->kind != YT_MAPPING)
        st = sweep_fail(sw, root->line, root->col, err, "the top level must be a mapping of keys such as base: and "
                        "axes: (got %s)", kind_name(root));
    if (st == TLDR_OK) st = check_keys(sw, root, "the sweep file", top_keys, K_COUNT, seen, err);
    if (st == TLDR_OK && !seen[K_BASE]) st = sweep_fail(sw, dl, dc, err, "missing required key base (the problem to "
                                                        "sweep, a file or inline)");
    if (st == TLDR_OK && !seen[K_AXES]) st = sweep_fail(sw, dl, dc, err, "missing required key axes (the keys to "
                                                        "sweep and their values)");
    /* the keys that others depend on first: name (the inline base's default name), combine (how ranges read) */
    if (st == TLDR_OK && seen[K_NAME]) st = parse_name(sw, value_of(root, seen[K_NAME]), err);
    if (st == TLDR_OK && !seen[K_NAME]) {
        file_stem(sw->path, sw->name, sizeof sw->name);
        const char *why = tldr_problem_name_problem(sw->name);
        if (why) st = sweep_fail(sw, dl, dc, err, "no name given, and the file name \"%s\" %s; add a name: key",
                                 sw->name, why);
        sw->name_line = dl;
        sw->name_col = dc;
    }
    if (st == TLDR_OK && seen[K_COMBINE]) st = parse_combine(sw, value_of(root, seen[K_COMBINE]), err);
    if (st == TLDR_OK && (seen[K_SAMPLES] || seen[K_SEED]) && sw->combine != TLDR_SWEEP_SAMPLE) {
        const yt_node *k = seen[K_SAMPLES] ? seen[K_SAMPLES] : seen[K_SEED];
        st = sweep_fail(sw, k->line, k->col, err, "%s is for combine: sample", k->text);
    }
    if (st == TLDR_OK && sw->combine == TLDR_SWEEP_SAMPLE) {
        long samples = 0;
        sw->seed = 1;
        if (!seen[K_SAMPLES])
            st = sweep_fail(sw, seen[K_COMBINE]->line, seen[K_COMBINE]->col, err, "combine: sample needs samples "
                            "(how many points to draw)");
        if (st == TLDR_OK)
            st = read_long(sw, value_of(root, seen[K_SAMPLES]), "samples", 1, TLDR_SWEEP_MAX_POINTS, &samples, err);
        if (st == TLDR_OK && seen[K_SEED])
            st = read_long(sw, value_of(root, seen[K_SEED]), "seed", 0, LONG_MAX, &sw->seed, err);
        sw->samples = (int)samples;
    }
    for (size_t i = 0; st == TLDR_OK && root && i + 1 < root->n; i += 2) {
        const yt_node *k = root->items[i], *v = root->items[i + 1];
        if (k == seen[K_BASE]) st = parse_base(sw, v, err);
        else if (k == seen[K_OVERRIDES]) st = parse_overrides(sw, v, err);
        else if (k == seen[K_AXES]) st = parse_axes(sw, k, v, err);
    }
    if (st == TLDR_OK) st = check_overlap(sw, err);
    yt_free(root);
    return st;
}
