/* Task `roll` with the consistent rod model (mode R), scheduled sequencing: one phase per schedule entry.
 *
 * Phase j, pusher s = entry[j] (or none):
 *   gap_s = 0 (path equality: its tip stays on the ground, so l_s follows theta), lambda_s >= 0, T_s = mu_t lambda_s,
 *   vt_s <= 0 (at gap = 0, vt = -r theta_dot tan^2 zeta: the tip slides backward, where T = +mu_t lambda is the
 *   Coulomb force on the robot; vt <= 0 is theta_dot >= 0);
 *   every other rod: lambda_i = T_i = 0 (control bounds), gap_i >= 0, its tip-cone row dropped (0 = 0).
 * No complementarity, so the relaxed outputs tldr_rod_phase_constraints registers (lamgap_i, lam_vt_i) are unbounded
 * here and rep->nrelaxed is cleared: a single solve, no homotopy. Everything else (limits, N_s >= 0, the sphere
 * cone, objective, regulariser, scales) is the contact-implicit roll's, phase by phase. Phases are linked by
 * continuity of every state. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/rod_phase.h"
#include "app/solve_scheduled.h"
#include "model/consistent_implicit.h"
#include "core/constants.h"


typedef struct pass {
    double theta; /* roll angle at which the rod is straight down (zeta = 0) [rad] */
    int rod;
} pass;

static int by_theta(const void *a, const void *b)
{
    const double d = ((const pass *)a)->theta - ((const pass *)b)->theta;
    return (d > 0) - (d < 0);
}

/* zeta_max for flat ground: the stroke's reach, acos(r / (r + l_max)). */
static double zeta_max_of(const tldr_problem *p)
{
    return acos(p->robot.radius_m / (p->robot.radius_m + p->robot.rods.stroke_m));
}

tldr_status tldr_schedule_derive(const tldr_problem *p, int *entry, int *n, tldr_error *err)
{
    if (p->task.type != TLDR_TASK_ROLL || p->model != TLDR_MODEL_CONSISTENT)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: a derived schedule needs task roll with model consistent",
                              p->source_path);
    const int K = p->robot.rods.count;
    const double target = p->task.target_roll_given ? p->task.target_roll_rad : p->task.distance_m / p->robot.radius_m;
    const double zmax = zeta_max_of(p), tol = 1e-9;
    /* passes under the centre at theta in [0, target + zeta_max): the roll's pushers, then the brake candidate */
    pass ps[4 * TLDR_MAX_SCHEDULE];
    int np = 0;
    for (int i = 0; i < K; i++) {
        double alpha = p->robot.rods.phase_rad + TLDR_TWO_PI * i / K;
        double th = fmod(-alpha, TLDR_TWO_PI);
        if (th < -tol) th += TLDR_TWO_PI;
        if (th > TLDR_TWO_PI - tol) th -= TLDR_TWO_PI;
        if (fabs(th) <= tol) th = 0.0;
        if (th - TLDR_TWO_PI > -zmax) th -= TLDR_TWO_PI; /* already in its window at the start, and within reach */
        for (; th < target + zmax; th += TLDR_TWO_PI) {
            if (np == (int)(sizeof ps / sizeof ps[0]))
                return tldr_error_set(err, TLDR_ERR_INPUT, "%s: the roll passes more than %d rods under the centre; "
                                      "give contact.schedule or split the roll", p->source_path, TLDR_MAX_SCHEDULE);
            ps[np++] = (pass){th, i};
        }
    }
    qsort(ps, (size_t)np, sizeof ps[0], by_theta);
    int m = 0;
    /* only a rod straight down has its retracted tip on the ground at the start; any other first pusher extends
     * during a coast first */
    if (np == 0 || ps[0].theta != 0.0) entry[m++] = TLDR_SCHEDULE_NONE;
    int k = 0;
    for (; k < np && ps[k].theta < target - tol; k++) {
        if (m == TLDR_MAX_SCHEDULE)
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s: the derived schedule has more than %d entries; give "
                                  "contact.schedule or split the roll", p->source_path, TLDR_MAX_SCHEDULE);
        entry[m++] = ps[k].rod;
    }
    /* the brake: in front of the centre at the target, within reach of the stroke */
    if (p->task.end_at_rest && k < np && ps[k].theta - target < zmax && m < TLDR_MAX_SCHEDULE &&
        (m == 0 || entry[m - 1] != ps[k].rod))
        entry[m++] = ps[k].rod;
    *n = m;
    return TLDR_OK;
}

