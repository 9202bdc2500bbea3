/* Builds a yt_node tree from libyaml events; see yaml_tree.h. Every node is attached to its parent (or the root)
 * the moment it is created, so freeing the root on any error path frees everything. */
#include "io/yaml_tree.h"

#include <stdlib.h>
#include <string.h>
#include <yaml.h>

/* Deeper nesting is never valid in a problem file (the schema is two levels deep); the limit keeps a hostile file
 * from growing the container stack without bound. */
#define YT_MAX_DEPTH 64

typedef struct yt_builder {
    const char *text;
    size_t len;
    const char *file;
    tldr_error *err;
    yt_node *root;
    yt_node *stack[YT_MAX_DEPTH];
    int depth;
    int documents;
    int doc_line, doc_col;
} yt_builder;

void yt_free(yt_node *node)
{
    if (!node) return;
    for (size_t i = 0; i < node->n; i++) yt_free(node->items[i]);
    free(node->items);
    free(node->text);
    free(node);
}

int yt_is_null(const yt_node *node)
{
    if (!node || node->kind != YT_SCALAR || !node->plain) return 0;
    const char *t = node->text;
    return node->len == 0 || strcmp(t, "~") == 0 || strcmp(t, "null") == 0 || strcmp(t, "Null") == 0 ||
           strcmp(t, "NULL") == 0;
}

static tldr_status fail_at(yt_builder *b, size_t line0, size_t col0, const char *what, const char *detail)
{
    return tldr_error_set(b->err, TLDR_ERR_INPUT, "%s:%zu:%zu: %s%s", b->file, line0 + 1, col0 + 1, what, detail);
}

static tldr_status nomem(yt_builder *b)
{
    return tldr_error_set(b->err, TLDR_ERR_NOMEM, "%s: out of memory while reading the problem", b->file);
}

/* libyaml's reader errors carry a byte offset but no line/column: count them in the input (column in characters,
 * like libyaml's own marks, so UTF-8 continuation bytes do not count). */
static void offset_to_mark(const char *text, size_t len, size_t offset, size_t *line0, size_t *col0)
{
    *line0 = 0;
    *col0 = 0;
    for (size_t i = 0; i < offset && i < len; i++) {
        unsigned char ch = (unsigned char)text[i];
        if (ch == '\n') {
            (*line0)++;
            *col0 = 0;
        } else if ((ch & 0xC0) != 0x80) {
            (*col0)++;
        }
    }
}

static tldr_status syntax_error(yt_builder *b, const yaml_parser_t *parser)
{
    if (parser->error == YAML_MEMORY_ERROR) return nomem(b);
    const char *problem = parser->problem ? parser->problem : "unknown error";
    char detail[512];
    if (parser->error == YAML_READER_ERROR) {
        size_t line0, col0;
        offset_to_mark(b->text, b->len, parser->problem_offset, &line0, &col0);
        /* the byte in the input, not problem_value: for a bad sequence libyaml puts the decoded code point or -1
         * there, which printed as a byte would name one that is not in the file */
        unsigned byte = parser->problem_offset < b->len ? (unsigned char)b->text[parser->problem_offset]
                                                        : (unsigned)parser->problem_value & 0xFFu;
        snprintf(detail, sizeof detail, "%s (byte 0x%02X at offset %zu)", problem, byte, parser->problem_offset);
        return fail_at(b, line0, col0, "invalid text: ", detail);
    }
    if (parser->context) {
        snprintf(detail, sizeof detail, "%s (%s that started at %zu:%zu)", problem, parser->context,
                 parser->context_mark.line + 1, parser->context_mark.column + 1);
    } else {
        snprintf(detail, sizeof detail, "%s", problem);
    }
    return fail_at(b, parser->problem_mark.line, parser->problem_mark.column, "YAML syntax error: ", detail);
}

static tldr_status attach(yt_builder *b, const yaml_event_t *ev, yt_kind kind, yt_node **out)
{
    yt_node *node = calloc(1, sizeof *node);
    if (!node) return nomem(b);
    node->kind = kind;
    node->line = (int)ev->start_mark.line + 1;
    node->col = (int)ev->start_mark.column + 1;
    if (b->depth == 0) {
        b->root = node;
    } else {
        yt_node *parent = b->stack[b->depth - 1];
        if (parent->n == parent->cap) {
            size_t cap = parent->cap ? 2 * parent->cap : 8;
            yt_node **items = realloc(parent->items, cap * sizeof *items);
            if (!items) {
                free(node);
                return nomem(b);
            }
            parent->items = items;
            parent->cap = cap;
        }
        parent->items[parent->n++] = node;
    }
    *out = node;
    return TLDR_OK;
}

static tldr_status on_scalar(yt_builder *b, const yaml_event_t *ev)
{
    yt_node *node;
    tldr_status st = attach(b, ev, YT_SCALAR, &node);
    if (st != TLDR_OK) return st;
    node->len = ev->data.scalar.length;
    node->text = malloc(node->len + 1);
    if (!node->text) return nomem(b);
    memcpy(node->text, ev->data.scalar.value, node->len);
    node->text[node->len] = '\0';
    node->plain = ev->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
    return TLDR_OK;
}

