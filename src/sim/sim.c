/* sim.c — the replay: CVODES BDF with a dense direct solver and the plant's analytic Jacobian, root functions for
 * every contact and end stop (gap = 0) and for the task's goal, quadratures for the energy balance and the time at
 * the force limit. The run takes single internal steps (CV_ONE_STEP): after each one the verification observes the
 * step's end state (extrema of impacts are seen at the integrator's own resolution), and the output rows at the
 * requested rate are interpolated from CVODES's dense output. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "sim/sim_internal.h"

/* ---- creation ------------------------------------------------------------------------------------------------ */

static tldr_status check_task(const tldr_sim_task *t, const tldr_consistent_params *p, tldr_error *err)
{
    if (t->kind != TLDR_SIM_ROLL && t->kind != TLDR_SIM_CLIMB)
        return tldr_error_set(err, TLDR_ERR_INVALID, "sim task: kind %d is neither roll nor climb", (int)t->kind);
    if (!(t->t_final_s > 0.0) || !isfinite(t->t_final_s))
        return tldr_error_set(err, TLDR_ERR_INVALID, "sim task: t_final = %g s must be > 0", t->t_final_s);
    if (t->start_on_edge && t->kind != TLDR_SIM_CLIMB)
        return tldr_error_set(err, TLDR_ERR_INVALID, "sim task: start_on_edge needs a climb");
    double v[8] = {t->target_rad, t->margin_m, t->theta0_rad, t->theta_dot0_radps,
                   t->X0_m, t->Y0_m, t->X_dot0_mps, t->Y_dot0_mps};
    for (int k = 0; k < 8; k++)
        if (!isfinite(v[k])) return tldr_error_set(err, TLDR_ERR_INVALID, "sim task: non-finite initial value");
    for (int i = 0; i < p->K; i++)
        if (!isfinite(t->l0_m[i]) || !isfinite(t->ldot0_mps[i]))
            return tldr_error_set(err, TLDR_ERR_INVALID, "sim task: rod %d: non-finite initial extension or speed", i);
    return TLDR_OK;
}

tldr_status tldr_sim_create(tldr_sim **out, const tldr_consistent_params *robot, const tldr_sim_settings *settings,
                            const tldr_sim_task *task, tldr_error *err)
{
    if (!out || !robot || !settings || !task) return tldr_error_set(err, TLDR_ERR_INVALID, "sim: NULL argument");
    *out = NULL;
    tldr_status st = tldr_consistent_params_check(robot, err);
    if (st != TLDR_OK) return tldr_error_prefix(err, "sim: ");
    if (!(robot->m_r > 0.0))
        return tldr_error_set(err, TLDR_ERR_INVALID,
                              "sim: robot.rods.moving_mass = %g kg: the plant needs m_r > 0 (each rod's moving mass "
                              "is a degree of freedom; use a small value such as 1e-4 kg for a light rod)", robot->m_r);
    if ((st = check_task(task, robot, err)) != TLDR_OK) return st;
    tldr_sim *sim = calloc(1, sizeof *sim);
    if (!sim) return tldr_error_set(err, TLDR_ERR_NOMEM, "sim: out of memory");
    if ((st = tldr_sim_settings_resolve(settings, robot, &sim->set, err)) != TLDR_OK) {
        free(sim);
        return st;
    }
    sim->robot = *robot;
    sim->task = *task;
    tldr_plant_init(&sim->plant, robot, &sim->set, task->kind == TLDR_SIM_CLIMB);
    sim->ny = sim->plant.ny;
    sim->nc = sim->plant.nc;
    sim->nroots = sim->nc + 1; /* every contact's gap, and the goal */
    sim->nquad = 3 + robot->K;
    sim->t_end = task->t_final_s + sim->set.settle_s;
    sim->ncols = sim_ncols(sim);
    /* about one row per output period plus events; grows in the run loop if needed */
    sim->cap = (size_t)(sim->t_end * sim->set.output_rate_hz) + 64;
    sim->rows = malloc(sim->cap * (size_t)sim->ncols * sizeof(double));
    if (!sim->rows) {
        const size_t cap = sim->cap;
        free(sim);
        return tldr_error_set(err, TLDR_ERR_NOMEM, "sim: out of memory for %zu output rows", cap);
    }
    *out = sim;
    return TLDR_OK;
}

void tldr_sim_free(tldr_sim *sim)
{
    if (!sim) return;
    free(sim->rows);
    free(sim);
}

