/* The plant's analytic Jacobian against central finite differences of its right-hand side, at random states where
 * contacts (shell on ground and step corner, tips on ground, step face and top), end stops, friction and saturated
 * actuators are all active. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "sim/plant.h"
#include "tap.h"

static uint64_t rng = 0x1234567ull;
static double urand(double a, double b)
{
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return a + (b - a) * (double)(rng >> 11) * 0x1.0p-53;
}

typedef struct worst {
    double err;
    int state, row, col;
    int active_contacts;
} worst;

/* pushing contacts by kind: shell-ground, shell-step, tip-ground, tip-step; and end stops */
static int kinds[5];

static void fd_check(tldr_plant *pl, const double *y, const tldr_sim_setpoint *sp, int state, worst *w)
{
    const int ny = pl->ny, n = pl->n;
    double J[2 * TLDR_PLANT_MAX_N * 2 * TLDR_PLANT_MAX_N];
    tldr_plant_eval ev, ep;
    tldr_plant_jacobian(pl, y, sp, J);
    tldr_plant_rhs(pl, y, sp, &ev);
    static double Jfd[2 * TLDR_PLANT_MAX_N * 2 * TLDR_PLANT_MAX_N], noise[2 * TLDR_PLANT_MAX_N * 2 * TLDR_PLANT_MAX_N];
    /* fourth-order central differences: the contact laws are stiff (delta^1.5 at delta ~ 1e-4 m), so the
     * truncation error of a second-order difference would dominate */
    for (int c = 0; c < ny; c++) {
        const double h = 1e-7 * (c < n ? 1.0 : fmax(1.0, fabs(y[c])));
        double f[4][2 * TLDR_PLANT_MAX_N];
        const double steps[4] = {h, -h, 2 * h, -2 * h};
        for (int k = 0; k < 4; k++) {
            double yk[2 * TLDR_PLANT_MAX_N];
            memcpy(yk, y, sizeof(double) * (size_t)ny);
            yk[c] += steps[k];
            tldr_plant_rhs(pl, yk, sp, &ep);
            for (int r = 0; r < ny; r++) f[k][r] = r < n ? yk[n + r] : ep.qdd[r - n];
        }
        for (int r = 0; r < ny; r++) {
            Jfd[r + c * ny] = (8.0 * (f[0][r] - f[1][r]) - (f[2][r] - f[3][r])) / (12.0 * h);
            /* round-off of the quotient: the accelerations are large (F_max / m_r) while some entries are small */
            const double fm = fmax(fmax(fabs(f[0][r]), fabs(f[1][r])), fmax(fabs(f[2][r]), fabs(f[3][r])));
            noise[r + c * ny] = 20.0 * 2.2e-16 * fm / h;
        }
    }
    int active = 0;
    for (int c = 0; c < pl->nc; c++) {
        active += ev.c[c].N > 0.0;
        if (ev.c[c].N > 0.0) kinds[c < 2 ? c : 2 + (c - 2) % 2]++;
    }
    for (int i = 0; i < pl->K; i++) kinds[4] += ev.F_stop[i] != 0.0;
    for (int r = 0; r < ny; r++) {
        double scale = 0.0;
        for (int c = 0; c < ny; c++) scale = fmax(scale, fabs(Jfd[r + c * ny]));
        for (int c = 0; c < ny; c++) {
            const double e = fmax(0.0, fabs(J[r + c * ny] - Jfd[r + c * ny]) - noise[r + c * ny]) / (scale + 1e-12);
            if (e > w->err) *w = (worst){e, state, r, c, active};
        }
    }
}

static void setup(tldr_plant *pl, int K, int has_step, int force_only)
{
    tldr_consistent_params p;
    tldr_consistent_params_default(&p);
    p.K = K;
    p.phase = 0.13;
    p.m_r = 0.3;
    p.rho0 = 0.32; /* != r so rho and the tip radius differ */
    p.g = 1.62;
    p.x_e = 1.0;
    p.h = 0.06;
    p.mu_t = 0.4;
    tldr_sim_settings s, rs;
    tldr_sim_settings_default(&s);
    s.actuator.force_only = force_only;
    tldr_sim_settings_resolve(&s, &p, &rs, NULL);
    tldr_plant_init(pl, &p, &rs, has_step);
}

