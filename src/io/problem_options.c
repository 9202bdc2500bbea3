/* Sections kept as options for a later layer (problem.h tldr_problem_options): simulate:. The loader checks the shape
 * (mappings of plain scalars, at most two levels, no duplicates); the keys and values are the interpreting layer's
 * to check, with these positions for the messages. */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "io/problem_sections.h"

static tldr_status collect(const pv_ctx *c, const yt_node *map, const char *section, const char *prefix, int depth,
                           tldr_problem_options *out)
{
    for (size_t i = 0; i < map->n / 2; i++) {
        const yt_node *k = map->items[2 * i], *v = map->items[2 * i + 1];
        char path[96];
        if (k->kind != YT_SCALAR || !k->plain || k->len == 0 || strlen(k->text) != k->len)
            return pv_fail(c, k->line, k->col, "%s%s%s: keys must be plain words", section, prefix[0] ? "." : "",
                           prefix);
        /* the keys are kept as "a.b" paths and printed back as nested mappings: a '.' or a space in a key would
         * print as another key */
        for (size_t j = 0; j < k->len; j++)
            if (!isalnum((unsigned char)k->text[j]) && k->text[j] != '_' && k->text[j] != '-')
                return pv_fail(c, k->line, k->col,
                               "%s%s%s: keys must be plain words (got \"%.40s\": letters, digits, '_' and '-' only; "
                               "nest a mapping instead of writing a '.')",
                               section, prefix[0] ? "." : "", prefix, k->text);
        snprintf(path, sizeof path, "%s%s%s", prefix, prefix[0] ? "." : "", k->text);
        for (int j = 0; j < out->n; j++)
            if (strcmp(out->item[j].key, path) == 0)
                return pv_fail(c, k->line, k->col, "duplicate key %s.%s (first given at %d:%d)", section, path,
                               out->item[j].key_loc.line, out->item[j].key_loc.col);
        if (v->kind == YT_MAPPING) {
            if (depth >= 2) return pv_fail(c, v->line, v->col, "%s.%s: nested too deep (two levels at most)", section, path);
            tldr_status st = collect(c, v, section, path, depth + 1, out);
            if (st != TLDR_OK) return st;
            continue;
        }
        if (v->kind != YT_SCALAR || yt_is_null(v))
            return pv_fail(c, v->kind == YT_SCALAR ? k->line : v->line, v->kind == YT_SCALAR ? k->col : v->col,
                           "%s.%s %s", section, path, v->kind == YT_SCALAR ? "has no value" : "must be a single value");
        if (!v->plain) return pv_fail(c, v->line, v->col, "%s.%s: quoted values are not accepted (got \"%s\")", section,
                                      path, v->text);
        /* the value is printed back as it was read (tldr_problem_print): a plain scalar that runs over several
         * lines is read with its line breaks, which would print as another key */
        for (size_t j = 0; j < v->len; j++)
            if (((unsigned char)v->text[j] < 0x20 && v->text[j] != '\t') || v->text[j] == 0x7F)
                return pv_fail(c, v->line, v->col, "%s.%s: a value must be one line of text (got a line break or "
                               "control character 0x%02X in it)", section, path, (unsigned)(unsigned char)v->text[j]);
        if (out->n == TLDR_MAX_OPTIONS)
            return pv_fail(c, k->line, k->col, "%s: more than %d keys", section, TLDR_MAX_OPTIONS);
        if (strlen(path) >= sizeof out->item[0].key || v->len >= sizeof out->item[0].value)
            return pv_fail(c, k->line, k->col, "%s.%s: key or value too long", section, path);
        tldr_problem_option *o = &out->item[out->n++];
        /* both lengths were checked above; a plain value has no NUL */
        memcpy(o->key, path, strlen(path) + 1);
        memcpy(o->value, v->text, v->len + 1);
        o->key_loc = (tldr_src_loc){k->line, k->col};
        o->value_loc = (tldr_src_loc){v->line, v->col};
    }
    return TLDR_OK;
}

tldr_status tldr_problem_load_options(const pv_ctx *c, const yt_node *key, const yt_node *map, const char *section,
                                      tldr_problem_options *out)
{
    if (yt_is_null(map) || map->kind != YT_MAPPING)
        return pv_fail(c, map->kind == YT_SCALAR ? key->line : map->line, map->kind == YT_SCALAR ? key->col : map->col,
                       "%s must be a mapping of keys (docs/simulation.md)", section);
    out->n = 0;
    return collect(c, map, section, "", 1, out);
}
