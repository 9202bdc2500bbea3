/* sim_init.c — the replay's initial state: the plan's first point placed on the ground (or on the edge), with the
 * static equilibrium penetration so the run does not start with a jolt.
 *
 * Unknowns are Y and every l_i; X, theta and the velocities are the plan's. The residual is the generalized force
 * Q - h at rest in the Y row and each rod row (weight on the contacts, actuator against its load). The smooth
 * friction law has no static friction, so the X and theta rows are not balanced: an imbalance there is the plan's
 * own initial acceleration (or a creep, which the metrics show). Solved by Levenberg–Marquardt on the analytic
 * derivatives, which copes with rods whose rows do not depend on the unknowns (a rod in the air with a pure force
 * actuator). */
#include <math.h>
#include <string.h>

#include "model/consistent.h"
#include "sim/plant_internal.h"
#include "sim/sim_internal.h"

#define EQ_MAX (1 + TLDR_SIM_MAX_RODS)

/* Solves the m x m system A x = b by Gaussian elimination with partial pivoting (A, b overwritten). -1 if singular. */
static int solve_dense(double *A, double *b, int m)
{
    for (int k = 0; k < m; k++) {
        int p = k;
        for (int i = k + 1; i < m; i++)
            if (fabs(A[i * m + k]) > fabs(A[p * m + k])) p = i;
        if (!(fabs(A[p * m + k]) > 0.0)) return -1;
        if (p != k) {
            for (int j = 0; j < m; j++) {
                double t = A[k * m + j];
                A[k * m + j] = A[p * m + j];
                A[p * m + j] = t;
            }
            double t = b[k];
            b[k] = b[p];
            b[p] = t;
        }
        for (int i = k + 1; i < m; i++) {
            const double f = A[i * m + k] / A[k * m + k];
            for (int j = k; j < m; j++) A[i * m + j] -= f * A[k * m + j];
            b[i] -= f * b[k];
        }
    }
    for (int i = m - 1; i >= 0; i--) {
        double s = b[i];
        for (int j = i + 1; j < m; j++) s -= A[i * m + j] * b[j];
        b[i] = s / A[i * m + i];
    }
    return 0;
}

/* Residual of the unknown rows and its Jacobian (row-major m x m). */
static int eq_residual(tldr_sim *sim, double *y, const tldr_sim_setpoint *sp, const int *idx, int m, double *r,
                       double *J)
{
    const int n = sim->plant.n;
    double rr[TLDR_PLANT_MAX_N], dr[TLDR_PLANT_MAX_N * TLDR_PLANT_MAX_N];
    if (tldr_plant_static_residual(&sim->plant, y, sp, rr, J ? dr : NULL) != 0) return -1;
    for (int a = 0; a < m; a++) {
        r[a] = rr[idx[a]];
        if (J)
            for (int b = 0; b < m; b++) J[a * m + b] = dr[idx[a] * n + idx[b]];
    }
    return 0;
}

static double norm_inf(const double *v, int m)
{
    double s = 0.0;
    for (int i = 0; i < m; i++) s = fmax(s, fabs(v[i]));
    return s;
}