const tldr_sim_verification *tldr_sim_get_verification(const tldr_sim *sim)
{
    return sim && sim->ran ? &sim->ver : NULL;
}

const tldr_sim_settings *tldr_sim_get_settings(const tldr_sim *sim) { return sim ? &sim->set : NULL; }

int tldr_sim_state_size(const tldr_sim *sim) { return sim ? sim->ny : 0; }

tldr_status tldr_sim_initial_state(const tldr_sim *sim, double *y, tldr_error *err)
{
    if (!sim || !y) return tldr_error_set(err, TLDR_ERR_INVALID, "sim: NULL argument");
    if (!sim->ran) return tldr_error_set(err, TLDR_ERR_INVALID, "sim: no run yet");
    memcpy(y, sim->y0, sizeof(double) * (size_t)sim->ny);
    return TLDR_OK;
}

tldr_status tldr_sim_final_state(const tldr_sim *sim, double *y, tldr_error *err)
{
    if (!sim || !y) return tldr_error_set(err, TLDR_ERR_INVALID, "sim: NULL argument");
    if (!sim->ran) return tldr_error_set(err, TLDR_ERR_INVALID, "sim: no run yet");
    memcpy(y, sim->yend, sizeof(double) * (size_t)sim->ny);
    return TLDR_OK;
}

/* ---- inputs -------------------------------------------------------------------------------------------------- */

static int fetch_setpoints(tldr_sim *sim, double t)
{
    if (sim->cb_failed) return -1;
    tldr_error e = {TLDR_OK, ""};
    if (sim->sp_fn(sim->sp_ctx, t, sim->sp_raw, &e) != TLDR_OK) {
        sim->cb_failed = 1;
        sim->cb_err = e;
        if (sim->cb_err.code == TLDR_OK) sim->cb_err.code = TLDR_ERR_INVALID;
        tldr_error_prefix(&sim->cb_err, "sim: setpoints at t = %.6g s: ", t);
        return -1;
    }
    for (int i = 0; i < sim->plant.K; i++) {
        const tldr_sim_setpoint *p = &sim->sp_raw[i];
        if (!isfinite(p->l_m) || !isfinite(p->v_mps) || !isfinite(p->F_N)) {
            sim->cb_failed = 1;
            tldr_error_set(&sim->cb_err, TLDR_ERR_NUMERIC, "sim: setpoint of rod %d at t = %.6g s is not finite", i, t);
            return -1;
        }
    }
    sim->sp_t = t;
    sim->sp_valid = 1;
    return 0;
}

const tldr_sim_setpoint *sim_setpoints(tldr_sim *sim, double t)
{
    const double tp = sim->task.t_final_s, te = t < tp ? t : tp;
    if (!sim->holding && !(sim->sp_valid && sim->sp_t == te) && fetch_setpoints(sim, te) != 0) return NULL;
    if (sim->cb_failed) return NULL;
    return sim->sp_raw;
}

tldr_status sim_plan_at(tldr_sim *sim, double t, tldr_error *err)
{
    sim->plan_valid = 0;
    if (!sim->plan_fn || t > sim->task.t_final_s) return TLDR_OK;
    tldr_error e = {TLDR_OK, ""};
    if (sim->plan_fn(sim->plan_ctx, t, &sim->plan, &e) != TLDR_OK) {
        if (err) *err = e;
        if (e.code == TLDR_OK) e.code = TLDR_ERR_INVALID;
        tldr_error_prefix(err, "sim: plan at t = %.6g s: ", t);
        return e.code;
    }
    sim->plan_valid = 1;
    return TLDR_OK;
}

double sim_total_energy(tldr_sim *sim, const double *y, const tldr_sim_setpoint *sp)
{
    double T, V;
    tldr_plant_rhs(&sim->plant, y, sp, &sim->ev);
    tldr_plant_energy(&sim->plant, y, &T, &V);
    double U = sim->ev.U_stop_J;
    for (int c = 0; c < sim->nc; c++) U += sim->ev.c[c].U_J;
    return T + V + U;
}

/* ---- CVODES callbacks ---------------------------------------------------------------------------------------- */

static int cv_rhs(sunrealtype t, N_Vector Y, N_Vector Yd, void *ud)
{
    tldr_sim *sim = ud;
    const double *y = N_VGetArrayPointer(Y);
    double *yd = N_VGetArrayPointer(Yd);
    const tldr_sim_setpoint *sp = sim_setpoints(sim, t);
    if (!sp) return -1;
    const int n = sim->plant.n;
    /* a non-positive-definite M or a NaN is recoverable: CVODES retries with a smaller step */
    if (tldr_plant_rhs(&sim->plant, y, sp, &sim->ev) != 0) return 1;
    memcpy(yd, y + n, sizeof(double) * (size_t)n);
    memcpy(yd + n, sim->ev.qdd, sizeof(double) * (size_t)n);
    return 0;
}

