/* paper_model.c — the paper-faithful model as a tldr_model (see paper_model.h; formulas from paper.h).
 *
 * Every rod quantity is a function of three local variables (ζ_i, l_i, F_i); a per-rod helper returns value,
 * gradient and Hessian in those, and eval/jac/hess scatter them to the global z = (x, u). ζ_i = θ + α_i, so
 * ∂/∂ζ_i = ∂/∂θ. */
#include "model/paper_model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/constants.h"


enum { MAXK = TLDR_PAPER_MODEL_MAX_RODS, NAME_LEN = 16 };
enum { NV_MAX = (4 + 2 * MAXK) + 2 * MAXK + (2 * MAXK + 4) }; /* states + controls + outputs */
enum { LZ = 0, LL = 1, LF = 2 };                              /* local variables ζ, l, F */

typedef struct pm_data {
    tldr_paper_model_params p;
    double alpha[MAXK]; /* body angles [rad] */
    /* push: a_h = F sin ζ (Pa + Qa cos²ζ) [m/s^2], ω̇ = F sin ζ (Pw + Qw cos²ζ) [rad/s^2] */
    double Pa, Qa, Pw, Qw;
    double lev_w; /* leverage ω̇ = −lev_w sin ζ (r_c + r_m μ_rs cos ζ), lev_w = m_lever g / I [1/(m s^2)] */
    double lev_k; /* a_h,rotation = μ_rs lev_k ω̇: 2π (printed, E6) or r_m (corrected) */
    double lev_D; /* a_h,direct = lev_D sin ζ cos ζ, lev_D = g (μ_rs − 1) m_lever / m [m/s^2] (E11) */
    char names[NV_MAX][NAME_LEN];
    const char *units[NV_MAX];
} pm_data;

/* Value, gradient and Hessian of one rod quantity in (ζ, l, F). */
typedef struct loc3 {
    double v, d[3], h[3][3];
} loc3;

/* All rod-i quantities: a_h and ω̇ contributions, gap, F·gap, vertical push cos ζ F / m. */
typedef struct rod_terms {
    loc3 A, W, G, FG, V;
} rod_terms;

/* Output row offsets (after the nx dynamics rows). */
static int row_gap(int K, int i) { (void)K; return i; }
static int row_fgap(int K, int i) { return K + i; }
static int row_av(int K) { return 2 * K; }
static int row_avraw(int K) { return 2 * K + 1; }
static int row_ah(int K) { return 2 * K + 2; }
static int row_wd(int K) { return 2 * K + 3; }

/* ---- per-rod helpers ---------------------------------------------------------------------------------------- */

/* F · s (P + Q c²) in (ζ, F): with h = s (P + Q c²), h' = P c + Q c (3c² − 2), h'' = −s (P + Q (9c² − 2)). */
static void push_term(double P, double Q, double s, double c, double F, loc3 *t)
{
    const double h = s * (P + Q * c * c), h1 = P * c + Q * c * (3.0 * c * c - 2.0);
    const double h2 = -s * (P + Q * (9.0 * c * c - 2.0));
    t->v += F * h;
    t->d[LZ] += F * h1;
    t->d[LF] += h;
    t->h[LZ][LZ] += F * h2;
    t->h[LZ][LF] += h1;
    t->h[LF][LZ] += h1;
}

/* Leverage (Eq:AandOmegaWFinalLeverage) in (ζ, l), added to the rod's W and A. With r_c = rho0 + l:
 *   ω̇ = −w (r_c s + r_m μ s c),  ∂ζ = −w (r_c c + r_m μ cos 2ζ),  ∂l = −w s,
 *   ∂ζζ = w (r_c s + 2 r_m μ sin 2ζ),  ∂ζl = −w c;   a_h = D s c + μ k ω̇. */
