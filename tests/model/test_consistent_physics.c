/* Physics invariants of the consistent model, integrated with CVODES (Adams, rtol = atol = 1e-12, the model's own
 * Jacobian as the Newton matrix):
 *   - rods locked, no contact: total energy conserved over 10 s (modes R, S with T_s = 0, E)
 *   - rods on prescribed smooth profiles, no contact: E(t) - E(0) = integral of sum F_i ldot_i (extra state)
 *   - mode S, T_s = 0, no tip contact: horizontal momentum m_tot dx_cm/dt conserved
 *   - leverage roll from rest (mode R): the onset friction of tldr_consistent_leverage_onset_friction equals
 *     |T_s|/N_s on the integrated trajectory at the reported angle, and bounds it at every step. */
#include "model/consistent.h"
#include "tap.h"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include "core/constants.h"


typedef struct sim {
    const tldr_model *m;
    int K, moving, work;       /* moving: prescribed rod profiles; work: integrate the actuator work */
    int ipow, iEn;             /* y rows of power and energy */
    double *u, *y, *J;
    double l0[16], amp, om[16], ph[16];
    int fail;
} sim;

/* controls at time t: ldd_i from the prescribed profile l_i = l0_i + amp sin(om_i t + ph_i), no contact forces */
static void controls(const sim *s, double t, double *u)
{
    memset(u, 0, sizeof(double) * (size_t)s->m->nu);
    if (!s->moving) return;
    for (int i = 0; i < s->K; i++) u[i] = -s->amp * s->om[i] * s->om[i] * sin(s->om[i] * t + s->ph[i]);
}

static int rhs(sunrealtype t, N_Vector Y, N_Vector Yd, void *ud)
{
    sim *s = ud;
    const int nx = s->m->nx;
    controls(s, t, s->u);
    if (s->m->ops->eval(s->m, N_VGetArrayPointer(Y), s->u, s->y, NULL) != TLDR_OK) return s->fail = 1, -1;
    double *yd = N_VGetArrayPointer(Yd);
    memcpy(yd, s->y, sizeof(double) * (size_t)nx);
    if (s->work) yd[nx] = s->y[s->ipow];
    return 0;
}

static int jac(sunrealtype t, N_Vector Y, N_Vector fy, SUNMatrix Jm, void *ud, N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)fy; (void)t1; (void)t2; (void)t3;
    sim *s = ud;
    const int nx = s->m->nx, nz = tldr_model_nz(s->m);
    controls(s, t, s->u);
    if (s->m->ops->jac(s->m, N_VGetArrayPointer(Y), s->u, s->J, NULL) != TLDR_OK) return s->fail = 1, -1;
    SUNMatZero(Jm);
    for (int r = 0; r < nx; r++)
        for (int c = 0; c < nx; c++) SM_ELEMENT_D(Jm, r, c) = s->J[(size_t)r * nz + c];
    if (s->work)
        for (int c = 0; c < nx; c++) SM_ELEMENT_D(Jm, nx, c) = s->J[(size_t)s->ipow * nz + c];
    return 0;
}

