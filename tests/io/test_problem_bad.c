/* Every bad fixture in tests/io/data/bad must fail with TLDR_ERR_INPUT and the exact "FILE:LINE:COL: " prefix,
 * and its message must contain the expected fragment (the key path and the reason). Also: I/O errors, the
 * untouched output struct on failure, and string-input errors.
 * Usage: test_problem_bad DATA_DIR */
#include <string.h>

#include "io/problem.h"
#include "tap.h"

typedef struct bad_case {
    const char *file;
    int line, col;
    const char *fragment;
} bad_case;

static const bad_case cases[] = {
    {"syntax_indent.yaml", 3, 8, "YAML syntax error: mapping values are not allowed in this context"},
    {"syntax_flow.yaml", 2, 5, "YAML syntax error: did not find expected ',' or '}' (while parsing a flow mapping "
                               "that started at 1:8)"},
    {"syntax_tab.yaml", 2, 1, "YAML syntax error: found character that cannot start any token"},
    {"bad_utf8.yaml", 2, 17, "invalid leading UTF-8 octet (byte 0xFF at offset 23)"},
    {"unknown_top.yaml", 2, 1, "unknown key robt (did you mean \"robot\"?); accepted keys in the top level: name, "
                               "robot, world, task, model, limits, objective, horizon, transcription, solver"},
    {"unknown_nested.yaml", 4, 3, "unknown key robot.masss (did you mean \"mass\"?); accepted keys in robot: radius, "
                                  "mass, inertia"},
    {"unknown_solver.yaml", 12, 3, "unknown key solver.tolerance; accepted keys in solver: tol, max_iter,"},
    {"type_mapping.yaml", 5, 5, "robot.mass must be a number in kg (got a mapping)"},
    {"type_list.yaml", 7, 13, "task.distance must be a number in m (got a list)"},
    {"type_abc.yaml", 4, 9, "robot.mass must be a number in kg (got abc)"},
    {"type_float_int.yaml", 11, 14, "transcription.intervals must be an integer, not a fraction or exponent "
                                    "(got 100.5)"},
    {"type_quoted_number.yaml", 4, 9, "robot.mass must be a number in kg (got the quoted string \"25\""},
    {"null_value.yaml", 4, 3, "robot.mass has no value; expected a number in kg"},
    {"section_scalar.yaml", 10, 8, "world must be a mapping with keys gravity, friction (got 9.81)"},
    {"duplicate.yaml", 5, 3, "duplicate key robot.radius (first given at 3:3)"},
    {"duplicate_top.yaml", 10, 1, "duplicate key task (first given at 5:1)"},
    {"missing_mass.yaml", 2, 1, "missing required key robot.mass"},
    {"missing_distance.yaml", 5, 1, "missing required key task.distance"},
    {"missing_limits.yaml", 3, 1, "missing required section limits"},
    {"mass_negative.yaml", 4, 9, "robot.mass must be > 0 kg (got -3)"},
    {"radius_zero.yaml", 3, 11, "robot.radius must be > 0 m (got 0)"},
    {"inertia_negative.yaml", 5, 12, "robot.inertia must be > 0 kg m^2 (got -1.6)"},
    {"gravity_negative.yaml", 11, 12, "world.gravity must be > 0 m/s^2 (got -9.81)"},
    {"force_zero.yaml", 9, 14, "limits.max_force must be > 0 N (got 0.0)"},
    {"distance_nan.yaml", 7, 13, "task.distance must be a finite number (got .nan)"},
    {"force_inf.yaml", 9, 14, "limits.max_force must be a finite number (got .inf)"},
    {"horizon_zero.yaml", 10, 10, "horizon must be > 0 s (got 0)"},
    {"effort_no_horizon.yaml", 10, 12, "objective min_effort needs horizon"},
    {"intervals_zero.yaml", 12, 14, "transcription.intervals must be an integer in 1..100000 (got 0)"},
    {"intervals_huge.yaml", 11, 14, "transcription.intervals must be an integer in 1..100000 (got 100001)"},
    {"refine_tol_one.yaml", 12, 15, "transcription.refine_tol must be in [0, 1) (a fraction of each constraint's "
                                    "scale; 0 = off), got 1.5"},
    {"refine_passes_many.yaml", 12, 18, "transcription.refine_passes must be an integer in 0..20 (got 21)"},
    {"intervals_octal.yaml", 11, 14, "transcription.intervals must be written without leading zeros (got 0100"},
    {"tol_zero.yaml", 11, 8, "solver.tol must be > 0 (got 0)"},
    {"print_level.yaml", 11, 16, "solver.print_level must be an integer in 0..12 (got 13)"},
    {"max_iter_negative.yaml", 11, 13, "solver.max_iter must be an integer >= 0 (got -1)"},
    {"model_typo.yaml", 10, 8, "unknown model \"consistant\" (did you mean \"consistent\"?); accepted: ideal-push, "
                               "consistent, paper, paper-corrected"},
    {"paper_no_rods.yaml", 10, 1, "model paper-corrected needs robot.rods (count, stroke, max_force, ...)"},
    {"method_typo.yaml", 11, 11, "unknown transcription.method \"hermite_simpson\" (did you mean "
                                 "\"hermite-simpson\"?); accepted: trapezoid, hermite-simpson"},
    {"hessian_bad.yaml", 11, 12, "unknown solver.hessian \"bfgs\"; accepted: exact, limited-memory"},
    {"rods_no_stroke.yaml", 5, 3, "missing required key robot.rods.stroke (rod stroke l_max in m)"},
    {"consistent_no_rods.yaml", 8, 1, "model consistent needs robot.rods (count, stroke, max_force, ...)"},
    {"rods_with_limits.yaml", 9, 1, "limits.max_force is for model ideal-push; with rods use robot.rods.max_force"},
    {"distance_and_roll.yaml", 9, 3, "task.target_roll and task.distance both given; give one"},
    {"eps_order.yaml", 11, 3, "contact.eps_final (0.01) must not exceed contact.eps_start (0.0001)"},
    {"rods_count.yaml", 5, 17, "robot.rods.count must be an integer in 1..32 (got 0)"},
    {"friction_negative.yaml", 8, 10, "world.friction.tip must be >= 0 (got -0.2)"},
    {"leverage_ideal.yaml", 5, 1, "task.leverage_only needs rods (model consistent)"},
    {"climb_with_target.yaml", 9, 3, "task.target_roll is for task roll, not climb"},
    {"climb_too_high.yaml", 6, 1, "task.step_height (0.5 m) must be below robot.radius (0.4 m) to pivot on the edge"},
    {"paper_grip.yaml", 8, 13, "world.friction.sphere = 1.5 is outside [0, 1]: model paper-corrected reads it as the "
                               "paper's grip fraction mu_rs"},
    {"linear_solver.yaml", 11, 18, "unknown solver.linear_solver \"ma97\"; accepted: mumps"},
    {"objective_typo.yaml", 10, 12, "unknown objective \"min-time\" (did you mean \"min_time\"?); accepted: min_time, "
                                    "min_effort"},
    {"task_type.yaml", 6, 9, "unknown task.type \"jump\"; accepted: roll, climb"},
    {"bool_bad.yaml", 11, 20, "solver.derivative_test must be true or false (got maybe)"},
    {"name_bad.yaml", 1, 7, "name \"my robot\" may only contain letters, digits, '.', '_' and '-'"},
    {"name_dotdot.yaml", 1, 7, "name \"..\" must not be \".\" or \"..\""},
    {"bad+name.yaml", 1, 1, "no name given, and the file name \"bad+name\" may only contain"},
    {"two_docs.yaml", 10, 1, "a problem file holds exactly one YAML document"},
    {"empty.yaml", 1, 1, "the problem file is empty"},
    {"top_list.yaml", 1, 1, "the top level must be a mapping"},
    {"alias.yaml", 7, 9, "YAML aliases (*name) are not supported"},
    {"tag.yaml", 4, 9, "YAML tags (!!float) are not supported"},
    /* contact.sequencing / schedule / warm_start (scheduled contact mode) */
    {"sequencing_typo.yaml", 10, 15, "unknown contact.sequencing \"schedule\" (did you mean \"scheduled\"?); "
                                     "accepted: implicit, scheduled"},
    {"warm_typo.yaml", 10, 15, "unknown contact.warm_start \"schedule\" (did you mean \"scheduled\"?)"},
    {"schedule_index.yaml", 11, 17, "contact.schedule[1] = 10 is not a rod: robot.rods.count is 10 (indices 0..9)"},
    {"schedule_item.yaml", 11, 17, "contact.schedule[1] must be a rod index or none (got left)"},
    {"schedule_empty.yaml", 11, 13, "contact.schedule is an empty list"},
    {"schedule_repeat.yaml", 11, 17, "contact.schedule[1] repeats the entry before it"},
    {"schedule_unused.yaml", 10, 3, "contact.schedule is used only with contact.sequencing scheduled or "
                                    "contact.warm_start scheduled"},
    {"warm_with_scheduled.yaml", 11, 15, "contact.warm_start scheduled is for contact.sequencing implicit"},
    {"schedule_leverage.yaml", 11, 15, "contact.sequencing scheduled needs pushing rods; task.leverage_only"},
    {"schedule_climb.yaml", 10, 15, "contact.sequencing scheduled is for task roll"},
    {"schedule_paper.yaml", 10, 23, "contact.warm_start scheduled needs the rods of model consistent (got model "
                                    "paper)"},
};

