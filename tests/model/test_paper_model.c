/* The paper-faithful tldr_model (src/model/paper_model.h): exact derivatives against finite differences (both
 * variants, K in {1, 4, 10}, 100 random points each), tight sparse masks, agreement with the plain paper.h
 * functions, pinned push and leverage values, multi-rod assembly, the smooth a_v ramp, the contact residual
 * against Eq:lWithZeta (geometry.h), names/units and parameter validation. */
#include "model/paper_model.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/fdcheck.h"
#include "model/geometry.h"
#include "model/paper.h"
#include "tap.h"
#include "fd_tally.h"
#include "core/constants.h"


static const char *vname(tldr_paper_variant v) { return v == TLDR_PAPER_PRINTED ? "printed" : "corrected"; }

static double urand(unsigned long long *s, double lo, double hi)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

/* Parameters that make every coefficient nonzero (μ's strictly inside (0, 1), rod mass off the shell). */
static tldr_paper_model_params test_params(tldr_paper_variant v, int K)
{
    tldr_paper_model_params p;
    tldr_paper_model_params_default(&p);
    p.K = K;
    p.phase = 0.3;
    p.rho0 = 0.35;
    p.mu_rs = 0.6;
    p.mu_spole = 0.3;
    p.m_lever = 0.2;
    p.variant = v;
    return p;
}

static void random_point(const tldr_model *m, int K, unsigned long long *s, double *x, double *u, double *w)
{
    x[0] = urand(s, -6.5, 6.5);
    x[1] = urand(s, -2.0, 2.0);
    x[2] = urand(s, -1.0, 1.0);
    x[3] = urand(s, -1.0, 1.0);
    for (int i = 0; i < K; i++) {
        x[tldr_paper_model_ix_l(K, i)] = urand(s, 0.0, 0.2);
        x[tldr_paper_model_ix_ldot(K, i)] = urand(s, -0.2, 0.2);
        u[tldr_paper_model_iu_ldd(K, i)] = urand(s, -2.0, 2.0);
        u[tldr_paper_model_iu_F(K, i)] = urand(s, -20.0, 100.0);
    }
    for (int r = 0; r < tldr_model_ny(m); r++) w[r] = urand(s, -1.0, 1.0);
}

static void check_fd(tldr_paper_variant v, int K)
{
    tldr_paper_model_params p = test_params(v, K);
    tldr_model m;
    tldr_error err;
    if (!tap_ok(tldr_paper_model_create(&m, &p, &err) == TLDR_OK, "%s K=%d: create", vname(v), K)) {
        tap_diag("%s", err.msg);
        return;
    }
    const int nz = tldr_model_nz(&m), ny = tldr_model_ny(&m);
    double *x = calloc((size_t)m.nx, sizeof *x), *u = calloc((size_t)m.nu, sizeof *u);
    double *w = calloc((size_t)ny, sizeof *w);
    unsigned long long seed = 4242u + 31u * (unsigned)K + 977u * (unsigned)v;
    const int N = 100;
    fd_tally t;
    fd_tally_init(&t, &m);
    for (int n = 0; n < N; n++) {
        random_point(&m, K, &seed, x, u, w);
        fd_tally_point(&t, &m, x, u, w, 1e-5);
    }
    const double jmax = t.jmax, hmax = t.hmax;
    const int viol = t.viol, fails = t.fails;
    const unsigned char *jseen = t.jseen, *hseen = t.hseen;
    tap_ok(fails == 0, "%s K=%d: %d random points evaluated", vname(v), K, N);
    tap_ok(jmax <= 1e-6, "%s K=%d: Jacobian max error %.3g <= 1e-6", vname(v), K, jmax);
    tap_ok(hmax <= 1e-6, "%s K=%d: Hessian max error %.3g <= 1e-6", vname(v), K, hmax);
    tap_ok(viol == 0, "%s K=%d: %d mask violations", vname(v), K, viol);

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
    /* Expected counts. J: θ, x integrators 2, rod integrators 2K, four ω̇/a_h rows × (θ + K l + K F), gap 2 per rod,
     * Fgap 3 per rod, a_v and a_v_raw × (θ + K F). H: θθ, per rod θl, lθ, θF, Fθ, lF, Fl, and the K × K F block. */
    const int jn_want = 2 + 2 * K + 4 * (1 + 2 * K) + 2 * K + 3 * K + 2 * (1 + K);
    const int hn_want = 1 + 6 * K + K * K;
    tap_diag("%s K=%d: nz=%d ny=%d, Jacobian mask %d/%d, Hessian mask %d/%d", vname(v), K, nz, ny, jn, ny * nz, hn,
             nz * nz);
    tap_ok(jn == jn_want && hn == hn_want, "%s K=%d: mask sizes J %d (want %d), H %d (want %d)", vname(v), K, jn,
           jn_want, hn, hn_want);
    tap_ok(jloose == 0 && hloose == 0,
           "%s K=%d: masks are tight (entries never nonzero at %d random points: J %d, H %d)", vname(v), K, N, jloose,
           hloose);
    free(jm);
    free(hm);
    fd_tally_free(&t);
    free(x);
    free(u);
    free(w);
    tldr_model_destroy(&m);
}

