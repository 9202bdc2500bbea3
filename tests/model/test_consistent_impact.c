/* The R -> E impact map of the consistent model (src/model/consistent_impact.h).
 *
 * Independent reference: the positions of every body (sphere centre C, rod masses p_i) are written here from
 * the definitions (docs/model-consistent.md), the velocities are central time differences of those positions
 * along (theta_dot, ldot), and the clockwise angular momentum about the edge E and the kinetic energy are summed
 * body by body. Nothing of the generated kernels is reused. */
#include "model/consistent.h"
#include "model/consistent_impact.h"
#include "model/fdcheck.h"
#include "tap.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "core/constants.h"

#define MAXB (1 + TLDR_CONSISTENT_MAX_RODS)

static double urand(unsigned long long *s, double lo, double hi)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

static void test_params(tldr_consistent_params *p, int K, double m_r)
{
    tldr_consistent_params_default(p);
    p->K = K;
    p->m_r = m_r;
    p->phase = 0.3;
    p->rho0 = 0.35; /* rod mass inside the shell: rho0 != r */
    p->x0 = 0.2;
}

/* Body positions at (theta, l) in mode E (edge = 1) or R (edge = 0): pos[0] = C, pos[1 + i] = p_i. */
static void positions(const tldr_consistent_params *p, int edge, double theta, const double *l, double pos[][2])
{
    if (edge) {
        double phi = acos((p->r - p->h) / p->r) - (theta - tldr_consistent_edge_theta(p));
        pos[0][0] = p->x_e - p->r * sin(phi);
        pos[0][1] = p->h + p->r * cos(phi);
    } else {
        pos[0][0] = p->x0 + p->r * theta;
        pos[0][1] = p->r;
    }
    for (int i = 0; i < p->K; i++) {
        double zeta = theta + p->phase + 2.0 * TLDR_PI * i / p->K, rho = p->rho0 + l[i];
        pos[1 + i][0] = pos[0][0] - rho * sin(zeta);
        pos[1 + i][1] = pos[0][1] - rho * cos(zeta);
    }
}

/* Positions and velocities at the state x; the velocities are the fourth-order central difference in time
 * (step dt = 1e-3 s, truncation ~dt^4) of the positions moved along (theta_dot, ldot). */
static void kinematics(const tldr_consistent_params *p, int edge, const double *x, double pos[][2], double vel[][2])
{
    const int K = p->K;
    const double dt = 1e-3, c[4] = {-2, -1, 1, 2}, wgt[4] = {1, -8, 8, -1};
    double lk[TLDR_CONSISTENT_MAX_RODS] = {0}, pk[MAXB][2];
    positions(p, edge, x[0], x + 2, pos);
    memset(vel, 0, sizeof(double) * 2 * (size_t)(K + 1));
    for (int k = 0; k < 4; k++) {
        for (int i = 0; i < K; i++) lk[i] = x[2 + i] + c[k] * dt * x[2 + K + i];
        positions(p, edge, x[0] + c[k] * dt * x[1], lk, pk);
        for (int b = 0; b <= K; b++)
            for (int j = 0; j < 2; j++) vel[b][j] += wgt[k] * pk[b][j] / (12 * dt);
    }
}

/* Clockwise angular momentum about E [kg m^2/s] and kinetic energy [J]; optionally the bodies' states.
 * *Ls = I0 |theta_dot| + sum m |q| |v| is the scale of the momentum sum, for relative errors. */
static void momentum_energy(const tldr_consistent_params *p, int edge, const double *x, double *L, double *Ls,
                            double *T, double pos[][2], double vel[][2])
{
    double pb[MAXB][2], vb[MAXB][2];
    if (!pos) pos = pb;
    if (!vel) vel = vb;
    kinematics(p, edge, x, pos, vel);
    *L = p->I0 * x[1];
    *Ls = p->I0 * fabs(x[1]);
    *T = 0.5 * p->I0 * x[1] * x[1];
    for (int b = 0; b <= p->K; b++) {
        double m = b == 0 ? p->M : p->m_r, qx = pos[b][0] - p->x_e, qy = pos[b][1] - p->h;
        *L += m * (qy * vel[b][0] - qx * vel[b][1]); /* -z component of q x (m v) */
        *Ls += m * hypot(qx, qy) * hypot(vel[b][0], vel[b][1]);
        *T += 0.5 * m * (vel[b][0] * vel[b][0] + vel[b][1] * vel[b][1]);
    }
}

static void random_state(int K, unsigned long long *s, double theta, double *x)
{
    x[0] = theta;
    x[1] = urand(s, -2.0, 2.0);
    for (int i = 0; i < K; i++) {
        x[2 + i] = urand(s, 0.0, 0.2);
        x[2 + K + i] = urand(s, -0.3, 0.3);
    }
}

