/* Optimal-control problems and their direct-collocation transcription.
 *
 * A problem has one or more phases in sequence. Phase p runs a model (src/model/model.h) over a duration T_p
 * (fixed or free, bounded) on a mesh of N_p intervals (uniform unless set with tldr_ocp_set_mesh; the mesh is a
 * fixed set of fractions of T_p), and starts when phase p-1 ends.
 *
 *   minimise   sum_p [ w_T,p T_p + integral over phase p of L_p(y) dt ]
 *   L_p(y)   = sum_j lag_lin[j] y_j + lag_quad[j] y_j^2,      y = (x, u, c(x, u))   (states, controls, outputs)
 *   subject to dx/dt = f(x, u); x_lo <= x <= x_hi, u_lo <= u <= u_hi, c_lo <= c <= c_hi at every collocation point;
 *              x0_lo <= x(start) <= x0_hi, xf_lo <= x(end) <= xf_hi, cf_lo <= c(end) <= cf_hi;
 *              u0_lo <= u(start) <= u0_hi, uf_lo <= u(end) <= uf_hi;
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
#include "nlp/nlp.h"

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
    double *mesh;                        /* intervals + 1 fractions of the duration, 0 = mesh[0] < ... < mesh[N] = 1;
                                          * owned by the ocp (tldr_ocp_set_mesh); NULL: uniform */
    double duration_lo_s, duration_hi_s; /* fixed duration: lo == hi */
    double duration_guess_s;             /* NAN: automatic */
    double duration_scale_s;             /* 0: automatic */
    double mayer_duration;               /* objective weight on T_p */
    double *x_lo, *x_hi, *u_lo, *u_hi, *c_lo, *c_hi;
    double *x0_lo, *x0_hi, *xf_lo, *xf_hi, *cf_lo, *cf_hi;
    double *u0_lo, *u0_hi, *uf_lo, *uf_hi; /* controls at the phase's first / last point, within u_lo, u_hi */
    double *lag_lin, *lag_quad;            /* nx + nu + nc, over y = (x, u, c) */
    /* nu: control-rate penalty  sum_j rate_quad[j] sum_q (u_{q+1,j} - u_{q,j})^2 / (s_{q+1} - s_q)  over
     * consecutive points q (s = the point's fraction of the phase): the integral of (du_j/ds)^2 ds, a smoothness
     * regulariser in the phase's normalised time (independent of T, so the objective stays linear in T). It
     * damps the trapezoid's odd-even control chatter, which the state equations cannot see. */
    double *rate_quad;
    double *x_scale, *u_scale, *c_scale;   /* 0: automatic */
    /* nc, >= 0 (default 0; units of the output): at the collocation points an inequality path bound is enforced this
     * much inside, c_lo + c_backoff <= c <= c_hi - c_backoff (an equality, c_lo == c_hi, is not moved), so that the
     * interpolated solution, which can overshoot a bound that is active over an arc by O(h^2) between the points,
     * still meets c_lo <= c <= c_hi there. tldr_ocp_check_between measures against the bounds themselves. */
    double *c_backoff;
    double *x_guess0, *x_guessf, *u_guess; /* straight-line initial guess; NAN: automatic */
} tldr_phase;

typedef struct tldr_ocp tldr_ocp; /* opaque */

typedef struct tldr_ocp_settings {
    tldr_transcription transcription;
    double obj_scale; /* 0: 1 */
    /* Trapezoid: also keep the quadratic state interpolant inside the state bounds over every whole interval (default
     * 1), by bounding its middle Bernstein control point x_a + (h/2) f_a (docs/ocp.md §7). Without it a state bound
     * holds at the nodes only, and the interpolated schedule can overshoot it between them by up to h |delta f| / 8.
     * (Hermite–Simpson bounds its midpoints, which are collocation points, but not the cubic between them.) */
    int bound_midpoints;
} tldr_ocp_settings;

void tldr_ocp_settings_default(tldr_ocp_settings *s);

tldr_status tldr_ocp_create(tldr_ocp **ocp, const tldr_ocp_settings *s, tldr_error *err);
void tldr_ocp_free(tldr_ocp *ocp);

/* Appends a phase; *phase points into the ocp (valid until tldr_ocp_free). */
tldr_status tldr_ocp_add_phase(tldr_ocp *ocp, const tldr_model *model, int intervals, tldr_phase **phase,
                               tldr_error *err);

/* Replaces phase p's mesh before build: `intervals` intervals with boundaries at fractions[0..intervals] of the
 * duration (strictly increasing from 0 to 1; copied). NULL fractions: uniform. */
tldr_status tldr_ocp_set_mesh(tldr_ocp *ocp, int p, int intervals, const double *fractions, tldr_error *err);

/* Requires x_{to_phase}(start)[to_state] = x_{to_phase-1}(end)[from_state]; to_phase >= 1. */
tldr_status tldr_ocp_link(tldr_ocp *ocp, int to_phase, int from_state, int to_state, tldr_error *err);
/* Links every state of phase to_phase-1 to the same index of phase to_phase (models must have equal nx). */
tldr_status tldr_ocp_link_all(tldr_ocp *ocp, int to_phase, tldr_error *err);

