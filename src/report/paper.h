/* The paper reproduction (Zevering et al., 2024; docs/models.md): its numeric claims next to what its printed and
 * corrected equations give, and its figures.
 *
 * The table: quantity | paper says | printed formula | corrected | note, comparing what the paper states with what
 * its equations give as printed and with errata E5-E8 applied (src/model/paper.h). The figures:
 *   phase_portrait.svg      zeta_dot over zeta for zeta'' = A sin zeta, A = 10 (top) and A = 0.15 (bottom)
 *                           (the paper's figure "Analytical solution"), orbits incl. the separatrix;
 *   force_vs_geometry.svg   the geometric rate limit zeta_dot_geo(zeta) for l_dot = 0.02, 0.05, 0.1, 0.5 m/s
 *                           (r = 0.4 m, l_max = 0.1 m) against the force solution (separatrix) for A = 0.15, with
 *                           the stroke limit zeta_max (the paper's figure "ForceVsGeometricalLimitaion").
 * Every number is computed by src/model/paper.c or src/model/geometry.c at run time. */
#ifndef TLDR_REPORT_PAPER_H
#define TLDR_REPORT_PAPER_H

#include <stdio.h>

#include "core/status.h"

/* The table, to out (NULL: computed, not printed). */
tldr_status tldr_paper_table(FILE *out, tldr_error *err);

/* The figures, each as one SVG document to f. */
tldr_status tldr_paper_phase_portrait(FILE *f, tldr_error *err);
tldr_status tldr_paper_force_vs_geometry(FILE *f, tldr_error *err);

#endif
