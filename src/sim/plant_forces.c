/* plant_forces.c — the plant's force elements and their exact derivatives (docs/simulation.md, "Forces").
 *
 * Every contact is a Hunt–Crossley spring–damper N = k delta^n (1 + c delta_dot), clamped at 0 (a contact never pulls),
 * with smooth Coulomb friction T = -mu N v_t / sqrt(v_t^2 + v_eps^2) along the tangent t = (n_y, -n_x) of the unit
 * normal n (pointing from the terrain into the robot). A force f = N n + T t on the robot at a point P(q) with
 * velocity v = J_P(q) qdot enters as the generalized force Q = J_P^T f, so Q^T qdot = f . v exactly: the energy
 * identities of the plant hold to round-off. The derivative of Q is J_P^T df/dz + (dJ_P^T/dz) f. */
#include <math.h>
#include <string.h>

#include "sim/plant_internal.h"

typedef struct law {
    double N, N_d, N_dd;   /* normal force and its derivatives by delta and delta_dot */
    double T, T_N, T_v;    /* friction force and its derivatives by N and v_t */
    double U, diss;        /* stored elastic energy, dissipated power (<= 0) */
} law;

static double pow_n(double x, double n)
{
    if (n == 1.5) return x * sqrt(x);
    if (n == 1.0) return x;
    if (n == 2.0) return x * x;
    return pow(x, n);
}

static void contact_law(const tldr_plant *pl, double k, double c, double delta, double delta_dot, double vt,
                        double mu, law *o)
{
    memset(o, 0, sizeof *o);
    if (!(delta > 0.0)) return;
    const double n = pl->n_exp, dn = pow_n(delta, n), el = k * dn, damp = 1.0 + c * delta_dot;
    o->U = el * delta / (n + 1.0);
    if (damp > 0.0) {
        o->N = el * damp;
        o->N_d = n * el / delta * damp;
        o->N_dd = el * c;
    }
    /* the normal force's power -N delta_dot is the elastic -d U/dt = -el delta_dot plus this dissipation */
    o->diss = -(o->N - el) * delta_dot;
    if (mu > 0.0) {
        const double e2 = pl->v_eps * pl->v_eps, s = sqrt(vt * vt + e2), sig = vt / s, dsig = e2 / (s * s * s);
        o->T = -mu * o->N * sig;
        o->T_N = -mu * sig;
        o->T_v = -mu * o->N * dsig;
    }
}

static void contact_clear(tldr_plant_contact *co, double gap, double mu)
{
    co->gap_m = gap;
    co->delta_m = 0.0;
    co->normal_speed = 0.0;
    co->vt_mps = 0.0;
    co->N = co->T = co->U_J = 0.0;
    co->mu = mu;
}

static void contact_store(tldr_plant_contact *co, const law *L, double delta, double delta_dot, double vt,
                          tldr_plant_eval *ev)
{
    co->delta_m = delta;
    co->normal_speed = delta_dot;
    co->vt_mps = vt;
    co->N = L->N;
    co->T = L->T;
    co->U_J = L->U;
    ev->P_diss_W += L->diss;
    ev->P_fric_W += L->T * vt;
}

/* ---- rod tips --------------------------------------------------------------------------------------------------
 * P = C + s u with s = r + l_i; v = Cdot + s thd u' + ldot u; J_P columns (X, Y, theta, l_i) = (e_x, e_y, s u', u).
 * A face of the terrain has a constant normal n and penetration delta = c0 - n.P. */