/* Integrates s from x0 over [0, tf], calling probe(s, t, x) at nout equally spaced times; returns 0 on success. */
typedef void (*probe_fn)(sim *s, double t, const double *Y, void *ctx);
static int integrate(sim *s, const double *x0, double tf, int nout, probe_fn probe, void *ctx)
{
    const int nx = s->m->nx, n = nx + (s->work ? 1 : 0);
    SUNContext sctx;
    if (SUNContext_Create(NULL, &sctx)) return -1;
    N_Vector Y = N_VNew_Serial(n, sctx);
    double *yv = N_VGetArrayPointer(Y);
    memcpy(yv, x0, sizeof(double) * (size_t)nx);
    if (s->work) yv[nx] = 0.0;
    void *cv = CVodeCreate(CV_ADAMS, sctx);
    SUNMatrix A = SUNDenseMatrix(n, n, sctx);
    SUNLinearSolver LS = SUNLinSol_Dense(Y, A, sctx);
    int rc = CVodeInit(cv, rhs, 0.0, Y);
    /* mode E spins fast (inverted pendulum): a tighter rtol keeps the integration error below the test bounds */
    rc |= CVodeSStolerances(cv, tldr_consistent_model_mode(s->m) == TLDR_SUPPORT_EDGE ? 1e-13 : 1e-12, 1e-13);
    rc |= CVodeSetUserData(cv, s);
    rc |= CVodeSetLinearSolver(cv, LS, A);
    rc |= CVodeSetJacFn(cv, jac);
    rc |= CVodeSetMaxNumSteps(cv, 1000000);
    probe(s, 0.0, yv, ctx);
    for (int k = 1; k <= nout && rc == 0; k++) {
        sunrealtype t;
        rc = CVode(cv, tf * k / nout, Y, &t, CV_NORMAL) < 0;
        if (!rc) probe(s, t, yv, ctx);
    }
    long nst = 0;
    CVodeGetNumSteps(cv, &nst);
    tap_diag("  CVODES: %ld steps, rc %d", nst, rc);
    CVodeFree(&cv);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(Y);
    SUNContext_Free(&sctx);
    return rc || s->fail;
}

typedef struct energy_probe {
    double E0, max_dev, max_dev_work, ke_scale;
} energy_probe;

static void probe_energy(sim *s, double t, const double *Y, void *ctx)
{
    (void)t;
    energy_probe *e = ctx;
    controls(s, t, s->u);
    s->m->ops->eval(s->m, Y, s->u, s->y, NULL);
    double E = s->y[s->iEn];
    if (t == 0.0) e->E0 = E;
    double dev = fabs(E - e->E0);
    if (dev > e->max_dev) e->max_dev = dev;
    if (s->work) {
        double dw = fabs(E - e->E0 - Y[s->m->nx]);
        if (dw > e->max_dev_work) e->max_dev_work = dw;
    }
}

static void setup(sim *s, tldr_model *m, tldr_support_mode mode, int K, int moving, int work)
{
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.K = K;
    p.phase = 0.2;
    p.m_r = 0.3; /* heavy rods make the coupling terms large */
    p.rho0 = 0.3;
    tldr_error err;
    if (tldr_consistent_model_create(m, &p, mode, &err) != TLDR_OK) tap_diag("create: %s", err.msg);
    memset(s, 0, sizeof *s);
    s->m = m;
    s->K = K;
    s->moving = moving;
    s->work = work;
    s->ipow = m->nx + tldr_model_find(m, TLDR_VAR_OUTPUT, "power");
    s->iEn = m->nx + tldr_model_find(m, TLDR_VAR_OUTPUT, "energy");
    s->u = calloc((size_t)m->nu, sizeof(double));
    s->y = calloc((size_t)tldr_model_ny(m), sizeof(double));
    s->J = calloc((size_t)tldr_model_ny(m) * tldr_model_nz(m), sizeof(double));
    s->amp = 0.03;
    for (int i = 0; i < K; i++) {
        s->l0[i] = 0.05 + 0.01 * i;
        s->om[i] = 1.3 + 0.4 * i;
        s->ph[i] = 0.7 * i;
    }
}

static void teardown(sim *s, tldr_model *m)
{
    free(s->u);
    free(s->y);
    free(s->J);
    tldr_model_destroy(m);
}

static void initial_state(const sim *s, double *x, double theta, double thetadot)
{
    const int K = s->K;
    memset(x, 0, sizeof(double) * (size_t)s->m->nx);
    x[0] = theta;
    x[1] = thetadot;
    for (int i = 0; i < K; i++) {
        x[2 + i] = s->l0[i] + (s->moving ? s->amp * sin(s->ph[i]) : 0.0);
        x[2 + K + i] = s->moving ? s->amp * s->om[i] * cos(s->ph[i]) : 0.0;
    }
    if (s->m->nx > 2 + 2 * K) x[3 + 2 * K] = 0.4; /* mode S: slipping forward */
}

