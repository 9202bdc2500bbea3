/* Replays the committed optima of the shipped rod problems (results/<name>/schedule.csv with problems/<name>.yaml)
 * through the plant, reports each verdict with its deviations (roll and leverage must verify), and measures the CPU time of one
 * replay (median of three). Suite `slow`: a few seconds. Usage: test_sim_shipped SOURCE_ROOT [OUTDIR] (OUTDIR: write simulation.csv,
 * the verification JSON and verify.svg of each problem there). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/problem.h"
#include "schedule_replay.h"
#include "sim/sim.h"
#include "tap.h"

static void params_of(const tldr_problem *p, tldr_consistent_params *cp)
{
    tldr_consistent_params_default(cp);
    cp->r = p->robot.radius_m;
    cp->M = p->robot.mass_kg;
    cp->I0 = p->robot.inertia_kgm2;
    cp->g = p->world.gravity_mps2;
    cp->K = p->robot.rods.count;
    cp->phase = p->robot.rods.phase_rad;
    cp->m_r = p->robot.rods.moving_mass_kg;
    cp->rho0 = p->robot.rods.mass_radius_m;
    cp->l_max = p->robot.rods.stroke_m;
    cp->v_max = p->robot.rods.max_speed_mps;
    cp->F_max = p->robot.rods.max_force_N;
    cp->mu_s = p->world.friction.sphere;
    cp->mu_t = p->world.friction.tip;
    cp->mu_E = p->world.friction.edge;
    cp->x0 = 0.0;
    if (p->task.type == TLDR_TASK_CLIMB) {
        cp->h = p->task.step_height_m;
        cp->x_e = p->task.step_distance_m + sqrt(2.0 * cp->r * cp->h - cp->h * cp->h);
    }
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* must_verify: the shipped schedule is expected to pass the referee (a regression test for the formulation's
 * robustness terms); the others are only reported. */