static void tip_face(tldr_plant *pl, int i, const double *y, double nx, double ny, double delta,
                     tldr_plant_contact *co, tldr_plant_eval *ev, int jac)
{
    const int n = pl->n;
    const double thd = y[n + 2], l = y[3 + i], ld = y[n + 3 + i], s = pl->p.r + l;
    const double ux = -pl->sz[i], uy = -pl->cz[i], upx = -pl->cz[i], upy = pl->sz[i];
    const double vx = y[n] + s * thd * upx + ld * ux, vy = y[n + 1] + s * thd * upy + ld * uy;
    const double tx = ny, ty = -nx;
    const double ddot = -(nx * vx + ny * vy), vt = tx * vx + ty * vy;
    law L;
    contact_law(pl, pl->k_c, pl->c_c, delta, ddot, vt, co->mu, &L);
    contact_store(co, &L, delta, ddot, vt, ev);
    const double fx = L.N * nx + L.T * tx, fy = L.N * ny + L.T * ty;
    const double uf = ux * fx + uy * fy, upf = upx * fx + upy * fy;
    pl->Q[0] += fx;
    pl->Q[1] += fy;
    pl->Q[2] += s * upf;
    pl->Q[3 + i] += uf;
    if (!jac || L.N == 0.0) return;
    /* local variables: X, Y, theta, l_i, Xdot, Ydot, theta_dot, ldot_i */
    const int col[8] = {0, 1, 2, 3 + i, n, n + 1, n + 2, n + 3 + i};
    const double Pz[2][8] = {{1, 0, s * upx, ux, 0, 0, 0, 0}, {0, 1, s * upy, uy, 0, 0, 0, 0}};
    const double vz[2][8] = {{0, 0, -s * thd * ux + ld * upx, thd * upx, 1, 0, s * upx, ux},
                             {0, 0, -s * thd * uy + ld * upy, thd * upy, 0, 1, s * upy, uy}};
    for (int z = 0; z < 8; z++) {
        const double dz = -(nx * Pz[0][z] + ny * Pz[1][z]);
        const double ddz = -(nx * vz[0][z] + ny * vz[1][z]);
        const double dvt = tx * vz[0][z] + ty * vz[1][z];
        const double Nz = L.N_d * dz + L.N_dd * ddz, Tz = L.T_N * Nz + L.T_v * dvt;
        const double fzx = nx * Nz + tx * Tz, fzy = ny * Nz + ty * Tz;
        PLANT_A(pl, 0, col[z]) += fzx;
        PLANT_A(pl, 1, col[z]) += fzy;
        PLANT_A(pl, 2, col[z]) += s * (upx * fzx + upy * fzy);
        PLANT_A(pl, 3 + i, col[z]) += ux * fzx + uy * fzy;
    }
    /* dJ_P^T/dz f: d(s u'.f)/dtheta = -s u.f, d(s u'.f)/dl = u'.f, d(u.f)/dtheta = u'.f */
    PLANT_A(pl, 2, 2) += -s * uf;
    PLANT_A(pl, 2, 3 + i) += upf;
    PLANT_A(pl, 3 + i, 2) += upf;
}

/* Signed distance of a point to the step block {x >= x_e, y <= h}; inside, *face is the nearer face (0 front, 1 top). */
static double block_distance(const tldr_plant *pl, double px, double py, int *face)
{
    const double xe = pl->p.x_e, h = pl->p.h;
    if (px >= xe && py <= h) { /* inside or on the boundary (then the depth is 0) */
        const double df = px - xe, dt = h - py;
        *face = df < dt ? 0 : 1;
        return -(df < dt ? df : dt);
    }
    *face = -1;
    if (px >= xe) return py - h;
    if (py <= h) return xe - px;
    return hypot(xe - px, py - h);
}

/* ---- the shell -------------------------------------------------------------------------------------------------
 * The contact point is the shell's material point C - r n, with velocity v = Cdot - r thd t (t = (n_y, -n_x)), so
 * delta_dot = -n.Cdot and v_t = t.Cdot - r thd; Q = (f_x, f_y, -r T). With D = |C - Qc| the distance from the centre
 * to the closest terrain point Qc, delta = r - D and dD/dC = n. At a corner n = (C - Qc)/D turns with C:
 * dn/dC = (I - n n^T)/D; on a face it is constant. */
static void shell_contact(tldr_plant *pl, const double *y, double nx, double ny, double D, int corner,
                          tldr_plant_contact *co, tldr_plant_eval *ev, int jac)
{
    const int n = pl->n;
    const double r = pl->p.r, cdx = y[n], cdy = y[n + 1], thd = y[n + 2];
    const double tx = ny, ty = -nx, delta = r - D;
    const double ddot = -(nx * cdx + ny * cdy), vt = tx * cdx + ty * cdy - r * thd;
    law L;
    contact_law(pl, pl->k_c, pl->c_c, delta, ddot, vt, co->mu, &L);
    contact_store(co, &L, delta, ddot, vt, ev);
    pl->Q[0] += L.N * nx + L.T * tx;
    pl->Q[1] += L.N * ny + L.T * ty;
    pl->Q[2] += -r * L.T;
    if (!jac || L.N == 0.0) return;
    double nC[2][2] = {{0, 0}, {0, 0}}, tC[2][2];
    if (corner) {
        nC[0][0] = (1.0 - nx * nx) / D;
        nC[0][1] = nC[1][0] = -nx * ny / D;
        nC[1][1] = (1.0 - ny * ny) / D;
    }
    for (int j = 0; j < 2; j++) {
        tC[0][j] = nC[1][j];
        tC[1][j] = -nC[0][j];
    }
    const double nv[2] = {nx, ny}, tv[2] = {tx, ty};
    for (int j = 0; j < 2; j++) { /* X, Y */
        const double dz = -nv[j];
        const double ddz = -(nC[0][j] * cdx + nC[1][j] * cdy);
        const double dvt = tC[0][j] * cdx + tC[1][j] * cdy;
        const double Nz = L.N_d * dz + L.N_dd * ddz, Tz = L.T_N * Nz + L.T_v * dvt;
        PLANT_A(pl, 0, j) += nx * Nz + tx * Tz + L.N * nC[0][j] + L.T * tC[0][j];
        PLANT_A(pl, 1, j) += ny * Nz + ty * Tz + L.N * nC[1][j] + L.T * tC[1][j];
        PLANT_A(pl, 2, j) += -r * Tz;
    }
    for (int j = 0; j < 3; j++) { /* Xdot, Ydot, theta_dot */
        const double ddz = j < 2 ? -nv[j] : 0.0, dvt = j < 2 ? tv[j] : -r;
        const double Nz = L.N_dd * ddz, Tz = L.T_N * Nz + L.T_v * dvt;
        PLANT_A(pl, 0, n + j) += nx * Nz + tx * Tz;
        PLANT_A(pl, 1, n + j) += ny * Nz + ty * Tz;
        PLANT_A(pl, 2, n + j) += -r * Tz;
    }
}

