/* The paper's (Zevering et al., 2024) equations ("Dynamics of spherical telescopic linear driven rotation robots",
 * shared/seeds/tldr-dynamics-paper.tex), one C function per equation, named after the paper's label.
 * Unlabelled equations are numbered (u-n) in the order of docs/model.md §1; docs/models.md lists all of them.
 *
 * This is a comparison model, not the project's physics: the paper's equations break Newton's laws in several
 * places (docs/models.md, errata). The consistent model is src/model/consistent.h.
 *
 * Conventions (verified against the paper text, docs/models.md): ζ [rad] is the rod angle from the downward
 * vertical, growing with forward roll; ω̇ = ζ̈ [rad/s²] is positive for forward roll; a, a_h [m/s²] are forward
 * horizontal accelerations, a_v [m/s²] is upward. F_p [N] is the axial rod force (pushing > 0).
 *
 * Variants:
 *   TLDR_PAPER_PRINTED   — the equation exactly as printed (with the one reading that makes it usable at all: the
 *                          swapped labels of (u-1), erratum E1, are read as the text defines them, F_n = F_p sin ζ
 *                          horizontal; every later printed equation uses that).
 *   TLDR_PAPER_CORRECTED — the paper's own framework with errata E5–E8 applied: rolling translation r_m ω̇ instead
 *                          of 2π r_m ω̇ (E5), μ r_m ω̇ instead of μ 2π ω in the leverage (E6), lever arm r_m/cos ζ
 *                          instead of cos ζ/r_m in τ_fe (E7), no extra I⁻¹ on the direct term (E8).
 * Functions without a variant argument are not touched by E5–E8 (both variants coincide).
 *
 * Every function validates its parameters and arguments and returns TLDR_ERR_INVALID with a message naming the
 * equation on a domain error; outputs are written only on success. No allocation, no state.
 */
#ifndef TLDR_MODEL_PAPER_H
#define TLDR_MODEL_PAPER_H

#include "core/status.h"

typedef enum { TLDR_PAPER_PRINTED, TLDR_PAPER_CORRECTED } tldr_paper_variant;

typedef struct tldr_paper_params {
    double r_m;      /* sphere radius [m], > 0 */
    double m;        /* robot mass m = m_robot [kg], > 0 */
    double I;        /* moment of inertia about the centre, scalar [kg m²], > 0 */
    double g;        /* gravitational acceleration [m/s²], >= 0 */
    double mu_rs;    /* robot–surface "grip fraction" μ_rs = μ_s + c_r, paper: in [0, 1] [-] */
    double mu_spole; /* rod-tip friction coefficient μ_sPole, paper: in [0, 1] [-] */
    double m_lever;  /* leverage: point mass of the extended rods [kg], >= 0 */
    double r_c;      /* leverage: distance centre → that point mass [m], >= 0 */
} tldr_paper_params;

/* The paper's test case (§3a of docs/model.md): r_m = 0.4, m = 25, I = 2/5 m r_m² = 1.6, g = 9.81, μ_rs = μ_sPole
 * = 1, m_lever = 0.1, r_c = 0.9. */
tldr_paper_params tldr_paper_params_default(void);

/* Checks finiteness and signs (r_m, m, I > 0; g, m_lever, r_c >= 0; μ's >= 0). μ > 1 is allowed: the paper
 * restricts μ to [0, 1], but the formulas are evaluated as written. */
tldr_status tldr_paper_params_check(const tldr_paper_params *p, tldr_error *err);

/* Accelerations of the robot: a_v upward [m/s²], a_h forward [m/s²], omega_dot forward roll [rad/s²]. */
typedef struct tldr_paper_accel {
    double a_v;
    double a_h;
    double omega_dot;
} tldr_paper_accel;

/* ---- Pushing with no slip (rod tip blocked by an obstacle) ---------------------------------------------- */

/* (u-1) Reaction at the centre split into F_n = F_p sin ζ (horizontal) and F_r' = F_p cos ζ (vertical) [N]
 * (printed labels swapped, E1). Either output may be NULL. */
tldr_status tldr_paper_u1_obstacle_split(double zeta, double F_p, double *F_n, double *F_r, tldr_error *err);

/* Eq:aDirectObstacle  a_direct = F_n (1 − μ_rs) / m [m/s²]. */
tldr_status tldr_paper_a_direct_obstacle(const tldr_paper_params *p, double zeta, double F_p, double *a,
                                         tldr_error *err);

