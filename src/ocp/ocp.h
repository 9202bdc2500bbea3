/* Optimal-control problems and their direct-collocation transcription.
 *
 * A problem has one or more phases in sequence. Phase p runs a model (src/model/model.h) over a duration T_p
 * (fixed or free, bounded) on a uniform mesh of N_p intervals, and starts when phase p-1 ends.
 *
 *   minimise   sum_p [ w_T,p T_p + integral over phase p of L_p(y) dt ]
 *   L_p(y)   = sum_j lag_lin[j] y_j + lag_quad[j] y_j^2,      y = (x, u, c(x, u))   (states, controls, outputs)
 *   subject to dx/dt = f(x, u); x_lo <= x <= x_hi, u_lo <= u <= u_hi, c_lo <= c <= c_hi at every collocation point;
 *              x0_lo <= x(start) <= x0_hi, xf_lo <= x(end) <= xf_hi, cf_lo <= c(end) <= cf_hi;
 *              links: x_{p+1}(start)[to] = x_p(end)[from]  (continuity of chosen states between phases).
 *
 * Transcriptions: trapezoidal (points = nodes) and Hermite–Simpson in separated form (points = nodes and interval
 * midpoints, each with its own state and control). Path bounds hold at every point. The NLP's constraint Jacobian
 * and Lagrangian Hessian are exact and sparse, assembled from the model's derivatives; the sparsity is computed once
 * by tldr_ocp_build. Which path outputs become constraint rows is fixed at build time (those with a finite bound);
 * the bound values themselves, the objective weights' values (not their sparsity) and the initial guess may change
 * between solves without rebuilding — that is what homotopies on a relaxation parameter use.
 *
 * Scaling (docs/ocp.md): each state/control/output/duration has a scale factor; 0 means automatic, the largest
 * finite magnitude among its bounds (states also their boundary bounds), or 1 if all are infinite. The solver sees
 * variables divided by their scale and each defect row divided by its state's scale, each path row by its output's.
 */
#ifndef TLDR_OCP_OCP_H
#define TLDR_OCP_OCP_H

#include "model/model.h"
#include "solver/nlp.h"

typedef enum tldr_transcription {
    TLDR_TRAPEZOID = 0,
    TLDR_HERMITE_SIMPSON = 1
} tldr_transcription;

/* One phase. Arrays are allocated by tldr_ocp_add_phase with neutral defaults (bounds +-INFINITY, weights 0,
 * scales 0 = automatic, guesses NAN = automatic); the caller writes into them before tldr_ocp_build. */
typedef struct tldr_phase {
    const tldr_model *model; /* borrowed; must outlive the ocp */
    int nx, nu, nc;
    int intervals;
    double duration_lo_s, duration_hi_s; /* fixed duration: lo == hi */
    double duration_guess_s;             /* NAN: automatic */
    double duration_scale_s;             /* 0: automatic */
    double mayer_duration;               /* objective weight on T_p */
    double *x_lo, *x_hi, *u_lo, *u_hi, *c_lo, *c_hi;
    double *x0_lo, *x0_hi, *xf_lo, *xf_hi, *cf_lo, *cf_hi;
    double *lag_lin, *lag_quad;            /* nx + nu + nc, over y = (x, u, c) */
    double *x_scale, *u_scale, *c_scale;   /* 0: automatic */
    double *x_guess0, *x_guessf, *u_guess; /* straight-line initial guess; NAN: automatic */
} tldr_phase;

typedef struct tldr_ocp tldr_ocp; /* opaque */

typedef struct tldr_ocp_settings {
    tldr_transcription transcription;
    double obj_scale; /* 0: 1 */
    /* Trapezoid: also bound the quadratic state interpolant at every interval midpoint (default 1). Without it a
     * state bound holds at the nodes only, and the interpolated schedule can overshoot it between them by up to
     * h |delta f| / 8. (Hermite–Simpson bounds its midpoints anyway: they are collocation points.) */
    int bound_midpoints;
} tldr_ocp_settings;

void tldr_ocp_settings_default(tldr_ocp_settings *s);

