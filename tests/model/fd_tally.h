/* Shared by the model tests: finite-difference checks at many random points, tallied — worst Jacobian and Hessian
 * errors, mask violations, failed evaluations, and which mask entries were ever numerically nonzero (to show the
 * masks are tight). Header-only; one tally per model under test. */
#ifndef TLDR_TESTS_FD_TALLY_H
#define TLDR_TESTS_FD_TALLY_H

#include <stdlib.h>

#include "model/fdcheck.h"
#include "tap.h"

typedef struct fd_tally {
    double jmax, hmax;
    int viol, fails;
    int nz, ny;
    unsigned char *jseen, *hseen; /* ny x nz and nz x nz: entry ever nonzero */
    double *Jb, *Hb;              /* scratch */
} fd_tally;

static inline void fd_tally_init(fd_tally *t, const tldr_model *m)
{
    t->jmax = t->hmax = 0;
    t->viol = t->fails = 0;
    t->nz = tldr_model_nz(m);
    t->ny = tldr_model_ny(m);
    t->jseen = calloc((size_t)t->ny * t->nz + 1, 1);
    t->hseen = calloc((size_t)t->nz * t->nz + 1, 1);
    t->Jb = malloc(sizeof(double) * ((size_t)t->ny * t->nz + 1));
    t->Hb = malloc(sizeof(double) * ((size_t)t->nz * t->nz + 1));
}

/* One point: fdcheck with step h, then the exact derivatives' nonzeros. A failed evaluation counts in t->fails. */
static inline void fd_tally_point(fd_tally *t, const tldr_model *m, const double *x, const double *u, const double *w,
                                  double h)
{
    tldr_error err = {0};
    tldr_fdcheck_result res;
    if (tldr_fdcheck(m, x, u, w, h, &res, &err) != TLDR_OK) {
        t->fails++;
        tap_diag("fdcheck failed: %s", err.msg);
        return;
    }
    if (res.jac_max_err > t->jmax) t->jmax = res.jac_max_err;
    if (res.hess_max_err > t->hmax) t->hmax = res.hess_max_err;
    t->viol += res.mask_violations;
    if (m->ops->hess(m, x, u, w, t->Hb, &err) == TLDR_OK && m->ops->jac(m, x, u, t->Jb, &err) == TLDR_OK) {
        for (int k = 0; k < t->nz * t->nz; k++) t->hseen[k] |= t->Hb[k] != 0.0;
        for (int k = 0; k < t->ny * t->nz; k++) t->jseen[k] |= t->Jb[k] != 0.0;
    } else {
        t->fails++;
    }
}

static inline void fd_tally_free(fd_tally *t)
{
    free(t->jseen);
    free(t->hseen);
    free(t->Jb);
    free(t->Hb);
}

#endif
