/* The paper's numeric claims against its printed and corrected formulas (report/paper.h).
 * Every number printed here is computed by src/model/paper.c or src/model/geometry.c at run time. */
#include "report/paper.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/consistent.h"
#include "model/geometry.h"
#include "model/paper.h"
#include "core/constants.h"


static void row(FILE *out, const char *q, const char *paper, const char *printed, const char *corrected,
                const char *note)
{
    if (out) fprintf(out, "%-55s %-8s %-11s %-11s %s\n", q, paper, printed, corrected, note);
}

static void section(FILE *out, const char *title)
{
    if (out) fprintf(out, "\n%s\n", title);
}

/* Formats v with 7 significant digits into one of a few rotating buffers owned by the caller. */
typedef struct numbuf {
    char s[4][32];
    int next;
} numbuf;

static const char *num(numbuf *nb, double v)
{
    char *s = nb->s[nb->next++ % 4];
    snprintf(s, 32, "%.7g", v);
    return s;
}

static const char *holds(int ok) { return ok ? "holds" : "FAILS"; }

static int same(double a, double b) { return fabs(a - b) <= 1e-12 * fmax(1.0, fabs(b)); }

#define TRY(call)                               \
    do {                                        \
        tldr_status st_ = (call);               \
        if (st_ != TLDR_OK) return st_;         \
    } while (0)

/* Pushing at F_p = 50 N, ζ = 0.5 rad, and the paper's three limiting checks of Eq:AandOmegaWFinal. */
static tldr_status pushing_rows(FILE *out, tldr_error *err)
{
    tldr_paper_params p = tldr_paper_params_default();
    const double F = 50.0, z = 0.5;
    numbuf nb = {{{0}}, 0};
    char note[200];
    tldr_paper_accel pr, co;
    section(out, "Pushing (F_p = 50 N, zeta = 0.5 rad; r_m = 0.4 m, m = 25 kg, I = 2/5 m r_m^2 = 1.6 kg m^2)");
    TRY(tldr_paper_no_slip(&p, TLDR_PAPER_PRINTED, z, F, &pr, err));
    TRY(tldr_paper_no_slip(&p, TLDR_PAPER_CORRECTED, z, F, &co, err));
    /* E4: the friction is a reaction; about the contact point the inertia is I + m r². */
    snprintf(note, sizeof note, "Eq:aDotOmegaNoSlip; E4: about the contact, I + m r^2 gives %.6g",
             p.r_m * sin(z) * F / (p.I + p.m * p.r_m * p.r_m));
    row(out, "no slip: omega_dot [rad/s^2]", "-", num(&nb, pr.omega_dot), num(&nb, co.omega_dot), note);
    row(out, "no slip: a [m/s^2]", "-", num(&nb, pr.a_h), num(&nb, co.a_h), "E5: 2 pi r_m omega_dot -> r_m omega_dot");

    p.mu_rs = p.mu_spole = 0.5;
    TRY(tldr_paper_final(&p, TLDR_PAPER_PRINTED, z, F, &pr, err));
    TRY(tldr_paper_final(&p, TLDR_PAPER_CORRECTED, z, F, &co, err));
    row(out, "mu_rs = mu_sPole = 0.5: omega_dot [rad/s^2]", "-", num(&nb, pr.omega_dot), num(&nb, co.omega_dot),
        "Eq:AandOmegaWFinal; E7 lever cos/r_m -> r_m/cos");
    row(out, "mu_rs = mu_sPole = 0.5: a_h [m/s^2]", "-", num(&nb, pr.a_h), num(&nb, co.a_h),
        "Eq:AandOmegaWFinal; E5, E7, E8 (extra 1/I on direct term)");
    row(out, "mu_rs = mu_sPole = 0.5: a_v [m/s^2]", "-", num(&nb, pr.a_v), num(&nb, co.a_v),
        "Eq:Avertial ramp; F cos(zeta)/m < g");

    /* The paper's limiting checks */
    int ok[2][3];
    double w_print_mu0 = 0.0, w_slip = 0.0;
    for (int v = 0; v < 2; v++) {
        tldr_paper_accel f, ref;
        p.mu_rs = p.mu_spole = 1.0;
        TRY(tldr_paper_final(&p, (tldr_paper_variant)v, z, F, &f, err));
        TRY(tldr_paper_no_slip(&p, (tldr_paper_variant)v, z, F, &ref, err));
        ok[v][0] = same(f.a_h, ref.a_h) && same(f.omega_dot, ref.omega_dot);
        p.mu_rs = p.mu_spole = 0.0;
        TRY(tldr_paper_final(&p, (tldr_paper_variant)v, z, F, &f, err));
        TRY(tldr_paper_with_slip(&p, z, F, &ref, err));
        ok[v][1] = same(f.a_h, ref.a_h) && same(f.omega_dot, ref.omega_dot);
        if (v == TLDR_PAPER_PRINTED) w_print_mu0 = f.omega_dot;
        w_slip = ref.omega_dot;
        p.mu_rs = p.mu_spole = 0.5;
        TRY(tldr_paper_final(&p, (tldr_paper_variant)v, 0.0, 400.0, &f, err));
        ok[v][2] = f.a_h == 0.0 && f.omega_dot == 0.0 && f.a_v > 0.0;
    }
    row(out, "check: mu = 1 gives Eq:aDotOmegaNoSlip", "holds", holds(ok[0][0]), holds(ok[1][0]), "");
    snprintf(note, sizeof note, "E7: printed omega_dot %.6g vs %.6g rad/s^2", w_print_mu0, w_slip);
    row(out, "check: mu = 0 gives Eq:aDotOmegaWithSlip", "holds", holds(ok[0][1]), holds(ok[1][1]), note);
    row(out, "check: zeta = 0 gives vertical motion only", "holds", holds(ok[0][2]), holds(ok[1][2]),
        "tested at F_p = 400 N");
    {
        tldr_paper_accel ws;
        p = tldr_paper_params_default();
        TRY(tldr_paper_with_slip(&p, z, F, &ws, err));
        snprintf(note, sizeof note, "Eq:aDotOmegaWithSlip; E9: rod force balance gives /cos^2 = %.6g",
                 ws.omega_dot / (cos(z) * cos(z)));
        row(out, "frictionless tip: omega_dot [rad/s^2]", "-", num(&nb, ws.omega_dot), num(&nb, ws.omega_dot), note);
        snprintf(note, sizeof note, "E18: F_p = A I / r_m; rolling inertia gives A_c = %.4g 1/s^2",
                 0.15 * p.I / p.r_m * p.r_m / (p.I + p.m * p.r_m * p.r_m));
        row(out, "prototype A = r_m F_p / I = 0.15 1/s^2: F_p [N]", "-", num(&nb, 0.15 * p.I / p.r_m), "-", note);
    }
    return TLDR_OK;
}