/* Eq:tauF  τ_f = r_m F_f with (u-2) F_f = μ_rs F_n [N m]. */
tldr_status tldr_paper_tau_f(const tldr_paper_params *p, double zeta, double F_p, double *tau, tldr_error *err);

/* Eq:aRotationObstacle  a_rotation = 2π r_m ω̇ (printed) or r_m ω̇ (corrected, E5) [m/s²]. */
tldr_status tldr_paper_a_rotation_obstacle(const tldr_paper_params *p, tldr_paper_variant v, double omega_dot,
                                           double *a, tldr_error *err);

/* (u-4) a = F_n(1 − μ_rs)/m + a_rotation, ω̇ = τ_f / I ((u-3)); a_v = 0 (the paper ignores it here). */
tldr_status tldr_paper_u4_obstacle(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double F_p,
                                   tldr_paper_accel *acc, tldr_error *err);

/* Eq:aDotOmegaNoSlip  (u-4) with μ_rs = 1 (p->mu_rs is ignored): ω̇ = r_m sin ζ F_p / I,
 * a = 2π r_m ω̇ (printed) or r_m ω̇ (corrected). This is the ODE ζ̈ = A sin ζ with A = r_m F_p / I. */
tldr_status tldr_paper_no_slip(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double F_p,
                               tldr_paper_accel *acc, tldr_error *err);

/* ---- Pushing with slip (frictionless ground) ------------------------------------------------------------- */

/* Eq:F_pSplitUp  (F_r, F_s) = F_p (cos ζ, sin ζ): toward the ground, horizontal slip direction [N]. Either
 * output may be NULL. */
tldr_status tldr_paper_fp_split_up(double zeta, double F_p, double *F_r, double *F_s, tldr_error *err);

/* (u-5) lever force F_e = cos ζ F_s [N]. */
tldr_status tldr_paper_u5_lever_force(double zeta, double F_p, double *F_e, tldr_error *err);

/* Eq:tauE  τ_e = (l(ζ) + r_m) F_e, with Eq:lWithZeta l(ζ) = r_m/cos ζ − r_m [N m]. Domain |ζ| < π/2. */
tldr_status tldr_paper_tau_e(const tldr_paper_params *p, double zeta, double F_e, double *tau, tldr_error *err);

/* Eq:aDotOmegaWithSlip  a = 0, ω̇ = (r_m / cos ζ) F_e / I = r_m sin ζ F_p / I. Domain |ζ| < π/2.
 * (E9: the paper's force balance of the rod is wrong, but that is outside E5–E8, so no variant.) */
tldr_status tldr_paper_with_slip(const tldr_paper_params *p, double zeta, double F_p, tldr_paper_accel *acc,
                                 tldr_error *err);

/* ---- Pushing with variable friction ---------------------------------------------------------------------- */

/* Eq:F_FPushing  F_f = μ_sPole F_s = μ_sPole sin ζ F_p [N]. */
tldr_status tldr_paper_ff_pushing(const tldr_paper_params *p, double zeta, double F_p, double *F_f,
                                  tldr_error *err);

/* Eq:F_eWithFricitionCoeffcient  F_e = cos ζ (F_s − F_f) = cos ζ F_s (1 − μ_sPole) [N]. */
tldr_status tldr_paper_fe_with_friction(const tldr_paper_params *p, double zeta, double F_p, double *F_e,
                                        tldr_error *err);

/* Eq:F_f2  F_f' = μ_rs F_f = μ_rs μ_sPole F_s [N]. */
tldr_status tldr_paper_ff2(const tldr_paper_params *p, double zeta, double F_p, double *F_f2, tldr_error *err);

/* (u-7) a_direct = (F_f − F_f') / m = (1 − μ_rs) μ_sPole F_s / m [m/s²]. */
tldr_status tldr_paper_u7_a_direct(const tldr_paper_params *p, double zeta, double F_p, double *a,
                                   tldr_error *err);

/* (u-8) τ_fe = F_f' r_m + F_e · lever, lever = cos ζ / r_m as printed (units m⁻¹, so that term is in N/m, not
 * N m; E7) or r_m / cos ζ corrected [N m]. Domain for the corrected lever: |ζ| < π/2. */
tldr_status tldr_paper_u8_tau_fe(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double F_p,
                                 double *tau, tldr_error *err);

