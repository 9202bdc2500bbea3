/* The paper-faithful equations: pins docs/model.md §5 "Paper-faithful formulas, pinned", the "Paper ODE" bullet and
 * the §3(a)/§3(b) tables; runs the paper's own limiting checks (failing as printed where E7 says so, passing
 * corrected); checks the errata by a change of length unit (a correct formula for ω̇ [rad/s²] cannot depend on
 * whether lengths are in m or cm); and cross-checks the elliptic-integral travel time against RK4. */
#include "model/paper.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/geometry.h"
#include "tap.h"
#include "core/constants.h"


static tldr_error err;

/* A value model.md quotes to a few digits: passes when `got` rounds to the quoted digits (within half a unit of the
 * last quoted digit) AND agrees to 1e-9 relative with `precise`, an independent high-precision evaluation (mpmath,
 * 30 digits) of the same closed form. model.md's 6-digit quotes cannot all be met to 1e-6 relative
 * (e.g. 1.13864 for 1.1386357), so the quote is checked to its own precision and the 1e-9 check carries accuracy. */
static int pin(double got, const char *quoted, double precise, const char *name)
{
    const char *dot = strchr(quoted, '.');
    int dec = dot ? (int)strlen(dot + 1) : 0;
    double q = strtod(quoted, NULL), half = 0.5 * pow(10.0, -dec);
    int ok = isfinite(got) && fabs(got - q) <= half * (1.0 + 1e-9) && fabs(got - precise) <= 1e-9 * fabs(precise);
    return tap_ok(ok, "%s = %.12g (model.md: %s; high-precision %.12g)", name, got, quoted, precise);
}

/* Same physical robot with lengths in centimetres: r, r_c ×100, I ×1e4, g ×100 (forces in kg cm/s² ×100). */
static tldr_paper_params to_cm(tldr_paper_params p)
{
    p.r_m *= 100.0;
    p.r_c *= 100.0;
    p.I *= 1e4;
    p.g *= 100.0;
    return p;
}

/* RK4 on ζ̈ = A sin ζ from rest at z0 until ζ reaches z1; the last step is shortened by secant iteration so the
 * crossing time is located to the integrator's own accuracy. Returns the time, writes ζ̇ and the largest energy
 * drift |H − H0| seen. */