static void check_bad_file(const char *dir, const bad_case *c)
{
    char path[1024], prefix[1200];
    snprintf(path, sizeof path, "%s/bad/%s", dir, c->file);
    snprintf(prefix, sizeof prefix, "%s:%d:%d: ", path, c->line, c->col);

    tldr_problem p, before;
    memset(&p, 0x5A, sizeof p); /* a sentinel pattern: a failed load must not touch the output */
    before = p;
    tldr_error err = {0};
    tldr_status st = tldr_problem_load(path, &p, &err);
    int prefix_ok = strncmp(err.msg, prefix, strlen(prefix)) == 0;
    int fragment_ok = strstr(err.msg + (prefix_ok ? strlen(prefix) : 0), c->fragment) != NULL;
    if (!tap_ok(st == TLDR_ERR_INPUT && err.code == TLDR_ERR_INPUT && prefix_ok && fragment_ok,
                "%s: TLDR_ERR_INPUT at %d:%d with \"%s\"", c->file, c->line, c->col, c->fragment))
        tap_diag("status %d, message: %s", (int)st, err.msg);
    tap_ok(memcmp(&p, &before, sizeof p) == 0, "%s: output struct untouched on failure", c->file);
}

static void check_exact_messages(const char *dir)
{
    /* The issue's own example, byte for byte (modulo the directory). */
    char path[1024], want[1200];
    snprintf(path, sizeof path, "%s/bad/mass_negative.yaml", dir);
    snprintf(want, sizeof want, "%s:4:9: robot.mass must be > 0 kg (got -3)", path);
    tldr_problem p;
    tldr_error err = {0};
    tldr_problem_load(path, &p, &err);
    if (!tap_ok(strcmp(err.msg, want) == 0, "whole message for a negative mass")) tap_diag("got: %s", err.msg);
}