/* Leverage with m_lever = 0.1 kg at r_c = 0.9 m. */
static tldr_status leverage_rows(FILE *out, tldr_error *err)
{
    const tldr_paper_params p = tldr_paper_params_default();
    numbuf nb = {{{0}}, 0};
    char note[200];
    double a = 0.0, b = 0.0;
    section(out, "Leverage (m_lever = 0.1 kg at r_c = 0.9 m, m_robot = 25 kg, I = 1.6 kg m^2)");
    tldr_paper_accel pr, co;
    TRY(tldr_paper_leverage(&p, TLDR_PAPER_PRINTED, 1.5 * TLDR_PI, &pr, err));
    TRY(tldr_paper_leverage(&p, TLDR_PAPER_CORRECTED, 1.5 * TLDR_PI, &co, err));
    row(out, "omega_dot at zeta = 3pi/2 [rad/s^2]", "-", num(&nb, pr.omega_dot), num(&nb, co.omega_dot),
        "Eq:AandOmegaWFinalLeverage");

    TRY(tldr_paper_u18_mu_min_printed(&p, &a, err));
    row(out, "min mu_rs, closed form (u-18) as printed", "0.012", num(&nb, a), "-",
        "E14: larger root of a different quadratic, > 1");
    TRY(tldr_paper_mu_min_bisect(&p, TLDR_PAPER_PRINTED, TLDR_PI, &a, err));
    TRY(tldr_paper_mu_min_bisect(&p, TLDR_PAPER_CORRECTED, TLDR_PI, &b, err));
    row(out, "min mu_rs, Eq:testPotiveA at zeta = pi", "0.012", num(&nb, a), num(&nb, b),
        "bisection; 0.012 only by rounding up; corrected = E6");
    {
        tldr_paper_params q = p;
        double c1 = 0.0, c2 = 0.0;
        TRY(tldr_paper_mu_min_closed(&p, TLDR_PAPER_PRINTED, &c1, err));
        TRY(tldr_paper_mu_min_closed(&p, TLDR_PAPER_CORRECTED, &c2, err));
        row(out, "min mu_rs, correct smaller root at zeta = pi", "-", num(&nb, c1), num(&nb, c2),
            "closed form, agrees with bisection");
        q.r_m *= 100.0; /* lengths in cm: a unit-free inequality must not notice */
        q.r_c *= 100.0;
        q.I *= 1e4;
        q.g *= 100.0;
        TRY(tldr_paper_mu_min_bisect(&q, TLDR_PAPER_PRINTED, TLDR_PI, &c1, err));
        TRY(tldr_paper_mu_min_bisect(&q, TLDR_PAPER_CORRECTED, TLDR_PI, &c2, err));
        row(out, "min mu_rs, same with lengths in cm", "-", num(&nb, c1), num(&nb, c2),
            "E6: printed inequality is unit-dependent");
        q = p;
        q.I += p.m_lever * p.r_c * p.r_c;
        TRY(tldr_paper_mu_min_bisect(&q, TLDR_PAPER_PRINTED, TLDR_PI, &c1, err));
        TRY(tldr_paper_mu_min_bisect(&q, TLDR_PAPER_CORRECTED, TLDR_PI, &c2, err));
        row(out, "min mu_rs with I + m_lever r_c^2", "-", num(&nb, c1), num(&nb, c2),
            "printed rounds to 0.012");
    }
    /* worst case over (π, 2π) and the two special cases of the text */
    double worst_z[2] = {0, 0}, worst_mu[2] = {-1, -1};
    int mu1_ok[2] = {1, 1}, mu0_ok[2] = {1, 1};
    const int N = 2000;
    for (int v = 0; v < 2; v++)
        for (int i = 1; i < N; i++) {
            double z = TLDR_PI + TLDR_PI * i / N, mu = 0.0, m1 = 0.0, m0 = 0.0;
            TRY(tldr_paper_mu_min_bisect(&p, (tldr_paper_variant)v, z, &mu, err));
            if (mu > worst_mu[v]) {
                worst_mu[v] = mu;
                worst_z[v] = z;
            }
            TRY(tldr_paper_test_positive_a(&p, (tldr_paper_variant)v, z, 1.0, &m1, err));
            TRY(tldr_paper_test_positive_a(&p, (tldr_paper_variant)v, z, 0.0, &m0, err));
            if (m1 < 0.0) mu1_ok[v] = 0;
            /* skip ζ = 3π/2 itself, where cos ζ is round-off (−1.8e-16) and the margin's sign is noise */
            if (fabs(cos(z)) > 1e-9 && (m0 >= 0.0) != (cos(z) > 0.0)) mu0_ok[v] = 0;
        }
    char wz[2][32];
    for (int v = 0; v < 2; v++) snprintf(wz[v], sizeof wz[v], "pi+%.2g", worst_z[v] - TLDR_PI);
    snprintf(note, sizeof note, "grid of %d angles; sup %.7g / %.7g at the first grid point", N - 1, worst_mu[0],
             worst_mu[1]);
    row(out, "worst-case zeta on (pi, 2pi) for min mu_rs", "pi", wz[0], wz[1], note);
    row(out, "mu_rs = 1: leverage always rolls forward", "holds", holds(mu1_ok[0]), holds(mu1_ok[1]), "(u-17)");
    row(out, "mu_rs = 0: forward only for zeta >= 3pi/2", "holds", holds(mu0_ok[0]), holds(mu0_ok[1]),
        "eq:y0PositiveTranslatioLeverage");
    /* the same question in the consistent rigid-body model: Coulomb friction needed by a leverage roll from rest */
    double mu_c = NAN, zeta_c = NAN;
    TRY(tldr_consistent_leverage_onset_friction(0.4, 25.0, 1.6, 9.81, 0.1, 0.9, 1e-3, &mu_c, &zeta_c, err));
    snprintf(note, sizeof note, "consistent model: max |T_s|/N_s rolling from rest, reached at zeta = %.4f rad", zeta_c);
    row(out, "friction a leverage roll needs (consistent model)", "0.012", num(&nb, mu_c), "-", note);
    return TLDR_OK;
}

