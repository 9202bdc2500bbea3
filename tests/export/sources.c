#include "sources.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- smooth10: analytic, with a phase boundary (force jump) and an impact (velocity jump, force jump) ---- */

#define S10_T0 0.5
#define S10_TF 4.5
#define S10_T1 1.7234567 /* phase boundary */
#define S10_T2 3.0312347 /* edge impact */

static const double s10_event_t[2] = {S10_T2, S10_T1}; /* out of order on purpose: the builder sorts */
static const char *const s10_event_what[2] = {"edge impact", "phase boundary"};

static int s10_phase(double t, int side)
{
    if (t < S10_T1 || (t == S10_T1 && side < 0)) return 0;
    if (t < S10_T2 || (t == S10_T2 && side < 0)) return 1;
    return 2;
}

static tldr_status s10_eval(void *ctx, double t, int side, tldr_export_sample *out, tldr_error *err)
{
    (void)ctx;
    (void)err;
    const int ph = s10_phase(t, side);
    out->phase = ph;
    out->theta_rad = 0.4 * (t - S10_T0) + 0.05 * sin(t);
    for (int i = 0; i < 10; i++) {
        const double w = 1.0 + 0.15 * i, phi = 0.7 * i, kink = 0.02 * ((i % 3) - 1);
        const double after = ph == 2 ? t - S10_T2 : 0.0;
        out->l_m[i] = 0.05 + 0.03 * sin(w * (t - S10_T0) + phi) + kink * after;
        out->ldot_mps[i] = 0.03 * w * cos(w * (t - S10_T0) + phi) + (ph == 2 ? kink : 0.0);
        out->force_N[i] = 20.0 + 15.0 * sin((0.8 + 0.1 * i) * t + 0.3 * i) + (ph >= 1 ? 4.0 : 0.0) -
                          (ph == 2 ? 3.0 * cos(t) : 0.0);
        out->contact[i] = (unsigned char)(ph == i % 3);
    }
    return TLDR_OK;
}

void smooth10_source(tldr_export_source *src)
{
    memset(src, 0, sizeof *src);
    src->name = "smooth10";
    src->rods = 10;
    src->t0_s = S10_T0;
    src->tf_s = S10_TF;
    src->nevents = 2;
    src->event_t_s = s10_event_t;
    src->event_what = s10_event_what;
    src->l_max_m = 0.1;
    src->v_max_mps = 0.1;
    src->f_max_N = 50.0;
    src->eval = s10_eval;
}

/* ---- fast: a 50 ms ramp ---- */

static tldr_status fast_eval(void *ctx, double t, int side, tldr_export_sample *out, tldr_error *err)
{
    (void)ctx;
    (void)side;
    (void)err;
    const double x = (t - 1.0) / 0.05, th = tanh(x), sech2 = 1.0 - th * th;
    out->phase = 0;
    out->theta_rad = 0.1 * t;
    for (int i = 0; i < 2; i++) {
        const double sign = i ? -1.0 : 1.0;
        out->l_m[i] = 0.05 + sign * 0.005 * th;
        out->ldot_mps[i] = sign * 0.005 * sech2 / 0.05;
        out->force_N[i] = 25.0 + sign * 20.0 * th;
        out->contact[i] = (unsigned char)(i == 0);
    }
    return TLDR_OK;
}

void fast_source(tldr_export_source *src)
{
    memset(src, 0, sizeof *src);
    src->name = "fast";
    src->rods = 2;
    src->t0_s = 0.0;
    src->tf_s = 2.0;
    src->l_max_m = 0.1;
    src->v_max_mps = 0.1;
    src->f_max_N = 50.0;
    src->eval = fast_eval;
}

/* ---- the obstacle climb's reference schedule ---- */

#define PLAN_MAX_ROWS 4096
#define PLAN_GAP_CONTACT_M 1e-4 /* tip within 0.1 mm of the ground: expected on it */

struct plan_csv {
    int rows, rods;
    double *t, *theta, *theta_dot;
    int *phase;
    double *l, *ldot, *ldd, *force, *gap; /* rows * rods */
    double event_t[8];
    const char *event_what[8];
};