static void lever_term(const pm_data *d, double s, double c, double l, loc3 *W, loc3 *A)
{
    const double w = d->lev_w, mu = d->p.mu_rs, rm = d->p.r_m, rc = d->p.rho0 + l;
    const double s2 = 2.0 * s * c, c2 = c * c - s * s; /* sin 2ζ, cos 2ζ */
    const double v = -w * (rc * s + rm * mu * s * c), vz = -w * (rc * c + rm * mu * c2), vl = -w * s;
    const double vzz = w * (rc * s + 2.0 * rm * mu * s2), vzl = -w * c;
    const double k = mu * d->lev_k, D = d->lev_D;
    W->v += v;
    W->d[LZ] += vz;
    W->d[LL] += vl;
    W->h[LZ][LZ] += vzz;
    W->h[LZ][LL] += vzl;
    W->h[LL][LZ] += vzl;
    A->v += 0.5 * D * s2 + k * v;
    A->d[LZ] += D * c2 + k * vz;
    A->d[LL] += k * vl;
    A->h[LZ][LZ] += -2.0 * D * s2 + k * vzz;
    A->h[LZ][LL] += k * vzl;
    A->h[LL][LZ] += k * vzl;
}

/* Tip height g = r_m − (r_m + l) c and F g. */
static void gap_terms(double rm, double s, double c, double l, double F, loc3 *G, loc3 *FG)
{
    const double R = rm + l;
    G->v = rm - R * c;
    G->d[LZ] = R * s;
    G->d[LL] = -c;
    G->h[LZ][LZ] = R * c;
    G->h[LZ][LL] = G->h[LL][LZ] = s;
    FG->v = F * G->v;
    FG->d[LZ] = F * G->d[LZ];
    FG->d[LL] = F * G->d[LL];
    FG->d[LF] = G->v;
    FG->h[LZ][LZ] = F * G->h[LZ][LZ];
    FG->h[LZ][LL] = FG->h[LL][LZ] = F * s;
    FG->h[LZ][LF] = FG->h[LF][LZ] = G->d[LZ];
    FG->h[LL][LF] = FG->h[LF][LL] = G->d[LL];
}

static void rod(const pm_data *d, int i, const double *x, const double *u, rod_terms *t)
{
    const int K = d->p.K;
    const double zeta = x[0] + d->alpha[i], l = x[tldr_paper_model_ix_l(K, i)], F = u[tldr_paper_model_iu_F(K, i)];
    const double s = sin(zeta), c = cos(zeta);
    memset(t, 0, sizeof *t);
    push_term(d->Pa, d->Qa, s, c, F, &t->A);
    push_term(d->Pw, d->Qw, s, c, F, &t->W);
    lever_term(d, s, c, l, &t->W, &t->A);
    gap_terms(d->p.r_m, s, c, l, F, &t->G, &t->FG);
    const double im = 1.0 / d->p.m;
    t->V.v = c * F * im;
    t->V.d[LZ] = -s * F * im;
    t->V.d[LF] = c * im;
    t->V.h[LZ][LZ] = -c * F * im;
    t->V.h[LZ][LF] = t->V.h[LF][LZ] = -s * im;
}

/* Global column of local variable a of rod i. */
static void rod_cols(const tldr_model *m, int i, int col[3])
{
    const int K = (m->nx - 4) / 2;
    col[LZ] = 0;
    col[LL] = tldr_paper_model_ix_l(K, i);
    col[LF] = m->nx + tldr_paper_model_iu_F(K, i);
}

/* Smooth ramp ½(x + √(x² + δ²)) and its first two derivatives. */
static void ramp(double x, double delta, double *r0, double *r1, double *r2)
{
    const double q = sqrt(x * x + delta * delta);
    *r0 = 0.5 * (x + q);
    *r1 = 0.5 * (1.0 + x / q);
    *r2 = 0.5 * delta * delta / (q * q * q);
}

/* ---- ops ------------------------------------------------------------------------------------------------------ */

