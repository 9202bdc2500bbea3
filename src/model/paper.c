/* paper.c — the paper's (Zevering et al., 2024) equations, printed and corrected (see paper.h and docs/models.md). */
#include "model/paper.h"

#include <math.h>
#include "core/constants.h"

#define HALF_PI (0.5 * TLDR_PI)

tldr_paper_params tldr_paper_params_default(void)
{
    tldr_paper_params p;
    p.r_m = 0.4;
    p.m = 25.0;
    p.I = 0.4 * p.m * p.r_m * p.r_m; /* solid ball, 1.6 kg m² */
    p.g = 9.81;
    p.mu_rs = 1.0;
    p.mu_spole = 1.0;
    p.m_lever = 0.1;
    p.r_c = 0.9;
    return p;
}

tldr_status tldr_paper_params_check(const tldr_paper_params *p, tldr_error *err)
{
    if (!p) return tldr_error_set(err, TLDR_ERR_INVALID, "paper: NULL parameters");
    if (!isfinite(p->r_m) || p->r_m <= 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "paper: radius r_m = %g m must be > 0", p->r_m);
    if (!isfinite(p->m) || p->m <= 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "paper: mass m = %g kg must be > 0", p->m);
    if (!isfinite(p->I) || p->I <= 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "paper: inertia I = %g kg m^2 must be > 0", p->I);
    if (!isfinite(p->g) || p->g < 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "paper: gravity g = %g m/s^2 must be >= 0", p->g);
    if (!isfinite(p->mu_rs) || p->mu_rs < 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "paper: mu_rs = %g must be >= 0", p->mu_rs);
    if (!isfinite(p->mu_spole) || p->mu_spole < 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "paper: mu_sPole = %g must be >= 0", p->mu_spole);
    if (!isfinite(p->m_lever) || p->m_lever < 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "paper: m_lever = %g kg must be >= 0", p->m_lever);
    if (!isfinite(p->r_c) || p->r_c < 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "paper: r_c = %g m must be >= 0", p->r_c);
    return TLDR_OK;
}

/* Shared argument check: parameters (when given), finite angle and force, known variant. */
static tldr_status check_args(const char *eq, const tldr_paper_params *p, int variant, double zeta, double F,
                              tldr_error *err)
{
    if (p) {
        tldr_status st = tldr_paper_params_check(p, err);
        if (st != TLDR_OK) return tldr_error_prefix(err, "%s: ", eq);
    }
    if (variant != TLDR_PAPER_PRINTED && variant != TLDR_PAPER_CORRECTED)
        return tldr_error_set(err, TLDR_ERR_INVALID, "%s: unknown variant %d", eq, variant);
    if (!isfinite(zeta)) return tldr_error_set(err, TLDR_ERR_INVALID, "%s: rod angle zeta = %g", eq, zeta);
    if (!isfinite(F)) return tldr_error_set(err, TLDR_ERR_INVALID, "%s: force %g N is not finite", eq, F);
    return TLDR_OK;
}

/* Equations whose lever arm is r_m / cos ζ need the tip below the horizontal. */
static tldr_status check_below_horizontal(const char *eq, double zeta, tldr_error *err)
{
    if (fabs(zeta) >= HALF_PI)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "%s: zeta = %g rad outside (-pi/2, pi/2): the tip cannot touch flat ground", eq, zeta);
    return TLDR_OK;
}

#define CHECK(call)                             \
    do {                                        \
        tldr_status st_ = (call);               \
        if (st_ != TLDR_OK) return st_;         \
    } while (0)

/* ---- Pushing with no slip ------------------------------------------------------------------------------- */

tldr_status tldr_paper_u1_obstacle_split(double zeta, double F_p, double *F_n, double *F_r, tldr_error *err)
{
    CHECK(check_args("(u-1)", NULL, TLDR_PAPER_PRINTED, zeta, F_p, err));
    if (F_n) *F_n = F_p * sin(zeta);
    if (F_r) *F_r = F_p * cos(zeta);
    return TLDR_OK;
}

tldr_status tldr_paper_a_direct_obstacle(const tldr_paper_params *p, double zeta, double F_p, double *a,
                                         tldr_error *err)
{
    CHECK(check_args("Eq:aDirectObstacle", p, TLDR_PAPER_PRINTED, zeta, F_p, err));
    *a = F_p * sin(zeta) * (1.0 - p->mu_rs) / p->m;
    return TLDR_OK;
}

