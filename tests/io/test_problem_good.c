/* Good problem files: values, defaults, source locations, and the print -> load round trip.
 * Usage: test_problem_good DATA_DIR PROBLEMS_DIR */
#include <stdlib.h>
#include <string.h>

#include "io/problem.h"
#include "tap.h"

static int same_double(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* Every field the file format carries, compared bit for bit; provenance (source_path, *_loc) is left out because
 * it describes where a value was read, not the value. Returns the name of the first differing field or NULL. */
static const char *first_difference(const tldr_problem *a, const tldr_problem *b)
{
    if (strcmp(a->name, b->name) != 0) return "name";
    if (!same_double(a->robot.radius_m, b->robot.radius_m)) return "robot.radius";
    if (!same_double(a->robot.mass_kg, b->robot.mass_kg)) return "robot.mass";
    if (!same_double(a->robot.inertia_kgm2, b->robot.inertia_kgm2)) return "robot.inertia";
    if (a->robot.inertia_given != b->robot.inertia_given) return "robot.inertia_given";
    if (!same_double(a->world.gravity_mps2, b->world.gravity_mps2)) return "world.gravity";
    if (a->task.type != b->task.type) return "task.type";
    if (!same_double(a->task.distance_m, b->task.distance_m)) return "task.distance";
    if (a->model != b->model) return "model";
    if (!same_double(a->limits.max_force_N, b->limits.max_force_N)) return "limits.max_force";
    if (a->objective != b->objective) return "objective";
    if (!same_double(a->horizon_s, b->horizon_s)) return "horizon";
    if (a->horizon_given != b->horizon_given) return "horizon_given";
    if (!same_double(a->export_.rate_hz, b->export_.rate_hz)) return "export.rate";
    if (a->export_.rate_given != b->export_.rate_given) return "export.rate_given";
    if (a->transcription.method != b->transcription.method) return "transcription.method";
    if (a->transcription.intervals != b->transcription.intervals) return "transcription.intervals";
    if (a->transcription.refine_tol != b->transcription.refine_tol) return "transcription.refine_tol";
    if (a->jerk_regularization != b->jerk_regularization) return "jerk_regularization";
    if (a->transcription.refine_passes != b->transcription.refine_passes) return "transcription.refine_passes";
    if (!same_double(a->solver.tol, b->solver.tol)) return "solver.tol";
    if (!same_double(a->solver.homotopy_tol, b->solver.homotopy_tol)) return "solver.homotopy_tol";
    if (a->solver.max_iter != b->solver.max_iter) return "solver.max_iter";
    if (a->solver.print_level != b->solver.print_level) return "solver.print_level";
    if (!same_double(a->solver.max_cpu_time_s, b->solver.max_cpu_time_s)) return "solver.max_cpu_time";
    if (a->solver.hessian != b->solver.hessian) return "solver.hessian";
    if (a->solver.derivative_test != b->solver.derivative_test) return "solver.derivative_test";
    if (a->robot.rods.given != b->robot.rods.given) return "robot.rods";
    if (a->robot.rods.count != b->robot.rods.count) return "robot.rods.count";
    if (!same_double(a->robot.rods.phase_rad, b->robot.rods.phase_rad)) return "robot.rods.phase";
    if (!same_double(a->robot.rods.moving_mass_kg, b->robot.rods.moving_mass_kg)) return "robot.rods.moving_mass";
    if (!same_double(a->robot.rods.mass_radius_m, b->robot.rods.mass_radius_m)) return "robot.rods.mass_radius";
    if (a->robot.rods.mass_radius_given != b->robot.rods.mass_radius_given) return "robot.rods.mass_radius_given";
    if (!same_double(a->robot.rods.stroke_m, b->robot.rods.stroke_m)) return "robot.rods.stroke";
    if (!same_double(a->robot.rods.max_speed_mps, b->robot.rods.max_speed_mps)) return "robot.rods.max_speed";
    if (!same_double(a->robot.rods.max_force_N, b->robot.rods.max_force_N)) return "robot.rods.max_force";
    if (!same_double(a->robot.rods.max_accel_mps2, b->robot.rods.max_accel_mps2)) return "robot.rods.max_accel";
    if (!same_double(a->world.friction.sphere, b->world.friction.sphere)) return "world.friction.sphere";
    if (!same_double(a->world.friction.tip, b->world.friction.tip)) return "world.friction.tip";
    if (!same_double(a->world.friction.edge, b->world.friction.edge)) return "world.friction.edge";
    if (!same_double(a->task.step_height_m, b->task.step_height_m)) return "task.step_height";
    if (!same_double(a->task.step_distance_m, b->task.step_distance_m)) return "task.step_distance";
    if (!same_double(a->task.margin_m, b->task.margin_m)) return "task.margin";
    if (a->task.arrive_at_rest != b->task.arrive_at_rest) return "task.arrive_at_rest";
    if (!same_double(a->task.target_roll_rad, b->task.target_roll_rad)) return "task.target_roll";
    if (a->task.target_roll_given != b->task.target_roll_given) return "task.target_roll_given";
    if (a->task.end_at_rest != b->task.end_at_rest) return "task.end_at_rest";
    if (a->task.leverage_only != b->task.leverage_only) return "task.leverage_only";
    if (!same_double(a->regularization, b->regularization)) return "regularization";
    if (!same_double(a->contact.eps_start, b->contact.eps_start)) return "contact.eps_start";
    if (!same_double(a->contact.eps_final, b->contact.eps_final)) return "contact.eps_final";
    if (a->contact.sequencing != b->contact.sequencing) return "contact.sequencing";
    if (a->contact.warm_start != b->contact.warm_start) return "contact.warm_start";
    if (a->contact.schedule_given != b->contact.schedule_given) return "contact.schedule_given";
    if (a->contact.schedule_given) {
        if (a->contact.schedule_len != b->contact.schedule_len) return "contact.schedule_len";
        for (int i = 0; i < a->contact.schedule_len; i++)
            if (a->contact.schedule[i] != b->contact.schedule[i]) return "contact.schedule";
    }
    return NULL;
}

/* tldr_problem_print into a malloc'd string. */
static char *print_to_string(const tldr_problem *p)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) return NULL;
    tldr_problem_print(f, p);
    fclose(f);
    return buf;
}

