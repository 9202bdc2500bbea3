/* Problem file loader: YAML text -> yt_node tree -> schema walk -> validated, defaulted tldr_problem.
 *
 * The schema walk visits keys in document order and stops at the first error, so the message a user sees is the
 * first problem in the file. Checks that need the whole file (missing keys, min_effort without horizon) run after
 * the walk. The result is written to *p only on success. */
#include "io/problem.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/problem_ipopt.h"
#include "io/problem_names.h"
#include "io/problem_ranges.h"
#include "io/problem_sections.h"
#include "io/problem_values.h"
#include "io/scalar.h"
#include "io/yaml_tree.h"

#define TRY(expr)                                                                                                     \
    do {                                                                                                              \
        tldr_status try_st_ = (expr);                                                                                 \
        if (try_st_ != TLDR_OK) return try_st_;                                                                       \
    } while (0)

/* A problem file is a few hundred bytes; anything this large is the wrong file. */
#define MAX_FILE_BYTES (16u << 20)

#define DEFAULT_GRAVITY_MPS2 9.81
#define MAX_INTERVALS 100000
#define TLDR_CONSISTENT_MAX_RODS_IO 32 /* robot.rods.count's upper bound (the model's TLDR_CONSISTENT_MAX_RODS) */

void tldr_problem_defaults(tldr_problem *p)
{
    memset(p, 0, sizeof *p);
    p->robot.radius_m = NAN;
    p->robot.mass_kg = NAN;
    p->robot.inertia_kgm2 = NAN; /* becomes 2/5 m r^2 once mass and radius are known */
    p->world.gravity_mps2 = DEFAULT_GRAVITY_MPS2;
    p->world.friction.sphere = 0.5;
    p->world.friction.tip = 0.5;
    p->world.friction.edge = 0.9;
    p->task.step_height_m = NAN;
    p->task.step_distance_m = 0.0;
    p->task.margin_m = 0.0;
    p->robot.rods.count = 10;
    p->robot.rods.phase_rad = 0.0;
    p->robot.rods.moving_mass_kg = 0.1;
    p->robot.rods.mass_radius_m = NAN; /* defaults to the radius */
    p->robot.rods.stroke_m = NAN;
    p->robot.rods.max_speed_mps = 0.1;
    p->robot.rods.max_accel_mps2 = 1.0;
    p->robot.rods.max_force_N = NAN;
    p->task.target_roll_rad = NAN;
    p->task.end_at_rest = 1;
    p->regularization = 1e-4;
    p->jerk_regularization = 0.0;
    p->contact.eps_start = 1e-2;
    p->contact.eps_final = 1e-6;
    p->contact.sequencing = TLDR_SEQ_IMPLICIT;
    p->contact.warm_start = TLDR_WARM_NONE;
    p->task.type = TLDR_TASK_ROLL;
    p->task.distance_m = NAN;
    p->model = TLDR_MODEL_IDEAL_PUSH;
    p->limits.max_force_N = NAN;
    p->limits.min_shell_force = 0.1;
    p->limits.min_edge_force = 0.1;
    p->limits.friction_margin = 0.1;
    p->limits.touchdown_speed_mps = 0.02;
    p->limits.touchdown_time_s = 0.1;
    p->limits.tip_clearance_m = TLDR_TIP_CLEARANCE_DEFAULT_M;
    p->limits.pivot_push_start = TLDR_PIVOT_PUSH_START_DEFAULT;
    p->limits.force_margin = 0.1;
    p->limits.speed_margin = 0.1;
    p->limits.rest_preload = 0.05;
    p->limits.rest_preload_max = TLDR_REST_PRELOAD_MAX_DEFAULT;
    p->limits.hover_weight = TLDR_HOVER_WEIGHT_DEFAULT;
    tldr_problem_export_defaults(p);
    p->objective = TLDR_OBJ_MIN_TIME;
    p->horizon_s = TLDR_DEFAULT_HORIZON_S;
    p->transcription.method = TLDR_TRANS_TRAPEZOID;
    p->transcription.intervals = 100;
    p->transcription.refine_tol = 1e-4;
    p->transcription.refine_passes = 0;
    p->solver.tol = 1e-9;
    p->solver.homotopy_tol = 1e-5;
    p->solver.max_iter = 3000;
    p->solver.print_level = 0;
    p->solver.max_cpu_time_s = 600.0;
    p->solver.hessian = TLDR_HESS_EXACT;
    p->solver.derivative_test = 0;
}

#define COUNT(a) (sizeof a / sizeof a[0])

static tldr_src_loc loc_of(const yt_node *n) { return (tldr_src_loc){n->line, n->col}; }

static tldr_status missing(const pv_ctx *c, const yt_node *parent_key, const char *path, const char *what)
{
    return pv_fail(c, parent_key->line, parent_key->col, "missing required key %s (%s)", path, what);
}