tldr_status tldr_paper_tau_f(const tldr_paper_params *p, double zeta, double F_p, double *tau, tldr_error *err)
{
    CHECK(check_args("Eq:tauF", p, TLDR_PAPER_PRINTED, zeta, F_p, err));
    *tau = p->r_m * p->mu_rs * F_p * sin(zeta); /* r_m F_f, (u-2) F_f = μ_rs F_n */
    return TLDR_OK;
}

/* The factor between ω̇ and the rolling translation: 2π r_m as printed (distance per revolution), r_m per radian
 * (E5). */
static double rolling_factor(const tldr_paper_params *p, tldr_paper_variant v)
{
    return v == TLDR_PAPER_PRINTED ? TLDR_TWO_PI * p->r_m : p->r_m;
}

tldr_status tldr_paper_a_rotation_obstacle(const tldr_paper_params *p, tldr_paper_variant v, double omega_dot,
                                           double *a, tldr_error *err)
{
    CHECK(check_args("Eq:aRotationObstacle", p, v, 0.0, omega_dot, err));
    *a = rolling_factor(p, v) * omega_dot;
    return TLDR_OK;
}

tldr_status tldr_paper_u4_obstacle(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double F_p,
                                   tldr_paper_accel *acc, tldr_error *err)
{
    CHECK(check_args("(u-4)", p, v, zeta, F_p, err));
    double a_direct, tau_f;
    CHECK(tldr_paper_a_direct_obstacle(p, zeta, F_p, &a_direct, err));
    CHECK(tldr_paper_tau_f(p, zeta, F_p, &tau_f, err));
    double omega_dot = tau_f / p->I, a_rotation; /* (u-3) */
    CHECK(tldr_paper_a_rotation_obstacle(p, v, omega_dot, &a_rotation, err));
    acc->a_v = 0.0;
    acc->a_h = a_direct + a_rotation;
    acc->omega_dot = omega_dot;
    return TLDR_OK;
}

tldr_status tldr_paper_no_slip(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double F_p,
                               tldr_paper_accel *acc, tldr_error *err)
{
    CHECK(check_args("Eq:aDotOmegaNoSlip", p, v, zeta, F_p, err));
    tldr_paper_params q = *p;
    q.mu_rs = 1.0;
    return tldr_paper_u4_obstacle(&q, v, zeta, F_p, acc, err);
}

/* ---- Pushing with slip ---------------------------------------------------------------------------------- */

tldr_status tldr_paper_fp_split_up(double zeta, double F_p, double *F_r, double *F_s, tldr_error *err)
{
    CHECK(check_args("Eq:F_pSplitUp", NULL, TLDR_PAPER_PRINTED, zeta, F_p, err));
    if (F_r) *F_r = F_p * cos(zeta);
    if (F_s) *F_s = F_p * sin(zeta);
    return TLDR_OK;
}

tldr_status tldr_paper_u5_lever_force(double zeta, double F_p, double *F_e, tldr_error *err)
{
    CHECK(check_args("(u-5)", NULL, TLDR_PAPER_PRINTED, zeta, F_p, err));
    *F_e = cos(zeta) * F_p * sin(zeta);
    return TLDR_OK;
}

tldr_status tldr_paper_tau_e(const tldr_paper_params *p, double zeta, double F_e, double *tau, tldr_error *err)
{
    CHECK(check_args("Eq:tauE", p, TLDR_PAPER_PRINTED, zeta, F_e, err));
    CHECK(check_below_horizontal("Eq:tauE", zeta, err));
    double l = p->r_m / cos(zeta) - p->r_m; /* Eq:lWithZeta (flat ground) */
    *tau = (l + p->r_m) * F_e;
    return TLDR_OK;
}

tldr_status tldr_paper_with_slip(const tldr_paper_params *p, double zeta, double F_p, tldr_paper_accel *acc,
                                 tldr_error *err)
{
    double F_e, tau_e;
    CHECK(tldr_paper_u5_lever_force(zeta, F_p, &F_e, err));
    CHECK(tldr_paper_tau_e(p, zeta, F_e, &tau_e, err));
    acc->a_v = 0.0;
    acc->a_h = 0.0;
    acc->omega_dot = tau_e / p->I; /* (r_m / cos ζ) F_e / I */
    return TLDR_OK;
}