/* ---- The clock wrapper: the inner model plus one state, clock [s], with d clock/dt = 1 ----
 * Fixed-horizon objectives (min_effort, min_work) need the phase durations to sum to the horizon, and min_time's
 * horizon bounds that sum; the OCP engine bounds each duration only. A clock state, continuous across the phases,
 * from 0 at the start to (at most) the horizon at the end, is exactly that constraint. The clock is appended after the inner states, so the inner state, control and
 * output indices are unchanged (tldr_consistent_ix_* and tldr_consistent_iu_* stay valid). Work buffers are
 * allocated once at creation, so evaluation does not allocate. */
typedef struct clock_data {
    const tldr_model *inner;
    double *J, *H, *w; /* inner Jacobian, Hessian and weights */
    unsigned char *mask;
} clock_data;

/* Index in the wrapper's z = (x, clock, u) of the inner z index j. */
static int clock_col(const tldr_model *in, int j) { return j < in->nx ? j : j + 1; }

static tldr_var_info clock_info(const tldr_model *m, tldr_var_kind kind, int i)
{
    const tldr_model *in = ((const clock_data *)m->data)->inner;
    if (kind == TLDR_VAR_STATE && i == in->nx) return (tldr_var_info){"clock", "s"};
    return in->ops->var_info(in, kind, i);
}

static tldr_status clock_eval(const tldr_model *m, const double *x, const double *u, double *y, tldr_error *err)
{
    const tldr_model *in = ((const clock_data *)m->data)->inner;
    tldr_status st = in->ops->eval(in, x, u, y, err); /* the inner model reads x[0..nx) only */
    if (st != TLDR_OK) return st;
    memmove(y + in->nx + 1, y + in->nx, sizeof(double) * (size_t)in->nc);
    y[in->nx] = 1.0;
    return TLDR_OK;
}

static tldr_status clock_jac(const tldr_model *m, const double *x, const double *u, double *J, tldr_error *err)
{
    const clock_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    tldr_status st = in->ops->jac(in, x, u, d->J, err);
    if (st != TLDR_OK) return st;
    memset(J, 0, sizeof(double) * (size_t)(ny + 1) * (size_t)(nz + 1));
    for (int r = 0; r < ny; r++)
        for (int j = 0; j < nz; j++) J[(size_t)clock_col(in, r) * (nz + 1) + clock_col(in, j)] = d->J[(size_t)r * nz + j];
    return TLDR_OK;
}

static tldr_status clock_hess(const tldr_model *m, const double *x, const double *u, const double *w, double *H,
                              tldr_error *err)
{
    const clock_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    for (int r = 0; r < ny; r++) d->w[r] = w[clock_col(in, r)]; /* the clock row is linear: its weight drops */
    tldr_status st = in->ops->hess(in, x, u, d->w, d->H, err);
    if (st != TLDR_OK) return st;
    memset(H, 0, sizeof(double) * (size_t)(nz + 1) * (size_t)(nz + 1));
    for (int i = 0; i < nz; i++)
        for (int j = 0; j < nz; j++) H[(size_t)clock_col(in, i) * (nz + 1) + clock_col(in, j)] = d->H[(size_t)i * nz + j];
    return TLDR_OK;
}

static void clock_jac_mask(const tldr_model *m, unsigned char *mask)
{
    const clock_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in), ny = tldr_model_ny(in);
    in->ops->jac_mask(in, d->mask);
    memset(mask, 0, (size_t)(ny + 1) * (size_t)(nz + 1));
    for (int r = 0; r < ny; r++)
        for (int j = 0; j < nz; j++) mask[(size_t)clock_col(in, r) * (nz + 1) + clock_col(in, j)] = d->mask[(size_t)r * nz + j];
}