static tldr_status op_eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    const pm_data *d = m->data;
    const int K = d->p.K, nx = m->nx;
    double *c = y + nx;
    double wd = 0.0, ah = 0.0, vsum = 0.0;
    for (int i = 0; i < K; i++) {
        rod_terms t;
        rod(d, i, x, u, &t);
        wd += t.W.v;
        ah += t.A.v;
        vsum += t.V.v;
        c[row_gap(K, i)] = t.G.v;
        c[row_fgap(K, i)] = t.FG.v;
        y[tldr_paper_model_ix_l(K, i)] = x[tldr_paper_model_ix_ldot(K, i)];
        y[tldr_paper_model_ix_ldot(K, i)] = u[tldr_paper_model_iu_ldd(K, i)];
    }
    y[0] = x[1];
    y[1] = wd;
    y[2] = x[3];
    y[3] = ah;
    double r1, r2;
    c[row_avraw(K)] = vsum - d->p.g;
    ramp(c[row_avraw(K)], d->p.delta_av, &c[row_av(K)], &r1, &r2);
    c[row_ah(K)] = ah;
    c[row_wd(K)] = wd;
    for (int r = 0; r < tldr_model_ny(m); r++)
        if (!isfinite(y[r]))
            return tldr_error_set(err, TLDR_ERR_NUMERIC, "%s: row %d (%s) is %g at theta = %g rad", m->ops->name, r,
                                  r < nx ? "dynamics" : d->names[nx + m->nu + r - nx], y[r], x[0]);
    return TLDR_OK;
}

static tldr_status op_jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    const pm_data *d = m->data;
    const int K = d->p.K, nx = m->nx, nz = tldr_model_nz(m), ny = tldr_model_ny(m);
    memset(J, 0, sizeof(double) * (size_t)ny * (size_t)nz);
    double *Jw = J + 1 * nz, *Ja = J + 3 * nz, *Jv = J + (size_t)(nx + row_avraw(K)) * nz;
    double vsum = 0.0;
    for (int i = 0; i < K; i++) {
        rod_terms t;
        int col[3];
        rod(d, i, x, u, &t);
        rod_cols(m, i, col);
        vsum += t.V.v;
        double *Jg = J + (size_t)(nx + row_gap(K, i)) * nz, *Jf = J + (size_t)(nx + row_fgap(K, i)) * nz;
        for (int a = 0; a < 3; a++) {
            Jw[col[a]] += t.W.d[a];
            Ja[col[a]] += t.A.d[a];
            Jv[col[a]] += t.V.d[a];
            Jg[col[a]] += t.G.d[a];
            Jf[col[a]] += t.FG.d[a];
        }
        J[(size_t)tldr_paper_model_ix_l(K, i) * nz + tldr_paper_model_ix_ldot(K, i)] = 1.0;
        J[(size_t)tldr_paper_model_ix_ldot(K, i) * nz + nx + tldr_paper_model_iu_ldd(K, i)] = 1.0;
    }
    J[0 * nz + 1] = 1.0;
    J[2 * nz + 3] = 1.0;
    double r0, r1, r2;
    ramp(vsum - d->p.g, d->p.delta_av, &r0, &r1, &r2);
    double *Jav = J + (size_t)(nx + row_av(K)) * nz;
    for (int j = 0; j < nz; j++) Jav[j] = r1 * Jv[j];
    memcpy(J + (size_t)(nx + row_ah(K)) * nz, Ja, sizeof(double) * (size_t)nz);
    memcpy(J + (size_t)(nx + row_wd(K)) * nz, Jw, sizeof(double) * (size_t)nz);
    for (int k = 0; k < ny * nz; k++)
        if (!isfinite(J[k]))
            return tldr_error_set(err, TLDR_ERR_NUMERIC, "%s: Jacobian entry (%d, %d) is %g", m->ops->name, k / nz,
                                  k % nz, J[k]);
    return TLDR_OK;
}

