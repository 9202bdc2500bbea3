/* sim_output.c — simulation.csv and the "verification" member of summary.json (formats in docs/simulation.md). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/json.h"
#include "sim/sim_internal.h"

static int contact_written(const tldr_sim *sim, int c)
{
    /* rolls have no step: its contacts are omitted */
    return sim->plant.has_step || !(c == TLDR_PLANT_SHELL_STEP || (c >= 2 && (c - 2) % 2 == 1));
}

static void csv_name(char *buf, size_t n, int c)
{
    if (c == TLDR_PLANT_SHELL_GROUND) snprintf(buf, n, "shell_ground");
    else if (c == TLDR_PLANT_SHELL_STEP) snprintf(buf, n, "shell_step");
    else snprintf(buf, n, "tip%d_%s", (c - 2) / 2, (c - 2) % 2 ? "step" : "ground");
}

static void csv_value(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, ",%.9g", v);
    else fputc(',', f);
}

tldr_status tldr_sim_write_csv(const tldr_sim *sim, FILE *f, tldr_error *err)
{
    if (!sim || !f) return tldr_error_set(err, TLDR_ERR_INVALID, "simulation.csv: NULL argument");
    if (!sim->ran) return tldr_error_set(err, TLDR_ERR_INVALID, "simulation.csv: no run yet");
    const int n = sim->plant.n, K = sim->plant.K;
    fprintf(f, "t [s],X [m],Y [m],theta [rad]");
    for (int i = 0; i < K; i++) fprintf(f, ",l_%d [m]", i);
    fprintf(f, ",X_dot [m/s],Y_dot [m/s],theta_dot [rad/s]");
    for (int i = 0; i < K; i++) fprintf(f, ",ldot_%d [m/s]", i);
    for (int c = 0; c < sim->nc; c++) {
        if (!contact_written(sim, c)) continue;
        char nm[32];
        csv_name(nm, sizeof nm, c);
        fprintf(f, ",N_%s [N],T_%s [N]", nm, nm);
    }
    for (int i = 0; i < K; i++) fprintf(f, ",F_%d [N],l_ref_%d [m],track_err_%d [m]", i, i, i);
    fprintf(f, ",x_cm [m],y_cm [m],energy [J],theta_plan [rad],support_plan [N]");
    for (int i = 0; i < K; i++) fprintf(f, ",l_plan_%d [m]", i);
    fprintf(f, ",event\n");
    for (size_t r = 0; r < sim->nrows; r++) {
        const double *row = &sim->rows[r * (size_t)sim->ncols];
        fprintf(f, "%.9g", row[0]);
        for (int k = 0; k < 2 * n; k++) csv_value(f, row[sim_col_q(sim) + k]);
        for (int c = 0; c < sim->nc; c++) {
            if (!contact_written(sim, c)) continue;
            csv_value(f, row[sim_col_contact(sim, c)]);
            csv_value(f, row[sim_col_contact(sim, c) + 1]);
        }
        for (int i = 0; i < K; i++)
            for (int k = 0; k < 3; k++) csv_value(f, row[sim_col_rod(sim, i) + k]);
        const double *x = row + sim_col_extra(sim);
        for (int k = 0; k < SIM_X_EVENT; k++) csv_value(f, x[k]);
        for (int i = 0; i < K; i++) csv_value(f, x[SIM_X_LPLAN + i]);
        fprintf(f, ",%d\n", (int)x[SIM_X_EVENT]);
    }
    if (ferror(f)) return tldr_error_set(err, TLDR_ERR_IO, "simulation.csv: write failed");
    return TLDR_OK;
}

/* ---- JSON ---------------------------------------------------------------------------------------------------- */

static void jkey(FILE *f, int *first, const char *indent, const char *key)
{
    fprintf(f, "%s\n%s", *first ? "" : ",", indent);
    *first = 0;
    tldr_json_string(f, key);
    fputs(": ", f);
}

static void jnum(FILE *f, int *first, const char *indent, const char *key, double v)
{
    jkey(f, first, indent, key);
    tldr_json_number(f, v);
}

static void jbool(FILE *f, int *first, const char *indent, const char *key, int v)
{
    jkey(f, first, indent, key);
    fputs(v ? "true" : "false", f);
}

static void jstr(FILE *f, int *first, const char *indent, const char *key, const char *s)
{
    jkey(f, first, indent, key);
    tldr_json_string(f, s);
}

static void jintervals(FILE *f, int *first, const char *indent, const char *key, const tldr_sim_interval *iv, int count)
{
    jkey(f, first, indent, key);
    fputc('[', f);
    const int k = count < TLDR_SIM_MAX_INTERVALS ? count : TLDR_SIM_MAX_INTERVALS;
    for (int i = 0; i < k; i++) {
        fputs(i ? ", [" : "[", f);
        tldr_json_number(f, iv[i].t0_s);
        fputs(", ", f);
        tldr_json_number(f, iv[i].t1_s);
        fputc(']', f);
    }
    fputc(']', f);
}