tldr_status tldr_ocp_create(tldr_ocp **ocp, const tldr_ocp_settings *s, tldr_error *err);
void tldr_ocp_free(tldr_ocp *ocp);

/* Appends a phase; *phase points into the ocp (valid until tldr_ocp_free). */
tldr_status tldr_ocp_add_phase(tldr_ocp *ocp, const tldr_model *model, int intervals, tldr_phase **phase,
                               tldr_error *err);

/* Requires x_{to_phase}(start)[to_state] = x_{to_phase-1}(end)[from_state]; to_phase >= 1. */
tldr_status tldr_ocp_link(tldr_ocp *ocp, int to_phase, int from_state, int to_state, tldr_error *err);
/* Links every state of phase to_phase-1 to the same index of phase to_phase (models must have equal nx). */
tldr_status tldr_ocp_link_all(tldr_ocp *ocp, int to_phase, tldr_error *err);

/* Jump map between phases (e.g. an impact): x_{to_phase}(start) = J(x_{to_phase-1}(end)). J is a model with nu = 0
 * whose dynamics rows f are the mapped state (nx rows; both phases and the map have the same nx); its outputs, if
 * any, are ignored. Use it instead of continuity links at that boundary. The map is borrowed (must outlive the
 * ocp); its exact derivatives enter the Jacobian and Hessian like a model's. */
tldr_status tldr_ocp_link_map(tldr_ocp *ocp, int to_phase, const tldr_model *map, tldr_error *err);

/* Validates the description and computes the NLP layout and sparsity (once). */
tldr_status tldr_ocp_build(tldr_ocp *ocp, tldr_error *err);

/* The NLP for the solver layer. Bounds and scales are refreshed from the phases on every call, so bound values may
 * change between solves. Valid until the next call or tldr_ocp_free. */
tldr_status tldr_ocp_nlp(tldr_ocp *ocp, tldr_nlp *nlp, tldr_error *err);

int tldr_ocp_num_phases(const tldr_ocp *ocp);
tldr_phase *tldr_ocp_phase(tldr_ocp *ocp, int p);
tldr_transcription tldr_ocp_transcription(const tldr_ocp *ocp);

/* Initial guess for the NLP vector (n values): the phases' straight-line guesses. */
tldr_status tldr_ocp_initial_guess(tldr_ocp *ocp, double *xnlp, tldr_error *err);

/* ---- Solutions and the transcription's interpolant ---- */

/* A solution in OCP terms: per phase, the duration and the values at every collocation point. */
typedef struct tldr_phase_solution {
    int nx, nu, nc, intervals, npoints; /* npoints = N+1 (trapezoid) or 2N+1 (Hermite–Simpson) */
    double t0_s, duration_s;
    double *t;      /* npoints times [s] */
    double *x;      /* npoints * nx, row per point */
    double *u;      /* npoints * nu */
    double *c;      /* npoints * nc, path outputs */
    double *xdot;   /* npoints * nx, f(x, u) */
} tldr_phase_solution;

typedef struct tldr_solution {
    tldr_transcription transcription;
    int nphases;
    tldr_phase_solution *phases;
    double objective;
    double final_time_s;
} tldr_solution;

/* Fills sol (allocating; free with tldr_solution_free) from an NLP vector of this ocp. */
tldr_status tldr_ocp_extract(tldr_ocp *ocp, const double *xnlp, tldr_solution *sol, tldr_error *err);

/* Writes a solution of this ocp back into an NLP vector (warm start). Meshes must match. */
tldr_status tldr_ocp_pack(const tldr_ocp *ocp, const tldr_solution *sol, double *xnlp, tldr_error *err);

void tldr_solution_free(tldr_solution *sol);

/* State and control at time t (absolute, s) through the transcription's interpolant: trapezoid — controls linear,
 * states quadratic; Hermite–Simpson — states cubic, controls quadratic. t is clamped into the phase; the phase is the
 * one containing t (the later one at a boundary). x and/or u may be NULL. */
tldr_status tldr_solution_eval(const tldr_solution *sol, double t, int *phase, double *x, double *u, tldr_error *err);

#endif