static int cv_jac(sunrealtype t, N_Vector Y, N_Vector fy, SUNMatrix J, void *ud, N_Vector t1, N_Vector t2,
                  N_Vector t3)
{
    (void)fy; (void)t1; (void)t2; (void)t3;
    tldr_sim *sim = ud;
    const tldr_sim_setpoint *sp = sim_setpoints(sim, t);
    if (!sp) return -1;
    return tldr_plant_jacobian(&sim->plant, N_VGetArrayPointer(Y), sp, SM_DATA_D(J)) == 0 ? 0 : 1;
}

static double goal_value(tldr_sim *sim, const double *y)
{
    if (sim->task.kind == TLDR_SIM_ROLL) return y[2] - sim->task.target_rad;
    double xcm;
    tldr_plant_com(&sim->plant, y, &xcm, NULL);
    return xcm - (sim->robot.x_e + sim->task.margin_m);
}

static int cv_roots(sunrealtype t, N_Vector Y, sunrealtype *g, void *ud)
{
    (void)t;
    tldr_sim *sim = ud;
    const double *y = N_VGetArrayPointer(Y);
    tldr_plant_gaps(&sim->plant, y, g);
    g[sim->nc] = goal_value(sim, y);
    return 0;
}

static int cv_quad(sunrealtype t, N_Vector Y, N_Vector Qd, void *ud)
{
    tldr_sim *sim = ud;
    const tldr_sim_setpoint *sp = sim_setpoints(sim, t);
    if (!sp) return -1;
    if (tldr_plant_rhs(&sim->plant, N_VGetArrayPointer(Y), sp, &sim->ev) != 0) return 1;
    double *q = N_VGetArrayPointer(Qd);
    q[0] = sim->ev.P_act_W;
    q[1] = sim->ev.P_diss_W;
    q[2] = sim->ev.P_fric_W;
    for (int i = 0; i < sim->plant.K; i++) q[3 + i] = sim->ev.saturated[i] ? 1.0 : 0.0;
    return 0;
}

static void cv_err(int code, const char *module, const char *function, char *msg, void *ud)
{
    (void)code;
    tldr_sim *sim = ud;
    snprintf(sim->cv_msg, sizeof sim->cv_msg, "%s/%s: %s", module, function, msg);
}

/* ---- recording ----------------------------------------------------------------------------------------------- */

static tldr_status record_row(tldr_sim *sim, double t, const double *y, int event, tldr_error *err)
{
    if (sim->nrows == sim->cap) {
        size_t cap = sim->cap * 2;
        double *r = realloc(sim->rows, cap * (size_t)sim->ncols * sizeof(double));
        if (!r) return tldr_error_set(err, TLDR_ERR_NOMEM, "sim: out of memory for %zu output rows", cap);
        sim->rows = r;
        sim->cap = cap;
    }
    const tldr_sim_setpoint *sp = sim_setpoints(sim, t);
    if (!sp) {
        if (err) *err = sim->cb_err;
        return sim->cb_err.code;
    }
    const int n = sim->plant.n, K = sim->plant.K;
    double *row = &sim->rows[sim->nrows * (size_t)sim->ncols];
    const double E = sim_total_energy(sim, y, sp); /* also evaluates sim->ev */
    row[0] = t;
    memcpy(row + sim_col_q(sim), y, sizeof(double) * (size_t)(2 * n));
    for (int c = 0; c < sim->nc; c++) {
        row[sim_col_contact(sim, c)] = sim->ev.c[c].N;
        row[sim_col_contact(sim, c) + 1] = sim->ev.c[c].T;
    }
    for (int i = 0; i < K; i++) {
        const double lr = fmin(fmax(sp[i].l_m, 0.0), sim->robot.l_max);
        row[sim_col_rod(sim, i)] = sim->ev.F[i];
        row[sim_col_rod(sim, i) + 1] = lr;
        row[sim_col_rod(sim, i) + 2] = lr - y[3 + i];
    }
    double *x = row + sim_col_extra(sim);
    tldr_plant_com(&sim->plant, y, &x[SIM_X_XCM], &x[SIM_X_YCM]);
    x[SIM_X_ENERGY] = E;
    tldr_status st = sim_plan_at(sim, t, err);
    if (st != TLDR_OK) return st;
    x[SIM_X_THETA_PLAN] = sim->plan_valid ? sim->plan.theta_rad : NAN;
    x[SIM_X_SUPPORT_PLAN] = sim->plan_valid ? sim->plan.support_N : NAN;
    x[SIM_X_EVENT] = event;
    for (int i = 0; i < K; i++) x[SIM_X_LPLAN + i] = sim->plan_valid ? sim->plan.l_m[i] : NAN;
    sim->nrows++;
    return TLDR_OK;
}