static tldr_status load_rods(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"count", "phase", "moving_mass", "mass_radius", "stroke", "max_speed",
                                       "max_force", "max_accel"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "robot.rods", keys, COUNT(keys)));
    p->robot.rods.given = 1;
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "robot.rods", keys, COUNT(keys), seen, &k, path));
        const yt_node *v = map->items[2 * i + 1], *kn = map->items[2 * i];
        switch (k) {
        case 0: TRY(pv_int(c, kn, v, path, 1, 32, &p->robot.rods.count)); break;
        case 1: TRY(pv_ranged(c, kn, v, path, &range_rod_phase, &p->robot.rods.phase_rad)); break;
        case 2: TRY(pv_ranged(c, kn, v, path, &range_rod_mass, &p->robot.rods.moving_mass_kg)); break;
        case 3:
            TRY(pv_ranged(c, kn, v, path, &range_rod_mass_radius, &p->robot.rods.mass_radius_m));
            p->robot.rods.mass_radius_given = 1;
            break;
        case 4:
            TRY(pv_ranged(c, kn, v, path, &range_stroke, &p->robot.rods.stroke_m));
            p->robot.rods.stroke_loc = loc_of(v);
            break;
        case 5: TRY(pv_ranged(c, kn, v, path, &range_rod_speed, &p->robot.rods.max_speed_mps)); break;
        case 6:
            TRY(pv_ranged(c, kn, v, path, &range_force, &p->robot.rods.max_force_N));
            p->robot.rods.max_force_loc = loc_of(v);
            break;
        default: TRY(pv_ranged(c, kn, v, path, &range_rod_accel, &p->robot.rods.max_accel_mps2)); break;
        }
    }
    if (!seen[4]) return missing(c, key, "robot.rods.stroke", "rod stroke l_max in m");
    if (!seen[6]) return missing(c, key, "robot.rods.max_force", "actuator force bound in N");
    return TLDR_OK;
}

static tldr_status load_robot(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"radius", "mass", "inertia", "rods"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "robot", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "robot", keys, COUNT(keys), seen, &k, path));
        const yt_node *v = map->items[2 * i + 1], *kn = map->items[2 * i];
        switch (k) {
        case 0: TRY(pv_ranged(c, kn, v, path, &range_radius, &p->robot.radius_m)); break;
        case 1: TRY(pv_ranged(c, kn, v, path, &range_mass, &p->robot.mass_kg)); break;
        case 2:
            TRY(pv_ranged(c, kn, v, path, &range_inertia, &p->robot.inertia_kgm2));
            p->robot.inertia_given = 1;
            break;
        default: TRY(load_rods(c, kn, v, p)); break;
        }
    }
    if (!seen[0]) return missing(c, key, "robot.radius", "sphere radius in m");
    if (!seen[1]) return missing(c, key, "robot.mass", "robot mass in kg");
    return TLDR_OK;
}

static tldr_status load_friction(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"sphere", "tip", "edge"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "world.friction", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "world.friction", keys, COUNT(keys), seen, &k, path));
        double *dst = k == 0 ? &p->world.friction.sphere : k == 1 ? &p->world.friction.tip : &p->world.friction.edge;
        TRY(pv_ranged(c, map->items[2 * i], map->items[2 * i + 1], path, &range_friction, dst));
        if (k == 0) p->world.friction.sphere_loc = loc_of(map->items[2 * i + 1]);
        if (k == 1) p->world.friction.tip_loc = loc_of(map->items[2 * i + 1]);
    }
    return TLDR_OK;
}

static tldr_status load_world(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"gravity", "friction"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "world", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "world", keys, COUNT(keys), seen, &k, path));
        if (k == 0) TRY(pv_ranged(c, map->items[2 * i], map->items[2 * i + 1], path, &range_gravity, &p->world.gravity_mps2));
        else TRY(load_friction(c, map->items[2 * i], map->items[2 * i + 1], p));
    }
    return TLDR_OK;
}

