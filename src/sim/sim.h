/* Verification plant: replays a rod schedule through an independent model of the robot and says whether it gets there.
 *
 * The plant (docs/simulation.md) is a free planar rigid body (X, Y, theta: it can roll, slip and hop) carrying K rods,
 * each an actuated prismatic joint with its moving point mass. Contacts are compliant (Hunt–Crossley) with smooth
 * Coulomb friction: shell vs ground and vs the step block (front face, top, corner), every rod tip vs ground and vs
 * the step. Each rod's actuator is a saturated PD position loop with velocity and force feed-forward. Nothing here
 * uses the collocation constraints or the optimiser's model code: tldr_consistent_params is only the parameter
 * struct, and the geometry conventions are those of src/model/consistent.h (alpha_i = phase + 2 pi i / K,
 * zeta_i = theta + alpha_i, u_i = (-sin zeta_i, -cos zeta_i), moving mass at rho0 + l_i, tip at r + l_i, theta positive
 * clockwise, x forward, y up).
 *
 * Use:
 *     tldr_sim_settings s;  tldr_sim_settings_default(&s);          (then override from the problem's simulate: block)
 *     tldr_sim_task task = {...};                                   (what the plan promises, and where it starts)
 *     tldr_sim *sim;  tldr_sim_create(&sim, &robot, &s, &task, &err);
 *     tldr_sim_run(sim, setpoints, sp_ctx, plan, plan_ctx, &err);   (TLDR_OK also when the verdict is "failed: ...")
 *     tldr_sim_get_verification(sim)->verdict;  tldr_sim_write_csv(sim, f, &err);  ...;  tldr_sim_free(sim);
 *
 * A run integrates from t = 0 to task.t_final_s + settings.settle_s with CVODES (BDF, dense, analytic Jacobian).
 * After t_final_s the rods hold their t_final_s position setpoints, with zero velocity and force feed-forward. */
#ifndef TLDR_SIM_SIM_H
#define TLDR_SIM_SIM_H

#include <stdio.h>

#include "core/status.h"
#include "model/consistent.h"
#include "sim/sim_settings.h"

/* ---- the task: what the plan promises and where the replay starts -------------------------------------------- */

typedef enum tldr_sim_task_kind {
    TLDR_SIM_ROLL = 0, /* flat ground, no step */
    TLDR_SIM_CLIMB = 1 /* step at robot.x_e of height robot.h (block x >= x_e, 0 <= y <= h) */
} tldr_sim_task_kind;

typedef struct tldr_sim_task {
    tldr_sim_task_kind kind;
    double target_rad;  /* roll: roll angle to reach [rad] */
    int end_at_rest;    /* roll: 1 = must end at rest at the target; 0 = must reach it */
    double margin_m;    /* climb: the centre of mass must end beyond x_e + margin, the shell resting on the top [m] */
    double t_final_s;   /* the plan's duration [s], > 0 */
    /* initial state (the plan's first point) */
    double theta0_rad, theta_dot0_radps;
    double l0_m[TLDR_SIM_MAX_RODS], ldot0_mps[TLDR_SIM_MAX_RODS];
    int start_on_edge;  /* climb: 1 = the sphere starts on the edge (mode E geometry at theta0, also touching the lower
                         * ground when theta0 = theta_e); 0 = on the flat ground at X = x0 + r theta0 */
    int start_free;     /* 1 = the centre starts at (X0, Y0) with velocity (X_dot0, Y_dot0), no equilibrium solve (drop
                         * and free-flight tests); overrides the two placements above */
    double X0_m, Y0_m, X_dot0_mps, Y_dot0_mps;
} tldr_sim_task;

/* ---- inputs during a run ------------------------------------------------------------------------------------ */


/* Fills per_rod[0..K) at time t_s (0 <= t_s <= t_final_s). Called inside the ODE right-hand side: it must not
 * allocate or block, and must be a deterministic function of t_s. */
typedef tldr_status (*tldr_sim_setpoint_fn)(void *ctx, double t_s, tldr_sim_setpoint *per_rod, tldr_error *err);

/* The plan at time t_s (0 <= t_s <= t_final_s), for comparison only. */
typedef struct tldr_sim_plan_point {
    double theta_rad, theta_dot_radps;
    double l_m[TLDR_SIM_MAX_RODS];
    double support_N;          /* planned normal force of the support: N_s on the ground, R_n on the edge [N] */
    int phase;                 /* plan phase index (messages) */
    tldr_support_mode support; /* R, S (ground) or E (edge) */
} tldr_sim_plan_point;

typedef tldr_status (*tldr_sim_plan_fn)(void *ctx, double t_s, tldr_sim_plan_point *out, tldr_error *err);

/* ---- results ------------------------------------------------------------------------------------------------- */

typedef struct tldr_sim_interval {
    double t0_s, t1_s;
} tldr_sim_interval;

