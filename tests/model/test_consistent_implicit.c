/* Implicit form of the consistent model (src/model/consistent_implicit.h):
 *  - exact derivatives: tldr_fdcheck at 100 random points per mode and K in {1, 4, 10}, zero mask violations,
 *    tight masks, and no Hessian entry between two different rods (block sparsity);
 *  - consistency with the explicit model: with theta_ddot (x_ddot) set to the explicit model's value the eom
 *    residuals vanish and every shared output equals the explicit one, in the same order and with the same name;
 *  - Hessian-mask density at K = 10 (< 25 %) and eval/jac/hess timings next to the explicit model's. */
#include "model/consistent_implicit.h"
#include "model/fdcheck.h"
#include "tap.h"
#include "fd_tally.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const char *MN[] = {"R", "S", "E"};

static double urand(unsigned long long *s, double lo, double hi)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

static void test_params(tldr_consistent_params *p, int K)
{
    tldr_consistent_params_default(p);
    p->K = K;
    p->phase = 0.3;
    p->rho0 = 0.35; /* mass inside the shell: rho0 != r */
    p->c_r = 0.02;  /* rolling resistance on (acts in mode R) */
    p->omega_eps = 0.5;
    p->x0 = 0.2;
}

/* Random state and explicit controls (3K [+1] entries). */
static void random_explicit(int K, int slip, unsigned long long *s, double *x, double *ue)
{
    x[0] = urand(s, -6.5, 6.5);
    x[1] = urand(s, -2.0, 2.0);
    for (int i = 0; i < K; i++) {
        x[2 + i] = urand(s, 0.0, 0.2);
        x[2 + K + i] = urand(s, -0.2, 0.2);
        ue[i] = urand(s, -2.0, 2.0);
        ue[K + i] = urand(s, 0.0, 100.0);
        ue[2 * K + i] = urand(s, -50.0, 50.0);
    }
    if (slip) {
        x[2 + 2 * K] = urand(s, -1.0, 1.0);
        x[3 + 2 * K] = urand(s, -1.0, 1.0);
        ue[3 * K] = urand(s, -50.0, 50.0);
    }
}

/* Rod of z index k (-1 for theta, theta_dot, the accelerations and the mode-S globals). */
static int rod_of(const tldr_model *m, int K, int k)
{
    if (k >= 2 && k < 2 + 2 * K) return (k - 2) % K;
    if (k >= m->nx && k < m->nx + 3 * K) return (k - m->nx) % K;
    return -1;
}

static double mask_density(const tldr_model *m, unsigned char *hm, int *nnz)
{
    const int nz = tldr_model_nz(m);
    m->ops->hess_mask(m, hm);
    int n = 0;
    for (int k = 0; k < nz * nz; k++) n += hm[k] != 0;
    *nnz = n;
    return (double)n / (nz * nz);
}