static void check_fd(int K)
{
    tldr_consistent_params p;
    test_params(&p, K, 0.3);
    tldr_model m;
    tldr_error err;
    if (!tap_ok(tldr_consistent_impact_map_create(&m, &p, &err) == TLDR_OK, "create K=%d", K)) {
        tap_diag("%s", err.msg);
        return;
    }
    const int nx = m.nx;
    tap_ok(nx == 2 + 2 * K && m.nu == 0 && m.nc == 0, "K=%d: nx = %d, nu = %d, nc = %d", K, nx, m.nu, m.nc);
    double x[2 + 2 * TLDR_CONSISTENT_MAX_RODS], w[2 + 2 * TLDR_CONSISTENT_MAX_RODS];
    double *J = malloc(sizeof(double) * (size_t)nx * nx), *H = malloc(sizeof(double) * (size_t)nx * nx);
    unsigned char *jseen = calloc((size_t)nx * nx, 1), *hseen = calloc((size_t)nx * nx, 1);
    unsigned char *jm = malloc((size_t)nx * nx), *hm = malloc((size_t)nx * nx);
    unsigned long long seed = 99u + 31u * (unsigned)K;
    double jmax = 0, hmax = 0;
    int viol = 0, fails = 0, sym_bad = 0;
    const int N = 120;
    for (int n = 0; n < N; n++) {
        random_state(K, &seed, urand(&seed, -6.5, 6.5), x); /* the map is evaluated at any iterate theta */
        for (int r = 0; r < nx; r++) w[r] = urand(&seed, -1.0, 1.0);
        tldr_fdcheck_result res;
        if (tldr_fdcheck(&m, x, NULL, w, 1e-5, &res, &err) != TLDR_OK) {
            fails++;
            tap_diag("fdcheck failed: %s", err.msg);
            continue;
        }
        jmax = fmax(jmax, res.jac_max_err);
        hmax = fmax(hmax, res.hess_max_err);
        viol += res.mask_violations;
        if (m.ops->jac(&m, x, NULL, J, &err) == TLDR_OK && m.ops->hess(&m, x, NULL, w, H, &err) == TLDR_OK) {
            for (int k = 0; k < nx * nx; k++) {
                jseen[k] |= J[k] != 0.0;
                hseen[k] |= H[k] != 0.0;
            }
            for (int i = 0; i < nx; i++)
                for (int j = 0; j < i; j++) sym_bad += fabs(H[i * nx + j] - H[j * nx + i]) > 1e-12 * (1 + fabs(H[i * nx + j]));
        } else {
            fails++;
        }
    }
    tap_ok(fails == 0, "K=%d: %d random states evaluated", K, N);
    tap_ok(jmax <= 1e-6, "K=%d: Jacobian max error %.3g <= 1e-6", K, jmax);
    tap_ok(hmax <= 1e-6, "K=%d: Hessian max error %.3g <= 1e-6", K, hmax);
    tap_ok(viol == 0, "K=%d: %d mask violations", K, viol);
    tap_ok(sym_bad == 0, "K=%d: Hessian symmetric (%d asymmetric entries)", K, sym_bad);
    m.ops->jac_mask(&m, jm);
    m.ops->hess_mask(&m, hm);
    int jn = 0, hn = 0, loose = 0, vv = 0;
    for (int k = 0; k < nx * nx; k++) {
        jn += jm[k] != 0;
        hn += hm[k] != 0;
        loose += (jm[k] && !jseen[k]) + (hm[k] && !hseen[k]);
    }
    /* theta_dot+ is linear in the velocities (theta_dot, ldot_i): no velocity-velocity Hessian entry */
    for (int i = 1; i < nx; i++)
        for (int j = 1; j < nx; j++)
            if ((i == 1 || i >= 2 + K) && (j == 1 || j >= 2 + K)) vv += hm[i * nx + j] != 0;
    tap_diag("K=%d: Jacobian mask %d/%d, Hessian mask %d/%d", K, jn, nx * nx, hn, nx * nx);
    tap_ok(loose == 0 && vv == 0 && jn == 2 * nx - 1, "K=%d: masks tight (%d never-nonzero entries, %d velocity-"
           "velocity Hessian entries, Jacobian %d = identity + row 1)", K, loose, vv, jn);
    free(J);
    free(H);
    free(jseen);
    free(hseen);
    free(jm);
    free(hm);
    tldr_model_destroy(&m);
}

