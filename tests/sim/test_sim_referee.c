/* The referee on hand-made rod programs (synthetic.h): a push that respects every limit replays as verified; the
 * same program through actuators with half the force limit fails on saturation; touching down fast fails with the
 * touch-down speed and its contact force peak. Also checks the outputs (CSV, JSON, SVG) of a run. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/sim.h"
#include "synthetic.h"
#include "tap.h"

static synth S;

static void base_program(synth *s)
{
    memset(s, 0, sizeof *s);
    tldr_consistent_params_default(&s->p); /* paper robot, Earth, 10 rods, 50 N, 0.1 m/s */
    s->theta0 = 0.12;
    s->v_touch = 0.01;
    s->F_push = 30.0;
    s->zeta_end = 0.36;
    s->v_retract = 0.05;
    s->t_final = 2.4;
}

static const tldr_sim_verification *replay(const synth *s, const tldr_consistent_params *robot, tldr_sim **sim,
                                           const char *what)
{
    tldr_sim_settings set;
    tldr_sim_settings_default(&set);
    set.settle_s = 0.5;
    tldr_sim_task task;
    synth_task(s, 0.0, &task);
    tldr_error err = {TLDR_OK, ""};
    *sim = NULL;
    tldr_status st = tldr_sim_create(sim, robot, &set, &task, &err);
    if (st == TLDR_OK) st = tldr_sim_run(*sim, synth_setpoints, (void *)s, synth_plan, (void *)s, &err);
    if (!tap_ok(st == TLDR_OK, "%s: replay runs (%s)", what, err.msg)) return NULL;
    const tldr_sim_verification *v = tldr_sim_get_verification(*sim);
    tap_diag("%s: %s", what, v->verdict);
    return v;
}

static size_t count_lines(const char *buf)
{
    size_t n = 0;
    for (const char *c = buf; *c; c++) n += *c == '\n';
    return n;
}

static void check_outputs(tldr_sim *sim)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    tldr_error err = {TLDR_OK, ""};
    tldr_status st = tldr_sim_write_csv(sim, f, &err);
    fclose(f);
    const tldr_sim_verification *v = tldr_sim_get_verification(sim);
    const size_t rows = count_lines(buf) - 1, want = (size_t)floor(v->t_end_s * 200.0 + 1e-9) + 1;
    tap_ok(st == TLDR_OK && strncmp(buf, "t [s],X [m],Y [m],theta [rad],l_0 [m]", 37) == 0 &&
               strstr(buf, ",N_shell_ground [N],T_shell_ground [N],N_tip0_ground [N]") &&
               strstr(buf, ",F_0 [N],l_ref_0 [m],track_err_0 [m]") && !strstr(buf, "shell_step"),
           "CSV: header with units, contact and actuator columns (no step columns on flat ground)");
    tap_ok(rows >= want && rows <= want + (size_t)v->root_events + 2,
           "CSV: %zu rows = %zu at 200 Hz + events (%ld root events)", rows, want, v->root_events);
    free(buf);
    buf = NULL;
    f = open_memstream(&buf, &len);
    fputs("{\n", f);
    st = tldr_sim_write_verification_json(sim, f, &err);
    fputs("\n}\n", f);
    fclose(f);
    int depth = 0, min_depth = 0;
    for (const char *c = buf; *c; c++) {
        depth += (*c == '{' || *c == '[') - (*c == '}' || *c == ']');
        if (depth < min_depth) min_depth = depth;
    }
    tap_ok(st == TLDR_OK && depth == 0 && min_depth == 0 && strstr(buf, "\"verification\": {") &&
               strstr(buf, "\"verdict\": \"verified\"") && strstr(buf, "\"residual_J\": "),
           "JSON: a balanced \"verification\" object with the verdict and the energy balance");
    free(buf);
    const char *path = "test_sim_referee_verify.svg";
    st = tldr_sim_plot(sim, path, "synthetic push", &err);
    f = fopen(path, "r");
    char head[256] = "";
    size_t got = f ? fread(head, 1, sizeof head - 1, f) : 0;
    if (f) fclose(f);
    head[got] = '\0';
    tap_ok(st == TLDR_OK && strstr(head, "<svg"), "verify.svg written (%s)", err.msg);
    /* where librsvg's converter is installed (CI), the file must also render */
    if (system("command -v rsvg-convert >/dev/null 2>&1") == 0)
        tap_ok(system("rsvg-convert -o test_sim_referee_verify.png test_sim_referee_verify.svg") == 0,
               "verify.svg renders with rsvg-convert");
    else
        tap_diag("rsvg-convert not installed: rendering of verify.svg not checked");
    remove("test_sim_referee_verify.png");
    if (!getenv("KEEP_SVG")) remove(path);
}


