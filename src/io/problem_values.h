/* Typed, validated reads of YAML tree nodes with "FILE:LINE:COL: message" errors. Private to src/io.
 *
 * Every reader takes the key node (for positions when the value is missing) and the value node, plus the full key
 * path ("robot.mass") used in the message, and returns TLDR_OK or TLDR_ERR_INPUT with err filled in. */
#ifndef TLDR_IO_PROBLEM_VALUES_H
#define TLDR_IO_PROBLEM_VALUES_H

#include <stddef.h>

#include "core/status.h"
#include "io/problem_names.h"
#include "io/yaml_tree.h"

#define PV_MAX_KEYS 16
#define PV_PATH_LEN 160

typedef struct pv_ctx {
    const char *file; /* FILE in messages */
    tldr_error *err;
} pv_ctx;

tldr_status pv_fail(const pv_ctx *c, int line, int col, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Checks that value is a mapping (the section `path`, whose accepted keys are listed in the message otherwise). */
tldr_status pv_section(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path,
                       const char *const *keys, size_t nkeys);

/* Validates the key of pair `pair` of mapping `map`: a scalar, not a duplicate, one of keys[0..nkeys). Sets *index,
 * records the key node in seen[*index] and writes the full key path to path[PV_PATH_LEN]. parent is "" at the top
 * level. */
tldr_status pv_key(const pv_ctx *c, const yt_node *map, size_t pair, const char *parent, const char *const *keys,
                   size_t nkeys, const yt_node **seen, size_t *index, char *path);

/* Finite decimal number; unit (or NULL) is named in messages. */
tldr_status pv_number(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path, const char *unit,
                      double *out);

/* The accepted range of a numeric key, both ends included; unit NULL for dimensionless keys. A lower end > 0
 * means the key must be positive; 0 means it may be zero. See problem_ranges.h. */
typedef struct pv_range {
    double lo, hi;
    const char *unit;
} pv_range;

/* Finite number within r. A sign error keeps the short message ("must be > 0 kg (got -3)"); any other value
 * outside gives the range ("must be in the range 0.001 .. 10 m (got 1e308)"). */
tldr_status pv_ranged(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path,
                      const pv_range *r, double *out);

/* Decimal integer in lo..hi (hi == INT_MAX means no upper bound). */
tldr_status pv_int(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path, int lo, int hi,
                   int *out);

tldr_status pv_bool(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path, int *out);

/* One of table's names; *out is its index. planned (may be NULL) lists names the format reserves for a later
 * version, which get a "not yet available" message instead of "unknown". */
tldr_status pv_enum(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path,
                    const name_table *table, const name_table *planned, int *out);

/* A problem name: 1..out_size-1 characters of [A-Za-z0-9._-], not "." or "..". */
tldr_status pv_name(const pv_ctx *c, const yt_node *key, const yt_node *value, const char *path, char *out,
                    size_t out_size);

/* Checks a name from any source; returns NULL if valid, else the reason. */
const char *pv_name_problem(const char *name, size_t len, size_t out_size);

#endif
