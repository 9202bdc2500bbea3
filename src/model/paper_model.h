/* The paper-faithful model (docs/model.md §4.7, docs/models.md "Paper-faithful model for the optimiser"): Zevering et al.
 * paper's accelerations (src/model/paper.h) packed as a tldr_model, so the optimiser can solve a roll with the
 * paper's equations and compare with the consistent model (src/model/consistent.h). It is a comparison model: it
 * inherits the paper's errata (E3, E4, E9, E11 in both variants; E5–E8 only in the printed one).
 *
 * Robot: sphere radius r_m, robot mass m, scalar inertia I, K rods at body angles α_i = phase + 2π i/K, rod angle
 * from the downward vertical ζ_i = θ + α_i (same convention as the consistent model). x and θ are independent double
 * integrators (§4.7): nothing ties x to θ (no rolling constraint), exactly as in the paper.
 *
 *   states   x = (theta [rad], theta_dot [rad/s], x [m], x_dot [m/s], l_0..l_{K-1} [m], ldot_0.. [m/s])
 *   controls u = (ldd_0.. [m/s^2], F_0.. [N])           F_i = the paper's F_p of rod i (pushing > 0)
 *   f = (theta_dot, Σ ω̇_i, x_dot, Σ a_h,i, ldot_i, ldd_i)
 *
 * Rod i contributes, for every rod and every ζ (the OCP decides which rods may push, see below):
 *   push     (a_h, ω̇) of Eq:AandOmegaWFinal with F_p = F_i and the selected variant. After simplification both rows
 *            are F sin ζ (P + Q cos²ζ), smooth for all ζ; the corrected variant has Q = 0 (its r_m/cos ζ lever arm
 *            cancels against F_e's cos ζ), so it is evaluated outside |ζ| < π/2 too, unlike paper.c, which
 *            rejects that domain.
 *   leverage (a_h, ω̇) of Eq:AandOmegaWFinalLeverage with m_lever and r_c = rho0 + l_i: the gravity torque of the
 *            rod's moving mass. It is applied to every rod (not only rods in the air): it is small near the
 *            pushing quadrant, and switching it off on contact would need a mode flag the optimiser cannot see.
 *
 * Path outputs c, in this order (K entries per rod quantity, rod index as suffix):
 *   gap_i [m]        tip height r_m − (r_m + l_i) cos ζ_i (flat ground, centre at r_m; 0 ⇔ Eq:lWithZeta)
 *   Fgap_i [N m]     F_i · gap_i, for the relaxed complementarity gap_i ≥ 0, F_i ≥ 0, F_i gap_i ≤ ε that keeps a
 *                    pushing rod on the ground (the paper ties it kinematically, l = r_m/cos ζ − r_m)
 *   a_v [m/s^2]      Eq:Avertial for the summed vertical push, with the kinked ramp Θ(x) x replaced by the smooth
 *                    ½(x + √(x² + δ²)), x = a_v_raw; always > 0 (δ/2 at x = 0), so bound it by a tolerance:
 *                    a_v ≤ δ ⇔ x ≤ ¾ δ
 *   a_v_raw [m/s^2]  x = Σ_i cos ζ_i F_i / m − g (one rod: exactly the paper's argument); x ≤ 0 is the no-lift-off
 *                    condition without the δ smoothing
 *   a_h [m/s^2], omega_dot [rad/s^2]   the paper's totals Σ a_h,i, Σ ω̇_i (the same as f rows 3 and 1). The printed
 *                    variant's values carry the paper's unit errors (E6, E7, E8); the labels give the intended units.
 *
 * Derivatives are exact (hand-derived per rod, paper_model.c); masks are sparse: rod i's rows depend only on θ, l_i,
 * ldot_i and its own controls; a_v couples θ and all F_j. Use tldr_model_find() for indices by name. */
#ifndef TLDR_MODEL_PAPER_MODEL_H
#define TLDR_MODEL_PAPER_MODEL_H

#include "model/model.h"
#include "model/paper.h"

#define TLDR_PAPER_MODEL_MAX_RODS 32

typedef struct tldr_paper_model_params {
    double r_m;      /* sphere radius [m], > 0 */
    double m;        /* robot mass (the paper's m = m_robot) [kg], > 0 */
    double I;        /* scalar inertia about the centre [kg m^2], > 0 */
    double g;        /* gravity [m/s^2], >= 0 */
    int K;           /* number of rods, 1..TLDR_PAPER_MODEL_MAX_RODS */
    double phase;    /* body angle of rod 0 [rad], finite */
    double m_lever;  /* moving mass of one rod (the paper's m_lever) [kg], >= 0 */
    double rho0;     /* centre-to-rod-mass distance at l = 0 [m], >= 0; r_c = rho0 + l_i */
    double mu_rs;    /* robot–surface grip fraction μ_rs [-], >= 0 (paper: [0, 1]) */
    double mu_spole; /* rod-tip friction μ_sPole [-], >= 0 (paper: [0, 1]) */
    double delta_av; /* smoothing width δ of the a_v ramp [m/s^2], > 0 */
    tldr_paper_variant variant; /* TLDR_PAPER_PRINTED or TLDR_PAPER_CORRECTED (errata E5–E8) */
} tldr_paper_model_params;

/* Defaults: the paper's test case as in tldr_paper_params_default (r_m = 0.4, m = 25, I = 1.6, g = 9.81,
 * μ_rs = μ_sPole = 1, m_lever = 0.1), K = 10, phase 0, rho0 = r_m (tip masses, like the consistent default),
 * δ = 1e-3 g, variant corrected. */
void tldr_paper_model_params_default(tldr_paper_model_params *p);

/* Validates every field; the message names the field, its value and the allowed range. */
tldr_status tldr_paper_model_params_check(const tldr_paper_model_params *p, tldr_error *err);

/* Validating constructor: checks *p and fills m (free with tldr_model_destroy). ops->name is "paper-printed" or
 * "paper-corrected". On failure *m is zeroed. */
tldr_status tldr_paper_model_create(tldr_model *m, const tldr_paper_model_params *p, tldr_error *err);

/* 1 if m was made by tldr_paper_model_create; its parameters (NULL for any other model). */
int tldr_paper_model_is(const tldr_model *m);
const tldr_paper_model_params *tldr_paper_model_params_of(const tldr_model *m);

/* Index layout. */
static inline int tldr_paper_model_ix_l(int K, int i) { (void)K; return 4 + i; }
static inline int tldr_paper_model_ix_ldot(int K, int i) { return 4 + K + i; }
static inline int tldr_paper_model_iu_ldd(int K, int i) { (void)K; return i; }
static inline int tldr_paper_model_iu_F(int K, int i) { return K + i; }

#endif
