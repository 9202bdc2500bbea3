/* Test helper: schedule.csv as setpoints and plan (see schedule_replay.h). */
#include "schedule_replay.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Column (0-based) of a header field, or -1. */
static int find_col(char **names, int nnames, const char *want)
{
    for (int k = 0; k < nnames; k++)
        if (strcmp(names[k], want) == 0) return k;
    return -1;
}

static int split(char *line, char **out, int max)
{
    int n = 0;
    for (char *p = line; n < max;) {
        out[n++] = p;
        char *c = strchr(p, ',');
        if (!c) break;
        *c = '\0';
        p = c + 1;
    }
    char *nl = n ? strpbrk(out[n - 1], "\r\n") : NULL;
    if (nl) *nl = '\0';
    return n;
}

int sched_load(const char *path, int K, const tldr_support_mode *modes, int nmodes, sched *s, char *msg, size_t n)
{
    memset(s, 0, sizeof *s);
    FILE *f = fopen(path, "r");
    if (!f) { snprintf(msg, n, "%s: cannot open", path); return -1; }
    static char line[1 << 16], head[1 << 16];
    char *names[512], *vals[512];
    if (!fgets(head, sizeof head, f)) { fclose(f); snprintf(msg, n, "%s: empty", path); return -1; }
    const int nh = split(head, names, 512);
    char want[64];
    int c_th = find_col(names, nh, "theta [rad]"), c_thd = find_col(names, nh, "theta_dot [rad/s]");
    snprintf(want, sizeof want, "l_0 [m]");
    int c_l = find_col(names, nh, want), c_ld = find_col(names, nh, "ldot_0 [m/s]"), c_F = find_col(names, nh, "F_0 [N]");
    /* the support force follows tip_cone_p_{K-1}: N_s in modes R/S, R_n in mode E (rows of each phase keep their own
     * model's column order, the header is the first phase's) */
    snprintf(want, sizeof want, "tip_cone_p_%d [N]", K - 1);
    int c_sup = find_col(names, nh, want);
    if (c_th < 0 || c_thd < 0 || c_l < 0 || c_ld < 0 || c_F < 0 || c_sup < 0) {
        fclose(f);
        snprintf(msg, n, "%s: not a rod-model schedule", path);
        return -1;
    }
    c_sup++;
    int cap = 1024;
    s->K = K;
    s->t = malloc(sizeof(double) * cap); s->th = malloc(sizeof(double) * cap); s->thd = malloc(sizeof(double) * cap);
    s->sup = malloc(sizeof(double) * cap); s->phase = malloc(sizeof(int) * cap);
    s->l = malloc(sizeof(double) * cap * K); s->ld = malloc(sizeof(double) * cap * K); s->F = malloc(sizeof(double) * cap * K);
    while (fgets(line, sizeof line, f)) {
        const int nv = split(line, vals, 512);
        if (nv < c_sup + 1) continue;
        if (s->n == cap) { fclose(f); snprintf(msg, n, "%s: too many rows", path); return -1; }
        const int r = s->n++;
        s->t[r] = atof(vals[0]);
        s->phase[r] = atoi(vals[1]);
        s->th[r] = atof(vals[c_th]);
        s->thd[r] = atof(vals[c_thd]);
        s->sup[r] = atof(vals[c_sup]);
        for (int i = 0; i < K; i++) {
            s->l[r * K + i] = atof(vals[c_l + i]);
            s->ld[r * K + i] = atof(vals[c_ld + i]);
            s->F[r * K + i] = atof(vals[c_F + i]);
        }
    }
    fclose(f);
    for (int p = 0; p < 8; p++) s->mode[p] = p < nmodes ? modes[p] : TLDR_SUPPORT_ROLL;
    if (s->n < 2) { snprintf(msg, n, "%s: fewer than 2 rows", path); return -1; }
    return 0;
}

void sched_free(sched *s)
{
    free(s->t); free(s->th); free(s->thd); free(s->sup); free(s->phase); free(s->l); free(s->ld); free(s->F);
    memset(s, 0, sizeof *s);
}

/* Interval k (t_k <= t < t_k+1, t_k+1 > t_k) and its local time tau, h. */
static int locate(const sched *s, double t, double *tau, double *h)
{
    int lo = 0, hi = s->n - 1;
    if (t <= s->t[0]) lo = 0;
    else if (t >= s->t[hi]) lo = hi;
    else
        while (hi - lo > 1) {
            int mid = (lo + hi) / 2;
            if (s->t[mid] <= t) lo = mid;
            else hi = mid;
        }
    int k = lo;
    if (k >= s->n - 1) k = s->n - 2;
    while (k > 0 && !(s->t[k + 1] > s->t[k])) k--;
    *h = s->t[k + 1] - s->t[k];
    *tau = fmin(fmax(t - s->t[k], 0.0), *h);
    return k;
}

static void quad(double x0, double v0, double v1, double tau, double h, double *x, double *v)
{
    const double a = h > 0.0 ? (v1 - v0) / h : 0.0;
    *x = x0 + v0 * tau + 0.5 * a * tau * tau;
    *v = v0 + a * tau;
}

tldr_status sched_setpoints(void *ctx, double t, tldr_sim_setpoint *sp, tldr_error *err)
{
    (void)err;
    const sched *s = ctx;
    double tau, h;
    const int k = locate(s, t, &tau, &h), K = s->K;
    for (int i = 0; i < K; i++) {
        quad(s->l[k * K + i], s->ld[k * K + i], s->ld[(k + 1) * K + i], tau, h, &sp[i].l_m, &sp[i].v_mps);
        const double w = h > 0.0 ? tau / h : 0.0;
        sp[i].F_N = (1.0 - w) * s->F[k * K + i] + w * s->F[(k + 1) * K + i];
    }
    return TLDR_OK;
}

tldr_status sched_plan(void *ctx, double t, tldr_sim_plan_point *p, tldr_error *err)
{
    (void)err;
    const sched *s = ctx;
    double tau, h, v;
    const int k = locate(s, t, &tau, &h), K = s->K;
    quad(s->th[k], s->thd[k], s->thd[k + 1], tau, h, &p->theta_rad, &p->theta_dot_radps);
    for (int i = 0; i < K; i++) quad(s->l[k * K + i], s->ld[k * K + i], s->ld[(k + 1) * K + i], tau, h, &p->l_m[i], &v);
    const double w = h > 0.0 ? tau / h : 0.0;
    p->support_N = (1.0 - w) * s->sup[k] + w * s->sup[k + 1];
    p->phase = s->phase[k];
    p->support = s->mode[p->phase < 8 ? p->phase : 7];
    return TLDR_OK;
}