/* One rod, rod angle ζ at θ = 0 (phase = ζ), extension l, force F: returns f[1] (ω̇), f[3] (a_h) and the outputs. */
typedef struct one_rod {
    double omega_dot, a_h, a_v, a_v_raw, gap, fgap;
} one_rod;

static int eval_one(const tldr_paper_model_params *base, double zeta, double l, double F, one_rod *o)
{
    tldr_paper_model_params p = *base;
    p.K = 1;
    p.phase = zeta;
    tldr_model m;
    tldr_error err;
    if (tldr_paper_model_create(&m, &p, &err) != TLDR_OK) {
        tap_diag("%s", err.msg);
        return 0;
    }
    double x[6] = {0, 0.3, 0.1, 0.2, l, 0.05}, u[2] = {0.7, F}, y[12];
    int ok = m.ops->eval(&m, x, u, y, &err) == TLDR_OK;
    if (ok) {
        o->omega_dot = y[1];
        o->a_h = y[3];
        o->gap = y[m.nx + tldr_model_find(&m, TLDR_VAR_OUTPUT, "gap_0")];
        o->fgap = y[m.nx + tldr_model_find(&m, TLDR_VAR_OUTPUT, "Fgap_0")];
        o->a_v = y[m.nx + tldr_model_find(&m, TLDR_VAR_OUTPUT, "a_v")];
        o->a_v_raw = y[m.nx + tldr_model_find(&m, TLDR_VAR_OUTPUT, "a_v_raw")];
        ok = y[0] == x[1] && y[2] == x[3] && y[4] == x[5] && y[5] == u[0] &&
             y[m.nx + tldr_model_find(&m, TLDR_VAR_OUTPUT, "a_h")] == y[3] &&
             y[m.nx + tldr_model_find(&m, TLDR_VAR_OUTPUT, "omega_dot")] == y[1];
    } else {
        tap_diag("%s", err.msg);
    }
    tldr_model_destroy(&m);
    return ok;
}

static tldr_paper_params paper_of(const tldr_paper_model_params *p, double r_c)
{
    tldr_paper_params q = tldr_paper_params_default();
    q.r_m = p->r_m;
    q.m = p->m;
    q.I = p->I;
    q.g = p->g;
    q.mu_rs = p->mu_rs;
    q.mu_spole = p->mu_spole;
    q.m_lever = p->m_lever;
    q.r_c = r_c;
    return q;
}

/* The model's one-rod rows = Eq:AandOmegaWFinal + Eq:AandOmegaWFinalLeverage from paper.c at random points. */
static void check_against_paper(tldr_paper_variant v)
{
    tldr_paper_model_params p = test_params(v, 1);
    unsigned long long seed = 99u + (unsigned)v;
    double worst = 0.0;
    int bad = 0;
    for (int n = 0; n < 200; n++) {
        /* paper.c's corrected rows are defined only for |ζ| < π/2 */
        double zeta = v == TLDR_PAPER_CORRECTED ? urand(&seed, -1.5, 1.5) : urand(&seed, -6.5, 6.5);
        double l = urand(&seed, 0.0, 0.2), F = urand(&seed, 0.0, 100.0);
        one_rod o;
        tldr_paper_params q = paper_of(&p, p.rho0 + l);
        tldr_paper_accel push, lev;
        if (!eval_one(&p, zeta, l, F, &o) || tldr_paper_final_without_split(&q, v, zeta, F, &push, NULL) != TLDR_OK ||
            tldr_paper_leverage(&q, v, zeta, &lev, NULL) != TLDR_OK) {
            bad++;
            continue;
        }
        double ew = fabs(o.omega_dot - (push.omega_dot + lev.omega_dot)) / fmax(1.0, fabs(o.omega_dot));
        double ea = fabs(o.a_h - (push.a_h + lev.a_h)) / fmax(1.0, fabs(o.a_h));
        worst = fmax(worst, fmax(ew, ea));
    }
    tap_ok(bad == 0 && worst <= 1e-12, "%s: one-rod omega_dot, a_h = paper.c push + leverage at 200 points (max err %.3g)",
           vname(v), worst);
}