static tldr_status load_task(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"type",          "distance",    "target_roll",   "end_at_rest",
                                       "leverage_only", "step_height", "step_distance", "margin",
                                       "arrive_at_rest"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "task", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "task", keys, COUNT(keys), seen, &k, path));
        const yt_node *v = map->items[2 * i + 1], *kn = map->items[2 * i];
        int type;
        switch (k) {
        case 0:
            TRY(pv_enum(c, kn, v, path, &tldr_task_type_names, NULL, &type));
            p->task.type = (tldr_task_type)type;
            break;
        case 1:
            TRY(pv_ranged(c, kn, v, path, &range_distance, &p->task.distance_m));
            p->task.distance_loc = loc_of(v);
            break;
        case 2:
            TRY(pv_ranged(c, kn, v, path, &range_target_roll, &p->task.target_roll_rad));
            p->task.target_roll_given = 1;
            break;
        case 3: TRY(pv_bool(c, kn, v, path, &p->task.end_at_rest)); break;
        case 4: TRY(pv_bool(c, kn, v, path, &p->task.leverage_only)); break;
        case 5: TRY(pv_ranged(c, kn, v, path, &range_step_height, &p->task.step_height_m)); break;
        case 6: TRY(pv_ranged(c, kn, v, path, &range_step_distance, &p->task.step_distance_m)); break;
        case 7: TRY(pv_ranged(c, kn, v, path, &range_margin, &p->task.margin_m)); break;
        default: TRY(pv_bool(c, kn, v, path, &p->task.arrive_at_rest)); break;
        }
    }
    if (!seen[0]) return missing(c, key, "task.type", "accepted: roll, climb");
    static const char *const roll_only[] = {NULL, "task.distance", "task.target_roll", "task.end_at_rest",
                                            "task.leverage_only"};
    static const char *const climb_only[] = {"task.step_height", "task.step_distance", "task.margin",
                                             "task.arrive_at_rest"};
    if (p->task.type == TLDR_TASK_CLIMB) {
        for (int k = 1; k <= 4; k++)
            if (seen[k])
                return pv_fail(c, seen[k]->line, seen[k]->col, "%s is for task roll, not climb", roll_only[k]);
        if (!seen[5]) return missing(c, key, "task.step_height", "step height h in m, 0 < h < radius");
        return TLDR_OK;
    }
    for (int k = 5; k <= 8; k++)
        if (seen[k]) return pv_fail(c, seen[k]->line, seen[k]->col, "%s is for task climb, not roll", climb_only[k - 5]);
    if (!seen[1] && !seen[2]) return missing(c, key, "task.distance or task.target_roll", "m or rad");
    if (seen[1] && seen[2])
        return pv_fail(c, seen[2]->line, seen[2]->col,
                       "task.target_roll and task.distance both given; give one (distance = target_roll * radius)");
    return TLDR_OK;
}

/* limits: the ideal pusher's force bound, and the margins of a rod schedule (robot.rods). Which keys fit the model is
 * checked once the whole file is read (check_limits). */
static tldr_status load_limits(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"max_force", "min_shell_force", "min_edge_force", "friction_margin",
                                       "touchdown_speed", "touchdown_time", "force_margin", "speed_margin",
                                       "rest_preload", "hover_weight", "pivot_land_first", "rest_preload_max",
                                       "tip_clearance", "pivot_push_start"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    const yt_node *preload_max = NULL;
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "limits", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "limits", keys, COUNT(keys), seen, &k, path));
        const yt_node *v = map->items[2 * i + 1], *kn = map->items[2 * i];
        switch (k) {
        case 0:
            TRY(pv_ranged(c, kn, v, path, &range_force, &p->limits.max_force_N));
            p->limits.max_force_loc = loc_of(v);
            break;
        case 1: TRY(pv_ranged(c, kn, v, path, &range_load_fraction, &p->limits.min_shell_force)); break;
        case 2: TRY(pv_ranged(c, kn, v, path, &range_load_fraction, &p->limits.min_edge_force)); break;
        case 3: TRY(pv_ranged(c, kn, v, path, &range_friction_margin, &p->limits.friction_margin)); break;
        case 4: TRY(pv_ranged(c, kn, v, path, &range_touchdown_speed, &p->limits.touchdown_speed_mps)); break;
        case 5: TRY(pv_ranged(c, kn, v, path, &range_touchdown_time, &p->limits.touchdown_time_s)); break;
        case 6: TRY(pv_ranged(c, kn, v, path, &range_friction_margin, &p->limits.force_margin)); break;
        case 7: TRY(pv_ranged(c, kn, v, path, &range_friction_margin, &p->limits.speed_margin)); break;
        case 8: TRY(pv_ranged(c, kn, v, path, &range_load_fraction, &p->limits.rest_preload)); break;
        case 9: TRY(pv_ranged(c, kn, v, path, &range_weight, &p->limits.hover_weight)); break;
        case 10: TRY(pv_bool(c, kn, v, path, &p->limits.pivot_land_first)); break;
        case 11:
            TRY(pv_ranged(c, kn, v, path, &range_load_fraction, &p->limits.rest_preload_max));
            preload_max = v;
            break;
        case 12: TRY(pv_ranged(c, kn, v, path, &range_tip_clearance, &p->limits.tip_clearance_m)); break;
        default: TRY(pv_ranged(c, kn, v, path, &range_push_start, &p->limits.pivot_push_start)); break;
        }
        if (k > 0) p->limits.margin_loc = loc_of(kn);
    }
    if (!preload_max) /* the default cap, and room above a larger floor, within the key's own range */
        p->limits.rest_preload_max =
            fmin(range_load_fraction.hi, fmax(TLDR_REST_PRELOAD_MAX_DEFAULT, 2.0 * p->limits.rest_preload));
    else if (p->limits.rest_preload_max < p->limits.rest_preload)
        return pv_fail(c, preload_max->line, preload_max->col, "limits.rest_preload_max (%g) must not be below "
                       "limits.rest_preload (%g): the wedge side with the longer lever presses between them",
                       p->limits.rest_preload_max, p->limits.rest_preload);
    return TLDR_OK;
}