static void clock_hess_mask(const tldr_model *m, unsigned char *mask)
{
    const clock_data *d = m->data;
    const tldr_model *in = d->inner;
    const int nz = tldr_model_nz(in);
    in->ops->hess_mask(in, d->mask);
    memset(mask, 0, (size_t)(nz + 1) * (size_t)(nz + 1));
    for (int i = 0; i < nz; i++)
        for (int j = 0; j < nz; j++) mask[(size_t)clock_col(in, i) * (nz + 1) + clock_col(in, j)] = d->mask[(size_t)i * nz + j];
}

static void clock_free(tldr_model *m)
{
    clock_data *d = m->data;
    if (!d) return;
    free(d->J);
    free(d->H);
    free(d->w);
    free(d->mask);
    free(d);
}

static const tldr_model_ops clock_ops = {
    .name = "clock",
    .var_info = clock_info,
    .eval = clock_eval,
    .jac = clock_jac,
    .hess = clock_hess,
    .jac_mask = clock_jac_mask,
    .hess_mask = clock_hess_mask,
    .free_data = clock_free,
};

/* Wraps `inner` (borrowed: must outlive out). */
static tldr_status clock_model_create(tldr_model *out, const tldr_model *inner, tldr_error *err)
{
    const size_t nz = (size_t)tldr_model_nz(inner), ny = (size_t)tldr_model_ny(inner);
    clock_data *d = calloc(1, sizeof *d);
    if (d) {
        d->inner = inner;
        d->J = malloc(sizeof(double) * ny * nz);
        d->H = malloc(sizeof(double) * nz * nz);
        d->w = malloc(sizeof(double) * ny);
        d->mask = malloc(ny * nz > nz * nz ? ny * nz : nz * nz);
    }
    if (!d || !d->J || !d->H || !d->w || !d->mask) {
        tldr_model tmp = {&clock_ops, d, 0, 0, 0};
        clock_free(&tmp);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "clock model: out of memory (nz = %zu, ny = %zu)", nz, ny);
    }
    *out = (tldr_model){&clock_ops, d, inner->nx + 1, inner->nu, inner->nc};
    return TLDR_OK;
}

/* Extension that puts rod `rod`'s tip on flat ground at roll angle theta, clamped to the stroke (used for guesses). */
static double ground_extension(const tldr_consistent_params *cp, int rod, double theta)
{
    double z = remainder(theta + cp->phase + TLDR_TWO_PI * rod / cp->K, TLDR_TWO_PI);
    if (fabs(z) >= 1.5) return cp->l_max;
    return fmin(fmax(cp->r / cos(z) - cp->r, 0.0), cp->l_max);
}

/* The first roll angle > from at which rod `rod` is straight down (zeta = 0) [rad]. */
static double pass_after(const tldr_consistent_params *cp, int rod, double from)
{
    double th = fmod(-(cp->phase + TLDR_TWO_PI * rod / cp->K) - from, TLDR_TWO_PI);
    if (th <= 0) th += TLDR_TWO_PI;
    return from + th;
}

/* Guess of the phases' roll-angle boundaries b[0..n] (b[0] = 0, b[n] = target): a coast before a pusher ends where
 * that pusher's window opens; between two pushers the switch is at the middle of the overlap of their windows; a
 * pusher whose window opens beyond the target (the brake) takes over half-way through the remaining roll. */
static void guess_boundaries(const tldr_consistent_params *cp, const int *entry, int n, double target, double *b)
{
    const double zmax = acos(cp->r / (cp->r + cp->l_max));
    /* end of the previous pusher's window [rad] */
    double prev_end = entry[0] == TLDR_SCHEDULE_NONE ? NAN : pass_after(cp, entry[0], -zmax) + zmax;
    b[0] = 0.0;
    b[n] = target;
    for (int j = 1; j < n; j++) {
        b[j] = b[j - 1];
        const int q = entry[j];
        if (q == TLDR_SCHEDULE_NONE) continue;
        const double th = pass_after(cp, q, b[j - 1] - zmax); /* q's window that can still push */
        if (th >= target) b[j] = 0.5 * (b[j - 1] + target);
        else b[j] = fmin(fmax(isfinite(prev_end) ? 0.5 * (th + prev_end) : th, b[j - 1]), target);
        prev_end = th + zmax;
    }
}

