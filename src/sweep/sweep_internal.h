/* The sweep's layout and the helpers its files share. Private to src/sweep. */
#ifndef TLDR_SWEEP_SWEEP_INTERNAL_H
#define TLDR_SWEEP_SWEEP_INTERNAL_H

#include <stddef.h>

#include "io/yaml_doc.h"
#include "sweep/sweep.h"

/* Which file a tree node came from (yt_node.origin), so a point's loader message can name it. */
enum { ORIGIN_BASE = 0, ORIGIN_SWEEP = 1, ORIGIN_MADE = 2 };

#define SWEEP_KEY_LEN 160

typedef struct sweep_value {
    char *text;     /* as it goes into the point's file */
    int plain;      /* 0: written quoted (a quoted list item stays quoted) */
    int line, col;  /* where the sweep file sets it: the list item, or the range's mapping */
} sweep_value;

typedef struct sweep_axis {
    char key[SWEEP_KEY_LEN]; /* problem key path */
    char unit[24];
    int line, col;           /* the axis key in the sweep file */
    int is_range, log_scale;
    double from, to;         /* ranges */
    int nvalues;
    sweep_value *values;     /* grid, zip: the axis' values; sample: one drawn value per point */
} sweep_axis;

struct tldr_sweep {
    char path[4096];      /* the sweep file as given */
    char base_path[4096]; /* the base problem file; "" for an inline base (its nodes are the sweep file's) */
    char name[128];
    char base_name[128];  /* the base problem's name, the stem of the points' names */
    tldr_sweep_combine combine;
    int samples;
    long seed;
    int naxes;
    sweep_axis axis[TLDR_SWEEP_MAX_AXES];
    int axes_line, axes_col, name_line, name_col;
    yt_node *base;        /* the base problem's tree */
    yt_node *overrides;   /* the overrides: mapping (key path -> value), or NULL */
    int npoints;
    int *index;           /* npoints x naxes: the value of axis a at point p is axis[a].values[index[p * naxes + a]] */
    int id_width;
    char *ids;            /* npoints ids of id_width + 1 chars each */
};

/* spec.c: the sweep file's keys into sw (everything but the points). */
tldr_status sweep_parse_file(tldr_sweep *sw, const char *text, size_t len, tldr_error *err);

/* expand.c: the points (sw->index, and for a sample the drawn values). */
tldr_status sweep_expand(tldr_sweep *sw, tldr_error *err);

/* point.c: the tree of point p's problem file (the caller frees it with yt_free). */
tldr_status sweep_point_tree(const tldr_sweep *sw, int p, yt_node **root, tldr_error *err);

/* "FILE:LINE:COL: " of a sweep-file position. */
tldr_status sweep_fail(const tldr_sweep *sw, int line, int col, tldr_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* Numbers as the sweep writes them into point files and tables: 12 significant digits (%.12g). */
void sweep_format_number(double v, char *buf, size_t n);

/* Paths inside DIR; TLDR_ERR_INPUT when the result does not fit. */
tldr_status sweep_path(char *out, size_t n, tldr_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* The whole content of a small file, NUL-terminated (*text freed by the caller); TLDR_ERR_IO with errno text,
 * *text NULL when it does not exist (*missing = 1). */
tldr_status sweep_read_small(const char *path, char **text, int *missing, tldr_error *err);

/* Writes text to path atomically (core/atomic_file.h). */
tldr_status sweep_write_atomic(const char *path, const char *text, size_t len, tldr_error *err);

#endif