static tldr_status load_transcription(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"method", "intervals", "refine_tol", "refine_passes"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "transcription", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "transcription", keys, COUNT(keys), seen, &k, path));
        const yt_node *v = map->items[2 * i + 1], *kn = map->items[2 * i];
        if (k == 0) {
            int method;
            TRY(pv_enum(c, kn, v, path, &tldr_transcription_kind_names, NULL, &method));
            p->transcription.method = (tldr_transcription_kind)method;
        } else if (k == 1) {
            TRY(pv_int(c, kn, v, path, 1, MAX_INTERVALS, &p->transcription.intervals));
        } else if (k == 2) {
            TRY(pv_number(c, kn, v, path, "", &p->transcription.refine_tol));
            if (!(p->transcription.refine_tol >= 0 && p->transcription.refine_tol < 1))
                return pv_fail(c, v->line, v->col, "%s must be in [0, 1) (a fraction of each constraint's scale; 0 = off), got %g",
                               path, p->transcription.refine_tol);
        } else {
            TRY(pv_int(c, kn, v, path, 0, 20, &p->transcription.refine_passes));
        }
    }
    return TLDR_OK;
}

static tldr_status load_solver(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"tol", "max_iter", "print_level", "max_cpu_time", "hessian",
                                       "derivative_test", "linear_solver", "ipopt", "homotopy_tol"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "solver", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "solver", keys, COUNT(keys), seen, &k, path));
        const yt_node *v = map->items[2 * i + 1], *kn = map->items[2 * i];
        int hessian;
        switch (k) {
        case 0: TRY(pv_ranged(c, kn, v, path, &range_tol, &p->solver.tol)); break;
        case 1: TRY(pv_int(c, kn, v, path, 0, INT_MAX, &p->solver.max_iter)); break;
        case 2: TRY(pv_int(c, kn, v, path, 0, 12, &p->solver.print_level)); break; /* Ipopt's range */
        case 3: TRY(pv_ranged(c, kn, v, path, &range_cpu_time, &p->solver.max_cpu_time_s)); break;
        case 4:
            TRY(pv_enum(c, kn, v, path, &tldr_hessian_kind_names, NULL, &hessian));
            p->solver.hessian = (tldr_hessian_kind)hessian;
            break;
        case 5: TRY(pv_bool(c, kn, v, path, &p->solver.derivative_test)); break;
        case 7: TRY(pv_ipopt_options(c, kn, v, path, p)); break;
        case 8: TRY(pv_ranged(c, kn, v, path, &range_tol, &p->solver.homotopy_tol)); break;
        default: {
            int only_mumps;
            TRY(pv_enum(c, kn, v, path, &tldr_linear_solver_names, NULL, &only_mumps));
            break;
        }
        }
    }
    return TLDR_OK;
}

/* contact.schedule: `auto` (derived from the geometry when the task is built) or a list of rod indices and `none`.
 * Indices are checked against robot.rods.count after the walk (robot may come later in the file). */
static tldr_status load_schedule(const pv_ctx *c, const yt_node *key, const yt_node *v, tldr_problem *p)
{
    p->contact.schedule_loc = loc_of(key);
    if (v->kind == YT_SCALAR && v->len == 4 && memcmp(v->text, "auto", 4) == 0) {
        p->contact.schedule_given = 0;
        return TLDR_OK;
    }
    if (yt_is_null(v))
        return pv_fail(c, key->line, key->col, "contact.schedule has no value; expected auto or a list of rod "
                                               "indices and none, e.g. [0, 9]");
    if (v->kind != YT_SEQUENCE)
        return pv_fail(c, v->line, v->col, "contact.schedule must be auto or a list of rod indices and none, "
                                           "e.g. [0, 9] (got %s)", v->kind == YT_MAPPING ? "a mapping" : v->text);
    if (v->n == 0) return pv_fail(c, v->line, v->col, "contact.schedule is an empty list; give at least one entry");
    if (v->n > TLDR_MAX_SCHEDULE)
        return pv_fail(c, v->items[TLDR_MAX_SCHEDULE]->line, v->items[TLDR_MAX_SCHEDULE]->col,
                       "contact.schedule has %zu entries; at most %d", v->n, TLDR_MAX_SCHEDULE);
    for (size_t i = 0; i < v->n; i++) {
        const yt_node *it = v->items[i];
        char path[PV_PATH_LEN];
        snprintf(path, sizeof path, "contact.schedule[%zu]", i);
        int rod = TLDR_SCHEDULE_NONE;
        if (!(it->kind == YT_SCALAR && it->plain && it->len == 4 && memcmp(it->text, "none", 4) == 0)) {
            long probe;
            if (it->kind != YT_SCALAR || !it->plain || scalar_integer(it->text, it->len, &probe) == SCALAR_NOT_NUMBER)
                return pv_fail(c, it->line, it->col, "%s must be a rod index or none (got %s)", path,
                               it->kind == YT_SCALAR ? it->text : "a container");
            TRY(pv_int(c, it, it, path, 0, TLDR_CONSISTENT_MAX_RODS_IO - 1, &rod));
        }
        if (i > 0 && rod == p->contact.schedule[i - 1])
            return pv_fail(c, it->line, it->col, "%s repeats the entry before it; merge the two phases into one", path);
        p->contact.schedule[i] = rod;
        p->contact.schedule_item_loc[i] = loc_of(it);
    }
    p->contact.schedule_given = 1;
    p->contact.schedule_len = (int)v->n;
    return TLDR_OK;
}