static tldr_status on_start(yt_builder *b, const yaml_event_t *ev, yt_kind kind)
{
    if (b->depth == YT_MAX_DEPTH)
        return fail_at(b, ev->start_mark.line, ev->start_mark.column, "nesting is deeper than 64 levels", "");
    yt_node *node;
    tldr_status st = attach(b, ev, kind, &node);
    if (st != TLDR_OK) return st;
    b->stack[b->depth++] = node;
    return TLDR_OK;
}

/* A node's explicit tag (!!float, !foo) would change how its text is read; problem files have fixed types, so a tag
 * can only be a mistake or an attempt to smuggle in a different type. */
static const yaml_char_t *event_tag(const yaml_event_t *ev)
{
    switch (ev->type) {
    case YAML_SCALAR_EVENT: return ev->data.scalar.tag;
    case YAML_SEQUENCE_START_EVENT: return ev->data.sequence_start.tag;
    case YAML_MAPPING_START_EVENT: return ev->data.mapping_start.tag;
    default: return NULL;
    }
}

/* An anchor (&name) only serves aliases, which are refused; accepting one would suggest that reuse works. */
static const yaml_char_t *event_anchor(const yaml_event_t *ev)
{
    switch (ev->type) {
    case YAML_SCALAR_EVENT: return ev->data.scalar.anchor;
    case YAML_SEQUENCE_START_EVENT: return ev->data.sequence_start.anchor;
    case YAML_MAPPING_START_EVENT: return ev->data.mapping_start.anchor;
    default: return NULL;
    }
}

static tldr_status on_event(yt_builder *b, const yaml_event_t *ev, int *done)
{
    const yaml_char_t *anchor = event_anchor(ev);
    if (anchor) {
        char detail[160];
        snprintf(detail, sizeof detail, " (&%.60s) are not supported in problem files; write the value out", anchor);
        return fail_at(b, ev->start_mark.line, ev->start_mark.column, "YAML anchors", detail);
    }
    const yaml_char_t *tag = event_tag(ev);
    if (tag) {
        /* libyaml hands over the resolved tag; show it as written (!!float), which is what the user will look for */
        static const char yaml_prefix[] = "tag:yaml.org,2002:";
        const char *shown = (const char *)tag;
        int short_form = strncmp(shown, yaml_prefix, sizeof yaml_prefix - 1) == 0;
        if (short_form) shown += sizeof yaml_prefix - 1;
        char detail[160];
        snprintf(detail, sizeof detail, " (%s%.100s) are not supported in problem files; remove it",
                 short_form ? "!!" : "", shown);
        return fail_at(b, ev->start_mark.line, ev->start_mark.column, "YAML tags", detail);
    }
    switch (ev->type) {
    case YAML_DOCUMENT_START_EVENT:
        if (++b->documents > 1)
            return fail_at(b, ev->start_mark.line, ev->start_mark.column,
                           "a problem file holds exactly one YAML document; a second one starts here", "");
        b->doc_line = (int)ev->start_mark.line + 1;
        b->doc_col = (int)ev->start_mark.column + 1;
        return TLDR_OK;
    case YAML_ALIAS_EVENT:
        return fail_at(b, ev->start_mark.line, ev->start_mark.column,
                       "YAML aliases (*name) are not supported in problem files; write the value out", "");
    case YAML_SCALAR_EVENT: return on_scalar(b, ev);
    case YAML_SEQUENCE_START_EVENT: return on_start(b, ev, YT_SEQUENCE);
    case YAML_MAPPING_START_EVENT: return on_start(b, ev, YT_MAPPING);
    case YAML_SEQUENCE_END_EVENT:
    case YAML_MAPPING_END_EVENT:
        if (b->depth > 0) b->depth--;
        return TLDR_OK;
    case YAML_STREAM_END_EVENT: *done = 1; return TLDR_OK;
    default: return TLDR_OK; /* stream start, document end, no-event */
    }
}

tldr_status yt_parse(const char *text, size_t len, const char *display_name, yt_node **root, int *doc_line,
                     int *doc_col, tldr_error *err)
{
    yt_builder b = {.text = text, .len = len, .file = display_name, .err = err, .doc_line = 1, .doc_col = 1};
    *root = NULL;
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser)) return nomem(&b);
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);

    tldr_status st = TLDR_OK;
    int done = 0;
    while (st == TLDR_OK && !done) {
        yaml_event_t ev;
        if (!yaml_parser_parse(&parser, &ev)) {
            st = syntax_error(&b, &parser);
            break;
        }
        st = on_event(&b, &ev, &done);
        yaml_event_delete(&ev);
    }
    yaml_parser_delete(&parser);

    if (st != TLDR_OK) {
        yt_free(b.root);
        return st;
    }
    *root = b.root;
    *doc_line = b.doc_line;
    *doc_col = b.doc_col;
    return TLDR_OK;
}
