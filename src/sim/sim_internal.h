/* The simulator's private state, shared by sim.c (integration), sim_init.c (initial state), verify.c (metrics and
 * verdict), sim_output.c (CSV, JSON) and sim_plot.c (verify.svg). */
#ifndef TLDR_SIM_SIM_INTERNAL_H
#define TLDR_SIM_SIM_INTERNAL_H

#include <stddef.h>

#include "sim/plant.h"
#include "sim/sim.h"

#define SIM_MAX_NY (2 * TLDR_PLANT_MAX_N)

/* Accumulators of the verification, updated at every internal step. */
typedef struct sim_acc {
    double t_prev, theta_prev;
    int started;
    /* rods */
    double track_first_s[TLDR_SIM_MAX_RODS];
    double sat_first_s[TLDR_SIM_MAX_RODS];
    double speed_first_s[TLDR_SIM_MAX_RODS];
    /* contacts: episodes between a contact closing and opening */
    int closed[TLDR_PLANT_MAX_CONTACTS];
    double ep_start_s[TLDR_PLANT_MAX_CONTACTS], ep_peak_N[TLDR_PLANT_MAX_CONTACTS];
    int td_fail_contact;      /* first tip touch-down faster than the limit (-1: none) */
    double td_fail_s, td_fail_mps, td_fail_peak_N;
    int td_max_contact;
    double spike_first_s;
    int spike_contact;
    /* the climb's planned impact: the shell's first contact with the step, exempt from the spike test for a window */
    int edge_impacted;
    double edge_t0_s, edge_window_s;
    double judged_max_N; /* largest normal force outside that window (the spike test's measure) */
    int judged_max_contact;
    double judged_max_s;
    /* support */
    int lifted;
    double lift_t0, liftoff_fail_s;
    int slipping;
    double slip_t0, slip_fail_s;
    double E_max_dev_J;
    double theta_max_rad, xcm_max_m;
} sim_acc;

struct tldr_sim {
    tldr_consistent_params robot;
    tldr_sim_settings set; /* resolved */
    tldr_sim_task task;
    tldr_plant plant;
    int ny, nc, nroots, nquad;
    double t_end;
    /* inputs */
    tldr_sim_setpoint_fn sp_fn;
    void *sp_ctx;
    tldr_sim_plan_fn plan_fn;
    void *plan_ctx;
    tldr_sim_setpoint sp_raw[TLDR_SIM_MAX_RODS];
    double sp_t;
    int sp_valid;
    int holding; /* sample-and-hold: sp_raw was sampled at the last hold instant */
    int cb_failed;
    tldr_error cb_err;
    char cv_msg[256];
    /* states */
    double y0[SIM_MAX_NY], yend[SIM_MAX_NY];
    double E0_J;
    /* rows of simulation.csv */
    double *rows;
    size_t nrows, cap;
    int ncols;
    /* scratch (never allocated in callbacks) */
    tldr_plant_eval ev;
    tldr_sim_plan_point plan;
    int plan_valid;
    sim_acc acc;
    tldr_sim_verification ver;
    int ran;
};

/* Row layout of the recorded samples (simulation.csv keeps this order; docs/simulation.md). */
static inline int sim_col_q(const tldr_sim *s) { (void)s; return 1; }
static inline int sim_col_qd(const tldr_sim *s) { return 1 + s->plant.n; }
static inline int sim_col_contact(const tldr_sim *s, int c) { return 1 + 2 * s->plant.n + 2 * c; }
static inline int sim_col_rod(const tldr_sim *s, int i) { return 1 + 2 * s->plant.n + 2 * s->nc + 3 * i; }
static inline int sim_col_extra(const tldr_sim *s) { return 1 + 2 * s->plant.n + 2 * s->nc + 3 * s->plant.K; }
/* extra columns: x_cm, y_cm, energy, theta_plan, support_plan, event, then l_plan_i */
enum { SIM_X_XCM = 0, SIM_X_YCM, SIM_X_ENERGY, SIM_X_THETA_PLAN, SIM_X_SUPPORT_PLAN, SIM_X_EVENT, SIM_X_LPLAN };
static inline int sim_ncols(const tldr_sim *s) { return sim_col_extra(s) + SIM_X_LPLAN + s->plant.K; }

/* Setpoints at time t (after the plan's end: its last position, zero velocity and force); NULL when the callback failed. */
const tldr_sim_setpoint *sim_setpoints(tldr_sim *sim, double t);
/* Plan at t into sim->plan (sim->plan_valid = 0 beyond the plan or without a plan); TLDR_OK or the callback's error. */
tldr_status sim_plan_at(tldr_sim *sim, double t, tldr_error *err);
/* Total energy: kinetic + gravity + the contacts' and stops' elastic energy [J]; evaluates sim->ev at (t, y). */
double sim_total_energy(tldr_sim *sim, const double *y, const tldr_sim_setpoint *sp);

/* sim_init.c: initial state with the static equilibrium of Y and the rods, into sim->y0. */
tldr_status sim_initial_state(tldr_sim *sim, tldr_error *err);

/* verify.c */
void sim_verify_begin(tldr_sim *sim);
/* After every internal step: sim->ev must hold the evaluation at (t, y), sim->plan the plan at t. */
void sim_verify_observe(tldr_sim *sim, double t, const double *y);
/* A contact's gap crossed zero at t (dir -1 closing, +1 opening); speed_mps = approach speed when closing. */
void sim_verify_contact_event(tldr_sim *sim, int c, int dir, double t, double speed_mps);
/* Goal root (theta = target, or x_cm = goal) crossed upward at t. */
void sim_verify_goal(tldr_sim *sim, double t);
/* Final metrics and the verdict; t_stop = where the integration ended, completed = 0 if it stopped early. quad =
 * (actuator work, dissipation, friction work, saturated time per rod). */
void sim_verify_finish(tldr_sim *sim, double t_stop, const double *y, const double *quad, int completed,
                       const char *stop_reason);

#endif
