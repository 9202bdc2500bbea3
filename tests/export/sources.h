/* Plans to export in the tests: analytic rod programs with phase boundaries and an impact, a fast one, and the
 * shipped obstacle climb's reference schedule through the trapezoid interpolant. */
#ifndef TLDR_TESTS_EXPORT_SOURCES_H
#define TLDR_TESTS_EXPORT_SOURCES_H

#include "export/export.h"

/* 10 rods over 4 s (t = 0.5 .. 4.5 s), limits 0.1 m, 0.1 m/s, 50 N. Smooth sines; a phase boundary at 1.7234567 s
 * where every force jumps by 4 N, and an edge impact at 3.0312345 s where every rod's velocity jumps (a kink in the
 * extension) and the forces jump again. Contact: rod i in phase i mod 3. */
void smooth10_source(tldr_export_source *src);

/* 2 rods over 2 s with a 50 ms ramp at t = 1 s (extension 10 mm at up to 0.1 m/s, force 40 N): 20 Hz is too
 * slow for it. */
void fast_source(tldr_export_source *src);

/* The shipped obstacle climb (results/obstacle/schedule.csv): collocation points, phases, the edge impact at the
 * phase boundary; states quadratic and forces linear between the points (the trapezoid interpolant). */
typedef struct plan_csv plan_csv;
tldr_status plan_csv_load(const char *path, plan_csv **plan, tldr_export_source *src, tldr_error *err);
void plan_csv_free(plan_csv *plan);

#endif
