/* Recursive-descent JSON reader (RFC 8259); see json_read.h. */
#include "sweep/json_read.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SJ_MAX_DEPTH 64 /* the files read here are three levels deep */

typedef struct sj_parser {
    const char *s, *start, *name;
    tldr_error *err;
    int depth;
} sj_parser;

static tldr_status fail(sj_parser *p, const char *what)
{
    int line = 1, col = 1;
    for (const char *c = p->start; c < p->s; c++) {
        if (*c == '\n') {
            line++;
            col = 1;
        } else {
            col++;
        }
    }
    return tldr_error_set(p->err, TLDR_ERR_INPUT, "%s: JSON error at line %d, column %d: %s", p->name, line, col, what);
}

static tldr_status nomem(sj_parser *p) { return tldr_error_set(p->err, TLDR_ERR_NOMEM, "%s: out of memory", p->name); }

static void skip_space(sj_parser *p)
{
    while (*p->s == ' ' || *p->s == '\t' || *p->s == '\n' || *p->s == '\r') p->s++;
}

static int hex4(const char *s, unsigned *out)
{
    unsigned v = 0;
    for (int i = 0; i < 4; i++) {
        const char c = s[i];
        v <<= 4;
        if (c >= '0' && c <= '9') v |= (unsigned)(c - '0');
        else if (c >= 'a' && c <= 'f') v |= (unsigned)(c - 'a' + 10);
        else if (c >= 'A' && c <= 'F') v |= (unsigned)(c - 'A' + 10);
        else return 0;
    }
    *out = v;
    return 1;
}