/* load(print(p)) == p for every field, and print is a fixed point (printing the reloaded problem gives the same
 * text). Goes through a real file once so that tldr_problem_load is part of the loop. */
static void check_round_trip(const char *label, const tldr_problem *p)
{
    char *text = print_to_string(p);
    if (!tap_ok(text != NULL, "%s: printed", label)) return;
    tldr_problem q;
    tldr_error err = {0};
    tldr_status st = tldr_problem_parse_string(text, "<printed>", &q, &err);
    const char *diff = st == TLDR_OK ? first_difference(p, &q) : "load failed";
    if (!tap_ok(st == TLDR_OK && diff == NULL, "%s: print -> parse gives the identical problem", label))
        tap_diag("difference: %s; %s\n%s", diff, err.msg, text);

    char path[] = "/tmp/tldr-io-roundtrip-XXXXXX";
    int fd = mkstemp(path);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (f) {
        fputs(text, f);
        fclose(f);
        tldr_problem r;
        st = tldr_problem_load(path, &r, &err);
        diff = st == TLDR_OK ? first_difference(p, &r) : "load failed";
        if (!tap_ok(st == TLDR_OK && diff == NULL, "%s: print -> file -> load gives the identical problem", label))
            tap_diag("difference: %s; %s", diff, err.msg);
        remove(path);
    } else {
        tap_ok(0, "%s: could not create a temporary file", label);
    }

    char *again = st == TLDR_OK ? print_to_string(&q) : NULL;
    tap_ok(again && strcmp(text, again) == 0, "%s: printing the reloaded problem gives the same text", label);
    free(again);
    free(text);
}

