/* plant.c — the plant's rigid-body dynamics M(q) qdd + h(q, qdot) = Q and its analytic Jacobian.
 *
 * Lagrange (docs/simulation.md, "Equations of motion"): with the sphere body (M, I0) at C = (X, Y) turning at theta
 * (clockwise) and rod i's point mass m_r at p_i = C + rho_i u_i (rho_i = rho0 + l_i),
 *     a_i = Cdd + ldd_i u_i + rho_i thdd u_i' + 2 ldot_i thd u_i' - rho_i thd^2 u_i,   w_i = m_r (a_i + g e_y),
 *     R_X = M Xdd + sum w_i,x,   R_Y = M (Ydd + g) + sum w_i,y,   R_theta = I0 thdd + sum rho_i u_i'.w_i,
 *     R_l_i = u_i.w_i,
 * and the equations are R(q, qdot, qdd) = Q. R is linear in qdd with the mass matrix M(q); h = R(q, qdot, 0).
 * Because R is written through the accelerations of the bodies, its partial derivatives at the current qdd give the
 * Jacobian without differentiating M^-1: d qdd = M^-1 (dQ - dR). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/constants.h"
#include "sim/plant_internal.h"

void tldr_plant_init(tldr_plant *pl, const tldr_consistent_params *robot, const tldr_sim_settings *s, int has_step)
{
    memset(pl, 0, sizeof *pl);
    pl->p = *robot;
    pl->K = robot->K;
    pl->n = 3 + robot->K;
    pl->ny = 2 * pl->n;
    pl->nc = 2 + 2 * robot->K;
    pl->has_step = has_step;
    pl->m_tot = robot->M + robot->K * robot->m_r;
    for (int i = 0; i < robot->K; i++) pl->alpha[i] = robot->phase + TLDR_TWO_PI * i / robot->K;
    pl->n_exp = s->contact.exponent;
    pl->k_c = s->contact.stiffness;
    pl->c_c = s->contact.damping_spm;
    pl->v_eps = s->contact.friction_speed_mps;
    pl->k_s = s->end_stop.stiffness;
    pl->c_s = s->end_stop.damping_spm;
    pl->kp = s->actuator.kp_Npm;
    pl->kd = s->actuator.kd_Nspm;
    pl->band = s->actuator.speed_band;
    pl->force_only = s->actuator.force_only;
    pl->F_max = robot->F_max;
    pl->v_max = robot->v_max;
}

void tldr_plant_trig(tldr_plant *pl, const double *y)
{
    for (int i = 0; i < pl->K; i++) {
        const double z = y[2] + pl->alpha[i];
        pl->sz[i] = sin(z);
        pl->cz[i] = cos(z);
    }
}

static void mass_matrix(tldr_plant *pl, const double *y)
{
    const int n = pl->n;
    const double mr = pl->p.m_r;
    double *M = pl->M;
    memset(M, 0, sizeof(double) * (size_t)(n * n));
    double sx = 0.0, sy = 0.0, sr = 0.0;
    for (int i = 0; i < pl->K; i++) {
        const double rho = pl->p.rho0 + y[3 + i];
        sx += rho * pl->cz[i];
        sy += rho * pl->sz[i];
        sr += rho * rho;
        M[0 * n + 3 + i] = M[(3 + i) * n + 0] = -mr * pl->sz[i];
        M[1 * n + 3 + i] = M[(3 + i) * n + 1] = -mr * pl->cz[i];
        M[(3 + i) * n + 3 + i] = mr;
    }
    M[0] = M[n + 1] = pl->m_tot;
    M[0 * n + 2] = M[2 * n + 0] = -mr * sx;
    M[1 * n + 2] = M[2 * n + 1] = mr * sy;
    M[2 * n + 2] = pl->p.I0 + mr * sr;
}

/* Cholesky M = L L^T into pl->L (lower triangle). Returns -1 if M is not positive definite. */
static int cholesky(tldr_plant *pl)
{
    const int n = pl->n;
    double *L = pl->L;
    for (int j = 0; j < n; j++) {
        double d = pl->M[j * n + j];
        for (int k = 0; k < j; k++) d -= L[j * n + k] * L[j * n + k];
        if (!(d > 0.0)) return -1;
        d = sqrt(d);
        L[j * n + j] = d;
        for (int i = j + 1; i < n; i++) {
            double s = pl->M[i * n + j];
            for (int k = 0; k < j; k++) s -= L[i * n + k] * L[j * n + k];
            L[i * n + j] = s / d;
        }
    }
    return 0;
}

