/* Closed-form relations the consistent model must reproduce (docs/model.md §4.2 sample table, §4.4, §4.7) and the
 * pointwise power identity dE/dt = sum F_i ldot_i + contact-force power, at random states in every mode. */
#include "model/consistent.h"
#include "tap.h"

#include <stdlib.h>
#include <string.h>
#include "core/constants.h"

#define NMAX 256

typedef struct ctx {
    tldr_model m;
    tldr_consistent_params p;
    double x[NMAX], u[NMAX], y[NMAX], J[NMAX * NMAX];
} ctx;

static int make(ctx *c, tldr_support_mode mode)
{
    tldr_error err;
    memset(c->x, 0, sizeof c->x);
    memset(c->u, 0, sizeof c->u);
    if (tldr_consistent_model_create(&c->m, &c->p, mode, &err) != TLDR_OK) {
        tap_ok(0, "create: %s", err.msg);
        return 0;
    }
    return 1;
}

static double out(ctx *c, const char *name)
{
    double v = NAN;
    tldr_error err;
    if (tldr_consistent_output(&c->m, c->x, c->u, name, &v, &err) != TLDR_OK) tap_diag("%s", err.msg);
    return v;
}

static void base_params(tldr_consistent_params *p, int K, double m_r)
{
    tldr_consistent_params_default(p);
    p->K = K;
    p->m_r = m_r;
    p->phase = 0.0;
}

/* §4.2 massless-rod sample table: F = 50 N, zeta = 0.5 rad, M = 25, I0 = 1.6, Earth. */
static void sample_table(void)
{
    const double F = 50.0, z = 0.5, r = 0.4, Ic = 1.6 + 25 * r * r, g = 9.81;
    ctx *c = calloc(1, sizeof *c);
    base_params(&c->p, 1, 0.0);
    if (!make(c, TLDR_SUPPORT_ROLL)) { free(c); return; }
    c->x[0] = z;
    c->x[2] = r / cos(z) - r; /* tip on the ground (Eq:lWithZeta) */
    struct row { double mu_t, thdd, lam, Ts, Ns, mu; } rows[2] = {{0.0, 2.22324, 56.9747, 22.2324, 188.275, 0.1181},
                                                                  {0.5, 1.74625, 44.7509, -4.9129, 200.499, 0.0245}};
    for (int k = 0; k < 2; k++) {
        double mt = rows[k].mu_t, lam = F / (cos(z) + mt * sin(z));
        c->u[1] = lam;
        c->u[2] = mt * lam; /* tip slides backward while extending: friction forward on the robot */
        double thdd = out(c, "theta_ddot"), Ts = out(c, "T_s"), Ns = out(c, "N_s");
        tap_close(out(c, "gap_0"), 0.0, 1e-12, "mu_t=%g: tip on the ground (gap_0 = 0)", mt);
        tap_close(out(c, "F_0"), F, 1e-12, "mu_t=%g: actuator force F = lambda cos z + T sin z", mt);
        tap_close(thdd, lam * r * tan(z) / Ic, 1e-12, "mu_t=%g: (I0 + M r^2) theta_ddot = lambda r tan zeta", mt);
        tap_close(thdd, rows[k].thdd, 3e-6, "mu_t=%g: theta_ddot vs model.md table", mt);
        tap_close(lam, rows[k].lam, 2e-6, "mu_t=%g: lambda vs model.md table", mt);
        tap_close(Ts, rows[k].Ts, 1.1e-5, "mu_t=%g: T_s vs model.md table", mt);
        tap_close(Ns, rows[k].Ns, 3e-6, "mu_t=%g: N_s vs model.md table", mt);
        tap_close(fabs(Ts) / Ns, rows[k].mu, 2.1e-3, "mu_t=%g: mu needed |T_s|/N_s vs model.md table", mt);
        tap_close(Ns, 25 * g - lam, 1e-12, "mu_t=%g: N_s = M g - lambda (massless rods)", mt);
        /* energy integral (frictionless tip): I_c theta_ddot = F dl/dzeta */
        if (mt == 0.0) tap_close(thdd, F * r * sin(z) / (cos(z) * cos(z)) / Ic, 1e-12, "I_c theta_ddot = F dl/dzeta");
    }
    /* "moving obstacle": force F along the rod through the centre, tip anywhere (here off the ground) */
    for (int k = 0; k < 4; k++) {
        double zz = (double[]){0.5, 0.2, 1.0, 2.0}[k];
        c->x[0] = zz;
        c->x[2] = 0.03;
        c->u[1] = F * cos(zz);
        c->u[2] = F * sin(zz);
        double thdd = out(c, "theta_ddot");
        tap_close(thdd, r * F * sin(zz) / Ic, 1e-12, "moving obstacle zeta=%g: theta_ddot = r F sin z/(I0 + M r^2)", zz);
        if (k == 0) {
            tap_close(thdd, 1.71223, 3e-6, "moving obstacle: theta_ddot vs table");
            tap_close(r * thdd, 0.68489, 1e-5, "moving obstacle: a = r theta_ddot vs table");
            tap_close(out(c, "T_s"), -6.849, 8e-5, "moving obstacle: T_s vs table");
            tap_close(out(c, "T_s"), -1.6 * F * sin(zz) / Ic, 1e-12, "moving obstacle: T_s = -I0 F sin z/(I0 + M r^2)");
            tap_close(out(c, "N_s"), 201.371, 3e-6, "moving obstacle: N_s vs table");
            tap_close(fabs(out(c, "T_s")) / out(c, "N_s"), 0.034, 1.5e-2, "moving obstacle: mu needed vs table");
        }
    }
    /* lift-off limit F = M g cos(zeta_max) with a frictionless tip at zeta_max = acos 0.8 */
    for (int k = 0; k < 2; k++) {
        double gg = k ? 1.62 : 9.81, zm = acos(0.8), Flift = 25 * gg * 0.8;
        tldr_model_destroy(&c->m);
        c->p.g = gg;
        if (!make(c, TLDR_SUPPORT_ROLL)) break;
        c->x[0] = zm;
        c->x[2] = r / cos(zm) - r;
        c->u[1] = Flift / cos(zm);
        tap_close(out(c, "N_s") + 1.0, 1.0, 1e-12, "g=%g: N_s = 0 at the lift-off force %.4g N (table: %s)", gg, Flift,
                  k ? "32.4" : "196.2");
    }
    tldr_model_destroy(&c->m);
    free(c);
}

