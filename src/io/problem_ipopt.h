/* solver.ipopt: a mapping of Ipopt option names to values, read into tldr_problem.solver.ipopt. Private to src/io.
 * Only the YAML is checked here (names, value types); the solver layer checks each option against Ipopt itself. */
#ifndef TLDR_IO_PROBLEM_IPOPT_H
#define TLDR_IO_PROBLEM_IPOPT_H

#include "io/problem.h"
#include "io/problem_values.h"

/* key: the `ipopt` key node; map: its value; path: "solver.ipopt". */
tldr_status pv_ipopt_options(const pv_ctx *c, const yt_node *key, const yt_node *map, const char *path,
                             tldr_problem *p);

#endif