/* Solves L L^T x = b in place (stride = distance between consecutive entries of b). */
static void chol_solve(const tldr_plant *pl, double *b, int stride)
{
    const int n = pl->n;
    const double *L = pl->L;
    for (int i = 0; i < n; i++) {
        double s = b[i * stride];
        for (int k = 0; k < i; k++) s -= L[i * n + k] * b[k * stride];
        b[i * stride] = s / L[i * n + i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i * stride];
        for (int k = i + 1; k < n; k++) s -= L[k * n + i] * b[k * stride];
        b[i * stride] = s / L[i * n + i];
    }
}

/* R(q, qdot, qdd) into pl->R; with jac, subtracts dR/d(q, qdot) (at this qdd) from pl->A. */
static void inertia(tldr_plant *pl, const double *y, const double *qdd, int jac)
{
    const int n = pl->n;
    const double g = pl->p.g, mr = pl->p.m_r, thd = y[n + 2];
    const double xdd = qdd[0], ydd = qdd[1], thdd = qdd[2];
    double *R = pl->R;
    R[0] = pl->p.M * xdd;
    R[1] = pl->p.M * (ydd + g);
    R[2] = pl->p.I0 * thdd;
    for (int i = 0; i < pl->K; i++) {
        const double s = pl->sz[i], c = pl->cz[i], ux = -s, uy = -c, upx = -c, upy = s;
        const double rho = pl->p.rho0 + y[3 + i], ld = y[n + 3 + i], ldd = qdd[3 + i];
        const double k1 = rho * thdd + 2.0 * ld * thd, k2 = ldd - rho * thd * thd;
        const double ax = xdd + ldd * ux + k1 * upx - rho * thd * thd * ux;
        const double ay = ydd + ldd * uy + k1 * upy - rho * thd * thd * uy;
        const double wx = mr * ax, wy = mr * (ay + g);
        const double uw = ux * wx + uy * wy, upw = upx * wx + upy * wy;
        R[0] += wx;
        R[1] += wy;
        R[2] += rho * upw;
        R[3 + i] = uw;
        if (!jac) continue;
        const int th = 2, l = 3 + i, thdc = n + 2, ldc = n + 3 + i;
        /* da/dtheta = (ldd - rho thd^2) u' - (rho thdd + 2 ldot thd) u, using u' ' = -u */
        const double athx = k2 * upx - k1 * ux, athy = k2 * upy - k1 * uy;
        const double alx = thdd * upx - thd * thd * ux, aly = thdd * upy - thd * thd * uy;
        const double atdx = 2.0 * ld * upx - 2.0 * rho * thd * ux, atdy = 2.0 * ld * upy - 2.0 * rho * thd * uy;
        const double aldx = 2.0 * thd * upx, aldy = 2.0 * thd * upy;
        PLANT_A(pl, 0, th) -= mr * athx;
        PLANT_A(pl, 1, th) -= mr * athy;
        PLANT_A(pl, 0, l) -= mr * alx;
        PLANT_A(pl, 1, l) -= mr * aly;
        PLANT_A(pl, 0, thdc) -= mr * atdx;
        PLANT_A(pl, 1, thdc) -= mr * atdy;
        PLANT_A(pl, 0, ldc) -= mr * aldx;
        PLANT_A(pl, 1, ldc) -= mr * aldy;
        PLANT_A(pl, 2, th) -= rho * (-uw + mr * (upx * athx + upy * athy));
        PLANT_A(pl, 2, l) -= upw + rho * mr * (upx * alx + upy * aly);
        PLANT_A(pl, 2, thdc) -= rho * mr * (upx * atdx + upy * atdy);
        PLANT_A(pl, 2, ldc) -= rho * mr * (upx * aldx + upy * aldy);
        PLANT_A(pl, l, th) -= upw + mr * (ux * athx + uy * athy);
        PLANT_A(pl, l, l) -= mr * (ux * alx + uy * aly);
        PLANT_A(pl, l, thdc) -= mr * (ux * atdx + uy * atdy);
        PLANT_A(pl, l, ldc) -= mr * (ux * aldx + uy * aldy);
    }
}