static tldr_status load_contact(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"eps_start", "eps_final", "sequencing", "schedule", "warm_start"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "contact", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "contact", keys, COUNT(keys), seen, &k, path));
        const yt_node *kn = map->items[2 * i], *v = map->items[2 * i + 1];
        int e;
        if (k <= 1) {
            TRY(pv_ranged(c, kn, v, path, &range_eps, k == 0 ? &p->contact.eps_start : &p->contact.eps_final));
        } else if (k == 2) {
            TRY(pv_enum(c, kn, v, path, &tldr_sequencing_kind_names, NULL, &e));
            p->contact.sequencing = (tldr_sequencing_kind)e;
            p->contact.sequencing_loc = loc_of(v);
        } else if (k == 3) {
            TRY(load_schedule(c, kn, v, p));
        } else {
            TRY(pv_enum(c, kn, v, path, &tldr_warm_start_kind_names, NULL, &e));
            p->contact.warm_start = (tldr_warm_start_kind)e;
            p->contact.warm_start_loc = loc_of(v);
        }
    }
    if (p->contact.eps_final > p->contact.eps_start) {
        const yt_node *at = seen[1] ? seen[1] : key;
        return pv_fail(c, at->line, at->col, "contact.eps_final (%g) must not exceed contact.eps_start (%g)",
                       p->contact.eps_final, p->contact.eps_start);
    }
    /* the range 1e-12 .. 1 of both keys bounds the homotopy at 12 decades (steps) */
    return TLDR_OK;
}

/* The scheduled contact mode's keys against the rest of the file (they need the whole problem). */
static tldr_status check_scheduled_keys(const pv_ctx *c, const tldr_problem *p)
{
    const int sched = p->contact.sequencing == TLDR_SEQ_SCHEDULED, warm = p->contact.warm_start == TLDR_WARM_SCHEDULED;
    const tldr_src_loc at = sched ? p->contact.sequencing_loc : warm ? p->contact.warm_start_loc
                                                                     : p->contact.schedule_loc;
    if (!sched && !warm) {
        if (p->contact.schedule_given)
            return pv_fail(c, at.line, at.col, "contact.schedule is used only with contact.sequencing scheduled or "
                                               "contact.warm_start scheduled (the contact-implicit solve picks its "
                                               "own order)");
        return TLDR_OK;
    }
    const char *what = sched ? "contact.sequencing scheduled" : "contact.warm_start scheduled";
    if (sched && warm)
        return pv_fail(c, p->contact.warm_start_loc.line, p->contact.warm_start_loc.col,
                       "contact.warm_start scheduled is for contact.sequencing implicit (a scheduled solve needs no "
                       "warm start)");
    if (p->model != TLDR_MODEL_CONSISTENT)
        return pv_fail(c, at.line, at.col, "%s needs the rods of model consistent (got model %s)", what,
                       tldr_model_kind_name(p->model));
    if (p->task.type == TLDR_TASK_CLIMB && p->contact.schedule_given)
        return pv_fail(c, p->contact.schedule_loc.line, p->contact.schedule_loc.col,
                       "a climb's contact schedule is derived from its statics (the rod that holds the sphere with the "
                       "least force at each pivot angle): give contact.schedule: auto, or leave it out");
    if (p->task.leverage_only)
        return pv_fail(c, at.line, at.col, "%s needs pushing rods; task.leverage_only lets no rod push", what);
    for (int i = 0; p->contact.schedule_given && i < p->contact.schedule_len; i++)
        if (p->contact.schedule[i] >= p->robot.rods.count)
            return pv_fail(c, p->contact.schedule_item_loc[i].line, p->contact.schedule_item_loc[i].col,
                           "contact.schedule[%d] = %d is not a rod: robot.rods.count is %d (indices 0..%d)", i,
                           p->contact.schedule[i], p->robot.rods.count, p->robot.rods.count - 1);
    return TLDR_OK;
}