/* A rod under the sphere that extends: the sphere rides up on it, off the ground the plan rolls on. */
static tldr_status stilt_setpoints(void *ctx, double t, tldr_sim_setpoint *sp, tldr_error *err)
{
    (void)ctx; (void)err;
    for (int i = 0; i < 10; i++) sp[i] = (tldr_sim_setpoint){0.0, 0.0, 0.0};
    const double v = 0.04, l = fmin(v * t, 0.04);
    sp[0] = (tldr_sim_setpoint){l, l < 0.04 ? v : 0.0, 35.0};
    return TLDR_OK;
}

static tldr_status rest_plan(void *ctx, double t, tldr_sim_plan_point *p, tldr_error *err)
{
    (void)ctx; (void)t; (void)err;
    memset(p, 0, sizeof *p);
    p->support_N = 42.0;
    p->support = TLDR_SUPPORT_ROLL;
    return TLDR_OK;
}

/* A plan that pivots on the edge from t = 0.1 s. */
static tldr_status edge_plan(void *ctx, double t, tldr_sim_plan_point *p, tldr_error *err)
{
    (void)ctx; (void)err;
    memset(p, 0, sizeof *p);
    p->support_N = 42.0;
    p->support = t >= 0.1 ? TLDR_SUPPORT_EDGE : TLDR_SUPPORT_ROLL;
    return TLDR_OK;
}

static tldr_status hold_setpoints(void *ctx, double t, tldr_sim_setpoint *sp, tldr_error *err)
{
    (void)ctx; (void)t; (void)err;
    for (int i = 0; i < 10; i++) sp[i] = (tldr_sim_setpoint){0.0, 0.0, 0.0};
    return TLDR_OK;
}

/* Rod 5 points up, in the air: its setpoint is 20 mm with a constant force feed-forward (hold_ff_N). */
static double hold_ff_N;
static tldr_status up_rod_setpoints(void *ctx, double t, tldr_sim_setpoint *sp, tldr_error *err)
{
    (void)ctx; (void)t; (void)err;
    for (int i = 0; i < 10; i++) sp[i] = (tldr_sim_setpoint){0.0, 0.0, 0.0};
    sp[5] = (tldr_sim_setpoint){0.02, 0.0, hold_ff_N};
    return TLDR_OK;
}

static const tldr_sim_verification *run_task(const tldr_consistent_params *p, const tldr_sim_task *task,
                                             tldr_sim_setpoint_fn fn, tldr_sim_plan_fn plan, tldr_sim **sim,
                                             const char *what)
{
    tldr_sim_settings set;
    tldr_sim_settings_default(&set);
    set.settle_s = 0.2;
    tldr_error err = {TLDR_OK, ""};
    *sim = NULL;
    tldr_status st = tldr_sim_create(sim, p, &set, task, &err);
    if (st == TLDR_OK) st = tldr_sim_run(*sim, fn, NULL, plan, NULL, &err);
    if (!tap_ok(st == TLDR_OK, "%s: replay runs (%s)", what, err.msg)) return NULL;
    const tldr_sim_verification *v = tldr_sim_get_verification(*sim);
    tap_diag("%s: %s", what, v->verdict);
    return v;
}

