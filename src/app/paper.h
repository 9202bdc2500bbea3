/* `tldropt paper`: reproduces the seed paper's numeric claims and figures.
 *
 * Prints a table (quantity | paper says | printed formula | corrected | note) comparing what the paper states with
 * what its equations give as printed and with errata E5–E8 applied (src/model/paper.h), and writes the figures
 *   <outdir>/phase_portrait.svg      ζ̇ over ζ for ζ̈ = A sin ζ, A = 10 (top) and A = 0.15 (bottom)
 *                                    (the paper's figure "Analytical solution"), orbits incl. the separatrix;
 *   <outdir>/force_vs_geometry.svg   the geometric rate limit ζ̇_geo(ζ) for l̇ = 0.02, 0.05, 0.1, 0.5 m/s
 *                                    (r = 0.4 m, l_max = 0.1 m) against the force solution (separatrix) for
 *                                    A = 0.15, with the stroke limit ζ_max (the paper's figure
 *                                    "ForceVsGeometricalLimitaion").
 * outdir is created if missing (mkdir -p); files are written atomically. outdir NULL = table only; out NULL = no
 * table. */
#ifndef TLDR_APP_PAPER_H
#define TLDR_APP_PAPER_H

#include <stdio.h>

#include "core/status.h"

tldr_status tldr_app_paper(const char *outdir, FILE *out, tldr_error *err);

/* The figures alone (used by tldr_app_paper; exposed for tests). */
tldr_status tldr_app_paper_phase_portrait(const char *path, tldr_error *err);
tldr_status tldr_app_paper_force_vs_geometry(const char *path, tldr_error *err);

#endif
