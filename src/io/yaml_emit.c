/* Writes a yt_node tree as YAML that yt_parse reads back to the same tree; see yaml_doc.h.
 *
 * Block style throughout (a key per line, two-space indents), except that a list of plain scalars is written in
 * flow style ([0, none, 9]) the way problem files write contact.schedule. Plain scalars are written as they were
 * read (a plain scalar read in either context is plain-safe after "key: " in block context); a plain scalar that
 * the flow context would misread (it holds , [ ] { }) sends its list to block style. Quoted and block scalars are
 * written double-quoted with escapes, which reads back to the same text, non-plain. */
#include "io/yaml_doc.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct emitter {
    FILE *f;
    int line, col;          /* 1-based position of the next character */
    yt_line_origin *lines;  /* NULL: not recorded */
    int nlines, cap;
    int failed;             /* out of memory while recording */
} emitter;

static void put(emitter *e, const char *s, size_t n)
{
    fwrite(s, 1, n, e->f);
    for (size_t i = 0; i < n; i++) {
        if (s[i] == '\n') {
            e->line++;
            e->col = 1;
        } else if (((unsigned char)s[i] & 0xC0) != 0x80) {
            e->col++;
        }
    }
}

static void puts_(emitter *e, const char *s) { put(e, s, strlen(s)); }

static void indent(emitter *e, int n)
{
    for (int i = 0; i < n; i++) put(e, " ", 1);
}

/* Records the origin of the current line (called once per line, before its newline). */
static void record(emitter *e, const yt_node *key, const yt_node *value, int value_col)
{
    if (!e->lines) return;
    while (e->nlines < e->line) {
        if (e->nlines == e->cap) {
            const int cap = e->cap ? 2 * e->cap : 64;
            yt_line_origin *grown = realloc(e->lines, (size_t)cap * sizeof *grown);
            if (!grown) {
                e->failed = 1;
                return;
            }
            e->lines = grown;
            e->cap = cap;
        }
        e->lines[e->nlines++] = (yt_line_origin){NULL, NULL, 0};
    }
    e->lines[e->line - 1] = (yt_line_origin){key, value, value_col};
}

/* A plain scalar that is safe as it stands after "key: " or "- ": no line breaks, no surrounding spaces. */
static int plain_safe(const yt_node *n)
{
    if (n->kind != YT_SCALAR || !n->plain || strlen(n->text) != n->len) return 0;
    if (n->len && (n->text[0] == ' ' || n->text[n->len - 1] == ' ')) return 0;
    return strchr(n->text, '\n') == NULL && strchr(n->text, '\r') == NULL;
}

static int flow_safe(const yt_node *n) { return plain_safe(n) && n->len > 0 && !strpbrk(n->text, ",[]{}"); }

static void quoted(emitter *e, const char *text, size_t len)
{
    put(e, "\"", 1);
    for (size_t i = 0; i < len; i++) {
        const unsigned char ch = (unsigned char)text[i];
        char buf[8];
        if (ch == '"' || ch == '\\') snprintf(buf, sizeof buf, "\\%c", ch);
        else if (ch == '\n') snprintf(buf, sizeof buf, "\\n");
        else if (ch == '\t') snprintf(buf, sizeof buf, "\\t");
        else if (ch == '\r') snprintf(buf, sizeof buf, "\\r");
        else if (ch == 0) snprintf(buf, sizeof buf, "\\0");
        else if (ch < 0x20 || ch == 0x7F) snprintf(buf, sizeof buf, "\\x%02X", ch);
        else {
            buf[0] = (char)ch;
            buf[1] = '\0';
        }
        puts_(e, buf);
    }
    put(e, "\"", 1);
}

static void scalar(emitter *e, const yt_node *n)
{
    if (plain_safe(n)) put(e, n->text, n->len);
    else quoted(e, n->text, n->len);
}

static int flow_list(const yt_node *seq)
{
    for (size_t i = 0; i < seq->n; i++)
        if (!flow_safe(seq->items[i])) return 0;
    return 1;
}

static void node_after_key(emitter *e, const yt_node *key, const yt_node *v, int depth);