static tldr_status op_hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                           tldr_error *err)
{
    const pm_data *d = m->data;
    const int K = d->p.K, nx = m->nx, nz = tldr_model_nz(m);
    const double *wc = w + nx;
    memset(H, 0, sizeof(double) * (size_t)nz * (size_t)nz);
    /* a_v = ramp(x_v), x_v = Σ V_i − g: ∇²a_v = ramp' ∇²x_v + ramp'' ∇x_v ∇x_vᵀ; ∇x_v lives on θ and the F_j. */
    double vsum = 0.0, gtheta = 0.0, gF[MAXK];
    for (int i = 0; i < K; i++) {
        const double zi = x[0] + d->alpha[i], Fi = u[tldr_paper_model_iu_F(K, i)];
        vsum += cos(zi) * Fi / d->p.m;
        gtheta += -sin(zi) * Fi / d->p.m;
        gF[i] = cos(zi) / d->p.m;
    }
    double r0, r1, r2;
    ramp(vsum - d->p.g, d->p.delta_av, &r0, &r1, &r2);
    const double wW = w[1] + wc[row_wd(K)], wA = w[3] + wc[row_ah(K)];
    const double wV = wc[row_avraw(K)] + wc[row_av(K)] * r1, wVV = wc[row_av(K)] * r2;
    for (int i = 0; i < K; i++) {
        rod_terms t;
        int col[3];
        rod(d, i, x, u, &t);
        rod_cols(m, i, col);
        const double wG = wc[row_gap(K, i)], wF = wc[row_fgap(K, i)];
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                H[(size_t)col[a] * nz + col[b]] += wW * t.W.h[a][b] + wA * t.A.h[a][b] + wV * t.V.h[a][b] +
                                                   wG * t.G.h[a][b] + wF * t.FG.h[a][b];
    }
    if (wVV != 0.0) {
        H[0] += wVV * gtheta * gtheta;
        for (int i = 0; i < K; i++) {
            const int ci = nx + tldr_paper_model_iu_F(K, i);
            H[ci] += wVV * gtheta * gF[i];
            H[(size_t)ci * nz] += wVV * gtheta * gF[i];
            /* gF[i] * gF[j] first: the product must be bitwise symmetric in (i, j) */
            for (int j = 0; j < K; j++) H[(size_t)ci * nz + nx + tldr_paper_model_iu_F(K, j)] += wVV * (gF[i] * gF[j]);
        }
    }
    for (int k = 0; k < nz * nz; k++)
        if (!isfinite(H[k]))
            return tldr_error_set(err, TLDR_ERR_NUMERIC, "%s: Hessian entry (%d, %d) is %g", m->ops->name, k / nz,
                                  k % nz, H[k]);
    return TLDR_OK;
}

static void op_jac_mask(const tldr_model *m, unsigned char *mask)
{
    const int K = (m->nx - 4) / 2, nx = m->nx, nz = tldr_model_nz(m);
    memset(mask, 0, (size_t)tldr_model_ny(m) * (size_t)nz);
    mask[0 * nz + 1] = mask[2 * nz + 3] = 1;
    const int rows3[] = {1, 3, nx + row_ah(K), nx + row_wd(K)}; /* ω̇ and a_h depend on ζ, l, F */
    for (int i = 0; i < K; i++) {
        int col[3];
        rod_cols(m, i, col);
        for (int a = 0; a < 3; a++) {
            for (int r = 0; r < 4; r++) mask[(size_t)rows3[r] * nz + col[a]] = 1;
            mask[(size_t)(nx + row_fgap(K, i)) * nz + col[a]] = 1;
        }
        mask[(size_t)(nx + row_gap(K, i)) * nz + col[LZ]] = mask[(size_t)(nx + row_gap(K, i)) * nz + col[LL]] = 1;
        for (int r = row_av(K); r <= row_avraw(K); r++)
            mask[(size_t)(nx + r) * nz + col[LZ]] = mask[(size_t)(nx + r) * nz + col[LF]] = 1;
        mask[(size_t)tldr_paper_model_ix_l(K, i) * nz + tldr_paper_model_ix_ldot(K, i)] = 1;
        mask[(size_t)tldr_paper_model_ix_ldot(K, i) * nz + nx + tldr_paper_model_iu_ldd(K, i)] = 1;
    }
}

static void op_hess_mask(const tldr_model *m, unsigned char *mask)
{
    const int K = (m->nx - 4) / 2, nz = tldr_model_nz(m);
    memset(mask, 0, (size_t)nz * (size_t)nz);
    for (int i = 0; i < K; i++) {
        int ci[3];
        rod_cols(m, i, ci);
        /* within a rod: every pair except (l, l) (all rod terms are linear in l) */
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                if (!(a == LL && b == LL)) mask[(size_t)ci[a] * nz + ci[b]] = 1;
        /* a_v couples all push forces */
        for (int j = 0; j < K; j++) {
            int cj[3];
            rod_cols(m, j, cj);
            mask[(size_t)ci[LF] * nz + cj[LF]] = 1;
        }
    }
}

