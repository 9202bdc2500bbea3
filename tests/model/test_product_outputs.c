/* Product-output wrapper around the consistent model: values and exact derivatives vs finite differences. */
#include <math.h>
#include <stdio.h>

#include "model/consistent.h"
#include "model/fdcheck.h"
#include "model/product_outputs.h"
#include "tap.h"

int main(void)
{
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.K = 4;
    tldr_model inner, m;
    tldr_error err = {0};
    tap_ok(tldr_consistent_model_create(&inner, &p, TLDR_SUPPORT_ROLL, &err) == TLDR_OK, "inner model (%s)", err.msg);
    const int K = p.K;
    tldr_product_def defs[3 * 4];
    for (int i = 0; i < K; i++) {
        char nm[32];
        snprintf(nm, sizeof nm, "vt_%d", i);
        defs[3 * i] = (tldr_product_def){{TLDR_VAR_CONTROL, tldr_consistent_iu_lambda(K, i)},
                                         {TLDR_VAR_OUTPUT, tldr_model_find(&inner, TLDR_VAR_OUTPUT, nm)}, "", "N m/s", 0.0};
        snprintf(defs[3 * i].name, sizeof defs[3 * i].name, "lam_vt_%d", i);
        snprintf(nm, sizeof nm, "F_%d", i);
        int fi = tldr_model_find(&inner, TLDR_VAR_OUTPUT, nm);
        defs[3 * i + 1] = (tldr_product_def){{TLDR_VAR_OUTPUT, fi}, {TLDR_VAR_OUTPUT, fi}, "", "N^2", 0.0};
        snprintf(defs[3 * i + 1].name, sizeof defs[3 * i + 1].name, "F2_%d", i);
        defs[3 * i + 2] = (tldr_product_def){{TLDR_VAR_STATE, tldr_consistent_ix_ldot(K, i)},
                                             {TLDR_VAR_STATE, 1}, "", "m rad/s^2", 0.5};
        /* the third product is a smooth positive part (as the min-work objective uses) */
        snprintf(defs[3 * i + 2].name, sizeof defs[3 * i + 2].name, "ldot_thetadot_%d", i);
    }
    tap_ok(tldr_product_model_create(&m, &inner, defs, 3 * K, &err) == TLDR_OK, "wrapper (%s)", err.msg);
    tap_ok(m.nc == inner.nc + 3 * K && tldr_model_find(&m, TLDR_VAR_OUTPUT, "lam_vt_2") == inner.nc + 6,
           "outputs appended after the inner ones, found by name");
    double x[64], u[64], y[256], yi[256], w[256];
    double worst_j = 0, worst_h = 0;
    int viol = 0;
    unsigned long long s = 12345;
    for (int trial = 0; trial < 100; trial++) {
        for (int i = 0; i < m.nx; i++) { s = s * 6364136223846793005ULL + 1; x[i] = (double)(s >> 11) / 9007199254740992.0 - 0.5; }
        for (int i = 0; i < m.nu; i++) { s = s * 6364136223846793005ULL + 1; u[i] = 40 * ((double)(s >> 11) / 9007199254740992.0 - 0.5); }
        for (int i = 0; i < tldr_model_ny(&m); i++) { s = s * 6364136223846793005ULL + 1; w[i] = (double)(s >> 11) / 9007199254740992.0 - 0.5; }
        tldr_fdcheck_result r;
        tldr_fdcheck(&m, x, u, w, 1e-6, &r, &err);
        worst_j = fmax(worst_j, r.jac_max_err);
        worst_h = fmax(worst_h, r.hess_max_err);
        viol += r.mask_violations;
    }
    m.ops->eval(&m, x, u, y, &err);
    inner.ops->eval(&inner, x, u, yi, &err);
    int vt1 = tldr_model_find(&inner, TLDR_VAR_OUTPUT, "vt_1");
    tap_close(y[m.nx + inner.nc + 3], u[tldr_consistent_iu_lambda(K, 1)] * yi[inner.nx + vt1], 1e-14,
              "lam_vt_1 = lambda_1 * vt_1");
    {
        double sv = x[tldr_consistent_ix_ldot(K, 1)] * x[1];
        tap_close(y[m.nx + inner.nc + 5], 0.5 * (sv + sqrt(sv * sv + 0.25)), 1e-14,
                  "ldot_thetadot_1 = smooth positive part of ldot_1 * theta_dot (delta 0.5)");
    }
    tap_ok(worst_j < 1e-6 && worst_h < 1e-6 && viol == 0,
           "100 random points: jac err %.2e, hess err %.2e, %d mask violations", worst_j, worst_h, viol);
    tldr_product_def bad = {{TLDR_VAR_STATE, 99}, {TLDR_VAR_STATE, 0}, "bad", "-", 0.0};
    tldr_model m2;
    tap_ok(tldr_product_model_create(&m2, &inner, &bad, 1, &err) == TLDR_ERR_INVALID, "out-of-range factor refused: %s",
           err.msg);
    tldr_model_destroy(&m);
    tldr_model_destroy(&inner);
    return tap_done();
}