static size_t put_utf8(char *o, unsigned cp)
{
    if (cp < 0x80) { o[0] = (char)cp; return 1; }
    if (cp < 0x800) { o[0] = (char)(0xC0 | (cp >> 6)); o[1] = (char)(0x80 | (cp & 0x3F)); return 2; }
    if (cp < 0x10000) {
        o[0] = (char)(0xE0 | (cp >> 12));
        o[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
        o[2] = (char)(0x80 | (cp & 0x3F));
        return 3;
    }
    o[0] = (char)(0xF0 | (cp >> 18));
    o[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
    o[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
    o[3] = (char)(0x80 | (cp & 0x3F));
    return 4;
}

/* A string after its opening quote; the decoded text is never longer than the escaped one. */
static tldr_status parse_string(sj_parser *p, char **out)
{
    const char *end = p->s;
    while (*end && *end != '"') end += (*end == '\\' && end[1]) ? 2 : 1;
    if (*end != '"') return fail(p, "unterminated string");
    char *o = malloc((size_t)(end - p->s) + 1);
    if (!o) return nomem(p);
    size_t n = 0;
    while (*p->s != '"') {
        const unsigned char c = (unsigned char)*p->s;
        if (c < 0x20) {
            free(o);
            return fail(p, "control character in a string");
        }
        if (c != '\\') {
            o[n++] = (char)c;
            p->s++;
            continue;
        }
        const char e = p->s[1];
        p->s += 2;
        switch (e) {
        case '"': o[n++] = '"'; break;
        case '\\': o[n++] = '\\'; break;
        case '/': o[n++] = '/'; break;
        case 'b': o[n++] = '\b'; break;
        case 'f': o[n++] = '\f'; break;
        case 'n': o[n++] = '\n'; break;
        case 'r': o[n++] = '\r'; break;
        case 't': o[n++] = '\t'; break;
        case 'u': {
            unsigned cp, lo;
            if (!hex4(p->s, &cp)) {
                free(o);
                return fail(p, "bad \\u escape");
            }
            p->s += 4;
            if (cp >= 0xD800 && cp < 0xDC00 && p->s[0] == '\\' && p->s[1] == 'u' && hex4(p->s + 2, &lo) &&
                lo >= 0xDC00 && lo < 0xE000) {
                cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                p->s += 6;
            }
            n += put_utf8(o + n, cp); /* 6 escaped bytes (12 for a pair) become at most 4 */
            break;
        }
        default: free(o); return fail(p, "bad escape in a string");
        }
    }
    p->s++;
    o[n] = '\0';
    *out = o;
    return TLDR_OK;
}

static tldr_status parse_number(sj_parser *p, sj_value *v)
{
    const char *s = p->s;
    if (*s == '-') s++;
    if (*s == '0') s++;
    else if (*s >= '1' && *s <= '9') while (*s >= '0' && *s <= '9') s++;
    else return fail(p, "expected a value");
    if (*s == '.') {
        s++;
        if (!(*s >= '0' && *s <= '9')) return fail(p, "digits expected after '.'");
        while (*s >= '0' && *s <= '9') s++;
    }
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-') s++;
        if (!(*s >= '0' && *s <= '9')) return fail(p, "digits expected in the exponent");
        while (*s >= '0' && *s <= '9') s++;
    }
    v->kind = SJ_NUMBER;
    v->number = strtod(p->s, NULL);
    p->s = s;
    return TLDR_OK;
}

static tldr_status parse_value(sj_parser *p, sj_value *v);

static tldr_status grow(sj_parser *p, sj_value *v, size_t *cap, int with_keys)
{
    if (v->n < *cap) return TLDR_OK;
    const size_t c = *cap ? 2 * *cap : 8;
    sj_value *items = realloc(v->items, c * sizeof *items);
    if (!items) return nomem(p);
    v->items = items;
    if (with_keys) {
        char **keys = realloc(v->keys, c * sizeof *keys);
        if (!keys) return nomem(p);
        v->keys = keys;
    }
    *cap = c;
    return TLDR_OK;
}

/* An array or object after its opening bracket; members are added as they parse, so sj_free cleans up any error. */
static tldr_status parse_container(sj_parser *p, sj_value *v, int object)
{
    const char close = object ? '}' : ']';
    size_t cap = 0;
    v->kind = object ? SJ_OBJECT : SJ_ARRAY;
    if (++p->depth > SJ_MAX_DEPTH) return fail(p, "nested too deeply");
    skip_space(p);
    if (*p->s == close) {
        p->s++;
        p->depth--;
        return TLDR_OK;
    }
    for (;;) {
        tldr_status st = grow(p, v, &cap, object);
        if (st != TLDR_OK) return st;
        sj_value *item = &v->items[v->n];
        memset(item, 0, sizeof *item);
        if (object) {
            v->keys[v->n] = NULL;
            skip_space(p);
            if (*p->s != '"') return fail(p, "expected a member name");
            p->s++;
            v->n++;
            if ((st = parse_string(p, &v->keys[v->n - 1])) != TLDR_OK) return st;
            skip_space(p);
            if (*p->s != ':') return fail(p, "expected ':'");
            p->s++;
        } else {
            v->n++;
        }
        if ((st = parse_value(p, item)) != TLDR_OK) return st;
        skip_space(p);
        if (*p->s == ',') {
            p->s++;
            continue;
        }
        if (*p->s == close) {
            p->s++;
            p->depth--;
            return TLDR_OK;
        }
        return fail(p, object ? "expected ',' or '}'" : "expected ',' or ']'");
    }
}

static tldr_status parse_value(sj_parser *p, sj_value *v)
{
    skip_space(p);
    const char c = *p->s;
    if (c == '{' || c == '[') {
        p->s++;
        return parse_container(p, v, c == '{');
    }
    if (c == '"') {
        p->s++;
        v->kind = SJ_STRING;
        return parse_string(p, &v->string);
    }
    static const struct { const char *word; sj_kind kind; double value; } words[] = {
        {"true", SJ_BOOL, 1}, {"false", SJ_BOOL, 0}, {"null", SJ_NULL, 0}};
    for (int i = 0; i < 3; i++) {
        const size_t n = strlen(words[i].word);
        if (strncmp(p->s, words[i].word, n) == 0) {
            p->s += n;
            v->kind = words[i].kind;
            v->number = words[i].value;
            return TLDR_OK;
        }
    }
    return parse_number(p, v);
}

static void free_members(sj_value *v)
{
    for (size_t i = 0; i < v->n; i++) {
        free_members(&v->items[i]);
        if (v->keys) free(v->keys[i]);
    }
    free(v->items);
    free(v->keys);
    free(v->string);
}

void sj_free(sj_value *v)
{
    if (!v) return;
    free_members(v);
    free(v);
}

tldr_status sj_parse(const char *text, const char *name, sj_value **out, tldr_error *err)
{
    *out = NULL;
    sj_parser p = {text, text, name, err, 0};
    sj_value *v = calloc(1, sizeof *v);
    if (!v) return nomem(&p);
    tldr_status st = parse_value(&p, v);
    if (st == TLDR_OK) {
        skip_space(&p);
        if (*p.s) st = fail(&p, "text after the value");
    }
    if (st != TLDR_OK) {
        sj_free(v);
        return st;
    }
    *out = v;
    return TLDR_OK;
}

const sj_value *sj_get(const sj_value *v, const char *key)
{
    if (!v || v->kind != SJ_OBJECT) return NULL;
    for (size_t i = 0; i < v->n; i++)
        if (v->keys[i] && strcmp(v->keys[i], key) == 0) return &v->items[i];
    return NULL;
}

const char *sj_get_string(const sj_value *v, const char *key)
{
    const sj_value *m = sj_get(v, key);
    return m && m->kind == SJ_STRING ? m->string : NULL;
}

double sj_get_number(const sj_value *v, const char *key)
{
    const sj_value *m = sj_get(v, key);
    return m && m->kind == SJ_NUMBER ? m->number : NAN;
}