static void check_fd(tldr_support_mode mode, int K)
{
    tldr_consistent_params p;
    test_params(&p, K);
    tldr_model m;
    tldr_error err;
    if (!tap_ok(tldr_consistent_implicit_create(&m, &p, mode, &err) == TLDR_OK, "create implicit %s K=%d",
                MN[mode], K)) {
        tap_diag("%s", err.msg);
        return;
    }
    const int nz = tldr_model_nz(&m), ny = tldr_model_ny(&m), slip = mode == TLDR_SUPPORT_SLIP;
    double *x = calloc((size_t)m.nx, sizeof *x), *u = calloc((size_t)m.nu, sizeof *u);
    double *w = calloc((size_t)ny, sizeof *w);
    unsigned char *jm = malloc((size_t)ny * nz), *hm = malloc((size_t)nz * nz);
    unsigned long long seed = 4242u + 31u * (unsigned)K + 1000u * (unsigned)mode;
    const int N = 100;
    fd_tally t;
    fd_tally_init(&t, &m);
    for (int n = 0; n < N; n++) {
        random_explicit(K, slip, &seed, x, u);
        u[tldr_consistent_implicit_iu_theta_ddot(K, mode)] = urand(&seed, -20.0, 20.0);
        if (slip) u[tldr_consistent_implicit_iu_x_ddot(K)] = urand(&seed, -5.0, 5.0);
        for (int r = 0; r < ny; r++) w[r] = urand(&seed, -1.0, 1.0);
        fd_tally_point(&t, &m, x, u, w, 1e-5);
    }
    const double jmax = t.jmax, hmax = t.hmax;
    const int viol = t.viol, fails = t.fails;
    const unsigned char *jseen = t.jseen, *hseen = t.hseen;
    tap_ok(fails == 0, "implicit %s K=%d: %d random points evaluated", MN[mode], K, N);
    tap_ok(jmax <= 1e-6, "implicit %s K=%d: Jacobian max error %.3g <= 1e-6", MN[mode], K, jmax);
    tap_ok(hmax <= 1e-6, "implicit %s K=%d: Hessian max error %.3g <= 1e-6", MN[mode], K, hmax);
    tap_ok(viol == 0, "implicit %s K=%d: %d mask violations", MN[mode], K, viol);

    m.ops->jac_mask(&m, jm);
    int hn = 0, jn = 0, jloose = 0, hloose = 0, cross = 0;
    mask_density(&m, hm, &hn);
    for (int k = 0; k < ny * nz; k++) {
        jn += jm[k] != 0;
        jloose += jm[k] && !jseen[k];
    }
    for (int a = 0; a < nz; a++)
        for (int b = 0; b < nz; b++) {
            hloose += hm[a * nz + b] && !hseen[a * nz + b];
            int ra = rod_of(&m, K, a), rb = rod_of(&m, K, b);
            cross += hm[a * nz + b] && ra >= 0 && rb >= 0 && ra != rb;
        }
    tap_ok(jloose == 0 && hloose == 0, "implicit %s K=%d: masks tight (never-nonzero entries: J %d, H %d)",
           MN[mode], K, jloose, hloose);
    tap_ok(cross == 0, "implicit %s K=%d: no Hessian mask entry couples two rods (%d found)", MN[mode], K, cross);
    tap_diag("implicit %s K=%d: nz=%d ny=%d, Jacobian mask %d/%d (%.1f%%), Hessian mask %d/%d (%.1f%%)", MN[mode],
             K, nz, ny, jn, ny * nz, 100.0 * jn / (ny * nz), hn, nz * nz, 100.0 * hn / (nz * nz));
    if (K == 10) {
        tldr_model me;
        if (tldr_consistent_model_create(&me, &p, mode, &err) == TLDR_OK) {
            int nze = tldr_model_nz(&me), hne = 0;
            unsigned char *hme = malloc((size_t)nze * nze);
            double de = mask_density(&me, hme, &hne);
            tap_diag("K=10 mode %s Hessian mask density: implicit %.1f%% (%d/%d), explicit %.1f%% (%d/%d)",
                     MN[mode], 100.0 * hn / (nz * nz), hn, nz * nz, 100.0 * de, hne, nze * nze);
            free(hme);
            tldr_model_destroy(&me);
        }
        tap_ok(100.0 * hn / (nz * nz) < 25.0, "implicit %s K=10: Hessian mask density %.1f%% < 25%%", MN[mode],
               100.0 * hn / (nz * nz));
    }
    free(jm);
    free(hm);
    fd_tally_free(&t);
    free(x);
    free(u);
    free(w);
    tldr_model_destroy(&m);
}

static double rel(double a, double b) { return fabs(a - b) / fmax(1.0, fabs(b)); }