static int finite_all(const double *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* Q, the forces' derivatives (jac), h, the factor of M, and qdd; on return pl->R = h. */
static int accelerations(tldr_plant *pl, const double *y, const tldr_sim_setpoint *sp, tldr_plant_eval *ev,
                         int jac)
{
    const int n = pl->n;
    tldr_plant_trig(pl, y);
    memset(pl->Q, 0, sizeof(double) * (size_t)n);
    if (jac) memset(pl->A, 0, sizeof(double) * (size_t)(2 * n * n));
    tldr_plant_forces(pl, y, sp, ev, jac);
    double zero[TLDR_PLANT_MAX_N] = {0};
    inertia(pl, y, zero, 0);
    mass_matrix(pl, y);
    if (cholesky(pl) != 0) return -1;
    for (int i = 0; i < n; i++) ev->qdd[i] = pl->Q[i] - pl->R[i];
    chol_solve(pl, ev->qdd, 1);
    return finite_all(ev->qdd, n) ? 0 : -1;
}

int tldr_plant_rhs(tldr_plant *pl, const double *y, const tldr_sim_setpoint *sp, tldr_plant_eval *out)
{
    return accelerations(pl, y, sp, out, 0);
}

int tldr_plant_jacobian(tldr_plant *pl, const double *y, const tldr_sim_setpoint *sp, double *J)
{
    const int n = pl->n, ny = pl->ny;
    tldr_plant_eval ev;
    if (accelerations(pl, y, sp, &ev, 1) != 0) return -1;
    inertia(pl, y, ev.qdd, 1);
    memset(J, 0, sizeof(double) * (size_t)(ny * ny));
    for (int i = 0; i < n; i++) J[i + (size_t)(n + i) * ny] = 1.0;
    for (int c = 0; c < ny; c++) {
        double *col = &J[(size_t)c * ny + n];
        for (int r = 0; r < n; r++) col[r] = PLANT_A(pl, r, c);
        chol_solve(pl, col, 1);
    }
    return finite_all(J, ny * ny) ? 0 : -1;
}

int tldr_plant_static_residual(tldr_plant *pl, const double *y, const tldr_sim_setpoint *sp, double *r, double *dr)
{
    const int n = pl->n;
    tldr_plant_eval ev;
    tldr_plant_trig(pl, y);
    memset(pl->Q, 0, sizeof(double) * (size_t)n);
    memset(pl->A, 0, sizeof(double) * (size_t)(2 * n * n));
    tldr_plant_forces(pl, y, sp, &ev, 1);
    double zero[TLDR_PLANT_MAX_N] = {0};
    inertia(pl, y, zero, 1);
    for (int i = 0; i < n; i++) r[i] = pl->Q[i] - pl->R[i];
    if (dr)
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) dr[i * n + j] = PLANT_A(pl, i, j);
    return finite_all(r, n) ? 0 : -1;
}

void tldr_plant_gaps(tldr_plant *pl, const double *y, double *g)
{
    tldr_plant_trig(pl, y);
    tldr_plant_contact_gaps(pl, y, g);
}

void tldr_plant_mass_matrix(tldr_plant *pl, const double *y, double *M)
{
    tldr_plant_trig(pl, y);
    mass_matrix(pl, y);
    memcpy(M, pl->M, sizeof(double) * (size_t)(pl->n * pl->n));
}

void tldr_plant_energy(tldr_plant *pl, const double *y, double *kinetic_J, double *potential_J)
{
    const int n = pl->n;
    tldr_plant_trig(pl, y);
    mass_matrix(pl, y);
    double T = 0.0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) T += 0.5 * y[n + i] * pl->M[i * n + j] * y[n + j];
    double V = pl->p.M * y[1];
    for (int i = 0; i < pl->K; i++) V += pl->p.m_r * (y[1] - (pl->p.rho0 + y[3 + i]) * pl->cz[i]);
    if (kinetic_J) *kinetic_J = T;
    if (potential_J) *potential_J = pl->p.g * V;
}

void tldr_plant_com(const tldr_plant *pl, const double *y, double *x_cm, double *y_cm)
{
    double sx = pl->p.M * y[0], sy = pl->p.M * y[1];
    for (int i = 0; i < pl->K; i++) {
        const double z = y[2] + pl->alpha[i], rho = pl->p.rho0 + y[3 + i];
        sx += pl->p.m_r * (y[0] - rho * sin(z));
        sy += pl->p.m_r * (y[1] - rho * cos(z));
    }
    if (x_cm) *x_cm = sx / pl->m_tot;
    if (y_cm) *y_cm = sy / pl->m_tot;
}

void tldr_plant_tip(const tldr_plant *pl, const double *y, int i, double *px, double *py)
{
    const double z = y[2] + pl->alpha[i], s = pl->p.r + y[3 + i];
    *px = y[0] - s * sin(z);
    *py = y[1] - s * cos(z);
}

void tldr_plant_contact_name(int c, char *buf, size_t n)
{
    if (c == TLDR_PLANT_SHELL_GROUND) snprintf(buf, n, "shell-ground");
    else if (c == TLDR_PLANT_SHELL_STEP) snprintf(buf, n, "shell-step");
    else snprintf(buf, n, "tip %d %s", (c - 2) / 2, (c - 2) % 2 ? "step" : "ground");
}
