#include "toy_models.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- double integrator ---- */
static tldr_var_info di_info(const tldr_model *m, tldr_var_kind k, int i)
{
    (void)m;
    static const tldr_var_info s[] = {{"p", "m"}, {"v", "m/s"}}, u[] = {{"a", "m/s^2"}}, c[] = {{"av", "m^2/s^3"}};
    return k == TLDR_VAR_STATE ? s[i] : k == TLDR_VAR_CONTROL ? u[i] : c[i];
}
static tldr_status di_eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *e)
{
    (void)m; (void)e;
    y[0] = x[1]; y[1] = u[0]; y[2] = u[0] * x[1];
    return TLDR_OK;
}
static tldr_status di_jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *e)
{
    (void)m; (void)e;
    memset(J, 0, sizeof(double) * 9);
    J[0 * 3 + 1] = 1; J[1 * 3 + 2] = 1; J[2 * 3 + 1] = u[0]; J[2 * 3 + 2] = x[1];
    return TLDR_OK;
}
static tldr_status di_hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                           tldr_error *e)
{
    (void)m; (void)x; (void)u; (void)e;
    memset(H, 0, sizeof(double) * 9);
    H[1 * 3 + 2] = H[2 * 3 + 1] = w[2];
    return TLDR_OK;
}
static void di_jmask(const tldr_model *m, unsigned char *k)
{
    (void)m;
    memset(k, 0, 9);
    k[1] = k[5] = k[7] = k[8] = 1;
}
static void di_hmask(const tldr_model *m, unsigned char *k)
{
    (void)m;
    memset(k, 0, 9);
    k[5] = k[7] = 1;
}
static const tldr_model_ops di_ops = {"double-integrator", di_info, di_eval, di_jac, di_hess, di_jmask, di_hmask, NULL};

tldr_status toy_double_integrator(tldr_model *m, tldr_error *err)
{
    (void)err;
    *m = (tldr_model){.ops = &di_ops, .data = NULL, .nx = 2, .nu = 1, .nc = 1};
    return TLDR_OK;
}

/* The same model with the output Hessian scaled by *(double *)data: a known-wrong second derivative. */
static tldr_status di_bad_hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                               tldr_error *e)
{
    tldr_status st = di_hess(m, x, u, w, H, e);
    H[1 * 3 + 2] *= *(const double *)m->data;
    H[2 * 3 + 1] *= *(const double *)m->data;
    return st;
}
static void di_free(tldr_model *m) { free(m->data); }
static const tldr_model_ops di_bad_ops = {"double-integrator-bad-hessian", di_info, di_eval, di_jac, di_bad_hess,
                                          di_jmask, di_hmask, di_free};

tldr_status toy_double_integrator_bad_hessian(tldr_model *m, double factor, tldr_error *err)
{
    double *d = malloc(sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "toy double integrator: out of memory");
    *d = factor;
    *m = (tldr_model){.ops = &di_bad_ops, .data = d, .nx = 2, .nu = 1, .nc = 1};
    return TLDR_OK;
}

/* ---- brachistochrone ---- */
static tldr_var_info br_info(const tldr_model *m, tldr_var_kind k, int i)
{
    (void)m;
    static const tldr_var_info s[] = {{"x", "m"}, {"y", "m"}, {"v", "m/s"}}, u[] = {{"theta", "rad"}};
    return k == TLDR_VAR_STATE ? s[i] : u[i];
}
static tldr_status br_eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *e)
{
    (void)e;
    const double g = *(const double *)m->data;
    y[0] = x[2] * sin(u[0]); y[1] = x[2] * cos(u[0]); y[2] = g * cos(u[0]);
    return TLDR_OK;
}
static tldr_status br_jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *e)
{
    (void)e;
    const double g = *(const double *)m->data, s = sin(u[0]), c = cos(u[0]);
    memset(J, 0, sizeof(double) * 12);
    J[0 * 4 + 2] = s; J[0 * 4 + 3] = x[2] * c;
    J[1 * 4 + 2] = c; J[1 * 4 + 3] = -x[2] * s;
    J[2 * 4 + 3] = -g * s;
    return TLDR_OK;
}
static tldr_status br_hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                           tldr_error *e)
{
    (void)e;
    const double g = *(const double *)m->data, s = sin(u[0]), c = cos(u[0]);
    memset(H, 0, sizeof(double) * 16);
    H[2 * 4 + 3] = H[3 * 4 + 2] = w[0] * c - w[1] * s;
    H[3 * 4 + 3] = -w[0] * x[2] * s - w[1] * x[2] * c - w[2] * g * c;
    return TLDR_OK;
}
static void br_jmask(const tldr_model *m, unsigned char *k)
{
    (void)m;
    memset(k, 0, 12);
    k[2] = k[3] = k[6] = k[7] = k[11] = 1;
}
static void br_hmask(const tldr_model *m, unsigned char *k)
{
    (void)m;
    memset(k, 0, 16);
    k[11] = k[14] = k[15] = 1;
}
static void br_free(tldr_model *m) { free(m->data); }
static const tldr_model_ops br_ops = {"brachistochrone", br_info, br_eval, br_jac, br_hess, br_jmask, br_hmask, br_free};

tldr_status toy_brachistochrone(tldr_model *m, double g, tldr_error *err)
{
    double *d = malloc(sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "out of memory");
    *d = g;
    *m = (tldr_model){.ops = &br_ops, .data = d, .nx = 3, .nu = 1, .nc = 0};
    return TLDR_OK;
}

/* ---- jump map: (p, v) -> (p, 0.5 v + 0.1 p^2), a nonlinear "impact" for the linkage tests ---- */
static tldr_var_info jm_info(const tldr_model *m, tldr_var_kind k, int i)
{
    (void)m; (void)k;
    static const tldr_var_info s[] = {{"p", "m"}, {"v", "m/s"}};
    return s[i];
}
static tldr_status jm_eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *e)
{
    (void)m; (void)u; (void)e;
    y[0] = x[0];
    y[1] = 0.5 * x[1] + 0.1 * x[0] * x[0];
    return TLDR_OK;
}
static tldr_status jm_jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *e)
{
    (void)m; (void)u; (void)e;
    J[0] = 1; J[1] = 0; J[2] = 0.2 * x[0]; J[3] = 0.5;
    return TLDR_OK;
}
static tldr_status jm_hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                           tldr_error *e)
{
    (void)m; (void)x; (void)u; (void)e;
    H[0] = 0.2 * w[1]; H[1] = H[2] = H[3] = 0;
    return TLDR_OK;
}
static void jm_jmask(const tldr_model *m, unsigned char *k) { (void)m; k[0] = 1; k[1] = 0; k[2] = 1; k[3] = 1; }
static void jm_hmask(const tldr_model *m, unsigned char *k) { (void)m; k[0] = 1; k[1] = k[2] = k[3] = 0; }
static const tldr_model_ops jm_ops = {"toy-jump", jm_info, jm_eval, jm_jac, jm_hess, jm_jmask, jm_hmask, NULL};

tldr_status toy_jump_map(tldr_model *m, tldr_error *err)
{
    (void)err;
    *m = (tldr_model){.ops = &jm_ops, .data = NULL, .nx = 2, .nu = 0, .nc = 0};
    return TLDR_OK;
}