enum top_key {
    K_NAME, K_ROBOT, K_WORLD, K_TASK, K_MODEL, K_LIMITS, K_OBJECTIVE, K_HORIZON, K_TRANSCRIPTION, K_SOLVER,
    K_REGULARIZATION, K_CONTACT, K_JERK_REGULARIZATION, K_EXPORT, K_SIMULATE
};

static const char *const top_keys[] = {"name",   "robot",     "world",   "task",          "model",  "limits",
                                       "objective", "horizon", "transcription", "solver", "regularization",
                                       "contact", "jerk_regularization", "export", "simulate"};

static tldr_status load_top_pair(const pv_ctx *c, size_t k, const yt_node *kn, const yt_node *v, const char *path,
                                 tldr_problem *p)
{
    int e;
    switch ((enum top_key)k) {
    case K_NAME: return pv_name(c, kn, v, path, p->name, sizeof p->name);
    case K_ROBOT: return load_robot(c, kn, v, p);
    case K_WORLD: return load_world(c, kn, v, p);
    case K_TASK: return load_task(c, kn, v, p);
    case K_MODEL:
        TRY(pv_enum(c, kn, v, path, &tldr_model_kind_names, NULL, &e));
        p->model = (tldr_model_kind)e;
        return TLDR_OK;
    case K_LIMITS: return load_limits(c, kn, v, p);
    case K_OBJECTIVE:
        TRY(pv_enum(c, kn, v, path, &tldr_objective_kind_names, NULL, &e));
        p->objective = (tldr_objective_kind)e;
        return TLDR_OK;
    case K_HORIZON:
        TRY(pv_ranged(c, kn, v, path, &range_horizon, &p->horizon_s));
        p->horizon_given = 1;
        return TLDR_OK;
    case K_TRANSCRIPTION: return load_transcription(c, kn, v, p);
    case K_SOLVER: return load_solver(c, kn, v, p);
    case K_REGULARIZATION: return pv_ranged(c, kn, v, path, &range_weight, &p->regularization);
    case K_CONTACT: return load_contact(c, kn, v, p);
    case K_JERK_REGULARIZATION: return pv_ranged(c, kn, v, path, &range_weight, &p->jerk_regularization);
    case K_EXPORT: return tldr_problem_load_export(c, kn, v, p);
    case K_SIMULATE: return tldr_problem_load_options(c, kn, v, "simulate", &p->simulate);
    }
    return TLDR_OK;
}

/* The default name: the file's basename without its last extension ("problems/roll.yaml" -> "roll"). */
static tldr_status default_name(const pv_ctx *c, const char *source, int line, int col, tldr_problem *p)
{
    if (strcmp(source, "<string>") == 0) {
        snprintf(p->name, sizeof p->name, "problem");
        return TLDR_OK;
    }
    const char *base = strrchr(source, '/');
    base = base ? base + 1 : source;
    const char *dot = strrchr(base, '.');
    size_t len = (dot && dot != base) ? (size_t)(dot - base) : strlen(base);
    char name[sizeof p->name + 1];
    snprintf(name, sizeof name, "%.*s", (int)(len < sizeof p->name ? len : sizeof p->name), base);
    const char *why = pv_name_problem(name, len, sizeof p->name);
    if (why)
        return pv_fail(c, line, col, "no name given, and the file name \"%s\" %s; add a name: key", name, why);
    memcpy(p->name, name, len + 1);
    return TLDR_OK;
}

