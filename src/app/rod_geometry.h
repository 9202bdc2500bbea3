/* Where the sphere and its rod tips are, in the world frame (x forward, y up, the lower ground at y = 0), for a rod
 * task's solution; and the check that no tip enters a climb's step. Private to src/app. */
#ifndef TLDR_APP_ROD_GEOMETRY_H
#define TLDR_APP_ROD_GEOMETRY_H

#include "app/solve.h"

/* Centre of the sphere [m] for state x of phase p: rolling (mode R) or pivoting on the step edge (mode E, the
 * phase whose model has the edge reaction R_n). */
void tldr_rod_centre(const tldr_solve_report *rep, int p, const double *x, double *cx_m, double *cy_m);

/* Tip of rod i [m] for state x of phase p: centre + (r + l_i) (-sin zeta_i, -cos zeta_i), zeta_i = theta + alpha_i. */
void tldr_rod_tip(const tldr_solve_report *rep, int p, const double *x, int i, double *tx_m, double *ty_m);

/* The deepest a rod tip gets inside a climb's step (x > x_e and y < h; depth = min(x - x_e, h - y)), sampled at
 * `samples` sub-steps of every interval through the interpolant. The model's contacts are on the lower ground only,
 * so a tip inside the step is a schedule the real robot cannot execute. depth 0: none. */
typedef struct tldr_step_intrusion {
    double depth_m;
    int rod;      /* -1 when depth is 0 */
    double t_s;
} tldr_step_intrusion;

tldr_status tldr_rod_step_intrusion(const tldr_solve_report *rep, int samples, tldr_step_intrusion *out,
                                    tldr_error *err);

#endif