static int load(const char *dir, const char *file, tldr_problem *p)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    tldr_error err = {0};
    tldr_status st = tldr_problem_load(path, p, &err);
    if (!tap_ok(st == TLDR_OK, "%s loads", file)) tap_diag("%s", err.msg);
    return st == TLDR_OK;
}

static void check_minimal(const char *data)
{
    tldr_problem p;
    if (!load(data, "good/minimal.yaml", &p)) return;
    char want_path[1024];
    snprintf(want_path, sizeof want_path, "%s/good/minimal.yaml", data);
    tap_ok(strcmp(p.source_path, want_path) == 0, "source_path is the path given");
    tap_ok(strcmp(p.name, "minimal") == 0, "name defaults to the basename without extension (got %s)", p.name);
    tap_ok(p.robot.radius_m == 0.4 && p.robot.mass_kg == 25.0, "radius 0.4 m, mass 25 kg (integer accepted)");
    tap_close(p.robot.inertia_kgm2, 1.6, 1e-15, "inertia defaults to 2/5 m r^2 = 0.4*25*0.4^2");
    tap_ok(p.robot.inertia_given == 0, "inertia_given = 0");
    tap_ok(p.world.gravity_mps2 == 9.81, "gravity defaults to 9.81 m/s^2");
    tap_ok(p.task.type == TLDR_TASK_ROLL && p.task.distance_m == 1.0, "task roll, 1 m");
    tap_ok(p.task.distance_loc.line == 9 && p.task.distance_loc.col == 13, "task.distance_loc = 9:13 (got %d:%d)",
           p.task.distance_loc.line, p.task.distance_loc.col);
    tap_ok(p.limits.max_force_N == 10.0, "max_force 10 N");
    tap_ok(p.limits.max_force_loc.line == 11 && p.limits.max_force_loc.col == 14,
           "limits.max_force_loc = 11:14 (got %d:%d)", p.limits.max_force_loc.line, p.limits.max_force_loc.col);
    tap_ok(p.model == TLDR_MODEL_IDEAL_PUSH, "model defaults to ideal-push");
    tap_ok(p.objective == TLDR_OBJ_MIN_TIME, "objective defaults to min_time");
    tap_ok(p.horizon_s == 100.0 && p.horizon_given == 0, "horizon defaults to 100 s (not given)");
    tap_ok(p.transcription.method == TLDR_TRANS_TRAPEZOID, "method defaults to trapezoid");
    tap_ok(p.transcription.intervals == 100, "intervals default to 100");
    tap_ok(p.solver.tol == 1e-9 && p.solver.homotopy_tol == 1e-5 && p.solver.max_iter == 3000 &&
               p.solver.print_level == 0,
           "solver tol 1e-9, homotopy_tol 1e-5, max_iter 3000, print_level 0");
    tap_ok(p.solver.max_cpu_time_s == 600.0 && p.solver.hessian == TLDR_HESS_EXACT && p.solver.derivative_test == 0,
           "solver max_cpu_time 600 s, hessian exact, no derivative test");
    check_round_trip("minimal", &p);
}