/* Eq:aByRotationPushing  a_rotation = μ_rs · 2π r_m τ_fe / I (printed) or μ_rs r_m τ_fe / I (corrected) [m/s²]. */
tldr_status tldr_paper_a_by_rotation_pushing(const tldr_paper_params *p, tldr_paper_variant v, double zeta,
                                             double F_p, double *a, tldr_error *err);

/* Eq:aDotOmegaComplete  a = a_rotation + a_direct, ω̇ = τ_fe / I ((u-9)); a_v = 0. */
tldr_status tldr_paper_omega_complete(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double F_p,
                                      tldr_paper_accel *acc, tldr_error *err);

/* Eq:AandOmegaWFinalWithoutSplitVH  the same after factoring sin ζ F_p I⁻¹ out. Printed: the direct term
 * (1 − μ_rs) μ_sPole / m stays inside the bracket, so it is divided by I once more (E8). Corrected: E5, E7, E8. */
tldr_status tldr_paper_final_without_split(const tldr_paper_params *p, tldr_paper_variant v, double zeta,
                                           double F_p, tldr_paper_accel *acc, tldr_error *err);

/* Eq:Avertial  a_v = Θ(cos ζ F_p / m − g)(cos ζ F_p / m − g) = max(cos ζ F_p / m − g, 0) [m/s²] (E10). */
tldr_status tldr_paper_a_vertical(const tldr_paper_params *p, double zeta, double F_p, double *a_v,
                                  tldr_error *err);

/* Eq:AandOmegaWFinal  (a_v, a_h, ω̇) = (Eq:Avertial, Eq:AandOmegaWFinalWithoutSplitVH). */
tldr_status tldr_paper_final(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double F_p,
                             tldr_paper_accel *acc, tldr_error *err);

/* ---- Leverage (extended rods lumped into m_lever at r_c; F_g = m_lever g) --------------------------------- */

/* (u-10) F_g (−cos ζ, −sin ζ) = (F_r radial inward, F_n tangential forward) [N]; outputs may be NULL. */
tldr_status tldr_paper_u10_weight_split(const tldr_paper_params *p, double zeta, double *F_r, double *F_n,
                                        tldr_error *err);

/* (u-11) τ_n = r_c F_n = −r_c F_g sin ζ [N m]. */
tldr_status tldr_paper_u11_tau_n(const tldr_paper_params *p, double zeta, double *tau, tldr_error *err);

/* (u-12) F_r (−cos ζ, −sin ζ) = (F_r1 down, F_r2 backward); F_r2 = F_g sin ζ cos ζ [N]; outputs may be NULL. */
tldr_status tldr_paper_u12_radial_split(const tldr_paper_params *p, double zeta, double *F_r1, double *F_r2,
                                        tldr_error *err);

/* Eq:TauFR2  τ_fr2 = r_m μ_rs F_r2 = r_m μ_rs sin(2ζ) F_g / 2 [N m]. */
tldr_status tldr_paper_tau_fr2(const tldr_paper_params *p, double zeta, double *tau, tldr_error *err);

/* (u-13), (u-14) τ_r = τ_n − τ_fr2 [N m] and ω̇ = τ_r / I [rad/s²]; either output may be NULL. */
tldr_status tldr_paper_u14_leverage_omega_dot(const tldr_paper_params *p, double zeta, double *tau_r,
                                              double *omega_dot, tldr_error *err);

/* (u-15) a_h,direct = sin ζ cos ζ g (μ_rs − 1) m_lever / m_robot [m/s²] (spurious, E11; kept in both variants). */
tldr_status tldr_paper_u15_a_direct(const tldr_paper_params *p, double zeta, double *a, tldr_error *err);

/* (u-16) a_h,rotation = μ_rs 2π · ω̇ (printed: "ω", no r_m; units s⁻², E6) or μ_rs r_m ω̇ (corrected) [m/s²]. */
tldr_status tldr_paper_u16_a_rotation(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double *a,
                                      tldr_error *err);

/* Eq:AandOmegaWFinalLeverage  a_v = 0, a_h = (u-15) + (u-16), ω̇ = (u-14). */
tldr_status tldr_paper_leverage(const tldr_paper_params *p, tldr_paper_variant v, double zeta,
                                tldr_paper_accel *acc, tldr_error *err);

/* Eq:evaluatePositiveALeverage  1 when 0 <= a_h of Eq:AandOmegaWFinalLeverage, else 0.
 * (eq:y0PositiveTranslatioLeverage and (u-17) are tldr_paper_test_positive_a at mu = 0 and mu = 1.) */