static tldr_var_info op_var_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const pm_data *d = m->data;
    const int k = kind == TLDR_VAR_STATE ? i : kind == TLDR_VAR_CONTROL ? m->nx + i : m->nx + m->nu + i;
    tldr_var_info vi = {d->names[k], d->units[k]};
    return vi;
}

static void op_free(tldr_model *m)
{
    free(m->data);
    m->data = NULL;
}

static const tldr_model_ops pm_ops[2] = {
    {.name = "paper-printed", .var_info = op_var_info, .eval = op_eval, .jac = op_jac, .hess = op_hess,
     .jac_mask = op_jac_mask, .hess_mask = op_hess_mask, .free_data = op_free},
    {.name = "paper-corrected", .var_info = op_var_info, .eval = op_eval, .jac = op_jac, .hess = op_hess,
     .jac_mask = op_jac_mask, .hess_mask = op_hess_mask, .free_data = op_free},
};

/* ---- creation --------------------------------------------------------------------------------------------------- */

void tldr_paper_model_params_default(tldr_paper_model_params *p)
{
    const tldr_paper_params q = tldr_paper_params_default();
    memset(p, 0, sizeof *p);
    p->r_m = q.r_m;
    p->m = q.m;
    p->I = q.I;
    p->g = q.g;
    p->K = 10;
    p->phase = 0.0;
    p->m_lever = q.m_lever;
    p->rho0 = q.r_m;
    p->mu_rs = q.mu_rs;
    p->mu_spole = q.mu_spole;
    p->delta_av = 1e-3 * q.g;
    p->variant = TLDR_PAPER_CORRECTED;
}

#define REQUIRE(cond, ...)                                                          \
    do {                                                                            \
        if (!(cond)) return tldr_error_set(err, TLDR_ERR_INVALID, __VA_ARGS__);     \
    } while (0)

tldr_status tldr_paper_model_params_check(const tldr_paper_model_params *p, tldr_error *err)
{
    REQUIRE(p, "paper-model: NULL parameters");
    REQUIRE(isfinite(p->r_m) && p->r_m > 0, "paper-model: r_m = %g m must be > 0", p->r_m);
    REQUIRE(isfinite(p->m) && p->m > 0, "paper-model: m = %g kg must be > 0", p->m);
    REQUIRE(isfinite(p->I) && p->I > 0, "paper-model: I = %g kg m^2 must be > 0", p->I);
    REQUIRE(isfinite(p->g) && p->g >= 0, "paper-model: g = %g m/s^2 must be >= 0", p->g);
    REQUIRE(p->K >= 1 && p->K <= MAXK, "paper-model: K = %d rods must be in 1..%d", p->K, MAXK);
    REQUIRE(isfinite(p->phase), "paper-model: phase = %g rad must be finite", p->phase);
    REQUIRE(isfinite(p->m_lever) && p->m_lever >= 0, "paper-model: m_lever = %g kg must be >= 0", p->m_lever);
    REQUIRE(isfinite(p->rho0) && p->rho0 >= 0, "paper-model: rho0 = %g m must be >= 0", p->rho0);
    REQUIRE(isfinite(p->mu_rs) && p->mu_rs >= 0, "paper-model: mu_rs = %g must be >= 0", p->mu_rs);
    REQUIRE(isfinite(p->mu_spole) && p->mu_spole >= 0, "paper-model: mu_spole = %g must be >= 0", p->mu_spole);
    REQUIRE(isfinite(p->delta_av) && p->delta_av > 0, "paper-model: delta_av = %g m/s^2 must be > 0", p->delta_av);
    REQUIRE(p->variant == TLDR_PAPER_PRINTED || p->variant == TLDR_PAPER_CORRECTED,
            "paper-model: variant = %d must be TLDR_PAPER_PRINTED (%d) or TLDR_PAPER_CORRECTED (%d)", (int)p->variant,
            (int)TLDR_PAPER_PRINTED, (int)TLDR_PAPER_CORRECTED);
    return TLDR_OK;
}