static void check_full(const char *data)
{
    tldr_problem p;
    if (!load(data, "good/full.yaml", &p)) return;
    tap_ok(strcmp(p.name, "full_Test-1.b") == 0, "name full_Test-1.b");
    tap_ok(p.robot.radius_m == 0.3 && p.robot.mass_kg == 12.0 && p.robot.inertia_kgm2 == 0.9 &&
               p.robot.inertia_given == 1,
           "robot 0.3 m, 12 kg, inertia 0.9e0 kg m^2 given");
    tap_ok(p.world.gravity_mps2 == 1.62, "gravity 1.62 from a flow mapping");
    tap_ok(p.task.distance_m == 2.5 && p.limits.max_force_N == 4.5, "distance 2.5 m, max_force +4.5 N");
    tap_ok(p.model == TLDR_MODEL_IDEAL_PUSH, "quoted enum \"ideal-push\" accepted");
    tap_ok(p.objective == TLDR_OBJ_MIN_EFFORT && p.horizon_s == 6.0 && p.horizon_given == 1,
           "min_effort with horizon 6 s");
    tap_ok(p.transcription.method == TLDR_TRANS_HERMITE_SIMPSON && p.transcription.intervals == 250,
           "hermite-simpson, 250 intervals");
    tap_ok(p.solver.tol == 1e-7 && p.solver.homotopy_tol == 2.5e-6 && p.solver.max_iter == 500 &&
               p.solver.print_level == 5 && p.solver.max_cpu_time_s == 30.5,
           "solver tol 1e-7, homotopy_tol 2.5e-6, max_iter 500, print_level 5, max_cpu_time 30.5 s");
    tap_ok(p.solver.hessian == TLDR_HESS_LIMITED_MEMORY && p.solver.derivative_test == 1,
           "hessian limited-memory, derivative_test yes");
    check_round_trip("full", &p);
}

/* contact.sequencing / schedule / warm_start: values, defaults and the round trip. */
static void check_scheduled(const char *data)
{
    tldr_problem p;
    if (!load(data, "good/scheduled.yaml", &p)) return;
    tap_ok(p.contact.sequencing == TLDR_SEQ_SCHEDULED && p.contact.warm_start == TLDR_WARM_NONE,
           "contact.sequencing scheduled, warm_start defaults to none");
    tap_ok(p.contact.schedule_given && p.contact.schedule_len == 3 && p.contact.schedule[0] == TLDR_SCHEDULE_NONE &&
               p.contact.schedule[1] == 0 && p.contact.schedule[2] == 9,
           "contact.schedule [none, 0, 9]");
    check_round_trip("scheduled", &p);
    tldr_error err = {0};
    const char *warm = "robot: {radius: 0.4, mass: 25, rods: {stroke: 0.1, max_force: 50}}\n"
                       "task: {type: roll, target_roll: 0.5}\ncontact: {warm_start: scheduled, schedule: auto}\n";
    tldr_status st = tldr_problem_parse_string(warm, "warm", &p, &err);
    tap_ok(st == TLDR_OK && p.contact.sequencing == TLDR_SEQ_IMPLICIT && p.contact.warm_start == TLDR_WARM_SCHEDULED &&
               !p.contact.schedule_given,
           "implicit (default) with warm_start scheduled, schedule auto = derived %s", err.msg);
    if (st == TLDR_OK) check_round_trip("warm start", &p);
    st = tldr_problem_parse_string("robot: {radius: 0.4, mass: 25, rods: {stroke: 0.1, max_force: 50}}\n"
                                   "task: {type: roll, target_roll: 0.5}\n", "plain", &p, &err);
    tap_ok(st == TLDR_OK && p.contact.sequencing == TLDR_SEQ_IMPLICIT && p.contact.warm_start == TLDR_WARM_NONE &&
               !p.contact.schedule_given,
           "contact defaults: implicit, no warm start, schedule derived");
}