/* ---- Pushing with variable friction --------------------------------------------------------------------- */

tldr_status tldr_paper_ff_pushing(const tldr_paper_params *p, double zeta, double F_p, double *F_f,
                                  tldr_error *err)
{
    CHECK(check_args("Eq:F_FPushing", p, TLDR_PAPER_PRINTED, zeta, F_p, err));
    *F_f = p->mu_spole * sin(zeta) * F_p;
    return TLDR_OK;
}

tldr_status tldr_paper_fe_with_friction(const tldr_paper_params *p, double zeta, double F_p, double *F_e,
                                        tldr_error *err)
{
    CHECK(check_args("Eq:F_eWithFricitionCoeffcient", p, TLDR_PAPER_PRINTED, zeta, F_p, err));
    *F_e = cos(zeta) * sin(zeta) * F_p * (1.0 - p->mu_spole);
    return TLDR_OK;
}

tldr_status tldr_paper_ff2(const tldr_paper_params *p, double zeta, double F_p, double *F_f2, tldr_error *err)
{
    CHECK(check_args("Eq:F_f2", p, TLDR_PAPER_PRINTED, zeta, F_p, err));
    *F_f2 = p->mu_rs * p->mu_spole * sin(zeta) * F_p;
    return TLDR_OK;
}

tldr_status tldr_paper_u7_a_direct(const tldr_paper_params *p, double zeta, double F_p, double *a,
                                   tldr_error *err)
{
    double F_f, F_f2;
    CHECK(tldr_paper_ff_pushing(p, zeta, F_p, &F_f, err));
    CHECK(tldr_paper_ff2(p, zeta, F_p, &F_f2, err));
    *a = (F_f - F_f2) / p->m;
    return TLDR_OK;
}

tldr_status tldr_paper_u8_tau_fe(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double F_p,
                                 double *tau, tldr_error *err)
{
    CHECK(check_args("(u-8)", p, v, zeta, F_p, err));
    double F_f2, F_e, lever;
    CHECK(tldr_paper_ff2(p, zeta, F_p, &F_f2, err));
    CHECK(tldr_paper_fe_with_friction(p, zeta, F_p, &F_e, err));
    if (v == TLDR_PAPER_PRINTED) {
        lever = cos(zeta) / p->r_m; /* as printed: 1/m, not m (E7) */
    } else {
        CHECK(check_below_horizontal("(u-8)", zeta, err));
        lever = p->r_m / cos(zeta); /* l(ζ) + r_m, as in Eq:tauE */
    }
    *tau = F_f2 * p->r_m + F_e * lever;
    return TLDR_OK;
}

tldr_status tldr_paper_a_by_rotation_pushing(const tldr_paper_params *p, tldr_paper_variant v, double zeta,
                                             double F_p, double *a, tldr_error *err)
{
    double tau_fe;
    CHECK(tldr_paper_u8_tau_fe(p, v, zeta, F_p, &tau_fe, err));
    *a = p->mu_rs * rolling_factor(p, v) * tau_fe / p->I;
    return TLDR_OK;
}

tldr_status tldr_paper_omega_complete(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double F_p,
                                      tldr_paper_accel *acc, tldr_error *err)
{
    double a_rot, a_dir, tau_fe;
    CHECK(tldr_paper_a_by_rotation_pushing(p, v, zeta, F_p, &a_rot, err));
    CHECK(tldr_paper_u7_a_direct(p, zeta, F_p, &a_dir, err));
    CHECK(tldr_paper_u8_tau_fe(p, v, zeta, F_p, &tau_fe, err));
    acc->a_v = 0.0;
    acc->a_h = a_rot + a_dir;
    acc->omega_dot = tau_fe / p->I; /* (u-9) */
    return TLDR_OK;
}

