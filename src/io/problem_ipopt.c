/* solver.ipopt: any Ipopt option by name (docs/problem-format.md, "solver.ipopt").
 *
 * Value types follow the YAML text, because Ipopt's setters are typed: a plain decimal integer is an integer
 * (the solver layer passes it on as a number when Ipopt registered the option as one), a plain number with a
 * fraction or exponent is a number, anything else (a word, quoted text) a string; YAML true/false become Ipopt's
 * yes/no. Whether the name exists and the value fits its type and range is Ipopt's to say: that check lives in the
 * solver layer, which reports the option's position recorded here. */
#include "io/problem_ipopt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/scalar.h"

/* Ipopt's option names are lower-case words joined by underscores (digits allowed). */
static int valid_name(const char *s, size_t len)
{
    if (len == 0 || len >= sizeof ((tldr_problem_ipopt_option *)0)->name) return 0;
    for (size_t i = 0; i < len; i++)
        if (!((s[i] >= 'a' && s[i] <= 'z') || (s[i] >= '0' && s[i] <= '9') || s[i] == '_')) return 0;
    return 1;
}

static tldr_status read_value(const pv_ctx *c, const yt_node *key, const yt_node *v, const char *path,
                              tldr_problem_ipopt_option *o)
{
    if (v->kind != YT_SCALAR)
        return pv_fail(c, v->line, v->col, "%s must be a single value (a word, an integer or a number), not a %s",
                       path, v->kind == YT_MAPPING ? "mapping" : "list");
    if (v->plain && yt_is_null(v))
        return pv_fail(c, key->line, key->col, "%s has no value", path);
    if (memchr(v->text, '\0', v->len))
        return pv_fail(c, v->line, v->col, "%s contains a NUL character", path);
    o->loc = (tldr_src_loc){v->line, v->col};
    if (v->plain) {
        long li;
        double d;
        int b;
        scalar_result ri = scalar_integer(v->text, v->len, &li);
        if (ri == SCALAR_OK) {
            o->kind = TLDR_IPOPT_VALUE_INTEGER;
            o->integer = li;
            return TLDR_OK;
        }
        scalar_result rn = scalar_number(v->text, v->len, &d);
        if (rn == SCALAR_OK) {
            o->kind = TLDR_IPOPT_VALUE_NUMBER;
            o->number = d;
            return TLDR_OK;
        }
        if (rn == SCALAR_NON_FINITE || rn == SCALAR_OUT_OF_RANGE || ri == SCALAR_OUT_OF_RANGE)
            return pv_fail(c, v->line, v->col, "%s must be a finite number that fits a double (got %s)", path,
                           v->text);
        if (rn == SCALAR_LEADING_ZERO)
            return pv_fail(c, v->line, v->col, "%s: a leading zero is ambiguous in YAML (octal or decimal); write %s "
                           "without it", path, v->text);
        if ((strcmp(v->text, "true") == 0 || strcmp(v->text, "True") == 0 || strcmp(v->text, "TRUE") == 0 ||
             strcmp(v->text, "false") == 0 || strcmp(v->text, "False") == 0 || strcmp(v->text, "FALSE") == 0) &&
            scalar_bool(v->text, &b)) {
            o->kind = TLDR_IPOPT_VALUE_STRING;
            snprintf(o->text, sizeof o->text, "%s", b ? "yes" : "no");
            return TLDR_OK;
        }
    }
    if (v->len >= sizeof o->text)
        return pv_fail(c, v->line, v->col, "%s is longer than %zu characters", path, sizeof o->text - 1);
    o->kind = TLDR_IPOPT_VALUE_STRING;
    memcpy(o->text, v->text, v->len);
    o->text[v->len] = '\0';
    return TLDR_OK;
}

tldr_status pv_ipopt_options(const pv_ctx *c, const yt_node *key, const yt_node *map, const char *path,
                             tldr_problem *p)
{
    if (map->kind != YT_MAPPING) {
        if (map->kind == YT_SCALAR && yt_is_null(map))
            return pv_fail(c, key->line, key->col, "%s has no value; expected a mapping of Ipopt option names to "
                           "values, e.g. {mu_strategy: adaptive}", path);
        return pv_fail(c, map->line, map->col, "%s must be a mapping of Ipopt option names to values, e.g. "
                       "{mu_strategy: adaptive}", path);
    }
    p->solver.n_ipopt = 0;
    for (size_t i = 0; i < map->n / 2; i++) {
        const yt_node *kn = map->items[2 * i], *v = map->items[2 * i + 1];
        if (kn->kind != YT_SCALAR || !valid_name(kn->text, kn->len))
            return pv_fail(c, kn->line, kn->col, "%s: option names are Ipopt's, lower-case letters, digits and "
                           "underscores (at most 63), e.g. mu_strategy", path);
        for (size_t j = 0; j < i; j++) {
            const yt_node *prev = map->items[2 * j];
            if (prev->len == kn->len && memcmp(prev->text, kn->text, kn->len) == 0)
                return pv_fail(c, kn->line, kn->col, "duplicate key %s.%s (first given at %d:%d)", path, kn->text,
                               prev->line, prev->col);
        }
        if (p->solver.n_ipopt >= TLDR_MAX_IPOPT_OPTIONS)
            return pv_fail(c, kn->line, kn->col, "%s: at most %d options", path, TLDR_MAX_IPOPT_OPTIONS);
        char opath[PV_PATH_LEN];
        snprintf(opath, sizeof opath, "%s.%s", path, kn->text);
        tldr_problem_ipopt_option *o = &p->solver.ipopt[p->solver.n_ipopt];
        memset(o, 0, sizeof *o);
        memcpy(o->name, kn->text, kn->len);
        o->name[kn->len] = '\0';
        tldr_status st = read_value(c, kn, v, opath, o);
        if (st != TLDR_OK) return st;
        p->solver.n_ipopt++;
    }
    return TLDR_OK;
}

/* The shortest %.*g that reads back to x, with ".0" added when it would read as an integer. */
static void number_text(double x, char *buf, size_t size)
{
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(buf, size, "%.*g", prec, x);
        if (strtod(buf, NULL) == x) break;
    }
    if (!strpbrk(buf, ".eE")) {
        size_t n = strlen(buf);
        if (n + 2 < size) memcpy(buf + n, ".0", 3);
    }
}

void tldr_problem_print_ipopt(FILE *out, const tldr_problem *p)
{
    if (p->solver.n_ipopt <= 0) return;
    fputs("  ipopt:\n", out);
    for (int k = 0; k < p->solver.n_ipopt; k++) {
        const tldr_problem_ipopt_option *o = &p->solver.ipopt[k];
        fprintf(out, "    %s: ", o->name);
        if (o->kind == TLDR_IPOPT_VALUE_INTEGER) {
            fprintf(out, "%ld", o->integer);
        } else if (o->kind == TLDR_IPOPT_VALUE_NUMBER) {
            char buf[40];
            number_text(o->number, buf, sizeof buf);
            fputs(buf, out);
        } else { /* double-quoted, so that "10" or "yes" stay strings */
            fputc('"', out);
            for (const char *c = o->text; *c; c++) {
                if (*c == '"' || *c == '\\') fprintf(out, "\\%c", *c);
                else if ((unsigned char)*c < 0x20) fprintf(out, "\\x%02X", (unsigned char)*c);
                else fputc(*c, out);
            }
            fputc('"', out);
        }
        fputc('\n', out);
    }
}
