/* The transcription's exact derivatives against central finite differences of the NLP itself, at random points:
 * constraint Jacobian (from eval_g), objective gradient (from eval_f) and Lagrangian Hessian (from the gradient and
 * Jacobian). Covers both transcriptions, two linked phases with free durations, Lagrange terms on states,
 * controls and nonlinear outputs (linear and quadratic weights), path rows, final-point rows, the trapezoid's
 * midpoint-interpolant state bounds and neighbour products (a control and a state times a nonlinear output at the
 * next and previous points).
 * Entries outside the declared sparsity must vanish in the finite differences. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ocp/ocp.h"
#include "tap.h"
#include "toy_models.h"

static unsigned long long rng_state = 88172645463325252ULL;
static double urand(double lo, double hi) /* xorshift64: deterministic across runs */
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return lo + (hi - lo) * (double)(rng_state >> 11) / 9007199254740992.0;
}

static double rel_err(double exact, double fd) { return fabs(exact - fd) / fmax(1.0, fabs(fd)); }

typedef struct check { double jac, grad, hess, outside; } check;

static check fd_check(tldr_nlp *nlp)
{
    const int n = nlp->n, m = nlp->m;
    double *x = malloc(sizeof(double) * n), *xp = malloc(sizeof(double) * n), *lam = malloc(sizeof(double) * m);
    double *gp = malloc(sizeof(double) * m), *gm = malloc(sizeof(double) * m);
    double *J = malloc(sizeof(double) * nlp->nnz_jac), *Jp = malloc(sizeof(double) * nlp->nnz_jac);
    double *Jm = malloc(sizeof(double) * nlp->nnz_jac), *grad = malloc(sizeof(double) * n);
    double *gradp = malloc(sizeof(double) * n), *gradm = malloc(sizeof(double) * n);
    double *H = malloc(sizeof(double) * nlp->nnz_hess);
    double *Jd = calloc((size_t)m * n, sizeof(double)), *Hd = calloc((size_t)n * n, sizeof(double));
    unsigned char *Jpat = calloc((size_t)m * n, 1), *Hpat = calloc((size_t)n * n, 1);
    tldr_error err;
    check c = {0, 0, 0, 0};
    for (int i = 0; i < n; i++) {
        double lo = isfinite(nlp->x_lo[i]) ? nlp->x_lo[i] : -2, hi = isfinite(nlp->x_hi[i]) ? nlp->x_hi[i] : 2;
        if (hi - lo > 4) hi = lo + 4;
        x[i] = lo == hi ? lo : urand(lo, hi);
        if (lo == 0 && hi > 0) x[i] = urand(0.5, 2.0); /* durations */
    }
    for (int r = 0; r < m; r++) lam[r] = urand(-2, 2);
    const double sigma = urand(0.5, 2);
    const tldr_nlp_ops *o = nlp->ops;
    o->eval_jac_g(nlp->ctx, x, 1, J, &err);
    o->eval_grad_f(nlp->ctx, x, 0, grad, &err);
    o->eval_h(nlp->ctx, x, 0, sigma, lam, 1, H, &err);
    for (int k = 0; k < nlp->nnz_jac; k++) {
        Jd[(size_t)nlp->jac_row[k] * n + nlp->jac_col[k]] += J[k];
        Jpat[(size_t)nlp->jac_row[k] * n + nlp->jac_col[k]] = 1;
    }
    for (int k = 0; k < nlp->nnz_hess; k++) {
        int i = nlp->hess_row[k], j = nlp->hess_col[k];
        if (i < j) { c.outside = fmax(c.outside, 1e300); continue; } /* must be lower triangle */
        Hd[(size_t)i * n + j] += H[k];
        if (i != j) Hd[(size_t)j * n + i] += H[k];
        Hpat[(size_t)i * n + j] = Hpat[(size_t)j * n + i] = 1;
    }
    for (int j = 0; j < n; j++) {
        const double h = 1e-6 * fmax(1.0, fabs(x[j]));
        double fp, fm;
        memcpy(xp, x, sizeof(double) * n);
        xp[j] = x[j] + h;
        o->eval_f(nlp->ctx, xp, 1, &fp, &err);
        o->eval_g(nlp->ctx, xp, 0, gp, &err);
        o->eval_grad_f(nlp->ctx, xp, 0, gradp, &err);
        o->eval_jac_g(nlp->ctx, xp, 0, Jp, &err);
        xp[j] = x[j] - h;
        o->eval_f(nlp->ctx, xp, 1, &fm, &err);
        o->eval_g(nlp->ctx, xp, 0, gm, &err);
        o->eval_grad_f(nlp->ctx, xp, 0, gradm, &err);
        o->eval_jac_g(nlp->ctx, xp, 0, Jm, &err);
        c.grad = fmax(c.grad, rel_err(grad[j], (fp - fm) / (2 * h)));
        for (int r = 0; r < m; r++) {
            double fd = (gp[r] - gm[r]) / (2 * h);
            if (Jpat[(size_t)r * n + j]) c.jac = fmax(c.jac, rel_err(Jd[(size_t)r * n + j], fd));
            else c.outside = fmax(c.outside, fabs(fd));
        }
        /* column j of the Hessian of sigma f + lam . g, from gradients */
        double *col = calloc((size_t)n, sizeof(double));
        for (int i = 0; i < n; i++) col[i] = sigma * (gradp[i] - gradm[i]) / (2 * h);
        for (int k = 0; k < nlp->nnz_jac; k++)
            col[nlp->jac_col[k]] += lam[nlp->jac_row[k]] * (Jp[k] - Jm[k]) / (2 * h);
        for (int i = 0; i < n; i++) {
            if (Hpat[(size_t)i * n + j]) c.hess = fmax(c.hess, rel_err(Hd[(size_t)i * n + j], col[i]));
            else c.outside = fmax(c.outside, fabs(col[i]));
        }
        free(col);
    }
    free(x); free(xp); free(lam); free(gp); free(gm); free(J); free(Jp); free(Jm); free(grad); free(gradp);
    free(gradm); free(H); free(Jd); free(Hd); free(Jpat); free(Hpat);
    return c;
}