/* Approach speed -d gap/dt of contact c at state y (gaps depend on q only: central difference along qdot). */
static double approach_speed(tldr_sim *sim, const double *y, int c)
{
    const int n = sim->plant.n;
    const double h = 1e-6;
    double yp[SIM_MAX_NY], ym[SIM_MAX_NY], gp[TLDR_PLANT_MAX_CONTACTS], gm[TLDR_PLANT_MAX_CONTACTS];
    memcpy(yp, y, sizeof(double) * (size_t)sim->ny);
    memcpy(ym, y, sizeof(double) * (size_t)sim->ny);
    for (int i = 0; i < n; i++) {
        yp[i] += h * y[n + i];
        ym[i] -= h * y[n + i];
    }
    tldr_plant_gaps(&sim->plant, yp, gp);
    tldr_plant_gaps(&sim->plant, ym, gm);
    return -(gp[c] - gm[c]) / (2.0 * h);
}

/* ---- the run ------------------------------------------------------------------------------------------------- */

typedef struct cv_objects {
    SUNContext ctx;
    void *cv;
    N_Vector y, yq, atol, ytmp;
    SUNMatrix A;
    SUNLinearSolver LS;
} cv_objects;

static void cv_free(cv_objects *o)
{
    if (o->cv) CVodeFree(&o->cv);
    if (o->LS) SUNLinSolFree(o->LS);
    if (o->A) SUNMatDestroy(o->A);
    if (o->y) N_VDestroy(o->y);
    if (o->yq) N_VDestroy(o->yq);
    if (o->atol) N_VDestroy(o->atol);
    if (o->ytmp) N_VDestroy(o->ytmp);
    if (o->ctx) SUNContext_Free(&o->ctx);
}

static tldr_status cv_setup(tldr_sim *sim, cv_objects *o, tldr_error *err)
{
    const int ny = sim->ny, n = sim->plant.n;
    const tldr_sim_integrator_settings *is = &sim->set.integrator;
    if (SUNContext_Create(NULL, &o->ctx) != 0) return tldr_error_set(err, TLDR_ERR_NOMEM, "sim: SUNContext_Create");
    o->y = N_VNew_Serial(ny, o->ctx);
    o->ytmp = N_VNew_Serial(ny, o->ctx);
    o->atol = N_VNew_Serial(ny, o->ctx);
    o->yq = N_VNew_Serial(sim->nquad, o->ctx);
    o->A = SUNDenseMatrix(ny, ny, o->ctx);
    o->cv = CVodeCreate(CV_BDF, o->ctx);
    if (!o->y || !o->ytmp || !o->atol || !o->yq || !o->A || !o->cv)
        return tldr_error_set(err, TLDR_ERR_NOMEM, "sim: out of memory for the integrator");
    o->LS = SUNLinSol_Dense(o->y, o->A, o->ctx);
    if (!o->LS) return tldr_error_set(err, TLDR_ERR_NOMEM, "sim: out of memory for the linear solver");
    memcpy(N_VGetArrayPointer(o->y), sim->y0, sizeof(double) * (size_t)ny);
    double *at = N_VGetArrayPointer(o->atol);
    for (int i = 0; i < n; i++) {
        at[i] = is->atol_position_m;
        at[n + i] = is->atol_velocity_mps;
    }
    at[2] = is->atol_position_m / sim->robot.r;
    at[n + 2] = is->atol_velocity_mps / sim->robot.r;
    N_VConst(0.0, o->yq);
    int rc = CVodeSetErrHandlerFn(o->cv, cv_err, sim);
    rc |= CVodeInit(o->cv, cv_rhs, 0.0, o->y);
    rc |= CVodeSVtolerances(o->cv, is->rtol, o->atol);
    rc |= CVodeSetUserData(o->cv, sim);
    rc |= CVodeSetLinearSolver(o->cv, o->LS, o->A);
    rc |= CVodeSetJacFn(o->cv, cv_jac);
    rc |= CVodeSetMaxStep(o->cv, is->max_step_s);
    rc |= CVodeSetMaxNumSteps(o->cv, is->max_steps);
    rc |= CVodeRootInit(o->cv, sim->nroots, cv_roots);
    rc |= CVodeSetNoInactiveRootWarn(o->cv);
    rc |= CVodeQuadInit(o->cv, cv_quad, o->yq);
    rc |= CVodeSetStopTime(o->cv, sim->t_end);
    if (rc != 0) return tldr_error_set(err, TLDR_ERR_NUMERIC, "sim: CVODES setup failed: %s", sim->cv_msg);
    return TLDR_OK;
}