/* Geometry and the ODE ζ̈ = A sin ζ (not touched by E5–E8: one value, "same" in the corrected column). */
static tldr_status ode_rows(FILE *out, tldr_error *err)
{
    const tldr_geometry g = tldr_geometry_flat(0.4, 0.1), g2 = tldr_geometry_flat(0.4, 0.2);
    numbuf nb = {{{0}}, 0};
    char note[200], q[96];
    double zmax = 0.0, v = 0.0;
    int k1 = 0, k2 = 0;
    section(out, "Geometry (r = 0.4 m, l_max = 0.1 m, flat ground) and the ODE zeta'' = A sin(zeta)");
    TRY(tldr_geo_reach(&g, &zmax, err));
    snprintf(note, sizeof note, "arccos(r/(r + l_max)) = %.4f deg", zmax * 180.0 / TLDR_PI);
    row(out, "stroke limit zeta_max [rad]", "-", num(&nb, zmax), "same", note);
    TRY(tldr_geo_dl_dzeta(&g, zmax, &v, err));
    row(out, "dl/dzeta at zeta_max [m/rad]", "-", num(&nb, v), "same", "Eq:lWithZeta derived (missing in paper)");
    TRY(tldr_geo_rate_limit(&g, zmax, 1.0, &v, err));
    row(out, "geometric rate limit at zeta_max per l_dot [1/m]", "-", num(&nb, v), "same", "cos^2/(r sin)");
    TRY(tldr_geo_tip_slip_from_rate(&g, zmax, 1.0, &v, err));
    row(out, "tip slip at zeta_max per theta_dot [m/rad]", "no slip", num(&nb, v), "same",
        "E15: tip and sphere cannot both stick");
    TRY(tldr_geo_min_rods(&g, &k1, err));
    TRY(tldr_geo_min_rods(&g2, &k2, err));
    snprintf(note, sizeof note, "ceil(2 pi / zeta_max); %d for l_max = 0.2 m", k2);
    snprintf(q, sizeof q, "%d", k1);
    row(out, "rods for continuous pushing (l_max = 0.1 m)", "-", q, "same", note);

    const double As[2] = {10.0, 0.15};
    for (int i = 0; i < 2; i++) {
        double zd = 0.0, t = 0.0, sep = 0.0;
        TRY(tldr_paper_ode_from_rest(As[i], 0.1, zmax, &zd, &t, err));
        TRY(tldr_paper_ode_separatrix(As[i], zmax, &sep, err));
        snprintf(q, sizeof q, "A = %g: time from rest at 0.1 rad to zeta_max [s]", As[i]);
        row(out, q, "-", num(&nb, t), "same", "elliptic F(phi|m)/sqrt(A)");
        snprintf(q, sizeof q, "A = %g: rate at zeta_max from rest [rad/s]", As[i]);
        snprintf(note, sizeof note, "separatrix there: %.6g rad/s", sep);
        row(out, q, "-", num(&nb, zd), "same", note);
    }
    /* crossings of the force solution with the geometric limit */
    const double cases[4][2] = {{0.15, 0.02}, {0.15, 0.05}, {10.0, 0.1}, {10.0, 0.5}};
    for (int i = 0; i < 4; i++) {
        double A = cases[i][0], ld = cases[i][1], lo = 1e-6, hi = zmax, s = 0.0, gg = 0.0;
        for (int it = 0; it < 200; it++) {
            double mid = 0.5 * (lo + hi);
            TRY(tldr_paper_ode_separatrix(A, mid, &s, err));
            TRY(tldr_geo_rate_limit(&g, mid, ld, &gg, err));
            if (s < gg) lo = mid;
            else hi = mid;
        }
        snprintf(q, sizeof q, "A = %g, l_dot = %g m/s: force meets geometry [deg]", A, ld);
        snprintf(note, sizeof note, "at rate %.4g rad/s; beyond it geometry limits", s);
        row(out, q, "-", num(&nb, 0.5 * (lo + hi) * 180.0 / TLDR_PI), "same", note);
    }
    for (int i = 0; i < 2; i++) {
        double sep = 0.0, geo1 = 0.0;
        TRY(tldr_paper_ode_separatrix(As[i], zmax, &sep, err));
        TRY(tldr_geo_rate_limit(&g, zmax, 1.0, &geo1, err));
        snprintf(q, sizeof q, "A = %g: l_dot above which the stroke binds [m/s]", As[i]);
        row(out, q, i ? "fastest" : "-", num(&nb, sep / geo1), "same",
            i ? "paper: fastest l_dot is cut by the stroke limit" : "");
    }
    return TLDR_OK;
}

tldr_status tldr_paper_table(FILE *out, tldr_error *err)
{
    if (out) {
        fprintf(out, "Zevering et al. (2024) vs its equations as printed and with errata E5-E8 applied "
                     "(docs/models.md)\n");
        row(out, "quantity", "paper", "printed", "corrected", "note");
    }
    TRY(pushing_rows(out, err));
    TRY(leverage_rows(out, err));
    return ode_rows(out, err);
}