/* Explicit model at (x, ue) vs implicit model at (x, ue + explicit accelerations). */
static void check_consistency(tldr_support_mode mode, int K)
{
    tldr_consistent_params p;
    test_params(&p, K);
    tldr_model me, mi;
    tldr_error err;
    if (tldr_consistent_model_create(&me, &p, mode, &err) != TLDR_OK ||
        tldr_consistent_implicit_create(&mi, &p, mode, &err) != TLDR_OK) {
        tap_ok(0, "create models for consistency %s K=%d: %s", MN[mode], K, err.msg);
        return;
    }
    const int slip = mode == TLDR_SUPPORT_SLIP, ne = slip ? 2 : 1;
    const int nyi = tldr_model_ny(&mi), nye = tldr_model_ny(&me), nzi = tldr_model_nz(&mi);
    int names_ok = mi.nc == me.nc + ne && mi.nx == me.nx && mi.nu == me.nu + ne;
    names_ok = names_ok && strcmp(mi.ops->var_info(&mi, TLDR_VAR_OUTPUT, 0).name, "eom_theta") == 0;
    if (slip) names_ok = names_ok && strcmp(mi.ops->var_info(&mi, TLDR_VAR_OUTPUT, 1).name, "eom_x") == 0;
    for (int k = 0; names_ok && k < me.nc; k++) {
        tldr_var_info a = me.ops->var_info(&me, TLDR_VAR_OUTPUT, k), b = mi.ops->var_info(&mi, TLDR_VAR_OUTPUT, k + ne);
        names_ok = strcmp(a.name, b.name) == 0 && strcmp(a.unit, b.unit) == 0;
    }
    for (int k = 0; names_ok && k < me.nu; k++)
        names_ok = strcmp(me.ops->var_info(&me, TLDR_VAR_CONTROL, k).name,
                          mi.ops->var_info(&mi, TLDR_VAR_CONTROL, k).name) == 0;
    names_ok = names_ok && tldr_model_find(&mi, TLDR_VAR_CONTROL, "theta_ddot") ==
                               tldr_consistent_implicit_iu_theta_ddot(K, mode);
    if (slip)
        names_ok = names_ok &&
                   tldr_model_find(&mi, TLDR_VAR_CONTROL, "x_ddot") == tldr_consistent_implicit_iu_x_ddot(K);
    tap_ok(names_ok, "%s K=%d: implicit layout = explicit + accelerations, outputs = eom + explicit outputs",
           mi.ops->name, K);

    double *x = calloc((size_t)me.nx, sizeof *x), *ue = calloc((size_t)me.nu, sizeof *ue);
    double *ui = calloc((size_t)mi.nu, sizeof *ui), *ui2 = calloc((size_t)mi.nu, sizeof *ui2);
    double *ye = malloc(sizeof(double) * (size_t)nye), *yi = malloc(sizeof(double) * (size_t)nyi);
    double *Ji = malloc(sizeof(double) * (size_t)nyi * nzi);
    unsigned long long seed = 777u + 13u * (unsigned)K + 1000u * (unsigned)mode;
    double eom_max = 0, out_max = 0, acc_max = 0;
    int fails = 0;
    const int N = 200;
    for (int n = 0; n < N; n++) {
        random_explicit(K, slip, &seed, x, ue);
        double thdd_e = 0, xdd_e = 0;
        if (me.ops->eval(&me, x, ue, ye, &err) != TLDR_OK ||
            tldr_consistent_output(&me, x, ue, "theta_ddot", &thdd_e, &err) != TLDR_OK ||
            (slip && tldr_consistent_output(&me, x, ue, "x_ddot", &xdd_e, &err) != TLDR_OK)) {
            fails++;
            continue;
        }
        memcpy(ui, ue, sizeof(double) * (size_t)me.nu);
        ui[tldr_consistent_implicit_iu_theta_ddot(K, mode)] = thdd_e;
        if (slip) ui[tldr_consistent_implicit_iu_x_ddot(K)] = xdd_e;
        if (mi.ops->eval(&mi, x, ui, yi, &err) != TLDR_OK || mi.ops->jac(&mi, x, ui, Ji, &err) != TLDR_OK ||
            tldr_consistent_implicit_controls(&mi, x, ue, ui2, &err) != TLDR_OK) {
            fails++;
            tap_diag("%s", err.msg);
            continue;
        }
        /* eom residual relative to the size of its terms, sum_j |d eom/d z_j * z_j| */
        for (int e = 0; e < ne; e++) {
            const double *Jr = Ji + (size_t)(mi.nx + e) * nzi;
            double scale = 0;
            for (int j = 0; j < nzi; j++) scale += fabs(Jr[j] * (j < mi.nx ? x[j] : ui[j - mi.nx]));
            eom_max = fmax(eom_max, fabs(yi[mi.nx + e]) / fmax(1.0, scale));
        }
        /* f rows (same indices) and shared path outputs (implicit index shifted by the eom rows) */
        for (int r = 0; r < me.nx; r++) out_max = fmax(out_max, rel(yi[r], ye[r]));
        for (int k = 0; k < me.nc; k++) out_max = fmax(out_max, rel(yi[mi.nx + ne + k], ye[me.nx + k]));
        acc_max = fmax(acc_max, rel(ui2[tldr_consistent_implicit_iu_theta_ddot(K, mode)], thdd_e));
        if (slip) acc_max = fmax(acc_max, rel(ui2[tldr_consistent_implicit_iu_x_ddot(K)], xdd_e));
    }
    tap_ok(fails == 0, "%s K=%d: %d consistency points evaluated", mi.ops->name, K, N);
    tap_ok(eom_max <= 1e-10, "%s K=%d: eom residual at the explicit accelerations %.3g <= 1e-10 (relative)",
           mi.ops->name, K, eom_max);
    tap_ok(out_max <= 1e-10, "%s K=%d: every shared output equals the explicit one, max rel. diff %.3g",
           mi.ops->name, K, out_max);
    tap_ok(acc_max <= 1e-10, "%s K=%d: tldr_consistent_implicit_controls accelerations = explicit, %.3g",
           mi.ops->name, K, acc_max);
    free(x);
    free(ue);
    free(ui);
    free(ui2);
    free(ye);
    free(yi);
    free(Ji);
    tldr_model_destroy(&me);
    tldr_model_destroy(&mi);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Microseconds per call of eval, jac, hess at a random point (K = 10). */
static void time_model(const tldr_model *m, int slip, double out_us[3])
{
    const int K = 10, nz = tldr_model_nz(m), ny = tldr_model_ny(m);
    double *x = calloc((size_t)m->nx, sizeof *x), *u = calloc((size_t)m->nu, sizeof *u);
    double *y = malloc(sizeof(double) * (size_t)ny), *w = malloc(sizeof(double) * (size_t)ny);
    double *J = malloc(sizeof(double) * (size_t)ny * nz), *H = malloc(sizeof(double) * (size_t)nz * nz);
    unsigned long long seed = 99;
    random_explicit(K, slip, &seed, x, u);
    for (int k = 3 * K + slip; k < m->nu; k++) u[k] = 1.5;
    for (int r = 0; r < ny; r++) w[r] = urand(&seed, -1.0, 1.0);
    tldr_error err;
    const int reps[3] = {20000, 5000, 2000};
    for (int f = 0; f < 3; f++) {
        double t0 = now_s();
        for (int n = 0; n < reps[f]; n++) {
            if (f == 0) m->ops->eval(m, x, u, y, &err);
            if (f == 1) m->ops->jac(m, x, u, J, &err);
            if (f == 2) m->ops->hess(m, x, u, w, H, &err);
        }
        out_us[f] = 1e6 * (now_s() - t0) / reps[f];
    }
    free(x);
    free(u);
    free(y);
    free(w);
    free(J);
    free(H);
}

static void check_timing(void)
{
    for (int mode = 0; mode < 3; mode++) {
        tldr_consistent_params p;
        test_params(&p, 10);
        tldr_model me, mi;
        tldr_error err;
        if (tldr_consistent_model_create(&me, &p, (tldr_support_mode)mode, &err) != TLDR_OK ||
            tldr_consistent_implicit_create(&mi, &p, (tldr_support_mode)mode, &err) != TLDR_OK) {
            tap_ok(0, "timing models %s: %s", MN[mode], err.msg);
            continue;
        }
        double te[3], ti[3];
        time_model(&me, mode == TLDR_SUPPORT_SLIP, te);
        time_model(&mi, mode == TLDR_SUPPORT_SLIP, ti);
        tap_diag("K=10 mode %s per call [us]: implicit eval %.2f jac %.2f hess %.2f | explicit eval %.2f jac %.2f "
                 "hess %.2f", MN[mode], ti[0], ti[1], ti[2], te[0], te[1], te[2]);
        /* the point of the implicit form: a cheaper Hessian (measured ~13x; 1x would mean a regression) */
        tap_ok(ti[2] < te[2], "mode %s K=10: implicit Hessian %.2f us faster than explicit %.2f us", MN[mode], ti[2],
               te[2]);
        tldr_model_destroy(&me);
        tldr_model_destroy(&mi);
    }
}

static void check_validation(void)
{
    tldr_consistent_params p;
    tldr_model m;
    tldr_error err;
    tldr_consistent_params_default(&p);
    p.h = 0.5;
    tap_ok(tldr_consistent_implicit_create(&m, &p, TLDR_SUPPORT_EDGE, &err) == TLDR_ERR_INVALID &&
               strstr(err.msg, "step height h") != NULL,
           "implicit: h >= r rejected: %s", err.msg);
    tldr_consistent_params_default(&p);
    tap_ok(tldr_consistent_implicit_create(&m, &p, (tldr_support_mode)5, &err) == TLDR_ERR_INVALID &&
               strstr(err.msg, "support mode") != NULL,
           "implicit: unknown mode rejected: %s", err.msg);
    double t = 0;
    tap_ok(tldr_consistent_implicit_accel(NULL, &t, &t, &t, NULL, &err) == TLDR_ERR_INVALID,
           "implicit accel on a non-model rejected: %s", err.msg);
    if (tldr_consistent_implicit_create(&m, &p, TLDR_SUPPORT_SLIP, &err) == TLDR_OK) {
        tap_ok(strcmp(m.ops->name, "consistent-S-implicit") == 0 && tldr_consistent_implicit_is(&m) &&
                   tldr_consistent_implicit_mode(&m) == TLDR_SUPPORT_SLIP && !tldr_consistent_model_is(&m),
               "implicit S: name %s, identified as implicit only", m.ops->name);
        tldr_model_destroy(&m);
    }
}

int main(void)
{
    const int Ks[3] = {1, 4, 10};
    for (int mode = 0; mode < 3; mode++)
        for (int k = 0; k < 3; k++) {
            check_fd((tldr_support_mode)mode, Ks[k]);
            check_consistency((tldr_support_mode)mode, Ks[k]);
        }
    check_timing();
    check_validation();
    return tap_done();
}