static void check_io_errors(const char *dir)
{
    char path[1024];
    tldr_problem p;
    tldr_error err = {0};
    snprintf(path, sizeof path, "%s/bad/no-such-file.yaml", dir);
    tldr_status st = tldr_problem_load(path, &p, &err);
    char want[1200];
    snprintf(want, sizeof want, "%s: cannot open problem file: No such file or directory", path);
    if (!tap_ok(st == TLDR_ERR_IO && strcmp(err.msg, want) == 0, "nonexistent file: TLDR_ERR_IO with strerror"))
        tap_diag("status %d, message: %s", (int)st, err.msg);

    st = tldr_problem_load(dir, &p, &err);
    if (!tap_ok(st == TLDR_ERR_IO && strstr(err.msg, "Is a directory") != NULL, "a directory: TLDR_ERR_IO"))
        tap_diag("status %d, message: %s", (int)st, err.msg);
}

/* String input: FILE is the display name; errors deep in flow style still get exact positions. */
static void check_string_errors(void)
{
    static const struct {
        const char *text, *want;
    } s[] = {
        {"robot: {radius: 0.4, mass: 1e999}\n", "mem:1:28: robot.mass is too large for a double (got 1e999)"},
        {"robot: {radius: 0.4, mass: 2}\ntask: {type: roll, distance: -.INF}\n",
         "mem:2:30: task.distance must be a finite number (got -.INF)"},
        {"robot: {radius: 0.4, mass: 2}\ntask: {type: roll, distance: 1}\nlimits: {max_force: nan}\n",
         "mem:3:21: limits.max_force must be a finite number (got nan)"},
        {"robot: {radius: 0x10, mass: 2}\n", "mem:1:17: robot.radius must be a number in m (got 0x10)"},
        {"robot: {radius: 1_000, mass: 2}\n", "mem:1:17: robot.radius must be a number in m (got 1_000)"},
        {"solver: {max_iter: 99999999999999999999}\n",
         "mem:1:20: solver.max_iter must be an integer >= 0 (got 99999999999999999999)"},
        {"solver: {max_iter: 1e3}\n",
         "mem:1:20: solver.max_iter must be an integer, not a fraction or exponent (got 1e3)"},
        {"robot:\n  radius: 0.4\n  mass: 25 kg\n",
         "mem:3:9: robot.mass must be a number in kg (got 25 kg; write the number only, in kg)"},
        {"robot: {radius: 0.4, mass: 25, Mass: 3}\n",
         "mem:1:32: unknown key robot.Mass (did you mean \"mass\"?); accepted keys in robot: radius, mass, inertia, rods"},
        {"model: |\n  ideal-push\n", "mem:1:8: unknown model \"ideal-push\\x0A\" (did you mean \"ideal-push\"?); "
                                  "accepted: ideal-push, consistent, paper, paper-corrected"},
        {"solver: {derivative_test: 1}\n", "mem:1:27: solver.derivative_test must be true or false (got 1)"},
        {"{robot: 1}: 2\n", "mem:1:1: keys in the top level must be plain words (got a mapping as a key)"},
        {"name: \"a\\0b\"\n", "mem:1:7: name \"a\\x00b\" contains a NUL character"},
        {"robot:\n  radius: 0.4\n  mass: 25\ntask:\n  type: roll\n  distance: 1\nlimits:\n  max_force: 10\n"
         "objective: min_effort\nhorizon:\n",
         "mem:10:1: horizon has no value; expected a number in s"},
    };
    for (size_t i = 0; i < sizeof s / sizeof s[0]; i++) {
        tldr_problem p;
        tldr_error err = {0};
        tldr_status st = tldr_problem_parse_string(s[i].text, "mem", &p, &err);
        if (!tap_ok(st == TLDR_ERR_INPUT && strcmp(err.msg, s[i].want) == 0, "string case %zu: %s", i, s[i].want))
            tap_diag("status %d, message: %s", (int)st, err.msg);
    }
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_problem_bad DATA_DIR");
        return tap_done();
    }
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) check_bad_file(argv[1], &cases[i]);
    check_exact_messages(argv[1]);
    check_io_errors(argv[1]);
    check_string_errors();
    return tap_done();
}