/* §4.7: leverage with the rod locked (modes R and S), slip with a frictionless tip (mode S). */
static void paper_special_cases(void)
{
    const double r = 0.4, M = 25, I0 = 1.6, g = 9.81, ml = 0.1, rc = 0.9, F = 50;
    ctx *c = calloc(1, sizeof *c);
    base_params(&c->p, 1, ml);
    c->p.rho0 = rc;
    if (!make(c, TLDR_SUPPORT_ROLL)) { free(c); return; }
    for (int k = 0; k < 4; k++) {
        double z = (double[]){3.3, 4.0, 4.712388980384690, 5.5}[k];
        c->x[0] = z;
        double Mtt = I0 + M * r * r + ml * (r * r + rc * rc - 2 * r * rc * cos(z));
        tap_close(out(c, "theta_ddot"), -ml * g * rc * sin(z) / Mtt, 1e-12,
                  "leverage R zeta=%g: theta_ddot = -m g r_c sin z / M_thth", z);
        if (k == 2) {
            double paper = -sin(z) * ml * g / I0 * (rc + r * cos(z)); /* (u-14) with mu_rs = 1 */
            tap_close(paper / out(c, "theta_ddot"), 5.6970 / 1.6, 1e-4,
                      "E4: paper's leverage omega_dot (%.6f) is 3.56 x the consistent one at 3pi/2", paper);
        }
    }
    tldr_model_destroy(&c->m);
    c->p.mu_s = 0.0;
    if (!make(c, TLDR_SUPPORT_SLIP)) { free(c); return; }
    const double mtot = M + ml;
    for (int k = 0; k < 3; k++) {
        double z = (double[]){3.3, 4.712388980384690, 5.5}[k];
        c->x[0] = z;
        double den = I0 + ml * rc * rc - (ml * rc * cos(z)) * (ml * rc * cos(z)) / mtot;
        tap_close(out(c, "theta_ddot"), -ml * g * rc * sin(z) / den, 1e-12,
                  "leverage S (mu = 0) zeta=%g: theta_ddot = -m g r_c sin z/(I0 + m r_c^2 - (m r_c cos z)^2/m_tot)", z);
    }
    tldr_model_destroy(&c->m);
    base_params(&c->p, 1, 0.0);
    c->p.mu_s = c->p.mu_t = 0.0;
    if (!make(c, TLDR_SUPPORT_SLIP)) { free(c); return; }
    for (int k = 0; k < 3; k++) {
        double z = (double[]){0.2, 0.5, 0.6}[k];
        c->x[0] = z;
        c->x[2] = r / cos(z) - r;
        c->u[1] = F / cos(z); /* frictionless tip: vertical reaction, axial balance N cos z = F (E9) */
        tap_close(out(c, "F_0"), F, 1e-12, "slip zeta=%g: actuator force %g N", z, F);
        tap_close(out(c, "theta_ddot"), r * F * sin(z) / (I0 * cos(z) * cos(z)), 1e-12,
                  "slip (mu = 0) zeta=%g: theta_ddot = r F sin z/(I0 cos^2 z)", z);
        tap_ok(fabs(out(c, "x_ddot")) < 1e-12, "slip (mu = 0) zeta=%g: x_ddot_cm = 0 (got %.3g)", z, out(c, "x_ddot"));
    }
    tldr_model_destroy(&c->m);
    free(c);
}