/* Jump map between phases (e.g. an impact): x_{to_phase}(start) = J(x_{to_phase-1}(end)). J is a model with nu = 0
 * whose dynamics rows f are the mapped state (nx rows; both phases and the map have the same nx); its outputs, if
 * any, are ignored. Use it instead of continuity links at that boundary. The map is borrowed (must outlive the
 * ocp); its exact derivatives enter the Jacobian and Hessian like a model's. */
tldr_status tldr_ocp_link_map(tldr_ocp *ocp, int to_phase, const tldr_model *map, tldr_error *err);

/* Which rows of a neighbour product are bounded. */
typedef enum tldr_neighbour_sides {
    TLDR_NEIGHBOUR_BOTH = 0,  /* z_{q+1}[var] c_q[out] and z_q[var] c_{q+1}[out] */
    TLDR_NEIGHBOUR_BEFORE = 1 /* z_{q+1}[var] c_q[out] only: var is nonzero at a point only if out is zero at the
                                 point before (a contact force rises only over an interval that starts in contact) */
} tldr_neighbour_sides;

/* A complementarity across neighbouring points of phase p (before build): for every two consecutive collocation
 * points q, q+1 of the phase, the rows
 *     z_{q+1}[var] c_q[out]   and   z_q[var] c_{q+1}[out]
 * (z = (x, u) of a point, c its outputs), each bounded and scaled like output `like` at every refresh (so a homotopy
 * on that output's bound moves them with it). Rows exist when `like` has a finite bound at build time. With
 * TLDR_NEIGHBOUR_BEFORE the second row of every pair stays in the NLP unbounded (every pair keeps its two rows, so
 * the layout, the multipliers and the derivative code are those of BOTH).
 * Why: a path complementarity such as lambda gap <= eps holds at the points, but between two points the transcription
 * interpolates lambda and gap separately, so a force can rise over a whole interval towards a point where the gap
 * has just closed. With the neighbour rows as well, lambda is nonzero at a point only if the gap is zero at both of
 * its neighbours: contact forces change only over intervals that are in contact throughout. */
tldr_status tldr_ocp_add_neighbour_product(tldr_ocp *ocp, int p, int var, int out, int like,
                                           tldr_neighbour_sides sides, tldr_error *err);

/* A new, unbuilt ocp with the same description as src (built or not): settings, phases with every bound, scale,
 * weight, guess and mesh, links, jump maps and neighbour products (models and maps stay borrowed). Free with
 * tldr_ocp_free. */
tldr_status tldr_ocp_copy(const tldr_ocp *src, tldr_ocp **out, tldr_error *err);

/* Read-only access to phase p of any ocp (NULL when out of range). */
const tldr_phase *tldr_ocp_phase_const(const tldr_ocp *ocp, int p);

/* Validates the description and computes the NLP layout and sparsity (once). */
tldr_status tldr_ocp_build(tldr_ocp *ocp, tldr_error *err);

/* The NLP for the solver layer. Bounds and scales are refreshed from the phases on every call, so bound values may
 * change between solves. Valid until the next call or tldr_ocp_free. */
tldr_status tldr_ocp_nlp(tldr_ocp *ocp, tldr_nlp *nlp, tldr_error *err);

int tldr_ocp_num_phases(const tldr_ocp *ocp);
tldr_transcription tldr_ocp_transcription(const tldr_ocp *ocp);
tldr_phase *tldr_ocp_phase(tldr_ocp *ocp, int p);

/* Initial guess for the NLP vector (n values): the phases' straight-line guesses. */
tldr_status tldr_ocp_initial_guess(tldr_ocp *ocp, double *xnlp, tldr_error *err);

/* ---- Solutions and the transcription's interpolant ---- */

