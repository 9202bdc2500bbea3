#include "model/fdcheck.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double entry_err(double exact, double fd)
{
    return fabs(exact - fd) / fmax(1.0, fabs(fd));
}

tldr_status tldr_fdcheck(const tldr_model *m, const double *x, const double *u, const double *w, double h,
                         tldr_fdcheck_result *res, tldr_error *err)
{
    const int nx = m->nx, nu = m->nu, nz = tldr_model_nz(m), ny = tldr_model_ny(m);
    memset(res, 0, sizeof *res);
    res->jac_row = res->jac_col = res->hess_row = res->hess_col = -1;

    size_t need = (size_t)nz * 2 + (size_t)ny * 3 + (size_t)ny * nz * 3 + (size_t)nz * nz * 2;
    double *buf = calloc(need, sizeof *buf);
    unsigned char *jm = calloc((size_t)ny * nz + 1, 1), *hm = calloc((size_t)nz * nz + 1, 1);
    if (!buf || !jm || !hm) {
        free(buf); free(jm); free(hm);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "fdcheck: out of memory");
    }
    double *z = buf, *zp = z + nz, *yp = zp + nz, *ym = yp + ny, *wv = ym + ny;
    double *J = wv + ny, *Jp = J + (size_t)ny * nz, *Jm = Jp + (size_t)ny * nz;
    double *H = Jm + (size_t)ny * nz, *Hfd = H + (size_t)nz * nz;
    tldr_status st = TLDR_OK;

    memcpy(z, x, (size_t)nx * sizeof *z);
    if (nu) memcpy(z + nx, u, (size_t)nu * sizeof *z);
    for (int r = 0; r < ny; r++) wv[r] = w ? w[r] : 1.0;
    m->ops->jac_mask(m, jm);
    m->ops->hess_mask(m, hm);

    if ((st = m->ops->jac(m, x, u, J, err)) != TLDR_OK) goto done;
    if ((st = m->ops->hess(m, x, u, wv, H, err)) != TLDR_OK) goto done;

    for (int j = 0; j < nz; j++) {
        double hj = h * fmax(1.0, fabs(z[j]));
        memcpy(zp, z, (size_t)nz * sizeof *zp);
        zp[j] = z[j] + hj;
        if ((st = m->ops->eval(m, zp, zp + nx, yp, err)) != TLDR_OK) goto done;
        if ((st = m->ops->jac(m, zp, zp + nx, Jp, err)) != TLDR_OK) goto done;
        zp[j] = z[j] - hj;
        if ((st = m->ops->eval(m, zp, zp + nx, ym, err)) != TLDR_OK) goto done;
        if ((st = m->ops->jac(m, zp, zp + nx, Jm, err)) != TLDR_OK) goto done;
        for (int r = 0; r < ny; r++) {
            double fd = (yp[r] - ym[r]) / (2 * hj), ex = J[(size_t)r * nz + j];
            double e = entry_err(ex, fd);
            if (!jm[(size_t)r * nz + j] && (ex != 0.0 || e > 1e-6)) {
                res->mask_violations++;
                e = fmax(e, fmax(fabs(ex), fabs(fd)));
            }
            if (e > res->jac_max_err) { res->jac_max_err = e; res->jac_row = r; res->jac_col = j; }
        }
        for (int i = 0; i < nz; i++) {
            double s = 0;
            for (int r = 0; r < ny; r++)
                s += wv[r] * (Jp[(size_t)r * nz + i] - Jm[(size_t)r * nz + i]);
            Hfd[(size_t)i * nz + j] = s / (2 * hj);
        }
    }
    for (int i = 0; i < nz; i++)
        for (int j = 0; j < nz; j++) {
            double ex = H[(size_t)i * nz + j], fd = Hfd[(size_t)i * nz + j];
            double e = entry_err(ex, fd);
            if (!hm[(size_t)i * nz + j] && (ex != 0.0 || e > 1e-6)) {
                res->mask_violations++;
                e = fmax(e, fmax(fabs(ex), fabs(fd)));
            }
            if (fabs(ex - H[(size_t)j * nz + i]) > 0.0) { /* exact Hessian must be symmetric */
                res->mask_violations++;
                e = fmax(e, fabs(ex - H[(size_t)j * nz + i]));
            }
            if (e > res->hess_max_err) { res->hess_max_err = e; res->hess_row = i; res->hess_col = j; }
        }
done:
    free(buf); free(jm); free(hm);
    return st;
}