/* §4.4: edge pivot geometry, static reaction, quasi-static push, CoG-over-edge formula. */
static void edge_relations(void)
{
    const double r = 0.4, h = 0.1, M = 25, g = 9.81, I0 = 1.6;
    ctx *c = calloc(1, sizeof *c);
    base_params(&c->p, 4, 0.0);
    c->p.x_e = 1.0;
    c->p.h = h;
    if (!make(c, TLDR_SUPPORT_EDGE)) { free(c); return; }
    double phi0 = tldr_consistent_edge_phi0(&c->p), th_e = tldr_consistent_edge_theta(&c->p);
    tap_close(phi0, 0.7227, 1e-4, "phi0 = acos((r - h)/r) vs model.md 0.7227");
    tap_close(1.0 - r * sin(phi0), 1.0 - 0.2646, 1e-4, "first-contact centre x = x_e - d, d = 0.2646 (model.md)");
    c->x[0] = th_e;
    tap_close(out(c, "sphere_clear") + 1.0, 1.0, 1e-12, "at theta_e the sphere touches the lower ground");
    tap_close(out(c, "x_cm"), 1.0 - sqrt(2 * r * h - h * h), 1e-12, "at theta_e the centre is at x_e - d");
    tap_close(out(c, "y_cm"), r, 1e-12, "at theta_e the centre is at height r");
    for (int k = 0; k < 3; k++) {
        double phi = (double[]){phi0, 0.3, -0.2}[k];
        c->x[0] = th_e + phi0 - phi;
        memset(c->u, 0, sizeof c->u);
        tap_close(out(c, "theta_ddot"), -M * g * r * sin(phi) / (I0 + M * r * r), 1e-12,
                  "edge phi=%g: inverted pendulum theta_ddot = -M g r sin phi/(I0 + M r^2)", phi);
        /* at rest the reaction is the weight minus the tangential inertia force */
        double thdd = out(c, "theta_ddot");
        tap_close(out(c, "R_n"), M * g * cos(phi), 1e-12, "edge phi=%g at rest: R_n = M g cos phi", phi);
        tap_close(out(c, "R_t"), M * g * sin(phi) + M * r * thdd, 1e-12,
                  "edge phi=%g at rest: R_t = M g sin phi + M r theta_ddot", phi);
    }
    /* quasi-static push: massless rod 0 with a frictionless tip on the lower ground holds the sphere at rest */
    for (int k = 0; k < 2; k++) {
        double phi = (double[]){phi0, 0.4}[k], z = 0.45;
        c->x[0] = th_e + phi0 - phi;
        tldr_model_destroy(&c->m);
        c->p.phase = z - c->x[0]; /* put rod 0 at zeta = z */
        if (!make(c, TLDR_SUPPORT_EDGE)) break;
        c->x[0] = th_e + phi0 - phi;
        c->x[2] = (h + r * cos(phi)) / cos(z) - r;
        double lam = M * g * r * sin(phi) / (r * sin(phi) + (h + r * cos(phi)) * tan(z));
        memset(c->u, 0, sizeof c->u);
        c->u[4] = lam; /* lambda_0 (K = 4) */
        tap_close(out(c, "gap_0") + 1.0, 1.0, 1e-12, "quasi-static phi=%g: tip on the lower ground", phi);
        tap_ok(fabs(out(c, "theta_ddot")) < 1e-12, "quasi-static phi=%g: lambda = %.4f N holds the pivot (theta_ddot %.2g)",
               phi, lam, out(c, "theta_ddot"));
    }
    tldr_model_destroy(&c->m);
    /* CoG over the edge with massive rods */
    base_params(&c->p, 4, 0.3);
    c->p.phase = 0.4;
    if (!make(c, TLDR_SUPPORT_EDGE)) { free(c); return; }
    double phi = 0.2, mtot = M + 4 * 0.3, s = 0;
    c->x[0] = th_e + phi0 - phi;
    for (int i = 0; i < 4; i++) {
        c->x[2 + i] = 0.02 * (i + 1);
        s += (c->p.rho0 + c->x[2 + i]) * sin(c->x[0] + c->p.phase + TLDR_TWO_PI * i / 4);
    }
    tap_close(out(c, "x_cm") - c->p.x_e, -r * sin(phi) - 0.3 / mtot * s, 1e-12,
              "CoG over edge: x_cm - x_e = -r sin phi - (m_r/m_tot) sum rho_i sin zeta_i");
    tldr_model_destroy(&c->m);
    free(c);
}