/* m_r = 0: theta_dot+ = theta_dot- (1 - M r h/(I0 + M r^2)) (docs/model.md §4.4), at any theta and rod state. */
static void check_sphere_alone(void)
{
    tldr_consistent_params p;
    test_params(&p, 4, 0.0);
    unsigned long long seed = 7;
    double x[10], worst = 0;
    const double factor = 1.0 - p.M * p.r * p.h / (p.I0 + p.M * p.r * p.r);
    for (int n = 0; n < 200; n++) {
        random_state(p.K, &seed, n < 100 ? tldr_consistent_edge_theta(&p) : urand(&seed, -5, 5), x);
        double got = tldr_consistent_impact_theta_dot(&p, x), want = x[1] * factor;
        worst = fmax(worst, fabs(got - want) / fmax(1e-300, fabs(want)));
    }
    tap_diag("sphere alone: factor 1 - M r h/(I0 + M r^2) = %.6f", factor);
    tap_ok(worst <= 1e-14, "sphere alone (m_r = 0): closed form holds to %.2g relative", worst);
}

/* At theta = theta_e: positions continuous, L_E conserved, theta/l/ldot unchanged, kinetic energy balance. */
static void check_physics(int K, double m_r)
{
    tldr_consistent_params p;
    test_params(&p, K, m_r);
    tldr_model m, mR, mE;
    tldr_error err;
    if (tldr_consistent_impact_map_create(&m, &p, &err) != TLDR_OK ||
        tldr_consistent_model_create(&mR, &p, TLDR_SUPPORT_ROLL, &err) != TLDR_OK ||
        tldr_consistent_model_create(&mE, &p, TLDR_SUPPORT_EDGE, &err) != TLDR_OK) {
        tap_ok(0, "create K=%d: %s", K, err.msg);
        return;
    }
    const int nx = m.nx;
    const double the = tldr_consistent_edge_theta(&p);
    double x[2 + 2 * TLDR_CONSISTENT_MAX_RODS], y[2 + 2 * TLDR_CONSISTENT_MAX_RODS];
    double posR[MAXB][2], velR[MAXB][2], posE[MAXB][2], velE[MAXB][2];
    unsigned long long seed = 4242u + (unsigned)K;
    double pos_gap = 0, Lerr = 0, Lerr_any = 0, Terr = 0, bal_err = 0, fn_err = 0, dT_locked_max = -1e300;
    double dT_max = -1e300, dT_min = 1e300;
    int changed = 0, increased = 0;
    const int N = 200;
    for (int n = 0; n < N; n++) {
        const int locked = n % 4 == 0; /* every 4th state: rods locked (ldot = 0) */
        random_state(K, &seed, the, x);
        if (locked)
            for (int i = 0; i < K; i++) x[2 + K + i] = 0.0;
        if (m.ops->eval(&m, x, NULL, y, &err) != TLDR_OK) {
            tap_ok(0, "eval: %s", err.msg);
            break;
        }
        for (int k = 0; k < nx; k++) changed += k != 1 && y[k] != x[k];
        fn_err = fmax(fn_err, fabs(tldr_consistent_impact_theta_dot(&p, x) - y[1]));
        double LR, TR, LE, TE, LsR, LsE;
        momentum_energy(&p, 0, x, &LR, &LsR, &TR, posR, velR);
        momentum_energy(&p, 1, y, &LE, &LsE, &TE, posE, velE);
        for (int b = 0; b <= K; b++)
            pos_gap = fmax(pos_gap, hypot(posR[b][0] - posE[b][0], posR[b][1] - posE[b][1]));
        Lerr = fmax(Lerr, fabs(LE - LR) / fmax(LsR, LsE));
        /* the model's own kinetic energy (mode R before, mode E after) agrees with the reference */
        double TRm, TEm;
        if (tldr_consistent_energy(&mR, x, NULL, &TRm, &err) == TLDR_OK &&
            tldr_consistent_energy(&mE, y, NULL, &TEm, &err) == TLDR_OK)
            Terr = fmax(Terr, fmax(fabs(TRm - TR) / TR, fabs(TEm - TE) / TE));
        /* exact balance: T+ - T- = sum_i Fhat_i ldot_i - (1/2)|v+ - v-|^2_M, Fhat_i = m_r u_i.(p_i_dot+ - p_i_dot-)
         * the actuators' impulses that keep ldot; the edge impulse does no work (E is at rest afterwards) */
        double work = 0, loss = 0.5 * p.I0 * (y[1] - x[1]) * (y[1] - x[1]);
        for (int b = 0; b <= K; b++) {
            double m_b = b == 0 ? p.M : p.m_r, dv0 = velE[b][0] - velR[b][0], dv1 = velE[b][1] - velR[b][1];
            loss += 0.5 * m_b * (dv0 * dv0 + dv1 * dv1);
            if (b > 0) {
                double zeta = x[0] + p.phase + 2.0 * TLDR_PI * (b - 1) / K;
                work += m_b * (-sin(zeta) * dv0 - cos(zeta) * dv1) * x[2 + K + b - 1];
            }
        }
        const double dT = TE - TR;
        bal_err = fmax(bal_err, fabs(dT - (work - loss)) / TR);
        if (locked) dT_locked_max = fmax(dT_locked_max, dT / (TR + 1e-12));
        dT_max = fmax(dT_max, dT / (TR + 1e-12));
        dT_min = fmin(dT_min, dT / (TR + 1e-12));
        increased += dT > 1e-12 * TR;
    }
    /* away from theta_e the map still conserves L_E between the two modes' kinematics at the same theta */
    for (int n = 0; n < 50; n++) {
        double LR, TR, LE, TE, LsR, LsE;
        random_state(K, &seed, urand(&seed, -5, 5), x);
        m.ops->eval(&m, x, NULL, y, &err);
        momentum_energy(&p, 0, x, &LR, &LsR, &TR, NULL, NULL);
        momentum_energy(&p, 1, y, &LE, &LsE, &TE, NULL, NULL);
        Lerr_any = fmax(Lerr_any, fabs(LE - LR) / fmax(LsR, LsE));
    }
    tap_ok(changed == 0, "K=%d m_r=%g: theta, l, ldot unchanged (%d entries differ)", K, m_r, changed);
    tap_ok(fn_err == 0.0, "K=%d m_r=%g: tldr_consistent_impact_theta_dot equals row 1 of the map", K, m_r);
    tap_ok(pos_gap <= 1e-14, "K=%d m_r=%g: body positions continuous at theta_e (gap %.2g m)", K, m_r, pos_gap);
    tap_ok(Lerr <= 1e-10, "K=%d m_r=%g: L_E before = after at theta_e, rel err %.2g", K, m_r, Lerr);
    tap_ok(Lerr_any <= 1e-10, "K=%d m_r=%g: L_E^R(theta) = L_E^E(theta) at random theta, rel err %.2g", K, m_r,
           Lerr_any);
    tap_ok(Terr <= 1e-10, "K=%d m_r=%g: reference kinetic energy = model's (rel err %.2g)", K, m_r, Terr);
    tap_ok(bal_err <= 1e-10, "K=%d m_r=%g: T+ - T- = sum Fhat ldot - |dv|^2_M / 2 (rel err %.2g)", K, m_r, bal_err);
    tap_ok(dT_locked_max < 0, "K=%d m_r=%g: rods locked: kinetic energy decreases (max (T+ - T-)/T- = %.4f)", K,
           m_r, dT_locked_max);
    tap_diag("K=%d m_r=%g: (T+ - T-)/T- in [%.4f, %.4f]; increased at %d of %d states with random ldot in "
             "[-0.3, 0.3] m/s", K, m_r, dT_min, dT_max, increased, N);
    tldr_model_destroy(&m);
    tldr_model_destroy(&mR);
    tldr_model_destroy(&mE);
}