/* Guess of phase j's duration [s]: half the time shared equally, half by roll angle, out of 10 s (min_time, as the
 * contact-implicit roll) or the horizon (fixed-time objectives; the guesses then sum to it). */
static double duration_guess(const tldr_problem *p, const double *b, int j, int n)
{
    const double total = p->objective == TLDR_OBJ_MIN_TIME ? fmin(10.0, p->horizon_s) : p->horizon_s;
    return total * (0.5 / n + 0.5 * (b[j + 1] - b[j]) / b[n]);
}

static tldr_status schedule_phase(const tldr_problem *p, const tldr_consistent_params *cp, tldr_solve_report *rep,
                                  int j, const int *entry, int n, const double *b, tldr_error *err)
{
    const int pusher = entry[j], next = j + 1 < n ? entry[j + 1] : TLDR_SCHEDULE_NONE;
    const double target = b[n];
    const int K = cp->K;
    const tldr_model *m = &rep->model;
    const double Mg = cp->M * cp->g;
    tldr_phase *ph;
    tldr_status st = tldr_ocp_add_phase(rep->ocp, m, p->transcription.intervals, &ph, err);
    if (st != TLDR_OK) return st;
    if ((st = tldr_rod_phase_constraints(p, cp, TLDR_SUPPORT_ROLL, rep, j, ph, m, err)) != TLDR_OK) return st;
    rep->nrelaxed = 0; /* no complementarity in a scheduled phase: nothing to relax */
    for (int i = 0; i < K; i++) {
        const int lg = tldr_rod_out(m, "lamgap_%d", i), lv = tldr_rod_out(m, "lam_vt_%d", i);
        const int tc = tldr_rod_out(m, "tip_cone_m_%d", i), g = tldr_rod_out(m, "gap_%d", i);
        const int vt = tldr_rod_out(m, "vt_%d", i);
        const int il = tldr_consistent_iu_lambda(K, i), it = tldr_consistent_iu_T(K, i);
        const int xl = tldr_consistent_ix_l(K, i);
        ph->c_lo[lg] = ph->c_lo[lv] = -INFINITY;
        ph->c_hi[lg] = ph->c_hi[lv] = INFINITY;
        if (i == pusher) {
            ph->c_lo[g] = ph->c_hi[g] = 0.0;
            ph->c_hi[vt] = 0.0;
            ph->c_scale[vt] = cp->v_max;
            ph->u_guess[il] = 0.1 * Mg; /* a light push; the solver finds the real one */
            ph->u_guess[it] = cp->mu_t * ph->u_guess[il];
        } else {
            ph->u_lo[il] = ph->u_hi[il] = 0.0;
            ph->u_lo[it] = ph->u_hi[it] = 0.0;
            ph->c_lo[tc] = -INFINITY;
            ph->c_hi[tc] = INFINITY;
        }
        /* guess: the pusher on the ground, the next one reaching it at the switch, the others retracted */
        ph->x_guess0[xl] = i == pusher ? ground_extension(cp, i, b[j]) : 0.0;
        ph->x_guessf[xl] = i == pusher || i == next ? ground_extension(cp, i, b[j + 1]) : 0.0;
        ph->x_guess0[tldr_consistent_ix_ldot(K, i)] = ph->x_guessf[tldr_consistent_ix_ldot(K, i)] = 0.0;
    }
    /* the sphere contact: no lift-off, inside the friction cone */
    const int ns = tldr_rod_out(m, "N_s", 0), cm = tldr_rod_out(m, "sphere_cone_m", 0);
    const int cpi = tldr_rod_out(m, "sphere_cone_p", 0);
    ph->c_lo[ns] = ph->c_lo[cm] = ph->c_lo[cpi] = 0.0;
    ph->c_scale[ns] = ph->c_scale[cm] = ph->c_scale[cpi] = Mg;
    ph->x_scale[0] = fmax(target, 1.0);
    /* durations free in [TLDR_SCHED_MIN_PHASE_S, horizon]; fixed total time through the clock state */
    double t0 = 0.0;
    for (int k = 0; k < j; k++) t0 += duration_guess(p, b, k, n);
    const double T = duration_guess(p, b, j, n);
    ph->duration_lo_s = TLDR_SCHED_MIN_PHASE_S;
    ph->duration_hi_s = p->horizon_s;
    ph->duration_guess_s = T;
    const int ic = m->nx - 1; /* the clock: total time <= horizon (min_time), = horizon (fixed-time objectives) */
    ph->x_lo[ic] = 0.0;
    ph->x_hi[ic] = p->horizon_s;
    ph->x_scale[ic] = p->horizon_s;
    ph->x_guess0[ic] = t0;
    ph->x_guessf[ic] = t0 + T;
    if (j == n - 1 && p->objective != TLDR_OBJ_MIN_TIME) ph->xf_lo[ic] = p->horizon_s;
    if (p->objective != TLDR_OBJ_MIN_TIME) ph->duration_scale_s = p->horizon_s / n;
    ph->x_guess0[0] = b[j];
    ph->x_guessf[0] = b[j + 1];
    ph->x_guess0[1] = ph->x_guessf[1] = (b[j + 1] - b[j]) / T;
    if (j == 0) { /* from rest, rods retracted */
        for (int i = 0; i < m->nx; i++) ph->x0_lo[i] = ph->x0_hi[i] = 0.0;
    } else if ((st = tldr_ocp_link_all(rep->ocp, j, err)) != TLDR_OK) {
        return st;
    }
    if (j == n - 1) { /* at the target, at rest if asked */
        ph->xf_lo[0] = ph->xf_hi[0] = target;
        if (p->task.end_at_rest) {
            ph->xf_lo[1] = ph->xf_hi[1] = 0.0;
            for (int i = 0; i < K; i++) ph->xf_lo[tldr_consistent_ix_ldot(K, i)] = ph->xf_hi[tldr_consistent_ix_ldot(K, i)] = 0.0;
        }
    }
    return TLDR_OK;
}