static double urand(unsigned long long *s, double lo, double hi)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * (double)(*s >> 11) / 9007199254740992.0;
}

/* dE/dt along f = actuator power + tip-force power + sphere-friction power (+ rolling resistance in R). */
static void power_identity(void)
{
    static const char *mn[] = {"R", "S", "E"};
    for (int mode = 0; mode < 3; mode++) {
        ctx *c = calloc(1, sizeof *c);
        const int K = 4;
        base_params(&c->p, K, 0.3);
        c->p.rho0 = 0.33;
        c->p.phase = 0.1;
        c->p.c_r = mode == TLDR_SUPPORT_ROLL ? 0.05 : 0.0;
        c->p.omega_eps = 0.3;
        if (!make(c, (tldr_support_mode)mode)) { free(c); continue; }
        const int nx = c->m.nx, nz = tldr_model_nz(&c->m);
        const int iE = nx + tldr_model_find(&c->m, TLDR_VAR_OUTPUT, "energy");
        const int iP = nx + tldr_model_find(&c->m, TLDR_VAR_OUTPUT, "power");
        const int igap = nx + tldr_model_find(&c->m, TLDR_VAR_OUTPUT, "gap_0");
        const int ivt = nx + tldr_model_find(&c->m, TLDR_VAR_OUTPUT, "vt_0");
        unsigned long long seed = 99 + (unsigned)mode;
        double worst = 0, worst_slip = 0;
        for (int n = 0; n < 200; n++) {
            for (int k = 0; k < nx; k++) c->x[k] = urand(&seed, -1.0, 1.0);
            c->x[0] *= 6.0;
            for (int k = 0; k < K; k++) c->x[2 + k] = urand(&seed, 0.0, 0.2);
            for (int k = 0; k < c->m.nu; k++) c->u[k] = urand(&seed, -30.0, 30.0);
            c->m.ops->eval(&c->m, c->x, c->u, c->y, NULL);
            c->m.ops->jac(&c->m, c->x, c->u, c->J, NULL);
            double dEdt = 0, contact = 0, scale = fabs(c->y[iP]);
            for (int j = 0; j < nx; j++) dEdt += c->J[(size_t)iE * nz + j] * c->y[j];
            for (int i = 0; i < K; i++) {
                double gdot = 0; /* vertical tip velocity = d gap/dt */
                for (int j = 0; j < nx; j++) gdot += c->J[(size_t)(igap + i) * nz + j] * c->y[j];
                double pw = c->u[K + i] * gdot + c->u[2 * K + i] * c->y[ivt + i];
                contact += pw;
                scale += fabs(pw);
            }
            if (mode == TLDR_SUPPORT_SLIP) {
                double ps = c->u[3 * K] * (c->x[3 + 2 * K] - c->p.r * c->x[1]);
                double e = fabs(ps - c->y[nx + tldr_model_find(&c->m, TLDR_VAR_OUTPUT, "slip_power")]);
                if (e > worst_slip) worst_slip = e;
                contact += ps;
            }
            if (mode == TLDR_SUPPORT_ROLL) {
                double Ns = c->y[nx + tldr_model_find(&c->m, TLDR_VAR_OUTPUT, "N_s")];
                contact -= c->p.c_r * c->p.r * Ns * tanh(c->x[1] / c->p.omega_eps) * c->x[1];
            }
            double e = fabs(dEdt - c->y[iP] - contact) / (1.0 + scale);
            if (e > worst) worst = e;
        }
        if (mode == TLDR_SUPPORT_SLIP)
            tap_ok(worst_slip < 1e-12, "mode S: slip_power = T_s (x_dot - r theta_dot) (worst %.3g W)", worst_slip);
        tap_ok(worst < 1e-12, "mode %s: dE/dt = sum F ldot + contact power at 200 random points (worst rel %.3g)",
               mn[mode], worst);
        tldr_model_destroy(&c->m);
        free(c);
    }
}