static void rk4_step(double A, double h, double *z, double *zd)
{
    double k1z = *zd, k1v = A * sin(*z);
    double k2z = *zd + 0.5 * h * k1v, k2v = A * sin(*z + 0.5 * h * k1z);
    double k3z = *zd + 0.5 * h * k2v, k3v = A * sin(*z + 0.5 * h * k2z);
    double k4z = *zd + h * k3v, k4v = A * sin(*z + h * k3z);
    *z += h / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
    *zd += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

static double rk4_time(double A, double z0, double z1, double h, double *zd_out, double *drift)
{
    double z = z0, zd = 0.0, t = 0.0, H0 = tldr_paper_ode_energy(A, z0, 0.0);
    *drift = 0.0;
    for (;;) {
        double zn = z, zdn = zd;
        rk4_step(A, h, &zn, &zdn);
        if (zn >= z1) break;
        z = zn;
        zd = zdn;
        t += h;
        *drift = fmax(*drift, fabs(tldr_paper_ode_energy(A, z, zd) - H0));
    }
    double lo = 0.0, hi = h, flo = z - z1, fhi;
    {
        double zn = z, zdn = zd;
        rk4_step(A, hi, &zn, &zdn);
        fhi = zn - z1;
    }
    double hs = hi, zs = z, zds = zd;
    for (int it = 0; it < 60 && hi - lo > 1e-15; it++) {
        hs = hi - fhi * (hi - lo) / (fhi - flo);
        if (hs <= lo || hs >= hi) hs = 0.5 * (lo + hi);
        zs = z;
        zds = zd;
        rk4_step(A, hs, &zs, &zds);
        double f = zs - z1;
        if (f == 0.0) break;
        if (f < 0.0) { lo = hs; flo = f; }
        else { hi = hs; fhi = f; }
    }
    *zd_out = zds;
    return t + hs;
}

/* Bisection for the crossing of the separatrix 2√A sin(ζ/2) (rising) and ζ̇_geo(ζ) (falling) on (0, ζ_max]. */
static double crossing_deg(double A, double ldot, const tldr_geometry *g, double zmax)
{
    double lo = 1e-6, hi = zmax;
    for (int it = 0; it < 200; it++) {
        double mid = 0.5 * (lo + hi), sep = 0.0, geo = 0.0;
        tldr_paper_ode_separatrix(A, mid, &sep, &err);
        tldr_geo_rate_limit(g, mid, ldot, &geo, &err);
        if (sep < geo) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi) * 180.0 / TLDR_PI;
}

static void test_pushing(void)
{
    tldr_paper_params p = tldr_paper_params_default();
    tldr_paper_accel a;
    const double F = 50.0, z = 0.5;

    /* Eq:aDotOmegaNoSlip at F_p = 50 N, ζ = 0.5 */
    tap_ok(tldr_paper_no_slip(&p, TLDR_PAPER_PRINTED, z, F, &a, &err) == TLDR_OK, "Eq:aDotOmegaNoSlip evaluates");
    pin(a.omega_dot, "5.99282", 5.9928192325525375, "Eq:aDotOmegaNoSlip omega_dot [rad/s^2]");
    pin(a.a_h, "15.06160", 15.061597500222940, "Eq:aDotOmegaNoSlip a printed (2 pi r omega_dot) [m/s^2]");
    tldr_paper_no_slip(&p, TLDR_PAPER_CORRECTED, z, F, &a, &err);
    tap_close(a.a_h, p.r_m * a.omega_dot, 1e-14, "Eq:aDotOmegaNoSlip corrected: a = r omega_dot (E5)");
    pin(a.a_h, "2.397128", 2.3971276930210150, "Eq:aDotOmegaNoSlip a corrected [m/s^2]");

    /* Eq:AandOmegaWFinal with μ_rs = μ_sPole = 0.5 */
    p.mu_rs = p.mu_spole = 0.5;
    tap_ok(tldr_paper_final(&p, TLDR_PAPER_PRINTED, z, F, &a, &err) == TLDR_OK, "Eq:AandOmegaWFinal evaluates");
    pin(a.omega_dot, "15.92126", 15.921256812125023, "Eq:AandOmegaWFinal printed omega_dot");
    pin(a.a_h, "20.15706", 20.157061855569183, "Eq:AandOmegaWFinal printed a_h");
    tap_ok(a.a_v == 0.0, "Eq:AandOmegaWFinal a_v = 0 (cos(zeta) F/m = %.3f < g)", cos(z) * F / p.m);
    tldr_paper_final(&p, TLDR_PAPER_CORRECTED, z, F, &a, &err);
    pin(a.omega_dot, "4.49461", 4.4946144244144031, "Eq:AandOmegaWFinal corrected omega_dot");
    pin(a.a_h, "1.13864", 1.1386356541849821, "Eq:AandOmegaWFinal corrected a_h");

    /* The corrected closed form equals the corrected step-by-step chain (u-8), Eq:aByRotationPushing, (u-7) */
    tldr_paper_accel chain, closed;
    tldr_paper_omega_complete(&p, TLDR_PAPER_CORRECTED, z, F, &chain, &err);
    tldr_paper_final_without_split(&p, TLDR_PAPER_CORRECTED, z, F, &closed, &err);
    tap_close(closed.a_h, chain.a_h, 1e-13, "corrected: factored a_h equals Eq:aDotOmegaComplete");
    tap_close(closed.omega_dot, chain.omega_dot, 1e-13, "corrected: factored omega_dot equals Eq:aDotOmegaComplete");
    /* As printed they differ only by E8: the direct term divided by I a second time */
    tldr_paper_omega_complete(&p, TLDR_PAPER_PRINTED, z, F, &chain, &err);
    tldr_paper_final_without_split(&p, TLDR_PAPER_PRINTED, z, F, &closed, &err);
    double direct = (1.0 - p.mu_rs) * p.mu_spole * sin(z) * F / p.m;
    tap_close(closed.a_h - chain.a_h, direct / p.I - direct, 1e-12,
              "printed: factored a_h - Eq:aDotOmegaComplete = direct (1/I - 1) (E8)");
    tap_close(closed.omega_dot, chain.omega_dot, 1e-13, "printed: omega_dot rows agree (E8 is a-row only)");

    /* Paper's check 1: μ_rs = μ_sPole = 1 gives Eq:aDotOmegaNoSlip (both variants) */
    for (int v = 0; v < 2; v++) {
        tldr_paper_accel ns;
        p.mu_rs = p.mu_spole = 1.0;
        tldr_paper_final(&p, (tldr_paper_variant)v, z, F, &a, &err);
        tldr_paper_no_slip(&p, (tldr_paper_variant)v, z, F, &ns, &err);
        tap_close(a.a_h, ns.a_h, 1e-13, "%s: mu = 1 gives Eq:aDotOmegaNoSlip a", v ? "corrected" : "printed");
        tap_close(a.omega_dot, ns.omega_dot, 1e-13, "%s: mu = 1 gives Eq:aDotOmegaNoSlip omega_dot",
                  v ? "corrected" : "printed");
    }
    /* Paper's check 2: μ = 0 gives Eq:aDotOmegaWithSlip — fails as printed (E7), passes corrected */
    {
        tldr_paper_accel ws, pr, co;
        p.mu_rs = p.mu_spole = 0.0;
        tldr_paper_with_slip(&p, z, F, &ws, &err);
        tldr_paper_final(&p, TLDR_PAPER_PRINTED, z, F, &pr, &err);
        tldr_paper_final(&p, TLDR_PAPER_CORRECTED, z, F, &co, &err);
        tap_close(ws.omega_dot, p.r_m * sin(z) * F / p.I, 1e-13, "Eq:aDotOmegaWithSlip omega_dot = r sin F / I");
        tap_ok(ws.a_h == 0.0 && pr.a_h == 0.0 && co.a_h == 0.0, "mu = 0: a = 0 in all three");
        tap_ok(fabs(pr.omega_dot / ws.omega_dot - 1.0) > 0.1,
               "printed mu = 0 does NOT give Eq:aDotOmegaWithSlip: omega_dot %.6f vs %.6f (E7 confirmed)",
               pr.omega_dot, ws.omega_dot);
        tap_close(pr.omega_dot, cos(z) * cos(z) * sin(z) * F / (p.r_m * p.I), 1e-13,
                  "printed mu = 0 omega_dot = cos^2 sin F / (r I) as model.md E7 states");
        tap_close(co.omega_dot, ws.omega_dot, 1e-13, "corrected mu = 0 gives Eq:aDotOmegaWithSlip");
    }
    /* Paper's check 3: ζ = 0 gives vertical motion only */
    {
        p.mu_rs = p.mu_spole = 0.5;
        for (int v = 0; v < 2; v++) {
            tldr_paper_final(&p, (tldr_paper_variant)v, 0.0, 400.0, &a, &err);
            tap_ok(a.a_h == 0.0 && a.omega_dot == 0.0 && fabs(a.a_v - (400.0 / 25.0 - 9.81)) < 1e-12,
                   "%s: zeta = 0, F = 400 N: only a_v = %.4f m/s^2", v ? "corrected" : "printed", a.a_v);
        }
    }
    /* Eq:Avertial is the ramp max(cos ζ F/m − g, 0) */
    {
        double av = -1.0;
        tldr_paper_a_vertical(&p, 0.0, 245.25, &av, &err);
        tap_ok(fabs(av) < 1e-12, "Eq:Avertial zero at F = m g");
        tldr_paper_a_vertical(&p, TLDR_PI / 3.0, 600.0, &av, &err);
        tap_close(av, 0.5 * 600.0 / 25.0 - 9.81, 1e-13, "Eq:Avertial at 60 deg, 600 N");
    }
    /* Intermediate equations agree with the text */
    {
        double Fn = 0, Fr = 0, Fs = 0, Fe = 0, tau = 0;
        tldr_paper_u1_obstacle_split(z, F, &Fn, &Fr, &err);
        tldr_paper_fp_split_up(z, F, &Fr, &Fs, &err);
        tap_close(Fn, Fs, 1e-15, "(u-1) F_n (E1 reading) equals Eq:F_pSplitUp F_s = F sin");
        tldr_paper_u5_lever_force(z, F, &Fe, &err);
        tldr_paper_tau_e(&p, z, Fe, &tau, &err);
        tap_close(tau, p.r_m * sin(z) * F, 1e-14, "Eq:tauE with Eq:lWithZeta: (l + r) cos sin F = r sin F");
    }
}

/* Errata E5–E7 by a change of length unit: ω̇ [rad/s²] is unit-free, a [m/s²] must scale by 100. */
static void test_units(void)
{
    tldr_paper_params p = tldr_paper_params_default();
    p.mu_rs = p.mu_spole = 0.5;
    tldr_paper_params q = to_cm(p);
    const double z = 0.5, F = 50.0, Fcm = 50.0 * 100.0;
    tldr_paper_accel am, ac;
    tldr_paper_final(&p, TLDR_PAPER_CORRECTED, z, F, &am, &err);
    tldr_paper_final(&q, TLDR_PAPER_CORRECTED, z, Fcm, &ac, &err);
    tap_close(ac.omega_dot, am.omega_dot, 1e-12, "corrected omega_dot is the same in m and cm");
    tap_close(ac.a_h, 100.0 * am.a_h, 1e-12, "corrected a_h scales 100x from m/s^2 to cm/s^2");
    tldr_paper_final(&p, TLDR_PAPER_PRINTED, z, F, &am, &err);
    tldr_paper_final(&q, TLDR_PAPER_PRINTED, z, Fcm, &ac, &err);
    tap_ok(fabs(ac.omega_dot / am.omega_dot - 1.0) > 1e-3,
           "printed omega_dot depends on the length unit (%.5g in m vs %.5g in cm): E7 dimensional error",
           am.omega_dot, ac.omega_dot);
    tap_ok(fabs(ac.a_h / (100.0 * am.a_h) - 1.0) > 1e-3,
           "printed a_h does not scale like an acceleration (E7, E8)");
    /* E5 is kinematic, not dimensional: the printed no-slip a scales correctly but is 2π times r ω̇ */
    tldr_paper_no_slip(&p, TLDR_PAPER_PRINTED, z, F, &am, &err);
    tldr_paper_no_slip(&q, TLDR_PAPER_PRINTED, z, Fcm, &ac, &err);
    tap_close(ac.a_h, 100.0 * am.a_h, 1e-12, "printed no-slip a is dimensionally fine (E5 is kinematic)");
    tap_close(am.a_h / (p.r_m * am.omega_dot), 2.0 * TLDR_PI, 1e-14, "printed no-slip a / (r omega_dot) = 2 pi (E5)");
    /* E6: the printed leverage a_h does not scale like an acceleration; the corrected one does */
    for (int v = 0; v < 2; v++) {
        tldr_paper_leverage(&p, (tldr_paper_variant)v, 1.2 * TLDR_PI, &am, &err);
        tldr_paper_leverage(&q, (tldr_paper_variant)v, 1.2 * TLDR_PI, &ac, &err);
        double ratio = ac.a_h / (100.0 * am.a_h);
        if (v == TLDR_PAPER_CORRECTED) tap_close(ratio, 1.0, 1e-12, "corrected leverage a_h scales like m/s^2");
        else tap_ok(fabs(ratio - 1.0) > 1e-3, "printed leverage a_h is unit-dependent (ratio %.4g, E6)", ratio);
        tap_close(ac.omega_dot, am.omega_dot, 1e-12, "%s leverage omega_dot unit-free",
                  v ? "corrected" : "printed");
    }
}

static void test_leverage(void)
{
    tldr_paper_params p = tldr_paper_params_default();
    tldr_paper_accel a;
    double mu = 0.0;

    tap_ok(tldr_paper_leverage(&p, TLDR_PAPER_PRINTED, 1.5 * TLDR_PI, &a, &err) == TLDR_OK, "leverage evaluates");
    pin(a.omega_dot, "0.551813", 0.5518125, "Eq:AandOmegaWFinalLeverage omega_dot at 3pi/2 [rad/s^2]");
    tap_ok(a.a_v == 0.0, "leverage a_v = 0");
    /* ω̇ > 0 on (π, 2π) for every μ_rs in [0, 1] (the paper's torque claim, E13 reading) */
    int all_pos = 1;
    for (int im = 0; im <= 10; im++)
        for (int iz = 1; iz < 100; iz++) {
            p.mu_rs = im / 10.0;
            tldr_paper_leverage(&p, TLDR_PAPER_PRINTED, TLDR_PI + TLDR_PI * iz / 100.0, &a, &err);
            if (!(a.omega_dot > 0.0)) all_pos = 0;
        }
    tap_ok(all_pos, "leverage omega_dot > 0 on (pi, 2pi) for mu_rs in [0, 1]");
    /* (u-15): the direct term and the radial split */
    {
        double F_r2 = 0.0, ad = 0.0;
        p.mu_rs = 0.3;
        tldr_paper_u12_radial_split(&p, 4.0, NULL, &F_r2, &err);
        tap_close(F_r2, p.m_lever * p.g * sin(4.0) * cos(4.0), 1e-14, "(u-12) F_r2 = F_g sin cos");
        tldr_paper_u15_a_direct(&p, 4.0, &ad, &err);
        tap_close(ad, sin(4.0) * cos(4.0) * p.g * (p.mu_rs - 1.0) * p.m_lever / p.m, 1e-14, "(u-15) a_h,direct");
    }

    /* Eq:testPotiveA at ζ = π: bisection, the correct root, the printed closed form, the corrected version */
    p = tldr_paper_params_default();
    tap_ok(tldr_paper_mu_min_bisect(&p, TLDR_PAPER_PRINTED, TLDR_PI, &mu, &err) == TLDR_OK, "bisection succeeds");
    pin(mu, "0.0112466", 0.011246615352606868, "mu_min by bisection on Eq:testPotiveA (SI)");
    double mu_c = 0.0;
    tldr_paper_mu_min_closed(&p, TLDR_PAPER_PRINTED, &mu_c, &err);
    tap_close(mu_c, mu, 1e-12, "correct closed-form root equals bisection");
    tldr_paper_u18_mu_min_printed(&p, &mu, &err);
    pin(mu, "2.286601", 2.2866013151005348, "(u-18) printed closed form (E14)");
    tap_ok(mu > 1.0, "(u-18) printed value %.4f > 1 cannot be a minimum friction", mu);
    {
        /* the printed form with −√ instead of +√ (model.md §3a: −0.011137) */
        double k = 2.0 * TLDR_PI * p.m / p.I;
        double rad = ((k * p.r_c) * (k * p.r_c) + 2 * k * p.r_c + 4 * k * p.r_m + 1) / (k * k);
        tap_close((k * (-sqrt(rad) + p.r_c) + 1.0) / (2.0 * k * p.r_m), -0.011137, 1e-4,
                  "(u-18) with -sqrt gives a negative number (model.md quotes 5 digits)");
    }
    tldr_paper_mu_min_bisect(&p, TLDR_PAPER_CORRECTED, TLDR_PI, &mu, &err);
    pin(mu, "0.160687", 0.16068689778049822, "mu_min dimensionally corrected (bisection)");
    tldr_paper_mu_min_closed(&p, TLDR_PAPER_CORRECTED, &mu_c, &err);
    pin(mu_c, "0.160687", 0.16068689778049822, "mu_min dimensionally corrected (closed form)");
    /* unit dependence of the printed inequality (E6) */
    tldr_paper_params q = to_cm(p);
    tldr_paper_mu_min_bisect(&q, TLDR_PAPER_PRINTED, TLDR_PI, &mu, &err);
    pin(mu, "0.607968", 0.60796754739475994, "printed mu_min with lengths in cm (E6 unit dependence)");
    tldr_paper_mu_min_bisect(&q, TLDR_PAPER_CORRECTED, TLDR_PI, &mu, &err);
    pin(mu, "0.160687", 0.16068689778049822, "corrected mu_min identical in cm");
    /* with the lever point mass included in I */
    q = p;
    q.I += p.m_lever * p.r_c * p.r_c;
    tldr_paper_mu_min_bisect(&q, TLDR_PAPER_PRINTED, TLDR_PI, &mu, &err);
    pin(mu, "0.011812", 0.011812200462658259, "printed mu_min with I + m_lever r_c^2");
    tldr_paper_mu_min_bisect(&q, TLDR_PAPER_CORRECTED, TLDR_PI, &mu, &err);
    pin(mu, "0.167945", 0.16794516568782341, "corrected mu_min with I + m_lever r_c^2");
    /* m_lever cancels out of Eq:testPotiveA */
    q = p;
    q.m_lever = 7.0;
    tldr_paper_mu_min_bisect(&q, TLDR_PAPER_PRINTED, TLDR_PI, &mu, &err);
    pin(mu, "0.0112466", 0.011246615352606868, "mu_min independent of m_lever");
    /* ζ = π is the worst case on (π, 2π) for both variants; for ζ ∈ [3π/2, 2π) μ = 0 suffices */
    for (int v = 0; v < 2; v++) {
        double at_pi = 0.0, worst = 0.0;
        tldr_paper_mu_min_bisect(&p, (tldr_paper_variant)v, TLDR_PI, &at_pi, &err);
        int zero_ok = 1;
        for (int i = 1; i < 2000; i++) {
            double z = TLDR_PI + TLDR_PI * i / 2000.0;
            tldr_paper_mu_min_bisect(&p, (tldr_paper_variant)v, z, &mu, &err);
            worst = fmax(worst, mu);
            if (z > 1.5 * TLDR_PI + 1e-9 && mu != 0.0) zero_ok = 0; /* cos(3π/2) rounds to −1.8e-16 */
        }
        tap_ok(worst <= at_pi, "%s: sup of mu_min over (pi, 2pi) = %.7f <= value at pi %.7f",
               v ? "corrected" : "printed", worst, at_pi);
        tap_ok(zero_ok, "%s: mu_rs = 0 suffices on [3pi/2, 2pi) (eq:y0PositiveTranslatioLeverage)",
               v ? "corrected" : "printed");
    }
    /* (u-17): μ_rs = 1 always passes; eq:y0PositiveTranslatioLeverage: μ = 0 fails on (π, 3π/2) */
    {
        int u17 = 1, y0 = 1;
        for (int i = 1; i < 1000; i++) {
            double z = TLDR_PI + TLDR_PI * i / 1000.0, m1 = 0.0, m0 = 0.0;
            tldr_paper_test_positive_a(&p, TLDR_PAPER_PRINTED, z, 1.0, &m1, &err);
            tldr_paper_test_positive_a(&p, TLDR_PAPER_PRINTED, z, 0.0, &m0, &err);
            if (m1 < 0.0) u17 = 0;
            if ((m0 >= 0.0) != (cos(z) >= 0.0)) y0 = 0;
        }
        tap_ok(u17, "(u-17) mu_rs = 1 satisfies Eq:testPotiveA on (pi, 2pi)");
        tap_ok(y0, "mu_rs = 0 satisfies Eq:testPotiveA exactly where cos(zeta) >= 0");
        int fw = -1;
        tldr_paper_params z0 = p;
        z0.mu_rs = 0.0;
        tldr_paper_leverage_forward(&z0, TLDR_PAPER_PRINTED, 1.2 * TLDR_PI, &fw, &err);
        tap_ok(fw == 0, "Eq:evaluatePositiveALeverage: mu_rs = 0 at 1.2 pi rolls backward");
    }
}

static void test_ode(void)
{
    const double z0 = 0.1;
    const tldr_geometry g = tldr_geometry_flat(0.4, 0.1);
    double zmax = 0.0, zd = 0.0, t = 0.0;
    tldr_geo_reach(&g, &zmax, &err);

    const double As[2] = {0.15, 10.0};
    const char *zd_q[2] = {"0.241870", "1.974863"}, *t_q[2] = {"6.607273", "0.809222"};
    const double zd_hp[2] = {0.24187031563093419, 1.9748628574056770};
    const double t_hp[2] = {6.6072727787798014, 0.80922234496958151};
    for (int i = 0; i < 2; i++) {
        double A = As[i];
        tap_ok(tldr_paper_ode_from_rest(A, z0, zmax, &zd, &t, &err) == TLDR_OK, "A = %g: from rest evaluates", A);
        pin(zd, zd_q[i], zd_hp[i], As[i] > 1 ? "A = 10: zeta_dot at zeta_max from rest at 0.1 rad [rad/s]"
                                             : "A = 0.15: zeta_dot at zeta_max from rest at 0.1 rad [rad/s]");
        pin(t, t_q[i], t_hp[i], As[i] > 1 ? "A = 10: time to zeta_max [s] (elliptic F)"
                                          : "A = 0.15: time to zeta_max [s] (elliptic F)");
        double zd_rk = 0.0, drift = 0.0;
        double t_rk = rk4_time(A, z0, zmax, 1e-3 / sqrt(A), &zd_rk, &drift);
        tap_close(t_rk, t, 1e-9, "A = %g: RK4 time agrees with the elliptic formula", A);
        tap_close(zd_rk, zd, 1e-9, "A = %g: RK4 zeta_dot agrees", A);
        tap_ok(drift < 1e-12 * A, "A = %g: H = zeta_dot^2/2 + A cos(zeta) conserved by RK4 (drift %.2e)", A, drift);
        /* energy: the from-rest rate lies on the orbit H = A cos ζ0 */
        double zo = 0.0;
        tldr_paper_ode_orbit_rate(A, A * cos(z0), zmax, &zo, &err);
        tap_close(zo, zd, 1e-12, "A = %g: orbit rate at H = A cos(zeta0) equals from-rest rate", A);
        /* beyond π: the symmetric formula against RK4 */
        double z1 = 4.5, zd1 = 0.0, t1 = 0.0;
        tldr_paper_ode_from_rest(A, z0, z1, &zd1, &t1, &err);
        t_rk = rk4_time(A, z0, z1, 1e-3 / sqrt(A), &zd_rk, &drift);
        tap_close(t1, t_rk, 1e-9, "A = %g: time to 4.5 rad (past pi) agrees with RK4", A);
    }
    /* time scales with 1/√A */
    double ta = 0.0, tb = 0.0;
    tldr_paper_ode_from_rest(10.0, z0, zmax, NULL, &ta, &err);
    tldr_paper_ode_from_rest(0.15, z0, zmax, NULL, &tb, &err);
    tap_close(ta * sqrt(10.0), tb * sqrt(0.15), 1e-13, "time x sqrt(A) is the same for A = 10 and 0.15");

    /* §3(b) separatrix table */
    const double sep_z[3] = {zmax, TLDR_PI / 2.0, TLDR_PI};
    const char *sep10_q[3] = {"2.000000", "4.472136", "6.324555"}, *sep015_q[3] = {"0.244949", "0.547723", "0.774597"};
    const double sep10[3] = {2.0, 4.4721359549995794, 6.3245553203367587};      /* 2√10 √0.1, √20, 2√10 */
    const double sep015[3] = {0.24494897427831781, 0.54772255750516612, 0.77459666924148338}; /* √0.06, √0.3, √0.6 */
    for (int i = 0; i < 3; i++) {
        tldr_paper_ode_separatrix(10.0, sep_z[i], &zd, &err);
        pin(zd, sep10_q[i], sep10[i], "separatrix A = 10");
        tldr_paper_ode_separatrix(0.15, sep_z[i], &zd, &err);
        pin(zd, sep015_q[i], sep015[i], "separatrix A = 0.15");
        double H = tldr_paper_ode_energy(10.0, sep_z[i], sep10[i]);
        tap_close(H, 10.0, 1e-6, "separatrix has H = A at zeta = %.4f", sep_z[i]);
    }
    /* Separatrix in time: ζ(t) = 4 arctan(tan(ζ0/4) e^{√A t}) satisfies the ODE */
    {
        double A = 0.15, tt = 3.0, h = 1e-4;
        double zf = 4 * atan(tan(0.025) * exp(sqrt(A) * tt));
        double zp = 4 * atan(tan(0.025) * exp(sqrt(A) * (tt + h))), zm = 4 * atan(tan(0.025) * exp(sqrt(A) * (tt - h)));
        tap_close((zp - 2 * zf + zm) / (h * h), A * sin(zf), 1e-6, "separatrix zeta(t) formula solves the ODE");
    }

    /* §3(b) crossings of the separatrix with the geometric limit (model.md quotes 3 digits) */
    pin(crossing_deg(0.15, 0.02, &g, zmax), "19.6", 19.629539924815946, "A = 0.15, l_dot = 0.02: crossing [deg]");
    pin(crossing_deg(0.15, 0.05, &g, zmax), "29.2", 29.199190355942118, "A = 0.15, l_dot = 0.05: crossing [deg]");
    pin(crossing_deg(10.0, 0.1, &g, zmax), "15.6", 15.634865499334323, "A = 10, l_dot = 0.1: crossing [deg]");
    pin(crossing_deg(10.0, 0.5, &g, zmax), "31.7", 31.661245909369171, "A = 10, l_dot = 0.5: crossing [deg]");
    {
        /* l̇ above which the geometric curve stays above the separatrix up to ζ_max */
        double sep = 0.0, geo1 = 0.0;
        tldr_paper_ode_separatrix(0.15, zmax, &sep, &err);
        tldr_geo_rate_limit(&g, zmax, 1.0, &geo1, &err);
        pin(sep / geo1, "0.0919", 0.091855865354369179, "A = 0.15: stroke binds for l_dot >= this [m/s]");
        tldr_paper_ode_separatrix(10.0, zmax, &sep, &err);
        tap_close(sep / geo1, 0.75, 1e-12, "A = 10: stroke binds for l_dot >= 0.75 m/s");
    }

    /* elliptic F against closed forms */
    double F = 0.0;
    tldr_paper_elliptic_f(0.7, 0.0, &F, &err);
    tap_close(F, 0.7, 1e-15, "F(phi | 0) = phi");
    tldr_paper_elliptic_f(1.2, 1.0, &F, &err);
    tap_close(F, log(tan(TLDR_PI / 4 + 0.6)), 1e-14, "F(phi | 1) = ln tan(pi/4 + phi/2)");
    tldr_paper_elliptic_f(TLDR_PI / 2, 0.5, &F, &err);
    tap_close(F, 1.854074677301372, 1e-14, "K(m = 1/2) = 1.854074677301372");
}

static void test_domain(void)
{
    tldr_paper_params p = tldr_paper_params_default();
    tldr_paper_accel a;
    double x = 0.0;
    tap_ok(tldr_paper_with_slip(&p, TLDR_PI / 2.0, 50.0, &a, &err) == TLDR_ERR_INVALID, "with slip at pi/2 rejected: %s",
           err.msg);
    tap_ok(tldr_paper_final(&p, TLDR_PAPER_CORRECTED, 2.0, 50.0, &a, &err) == TLDR_ERR_INVALID,
           "corrected final beyond pi/2 rejected: %s", err.msg);
    tldr_paper_params bad = p;
    bad.I = 0.0;
    tap_ok(tldr_paper_no_slip(&bad, TLDR_PAPER_PRINTED, 0.5, 50.0, &a, &err) == TLDR_ERR_INVALID &&
               strstr(err.msg, "Eq:aDotOmegaNoSlip"),
           "I = 0 rejected, naming the equation: %s", err.msg);
    tap_ok(tldr_paper_no_slip(&p, (tldr_paper_variant)7, 0.5, 50.0, &a, &err) == TLDR_ERR_INVALID,
           "unknown variant rejected");
    tap_ok(tldr_paper_final(&p, TLDR_PAPER_PRINTED, NAN, 50.0, &a, &err) == TLDR_ERR_INVALID, "NaN angle rejected");
    tap_ok(tldr_paper_ode_from_rest(0.15, 0.0, 0.5, &x, NULL, &err) == TLDR_ERR_INVALID,
           "from rest at the equilibrium zeta0 = 0 rejected: %s", err.msg);
    tap_ok(tldr_paper_ode_from_rest(-1.0, 0.1, 0.5, &x, NULL, &err) == TLDR_ERR_INVALID, "A < 0 rejected");
    tap_ok(tldr_paper_ode_from_rest(0.15, 0.1, 6.5, &x, NULL, &err) == TLDR_ERR_INVALID,
           "target past the turning point rejected");
    tap_ok(tldr_paper_ode_orbit_rate(1.0, -2.0, 0.0, &x, &err) == TLDR_ERR_INVALID, "orbit that misses zeta rejected");
    bad = p;
    bad.r_c = 0.0;
    bad.m = 1e6;
    tap_ok(tldr_paper_mu_min_bisect(&bad, TLDR_PAPER_CORRECTED, TLDR_PI, &x, &err) == TLDR_ERR_INFEASIBLE,
           "r_c = 0: no forward leverage for any mu in [0, 1] (infeasible): %s", err.msg);
}

int main(void)
{
    test_pushing();
    test_units();
    test_leverage();
    test_ode();
    test_domain();
    return tap_done();
}