static tldr_status load_root(const pv_ctx *c, const yt_node *root, int doc_line, int doc_col, tldr_problem *p)
{
    if (!root || yt_is_null(root))
        return pv_fail(c, doc_line, doc_col, "the problem file is empty; it needs at least robot, task and limits");
    if (root->kind != YT_MAPPING)
        return pv_fail(c, root->line, root->col, "the top level must be a mapping of keys such as robot: and task: "
                                                 "(got a %s)",
                       root->kind == YT_SEQUENCE ? "list" : "single value");

    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    for (size_t i = 0; i < root->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, root, i, "", top_keys, COUNT(top_keys), seen, &k, path));
        TRY(load_top_pair(c, k, root->items[2 * i], root->items[2 * i + 1], path, p));
    }
    if (!seen[K_ROBOT]) return pv_fail(c, doc_line, doc_col, "missing required section robot (radius, mass)");
    if (!seen[K_TASK]) return pv_fail(c, doc_line, doc_col, "missing required section task (type, distance)");
    if (!seen[K_MODEL] && p->robot.rods.given) p->model = TLDR_MODEL_CONSISTENT;
    const yt_node *model_key = seen[K_MODEL] ? seen[K_MODEL] : seen[K_ROBOT];
    if (p->model != TLDR_MODEL_IDEAL_PUSH) {
        if (!p->robot.rods.given)
            return pv_fail(c, model_key->line, model_key->col, "model %s needs robot.rods (count, stroke, max_force, ...)",
                           tldr_model_kind_name(p->model));
        if (p->limits.max_force_loc.line)
            return pv_fail(c, p->limits.max_force_loc.line, p->limits.max_force_loc.col,
                           "limits.max_force is for model ideal-push; with rods use robot.rods.max_force");
        if (!p->robot.rods.mass_radius_given) p->robot.rods.mass_radius_m = p->robot.radius_m;
        /* the paper's mu_rs and mu_sPole are grip fractions: outside [0, 1] they have no meaning there */
        if (p->model == TLDR_MODEL_PAPER || p->model == TLDR_MODEL_PAPER_CORRECTED) {
            const struct { double v; tldr_src_loc at; const char *key, *sym; } g[2] = {
                {p->world.friction.sphere, p->world.friction.sphere_loc, "world.friction.sphere", "mu_rs"},
                {p->world.friction.tip, p->world.friction.tip_loc, "world.friction.tip", "mu_sPole"}};
            for (int k = 0; k < 2; k++)
                if (!(g[k].v <= 1.0))
                    return pv_fail(c, g[k].at.line, g[k].at.col,
                                   "%s = %g is outside [0, 1]: model %s reads it as the paper's grip fraction %s",
                                   g[k].key, g[k].v, tldr_model_kind_name(p->model), g[k].sym);
        }
        if (p->task.type == TLDR_TASK_CLIMB && p->model != TLDR_MODEL_CONSISTENT)
            return pv_fail(c, model_key->line, model_key->col, "task climb needs model consistent (got %s)",
                           tldr_model_kind_name(p->model));
        if (p->task.type == TLDR_TASK_CLIMB && !(p->task.step_height_m < p->robot.radius_m))
            return pv_fail(c, seen[K_TASK]->line, seen[K_TASK]->col,
                           "task.step_height (%g m) must be below robot.radius (%g m) to pivot on the edge",
                           p->task.step_height_m, p->robot.radius_m);
    } else {
        if (p->robot.rods.given)
            return pv_fail(c, model_key->line, model_key->col,
                           "model ideal-push has no rods: remove robot.rods or use model consistent");
        if (p->task.leverage_only)
            return pv_fail(c, seen[K_TASK]->line, seen[K_TASK]->col,
                           "task.leverage_only needs rods (model consistent)");
        if (p->task.type == TLDR_TASK_CLIMB)
            return pv_fail(c, seen[K_TASK]->line, seen[K_TASK]->col, "task climb needs rods (model consistent)");
        if (!seen[K_LIMITS]) return pv_fail(c, doc_line, doc_col, "missing required section limits (max_force)");
        if (!p->limits.max_force_loc.line) return missing(c, seen[K_LIMITS], "limits.max_force", "actuator force bound in N");
        if (seen[K_EXPORT] || seen[K_SIMULATE]) {
            const yt_node *at = seen[K_EXPORT] ? seen[K_EXPORT] : seen[K_SIMULATE];
            return pv_fail(c, at->line, at->col, "%s: the firmware tables and their verification are for rods; the "
                           "ideal pusher has none", seen[K_EXPORT] ? "export" : "simulate");
        }
        if (p->limits.margin_loc.line)
            return pv_fail(c, p->limits.margin_loc.line, p->limits.margin_loc.col,
                           "limits' margins (min_shell_force, min_edge_force, friction_margin, touchdown_speed, "
                           "touchdown_time, force_margin, speed_margin, rest_preload, rest_preload_max, hover_weight, "
                           "tip_clearance, pivot_push_start, pivot_land_first) are "
                           "for rod models; the "
                           "ideal pusher has only "
                           "limits.max_force");
    }

    if (p->objective == TLDR_OBJ_MIN_WORK && p->model != TLDR_MODEL_CONSISTENT) {
        const yt_node *v = NULL;
        for (size_t i = 0; i < root->n / 2; i++)
            if (root->items[2 * i] == seen[K_OBJECTIVE]) v = root->items[2 * i + 1];
        return pv_fail(c, v->line, v->col, "objective min_work needs the rods of model consistent (got model %s)",
                       tldr_model_kind_name(p->model));
    }
    if (p->objective != TLDR_OBJ_MIN_TIME && !p->horizon_given) {
        const yt_node *v = NULL;
        for (size_t i = 0; i < root->n / 2; i++)
            if (root->items[2 * i] == seen[K_OBJECTIVE]) v = root->items[2 * i + 1];
        return pv_fail(c, v->line, v->col,
                       "objective %s needs horizon (the fixed final time in s), e.g. \"horizon: 4.0\"",
                       tldr_objective_kind_name(p->objective));
    }
    TRY(check_scheduled_keys(c, p));
    if (!p->robot.inertia_given) p->robot.inertia_kgm2 = tldr_default_inertia(p->robot.mass_kg, p->robot.radius_m);
    if (!seen[K_NAME]) TRY(default_name(c, p->source_path, doc_line, doc_col, p));
    return TLDR_OK;
}