tldr_status tldr_paper_final_without_split(const tldr_paper_params *p, tldr_paper_variant v, double zeta,
                                           double F_p, tldr_paper_accel *acc, tldr_error *err)
{
    CHECK(check_args("Eq:AandOmegaWFinalWithoutSplitVH", p, v, zeta, F_p, err));
    const double s = sin(zeta), c2 = cos(zeta) * cos(zeta);
    const double mr = p->mu_rs, ms = p->mu_spole, r = p->r_m;
    const double pre = s * F_p / p->I; /* sin ζ F_p I⁻¹ */
    if (v == TLDR_PAPER_PRINTED) {
        /* Printed bracket: μ_rs 2π (μ_rs μ_s r² + cos²ζ (1 − μ_s)) + (1 − μ_rs) μ_s / m — the last term inherits the
         * prefactor's I⁻¹ (E8); ω̇ row keeps cos²ζ/r (E7). */
        acc->a_h = pre * (mr * TLDR_TWO_PI * (mr * ms * r * r + c2 * (1.0 - ms)) + (1.0 - mr) * ms / p->m);
        acc->omega_dot = pre * (mr * ms * r + c2 * (1.0 - ms) / r);
    } else {
        CHECK(check_below_horizontal("Eq:AandOmegaWFinalWithoutSplitVH", zeta, err));
        /* τ_fe = r F_s (μ_rs μ_s + 1 − μ_s) (E7), a_rot = μ_rs r ω̇ (E5), direct term × I (E8). */
        const double bracket = mr * ms + 1.0 - ms;
        acc->a_h = pre * (mr * r * r * bracket + p->I * (1.0 - mr) * ms / p->m);
        acc->omega_dot = pre * r * bracket;
    }
    acc->a_v = 0.0;
    return TLDR_OK;
}

tldr_status tldr_paper_a_vertical(const tldr_paper_params *p, double zeta, double F_p, double *a_v,
                                  tldr_error *err)
{
    CHECK(check_args("Eq:Avertial", p, TLDR_PAPER_PRINTED, zeta, F_p, err));
    double x = cos(zeta) * F_p / p->m - p->g;
    *a_v = x > 0.0 ? x : 0.0; /* Θ(x) x */
    return TLDR_OK;
}

tldr_status tldr_paper_final(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double F_p,
                             tldr_paper_accel *acc, tldr_error *err)
{
    double a_v;
    tldr_paper_accel h;
    CHECK(tldr_paper_a_vertical(p, zeta, F_p, &a_v, err));
    CHECK(tldr_paper_final_without_split(p, v, zeta, F_p, &h, err));
    acc->a_v = a_v;
    acc->a_h = h.a_h;
    acc->omega_dot = h.omega_dot;
    return TLDR_OK;
}

/* ---- Leverage ------------------------------------------------------------------------------------------- */

tldr_status tldr_paper_u10_weight_split(const tldr_paper_params *p, double zeta, double *F_r, double *F_n,
                                        tldr_error *err)
{
    CHECK(check_args("(u-10)", p, TLDR_PAPER_PRINTED, zeta, 0.0, err));
    const double F_g = p->m_lever * p->g;
    if (F_r) *F_r = -F_g * cos(zeta);
    if (F_n) *F_n = -F_g * sin(zeta);
    return TLDR_OK;
}

tldr_status tldr_paper_u11_tau_n(const tldr_paper_params *p, double zeta, double *tau, tldr_error *err)
{
    double F_n;
    CHECK(tldr_paper_u10_weight_split(p, zeta, NULL, &F_n, err));
    *tau = p->r_c * F_n;
    return TLDR_OK;
}

tldr_status tldr_paper_u12_radial_split(const tldr_paper_params *p, double zeta, double *F_r1, double *F_r2,
                                        tldr_error *err)
{
    double F_r;
    CHECK(tldr_paper_u10_weight_split(p, zeta, &F_r, NULL, err));
    if (F_r1) *F_r1 = -F_r * cos(zeta);
    if (F_r2) *F_r2 = -F_r * sin(zeta); /* = F_g sin ζ cos ζ */
    return TLDR_OK;
}

tldr_status tldr_paper_tau_fr2(const tldr_paper_params *p, double zeta, double *tau, tldr_error *err)
{
    double F_r2;
    CHECK(tldr_paper_u12_radial_split(p, zeta, NULL, &F_r2, err));
    *tau = p->r_m * p->mu_rs * F_r2;
    return TLDR_OK;
}

