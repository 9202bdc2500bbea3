/* The file-format spelling of every enum value, shared by the loader and the printer. Private to src/io.
 * Each table is indexed by the enum value, so the loader's index is the value. */
#ifndef TLDR_IO_PROBLEM_NAMES_H
#define TLDR_IO_PROBLEM_NAMES_H

#include <stddef.h>

#include "io/problem.h"

typedef struct name_table {
    const char *const *names;
    size_t count;
} name_table;

extern const name_table tldr_task_type_names;
extern const name_table tldr_model_kind_names;
extern const name_table tldr_objective_kind_names;
extern const name_table tldr_transcription_kind_names;
extern const name_table tldr_hessian_kind_names;
extern const name_table tldr_linear_solver_names;
extern const name_table tldr_sequencing_kind_names;
extern const name_table tldr_warm_start_kind_names;

/* Models the format knows about but this version cannot solve yet: accepted by no key, named in messages. */

const char *tldr_hessian_kind_name(tldr_hessian_kind k);

/* Derived defaults, shared so that the printer can tell a derived value from a set one. */
#define TLDR_DEFAULT_HORIZON_S 100.0 /* upper bound on the final time for min_time */

/* robot.inertia default: a solid ball, 2/5 m r^2 (kg m^2). */
double tldr_default_inertia(double mass_kg, double radius_m);

#endif
