/* Private to src/ocp/: the NLP layout of a built ocp and the transcription's coefficient tables. */
#ifndef TLDR_OCP_INTERNAL_H
#define TLDR_OCP_INTERNAL_H

#include "ocp/ocp.h"

/* A defect row set: row = sum_o alpha[o] x_{q+o}[i] + T hfrac_k sum_o gamma[o] f_{q+o}[i], q = stride * k, for
 * interval k of length h_k = hfrac_k T (gamma is for a unit interval). */
typedef struct defect_set {
    double alpha[3], gamma[3];
} defect_set;

typedef struct phase_layout {
    int nz, ny, npoints;
    int stride, noffsets, nsets; /* trapezoid: 1, 2, 1; Hermite–Simpson: 2, 3, 2 */
    defect_set sets[2];
    double *beta;              /* npoints quadrature weights, sum 1 (integral = T sum beta_q L_q) */
    double *hfrac;             /* intervals: interval lengths as fractions of T (sum 1) */
    double *sfrac;             /* npoints: each point's time as a fraction of T */
    int var_T;                 /* NLP index of the duration */
    int var_z0;                /* NLP index of point 0's z; point q at var_z0 + q * nz */
    int row_def0;              /* first defect row: interval k, set s, state i at row_def0 + (k*nsets + s)*nx + i */
    int npath, *path_idx;      /* outputs bounded at every point */
    int nrate, *rate_idx;      /* controls with a rate penalty (rate_quad != 0) */
    int row_path0;             /* point q, path j at row_path0 + q * npath + j */
    int nfinal, *final_idx;    /* outputs bounded at the final point only */
    int row_final0;
    /* Trapezoid only: the quadratic state interpolant x(s) = x_a + h ((s - s^2/2) f_a + (s^2/2) f_b) of each interval
     * in Bernstein form has control points x_a, x_a + (h/2) f_a and x_b (the last by the defect). The curve lies in
     * their convex hull, so bounding the middle one as well keeps the whole interpolant (the exported schedule)
     * within the state bounds, not just sampled points of it. One row per interval and bounded state. */
#define TLDR_OCP_NSUB 1
    int nmid, *mid_idx;        /* bounded states */
    defect_set midset[TLDR_OCP_NSUB]; /* alpha = (1, 0), gamma = (1/2, 0) (times hfrac_k) */
    int row_mid0;              /* interval k, sub-point m, bounded state j at row_mid0 + (k * NSUB + m) * nmid + j */
    /* neighbour products (tldr_ocp_add_neighbour_product): pair (q, q+1), product j, side s (0: z_{q+1}[var] c_q[out],
     * 1: z_q[var] c_{q+1}[out]) at row_nbr0 + (q * nnbr + j) * 2 + s */
    int nnbr, *nbr_var, *nbr_out, *nbr_like, *nbr_sides; /* nbr_sides: tldr_neighbour_sides */
    int row_nbr0;
    unsigned char *jmask, *hmask; /* model masks */
    int nhb, *hb_i, *hb_j;     /* Hessian block pattern within a point (lower triangle, i >= j) */
    int nhc, *hc_j;            /* z columns coupled with T in the Hessian */
    double *y, *J;             /* per point: model outputs (ny) and dense Jacobians (ny * nz), cached at x */
    double *dynw;              /* per point: sum of lambda * gamma over defect rows, nx (Hessian scratch) */
    double *H, *w, *v, *grad;  /* scratch: nz*nz, ny, nz, nz */
} phase_layout;

typedef struct ocp_link {
    int to_phase, from_state, to_state;
} ocp_link;

typedef struct ocp_neighbour {
    int phase, var, out, like;
    tldr_neighbour_sides sides;
} ocp_neighbour;

/* A jump map between phases: rows x_next(start)[i] - J_i(x_prev(end)), i < nx. */
typedef struct ocp_jump {
    int to_phase;
    const tldr_model *map;
    int nx, row0;
    unsigned char *jmask, *hmask; /* map masks: (nx + nc) x nx, nx x nx */
    int nhb, *hb_i, *hb_j;        /* Hessian entries (lower triangle) within the previous phase's last point */
    double *y, *J, *H, *w;        /* scratch */
} ocp_jump;

struct tldr_ocp {
    tldr_ocp_settings settings;
    int nphases, cap_phases;
    tldr_phase *phases;
    phase_layout *lay;
    int nlinks, cap_links;
    ocp_link *links;
    int nnbrs, cap_nbrs;
    ocp_neighbour *nbrs;
    int njumps;
    ocp_jump jumps[8];
    int built;
    int n, m, row_link0;
    double *x_lo, *x_hi, *g_lo, *g_hi, *x_scale, *g_scale;
    int nnz_jac, *jac_row, *jac_col;
    int nnz_hess, *hess_row, *hess_col;
    double *x_cached; /* the x at which y and J were evaluated */
    int have_y, have_J;
};

/* ocp.c: NLP bounds and scales from the phases' current values */
void tldr_ocp_refresh_bounds(tldr_ocp *o);

/* transcription.c */
extern const tldr_nlp_ops tldr_ocp_nlp_ops;
/* Fills the structure (values == NULL) or the values of the Jacobian, in one walk so both always agree. */
void tldr_ocp_jac_walk(tldr_ocp *o, const double *x, int *row, int *col, double *values, int *count);
void tldr_ocp_hess_structure(const tldr_ocp *o, int *row, int *col, int *count);
/* Evaluates the model at every point of every phase (y, and J when want_jac) for NLP vector x. */
tldr_status tldr_ocp_eval_points(tldr_ocp *o, const double *x, int new_x, int want_jac, tldr_error *err);

#endif