static void replay(const char *root, const char *name, int must_verify, const char *outdir)
{
    char path[1024], msg[512];
    tldr_problem prob;
    tldr_error err = {TLDR_OK, ""};
    snprintf(path, sizeof path, "%s/problems/%s.yaml", root, name);
    if (tldr_problem_load(path, &prob, &err) != TLDR_OK) {
        tap_ok(0, "%s: load: %s", name, err.msg);
        return;
    }
    tldr_consistent_params cp;
    params_of(&prob, &cp);
    const int climb = prob.task.type == TLDR_TASK_CLIMB;
    tldr_support_mode modes[2] = {TLDR_SUPPORT_ROLL, TLDR_SUPPORT_EDGE};
    if (climb && !(prob.task.step_distance_m > 0)) modes[0] = TLDR_SUPPORT_EDGE;
    sched s;
    snprintf(path, sizeof path, "%s/results/%s/schedule.csv", root, name);
    if (sched_load(path, cp.K, modes, 2, &s, msg, sizeof msg) != 0) {
        tap_ok(0, "%s: %s", name, msg);
        return;
    }
    tldr_sim_task task;
    memset(&task, 0, sizeof task);
    task.kind = climb ? TLDR_SIM_CLIMB : TLDR_SIM_ROLL;
    task.target_rad = climb ? 0.0 : prob.task.target_roll_rad;
    task.end_at_rest = prob.task.end_at_rest;
    task.margin_m = prob.task.margin_m;
    task.t_final_s = s.t[s.n - 1];
    task.theta0_rad = s.th[0];
    task.theta_dot0_radps = s.thd[0];
    for (int i = 0; i < cp.K; i++) {
        task.l0_m[i] = s.l[i];
        task.ldot0_mps[i] = s.ld[i];
    }
    task.start_on_edge = climb && modes[0] == TLDR_SUPPORT_EDGE;
    tldr_sim_settings set;
    tldr_sim_settings_default(&set);
    double cpu[3];
    for (int rep = 0; rep < 3; rep++) {
        tldr_sim *sim = NULL;
        if (tldr_sim_create(&sim, &cp, &set, &task, &err) != TLDR_OK ||
            tldr_sim_run(sim, sched_setpoints, &s, sched_plan, &s, &err) != TLDR_OK) {
            tap_ok(0, "%s: replay: %s", name, err.msg);
            tldr_sim_free(sim);
            sched_free(&s);
            return;
        }
        const tldr_sim_verification *v = tldr_sim_get_verification(sim);
        cpu[rep] = v->cpu_s;
        if (rep == 0) {
            tap_ok(v->completed && isfinite(v->energy_residual_J) && v->steps > 0,
                   "%s: replay of %.3f s completes (%ld steps, %ld rhs, %ld Jacobians, %ld root events, %ld restarts)",
                   name, task.t_final_s, v->steps, v->rhs_evals, v->jac_evals, v->root_events, v->restarts);
            if (must_verify) tap_ok(v->verified, "%s: the shipped schedule verifies (%s)", name, v->verdict);
            if (must_verify && !climb && task.end_at_rest) /* the robot is wedged where it stopped, not rocking */
                tap_ok(fabs(v->theta_dot_end_radps) <= 1e-2, "%s: at rest after the settling time: %.4f rad/s "
                       "(at most 0.01)", name, v->theta_dot_end_radps);
            else tap_diag("%s: %s", name, v->verdict);
            double track = 0.0, Fm = 0.0;
            int rt = 0;
            for (int i = 0; i < cp.K; i++) {
                if (v->tracking_max_m[i] > track) { track = v->tracking_max_m[i]; rt = i; }
                Fm = fmax(Fm, v->force_max_N[i]);
            }
            tap_diag("%s: theta at plan end %.4f rad (plan %.4f), at %.2f s %.4f rad, rate %.4f rad/s; plan deviation "
                     "max %.4f rad", name, v->theta_plan_end_rad, s.th[s.n - 1], v->t_end_s, v->theta_end_rad,
                     v->theta_dot_end_radps, v->theta_plan_dev_max_rad);
            tap_diag("%s: tracking max %.2f mm (rod %d), force max %.1f N (limit %.0f), support min: ground %.2f N "
                     "(plan %.2f), edge %.2f N (plan %.2f)", name, 1e3 * track, rt, Fm, cp.F_max, v->ground_N_min,
                     v->plan_ground_N_min, v->edge_N_min, v->plan_edge_N_min);
            tap_diag("%s: lift-offs %d (longest %.3f s), slip %.1f mm, largest contact force %.1f N (%s), fastest "
                     "touch-down %.3f m/s (%s at %.2f s, peak %.1f N), climb %s", name, v->liftoff_count,
                     v->liftoff_longest_s, 1e3 * v->slip_distance_m, v->contact_max_N, v->contact_max_name,
                     v->touchdown_max_mps, v->touchdown_name, v->touchdown_s, v->touchdown_peak_N,
                     climb ? (v->climbed ? "done" : "not done") : "-");
            tap_diag("%s: energy: dE %.4g J = work %.4g + dissipation %.4g + friction %.4g + residual %.3g J", name,
                     v->energy_end_J - v->energy0_J, v->actuator_work_J, v->contact_dissipation_J, v->friction_work_J,
                     v->energy_residual_J);
            if (outdir) {
                snprintf(path, sizeof path, "%s/%s-simulation.csv", outdir, name);
                FILE *f = fopen(path, "w");
                if (f) { tldr_sim_write_csv(sim, f, &err); fclose(f); }
                snprintf(path, sizeof path, "%s/%s-verification.json", outdir, name);
                f = fopen(path, "w");
                if (f) { fputs("{\n", f); tldr_sim_write_verification_json(sim, f, &err); fputs("\n}\n", f); fclose(f); }
                snprintf(path, sizeof path, "%s/%s-verify.svg", outdir, name);
                tldr_sim_plot(sim, path, name, &err);
            }
        }
        tldr_sim_free(sim);
    }
    qsort(cpu, 3, sizeof cpu[0], cmp_double);
    tap_diag("%s: CPU per replay (median of 3) %.3f s for %.2f s simulated", name, cpu[1],
             task.t_final_s + set.settle_s);
    sched_free(&s);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_sim_shipped SOURCE_ROOT [OUTDIR]");
        return tap_done();
    }
    const char *names[] = {"roll", "leverage", "obstacle"};
    /* the obstacle verifies as the firmware plays it (tests/app/test_shipped_verdicts.c); played from the schedule's
     * interpolant, without the table's touch-down holds (docs/export-format.md), a rod lands too fast */
    const int must_verify[] = {1, 1, 0};
    for (int k = 0; k < 3; k++) replay(argv[1], names[k], must_verify[k], argc > 2 ? argv[2] : NULL);
    return tap_done();
}