static void check_pinned(void)
{
    tldr_paper_model_params p;
    tldr_paper_model_params_default(&p);
    p.mu_rs = p.mu_spole = 0.5;
    p.m_lever = 0.0; /* isolate the push rows */
    one_rod o;
    p.variant = TLDR_PAPER_PRINTED;
    if (eval_one(&p, 0.5, 0.05, 50.0, &o)) {
        tap_close(o.omega_dot, 15.92126, 1e-6, "printed push omega_dot, F = 50 N, zeta = 0.5, mu = 0.5");
        tap_close(o.a_h, 20.15706, 1e-6, "printed push a_h, F = 50 N, zeta = 0.5, mu = 0.5");
    } else {
        tap_ok(0, "printed push evaluation");
    }
    p.variant = TLDR_PAPER_CORRECTED;
    if (eval_one(&p, 0.5, 0.05, 50.0, &o)) {
        tap_close(o.omega_dot, 4.494614, 1e-6, "corrected push omega_dot, F = 50 N, zeta = 0.5, mu = 0.5");
        tap_close(o.a_h, 1.138636, 1e-6, "corrected push a_h, F = 50 N, zeta = 0.5, mu = 0.5");
    } else {
        tap_ok(0, "corrected push evaluation");
    }
    /* leverage alone: F = 0, m_lever = 0.1 at r_c = rho0 + l = 0.9, ζ = 3π/2: ω̇ = m_l g r_c / I (cos ζ = 0) */
    tldr_paper_model_params_default(&p);
    p.rho0 = 0.8;
    for (int v = 0; v < 2; v++) {
        p.variant = (tldr_paper_variant)v;
        if (eval_one(&p, 1.5 * TLDR_PI, 0.1, 0.0, &o))
            tap_close(o.omega_dot, 0.5518125, 1e-9, "%s leverage omega_dot at zeta = 3pi/2, r_c = 0.9 m",
                      vname(p.variant));
        else
            tap_ok(0, "leverage evaluation");
    }
}

/* K rods = the sum of K one-rod models at the rods' body angles (assembly and α_i = phase + 2π i / K). */
static void check_assembly(void)
{
    const int K = 4;
    tldr_paper_model_params p = test_params(TLDR_PAPER_PRINTED, K);
    tldr_model m;
    tldr_error err;
    if (!tap_ok(tldr_paper_model_create(&m, &p, &err) == TLDR_OK, "assembly: create K = 4")) return;
    double x[4 + 2 * K], u[2 * K], y[4 + 2 * K + 2 * K + 4];
    unsigned long long seed = 7;
    random_point(&m, K, &seed, x, u, y); /* y used only as scratch weights here */
    for (int i = 0; i < K; i++) u[tldr_paper_model_iu_F(K, i)] = 10.0 + 20.0 * i; /* keep a_v off the ramp knee */
    if (!tap_ok(m.ops->eval(&m, x, u, y, &err) == TLDR_OK, "assembly: eval")) {
        tldr_model_destroy(&m);
        return;
    }
    double w = 0, a = 0, vr = 0, gmax = 0;
    for (int i = 0; i < K; i++) {
        one_rod o;
        double zeta = x[0] + p.phase + 2.0 * TLDR_PI * i / K;
        if (!eval_one(&p, zeta, x[tldr_paper_model_ix_l(K, i)], u[tldr_paper_model_iu_F(K, i)], &o)) continue;
        w += o.omega_dot;
        a += o.a_h;
        vr += o.a_v_raw + p.g;
        gmax = fmax(gmax, fabs(o.gap - y[m.nx + i]) + fabs(o.fgap - y[m.nx + K + i]));
    }
    const int iav = m.nx + tldr_model_find(&m, TLDR_VAR_OUTPUT, "a_v_raw");
    tap_ok(fabs(y[1] - w) <= 1e-12 * fmax(1, fabs(w)) && fabs(y[3] - a) <= 1e-12 * fmax(1, fabs(a)) &&
               fabs(y[iav] - (vr - p.g)) <= 1e-12 && gmax <= 1e-15,
           "K = 4 rows are the sums of four one-rod models (omega_dot %.6g vs %.6g, a_h %.6g vs %.6g, a_v_raw %.6g "
           "vs %.6g)",
           y[1], w, y[3], a, y[iav], vr - p.g);
    tldr_model_destroy(&m);
}

