/* SVG plots of a solved schedule. */
#ifndef TLDR_APP_PLOTS_H
#define TLDR_APP_PLOTS_H

#include "app/solve.h"

/* Writes one SVG with a stacked panel per state and control of the (single-model) solution over time — per-rod
 * variables ("l_0", "l_1", ...) share one panel — the transcription's interpolant sampled 10 times per interval as
 * lines, and for single variables the collocation points as markers. */
tldr_status tldr_app_plot_schedule(const tldr_solve_report *rep, const char *title, const char *path,
                                   tldr_error *err);

#endif