static void run(tldr_transcription tr)
{
    const char *name = tr == TLDR_TRAPEZOID ? "trapezoid" : "hermite-simpson";
    tldr_model di, br;
    tldr_error err = {0};
    toy_double_integrator(&di, &err);
    toy_brachistochrone(&br, 10.0, &err);
    tldr_ocp_settings s;
    tldr_ocp_settings_default(&s);
    s.transcription = tr;
    tldr_ocp *o;
    tldr_phase *a, *b, *c;
    tldr_ocp_create(&o, &s, &err);
    tldr_ocp_add_phase(o, &di, 4, &a, &err);
    tldr_ocp_add_phase(o, &di, 3, &b, &err);
    a->duration_lo_s = 0; a->duration_hi_s = 10; a->mayer_duration = 0.7;
    b->duration_lo_s = 0; b->duration_hi_s = 10;
    a->x0_lo[0] = a->x0_hi[0] = 0;
    a->lag_quad[2] = 1.3;                    /* u^2 */
    a->lag_lin[3] = 0.4; a->lag_quad[3] = 0.8; /* output a v, linear and quadratic */
    a->lag_lin[1] = -0.2;                    /* state v, linear */
    a->rate_quad[0] = 0.3;                   /* control-rate penalty on u (couples consecutive points) */
    a->c_lo[0] = -5; a->c_hi[0] = 5;         /* path row on a v */
    a->x_lo[1] = -3; a->x_hi[1] = 3;         /* bounded state: trapezoid adds midpoint-interpolant rows */
    b->lag_quad[3] = 2.0;
    b->lag_quad[0] = 0.5;                    /* state p, quadratic */
    b->cf_lo[0] = -1; b->cf_hi[0] = 1;       /* final-point row */
    tldr_ocp_link_all(o, 1, &err);
    tap_ok(tldr_ocp_add_neighbour_product(o, 0, 2, 0, 0, TLDR_NEIGHBOUR_BOTH, &err) == TLDR_OK &&  /* u times (a v) */
               tldr_ocp_add_neighbour_product(o, 0, 1, 0, 0, TLDR_NEIGHBOUR_BOTH, &err) == TLDR_OK, /* v times (a v) */
           "%s: neighbour products added (%s)", name, err.msg);
    tap_ok(tldr_ocp_add_neighbour_product(o, 0, 3, 0, 0, TLDR_NEIGHBOUR_BOTH, &err) == TLDR_ERR_INVALID &&
               tldr_ocp_add_neighbour_product(o, 2, 0, 0, 0, TLDR_NEIGHBOUR_BOTH, &err) == TLDR_ERR_INVALID,
           "%s: a neighbour product out of range is refused: %s", name, err.msg);
    err.msg[0] = 0;
    /* a third problem: two phases joined by a nonlinear jump map instead of continuity */
    tldr_model jm;
    toy_jump_map(&jm, &err);
    tldr_ocp *o3;
    tldr_phase *j1, *j2;
    tldr_ocp_create(&o3, &s, &err);
    tldr_ocp_add_phase(o3, &di, 3, &j1, &err);
    tldr_ocp_add_phase(o3, &di, 3, &j2, &err);
    j1->duration_lo_s = j2->duration_lo_s = 0; j1->duration_hi_s = j2->duration_hi_s = 10;
    j1->mayer_duration = 1; j2->lag_quad[2] = 1.0;
    tldr_ocp_link_map(o3, 1, &jm, &err);
    tldr_ocp *o2;
    tldr_phase *p2;
    tldr_ocp_create(&o2, &s, &err);
    tldr_ocp_add_phase(o2, &br, 5, &c, &err);
    c->duration_lo_s = 0; c->duration_hi_s = 5; c->mayer_duration = 1;
    c->lag_quad[3] = 0.3;
    c->rate_quad[0] = 0.2;
    (void)p2;
    /* non-uniform meshes (what mesh refinement produces) on phase a and the brachistochrone; phase b stays uniform */
    const double mesh_a[] = {0, 0.1, 0.45, 0.6, 1}, mesh_c[] = {0, 0.3, 0.35, 0.5, 0.8, 1};
    tap_ok(tldr_ocp_set_mesh(o, 0, 4, mesh_a, &err) == TLDR_OK && tldr_ocp_set_mesh(o2, 0, 5, mesh_c, &err) == TLDR_OK,
           "%s: non-uniform meshes set (%s)", name, err.msg);
    tap_ok(tldr_ocp_build(o, &err) == TLDR_OK && tldr_ocp_build(o2, &err) == TLDR_OK && tldr_ocp_build(o3, &err) == TLDR_OK,
           "%s: build (%s)", name, err.msg);
    tldr_nlp nlp;
    { /* the rows: 2 products x 2 sides per pair of consecutive points of phase a; a copy keeps them */
        tldr_ocp *cp = NULL;
        tldr_nlp with, copied;
        tldr_ocp_nlp(o, &with, &err);
        const int pairs = tr == TLDR_TRAPEZOID ? 4 : 8;
        int m_with = with.m, m_copy = -1, m_without = -1;
        if (tldr_ocp_copy(o, &cp, &err) == TLDR_OK && tldr_ocp_build(cp, &err) == TLDR_OK &&
            tldr_ocp_nlp(cp, &copied, &err) == TLDR_OK)
            m_copy = copied.m;
        tldr_ocp_free(cp);
        /* the same problem with the bound of the `like` output removed: no rows */
        if (tldr_ocp_copy(o, &cp, &err) == TLDR_OK) {
            tldr_ocp_phase(cp, 0)->c_lo[0] = -INFINITY;
            tldr_ocp_phase(cp, 0)->c_hi[0] = INFINITY;
            if (tldr_ocp_build(cp, &err) == TLDR_OK && tldr_ocp_nlp(cp, &copied, &err) == TLDR_OK)
                m_without = copied.m;
        }
        tldr_ocp_free(cp);
        tap_ok(m_copy == m_with && m_with - m_without == 4 * pairs + (pairs + 1), /* and the output's path rows */
               "%s: neighbour rows: %d constraints with, %d in the copy, %d without the like-output's bound", name,
               m_with, m_copy, m_without);
        /* multipliers through tldr_duals and back on the same mesh: every row, the neighbour rows included */
        double *lam = malloc(sizeof(double) * (size_t)with.m), *zl = malloc(sizeof(double) * (size_t)with.n);
        double *zu = malloc(sizeof(double) * (size_t)with.n), *lam2 = calloc((size_t)with.m, sizeof(double));
        double *zl2 = calloc((size_t)with.n, sizeof(double)), *zu2 = calloc((size_t)with.n, sizeof(double));
        for (int r = 0; r < with.m; r++) lam[r] = urand(-1, 1);
        for (int i = 0; i < with.n; i++) zl[i] = urand(0, 1), zu[i] = urand(0, 1);
        tldr_duals d;
        double worst = INFINITY;
        if (tldr_ocp_duals_extract(o, lam, zl, zu, &d, &err) == TLDR_OK) {
            if (tldr_ocp_duals_guess(o, &d, lam2, zl2, zu2, &err) == TLDR_OK) {
                worst = 0;
                for (int r = 0; r < with.m; r++) worst = fmax(worst, fabs(lam2[r] - lam[r]));
            }
            tldr_duals_free(&d);
        }
        tap_ok(worst < 1e-12, "%s: multipliers of every row survive extract + guess on the same mesh (worst %.1e; %s)",
               name, worst, err.msg);
        free(lam); free(zl); free(zu); free(lam2); free(zl2); free(zu2);
    }
    { /* TLDR_NEIGHBOUR_BEFORE: the same rows, the second of every pair unbounded */
        int m_side[2] = {-1, -1}, unbounded[2] = {-1, -1};
        const tldr_neighbour_sides sides[2] = {TLDR_NEIGHBOUR_BOTH, TLDR_NEIGHBOUR_BEFORE};
        for (int k = 0; k < 2; k++) {
            tldr_ocp *os;
            tldr_phase *ps;
            tldr_ocp_create(&os, &s, &err);
            tldr_ocp_add_phase(os, &di, 4, &ps, &err);
            ps->duration_lo_s = 0; ps->duration_hi_s = 10; ps->mayer_duration = 1;
            ps->c_lo[0] = -5; ps->c_hi[0] = 5;
            tldr_nlp ns;
            if (tldr_ocp_add_neighbour_product(os, 0, 2, 0, 0, sides[k], &err) == TLDR_OK &&
                tldr_ocp_build(os, &err) == TLDR_OK && tldr_ocp_nlp(os, &ns, &err) == TLDR_OK) {
                m_side[k] = ns.m;
                unbounded[k] = 0;
                for (int r = 0; r < ns.m; r++) unbounded[k] += ns.g_lo[r] == -INFINITY && ns.g_hi[r] == INFINITY;
            }
            tldr_ocp_free(os);
        }
        const int pairs = tr == TLDR_TRAPEZOID ? 4 : 8;
        tap_ok(m_side[0] == m_side[1] && unbounded[0] == 0 && unbounded[1] == pairs,
               "%s: a one-sided neighbour product keeps the rows (%d and %d constraints) and leaves one per pair "
               "unbounded (%d of %d pairs; both sides: %d)", name, m_side[0], m_side[1], unbounded[1], pairs,
               unbounded[0]);
        tldr_ocp *bad;
        tldr_phase *pb;
        tldr_ocp_create(&bad, &s, &err);
        tldr_ocp_add_phase(bad, &di, 2, &pb, &err);
        tap_ok(tldr_ocp_add_neighbour_product(bad, 0, 2, 0, 0, (tldr_neighbour_sides)7, &err) == TLDR_ERR_INVALID,
               "%s: unknown sides are refused: %s", name, err.msg);
        err.msg[0] = 0;
        tldr_ocp_free(bad);
    }
    const tldr_ocp *which[3] = {o, o2, o3};
    const char *what[3] = {"two linked double-integrator phases (one on a non-uniform mesh)",
                           "brachistochrone (non-uniform mesh)", "two phases with a jump map"};
    for (int w = 0; w < 3; w++) {
        tldr_ocp_nlp((tldr_ocp *)which[w], &nlp, &err);
        check worst = {0, 0, 0, 0};
        for (int trial = 0; trial < 20; trial++) {
            check k = fd_check(&nlp);
            worst.jac = fmax(worst.jac, k.jac); worst.grad = fmax(worst.grad, k.grad);
            worst.hess = fmax(worst.hess, k.hess); worst.outside = fmax(worst.outside, k.outside);
        }
        tap_diag("%s, %s: n = %d, m = %d, nnz jac %d, nnz hess %d", name, what[w], nlp.n, nlp.m, nlp.nnz_jac,
                 nlp.nnz_hess);
        tap_ok(worst.jac < 1e-6, "%s, %s: Jacobian vs FD, worst error %.2e (20 random points)", name, what[w], worst.jac);
        tap_ok(worst.grad < 1e-6, "%s, %s: gradient vs FD, worst error %.2e", name, what[w], worst.grad);
        tap_ok(worst.hess < 1e-6, "%s, %s: Hessian vs FD, worst error %.2e", name, what[w], worst.hess);
        tap_ok(worst.outside < 1e-6, "%s, %s: FD outside the sparsity pattern, worst %.2e", name, what[w], worst.outside);
    }
    tldr_ocp_free(o);
    tldr_ocp_free(o2);
    tldr_ocp_free(o3);
    tldr_model_destroy(&di);
    tldr_model_destroy(&br);
}

int main(void)
{
    run(TLDR_TRAPEZOID);
    run(TLDR_HERMITE_SIMPSON);
    return tap_done();
}