tldr_status tldr_task_roll_scheduled(const tldr_problem *p, const int *entry, int n, tldr_solve_report *rep,
                                     tldr_error *err)
{
    if (p->task.type != TLDR_TASK_ROLL || p->model != TLDR_MODEL_CONSISTENT)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: scheduled contact mode is for task roll with model "
                              "consistent (got task %s, model %s)", p->source_path, tldr_task_type_name(p->task.type),
                              tldr_model_kind_name(p->model));
    if (p->task.leverage_only)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: scheduled contact mode needs pushing rods; task.leverage_only "
                              "lets no rod push", p->source_path);
    if (n < 1 || n > TLDR_MAX_SCHEDULE)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: contact.schedule: %d entries (1..%d)", p->source_path, n,
                              TLDR_MAX_SCHEDULE);
    tldr_consistent_params cp;
    tldr_rod_params_of(p, &cp);
    for (int j = 0; j < n; j++)
        if (entry[j] != TLDR_SCHEDULE_NONE && (entry[j] < 0 || entry[j] >= cp.K))
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s: contact.schedule[%d] = %d is not a rod (0..%d)",
                                  p->source_path, j, entry[j], cp.K - 1);
    /* the contact-implicit roll's models (physics, products in model_b), wrapped with the clock */
    tldr_status st = tldr_rod_models_create(&cp, TLDR_SUPPORT_ROLL, p->objective == TLDR_OBJ_MIN_WORK, &rep->physics,
                                            &rep->model_b, err);
    if (st != TLDR_OK) return tldr_error_prefix(err, "%s: robot.rods: ", p->source_path);
    if ((st = clock_model_create(&rep->model, &rep->model_b, err)) != TLDR_OK) return st;
    rep->has_rods = 1;
    rep->rods = cp;
    const double target = p->task.target_roll_given ? p->task.target_roll_rad : p->task.distance_m / cp.r;
    double b[TLDR_MAX_SCHEDULE + 1];
    guess_boundaries(&cp, entry, n, target, b);
    for (int j = 0; j < n; j++) {
        st = schedule_phase(p, &cp, rep, j, entry, n, b, err);
        if (st != TLDR_OK) return tldr_error_prefix(err, "scheduled phase %d (rod %d): ", j, entry[j]);
    }
    rep->nrelaxed = 0;
    rep->nsteps = 0;
    return TLDR_OK;
}