tldr_status tldr_paper_u14_leverage_omega_dot(const tldr_paper_params *p, double zeta, double *tau_r,
                                              double *omega_dot, tldr_error *err)
{
    double tau_n, tau_fr2;
    CHECK(tldr_paper_u11_tau_n(p, zeta, &tau_n, err));
    CHECK(tldr_paper_tau_fr2(p, zeta, &tau_fr2, err));
    const double t = tau_n - tau_fr2; /* (u-13) */
    if (tau_r) *tau_r = t;
    if (omega_dot) *omega_dot = t / p->I;
    return TLDR_OK;
}

tldr_status tldr_paper_u15_a_direct(const tldr_paper_params *p, double zeta, double *a, tldr_error *err)
{
    double F_r2;
    CHECK(tldr_paper_u12_radial_split(p, zeta, NULL, &F_r2, err));
    *a = -(F_r2 - p->mu_rs * F_r2) / p->m;
    return TLDR_OK;
}

tldr_status tldr_paper_u16_a_rotation(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double *a,
                                      tldr_error *err)
{
    CHECK(check_args("(u-16)", p, v, zeta, 0.0, err));
    double omega_dot;
    CHECK(tldr_paper_u14_leverage_omega_dot(p, zeta, NULL, &omega_dot, err));
    /* Printed "μ_rs 2π ω" with the ω̇ expression inserted: no radius, units s⁻² (E6). */
    *a = p->mu_rs * (v == TLDR_PAPER_PRINTED ? TLDR_TWO_PI : p->r_m) * omega_dot;
    return TLDR_OK;
}

tldr_status tldr_paper_leverage(const tldr_paper_params *p, tldr_paper_variant v, double zeta,
                                tldr_paper_accel *acc, tldr_error *err)
{
    double a_dir, a_rot, omega_dot;
    CHECK(tldr_paper_u15_a_direct(p, zeta, &a_dir, err));
    CHECK(tldr_paper_u16_a_rotation(p, v, zeta, &a_rot, err));
    CHECK(tldr_paper_u14_leverage_omega_dot(p, zeta, NULL, &omega_dot, err));
    acc->a_v = 0.0;
    acc->a_h = a_dir + a_rot;
    acc->omega_dot = omega_dot;
    return TLDR_OK;
}

tldr_status tldr_paper_leverage_forward(const tldr_paper_params *p, tldr_paper_variant v, double zeta,
                                        int *forward, tldr_error *err)
{
    tldr_paper_accel acc;
    CHECK(tldr_paper_leverage(p, v, zeta, &acc, err));
    *forward = acc.a_h >= 0.0;
    return TLDR_OK;
}

tldr_status tldr_paper_test_positive_a(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double mu,
                                       double *margin, tldr_error *err)
{
    CHECK(check_args("Eq:testPotiveA", p, v, zeta, mu, err));
    if (mu < 0.0) return tldr_error_set(err, TLDR_ERR_INVALID, "Eq:testPotiveA: mu = %g must be >= 0", mu);
    const double c = cos(zeta);
    const double coef = v == TLDR_PAPER_PRINTED ? TLDR_TWO_PI / p->I : p->r_m / p->I;
    *margin = mu * coef * (p->r_c + p->r_m * mu * c) - c * (mu - 1.0) / p->m;
    return TLDR_OK;
}

tldr_status tldr_paper_mu_min_bisect(const tldr_paper_params *p, tldr_paper_variant v, double zeta,
                                     double *mu_min, tldr_error *err)
{
    double f;
    CHECK(tldr_paper_test_positive_a(p, v, zeta, 0.0, &f, err));
    if (f >= 0.0) {
        *mu_min = 0.0;
        return TLDR_OK;
    }
    /* The margin is quadratic in μ, so it may become positive and negative again inside [0, 1]: scan for the first
     * sample where it holds, then bisect the bracketing interval. */
    enum { SCAN = 1024 };
    double lo = 0.0, hi = -1.0;
    for (int i = 1; i <= SCAN; i++) {
        double mu = (double)i / SCAN;
        CHECK(tldr_paper_test_positive_a(p, v, zeta, mu, &f, err));
        if (f >= 0.0) {
            hi = mu;
            break;
        }
        lo = mu;
    }
    if (hi < 0.0)
        return tldr_error_set(err, TLDR_ERR_INFEASIBLE,
                              "Eq:testPotiveA: no mu_rs in [0, 1] gives forward leverage at zeta = %g rad", zeta);
    while (hi - lo > 1e-15) {
        double mid = 0.5 * (lo + hi);
        CHECK(tldr_paper_test_positive_a(p, v, zeta, mid, &f, err));
        if (f >= 0.0) hi = mid;
        else lo = mid;
        if (mid == lo && mid == hi) break;
    }
    *mu_min = hi;
    return TLDR_OK;
}