static void equilibrium(tldr_sim *sim, double *y, const tldr_sim_setpoint *sp)
{
    const int K = sim->plant.K, m = 1 + K;
    const double weight = sim->plant.m_tot * (sim->robot.g > 0.0 ? sim->robot.g : 1.62);
    int idx[EQ_MAX];
    idx[0] = 1;
    for (int i = 0; i < K; i++) idx[1 + i] = 3 + i;
    double r[EQ_MAX], J[EQ_MAX * EQ_MAX], H[EQ_MAX * EQ_MAX], g[EQ_MAX], trial[SIM_MAX_NY], rt[EQ_MAX];
    double lambda = 0.0;
    sim->ver.equilibrium_found = 0;
    if (eq_residual(sim, y, sp, idx, m, r, J) != 0) { sim->ver.equilibrium_residual_N = NAN; return; }
    double f = norm_inf(r, m);
    for (int it = 0; it < 200 && f > 1e-9 * weight; it++) {
        /* (J^T J + lambda diag(J^T J)) dx = -J^T r */
        double dmax = 0.0;
        for (int a = 0; a < m; a++) {
            g[a] = 0.0;
            for (int k = 0; k < m; k++) g[a] -= J[k * m + a] * r[k];
            for (int b = 0; b < m; b++) {
                double s = 0.0;
                for (int k = 0; k < m; k++) s += J[k * m + a] * J[k * m + b];
                H[a * m + b] = s;
            }
            dmax = fmax(dmax, H[a * m + a]);
        }
        if (!(dmax > 0.0)) break;
        int accepted = 0;
        for (int tries = 0; tries < 30 && !accepted; tries++) {
            double A[EQ_MAX * EQ_MAX], dx[EQ_MAX];
            memcpy(A, H, sizeof(double) * (size_t)(m * m));
            memcpy(dx, g, sizeof(double) * (size_t)m);
            for (int a = 0; a < m; a++) A[a * m + a] += lambda * fmax(H[a * m + a], 1e-12 * dmax);
            if (solve_dense(A, dx, m) != 0) { lambda = lambda > 0.0 ? 10.0 * lambda : 1e-6; continue; }
            memcpy(trial, y, sizeof(double) * (size_t)sim->ny);
            for (int a = 0; a < m; a++) trial[idx[a]] += dx[a];
            if (eq_residual(sim, trial, sp, idx, m, rt, NULL) == 0 && norm_inf(rt, m) < f) {
                memcpy(y, trial, sizeof(double) * (size_t)sim->ny);
                lambda *= 0.3;
                accepted = 1;
            } else {
                lambda = lambda > 0.0 ? 4.0 * lambda : 1e-6;
            }
        }
        if (!accepted) break;
        if (eq_residual(sim, y, sp, idx, m, r, J) != 0) break;
        f = norm_inf(r, m);
    }
    sim->ver.equilibrium_residual_N = f;
    sim->ver.equilibrium_found = f <= 1e-6 * weight;
}

tldr_status sim_initial_state(tldr_sim *sim, tldr_error *err)
{
    const tldr_consistent_params *p = &sim->robot;
    const tldr_sim_task *t = &sim->task;
    const int n = sim->plant.n, K = p->K;
    double *y = sim->y0;
    memset(y, 0, sizeof(double) * (size_t)sim->ny);
    y[2] = t->theta0_rad;
    y[n + 2] = t->theta_dot0_radps;
    for (int i = 0; i < K; i++) {
        y[3 + i] = t->l0_m[i];
        y[n + 3 + i] = t->ldot0_mps[i];
    }
    if (t->start_free) {
        y[0] = t->X0_m;
        y[1] = t->Y0_m;
        y[n] = t->X_dot0_mps;
        y[n + 1] = t->Y_dot0_mps;
        sim->ver.equilibrium_found = 0;
        sim->ver.equilibrium_residual_N = NAN;
        return TLDR_OK;
    } else if (t->start_on_edge) {
        /* mode E geometry: C = E + r (-sin phi, cos phi), phi = phi0 - (theta - theta_e); Cdot = r thd (cos, sin) */
        const double phi = tldr_consistent_edge_phi0(p) - (t->theta0_rad - tldr_consistent_edge_theta(p));
        y[0] = p->x_e - p->r * sin(phi);
        y[1] = p->h + p->r * cos(phi);
        y[n] = p->r * t->theta_dot0_radps * cos(phi);
        y[n + 1] = p->r * t->theta_dot0_radps * sin(phi);
    } else {
        y[0] = p->x0 + p->r * t->theta0_rad;
        y[1] = p->r - sim->set.contact.penetration_m;
        y[n] = p->r * t->theta_dot0_radps;
    }
    const tldr_sim_setpoint *sp = sim_setpoints(sim, 0.0);
    if (!sp) {
        if (err) *err = sim->cb_err;
        return sim->cb_err.code;
    }
    /* a rod tip that just touches starts slightly pressed in: Hunt–Crossley has zero stiffness at zero penetration */
    tldr_plant_trig(&sim->plant, y);
    const double d0 = sim->set.contact.penetration_m;
    for (int i = 0; i < K; i++) {
        double px, py;
        tldr_plant_tip(&sim->plant, y, i, &px, &py);
        const double c = sim->plant.cz[i];
        if (fabs(py) < d0 && c > 0.1) y[3 + i] += (py + 0.2 * d0) / c;
    }
    double v[SIM_MAX_NY];
    memcpy(v, y + n, sizeof(double) * (size_t)n);
    memset(y + n, 0, sizeof(double) * (size_t)n); /* equilibrium at rest */
    equilibrium(sim, y, sp);
    memcpy(y + n, v, sizeof(double) * (size_t)n);
    return TLDR_OK;
}