static void mapping(emitter *e, const yt_node *map, int depth)
{
    for (size_t i = 0; i + 1 < map->n; i += 2) {
        indent(e, 2 * depth);
        scalar(e, map->items[i]);
        put(e, ":", 1);
        node_after_key(e, map->items[i], map->items[i + 1], depth);
    }
}

static void sequence(emitter *e, const yt_node *seq, int depth)
{
    for (size_t i = 0; i < seq->n; i++) {
        const yt_node *item = seq->items[i];
        indent(e, 2 * depth);
        put(e, "-", 1);
        node_after_key(e, NULL, item, depth);
    }
}

/* The value of a pair (or a list item) after its "key:" (or "-"), ending with the newline. */
static void node_after_key(emitter *e, const yt_node *key, const yt_node *v, int depth)
{
    if (v->kind == YT_SCALAR) {
        if (v->len == 0 && v->plain) { /* null */
            record(e, key, v, e->col);
            put(e, "\n", 1);
            return;
        }
        put(e, " ", 1);
        record(e, key, v, e->col);
        scalar(e, v);
        put(e, "\n", 1);
        return;
    }
    if (v->n == 0) {
        put(e, " ", 1);
        record(e, key, v, e->col);
        puts_(e, v->kind == YT_MAPPING ? "{}\n" : "[]\n");
        return;
    }
    if (v->kind == YT_SEQUENCE && flow_list(v)) {
        put(e, " ", 1);
        record(e, key, v, e->col);
        put(e, "[", 1);
        for (size_t i = 0; i < v->n; i++) {
            if (i) put(e, ", ", 2);
            scalar(e, v->items[i]);
        }
        put(e, "]\n", 2);
        return;
    }
    record(e, key, v, e->col + 1);
    put(e, "\n", 1);
    if (v->kind == YT_MAPPING) mapping(e, v, depth + 1);
    else sequence(e, v, depth + 1);
}

static void comment_lines(emitter *e, const char *comment)
{
    while (comment && *comment) {
        const char *nl = strchr(comment, '\n');
        const size_t n = nl ? (size_t)(nl - comment) : strlen(comment);
        put(e, "# ", 2);
        put(e, comment, n);
        put(e, "\n", 1);
        comment += nl ? n + 1 : n;
    }
}

tldr_status yt_emit(const yt_node *root, const char *comment, char **text, size_t *len, yt_line_origin **lines,
                    int *nlines, tldr_error *err)
{
    *text = NULL;
    *len = 0;
    if (lines) *lines = NULL;
    if (nlines) *nlines = 0;
    char *buf = NULL;
    size_t size = 0;
    emitter e = {.line = 1, .col = 1};
    e.f = open_memstream(&buf, &size);
    if (!e.f) return tldr_error_set(err, TLDR_ERR_NOMEM, "out of memory writing YAML");
    if (lines) {
        e.lines = malloc(64 * sizeof *e.lines);
        e.cap = e.lines ? 64 : 0;
        e.failed = !e.lines;
    }
    comment_lines(&e, comment);
    if (!root || yt_is_null(root)) {
        /* an empty document */
    } else if (root->kind == YT_MAPPING) {
        mapping(&e, root, 0);
    } else if (root->kind == YT_SEQUENCE) {
        sequence(&e, root, 0);
    } else {
        record(&e, NULL, root, 1);
        scalar(&e, root);
        put(&e, "\n", 1);
    }
    const int bad = fclose(e.f) != 0 || e.failed;
    if (bad || !buf) {
        free(buf);
        free(e.lines);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "out of memory writing YAML");
    }
    *text = buf;
    *len = size;
    if (lines) {
        *lines = e.lines;
        *nlines = e.nlines;
    } else {
        free(e.lines);
    }
    return TLDR_OK;
}

const yt_node *yt_origin_at(const yt_line_origin *lines, int nlines, int line, int col)
{
    if (!lines || line < 1 || line > nlines) return NULL;
    const yt_line_origin *o = &lines[line - 1];
    if (o->value && (col >= o->value_col || !o->key)) return o->value;
    return o->key;
}
