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

#define TLDR_SIM_MAX_RODS TLDR_CONSISTENT_MAX_RODS
#define TLDR_SIM_MAX_INTERVALS 16   /* lift-off / slip intervals kept in the verification (the count is exact) */
#define TLDR_SIM_VERDICT_LEN 320

/* ---- settings (one field per key of the problem file's `simulate:` block, docs/simulation.md) ---------------- */

/* A field documented as "0 = auto" is derived from the robot when the simulator is created; the resolved numbers are
 * reported in the verification JSON. */
typedef struct tldr_sim_contact_settings {
    double exponent;           /* Hunt–Crossley exponent n [-], >= 1 (1.5 = Hertz) */
    double penetration_m;      /* static shell penetration under the robot's weight m_tot g [m], > 0; sets stiffness */
    double stiffness;          /* k [N/m^n], >= 0; 0 = auto: m_tot g / penetration^n */
    double damping_ratio;      /* damping ratio of the robot's vertical bounce on the static contact [-], >= 0 */
    double damping_spm;        /* Hunt–Crossley c [s/m], >= 0; 0 = auto: 2 damping_ratio sqrt(n / (g penetration)) */
    double friction_speed_mps; /* smooth Coulomb regularisation v_eps [m/s], > 0: T = -mu N v / sqrt(v^2 + v_eps^2) */
} tldr_sim_contact_settings;

typedef struct tldr_sim_end_stop_settings {
    double penetration_m; /* stop compression under the force limit F_max [m], > 0; sets stiffness */
    double stiffness;     /* [N/m^n] (contact exponent), >= 0; 0 = auto: F_max / penetration^n */
    double damping_ratio; /* damping ratio of the moving mass on the loaded stop [-], >= 0 */
    double damping_spm;   /* Hunt–Crossley c [s/m], >= 0; 0 = auto: 2 damping_ratio sqrt(n m_r / (F_max penetration)) */
} tldr_sim_end_stop_settings;

typedef struct tldr_sim_actuator_settings {
    double bandwidth_hz;  /* position-loop bandwidth f [Hz], > 0 (omega = 2 pi f on the moving mass) */
    double damping_ratio; /* loop damping ratio [-], >= 0 */
    double kp_Npm;        /* proportional gain [N/m], >= 0; 0 = auto: m_r omega^2 */
    double kd_Nspm;       /* derivative gain [N s/m], >= 0; 0 = auto: 2 damping_ratio m_r omega */
    double speed_band;    /* [-] > 0: the force in the direction of motion falls linearly from F_max at v_max to 0
                           * at (1 + speed_band) v_max (a motor's torque–speed line); braking force is not limited */
    double hold_s;        /* setpoint sample-and-hold period [s], >= 0; 0 = read the setpoint at every evaluation */
    int force_only;       /* 1 = pure force actuator: F = sat(F_ff), gains ignored (tests, open-loop force programs) */
} tldr_sim_actuator_settings;

typedef struct tldr_sim_integrator_settings {
    double rtol;              /* CVODES relative tolerance [-], > 0 */
    double atol_position_m;   /* absolute tolerance of X, Y, l [m] (of theta: this / r [rad]), > 0 */
    double atol_velocity_mps; /* absolute tolerance of the velocities [m/s] (theta_dot: this / r), > 0 */
    double max_step_s;        /* largest internal step [s], > 0 */
    long max_steps;           /* internal steps per run, > 0 */
} tldr_sim_integrator_settings;

/* Verdict thresholds: a run fails at the first (in time) criterion that is exceeded. */
typedef struct tldr_sim_verify_settings {
    double angle_tol_rad;       /* roll: |theta - target| at the end [rad] */
    double rate_tol_radps;      /* roll with end at rest: |theta_dot| at the end [rad/s] */
    double tracking_tol_m;      /* |l_ref - l| of any rod [m] */
    double saturation_max_s;    /* time any actuator spends at its force limit [s] */
    double speed_tol;           /* |ldot| above (1 + speed_tol) v_max fails [-] */
    double liftoff_max_s;       /* longest time the shell is off its planned support [s] */
    double slip_speed_mps;      /* shell tangential speed counted as slip [m/s] (> the creep of the smooth law) */
    double slip_max_m;          /* total shell slip distance where the plan rolls or pivots [m] */
    double spike_factor;        /* largest contact normal force / (m_tot g) [-] */
    double touchdown_max_mps;   /* normal speed of a rod tip when its contact closes [m/s] */
    double energy_tol;          /* |energy balance residual| / energy scale [-] (integration accuracy) */
    double flush_m;             /* a rod retracted to less than this is flush with the shell: its foot counts as
                                 * shell support [m] */
} tldr_sim_verify_settings;

typedef struct tldr_sim_settings {
    tldr_sim_contact_settings contact;
    tldr_sim_end_stop_settings end_stop;
    tldr_sim_actuator_settings actuator;
    tldr_sim_integrator_settings integrator;
    tldr_sim_verify_settings verify;
    double settle_s;       /* simulated time after the plan's end, setpoints held [s], >= 0 */
    double output_rate_hz; /* rows of simulation.csv per second (plus one per event) [Hz], > 0 */
} tldr_sim_settings;

/* Defaults (docs/simulation.md): contact n = 1.5, 0.5 mm, damping ratio 1, v_eps = 1 mm/s; end stops 0.2 mm, ratio 1;
 * actuator 30 Hz, ratio 1, speed band 0.1, no hold; rtol 1e-6, atol 1e-8 m and 1e-6 m/s, max step 5 ms, 1e6 steps;
 * verify: 0.02 rad, 0.05 rad/s, 5 mm, 0.05 s, 0.1, 0.02 s, 0.01 m/s, 0.01 m, 3, 0.05 m/s, 1e-3, 1 mm; settle 1 s;
 * 200 Hz output. */
void tldr_sim_settings_default(tldr_sim_settings *s);

/* Checks every field (the message names the key, its value and the allowed range). */
tldr_status tldr_sim_settings_check(const tldr_sim_settings *s, tldr_error *err);

/* The settings with every "0 = auto" field replaced by its value for this robot (what a run uses). */
tldr_status tldr_sim_settings_resolve(const tldr_sim_settings *s, const tldr_consistent_params *robot,
                                      tldr_sim_settings *out, tldr_error *err);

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

/* One rod's setpoint: position, velocity feed-forward and force feed-forward. */
typedef struct tldr_sim_setpoint {
    double l_m, v_mps, F_N;
} tldr_sim_setpoint;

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

#endif
