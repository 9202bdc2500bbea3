/* The model interface: the only thing the transcription (src/ocp/) knows about physics.
 *
 * A model is an autonomous vector function of the state x (nx) and control u (nu):
 *
 *     y(x, u) = [ f(x, u) ; c(x, u) ]      f: nx dynamics rows (dx/dt = f), c: nc path outputs
 *
 * Path outputs are quantities the optimiser may bound or put into the objective (gap g_i, N_s, friction-cone
 * margins, actuator force F_i, CoM position, ...). Which of them are bounded, and how, is the OCP's business.
 *
 * Derivatives are exact and dense, with respect to z = (x, u) (nz = nx + nu, x first):
 *   jac : (nx + nc) x nz, row-major, J[r * nz + j] = d y_r / d z_j
 *   hess: nz x nz, full symmetric, H[i * nz + j] = sum_r w_r d^2 y_r / (d z_i d z_j), for weights w (nx + nc)
 * Sparsity is declared once through masks of the same shapes (nonzero byte = structurally nonzero); entries outside
 * the mask must be zero in every evaluation, entries inside may be numerically zero. The transcription builds the
 * NLP sparsity from these masks once.
 *
 * Evaluation functions must not allocate (they run inside Ipopt callbacks), must not keep state between calls, and
 * return TLDR_OK or TLDR_ERR_NUMERIC (e.g. a singular mass matrix) with a message in err when err is non-NULL.
 * SI units throughout; every name has its unit.
 */
#ifndef TLDR_MODEL_MODEL_H
#define TLDR_MODEL_MODEL_H

#include "core/status.h"

typedef struct tldr_model tldr_model;

/* Name and unit of one state, control or path output (e.g. {"theta", "rad"}). */
typedef struct tldr_var_info {
    const char *name;
    const char *unit;
} tldr_var_info;

typedef enum tldr_var_kind { TLDR_VAR_STATE = 0, TLDR_VAR_CONTROL = 1, TLDR_VAR_OUTPUT = 2 } tldr_var_kind;

typedef struct tldr_model_ops {
    const char *name; /* e.g. "ideal-push", "consistent-R" */

    /* Name/unit of variable i of a kind; i is within range. */
    tldr_var_info (*var_info)(const tldr_model *m, tldr_var_kind kind, int i);

    /* y = [f; c] (nx + nc values). */
    tldr_status (*eval)(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err);

    /* Dense Jacobian of y w.r.t. z = (x, u), row-major (nx + nc) x nz. */
    tldr_status (*jac)(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err);

    /* Dense symmetric Hessian of w . y w.r.t. z, nz x nz (both triangles filled). */
    tldr_status (*hess)(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                        tldr_error *err);

    /* Structural masks, called once. jac_mask: (nx + nc) x nz; hess_mask: nz x nz symmetric. */
    void (*jac_mask)(const tldr_model *m, unsigned char *mask);
    void (*hess_mask)(const tldr_model *m, unsigned char *mask);

    /* Releases m->data (not m itself). May be NULL when data needs no release. */
    void (*free_data)(tldr_model *m);
} tldr_model_ops;

struct tldr_model {
    const tldr_model_ops *ops;
    void *data; /* owned by the model; parameters and any precomputed constants */
    int nx;     /* states */
    int nu;     /* controls */
    int nc;     /* path outputs */
};

static inline int tldr_model_nz(const tldr_model *m) { return m->nx + m->nu; }
static inline int tldr_model_ny(const tldr_model *m) { return m->nx + m->nc; }

/* Frees m->data through the ops table and clears the struct. Safe on a zeroed model. */
void tldr_model_destroy(tldr_model *m);

/* Index of a variable by name, or -1. */
int tldr_model_find(const tldr_model *m, tldr_var_kind kind, const char *name);

/* Convenience masks for models that do not know their sparsity: everything structurally nonzero. */
void tldr_model_dense_jac_mask(const tldr_model *m, unsigned char *mask);
void tldr_model_dense_hess_mask(const tldr_model *m, unsigned char *mask);

#endif