static void more_criteria(void)
{
    tldr_sim *sim;
    /* lift-off: on the Moon a 50 N rod lifts the 42 N robot on a stilt while the plan has it rolling on the ground */
    tldr_consistent_params moon;
    tldr_consistent_params_default(&moon);
    moon.g = 1.62;
    tldr_sim_task task;
    memset(&task, 0, sizeof task);
    task.kind = TLDR_SIM_ROLL;
    task.t_final_s = 1.5;
    task.end_at_rest = 1;
    const tldr_sim_verification *v = run_task(&moon, &task, stilt_setpoints, rest_plan, &sim, "stilt");
    if (v)
        tap_ok(!v->verified && strstr(v->verdict, "shell lifts off its planned support") && v->liftoff_count >= 1 &&
                   v->liftoff_longest_s > 0.5,
               "stilt: lift-off reported (%d interval(s), longest %.3f s from %.3f s)", v->liftoff_count,
               v->liftoff_longest_s, v->liftoff_count ? v->liftoff[0].t0_s : NAN);
    tldr_sim_free(sim);

    /* slip: the sound push on a slippery floor (mu_s = 0.005, mu_t = 0.05 where the plan assumed 0.5 and 0.5) */
    tldr_consistent_params ice = S.p;
    ice.mu_s = 0.005;
    ice.mu_t = 0.05;
    v = replay(&S, &ice, &sim, "slippery floor");
    if (v)
        tap_ok(!v->verified && strstr(v->verdict, "shell slips") && v->slip_distance_m > 0.01 &&
                   v->friction_use_ground_max > 0.99,
               "slippery floor: slip of %.1f mm reported, friction use %.3f", 1e3 * v->slip_distance_m,
               v->friction_use_ground_max);
    tldr_sim_free(sim);

    /* climb verdicts: resting on the top beyond the edge passes; resting before the step fails */
    tldr_consistent_params step;
    tldr_consistent_params_default(&step);
    step.g = 1.62;
    step.h = 0.06;
    step.x_e = 1.0;
    memset(&task, 0, sizeof task);
    task.kind = TLDR_SIM_CLIMB;
    task.t_final_s = 0.5;
    task.margin_m = 0.05;
    task.start_free = 1;
    task.X0_m = 1.1;
    task.Y0_m = step.r + step.h - 4e-4;
    v = run_task(&step, &task, hold_setpoints, NULL, &sim, "on the top");
    if (v) tap_ok(v->verified && v->climbed && v->on_top, "on the top: climbed (x_cm %.3f m, goal %.3f m)", v->x_cm_end_m,
                  v->x_cm_goal_m);
    tldr_sim_free(sim);
    /* the plan pivots from 0.1 s and a stilt lifts the shell off the top: off its planned support */
    v = run_task(&step, &task, stilt_setpoints, edge_plan, &sim, "stilt on the top");
    if (v)
        tap_ok(!v->verified && strstr(v->verdict, "shell lifts off its planned support") && v->liftoff_count >= 1 &&
                   v->edge_first_contact_s < v->plan_edge_from_s && fabs(v->plan_edge_from_s - 0.1) < 0.01,
               "stilt on the top: lift-off from the edge reported (%d interval(s), from %.3f s; on the step from %.3f "
               "s, the plan from %.3f s)", v->liftoff_count, v->liftoff_count ? v->liftoff[0].t0_s : NAN,
               v->edge_first_contact_s, v->plan_edge_from_s);
    tldr_sim_free(sim);
    task.start_free = 0; /* on the ground before the step */
    v = run_task(&step, &task, hold_setpoints, NULL, &sim, "before the step");
    if (v) tap_ok(!v->verified && !v->climbed && strstr(v->verdict, "climb not completed"),
                  "before the step: climb not completed (%s)", v->verdict);
    tldr_sim_free(sim);
    /* the plan pivots from 0.1 s while the shell still rests on the ground before the step: it is late (here it
     * never arrives), which is not a lift-off; the climb verdict says what failed */
    v = run_task(&step, &task, hold_setpoints, edge_plan, &sim, "late for the edge");
    if (v)
        tap_ok(!v->verified && strstr(v->verdict, "climb not completed") && v->liftoff_count == 0 &&
                   isnan(v->edge_first_contact_s) && fabs(v->plan_edge_from_s - 0.1) < 0.01 && v->ground_N_min > 0.0,
               "late for the edge: no lift-off while the ground carries the shell (%d lift-offs, ground at least %.1f N, "
               "pivot planned from %.3f s, on the step: %s; %s)", v->liftoff_count, v->ground_N_min,
               v->plan_edge_from_s, isnan(v->edge_first_contact_s) ? "never" : "yes", v->verdict);
    tldr_sim_free(sim);

    /* after the plan the last setpoints stay in the servos, force feed-forward included, as the firmware player
     * holds its last sample: a free rod whose loop carries 20 N of feed-forward ends F_ff / kp further out than
     * one without, 0.2 s after the plan's end */
    memset(&task, 0, sizeof task);
    task.kind = TLDR_SIM_ROLL;
    task.t_final_s = 0.3;
    task.end_at_rest = 1;
    task.l0_m[5] = 0.02;
    double l_end[2] = {NAN, NAN};
    for (int k = 0; k < 2; k++) {
        hold_ff_N = k ? 20.0 : 0.0;
        v = run_task(&S.p, &task, up_rod_setpoints, NULL, &sim, k ? "free rod, 20 N feed-forward" : "free rod");
        double y[64];
        tldr_error e = {TLDR_OK, ""};
        if (v && tldr_sim_state_size(sim) <= 64 && tldr_sim_final_state(sim, y, &e) == TLDR_OK) l_end[k] = y[3 + 5];
        tldr_sim_free(sim);
    }
    const double kp = S.p.m_r * pow(2.0 * acos(-1.0) * 30.0, 2); /* the default 30 Hz loop on the moving mass */
    tap_ok(fabs(l_end[1] - l_end[0] - 20.0 / kp) < 0.1 * 20.0 / kp,
           "the force feed-forward is held after the plan: the free rod ends %.2f mm further out (F_ff / kp = %.2f mm)",
           1e3 * (l_end[1] - l_end[0]), 1e3 * 20.0 / kp);

    /* sample-and-hold setpoints at 100 Hz: the sound push still verifies, with a restart per sample */
    tldr_sim_settings set;
    tldr_sim_settings_default(&set);
    set.settle_s = 0.5;
    set.actuator.hold_s = 0.01;
    synth_task(&S, 0.0, &task);
    tldr_error err = {TLDR_OK, ""};
    tldr_status st = tldr_sim_create(&sim, &S.p, &set, &task, &err);
    if (st == TLDR_OK) st = tldr_sim_run(sim, synth_setpoints, &S, synth_plan, &S, &err);
    v = st == TLDR_OK ? tldr_sim_get_verification(sim) : NULL;
    tap_ok(v && v->verified && v->restarts >= (long)(task.t_final_s / 0.01) - 1,
           "setpoints held at 100 Hz: %s, %ld integrator restarts, %ld steps", v ? v->verdict : err.msg,
           v ? v->restarts : 0, v ? v->steps : 0);
    tldr_sim_free(sim);
}