/* a_v: the smooth ramp against Eq:Avertial, and its documented threshold values. */
static void check_av(void)
{
    tldr_paper_model_params p;
    tldr_paper_model_params_default(&p);
    const double d = p.delta_av;
    tldr_paper_params q = paper_of(&p, 0.0);
    one_rod o;
    double ref;
    int ok = eval_one(&p, 0.5, 0.0, 500.0, &o) && tldr_paper_a_vertical(&q, 0.5, 500.0, &ref, NULL) == TLDR_OK;
    tap_ok(ok && fabs(o.a_v - ref) <= d * d / (4.0 * ref) * 1.01 && ref > 7.0,
           "a_v at F = 500 N, zeta = 0.5: %.9g vs Eq:Avertial %.9g (ramp excess <= delta^2 / 4x)", o.a_v, ref);
    ok = eval_one(&p, 0.5, 0.0, 50.0, &o) && tldr_paper_a_vertical(&q, 0.5, 50.0, &ref, NULL) == TLDR_OK;
    /* below the knee ramp(x) = δ² / (2 (√(x² + δ²) − x)) < δ² / (4 |x|) */
    tap_ok(ok && ref == 0.0 && o.a_v_raw < 0.0 && o.a_v > 0.0 && o.a_v < d * d / (4.0 * fabs(o.a_v_raw)),
           "a_v at F = 50 N (below lift-off): %.3g < delta^2 / 4|x| = %.3g, Eq:Avertial gives %g", o.a_v,
           d * d / (4.0 * fabs(o.a_v_raw)), ref);
    /* at the threshold cos ζ F / m = g: a_v = δ/2; at a_v_raw = 3δ/4: a_v = δ */
    const double F0 = p.m * p.g / cos(0.5);
    ok = eval_one(&p, 0.5, 0.0, F0, &o);
    tap_ok(ok && fabs(o.a_v_raw) < 1e-12 && fabs(o.a_v - 0.5 * d) < 1e-12, "a_v at lift-off = delta/2 = %.6g (got %.6g)",
           0.5 * d, o.a_v);
    ok = eval_one(&p, 0.5, 0.0, F0 + 0.75 * d * p.m / cos(0.5), &o);
    tap_ok(ok && fabs(o.a_v_raw - 0.75 * d) < 1e-12 && fabs(o.a_v - d) < 1e-12,
           "a_v = delta (%.6g) exactly at a_v_raw = 3 delta / 4 (got %.6g)", d, o.a_v);
}

/* gap_i = 0 on Eq:lWithZeta, > 0 for a shorter rod; Fgap = F gap. */
static void check_gap(void)
{
    tldr_paper_model_params p;
    tldr_paper_model_params_default(&p);
    tldr_geometry geo = tldr_geometry_flat(p.r_m, 0.1);
    double worst = 0.0;
    int ok = 1;
    for (int k = 1; k <= 6; k++) {
        double zeta = 0.1 * k, l;
        one_rod o, o2;
        ok &= tldr_geo_extension(&geo, zeta, &l, NULL) == TLDR_OK && eval_one(&p, zeta, l, 30.0, &o) &&
              eval_one(&p, zeta, 0.5 * l, 30.0, &o2);
        worst = fmax(worst, fabs(o.gap) + fabs(o.fgap));
        ok &= o2.gap > 0.0 && fabs(o2.fgap - 30.0 * o2.gap) <= 1e-14;
    }
    tap_ok(ok && worst <= 1e-15, "gap_0 = Fgap_0 = 0 on Eq:lWithZeta at zeta = 0.1..0.6 (max %.3g), > 0 when shorter",
           worst);
}