void plan_csv_free(plan_csv *p)
{
    if (!p) return;
    free(p->t);
    free(p->theta);
    free(p->theta_dot);
    free(p->phase);
    free(p->l);
    free(p->ldot);
    free(p->ldd);
    free(p->force);
    free(p->gap);
    free(p);
}

static int column(char **names, int n, const char *want)
{
    for (int i = 0; i < n; i++)
        if (strcmp(names[i], want) == 0) return i;
    return -1;
}

/* The interval [row a, row a+1] of one phase holding t: the last one starting at or before t (side +1) or before t
 * (side -1), so that at a phase boundary side -1 picks the phase that ends there. */
static int plan_interval(const plan_csv *p, double t, int side)
{
    int lo = 0, hi = p->rows - 1; /* first row a with t[a] > t (side +1) or t[a] >= t (side -1) */
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (side < 0 ? p->t[mid] < t : p->t[mid] <= t) lo = mid + 1;
        else hi = mid;
    }
    int a = lo - 1;
    if (a < 0) a = 0;
    if (a > p->rows - 2) a = p->rows - 2;
    while (a > 0 && p->phase[a] != p->phase[a + 1]) a--; /* the zero-length step between two phases */
    return a;
}

/* Trapezoid state interpolant: x(s) = x_a + h ((s - s^2/2) f_a + (s^2/2) f_b). */
static double quad(double xa, double fa, double fb, double h, double s)
{
    return xa + h * ((s - 0.5 * s * s) * fa + 0.5 * s * s * fb);
}

static tldr_status plan_eval(void *ctx, double t, int side, tldr_export_sample *out, tldr_error *err)
{
    const plan_csv *p = ctx;
    const int a = plan_interval(p, t, side), b = a + 1, K = p->rods;
    if (a < 0) return tldr_error_set(err, TLDR_ERR_INVALID, "plan: no interval at t = %g", t);
    const double h = p->t[b] - p->t[a];
    double s = (t - p->t[a]) / h;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    out->phase = p->phase[a];
    out->theta_rad = quad(p->theta[a], p->theta_dot[a], p->theta_dot[b], h, s);
    for (int i = 0; i < K; i++) {
        const int ia = a * K + i, ib = b * K + i;
        out->l_m[i] = quad(p->l[ia], p->ldot[ia], p->ldot[ib], h, s);
        out->ldot_mps[i] = quad(p->ldot[ia], p->ldd[ia], p->ldd[ib], h, s);
        out->force_N[i] = p->force[ia] + s * (p->force[ib] - p->force[ia]);
        out->contact[i] = (unsigned char)(p->gap[ia] + s * (p->gap[ib] - p->gap[ia]) <= PLAN_GAP_CONTACT_M);
    }
    return TLDR_OK;
}

