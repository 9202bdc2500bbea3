/* The verification plant's settings (one field per key of the problem file's `simulate:` block,
 * docs/simulation.md) and the setpoint type the plant reads; sim.h is the rest of the public API. */
#ifndef TLDR_SIM_SIM_SETTINGS_H
#define TLDR_SIM_SIM_SETTINGS_H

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

/* Sets one field by its key of the problem file's simulate: block ("contact.penetration", "verify.angle_tol", ...;
 * docs/simulation.md) from its text ("5e-4", "auto", "true"), then checks the settings. TLDR_ERR_INPUT with a
 * message naming simulate.<key> for an unknown key, a value of the wrong kind or out of range. */
tldr_status tldr_sim_settings_set(tldr_sim_settings *s, const char *key, const char *value, tldr_error *err);
/* The k-th accepted key (NULL past the last). */
const char *tldr_sim_settings_key(int k);

/* The settings with every "0 = auto" field replaced by its value for this robot (what a run uses). */
tldr_status tldr_sim_settings_resolve(const tldr_sim_settings *s, const tldr_consistent_params *robot,
                                      tldr_sim_settings *out, tldr_error *err);

/* One rod's setpoint: position, velocity feed-forward and force feed-forward. */
typedef struct tldr_sim_setpoint {
    double l_m, v_mps, F_N;
} tldr_sim_setpoint;

#endif