/* The plain functions agree with hand-computed energy and CoM at rest, and with the outputs. */
static void plain_functions(void)
{
    ctx *c = calloc(1, sizeof *c);
    base_params(&c->p, 3, 0.2);
    c->p.x0 = 0.5;
    if (!make(c, TLDR_SUPPORT_ROLL)) { free(c); return; }
    const tldr_consistent_params *p = &c->p;
    c->x[0] = 0.7;
    double V = p->M * p->g * p->r, mx = p->M * (p->x0 + p->r * 0.7), my = p->M * p->r;
    for (int i = 0; i < 3; i++) {
        c->x[2 + i] = 0.03 * i;
        double z = 0.7 + TLDR_TWO_PI * i / 3, rho = p->rho0 + c->x[2 + i];
        V += p->m_r * p->g * (p->r - rho * cos(z));
        mx += p->m_r * (p->x0 + p->r * 0.7 - rho * sin(z));
        my += p->m_r * (p->r - rho * cos(z));
    }
    double E, KE, xc, yc, Ts, Ns;
    tldr_error err;
    int ok = tldr_consistent_energy(&c->m, c->x, &E, &KE, &err) == TLDR_OK;
    tap_ok(ok && fabs(E - V) < 1e-12 && KE == 0.0, "energy at rest = potential %.9f J (got %.9f, kinetic %g)", V, E,
           KE);
    ok = tldr_consistent_com(&c->m, c->x, &xc, &yc, &err) == TLDR_OK;
    tap_ok(ok && fabs(xc - mx / 25.6) < 1e-12 && fabs(yc - my / 25.6) < 1e-12, "CoM (%.9f, %.9f) m by hand (%.9f, %.9f)",
           xc, yc, mx / 25.6, my / 25.6);
    ok = tldr_consistent_support_force(&c->m, c->x, c->u, &Ts, &Ns, &err) == TLDR_OK;
    double Ts_o = out(c, "T_s"), Ns_o = out(c, "N_s");
    tap_ok(ok && Ts == Ts_o && Ns == Ns_o, "support force (%.6f, %.6f) N = outputs T_s, N_s", Ts, Ns);
    tap_ok(tldr_consistent_output(&c->m, c->x, c->u, "nope", &E, &err) == TLDR_ERR_INVALID &&
               strstr(err.msg, "nope") != NULL, "unknown output name rejected: %s", err.msg);
    tldr_model_destroy(&c->m);
    free(c);
}

int main(void)
{
    sample_table();
    paper_special_cases();
    edge_relations();
    power_identity();
    plain_functions();
    return tap_done();
}