static void energy_tests(void)
{
    static const char *mn[] = {"R", "S", "E"};
    for (int mode = 0; mode < 3; mode++) {
        sim s;
        tldr_model m;
        double x[40];
        energy_probe e = {0};
        setup(&s, &m, (tldr_support_mode)mode, 4, 0, 0);
        double th0 = mode == TLDR_SUPPORT_EDGE ? tldr_consistent_edge_theta(tldr_consistent_model_params(&m)) : 0.3;
        /* mode E: the pivot is an inverted pendulum that spins up without bound; 3 s covers several turns */
        const double tf = mode == TLDR_SUPPORT_EDGE ? 3.0 : 10.0;
        initial_state(&s, x, th0, 1.5);
        int rc = integrate(&s, x, tf, 200, probe_energy, &e);
        tap_ok(rc == 0, "mode %s, rods locked: integration ok", mn[mode]);
        tap_ok(e.max_dev / fabs(e.E0) < 1e-9, "mode %s, rods locked: relative energy drift %.3g < 1e-9 over %g s "
               "(E0 = %.6f J, max |dE| = %.3g J)", mn[mode], e.max_dev / fabs(e.E0), tf, e.E0, e.max_dev);
        teardown(&s, &m);

        energy_probe w = {0};
        setup(&s, &m, (tldr_support_mode)mode, 4, 1, 1);
        initial_state(&s, x, th0, 1.5);
        rc = integrate(&s, x, tf, 200, probe_energy, &w);
        tap_ok(rc == 0, "mode %s, rods moving: integration ok", mn[mode]);
        tap_ok(w.max_dev_work < 1e-8, "mode %s, rods moving: |E(t) - E(0) - W(t)| max %.3g J < 1e-8 J over %g s "
               "(energy itself changed by up to %.4f J)", mn[mode], w.max_dev_work, tf, w.max_dev);
        teardown(&s, &m);
    }
}

typedef struct mom_probe {
    int ixcm;
    double p0, max_dev, mtot;
} mom_probe;

static void probe_momentum(sim *s, double t, const double *Y, void *ctx)
{
    mom_probe *mp = ctx;
    const int nx = s->m->nx, nz = tldr_model_nz(s->m);
    controls(s, t, s->u);
    s->m->ops->eval(s->m, Y, s->u, s->y, NULL);
    s->m->ops->jac(s->m, Y, s->u, s->J, NULL);
    double vcm = 0; /* dx_cm/dt = grad_x x_cm . f */
    for (int c = 0; c < nx; c++) vcm += s->J[(size_t)mp->ixcm * nz + c] * s->y[c];
    double p = mp->mtot * vcm;
    if (t == 0.0) mp->p0 = p;
    if (fabs(p - mp->p0) > mp->max_dev) mp->max_dev = fabs(p - mp->p0);
}

static void momentum_test(void)
{
    sim s;
    tldr_model m;
    double x[40];
    setup(&s, &m, TLDR_SUPPORT_SLIP, 4, 1, 0);
    const tldr_consistent_params *p = tldr_consistent_model_params(&m);
    mom_probe mp = {m.nx + tldr_model_find(&m, TLDR_VAR_OUTPUT, "x_cm"), 0, 0, p->M + p->K * p->m_r};
    initial_state(&s, x, 0.3, 1.5);
    int rc = integrate(&s, x, 10.0, 200, probe_momentum, &mp);
    tap_ok(rc == 0 && mp.max_dev < 1e-9 * fmax(1.0, fabs(mp.p0)),
           "mode S, T_s = 0, rods moving: horizontal momentum %.12f kg m/s conserved to %.3g", mp.p0, mp.max_dev);
    teardown(&s, &m);
}

/* ---------------------------------------------------------------- leverage roll cross-check */

typedef struct lever {
    tldr_model m;
    double u[3], y[64], J[64 * 7];
    double target; /* root: theta = target */
    int iTs, iNs;
} lever;

static int lever_rhs(sunrealtype t, N_Vector Y, N_Vector Yd, void *ud)
{
    (void)t;
    lever *L = ud;
    if (L->m.ops->eval(&L->m, N_VGetArrayPointer(Y), L->u, L->y, NULL)) return -1;
    memcpy(N_VGetArrayPointer(Yd), L->y, 4 * sizeof(double));
    return 0;
}