static void check_validation(void)
{
    tldr_consistent_params p;
    tldr_model m;
    tldr_error err;
    tldr_consistent_params_default(&p);
    p.h = 0.5;
    tap_ok(tldr_consistent_impact_map_create(&m, &p, &err) == TLDR_ERR_INVALID && strstr(err.msg, "impact map") &&
               strstr(err.msg, "step height h"),
           "h >= r rejected: %s", err.msg);
    tldr_consistent_params_default(&p);
    p.K = 3;
    if (tldr_consistent_impact_map_create(&m, &p, &err) == TLDR_OK) {
        tap_ok(strcmp(m.ops->name, "consistent-impact-RE") == 0 && tldr_model_find(&m, TLDR_VAR_STATE, "ldot_2") == 7 &&
                   strcmp(m.ops->var_info(&m, TLDR_VAR_STATE, 7).unit, "m/s") == 0 &&
                   tldr_model_find(&m, TLDR_VAR_STATE, "l_0") == 2 &&
                   strcmp(m.ops->var_info(&m, TLDR_VAR_STATE, 1).unit, "rad/s") == 0,
               "names and units follow consistent.h");
        double x[8] = {0.1, NAN, 0, 0, 0, 0, 0, 0}, y[8];
        tap_ok(m.ops->eval(&m, x, NULL, y, &err) == TLDR_ERR_NUMERIC && strstr(err.msg, "not finite"),
               "NaN state reported: %s", err.msg);
        tldr_model_destroy(&m);
    } else {
        tap_ok(0, "create K=3: %s", err.msg);
    }
}

int main(void)
{
    const int Ks[3] = {1, 4, 10};
    for (int k = 0; k < 3; k++) check_fd(Ks[k]);
    check_sphere_alone();
    for (int k = 0; k < 3; k++) {
        check_physics(Ks[k], 0.1);
        check_physics(Ks[k], 2.0);
    }
    check_validation();
    return tap_done();
}
