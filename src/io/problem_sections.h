/* Loaders of the problem file's later sections, one file each (private to src/io; problem_load.c dispatches). */
#ifndef TLDR_IO_PROBLEM_SECTIONS_H
#define TLDR_IO_PROBLEM_SECTIONS_H

#include "io/problem.h"
#include "io/problem_values.h"

/* export: (problem_export.c) */
void tldr_problem_export_defaults(tldr_problem *p);
tldr_status tldr_problem_load_export(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p);

/* A section kept as options (problem_options.c): nested mappings of plain scalars flattened to "a.b" paths. */
tldr_status tldr_problem_load_options(const pv_ctx *c, const yt_node *key, const yt_node *map, const char *section,
                                      tldr_problem_options *out);

#endif