static tldr_status parse_buffer(const char *text, size_t len, const char *display_name, const char *source,
                                tldr_problem *out, tldr_error *err)
{
    tldr_problem p;
    tldr_problem_defaults(&p);
    snprintf(p.source_path, sizeof p.source_path, "%s", source);
    yt_node *root;
    int doc_line, doc_col;
    tldr_status st = yt_parse(text, len, display_name, &root, &doc_line, &doc_col, err);
    if (st != TLDR_OK) return st;
    pv_ctx c = {display_name, err};
    st = load_root(&c, root, doc_line, doc_col, &p);
    yt_free(root);
    if (st == TLDR_OK) *out = p;
    return st;
}

tldr_status tldr_problem_parse_string(const char *text, const char *display_name, tldr_problem *p, tldr_error *err)
{
    if (!text || !p) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_problem_parse_string: NULL argument");
    return parse_buffer(text, strlen(text), display_name ? display_name : "<string>", "<string>", p, err);
}

static const char *file_kind(mode_t mode)
{
    if (S_ISFIFO(mode)) return "fifo";
    if (S_ISCHR(mode)) return "character device";
    if (S_ISBLK(mode)) return "block device";
    if (S_ISSOCK(mode)) return "socket";
    return "not a file";
}

/* Opens path for reading; only regular files pass. O_NONBLOCK makes the open of a FIFO return at once instead of
 * waiting for a writer (the fstat then refuses it); a directory keeps its I/O error, as a read would give it. */
static tldr_status open_regular(const char *path, int *fd_out, off_t *size, tldr_error *err)
{
    struct stat st;
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        int saved = errno;
        /* a socket cannot be opened at all (ENXIO): name its kind rather than the errno */
        if (stat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s: not a regular file (%s)", path, file_kind(st.st_mode));
        return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot open problem file: %s", path, strerror(saved));
    }
    if (fstat(fd, &st) != 0) {
        int saved = errno;
        close(fd);
        return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot read problem file: %s", path, strerror(saved));
    }
    if (!S_ISREG(st.st_mode)) {
        close(fd);
        if (S_ISDIR(st.st_mode))
            return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot read problem file: %s", path, strerror(EISDIR));
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: not a regular file (%s)", path, file_kind(st.st_mode));
    }
    int flags = fcntl(fd, F_GETFL);
    if (flags >= 0) fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    *fd_out = fd;
    *size = st.st_size;
    return TLDR_OK;
}

static tldr_status too_large(const char *path, tldr_error *err)
{
    return tldr_error_set(err, TLDR_ERR_INPUT, "%s:1:1: problem file is larger than %u MiB", path, MAX_FILE_BYTES >> 20);
}

/* Reads the whole file; the parser then works from memory, so read errors (EIO) surface here with errno. The size
 * from fstat only refuses a large file early: files such as /proc's report 0 and are read to their end. */
static tldr_status read_file(const char *path, char **text, size_t *len, tldr_error *err)
{
    int fd = -1;
    off_t size = 0;
    tldr_status st = open_regular(path, &fd, &size, err);
    if (st != TLDR_OK) return st;
    if (size > (off_t)MAX_FILE_BYTES) {
        close(fd);
        return too_large(path, err);
    }
    size_t cap = size > 0 ? (size_t)size + 1 : 4096, n = 0;
    char *buf = malloc(cap);
    if (!buf) st = tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory reading the problem file", path);
    while (st == TLDR_OK) {
        if (n == cap) {
            char *bigger = cap <= MAX_FILE_BYTES ? realloc(buf, 2 * cap) : NULL;
            if (!bigger) {
                st = cap <= MAX_FILE_BYTES ? tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory reading the "
                                                                                "problem file", path)
                                           : too_large(path, err);
                break;
            }
            buf = bigger;
            cap *= 2;
        }
        ssize_t got = read(fd, buf + n, cap - n);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) st = tldr_error_set(err, TLDR_ERR_IO, "%s: cannot read problem file: %s", path, strerror(errno));
        else if (got == 0) break;
        else n += (size_t)got;
        if (n > MAX_FILE_BYTES) st = too_large(path, err);
    }
    close(fd);
    if (st != TLDR_OK) {
        free(buf);
        return st;
    }
    *text = buf;
    *len = n;
    return TLDR_OK;
}

tldr_status tldr_problem_load(const char *path, tldr_problem *p, tldr_error *err)
{
    if (!path || !p) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_problem_load: NULL argument");
    if (strlen(path) >= sizeof p->source_path)
        return tldr_error_set(err, TLDR_ERR_IO, "problem file path is longer than %zu characters",
                              sizeof p->source_path - 1);
    char *text = NULL;
    size_t len = 0;
    tldr_status st = read_file(path, &text, &len, err);
    if (st != TLDR_OK) return st;
    st = parse_buffer(text, len, path, path, p, err);
    free(text);
    return st;
}