static void check_shipped(const char *problems)
{
    tldr_problem p;
    if (load(problems, "roll-ideal.yaml", &p)) {
        tap_ok(strcmp(p.name, "roll-ideal") == 0 && p.robot.radius_m == 0.4 && p.robot.mass_kg == 25.0 &&
                   p.robot.inertia_kgm2 == 1.6 && p.world.gravity_mps2 == 9.81 && p.task.distance_m == 1.0 &&
                   p.limits.max_force_N == 10.0 && p.objective == TLDR_OBJ_MIN_TIME && p.horizon_s == 4.0 &&
                   p.horizon_given && p.transcription.intervals == 100,
               "problems/roll-ideal.yaml has the documented values");
        check_round_trip("roll-ideal.yaml", &p);
    }
    if (load(problems, "roll-effort.yaml", &p)) {
        tap_ok(strcmp(p.name, "roll-effort") == 0 && p.objective == TLDR_OBJ_MIN_EFFORT && p.horizon_s == 4.0 &&
                   p.robot.radius_m == 0.4 && p.robot.mass_kg == 25.0 && p.robot.inertia_kgm2 == 1.6,
               "problems/roll-effort.yaml: min_effort, horizon 4 s, same robot");
        check_round_trip("roll-effort.yaml", &p);
    }
    /* export.rate: the default (ours to raise when it misses a bound) is printed as a comment, a given rate as a key */
    if (load(problems, "obstacle.yaml", &p)) {
        char *text = print_to_string(&p);
        tap_ok(p.export_.rate_hz == 200.0 && !p.export_.rate_given && text && strstr(text, "\n  # rate: 200 ") &&
                   !strstr(text, "\n  rate: "),
               "obstacle.yaml: export.rate not given, printed as the default 200 Hz in a comment");
        free(text);
        p.export_.rate_given = 1;
        text = print_to_string(&p);
        tap_ok(text && strstr(text, "\n  rate: 200 "), "a given export.rate is printed as a key");
        free(text);
        check_round_trip("obstacle.yaml with export.rate given", &p);
    }
}

/* Values with long decimal forms at the ends of the accepted ranges (src/io/problem_ranges.h): the printer must
 * keep every bit. (DBL_MAX, subnormals and the like are refused by the range checks, tests/bad/.) */
static void check_awkward_numbers(void)
{
    tldr_problem p;
    tldr_problem_defaults(&p);
    snprintf(p.name, sizeof p.name, "awkward");
    p.robot.radius_m = 1.0 / 3.0;
    p.robot.mass_kg = 2.0 / 3.0 * 1e-2;
    p.robot.inertia_kgm2 = 0.4 * p.robot.mass_kg * p.robot.radius_m * p.robot.radius_m; /* derived, not given */
    p.world.gravity_mps2 = nextafter(100.0, 0.0); /* 99.99999999999999 */
    p.task.distance_m = 1234.56789123456789;
    p.limits.max_force_N = nextafter(1e-3, 1.0); /* 0.0010000000000000002 */
    p.horizon_s = 0.1 + 0.2;
    p.horizon_given = 1;
    p.solver.tol = nextafter(1e-14, 1.0);
    p.solver.max_cpu_time_s = nextafter(1e6, 0.0);
    p.transcription.intervals = 100000;
    p.solver.max_iter = 2147483647;
    p.solver.print_level = 12;
    check_round_trip("awkward numbers", &p);

    p.robot.inertia_kgm2 = 0.7;
    p.robot.inertia_given = 1;
    p.objective = TLDR_OBJ_MIN_TIME;
    p.horizon_s = 100.0; /* equal to the default but set in the file: must stay "given" */
    check_round_trip("given values equal to defaults", &p);
}