static void check_names_and_errors(void)
{
    tldr_paper_model_params p = test_params(TLDR_PAPER_CORRECTED, 4);
    tldr_model m;
    tldr_error err;
    if (!tap_ok(tldr_paper_model_create(&m, &p, &err) == TLDR_OK, "names: create K = 4")) return;
    struct {
        tldr_var_kind kind;
        const char *name, *unit;
        int index;
    } want[] = {
        {TLDR_VAR_STATE, "theta", "rad", 0},       {TLDR_VAR_STATE, "x_dot", "m/s", 3},
        {TLDR_VAR_STATE, "l_2", "m", 6},           {TLDR_VAR_STATE, "ldot_3", "m/s", 11},
        {TLDR_VAR_CONTROL, "ldd_1", "m/s^2", 1},   {TLDR_VAR_CONTROL, "F_3", "N", 7},
        {TLDR_VAR_OUTPUT, "gap_3", "m", 3},        {TLDR_VAR_OUTPUT, "Fgap_3", "N m", 7},
        {TLDR_VAR_OUTPUT, "a_v", "m/s^2", 8},      {TLDR_VAR_OUTPUT, "a_v_raw", "m/s^2", 9},
        {TLDR_VAR_OUTPUT, "a_h", "m/s^2", 10},     {TLDR_VAR_OUTPUT, "omega_dot", "rad/s^2", 11},
    };
    int bad = 0;
    for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
        int i = tldr_model_find(&m, want[k].kind, want[k].name);
        if (i != want[k].index || strcmp(m.ops->var_info(&m, want[k].kind, i).unit, want[k].unit) != 0) {
            bad++;
            tap_diag("%s: index %d (want %d)", want[k].name, i, want[k].index);
        }
    }
    tap_ok(bad == 0 && m.nx == 12 && m.nu == 8 && m.nc == 12 && strcmp(m.ops->name, "paper-corrected") == 0 &&
               tldr_paper_model_is(&m) && tldr_paper_model_params_of(&m)->K == 4,
           "K = 4: layout nx 12, nu 8, nc 12, names and units as documented (%d mismatches)", bad);
    double x[12] = {0}, u[8] = {0}, y[24];
    x[0] = NAN;
    tldr_status st = m.ops->eval(&m, x, u, y, &err);
    tap_ok(st == TLDR_ERR_NUMERIC && strstr(err.msg, "paper-corrected") != NULL, "NaN state reported: %s", err.msg);
    tldr_model_destroy(&m);

    /* one spoiled field at a time; the message must name it */
    const char *fields[] = {"r_m", "m =", "I =", "g =", "K =", "phase", "m_lever", "rho0", "mu_rs", "mu_spole",
                            "delta_av", "variant"};
    for (int k = 0; k < (int)(sizeof fields / sizeof fields[0]); k++) {
        tldr_paper_model_params_default(&p);
        switch (k) {
        case 0: p.r_m = 0.0; break;
        case 1: p.m = -1.0; break;
        case 2: p.I = NAN; break;
        case 3: p.g = -9.81; break;
        case 4: p.K = TLDR_PAPER_MODEL_MAX_RODS + 1; break;
        case 5: p.phase = INFINITY; break;
        case 6: p.m_lever = -0.1; break;
        case 7: p.rho0 = -0.4; break;
        case 8: p.mu_rs = -0.5; break;
        case 9: p.mu_spole = NAN; break;
        case 10: p.delta_av = 0.0; break;
        default: p.variant = (tldr_paper_variant)7; break;
        }
        memset(&m, 0xff, sizeof m);
        st = tldr_paper_model_create(&m, &p, &err);
        tap_ok(st == TLDR_ERR_INVALID && strstr(err.msg, fields[k]) != NULL && m.data == NULL && m.ops == NULL,
               "bad %s rejected: %s", fields[k], err.msg);
    }
}

int main(void)
{
    const int Ks[] = {1, 4, 10};
    for (int v = 0; v < 2; v++)
        for (int k = 0; k < 3; k++) check_fd((tldr_paper_variant)v, Ks[k]);
    check_against_paper(TLDR_PAPER_PRINTED);
    check_against_paper(TLDR_PAPER_CORRECTED);
    check_pinned();
    check_assembly();
    check_av();
    check_gap();
    check_names_and_errors();
    return tap_done();
}