int main(void)
{
    /* 1. a sound program: slow touch-down (10 mm/s), 30 N of 50 N, rod speed below 0.1 m/s */
    base_program(&S);
    const int built = synth_build(&S);
    if (!tap_ok(built == 0, "program fits: touch at %.3f s, push until %.3f s, plan ends at %.4f rad", S.t_touch,
                S.t_push_end, S.th[S.n - 1]))
        return tap_done();
    tldr_sim *sim = NULL;
    const tldr_sim_verification *v = replay(&S, &S.p, &sim, "sound push");
    if (v) {
        tap_ok(v->verified, "sound push: verified (%s)", v->verdict);
        tap_ok(v->tracking_max_m[0] < 0.5 * 5e-3 && v->force_max_N[0] > 0.9 * S.F_push &&
                   v->saturated_s[0] == 0.0 && v->touchdowns >= 1 && v->touchdown_max_mps < 0.02,
               "sound push: rod 0 tracks within %.2f mm, pushes %.1f N unsaturated, %d touch-downs, fastest %.4f m/s",
               1e3 * v->tracking_max_m[0], v->force_max_N[0], v->touchdowns, v->touchdown_max_mps);
        tap_ok(fabs(v->theta_plan_end_rad - S.th[S.n - 1]) < 0.02,
               "sound push: roll angle at the plan's end %.4f rad, plan %.4f rad", v->theta_plan_end_rad, S.th[S.n - 1]);
        check_outputs(sim);
    }
    tldr_sim_free(sim);

    /* 2. the same program through actuators with half the force limit */
    tldr_consistent_params weak = S.p;
    weak.F_max = 0.5 * S.p.F_max;
    v = replay(&S, &weak, &sim, "half force limit");
    if (v)
        tap_ok(!v->verified && strstr(v->verdict, "rod 0 at its force limit 25 N") && v->saturated_s[0] > 0.1,
               "half force limit: fails on saturation, %.3f s at 25 N (%s)", v->saturated_s[0], v->verdict);
    tldr_sim_free(sim);

    /* 3. the same push after a fast touch-down: rod 0 meets the ground at 0.1 m/s */
    synth fast;
    base_program(&fast);
    fast.v_touch = 0.1; /* reached after 5 mm at 1 m/s^2: the tip meets the ground at sqrt(2 a 2.9 mm) = 0.076 m/s */
    synth_build(&fast);
    v = replay(&fast, &fast.p, &sim, "fast touch-down");
    if (v) {
        char want[64];
        snprintf(want, sizeof want, "rod 0 touches down at %.2f m/s", v->touchdown_max_mps);
        tap_ok(!v->verified && strstr(v->verdict, want) && v->touchdown_max_mps > 0.06,
               "fast touch-down: fails with the touch-down speed %.3f m/s (%s)", v->touchdown_max_mps, v->verdict);
        tap_ok(strstr(v->verdict, "contact force peak") && v->touchdown_peak_N > 1.0,
               "fast touch-down: the verdict reports the contact force peak (%.1f N)", v->touchdown_peak_N);
    }
    tldr_sim_free(sim);
    more_criteria();
    return tap_done();
}
