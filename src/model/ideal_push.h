/* The ideal pusher: a sphere rolling without slip on flat ground, driven by a horizontal force F at its centre.
 *
 *   (M + I/r^2) dv/dt = F,   dx/dt = v,   roll angle theta = x / r
 *
 * States x = (x [m], v [m/s]); control u = (F [N]); path outputs c = (theta [rad]).
 * It is the "moving obstacle" limit of the consistent model (docs/models.md) and the walking skeleton's model. */
#ifndef TLDR_MODEL_IDEAL_PUSH_H
#define TLDR_MODEL_IDEAL_PUSH_H

#include "model/model.h"

typedef struct tldr_ideal_push_params {
    double radius_m;     /* r > 0 */
    double mass_kg;      /* M > 0 */
    double inertia_kgm2; /* I about the centre, > 0 */
} tldr_ideal_push_params;

/* Effective translational mass M + I/r^2 [kg]. */
double tldr_ideal_push_effective_mass(const tldr_ideal_push_params *p);

/* Creates the model; fails with TLDR_ERR_INVALID naming the bad parameter. */
tldr_status tldr_ideal_push_create(tldr_model *m, const tldr_ideal_push_params *p, tldr_error *err);

#endif