tldr_status plan_csv_load(const char *path, plan_csv **plan, tldr_export_source *src, tldr_error *err)
{
    *plan = NULL;
    FILE *f = fopen(path, "r");
    if (!f) return tldr_error_set(err, TLDR_ERR_IO, "plan: cannot open %s", path);
    static char line[1 << 16];
    char *names[1024];
    int ncol = 0;
    if (!fgets(line, sizeof line, f)) {
        fclose(f);
        return tldr_error_set(err, TLDR_ERR_IO, "plan: %s is empty", path);
    }
    line[strcspn(line, "\r\n")] = '\0';
    static char header[1 << 16];
    strcpy(header, line);
    for (char *tok = strtok(header, ","); tok && ncol < 1024; tok = strtok(NULL, ",")) names[ncol++] = tok;
    int K = 0;
    char want[64];
    for (;; K++) {
        snprintf(want, sizeof want, "l_%d [m]", K);
        if (column(names, ncol, want) < 0) break;
    }
    const int ct = column(names, ncol, "t [s]"), cp = column(names, ncol, "phase"),
              cth = column(names, ncol, "theta [rad]"), cthd = column(names, ncol, "theta_dot [rad/s]");
    if (K < 1 || ct < 0 || cp < 0 || cth < 0 || cthd < 0) {
        fclose(f);
        return tldr_error_set(err, TLDR_ERR_INPUT, "plan: %s lacks t, phase, theta, theta_dot or l_0", path);
    }
    int cl[32], cv[32], ca[32], cf[32], cg[32];
    for (int i = 0; i < K; i++) {
        snprintf(want, sizeof want, "l_%d [m]", i);
        cl[i] = column(names, ncol, want);
        snprintf(want, sizeof want, "ldot_%d [m/s]", i);
        cv[i] = column(names, ncol, want);
        snprintf(want, sizeof want, "ldd_%d [m/s^2]", i);
        ca[i] = column(names, ncol, want);
        snprintf(want, sizeof want, "F_%d [N]", i);
        cf[i] = column(names, ncol, want);
        snprintf(want, sizeof want, "gap_%d [m]", i);
        cg[i] = column(names, ncol, want);
        if (cv[i] < 0 || ca[i] < 0 || cf[i] < 0 || cg[i] < 0) {
            fclose(f);
            return tldr_error_set(err, TLDR_ERR_INPUT, "plan: %s lacks a column of rod %d", path, i);
        }
    }
    plan_csv *p = calloc(1, sizeof *p);
    p->rods = K;
    p->t = calloc(PLAN_MAX_ROWS, sizeof *p->t);
    p->theta = calloc(PLAN_MAX_ROWS, sizeof *p->theta);
    p->theta_dot = calloc(PLAN_MAX_ROWS, sizeof *p->theta_dot);
    p->phase = calloc(PLAN_MAX_ROWS, sizeof *p->phase);
    p->l = calloc((size_t)PLAN_MAX_ROWS * K, sizeof *p->l);
    p->ldot = calloc((size_t)PLAN_MAX_ROWS * K, sizeof *p->ldot);
    p->ldd = calloc((size_t)PLAN_MAX_ROWS * K, sizeof *p->ldd);
    p->force = calloc((size_t)PLAN_MAX_ROWS * K, sizeof *p->force);
    p->gap = calloc((size_t)PLAN_MAX_ROWS * K, sizeof *p->gap);
    double *val = calloc((size_t)ncol, sizeof *val);
    while (p->rows < PLAN_MAX_ROWS && fgets(line, sizeof line, f)) {
        int c = 0;
        for (char *q = line; c < ncol; c++) {
            val[c] = strtod(q, &q);
            if (*q != ',') break;
            q++;
        }
        const int r = p->rows++;
        p->t[r] = val[ct];
        p->phase[r] = (int)val[cp];
        p->theta[r] = val[cth];
        p->theta_dot[r] = val[cthd];
        for (int i = 0; i < K; i++) {
            p->l[r * K + i] = val[cl[i]];
            p->ldot[r * K + i] = val[cv[i]];
            p->ldd[r * K + i] = val[ca[i]];
            p->force[r * K + i] = val[cf[i]];
            p->gap[r * K + i] = val[cg[i]];
        }
    }
    free(val);
    fclose(f);
    memset(src, 0, sizeof *src);
    for (int r = 1; r < p->rows; r++)
        if (p->phase[r] != p->phase[r - 1] && src->nevents < 8) {
            p->event_t[src->nevents] = p->t[r];
            p->event_what[src->nevents++] = "edge impact";
        }
    src->name = "obstacle";
    src->rods = K;
    src->t0_s = p->t[0];
    src->tf_s = p->t[p->rows - 1];
    src->event_t_s = p->event_t;
    src->event_what = p->event_what;
    src->nknots = p->rows; /* every collocation point is a candidate knot */
    src->knot_t_s = p->t;
    src->l_max_m = 0.1; /* problems/obstacle.yaml: stroke, max_speed, max_force */
    src->v_max_mps = 0.2;
    src->f_max_N = 50.0;
    src->eval = plan_eval;
    src->ctx = p;
    *plan = p;
    return TLDR_OK;
}
