/* Pieces of the plant shared by plant.c and plant_forces.c. */
#ifndef TLDR_SIM_PLANT_INTERNAL_H
#define TLDR_SIM_PLANT_INTERNAL_H

#include <stddef.h>

#include "sim/plant.h"

/* Row-major entry (r, c) of the n x 2n force-derivative matrix A. */
#define PLANT_A(pl, r, c) ((pl)->A[(size_t)(r) * 2 * (size_t)(pl)->n + (size_t)(c)])

/* sin and cos of every zeta_i = theta + alpha_i into pl->sz, pl->cz. */
void tldr_plant_trig(tldr_plant *pl, const double *y);

/* Adds every force element (actuators, end stops, contacts) to pl->Q and fills the diagnostics of ev; when jac != 0
 * also adds dQ/d(q, qdot) to pl->A. Needs tldr_plant_trig first; pl->Q (and pl->A) must be zeroed by the caller. */
void tldr_plant_forces(tldr_plant *pl, const double *y, const tldr_sim_setpoint *sp, tldr_plant_eval *ev, int jac);

/* Signed gaps only (no forces), nc entries. Needs tldr_plant_trig first. */
void tldr_plant_contact_gaps(const tldr_plant *pl, const double *y, double *g);

#endif