static void settings_json(FILE *f, const tldr_sim_settings *s, int *first, const char *in)
{
    const char *in2 = "      ";
    int g = 1;
    jkey(f, first, in, "settings");
    fputc('{', f);
    jnum(f, &g, in2, "contact_exponent", s->contact.exponent);
    jnum(f, &g, in2, "contact_stiffness", s->contact.stiffness);
    jnum(f, &g, in2, "contact_damping_spm", s->contact.damping_spm);
    jnum(f, &g, in2, "friction_speed_mps", s->contact.friction_speed_mps);
    jnum(f, &g, in2, "end_stop_stiffness", s->end_stop.stiffness);
    jnum(f, &g, in2, "end_stop_damping_spm", s->end_stop.damping_spm);
    jnum(f, &g, in2, "actuator_kp_Npm", s->actuator.kp_Npm);
    jnum(f, &g, in2, "actuator_kd_Nspm", s->actuator.kd_Nspm);
    jbool(f, &g, in2, "actuator_force_only", s->actuator.force_only);
    jnum(f, &g, in2, "hold_s", s->actuator.hold_s);
    jnum(f, &g, in2, "rtol", s->integrator.rtol);
    jnum(f, &g, in2, "settle_s", s->settle_s);
    fprintf(f, "\n%s}", in);
}