/* Adds the evaluation counters of the current CVODES run (they restart at every CVodeReInit). */
static void count_evals(void *cv, long *nfe, long *nje)
{
    long a = 0, b = 0;
    CVodeGetNumRhsEvals(cv, &a);
    CVodeGetNumJacEvals(cv, &b);
    *nfe += a;
    *nje += b;
}

static double next_hold_time(const tldr_sim *sim, double t)
{
    const double h = sim->set.actuator.hold_s;
    double k = floor(t / h + 1e-9) + 1.0;
    return k * h;
}

tldr_status tldr_sim_run(tldr_sim *sim, tldr_sim_setpoint_fn setpoints, void *setpoint_ctx, tldr_sim_plan_fn plan,
                         void *plan_ctx, tldr_error *err)
{
    if (!sim || !setpoints) return tldr_error_set(err, TLDR_ERR_INVALID, "sim run: NULL simulator or setpoint callback");
    if (sim->ran) return tldr_error_set(err, TLDR_ERR_INVALID, "sim run: a simulator runs once (create another)");
    const clock_t c0 = clock();
    sim->sp_fn = setpoints;
    sim->sp_ctx = setpoint_ctx;
    sim->plan_fn = plan;
    sim->plan_ctx = plan_ctx;
    sim->nrows = 0;
    sim->holding = 0;
    tldr_status st = sim_initial_state(sim, err);
    if (st != TLDR_OK) return st;
    const int hold = sim->set.actuator.hold_s > 0.0;
    if (hold) {
        if (fetch_setpoints(sim, 0.0) != 0) {
            if (err) *err = sim->cb_err;
            return sim->cb_err.code;
        }
        sim->holding = 1;
    }
    cv_objects o;
    memset(&o, 0, sizeof o);
    if ((st = cv_setup(sim, &o, err)) != TLDR_OK) { cv_free(&o); return st; }

    const tldr_sim_setpoint *sp0 = sim_setpoints(sim, 0.0);
    if (!sp0) { if (err) *err = sim->cb_err; cv_free(&o); return sim->cb_err.code; }
    sim->E0_J = sim_total_energy(sim, sim->y0, sp0);
    sim_verify_begin(sim);
    if ((st = record_row(sim, 0.0, sim->y0, 1, err)) != TLDR_OK) { cv_free(&o); return st; }
    if ((st = sim_plan_at(sim, 0.0, err)) != TLDR_OK) { cv_free(&o); return st; }
    tldr_plant_rhs(&sim->plant, sim->y0, sp0, &sim->ev);
    sim_verify_observe(sim, 0.0, sim->y0);

    const double dt_out = 1.0 / sim->set.output_rate_hz;
    long k_out = 1;
    double t = 0.0, tstop = hold ? fmin(next_hold_time(sim, 0.0), sim->t_end) : sim->t_end;
    if (hold) CVodeSetStopTime(o.cv, tstop);
    int completed = 1, rootsfound[TLDR_PLANT_MAX_CONTACTS + 1];
    char reason[320] = "";
    long steps = 0, root_events = 0, restarts = 0, nfe_sum = 0, nje_sum = 0;
    double *yv = N_VGetArrayPointer(o.y);
    while (t < sim->t_end) {
        int flag = CVode(o.cv, sim->t_end, o.y, &t, CV_ONE_STEP);
        if (sim->cb_failed) {
            if (err) *err = sim->cb_err;
            cv_free(&o);
            return sim->cb_err.code;
        }
        if (flag < 0) {
            completed = 0;
            snprintf(reason, sizeof reason, "integration stopped at t = %.4f s (CVODES %d: %.200s)", t, flag,
                     sim->cv_msg);
            break;
        }
        if (++steps > sim->set.integrator.max_steps) {
            completed = 0;
            snprintf(reason, sizeof reason, "integration stopped at t = %.4f s: more than %ld steps", t,
                     sim->set.integrator.max_steps);
            break;
        }
        /* output rows inside the step just taken */
        while (k_out * dt_out < t - 1e-12) {
            const double to = k_out * dt_out;
            if (CVodeGetDky(o.cv, to, 0, o.ytmp) == CV_SUCCESS &&
                (st = record_row(sim, to, N_VGetArrayPointer(o.ytmp), 0, err)) != TLDR_OK) {
                cv_free(&o);
                return st;
            }
            k_out++;
        }
        const tldr_sim_setpoint *sp = sim_setpoints(sim, t);
        if (!sp) { if (err) *err = sim->cb_err; cv_free(&o); return sim->cb_err.code; }
        if ((st = sim_plan_at(sim, t, err)) != TLDR_OK) { cv_free(&o); return st; }
        tldr_plant_rhs(&sim->plant, yv, sp, &sim->ev);
        sim_verify_observe(sim, t, yv);
        int event = 0;
        if (flag == CV_ROOT_RETURN) {
            CVodeGetRootInfo(o.cv, rootsfound);
            for (int c = 0; c < sim->nc; c++)
                if (rootsfound[c])
                    sim_verify_contact_event(sim, c, rootsfound[c] < 0 ? -1 : 1, t,
                                             rootsfound[c] < 0 ? approach_speed(sim, yv, c) : 0.0);
            if (rootsfound[sim->nroots - 1] > 0) sim_verify_goal(sim, t);
            event = 1;
            root_events++;
            /* A gap that creeps through zero can be exactly 0.0 at the located root; CVODES then finds it "at and very
             * near" the next step's start and stops (CV_ILL_INPUT). Restarting here marks it inactive until it moves
             * away. The right-hand side is continuous there, so nothing else changes. */
            double g[TLDR_PLANT_MAX_CONTACTS + 1];
            cv_roots(t, o.y, g, sim);
            int stuck = 0;
            for (int c = 0; c < sim->nroots; c++) stuck |= g[c] == 0.0;
            if (stuck) {
                double tq;
                count_evals(o.cv, &nfe_sum, &nje_sum);
                CVodeGetQuad(o.cv, &tq, o.yq);
                CVodeReInit(o.cv, t, o.y);
                CVodeQuadReInit(o.cv, o.yq);
                restarts++;
            }
        }
        int on_output = fabs(k_out * dt_out - t) <= 1e-12;
        if (on_output) k_out++; /* the step ended on an output time: its own state is that row */
        if (on_output || event || t >= sim->t_end)
            if ((st = record_row(sim, t, yv, event || t >= sim->t_end, err)) != TLDR_OK) { cv_free(&o); return st; }
        if (flag == CV_TSTOP_RETURN && hold && t < sim->t_end) {
            /* a new setpoint sample: the right-hand side jumps, so restart the integrator there */
            double qv[3 + TLDR_SIM_MAX_RODS];
            double tq;
            CVodeGetQuad(o.cv, &tq, o.yq);
            count_evals(o.cv, &nfe_sum, &nje_sum);
            memcpy(qv, N_VGetArrayPointer(o.yq), sizeof(double) * (size_t)sim->nquad);
            if (fetch_setpoints(sim, fmin(t, sim->task.t_final_s)) != 0) {
                if (err) *err = sim->cb_err;
                cv_free(&o);
                return sim->cb_err.code;
            }
            CVodeReInit(o.cv, t, o.y);
            memcpy(N_VGetArrayPointer(o.yq), qv, sizeof(double) * (size_t)sim->nquad);
            CVodeQuadReInit(o.cv, o.yq);
            restarts++;
            tstop = fmin(next_hold_time(sim, t), sim->t_end);
            CVodeSetStopTime(o.cv, tstop);
        }
    }
    double tq;
    CVodeGetQuad(o.cv, &tq, o.yq);
    memcpy(sim->yend, yv, sizeof(double) * (size_t)sim->ny);
    count_evals(o.cv, &nfe_sum, &nje_sum);
    sim_verify_finish(sim, t, yv, N_VGetArrayPointer(o.yq), completed, reason);
    sim->ver.steps = steps;
    sim->ver.rhs_evals = nfe_sum;
    sim->ver.jac_evals = nje_sum;
    sim->ver.root_events = root_events;
    sim->ver.restarts = restarts;
    cv_free(&o);
    sim->ran = 1;
    sim->ver.cpu_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
    return TLDR_OK;
}