tldr_status tldr_paper_u18_mu_min_printed(const tldr_paper_params *p, double *mu, tldr_error *err)
{
    CHECK(check_args("(u-18)", p, TLDR_PAPER_PRINTED, 0.0, 0.0, err));
    const double k = TLDR_TWO_PI * p->m / p->I, rc = p->r_c, rm = p->r_m;
    const double rad = ((k * rc) * (k * rc) + 2.0 * k * rc + 4.0 * k * rm + 1.0) / (k * k);
    *mu = (k * (sqrt(rad) + rc) + 1.0) / (2.0 * k * rm);
    return TLDR_OK;
}

tldr_status tldr_paper_mu_min_closed(const tldr_paper_params *p, tldr_paper_variant v, double *mu,
                                     tldr_error *err)
{
    CHECK(check_args("Eq:testPotiveA closed form", p, v, 0.0, 0.0, err));
    const double k = (v == TLDR_PAPER_PRINTED ? TLDR_TWO_PI : p->r_m) * p->m / p->I;
    const double b = k * p->r_c + 1.0, disc = b * b - 4.0 * k * p->r_m;
    if (disc < 0.0)
        return tldr_error_set(err, TLDR_ERR_INFEASIBLE,
                              "Eq:testPotiveA closed form: discriminant %g < 0, no mu_rs satisfies it at zeta = pi",
                              disc);
    *mu = 2.0 / (b + sqrt(disc));
    return TLDR_OK;
}

/* ---- ODE ζ̈ = A sin ζ ------------------------------------------------------------------------------------ */

double tldr_paper_ode_energy(double A, double zeta, double zeta_dot)
{
    return 0.5 * zeta_dot * zeta_dot + A * cos(zeta);
}

static tldr_status check_A(const char *fn, double A, tldr_error *err)
{
    if (!isfinite(A) || A <= 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "%s: A = r_m F_p / I = %g 1/s^2 must be > 0", fn, A);
    return TLDR_OK;
}

tldr_status tldr_paper_ode_separatrix(double A, double zeta, double *zeta_dot, tldr_error *err)
{
    CHECK(check_A("ode_separatrix", A, err));
    if (!isfinite(zeta)) return tldr_error_set(err, TLDR_ERR_INVALID, "ode_separatrix: zeta = %g", zeta);
    *zeta_dot = 2.0 * sqrt(A) * fabs(sin(0.5 * zeta));
    return TLDR_OK;
}

tldr_status tldr_paper_ode_orbit_rate(double A, double H, double zeta, double *zeta_dot, tldr_error *err)
{
    CHECK(check_A("ode_orbit_rate", A, err));
    if (!isfinite(zeta) || !isfinite(H))
        return tldr_error_set(err, TLDR_ERR_INVALID, "ode_orbit_rate: zeta = %g, H = %g", zeta, H);
    const double k2 = 2.0 * (H - A * cos(zeta));
    if (k2 < 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "ode_orbit_rate: orbit H = %g does not reach zeta = %g rad", H,
                              zeta);
    *zeta_dot = sqrt(k2);
    return TLDR_OK;
}

/* Carlson's symmetric integral R_F(x, y, z) by the duplication theorem (Carlson 1995, Numer. Algorithms 10),
 * relative error ~1e-16 after the series correction. Requires x, y, z >= 0 with at most one zero. */