/* Closest feature of the step block to the centre: top face, front face or the corner (x_e, h). */
static double shell_step_feature(const tldr_plant *pl, const double *y, double *nx, double *ny, int *corner)
{
    const double X = y[0], Y = y[1], xe = pl->p.x_e, h = pl->p.h;
    *corner = 0;
    if (X >= xe) { *nx = 0.0; *ny = 1.0; return Y - h; }
    if (Y <= h) { *nx = -1.0; *ny = 0.0; return xe - X; }
    const double dx = X - xe, dy = Y - h, D = hypot(dx, dy);
    *nx = dx / D;
    *ny = dy / D;
    *corner = 1;
    return D;
}

/* ---- actuators and end stops ----------------------------------------------------------------------------------- */

/* Share of F_max available in the direction of motion at rod speed v (torque–speed line above v_max). */
static double speed_share(const tldr_plant *pl, double v, double *dshare)
{
    const double v1 = pl->v_max, v2 = pl->v_max * (1.0 + pl->band);
    *dshare = 0.0;
    if (v <= v1) return 1.0;
    if (v >= v2) return 0.0;
    *dshare = -1.0 / (v2 - v1);
    return (v2 - v) / (v2 - v1);
}

static void actuator(tldr_plant *pl, int i, const double *y, const tldr_sim_setpoint *sp, tldr_plant_eval *ev,
                     int jac)
{
    const int n = pl->n;
    const double l = y[3 + i], ld = y[n + 3 + i];
    double Fc, Fc_l = 0.0, Fc_ld = 0.0;
    if (pl->force_only) {
        Fc = sp->F_N;
    } else {
        /* The position sensor reads the rod against its stops: a stop compressed by a load (l < 0 or l > l_max) is
         * the structure's compliance, which the loop does not see (it reads 0 or l_max and no motion). */
        const int free_rod = l > 0.0 && l < pl->p.l_max;
        const double lm = fmin(fmax(l, 0.0), pl->p.l_max), vm = free_rod ? ld : 0.0;
        const double lr = fmin(fmax(sp->l_m, 0.0), pl->p.l_max), vr = fmin(fmax(sp->v_mps, -pl->v_max), pl->v_max);
        Fc = pl->kp * (lr - lm) + pl->kd * (vr - vm) + sp->F_N;
        Fc_l = free_rod ? -pl->kp : 0.0;
        Fc_ld = free_rod ? -pl->kd : 0.0;
    }
    double dhi, dlo;
    const double hi = pl->F_max * speed_share(pl, ld, &dhi), lo = -pl->F_max * speed_share(pl, -ld, &dlo);
    double F = Fc, F_l = Fc_l, F_ld = Fc_ld;
    int sat = 0;
    if (Fc > hi) { F = hi; F_l = 0.0; F_ld = pl->F_max * dhi; sat = 1; }
    else if (Fc < lo) { F = lo; F_l = 0.0; F_ld = pl->F_max * dlo; sat = 1; }
    ev->F[i] = F;
    ev->F_cmd[i] = Fc;
    ev->saturated[i] = sat;
    ev->P_act_W += F * ld;
    pl->Q[3 + i] += F;
    if (jac) {
        PLANT_A(pl, 3 + i, 3 + i) += F_l;
        PLANT_A(pl, 3 + i, n + 3 + i) += F_ld;
    }
}

