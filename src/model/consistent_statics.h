/* Quasi-static climbing of the consistent model (docs/model.md §4.4): with what force, and with which rod, can the
 * sphere be held at each pivot angle on the step's edge?
 *
 * At pivot angle phi (phi0 = acos((r - h)/r) when the sphere first touches the edge, 0 when it lands on the top) the
 * centre is C = (x_e - r sin phi, h + r cos phi) and the weight m_tot g pulls it back with the moment m_tot g r sin phi
 * about the edge E = (x_e, h). One rod i, at zeta_i = theta + alpha_i in (0, pi/2) (behind and below the centre),
 * standing on the lower ground (l_i = C_y / cos zeta_i - r within the stroke) with tip friction T = mu_t lambda
 * pushing the robot forward, balances it when
 *     lambda (r sin phi + C_y tan zeta - mu_t h) = m_tot g r sin phi,      F = lambda (cos zeta + mu_t sin zeta)
 * (massless rods: the moving masses' share of the moment is a few mm of lever, neglected). The edge then carries
 * R = m_tot g y - (T, lambda), with R_n = R.n, R_t = R.t, n = (-sin phi, cos phi), t = (cos phi, sin phi), and needs
 * the friction |R_t| / R_n. These are the numbers behind the pre-solve checks of a climb and its starting guess. */
#ifndef TLDR_MODEL_CONSISTENT_STATICS_H
#define TLDR_MODEL_CONSISTENT_STATICS_H

#include "model/consistent.h"

typedef struct tldr_climb_push {
    int rod;                     /* the rod needing the least actuator force; -1: no rod reaches the lower ground */
    double zeta_rad;             /* its angle from the downward vertical */
    double extension_m;          /* its extension with the tip on the lower ground */
    double lambda_N, force_N;    /* tip normal force, actuator force */
    double edge_normal_N, edge_tangential_N; /* the edge's reaction */
    double edge_friction;        /* |R_t| / R_n the edge must provide (INFINITY when R_n <= 0) */
} tldr_climb_push;

/* The static push at pivot angle phi [rad] with the least actuator force (p must be valid). */
tldr_climb_push tldr_climb_static_push(const tldr_consistent_params *p, double phi);

/* Over the pivot, phi in (0, phi0], sampled at `samples` angles (>= 2): the push at onset (phi0), the largest of the
 * least forces and where, the largest edge friction needed, and the range of angles where no rod reaches. */
typedef struct tldr_climb_statics {
    tldr_climb_push onset;        /* at phi0, the sphere just touching the edge */
    double peak_force_N, peak_phi_rad;
    double edge_friction_needed;  /* max over the sampled angles where a rod reaches */
    double unreachable_lo_rad, unreachable_hi_rad; /* angles with no rod on the lower ground (NAN, NAN: none) */
} tldr_climb_statics;

void tldr_climb_statics_of(const tldr_consistent_params *p, int samples, tldr_climb_statics *out);

#endif
