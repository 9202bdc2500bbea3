/* Shared by the explicit (consistent.c) and implicit (consistent_implicit.c) forms of the consistent model.
 * Private to src/model. */
#ifndef TLDR_MODEL_CONSISTENT_INTERNAL_H
#define TLDR_MODEL_CONSISTENT_INTERNAL_H

#include "model/consistent.h"
#include "model/consistent_gen.h"

/* The generated kernels' parameter vector P[TLDR_CGEN_NP] (with its derived constants) and the rods' body angles
 * alpha[K] [rad] from validated parameters. */
void tldr_consistent_pack(const tldr_consistent_params *p, double *P, double *alpha);

#endif
