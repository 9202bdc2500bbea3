/* A small JSON reader for the files the sweep reads back: the points' summary.json and outcome.json and its own
 * plan.json. The whole document becomes a tree of values; objects keep their members in order. Private to
 * src/sweep. */
#ifndef TLDR_SWEEP_JSON_READ_H
#define TLDR_SWEEP_JSON_READ_H

#include <stddef.h>

#include "core/status.h"

typedef enum sj_kind { SJ_NULL, SJ_BOOL, SJ_NUMBER, SJ_STRING, SJ_ARRAY, SJ_OBJECT } sj_kind;

typedef struct sj_value {
    sj_kind kind;
    double number;            /* SJ_NUMBER; SJ_BOOL: 0 or 1 */
    char *string;             /* SJ_STRING (UTF-8, NUL-terminated) */
    size_t n;                 /* members of an array or object */
    struct sj_value *items;   /* their values */
    char **keys;              /* SJ_OBJECT: their names */
} sj_value;

/* Parses text (NUL-terminated) as one JSON value. TLDR_ERR_INPUT "NAME: JSON error at line L, column C: ..." where
 * it is not JSON; *out is freed with sj_free. */
tldr_status sj_parse(const char *text, const char *name, sj_value **out, tldr_error *err);

void sj_free(sj_value *v);

/* The member `key` of an object; NULL when v is not an object or has none. */
const sj_value *sj_get(const sj_value *v, const char *key);

/* Typed reads of a member: the string (NULL when absent or not a string), the number (NAN when absent or not one). */
const char *sj_get_string(const sj_value *v, const char *key);
double sj_get_number(const sj_value *v, const char *key);

#endif
