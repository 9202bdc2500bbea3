/* Finite-difference checks of a model's exact derivatives (used by tests and by `tldropt` self-checks).
 *
 * Error measure for one entry: |exact - fd| / max(1, |fd|), i.e. absolute below magnitude 1, relative above.
 * The Jacobian is checked against central differences of eval; the Hessian of w.y against central differences
 * of w^T jac. Entries outside the declared masks must be exactly zero in the exact derivative and below the
 * tolerance in the finite difference; a violation counts as an error of magnitude max(|exact|, |fd|). */
#ifndef TLDR_MODEL_FDCHECK_H
#define TLDR_MODEL_FDCHECK_H

#include "model/model.h"

typedef struct tldr_fdcheck_result {
    double jac_max_err;  /* worst Jacobian entry error */
    int jac_row, jac_col; /* where it occurred */
    double hess_max_err;
    int hess_row, hess_col;
    int mask_violations; /* entries nonzero outside a mask */
} tldr_fdcheck_result;

/* Checks jac and hess of m at (x, u) with weights w (nx + nc; NULL = all ones), step h relative to
 * max(1, |z_j|). Returns TLDR_ERR_NUMERIC if an evaluation fails, TLDR_ERR_NOMEM on allocation failure. */
tldr_status tldr_fdcheck(const tldr_model *m, const double *x, const double *u, const double *w, double h,
                         tldr_fdcheck_result *res, tldr_error *err);

#endif
