/* Reports of a rod-model solve: per-rod contact intervals and peak forces, SVG plots and the motion filmstrip. */
#ifndef TLDR_APP_ROD_PLOTS_H
#define TLDR_APP_ROD_PLOTS_H

#include <stdio.h>

#include "app/solve.h"

#define TLDR_MAX_CONTACTS 16

/* What each rod did: time intervals with a contact force above threshold_N, peak |F| and peak lambda. */
typedef struct tldr_rod_usage {
    int ncontacts;
    double start_s[TLDR_MAX_CONTACTS], end_s[TLDR_MAX_CONTACTS];
    double peak_force_N, peak_lambda_N, max_extension_m;
} tldr_rod_usage;

/* Contact threshold: a tip counts as pushing when lambda_i > 1e-3 M g (far above the relaxation's residual force). */
tldr_status tldr_rod_usage_of(const tldr_solve_report *rep, double threshold_N, tldr_rod_usage *usage, int K,
                              tldr_error *err);

/* Writes roll.svg (theta, theta_dot), rods.svg (l_i, F_i, lambda_i), support.svg (N_s, friction use) and
 * motion.svg (filmstrip of sphere and rods at evenly spaced instants, to scale) into dir. */
tldr_status tldr_rod_plots_write(const tldr_solve_report *rep, const char *title, const char *dir, tldr_error *err);

#endif
