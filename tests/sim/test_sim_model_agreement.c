/* The plant's rigid-body rows against the optimiser's consistent model (src/model/consistent.h), which was derived
 * separately (sympy, tools/gen_consistent.py). With the plant's free body constrained as the model's support modes
 * assume, the accelerations and the actuator forces must agree:
 *   mode R (rolling, X = x0 + r theta, Y = r): the virtual work of the ground reaction vanishes along
 *     (dX, dY, dtheta) = (r, 0, 1) dtheta, so (r row_X + row_theta) of M qdd + h - Q = 0 with qdd = (r a, 0, a, ldd);
 *   mode S (slipping, Y = r, T_s = 0): rows X and theta with qdd = (xdd, 0, a, ldd);
 * and each rod's actuator force is its row, F_i = (M qdd + h)_l_i, in the air (no tip forces, lambda = T = 0). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "model/consistent.h"
#include "sim/plant.h"
#include "tap.h"

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static double urand(double a, double b)
{
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return a + (b - a) * (double)(rng >> 11) * 0x1.0p-53;
}

/* h - Q (Q = 0: no contacts, force-free actuators) and M at the plant state of a model state. */
static void plant_rows(tldr_plant *pl, const double *y, double *M, double *hq)
{
    const tldr_sim_setpoint zero[TLDR_SIM_MAX_RODS] = {{0, 0, 0}};
    double r[TLDR_PLANT_MAX_N];
    tldr_plant_static_residual(pl, y, zero, r, NULL); /* Q - h at qdd = 0 */
    for (int i = 0; i < pl->n; i++) hq[i] = -r[i];
    tldr_plant_mass_matrix(pl, y, M);
}

static void check(int K, tldr_support_mode mode, int states)
{
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.K = K;
    p.phase = 0.37;
    p.m_r = 0.4;
    p.rho0 = 0.31;
    tldr_sim_settings s, rs;
    tldr_sim_settings_default(&s);
    s.actuator.force_only = 1;
    tldr_sim_settings_resolve(&s, &p, &rs, NULL);
    tldr_plant pl;
    tldr_plant_init(&pl, &p, &rs, 0);
    tldr_model m;
    tldr_error err;
    if (tldr_consistent_model_create(&m, &p, mode, &err) != TLDR_OK) { tap_ok(0, "model: %s", err.msg); return; }
    const int n = pl.n;
    double worst_a = 0.0, worst_F = 0.0;
    for (int k = 0; k < states; k++) {
        double x[2 + 2 * TLDR_SIM_MAX_RODS + 2], u[3 * TLDR_SIM_MAX_RODS + 1];
        memset(u, 0, sizeof u);
        const double th = urand(-3, 3), thd = urand(-2, 2), X = urand(-1, 1), Xd = urand(-1, 1);
        x[0] = th;
        x[1] = thd;
        for (int i = 0; i < K; i++) {
            x[2 + i] = urand(0, 0.1);
            x[2 + K + i] = urand(-0.2, 0.2);
            u[i] = urand(-2, 2); /* ldd */
        }
        if (mode == TLDR_SUPPORT_SLIP) { x[2 + 2 * K] = X; x[3 + 2 * K] = Xd; }
        double y[2 * TLDR_PLANT_MAX_N] = {0};
        y[0] = mode == TLDR_SUPPORT_SLIP ? X : p.x0 + p.r * th;
        y[1] = 10.0; /* in the air: no contact; the rows do not depend on Y */
        y[2] = th;
        y[n] = mode == TLDR_SUPPORT_SLIP ? Xd : p.r * thd;
        y[n + 2] = thd;
        for (int i = 0; i < K; i++) { y[3 + i] = x[2 + i]; y[n + 3 + i] = x[2 + K + i]; }
        double M[TLDR_PLANT_MAX_N * TLDR_PLANT_MAX_N], hq[TLDR_PLANT_MAX_N], qdd[TLDR_PLANT_MAX_N] = {0};
        plant_rows(&pl, y, M, hq);
        for (int i = 0; i < K; i++) qdd[3 + i] = u[i];
        double a_model, a_plant, xdd_model = 0.0, xdd_plant = 0.0;
        tldr_consistent_output(&m, x, u, "theta_ddot", &a_model, &err);
        if (mode == TLDR_SUPPORT_ROLL) {
            const double r = p.r;
            double A = r * r * M[0] + 2 * r * M[2] + M[2 * n + 2], B = r * hq[0] + hq[2];
            for (int i = 0; i < K; i++) B += (r * M[3 + i] + M[2 * n + 3 + i]) * u[i];
            a_plant = -B / A;
            qdd[0] = r * a_plant;
        } else {
            tldr_consistent_output(&m, x, u, "x_ddot", &xdd_model, &err);
            double b0 = -hq[0], b2 = -hq[2];
            for (int i = 0; i < K; i++) { b0 -= M[3 + i] * u[i]; b2 -= M[2 * n + 3 + i] * u[i]; }
            const double a00 = M[0], a02 = M[2], a22 = M[2 * n + 2], det = a00 * a22 - a02 * a02;
            xdd_plant = (b0 * a22 - a02 * b2) / det;
            a_plant = (a00 * b2 - a02 * b0) / det;
            qdd[0] = xdd_plant;
        }
        qdd[2] = a_plant;
        worst_a = fmax(worst_a, fabs(a_plant - a_model) / (1.0 + fabs(a_model)));
        worst_a = fmax(worst_a, fabs(xdd_plant - xdd_model) / (1.0 + fabs(xdd_model)));
        /* actuator force of rod 0: its row of M qdd + h (no tip force) */
        double F = hq[3];
        for (int j = 0; j < n; j++) F += M[3 * n + j] * qdd[j];
        double F_model;
        tldr_consistent_output(&m, x, u, "F_0", &F_model, &err);
        worst_F = fmax(worst_F, fabs(F - F_model) / (1.0 + fabs(F_model)));
    }
    tap_ok(worst_a < 1e-12, "K = %d, mode %s: accelerations agree with the optimiser's model at %d states (worst %.1e)",
           K, mode == TLDR_SUPPORT_ROLL ? "R" : "S", states, worst_a);
    tap_ok(worst_F < 1e-12, "K = %d, mode %s: actuator force F_0 agrees (worst %.1e)", K,
           mode == TLDR_SUPPORT_ROLL ? "R" : "S", worst_F);
    tldr_model_destroy(&m);
}

int main(void)
{
    check(1, TLDR_SUPPORT_ROLL, 100);
    check(10, TLDR_SUPPORT_ROLL, 100);
    check(4, TLDR_SUPPORT_SLIP, 100);
    check(10, TLDR_SUPPORT_SLIP, 100);
    return tap_done();
}