tldr_status tldr_sim_write_verification_json(const tldr_sim *sim, FILE *f, tldr_error *err)
{
    if (!sim || !f) return tldr_error_set(err, TLDR_ERR_INVALID, "verification JSON: NULL argument");
    if (!sim->ran) return tldr_error_set(err, TLDR_ERR_INVALID, "verification JSON: no run yet");
    const tldr_sim_verification *v = &sim->ver;
    const char *in = "    ", *in2 = "      ", *in3 = "        ";
    int first = 1;
    fputs("  \"verification\": {", f);
    jstr(f, &first, in, "verdict", v->verdict);
    jbool(f, &first, in, "verified", v->verified);
    jnum(f, &first, in, "worst_ratio", v->worst_ratio);
    jbool(f, &first, in, "completed", v->completed);
    jnum(f, &first, in, "t_end_s", v->t_end_s);
    jnum(f, &first, in, "t_plan_s", v->t_plan_s);
    int g = 1;
    if (sim->task.kind == TLDR_SIM_ROLL) {
        jkey(f, &first, in, "roll");
        fputc('{', f);
        jnum(f, &g, in2, "target_rad", v->target_rad);
        jbool(f, &g, in2, "end_at_rest", sim->task.end_at_rest);
        jnum(f, &g, in2, "theta_at_plan_end_rad", v->theta_plan_end_rad);
        jnum(f, &g, in2, "theta_end_rad", v->theta_end_rad);
        jnum(f, &g, in2, "theta_error_rad", v->theta_error_rad);
        jnum(f, &g, in2, "theta_dot_end_radps", v->theta_dot_end_radps);
        jnum(f, &g, in2, "target_reached_s", v->target_reached_s);
        jnum(f, &g, in2, "plan_deviation_max_rad", v->theta_plan_dev_max_rad);
        fprintf(f, "\n%s}", in);
    } else {
        jkey(f, &first, in, "climb");
        fputc('{', f);
        jbool(f, &g, in2, "climbed", v->climbed);
        jbool(f, &g, in2, "on_top", v->on_top);
        jnum(f, &g, in2, "x_cm_end_m", v->x_cm_end_m);
        jnum(f, &g, in2, "x_cm_goal_m", v->x_cm_goal_m);
        jnum(f, &g, in2, "goal_reached_s", v->goal_reached_s);
        jnum(f, &g, in2, "theta_at_plan_end_rad", v->theta_plan_end_rad);
        jnum(f, &g, in2, "theta_end_rad", v->theta_end_rad);
        jnum(f, &g, in2, "theta_dot_end_radps", v->theta_dot_end_radps);
        jnum(f, &g, in2, "plan_deviation_max_rad", v->theta_plan_dev_max_rad);
        fprintf(f, "\n%s}", in);
    }
    jkey(f, &first, in, "rods");
    fputc('[', f);
    for (int i = 0; i < v->K; i++) {
        int r = 1;
        fprintf(f, "%s\n%s{", i ? "," : "", in2);
        jnum(f, &r, in3, "rod", i);
        jnum(f, &r, in3, "tracking_error_max_m", v->tracking_max_m[i]);
        jnum(f, &r, in3, "tracking_error_at_s", v->tracking_at_s[i]);
        jnum(f, &r, in3, "force_max_N", v->force_max_N[i]);
        jnum(f, &r, in3, "speed_max_mps", v->speed_max_mps[i]);
        jnum(f, &r, in3, "saturated_s", v->saturated_s[i]);
        fprintf(f, "\n%s}", in2);
    }
    fprintf(f, "\n%s]", in);
    jnum(f, &first, in, "force_limit_N", v->force_limit_N);
    jnum(f, &first, in, "speed_limit_mps", v->speed_limit_mps);
    g = 1;
    jkey(f, &first, in, "support");
    fputc('{', f);
    jnum(f, &g, in2, "ground_N_min", v->ground_N_min);
    jnum(f, &g, in2, "ground_N_min_at_s", v->ground_N_min_s);
    jnum(f, &g, in2, "plan_ground_N_min", v->plan_ground_N_min);
    jnum(f, &g, in2, "edge_N_min", v->edge_N_min);
    jnum(f, &g, in2, "edge_N_min_at_s", v->edge_N_min_s);
    jnum(f, &g, in2, "plan_edge_N_min", v->plan_edge_N_min);
    jnum(f, &g, in2, "friction_use_ground_max", v->friction_use_ground_max);
    jnum(f, &g, in2, "friction_use_edge_max", v->friction_use_edge_max);
    jnum(f, &g, in2, "plan_edge_from_s", v->plan_edge_from_s);
    jnum(f, &g, in2, "edge_first_contact_s", v->edge_first_contact_s);
    fprintf(f, "\n%s}", in);
    g = 1;
    jkey(f, &first, in, "lift_off");
    fputc('{', f);
    jnum(f, &g, in2, "count", v->liftoff_count);
    jnum(f, &g, in2, "total_s", v->liftoff_total_s);
    jnum(f, &g, in2, "longest_s", v->liftoff_longest_s);
    jintervals(f, &g, in2, "intervals_s", v->liftoff, v->liftoff_count);
    fprintf(f, "\n%s}", in);
    g = 1;
    jkey(f, &first, in, "slip");
    fputc('{', f);
    jnum(f, &g, in2, "count", v->slip_count);
    jnum(f, &g, in2, "total_s", v->slip_total_s);
    jnum(f, &g, in2, "distance_m", v->slip_distance_m);
    jintervals(f, &g, in2, "intervals_s", v->slip, v->slip_count);
    fprintf(f, "\n%s}", in);
    g = 1;
    jkey(f, &first, in, "contacts");
    fputc('{', f);
    jnum(f, &g, in2, "force_max_N", v->contact_max_N);
    jstr(f, &g, in2, "force_max_contact", v->contact_max_name);
    jnum(f, &g, in2, "force_max_at_s", v->contact_max_s);
    jnum(f, &g, in2, "static_load_N", v->static_load_N);
    jnum(f, &g, in2, "touchdowns", v->touchdowns);
    jnum(f, &g, in2, "touchdown_speed_max_mps", v->touchdown_max_mps);
    jstr(f, &g, in2, "touchdown_contact", v->touchdown_name);
    jnum(f, &g, in2, "touchdown_at_s", v->touchdown_s);
    jnum(f, &g, in2, "touchdown_peak_N", v->touchdown_peak_N);
    jnum(f, &g, in2, "edge_impact_mps", v->edge_impact_mps);
    jnum(f, &g, in2, "edge_impact_peak_N", v->edge_impact_peak_N);
    fprintf(f, "\n%s}", in);
    g = 1;
    jkey(f, &first, in, "energy");
    fputc('{', f);
    jnum(f, &g, in2, "initial_J", v->energy0_J);
    jnum(f, &g, in2, "final_J", v->energy_end_J);
    jnum(f, &g, in2, "actuator_work_J", v->actuator_work_J);
    jnum(f, &g, in2, "contact_dissipation_J", v->contact_dissipation_J);
    jnum(f, &g, in2, "friction_work_J", v->friction_work_J);
    jnum(f, &g, in2, "residual_J", v->energy_residual_J);
    jnum(f, &g, in2, "scale_J", v->energy_scale_J);
    fprintf(f, "\n%s}", in);
    g = 1;
    jkey(f, &first, in, "initial_equilibrium");
    fputc('{', f);
    jbool(f, &g, in2, "found", v->equilibrium_found);
    jnum(f, &g, in2, "residual_N", v->equilibrium_residual_N);
    fprintf(f, "\n%s}", in);
    g = 1;
    jkey(f, &first, in, "integrator");
    fputc('{', f);
    jnum(f, &g, in2, "steps", (double)v->steps);
    jnum(f, &g, in2, "rhs_evals", (double)v->rhs_evals);
    jnum(f, &g, in2, "jac_evals", (double)v->jac_evals);
    jnum(f, &g, in2, "root_events", (double)v->root_events);
    jnum(f, &g, in2, "restarts", (double)v->restarts);
    jnum(f, &g, in2, "cpu_s", v->cpu_s);
    fprintf(f, "\n%s}", in);
    settings_json(f, &sim->set, &first, in);
    fputs("\n  }", f);
    if (ferror(f)) return tldr_error_set(err, TLDR_ERR_IO, "verification JSON: write failed");
    return TLDR_OK;
}