typedef struct tldr_sim_verification {
    int verified;                       /* 1 = every criterion passed */
    char verdict[TLDR_SIM_VERDICT_LEN]; /* "verified" or "failed: <first reason with its numbers>" */
    double worst_ratio;                 /* largest measured value / its threshold over the criteria (> 1 fails) */
    double t_end_s, t_plan_s;           /* simulated end, plan end */
    int completed;                      /* 0 = the integrator stopped early (verdict says why) */
    /* roll angle */
    double target_rad, theta_plan_end_rad, theta_end_rad, theta_dot_end_radps; /* sim at t_plan and at t_end */
    double theta_error_rad;             /* theta(t_end) - target */
    double target_reached_s;            /* first time theta >= target (NAN: never) */
    double theta_plan_dev_max_rad;      /* max |theta - theta_plan| over the plan */
    /* climb */
    int climbed, on_top;
    double x_cm_end_m, x_cm_goal_m, goal_reached_s; /* goal_reached_s: first time x_cm >= goal (NAN: never) */
    /* rods */
    int K;
    double tracking_max_m[TLDR_SIM_MAX_RODS], tracking_at_s[TLDR_SIM_MAX_RODS];
    double force_max_N[TLDR_SIM_MAX_RODS], speed_max_mps[TLDR_SIM_MAX_RODS], saturated_s[TLDR_SIM_MAX_RODS];
    double force_limit_N, speed_limit_mps;
    /* support (shell incl. flush feet) while the plan has it on the ground (R, S) or on the edge (E) */
    double ground_N_min, ground_N_min_s, plan_ground_N_min; /* NAN when the plan never uses that support */
    double edge_N_min, edge_N_min_s, plan_edge_N_min;
    double friction_use_ground_max, friction_use_edge_max; /* |T| / (mu N) of the shell contacts */
    /* the pivot's start: first time the plan's support is the edge, first shell contact with the step (flush feet
     * included; NAN: never). Their difference is how late the shell meets the edge (< 0: early) */
    double plan_edge_from_s, edge_first_contact_s;
    /* lift-off: the shell off its planned support; slip: shell sliding where the plan rolls or pivots */
    int liftoff_count, slip_count;
    tldr_sim_interval liftoff[TLDR_SIM_MAX_INTERVALS], slip[TLDR_SIM_MAX_INTERVALS];
    double liftoff_total_s, liftoff_longest_s, slip_total_s, slip_distance_m;
    /* contacts */
    double contact_max_N, contact_max_s;   /* largest normal force of any contact, and when */
    char contact_max_name[32];
    double touchdown_max_mps, touchdown_s, touchdown_peak_N; /* fastest rod-tip touch-down and that contact's peak */
    char touchdown_name[32];
    int touchdowns;                        /* rod-tip contacts that closed during the run */
    double edge_impact_mps, edge_impact_peak_N; /* climb from the ground: the shell meeting the edge (speed, peak
                                                 * force in the impact window; exempt from spike_factor) */
    double static_load_N;                  /* m_tot g, the reference of spike_factor */
    /* energy balance: E_end - E_0 = actuator work + contact dissipation + friction work + residual */
    double energy0_J, energy_end_J, actuator_work_J, contact_dissipation_J, friction_work_J, energy_residual_J;
    double energy_scale_J;
    /* initial static equilibrium */
    int equilibrium_found;
    double equilibrium_residual_N;
    /* integrator */
    long steps, rhs_evals, jac_evals, root_events, restarts; /* restarts: CVodeReInit at a root or a hold sample */
    double cpu_s;
} tldr_sim_verification;

/* ---- the simulator ------------------------------------------------------------------------------------------ */

typedef struct tldr_sim tldr_sim;

/* Validates robot (tldr_consistent_params_check, and m_r > 0: the rods' moving masses are degrees of freedom),
 * settings and task, and allocates everything a run needs. */
tldr_status tldr_sim_create(tldr_sim **out, const tldr_consistent_params *robot, const tldr_sim_settings *settings,
                            const tldr_sim_task *task, tldr_error *err);
void tldr_sim_free(tldr_sim *sim);

/* Runs the replay (once per simulator). plan may be NULL (plan comparisons skipped; the support is then taken to be
 * the ground for rolls, and any shell contact for climbs). Returns TLDR_OK with a verdict also when the robot fails
 * or the integrator gives up; an error only for misuse, a failing callback or no memory. */
tldr_status tldr_sim_run(tldr_sim *sim, tldr_sim_setpoint_fn setpoints, void *setpoint_ctx, tldr_sim_plan_fn plan,
                         void *plan_ctx, tldr_error *err);

/* The metrics and verdict of the last run (NULL before a run). */
const tldr_sim_verification *tldr_sim_get_verification(const tldr_sim *sim);

/* The resolved settings the simulator uses. */
const tldr_sim_settings *tldr_sim_get_settings(const tldr_sim *sim);

/* State layout y = (q, qdot), q = (X [m], Y [m], theta [rad], l_0..l_{K-1} [m]); size 2 (3 + K). */
int tldr_sim_state_size(const tldr_sim *sim);
/* Initial state (after the static equilibrium) and the state at the end of the run. */
tldr_status tldr_sim_initial_state(const tldr_sim *sim, double *y, tldr_error *err);
tldr_status tldr_sim_final_state(const tldr_sim *sim, double *y, tldr_error *err);

/* simulation.csv (columns in docs/simulation.md). */
tldr_status tldr_sim_write_csv(const tldr_sim *sim, FILE *f, tldr_error *err);
/* The `"verification": {...}` member for summary.json, indented for a top-level key; the caller writes the
 * separating comma. */
tldr_status tldr_sim_write_verification_json(const tldr_sim *sim, FILE *f, tldr_error *err);
/* verify.svg: planned vs simulated roll angle, rod extensions and contact forces. title may be NULL. */
tldr_status tldr_sim_plot(const tldr_sim *sim, const char *path, const char *title, tldr_error *err);
/* The same into an open stream. */
tldr_status tldr_sim_plot_write(const tldr_sim *sim, FILE *f, const char *title, tldr_error *err);

#endif