/* A random state near the step: the shell touches the ground and the corner (or, with on_top, the step's top), rods
 * at random extensions (some past their stops), everything moving. States within 2e-5 m of a contact's or stop's
 * onset are drawn again: there delta^1.5 bends too sharply for any finite difference of step 1e-7. */
static void random_state(tldr_plant *pl, double *y, tldr_sim_setpoint *sp, int on_top)
{
    const int n = pl->n, K = pl->K;
    const double r = pl->p.r, h = pl->p.h, d = sqrt(2 * r * h - h * h);
    for (;;) {
        y[0] = on_top ? pl->p.x_e + urand(-0.05, 0.2) : pl->p.x_e - d + urand(-2e-3, 1e-3);
        y[1] = r + (on_top ? h : 0.0) + urand(-8e-4, 1e-4);
        y[2] = urand(-3.2, 3.2);
        for (int i = 0; i < K; i++) y[3 + i] = urand(0.0, pl->p.l_max);
        for (int k = 2; k < n; k++) y[n + k] = urand(-0.3, 0.3);
        for (int i = 0; i < K; i++) { /* about a third of the rods sit on an end stop, pressing slowly */
            const double u = urand(0.0, 1.0);
            if (u < 0.33) {
                y[3 + i] = u < 0.16 ? -urand(2e-5, 2e-4) : pl->p.l_max + urand(2e-5, 2e-4);
                y[n + 3 + i] = urand(-0.005, 0.005);
            }
        }
        y[n] = urand(-0.01, 0.01); /* slow normal approach: most contacts push (fast rebounds clamp them to 0) */
        y[n + 1] = urand(-0.01, 0.01);
        double g[TLDR_PLANT_MAX_CONTACTS];
        tldr_plant_gaps(pl, y, g);
        int near = 0;
        for (int c = 0; c < pl->nc; c++) near |= fabs(g[c]) < 2e-5;
        for (int i = 0; i < K; i++) near |= fabs(y[3 + i]) < 2e-5 || fabs(y[3 + i] - pl->p.l_max) < 2e-5;
        if (!near) break;
    }
    for (int i = 0; i < K; i++)
        sp[i] = (tldr_sim_setpoint){urand(-0.01, 0.11), urand(-0.15, 0.15), urand(-60, 60)};
}

int main(void)
{
    const int Ks[3] = {1, 4, 10};
    int all_kinds[5] = {0};
    for (int kk = 0; kk < 3; kk++) {
        for (int fo = 0; fo < 2; fo++) {
            tldr_plant pl;
            setup(&pl, Ks[kk], 1, fo);
            worst w = {0, -1, -1, -1, 0};
            double y[2 * TLDR_PLANT_MAX_N];
            tldr_sim_setpoint sp[TLDR_SIM_MAX_RODS];
            int contacts = 0;
            memset(kinds, 0, sizeof kinds);
            (void)contacts;
            for (int s = 0; s < 200; s++) {
                random_state(&pl, y, sp, s % 4 == 1);
                worst ws = {0, -1, -1, -1, 0};
                fd_check(&pl, y, sp, s, &ws);
                contacts += ws.active_contacts;
                if (ws.err > w.err) w = ws;
            }
            tap_ok(w.err < 1e-5, "K = %d%s: analytic Jacobian vs central differences at 200 states: worst %.2e "
                   "(state %d, row %d, col %d); %d active contacts in all", Ks[kk], fo ? " (force actuators)" : "",
                   w.err, w.state, w.row, w.col, contacts);
            tap_diag("K = %d%s: pushing contacts: shell-ground %d, shell-step %d, tip-ground %d, tip-step %d, "
                     "end stops %d", Ks[kk], fo ? " (force actuators)" : "", kinds[0], kinds[1], kinds[2], kinds[3],
                     kinds[4]);
            for (int k = 0; k < 5; k++) all_kinds[k] += kinds[k];
        }
    }
    tap_ok(all_kinds[0] > 100 && all_kinds[1] > 100 && all_kinds[2] > 100 && all_kinds[3] > 50 && all_kinds[4] > 100,
           "the states exercise every force element: shell-ground %d, shell-step %d, tip-ground %d, tip-step %d, "
           "end stops %d", all_kinds[0], all_kinds[1], all_kinds[2], all_kinds[3], all_kinds[4]);
    return tap_done();
}