/* A solution in OCP terms: per phase, the duration and the values at every collocation point. */
typedef struct tldr_phase_solution {
    int nx, nu, nc, intervals, npoints; /* npoints = N+1 (trapezoid) or 2N+1 (Hermite–Simpson) */
    double t0_s, duration_s;
    double *t;      /* npoints times [s] */
    double *mesh;   /* intervals + 1 interval boundaries as fractions of the duration */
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

/* Initial guess from a solution on any mesh (built ocp; NLP vector of n values): every point takes the state and
 * control of src's interpolant at its time, clamped into its bounds. Same phase count: phase by phase, durations
 * from src. One phase and src with several (e.g. a scheduled solution warm-starting a contact-implicit one): on
 * src's concatenated time axis, duration = src's final time. Every src phase must have this ocp's nx and nu (the
 * same variables in the same order). */
tldr_status tldr_ocp_guess_from(tldr_ocp *ocp, const tldr_solution *src, double *xnlp, tldr_error *err);

void tldr_solution_free(tldr_solution *sol);

/* Total intervals over a solution's phases. */
int tldr_solution_intervals(const tldr_solution *sol);

/* State and control at time t (absolute, s) through the transcription's interpolant: trapezoid — controls linear,
 * states quadratic; Hermite–Simpson — states cubic, controls quadratic. t is clamped into the phase; the phase is the
 * one containing t (the later one at a boundary). x and/or u may be NULL. */
tldr_status tldr_solution_eval(const tldr_solution *sol, double t, int *phase, double *x, double *u, tldr_error *err);

/* The same within phase p only: t (absolute, s) is clamped into that phase. */
tldr_status tldr_solution_eval_phase(const tldr_solution *sol, int p, double t, double *x, double *u, tldr_error *err);

/* ---- Multipliers on another mesh (warm start of a refined problem) ---- */

/* A solved NLP's multipliers per unit of time, independent of the mesh: bound and path multipliers divided by
 * their point's quadrature weight, Bernstein-bound rows by their interval's length, defect multipliers (costate
 * estimates) as they are. Owned; free with tldr_duals_free. */
typedef struct tldr_phase_duals {
    int nz, nc, nx, intervals, npoints, nsets;
    double *sfrac;                /* npoints: point times as fractions of the phase */
    double *zl, *zu;              /* npoints * nz */
    double *path;                 /* npoints * nc (0 for an output without path bounds) */
    double *defect;               /* intervals * nsets * nx */
    double *mid;                  /* intervals * nx (0 for a state without bounds) */
    double *final;                /* nc */
    double zl_T, zu_T;            /* the duration's bound multipliers */
    int nnbr;                     /* neighbour products of the phase */
    double *nbr;                  /* npoints * 2 * nnbr: both rows of the pair (q, q+1) at point q, per unit time */
} tldr_phase_duals;

typedef struct tldr_duals {
    int nphases;
    tldr_phase_duals *phases;
    int nrest;     /* link and jump rows, copied as they are (their count does not depend on the mesh) */
    double *rest;
} tldr_duals;

/* From the multipliers lambda (m), z_lo, z_hi (n) of a solve of this ocp. */
tldr_status tldr_ocp_duals_extract(const tldr_ocp *ocp, const double *lambda, const double *z_lo, const double *z_hi,
                                   tldr_duals *d, tldr_error *err);
/* Multipliers for this ocp (same phases, models and bounded outputs; any meshes) interpolated from d. */
tldr_status tldr_ocp_duals_guess(const tldr_ocp *ocp, const tldr_duals *d, double *lambda, double *z_lo, double *z_hi,
                                 tldr_error *err);
void tldr_duals_free(tldr_duals *d);

/* ---- Feasibility between the collocation points ---- */

/* The worst bound violation found by tldr_ocp_check_between, relative to the quantity's scale (the NLP's scale:
 * given, or automatic from the bounds; see above). */
typedef struct tldr_ocp_violation {
    double worst;        /* max over samples of (violation / scale), 0 when every sample is feasible */
    int phase, interval; /* where (-1 when worst == 0) */
    double t_s;          /* absolute time of that sample */
    char what[80];       /* e.g. "state ldot_1 above its upper bound" */
} tldr_ocp_violation;

/* Resamples a solution of this (built) ocp through the transcription's interpolant at `samples` equal sub-steps of
 * every interval (the interior fractions j / samples, j = 1 .. samples - 1; the points themselves are the NLP's)
 * and measures every state, control and path-output bound there (boundary conditions are at the points only).
 * per_interval, if not NULL, receives each interval's worst relative violation: phase 0's intervals first, then
 * phase 1's, ... (sum of the phases' intervals values). Outputs use the bounds the ocp holds now (a homotopy's
 * relaxed bounds at their current values). */
tldr_status tldr_ocp_check_between(tldr_ocp *ocp, const tldr_solution *sol, int samples, double *per_interval,
                                   tldr_ocp_violation *worst, tldr_error *err);
/* As tldr_ocp_check_between, and each violated quantity's worst sample into each[0 .. *count), worst first: one
 * entry per state, control or path output and side (by its description `what`: a quantity named alike in several
 * phases is one entry, where it is worst), at most cap entries (the cap worst). */
tldr_status tldr_ocp_check_between_each(tldr_ocp *ocp, const tldr_solution *sol, int samples, double *per_interval,
                                        tldr_ocp_violation *worst, tldr_ocp_violation *each, int cap, int *count,
                                        tldr_error *err);

/* The n worst-violated constraints at NLP point x (n values, e.g. a failed solve's last iterate), each relative to
 * its NLP scale: variable bounds and boundary conditions, the dynamics (defects), path outputs, final outputs,
 * Bernstein rows, neighbour products, links and jumps; one entry per kind of row and variable (its worst point), worst first, into
 * list[0 .. *count). */
tldr_status tldr_ocp_worst_violations(tldr_ocp *ocp, const double *x, int n, tldr_ocp_violation *list, int *count,
                                      tldr_error *err);

#endif