static int lever_root(sunrealtype t, N_Vector Y, sunrealtype *g, void *ud)
{
    (void)t;
    lever *L = ud;
    g[0] = N_VGetArrayPointer(Y)[0] - L->target;
    g[1] = N_VGetArrayPointer(Y)[0] - 2.0 * TLDR_PI;
    return 0;
}

static void lever_test(void)
{
    const double r = 0.4, M = 25.0, I0 = 1.6, g = 9.81, ml = 0.1, rc = 0.9, dz = 1e-3;
    double mu = 0, zeta = 0;
    tldr_error err;
    tldr_status st = tldr_consistent_leverage_onset_friction(r, M, I0, g, ml, rc, dz, &mu, &zeta, &err);
    tap_ok(st == TLDR_OK, "leverage onset friction computed: mu = %.8f at zeta = %.6f rad (paper: 0.012)", mu, zeta);
    if (st) {
        tap_diag("%s", err.msg);
        return;
    }
    lever L;
    memset(&L, 0, sizeof L);
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.r = r; p.M = M; p.I0 = I0; p.g = g; p.K = 1; p.m_r = ml; p.rho0 = rc; p.phase = 0;
    if (tldr_consistent_model_create(&L.m, &p, TLDR_SUPPORT_ROLL, &err)) { tap_diag("%s", err.msg); return; }
    L.iTs = L.m.nx + tldr_model_find(&L.m, TLDR_VAR_OUTPUT, "T_s");
    L.iNs = L.m.nx + tldr_model_find(&L.m, TLDR_VAR_OUTPUT, "N_s");
    L.target = zeta;
    SUNContext sctx;
    SUNContext_Create(NULL, &sctx);
    N_Vector Y = N_VNew_Serial(4, sctx);
    double *yv = N_VGetArrayPointer(Y);
    yv[0] = TLDR_PI + dz; yv[1] = yv[2] = yv[3] = 0.0;
    void *cv = CVodeCreate(CV_ADAMS, sctx);
    SUNMatrix A = SUNDenseMatrix(4, 4, sctx);
    SUNLinearSolver LS = SUNLinSol_Dense(Y, A, sctx);
    CVodeInit(cv, lever_rhs, 0.0, Y);
    CVodeSStolerances(cv, 1e-12, 1e-14);
    CVodeSetUserData(cv, &L);
    CVodeSetLinearSolver(cv, LS, A);
    CVodeSetMaxNumSteps(cv, 1000000);
    CVodeRootInit(cv, 2, lever_root);
    double at_target = -1, max_step = 0, t_end = -1;
    for (int guard = 0; guard < 2000000; guard++) {
        sunrealtype t;
        int flag = CVode(cv, 1000.0, Y, &t, CV_ONE_STEP);
        if (flag < 0) break;
        L.m.ops->eval(&L.m, yv, L.u, L.y, NULL);
        double ratio = fabs(L.y[L.iTs]) / L.y[L.iNs];
        if (flag == CV_ROOT_RETURN) {
            int rf[2];
            CVodeGetRootInfo(cv, rf);
            if (rf[0]) at_target = ratio;
            if (rf[1]) { t_end = t; break; }
        } else if (ratio > max_step) {
            max_step = ratio;
        }
    }
    tap_ok(t_end > 0, "leverage roll reaches zeta = 2 pi at t = %.6f s", t_end);
    tap_close(at_target, mu, 1e-8, "integrated |T_s|/N_s at zeta = %.6f equals the energy-method maximum", zeta);
    tap_ok(max_step <= mu * (1 + 1e-9), "no integrator step exceeds it (max over steps %.10f)", max_step);
    CVodeFree(&cv);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(Y);
    SUNContext_Free(&sctx);
    tldr_model_destroy(&L.m);
}

int main(void)
{
    energy_tests();
    momentum_test();
    lever_test();
    return tap_done();
}