static void end_stops(tldr_plant *pl, int i, const double *y, tldr_plant_eval *ev, int jac)
{
    const int n = pl->n;
    const double l = y[3 + i], ld = y[n + 3 + i];
    double F = 0.0, F_l = 0.0, F_ld = 0.0;
    law L;
    if (l < 0.0) { /* retracted past 0: pushes outward */
        contact_law(pl, pl->k_s, pl->c_s, -l, -ld, 0.0, 0.0, &L);
        F = L.N; F_l = -L.N_d; F_ld = -L.N_dd;
    } else if (l > pl->p.l_max) { /* extended past the stroke: pushes inward */
        contact_law(pl, pl->k_s, pl->c_s, l - pl->p.l_max, ld, 0.0, 0.0, &L);
        F = -L.N; F_l = -L.N_d; F_ld = -L.N_dd;
    } else {
        memset(&L, 0, sizeof L);
    }
    ev->F_stop[i] = F;
    ev->U_stop_J += L.U;
    ev->P_diss_W += L.diss;
    pl->Q[3 + i] += F;
    if (jac) {
        PLANT_A(pl, 3 + i, 3 + i) += F_l;
        PLANT_A(pl, 3 + i, n + 3 + i) += F_ld;
    }
}

/* ---- assembly -------------------------------------------------------------------------------------------------- */

void tldr_plant_forces(tldr_plant *pl, const double *y, const tldr_sim_setpoint *sp, tldr_plant_eval *ev, int jac)
{
    const double r = pl->p.r, Y = y[1];
    ev->P_act_W = ev->P_diss_W = ev->P_fric_W = ev->U_stop_J = 0.0;
    for (int i = 0; i < pl->K; i++) {
        actuator(pl, i, y, &sp[i], ev, jac);
        end_stops(pl, i, y, ev, jac);
    }
    /* shell on the ground (the whole line y = 0: under the step it is inside the block anyway) */
    tldr_plant_contact *cg = &ev->c[TLDR_PLANT_SHELL_GROUND];
    contact_clear(cg, Y - r, pl->p.mu_s);
    if (Y < r) shell_contact(pl, y, 0.0, 1.0, Y, 0, cg, ev, jac);
    tldr_plant_contact *cs = &ev->c[TLDR_PLANT_SHELL_STEP];
    if (pl->has_step) {
        double nx, ny;
        int corner;
        const double D = shell_step_feature(pl, y, &nx, &ny, &corner);
        contact_clear(cs, D - r, pl->p.mu_E);
        if (D < r) shell_contact(pl, y, nx, ny, D, corner, cs, ev, jac);
    } else {
        contact_clear(cs, 1.0, pl->p.mu_E);
    }
    for (int i = 0; i < pl->K; i++) {
        const double s = r + y[3 + i], px = y[0] - s * pl->sz[i], py = y[1] - s * pl->cz[i];
        tldr_plant_contact *tg = &ev->c[tldr_plant_tip_ground(i)], *ts = &ev->c[tldr_plant_tip_step(i)];
        contact_clear(tg, py, pl->p.mu_t);
        if (py < 0.0) tip_face(pl, i, y, 0.0, 1.0, -py, tg, ev, jac);
        if (pl->has_step) {
            int face;
            const double d = block_distance(pl, px, py, &face);
            contact_clear(ts, d, pl->p.mu_t);
            if (d < 0.0) {
                if (face == 0) tip_face(pl, i, y, -1.0, 0.0, -d, ts, ev, jac);
                else tip_face(pl, i, y, 0.0, 1.0, -d, ts, ev, jac);
            }
        } else {
            contact_clear(ts, 1.0, pl->p.mu_t);
        }
    }
}

void tldr_plant_contact_gaps(const tldr_plant *pl, const double *y, double *g)
{
    const double r = pl->p.r;
    g[TLDR_PLANT_SHELL_GROUND] = y[1] - r;
    g[TLDR_PLANT_SHELL_STEP] = 1.0;
    if (pl->has_step) {
        double nx, ny;
        int corner;
        g[TLDR_PLANT_SHELL_STEP] = shell_step_feature(pl, y, &nx, &ny, &corner) - r;
    }
    for (int i = 0; i < pl->K; i++) {
        const double s = r + y[3 + i], px = y[0] - s * pl->sz[i], py = y[1] - s * pl->cz[i];
        int face;
        g[tldr_plant_tip_ground(i)] = py;
        g[tldr_plant_tip_step(i)] = pl->has_step ? block_distance(pl, px, py, &face) : 1.0;
    }
}