static double carlson_rf(double x, double y, double z)
{
    for (int it = 0; it < 100; it++) {
        const double lambda = sqrt(x) * sqrt(y) + sqrt(y) * sqrt(z) + sqrt(z) * sqrt(x);
        x = 0.25 * (x + lambda);
        y = 0.25 * (y + lambda);
        z = 0.25 * (z + lambda);
        const double mu = (x + y + z) / 3.0;
        const double dx = 1.0 - x / mu, dy = 1.0 - y / mu, dz = 1.0 - z / mu;
        if (fmax(fabs(dx), fmax(fabs(dy), fabs(dz))) < 1e-4) {
            const double e2 = dx * dy - dz * dz, e3 = dx * dy * dz;
            return (1.0 - e2 / 10.0 + e3 / 14.0 + e2 * e2 / 24.0 - 3.0 * e2 * e3 / 44.0) / sqrt(mu);
        }
    }
    return NAN; /* not reached for valid arguments: each step shrinks the spread by 4 */
}

tldr_status tldr_paper_elliptic_f(double phi, double m, double *F, tldr_error *err)
{
    if (!isfinite(phi) || !isfinite(m) || fabs(phi) > HALF_PI)
        return tldr_error_set(err, TLDR_ERR_INVALID, "elliptic_f: phi = %g must be in [-pi/2, pi/2], m = %g", phi, m);
    const double s = sin(phi), c = cos(phi), y = 1.0 - m * s * s;
    if (y <= 0.0)
        return tldr_error_set(err, TLDR_ERR_INVALID, "elliptic_f: 1 - m sin^2(phi) = %g <= 0", y);
    if (s == 0.0) {
        *F = 0.0;
        return TLDR_OK;
    }
    const double rf = carlson_rf(c * c, y, 1.0);
    if (!isfinite(rf)) return tldr_error_set(err, TLDR_ERR_NUMERIC, "elliptic_f: R_F did not converge");
    *F = s * rf;
    return TLDR_OK;
}

/* Time from rest at ζ0 to ζ1 ∈ [ζ0, π] (monotone half of the orbit). */
static tldr_status time_first_half(double A, double zeta0, double zeta1, double *t, tldr_error *err)
{
    const double k = sin(0.5 * zeta0), s = sin(0.5 * zeta1);
    const double m = 1.0 - k * k;
    double sin2 = (s * s - k * k) / (s * s * m);
    if (sin2 < 0.0) sin2 = 0.0; /* round-off at ζ1 = ζ0 */
    if (sin2 > 1.0) sin2 = 1.0; /* round-off at ζ1 = π */
    double F;
    CHECK(tldr_paper_elliptic_f(asin(sqrt(sin2)), m, &F, err));
    *t = F / sqrt(A);
    return TLDR_OK;
}

tldr_status tldr_paper_ode_from_rest(double A, double zeta0, double zeta1, double *zeta_dot, double *t_s,
                                     tldr_error *err)
{
    CHECK(check_A("ode_from_rest", A, err));
    if (!isfinite(zeta0) || zeta0 <= 0.0 || zeta0 >= TLDR_PI)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "ode_from_rest: start zeta0 = %g rad must be in (0, pi) (0 is an equilibrium)", zeta0);
    if (!isfinite(zeta1) || zeta1 < zeta0 || zeta1 > TLDR_TWO_PI - zeta0)
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "ode_from_rest: target zeta1 = %g rad must be in [zeta0, 2 pi - zeta0] = [%g, %g]", zeta1,
                              zeta0, TLDR_TWO_PI - zeta0);
    if (zeta_dot) {
        /* cos ζ0 − cos ζ1 = 2 sin((ζ0+ζ1)/2) sin((ζ1−ζ0)/2), free of cancellation near ζ1 = ζ0 */
        const double d = 2.0 * sin(0.5 * (zeta0 + zeta1)) * sin(0.5 * (zeta1 - zeta0));
        *zeta_dot = sqrt(fmax(0.0, 2.0 * A * d));
    }
    if (t_s) {
        double t;
        if (zeta1 <= TLDR_PI) {
            CHECK(time_first_half(A, zeta0, zeta1, &t, err));
        } else { /* the orbit is symmetric about ζ = π */
            double t_pi, t_mirror;
            CHECK(time_first_half(A, zeta0, TLDR_PI, &t_pi, err));
            CHECK(time_first_half(A, zeta0, TLDR_TWO_PI - zeta1, &t_mirror, err));
            t = 2.0 * t_pi - t_mirror;
        }
        *t_s = t;
    }
    return TLDR_OK;
}
