/* Finite-difference check of the consistent model's exact Jacobian and Hessian, every mode, K in {1, 4, 10}.
 * Also checks that the declared masks are sparse and that parameter validation names the bad field. */
#include "model/consistent.h"
#include "model/fdcheck.h"
#include "tap.h"
#include "fd_tally.h"

#include <stdlib.h>
#include <string.h>

static double urand(unsigned long long *s, double lo, double hi)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

static void random_point(const tldr_model *m, int K, unsigned long long *s, double *x, double *u, double *w)
{
    x[0] = urand(s, -6.5, 6.5);
    x[1] = urand(s, -2.0, 2.0);
    for (int i = 0; i < K; i++) {
        x[2 + i] = urand(s, 0.0, 0.2);
        x[2 + K + i] = urand(s, -0.2, 0.2);
        u[i] = urand(s, -2.0, 2.0);
        u[K + i] = urand(s, 0.0, 100.0);
        u[2 * K + i] = urand(s, -50.0, 50.0);
    }
    if (m->nx > 2 + 2 * K) {
        x[2 + 2 * K] = urand(s, -1.0, 1.0);
        x[3 + 2 * K] = urand(s, -1.0, 1.0);
        u[3 * K] = urand(s, -50.0, 50.0);
    }
    for (int r = 0; r < tldr_model_ny(m); r++) w[r] = urand(s, -1.0, 1.0);
}

static void check_config(tldr_support_mode mode, int K)
{
    static const char *mn[] = {"R", "S", "E"};
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.K = K;
    p.phase = 0.3;
    p.rho0 = 0.35; /* mass inside the shell: exercises rho0 != r */
    p.c_r = 0.02;  /* rolling resistance on (mode R) */
    p.omega_eps = 0.5;
    p.x0 = 0.2;
    tldr_model m;
    tldr_error err;
    if (!tap_ok(tldr_consistent_model_create(&m, &p, mode, &err) == TLDR_OK, "create mode %s K=%d", mn[mode], K)) {
        tap_diag("%s", err.msg);
        return;
    }
    const int nz = tldr_model_nz(&m), ny = tldr_model_ny(&m);
    double *x = calloc((size_t)m.nx, sizeof *x), *u = calloc((size_t)m.nu, sizeof *u);
    double *w = calloc((size_t)ny, sizeof *w);
    unsigned long long seed = 12345u + 77u * (unsigned)K + 1000u * (unsigned)mode;
    const int N = 100;
    fd_tally t;
    fd_tally_init(&t, &m);
    for (int n = 0; n < N; n++) {
        random_point(&m, K, &seed, x, u, w);
        fd_tally_point(&t, &m, x, u, w, 1e-5);
    }
    const double jmax = t.jmax, hmax = t.hmax;
    const int viol = t.viol, fails = t.fails;
    const unsigned char *jseen = t.jseen, *hseen = t.hseen; /* tightness of the masks */
    tap_ok(fails == 0, "mode %s K=%d: %d random points evaluated", mn[mode], K, N);
    tap_ok(jmax <= 1e-6, "mode %s K=%d: Jacobian max error %.3g <= 1e-6", mn[mode], K, jmax);
    tap_ok(hmax <= 1e-6, "mode %s K=%d: Hessian max error %.3g <= 1e-6", mn[mode], K, hmax);
    tap_ok(viol == 0, "mode %s K=%d: %d mask violations", mn[mode], K, viol);

    unsigned char *jm = malloc((size_t)ny * nz), *hm = malloc((size_t)nz * nz);
    m.ops->jac_mask(&m, jm);
    m.ops->hess_mask(&m, hm);
    int jn = 0, hn = 0, jloose = 0, hloose = 0;
    for (int k = 0; k < ny * nz; k++) {
        jn += jm[k] != 0;
        jloose += jm[k] && !jseen[k];
    }
    for (int k = 0; k < nz * nz; k++) {
        hn += hm[k] != 0;
        hloose += hm[k] && !hseen[k];
    }
    tap_diag("mode %s K=%d: nz=%d ny=%d, Jacobian mask %d/%d (%.0f%%), Hessian mask %d/%d (%.0f%%)", mn[mode], K,
             nz, ny, jn, ny * nz, 100.0 * jn / (ny * nz), hn, nz * nz, 100.0 * hn / (nz * nz));
    tap_ok(jloose == 0 && hloose == 0 && hn < nz * nz && jn < ny * nz,
           "mode %s K=%d: masks are tight (entries never nonzero at %d random points: J %d, H %d)", mn[mode], K, N,
           jloose, hloose);
    free(jm);
    free(hm);
    fd_tally_free(&t);
    free(x);
    free(u);
    free(w);
    tldr_model_destroy(&m);
}

static void check_validation(void)
{
    tldr_consistent_params p;
    tldr_error err;
    tldr_model m;
    tldr_consistent_params_default(&p);
    p.h = 0.5;
    tap_ok(tldr_consistent_model_create(&m, &p, TLDR_SUPPORT_ROLL, &err) == TLDR_ERR_INVALID &&
               strstr(err.msg, "step height h") != NULL,
           "h >= r rejected: %s", err.msg);
    tldr_consistent_params_default(&p);
    p.K = 0;
    tap_ok(tldr_consistent_model_create(&m, &p, TLDR_SUPPORT_ROLL, &err) == TLDR_ERR_INVALID &&
               strstr(err.msg, "K = 0") != NULL,
           "K = 0 rejected: %s", err.msg);
    tldr_consistent_params_default(&p);
    p.m_r = -1;
    tap_ok(tldr_consistent_model_create(&m, &p, TLDR_SUPPORT_SLIP, &err) == TLDR_ERR_INVALID &&
               strstr(err.msg, "m_r") != NULL,
           "m_r < 0 rejected: %s", err.msg);
    tldr_consistent_params_default(&p);
    tap_ok(tldr_consistent_model_create(&m, &p, (tldr_support_mode)7, &err) == TLDR_ERR_INVALID,
           "unknown mode rejected: %s", err.msg);
    /* names and units */
    tldr_consistent_params_default(&p);
    p.K = 4;
    if (tldr_consistent_model_create(&m, &p, TLDR_SUPPORT_SLIP, &err) == TLDR_OK) {
        int k = tldr_model_find(&m, TLDR_VAR_OUTPUT, "gap_3");
        int ks = tldr_model_find(&m, TLDR_VAR_CONTROL, "T_s");
        int kx = tldr_model_find(&m, TLDR_VAR_STATE, "x_dot");
        tap_ok(k == 3 && strcmp(m.ops->var_info(&m, TLDR_VAR_OUTPUT, k).unit, "m") == 0 && ks == 12 && kx == 11,
               "names: gap_3 -> output %d [m], T_s -> control %d, x_dot -> state %d", k, ks, kx);
        int kf = tldr_model_find(&m, TLDR_VAR_OUTPUT, "F_2"), kn = tldr_model_find(&m, TLDR_VAR_OUTPUT, "N_s");
        tap_ok(kf == 10 && kn == 24 && strcmp(m.ops->var_info(&m, TLDR_VAR_OUTPUT, kn).unit, "N") == 0,
               "names: F_2 -> output %d, N_s -> output %d [N]", kf, kn);
        tldr_model_destroy(&m);
    }
}

int main(void)
{
    const int Ks[3] = {1, 4, 10};
    for (int mode = 0; mode < 3; mode++)
        for (int k = 0; k < 3; k++) check_config((tldr_support_mode)mode, Ks[k]);
    check_validation();
    return tap_done();
}