static void set_name(pm_data *d, int k, const char *unit, const char *base, int idx)
{
    if (idx >= 0)
        snprintf(d->names[k], NAME_LEN, "%s_%d", base, idx);
    else
        snprintf(d->names[k], NAME_LEN, "%s", base);
    d->units[k] = unit;
}

static void fill_names(pm_data *d, int nx, int nu)
{
    const int K = d->p.K, o = nx + nu;
    set_name(d, 0, "rad", "theta", -1);
    set_name(d, 1, "rad/s", "theta_dot", -1);
    set_name(d, 2, "m", "x", -1);
    set_name(d, 3, "m/s", "x_dot", -1);
    for (int i = 0; i < K; i++) {
        set_name(d, tldr_paper_model_ix_l(K, i), "m", "l", i);
        set_name(d, tldr_paper_model_ix_ldot(K, i), "m/s", "ldot", i);
        set_name(d, nx + tldr_paper_model_iu_ldd(K, i), "m/s^2", "ldd", i);
        set_name(d, nx + tldr_paper_model_iu_F(K, i), "N", "F", i);
        set_name(d, o + row_gap(K, i), "m", "gap", i);
        set_name(d, o + row_fgap(K, i), "N m", "Fgap", i);
    }
    set_name(d, o + row_av(K), "m/s^2", "a_v", -1);
    set_name(d, o + row_avraw(K), "m/s^2", "a_v_raw", -1);
    set_name(d, o + row_ah(K), "m/s^2", "a_h", -1);
    set_name(d, o + row_wd(K), "rad/s^2", "omega_dot", -1);
}

tldr_status tldr_paper_model_create(tldr_model *m, const tldr_paper_model_params *p, tldr_error *err)
{
    memset(m, 0, sizeof *m);
    tldr_status st = tldr_paper_model_params_check(p, err);
    if (st != TLDR_OK) return st;
    pm_data *d = calloc(1, sizeof *d);
    if (!d) return tldr_error_set(err, TLDR_ERR_NOMEM, "paper-model: out of memory");
    d->p = *p;
    const int K = p->K;
    for (int i = 0; i < K; i++) d->alpha[i] = p->phase + TLDR_TWO_PI * i / K;
    const double mr = p->mu_rs, ms = p->mu_spole, r = p->r_m, I = p->I;
    if (p->variant == TLDR_PAPER_PRINTED) {
        /* Eq:AandOmegaWFinalWithoutSplitVH as printed: the direct term keeps the prefactor's I⁻¹ (E8), 2π (E5),
         * lever cos ζ / r_m (E7). */
        d->Pa = (TLDR_TWO_PI * mr * mr * ms * r * r + (1.0 - mr) * ms / p->m) / I;
        d->Qa = TLDR_TWO_PI * mr * (1.0 - ms) / I;
        d->Pw = mr * ms * r / I;
        d->Qw = (1.0 - ms) / (r * I);
        d->lev_k = TLDR_TWO_PI;
    } else {
        const double B = mr * ms + 1.0 - ms; /* τ_fe = r_m F_s B with the r_m / cos ζ lever (E7) */
        d->Pa = mr * r * r * B / I + (1.0 - mr) * ms / p->m;
        d->Qa = 0.0;
        d->Pw = r * B / I;
        d->Qw = 0.0;
        d->lev_k = r;
    }
    d->lev_w = p->m_lever * p->g / I;
    d->lev_D = p->g * (mr - 1.0) * p->m_lever / p->m;
    m->nx = 4 + 2 * K;
    m->nu = 2 * K;
    m->nc = 2 * K + 4;
    fill_names(d, m->nx, m->nu);
    m->ops = &pm_ops[p->variant == TLDR_PAPER_PRINTED ? 0 : 1];
    m->data = d;
    return TLDR_OK;
}

int tldr_paper_model_is(const tldr_model *m)
{
    return m && (m->ops == &pm_ops[0] || m->ops == &pm_ops[1]);
}

const tldr_paper_model_params *tldr_paper_model_params_of(const tldr_model *m)
{
    return tldr_paper_model_is(m) ? &((const pm_data *)m->data)->p : NULL;
}