static void check_defaults_and_names(void)
{
    tldr_problem p;
    tldr_problem_defaults(&p);
    tap_ok(isnan(p.robot.radius_m) && isnan(p.robot.mass_kg) && isnan(p.task.distance_m) &&
               isnan(p.limits.max_force_N),
           "tldr_problem_defaults leaves required numbers NaN");
    tap_ok(strcmp(tldr_task_type_name(TLDR_TASK_ROLL), "roll") == 0 &&
               strcmp(tldr_model_kind_name(TLDR_MODEL_IDEAL_PUSH), "ideal-push") == 0 &&
               strcmp(tldr_objective_kind_name(TLDR_OBJ_MIN_EFFORT), "min_effort") == 0 &&
               strcmp(tldr_transcription_kind_name(TLDR_TRANS_HERMITE_SIMPSON), "hermite-simpson") == 0,
           "enum names match the file format");

    tldr_error err = {0};
    tldr_status st = tldr_problem_parse_string("robot: {radius: 2, mass: 5}\ntask: {type: roll, distance: 3}\n"
                                               "limits: {max_force: 7}\n",
                                               "text", &p, &err);
    tap_ok(st == TLDR_OK && strcmp(p.name, "problem") == 0 && strcmp(p.source_path, "<string>") == 0,
           "string input: name \"problem\", source_path \"<string>\"");
    tap_close(p.robot.inertia_kgm2, 0.4 * 5 * 2 * 2, 1e-15, "string input: inertia default 2/5 m r^2 = 8");

    /* the wedge's cap: 0.1 of the weight by default, twice a larger floor when only the floor is given */
    const char *rods = "robot: {radius: 0.4, mass: 25, rods: {stroke: 0.1, max_force: 50}}\n"
                       "task: {type: roll, target_roll: 1}\n";
    char text[512];
    st = tldr_problem_parse_string(rods, "text", &p, &err);
    tap_ok(st == TLDR_OK && p.limits.rest_preload == 0.05 && p.limits.rest_preload_max == 0.1,
           "rest_preload 0.05, rest_preload_max 0.1 by default (%g, %g)", p.limits.rest_preload,
           p.limits.rest_preload_max);
    snprintf(text, sizeof text, "%slimits: {rest_preload: 0.2}\n", rods);
    st = tldr_problem_parse_string(text, "text", &p, &err);
    tap_ok(st == TLDR_OK && p.limits.rest_preload_max == 0.4, "rest_preload 0.2 alone: rest_preload_max 0.4 (%g)",
           p.limits.rest_preload_max);
    snprintf(text, sizeof text, "%slimits: {rest_preload: 0.6}\n", rods); /* 2 x 0.6 is beyond the key's range */
    st = tldr_problem_parse_string(text, "text", &p, &err);
    tap_ok(st == TLDR_OK && p.limits.rest_preload_max == 0.9, "rest_preload 0.6 alone: rest_preload_max 0.9, the "
           "top of its range (%g)", p.limits.rest_preload_max);
    snprintf(text, sizeof text, "%slimits: {rest_preload: 0.6, rest_preload_max: 0.9}\n", rods);
    tap_ok(tldr_problem_parse_string(text, "text", &p, &err) == TLDR_OK, "and that value loads when written out (%s)",
           err.msg);
    snprintf(text, sizeof text, "%slimits: {rest_preload: 0.2, rest_preload_max: 0.2}\n", rods);
    st = tldr_problem_parse_string(text, "text", &p, &err);
    tap_ok(st == TLDR_OK && p.limits.rest_preload_max == 0.2, "rest_preload_max equal to the floor is accepted (%s)",
           err.msg);

    /* the leverage clearance and the pivot's push-start cap: defaults, and given values */
    st = tldr_problem_parse_string(rods, "text", &p, &err);
    tap_ok(st == TLDR_OK && p.limits.tip_clearance_m == 0.004 && p.limits.pivot_push_start == 0.5,
           "tip_clearance 0.004 m and pivot_push_start 0.5 by default (%g, %g)", p.limits.tip_clearance_m,
           p.limits.pivot_push_start);
    snprintf(text, sizeof text, "%slimits: {tip_clearance: 0.002, pivot_push_start: 10}\n", rods);
    st = tldr_problem_parse_string(text, "text", &p, &err);
    tap_ok(st == TLDR_OK && p.limits.tip_clearance_m == 0.002 && p.limits.pivot_push_start == 10.0,
           "tip_clearance 0.002 and pivot_push_start 10 (no cap) load (%s)", err.msg);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        tap_ok(0, "usage: test_problem_good DATA_DIR PROBLEMS_DIR");
        return tap_done();
    }
    check_defaults_and_names();
    check_minimal(argv[1]);
    check_full(argv[1]);
    check_scheduled(argv[1]);
    check_shipped(argv[2]);
    check_awkward_numbers();
    return tap_done();
}