tldr_status tldr_paper_leverage_forward(const tldr_paper_params *p, tldr_paper_variant v, double zeta,
                                        int *forward, tldr_error *err);

/* Eq:testPotiveA  margin = LHS − RHS of μ c (r_c + r_m μ cos ζ) ≥ cos ζ (μ − 1) / m_robot, with c = 2π/I
 * (printed; LHS in 1/(kg m), RHS in 1/kg, E6) or r_m / I (corrected; both sides 1/kg). The inequality holds iff
 * margin >= 0. The value of p->mu_rs is replaced by mu. Valid for sin ζ < 0 (the text divides by it). */
tldr_status tldr_paper_test_positive_a(const tldr_paper_params *p, tldr_paper_variant v, double zeta, double mu,
                                       double *margin, tldr_error *err);

/* Smallest μ in [0, 1] for which Eq:testPotiveA holds at ζ, by bisection to |Δμ| <= 1e-15 [-].
 * TLDR_ERR_INFEASIBLE if it does not hold at μ = 1 either; *mu_min = 0 if it already holds at μ = 0. */
tldr_status tldr_paper_mu_min_bisect(const tldr_paper_params *p, tldr_paper_variant v, double zeta,
                                     double *mu_min, tldr_error *err);

/* (u-18) the printed closed form at ζ = π with k = 2π m_robot / I:
 *   μ ≥ [ k ( √( ((k r_c)² + 2 k r_c + 4 k r_m + 1) / k² ) + r_c ) + 1 ] / (2 k r_m)   (E14: wrong root and sign). */
tldr_status tldr_paper_u18_mu_min_printed(const tldr_paper_params *p, double *mu, tldr_error *err);

/* The correct closed form of Eq:testPotiveA at ζ = π: the smaller root of k r_m μ² − (k r_c + 1) μ + 1 = 0,
 *   μ_min = 2 / [ (k r_c + 1) + √((k r_c + 1)² − 4 k r_m) ]   (cancellation-free form),
 * with k = 2π m_robot / I [1/m²] (printed inequality, unit-dependent) or k = r_m m_robot / I [1/m] (corrected,
 * unit-free). TLDR_ERR_INFEASIBLE when the discriminant is negative (no μ satisfies it). */
tldr_status tldr_paper_mu_min_closed(const tldr_paper_params *p, tldr_paper_variant v, double *mu,
                                     tldr_error *err);

/* ---- The ODE ζ̈ = A sin ζ of Eq:aDotOmegaNoSlip (A = r_m F_p / I > 0 held constant) ----------------------- */

/* Energy integral H = ½ ζ̇² + A cos ζ [1/s²], conserved along solutions. */
double tldr_paper_ode_energy(double A, double zeta, double zeta_dot);

/* Separatrix through the saddles (0, 0) and (2π, 0) (H = A), upper branch: ζ̇ = 2 √A |sin(ζ/2)| [rad/s]. */
tldr_status tldr_paper_ode_separatrix(double A, double zeta, double *zeta_dot, tldr_error *err);

/* Upper branch of the orbit with energy H at ζ: ζ̇ = √(2 (H − A cos ζ)) [rad/s].
 * TLDR_ERR_INVALID when H < A cos ζ (the orbit does not reach this ζ). */
tldr_status tldr_paper_ode_orbit_rate(double A, double H, double zeta, double *zeta_dot, tldr_error *err);

/* From rest at ζ0 ∈ (0, π): ζ̇ when reaching ζ1 ∈ [ζ0, 2π − ζ0] and the time taken.
 * ζ̇ = √(2A (cos ζ0 − cos ζ1)); t = F(φ | m) / √A with k = sin(ζ0/2), s = sin(ζ1/2), m = 1 − k²,
 * sin²φ = (s² − k²) / (s² (1 − k²)) (docs/model.md §3b), F by Carlson's R_F; beyond π by the symmetry of the
 * orbit about ζ = π. Either output may be NULL. */
tldr_status tldr_paper_ode_from_rest(double A, double zeta0, double zeta1, double *zeta_dot, double *t_s,
                                     tldr_error *err);

/* Incomplete elliptic integral of the first kind F(φ | m) = ∫₀^φ dθ / √(1 − m sin²θ), for |φ| <= π/2, m sin²φ < 1
 * (exposed for tests). */
tldr_status tldr_paper_elliptic_f(double phi, double m, double *F, tldr_error *err);

#endif
