/* The ideal pusher: closed-form dynamics, derivatives vs finite differences, parameter validation. */
#include <math.h>

#include "model/fdcheck.h"
#include "model/ideal_push.h"
#include "tap.h"

int main(void)
{
    tldr_ideal_push_params p = {0.4, 25.0, 1.6};
    tldr_model m;
    tldr_error err = {0};
    tap_ok(tldr_ideal_push_create(&m, &p, &err) == TLDR_OK, "create");
    tap_close(tldr_ideal_push_effective_mass(&p), 35.0, 1e-14, "m_eff = M + I/r^2");
    double x[2] = {0.3, -0.7}, u[1] = {10.0}, y[3];
    m.ops->eval(&m, x, u, y, &err);
    tap_close(y[1], 10.0 / 35.0, 1e-14, "dv/dt = F / m_eff");
    tap_close(y[2], 0.3 / 0.4, 1e-14, "theta = x / r");
    double worst_j = 0, worst_h = 0;
    int viol = 0;
    for (int k = 0; k < 100; k++) {
        double xs[2] = {sin(1.3 * k), cos(0.7 * k)}, us[1] = {20 * sin(0.37 * k)}, w[3] = {1, -2, 0.5};
        tldr_fdcheck_result r;
        tldr_fdcheck(&m, xs, us, w, 1e-6, &r, &err);
        worst_j = fmax(worst_j, r.jac_max_err);
        worst_h = fmax(worst_h, r.hess_max_err);
        viol += r.mask_violations;
    }
    tap_ok(worst_j < 1e-6 && worst_h < 1e-6 && viol == 0,
           "100 states: jac err %.2e, hess err %.2e, %d mask violations", worst_j, worst_h, viol);
    tldr_model_destroy(&m);
    tldr_ideal_push_params bad = {0.4, -1.0, 1.6};
    tap_ok(tldr_ideal_push_create(&m, &bad, &err) == TLDR_ERR_INVALID, "negative mass refused: %s", err.msg);
    return tap_done();
}
