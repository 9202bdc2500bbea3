/* Robustness sampling: the same schedule replayed on N perturbed robots (docs/simulation.md, "Spread").
 *
 * Sample k draws, from a small self-contained PRNG seeded by (seed, k) only, uniform factors in [1 - a, 1 + a] for
 * each friction coefficient (mu_s, mu_t, mu_E independently), the body mass and inertia together (M and I0 by one
 * factor), the actuator force limit F_max and the contact stiffness. All six are drawn for every sample whatever
 * the fractions, so a sample's perturbation does not change when another spread is switched on. Samples may run in
 * `jobs` worker processes (fork; results come back through pipes and are merged in sample order), so the results
 * and everything written from them are byte-identical for any job count. */
#ifndef TLDR_SIM_SPREAD_H
#define TLDR_SIM_SPREAD_H

#include <stdint.h>
#include <stdio.h>

#include "sim/sim.h"

typedef struct tldr_sim_spread_settings {
    double friction;  /* +- fraction of every friction coefficient [-], 0 <= a < 1 */
    double mass;      /* +- fraction of M and I0 together [-] */
    double force;     /* +- fraction of the actuator force limit [-] */
    double stiffness; /* +- fraction of the contact stiffness [-] */
    int samples;      /* N >= 1 */
    uint64_t seed;
    int jobs;         /* worker processes >= 1 (1 = in this process) */
} tldr_sim_spread_settings;

/* friction 0.2, mass 0.05, force 0, stiffness 0, 100 samples, seed 1, 1 job. */
void tldr_sim_spread_settings_default(tldr_sim_spread_settings *s);

/* Sets one field by its key ("friction", "mass", "force", "stiffness", "samples", "seed", "jobs"; the problem file's
 * simulate.spread.<key>, the CLI's --spread name=value) from its text. TLDR_ERR_INPUT naming the key when unknown or
 * out of range. */
tldr_status tldr_sim_spread_settings_set(tldr_sim_spread_settings *s, const char *key, const char *value,
                                         tldr_error *err);

typedef struct tldr_sim_spread_sample {
    int index;
    double f_mu_s, f_mu_t, f_mu_E, f_mass, f_force, f_stiffness; /* the factors applied */
    int verified, completed;
    double worst_ratio;
    double theta_end_rad, theta_dot_end_radps, x_cm_end_m;
    double tracking_max_m, contact_max_N, touchdown_max_mps, liftoff_longest_s;
    double edge_late_s; /* first shell contact with the step - the plan's first pivot time (< 0: early; NAN: no
                         * pivot planned, or the shell never met the step) */
    char verdict[TLDR_SIM_VERDICT_LEN];
} tldr_sim_spread_sample;

typedef struct tldr_sim_spread_result {
    int samples, verified;
    double success_rate;            /* verified / samples */
    int worst;                      /* index of the sample with the largest worst_ratio (the first on a tie) */
    tldr_sim_spread_sample *sample; /* [samples], in sample order */
    double cpu_s;                   /* CPU time of all replays (summed over the workers) */
} tldr_sim_spread_result;

/* The robot and resolved settings of sample k (what tldr_sim_spread_run replays). */
tldr_status tldr_sim_spread_perturb(const tldr_consistent_params *robot, const tldr_sim_settings *settings,
                                    const tldr_sim_spread_settings *spread, int k, tldr_consistent_params *robot_k,
                                    tldr_sim_settings *settings_k, tldr_sim_spread_sample *factors, tldr_error *err);

/* Replays every sample. A sample whose replay fails (the verdict) counts as not verified; an error (a failing
 * callback, no memory, fork failure) stops the spread. The callbacks must not depend on state that a sample
 * changes (they run in the workers' copies of the process). */
tldr_status tldr_sim_spread_run(const tldr_consistent_params *robot, const tldr_sim_settings *settings,
                                const tldr_sim_task *task, const tldr_sim_spread_settings *spread,
                                tldr_sim_setpoint_fn setpoints, void *setpoint_ctx, tldr_sim_plan_fn plan,
                                void *plan_ctx, tldr_sim_spread_result **out, tldr_error *err);

void tldr_sim_spread_free(tldr_sim_spread_result *r);

/* The `"spread": {...}` member for summary.json (top-level indentation; no timings, so it is reproducible). */
tldr_status tldr_sim_spread_write_json(const tldr_sim_spread_result *r, const tldr_sim_spread_settings *spread,
                                       FILE *f, tldr_error *err);
/* spread.csv: one row per sample (factors, verdict, key metrics). */
tldr_status tldr_sim_spread_write_csv(const tldr_sim_spread_result *r, FILE *f, tldr_error *err);

#endif
