/* Enum <-> file-format names. Tables are const data (no mutable state). */
#include "io/problem_names.h"

static const char *const task_types[] = {"roll", "climb"};
static const char *const models[] = {"ideal-push", "consistent", "paper", "paper-corrected"};
static const char *const objectives[] = {"min_time", "min_effort", "min_work"};
static const char *const transcriptions[] = {"trapezoid", "hermite-simpson"};
static const char *const hessians[] = {"exact", "limited-memory"};
/* Debian's Ipopt has only MUMPS; ma27/ma57/pardiso fail and ma97 aborts the process, so only mumps is accepted. */
static const char *const linear_solvers[] = {"mumps"};
static const char *const sequencings[] = {"implicit", "scheduled"};
static const char *const warm_starts[] = {"none", "scheduled"};

#define TABLE(a) {a, sizeof a / sizeof a[0]}
const name_table tldr_task_type_names = TABLE(task_types);
const name_table tldr_model_kind_names = TABLE(models);
const name_table tldr_objective_kind_names = TABLE(objectives);
const name_table tldr_transcription_kind_names = TABLE(transcriptions);
const name_table tldr_hessian_kind_names = TABLE(hessians);
const name_table tldr_linear_solver_names = TABLE(linear_solvers);
const name_table tldr_sequencing_kind_names = TABLE(sequencings);
const name_table tldr_warm_start_kind_names = TABLE(warm_starts);

static const char *lookup(const name_table *t, int value)
{
    return (value >= 0 && (size_t)value < t->count) ? t->names[value] : "unknown";
}

const char *tldr_task_type_name(tldr_task_type t) { return lookup(&tldr_task_type_names, (int)t); }
const char *tldr_model_kind_name(tldr_model_kind k) { return lookup(&tldr_model_kind_names, (int)k); }
const char *tldr_objective_kind_name(tldr_objective_kind k) { return lookup(&tldr_objective_kind_names, (int)k); }
const char *tldr_transcription_kind_name(tldr_transcription_kind k)
{
    return lookup(&tldr_transcription_kind_names, (int)k);
}
const char *tldr_sequencing_kind_name(tldr_sequencing_kind k) { return lookup(&tldr_sequencing_kind_names, (int)k); }
const char *tldr_warm_start_kind_name(tldr_warm_start_kind k) { return lookup(&tldr_warm_start_kind_names, (int)k); }
const char *tldr_hessian_kind_name(tldr_hessian_kind k) { return lookup(&tldr_hessian_kind_names, (int)k); }

double tldr_default_inertia(double mass_kg, double radius_m) { return 0.4 * mass_kg * radius_m * radius_m; }
