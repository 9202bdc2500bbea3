/* Problem file loader: YAML text -> yt_node tree -> schema walk -> validated, defaulted tldr_problem.
 *
 * The schema walk visits keys in document order and stops at the first error, so the message a user sees is the
 * first problem in the file. Checks that need the whole file (missing keys, min_effort without horizon) run after
 * the walk. The result is written to *p only on success. */
#include "io/problem.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io/problem_names.h"
#include "io/problem_values.h"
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

void tldr_problem_defaults(tldr_problem *p)
{
    memset(p, 0, sizeof *p);
    p->robot.radius_m = NAN;
    p->robot.mass_kg = NAN;
    p->robot.inertia_kgm2 = NAN; /* becomes 2/5 m r^2 once mass and radius are known */
    p->world.gravity_mps2 = DEFAULT_GRAVITY_MPS2;
    p->task.type = TLDR_TASK_ROLL;
    p->task.distance_m = NAN;
    p->model = TLDR_MODEL_IDEAL_PUSH;
    p->limits.max_force_N = NAN;
    p->objective = TLDR_OBJ_MIN_TIME;
    p->horizon_s = TLDR_DEFAULT_HORIZON_S;
    p->transcription.method = TLDR_TRANS_TRAPEZOID;
    p->transcription.intervals = 100;
    p->solver.tol = 1e-9;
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

static tldr_status load_robot(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"radius", "mass", "inertia"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "robot", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "robot", keys, COUNT(keys), seen, &k, path));
        const yt_node *v = map->items[2 * i + 1], *kn = map->items[2 * i];
        switch (k) {
        case 0: TRY(pv_positive(c, kn, v, path, "m", &p->robot.radius_m)); break;
        case 1: TRY(pv_positive(c, kn, v, path, "kg", &p->robot.mass_kg)); break;
        default:
            TRY(pv_positive(c, kn, v, path, "kg m^2", &p->robot.inertia_kgm2));
            p->robot.inertia_given = 1;
            break;
        }
    }
    if (!seen[0]) return missing(c, key, "robot.radius", "sphere radius in m");
    if (!seen[1]) return missing(c, key, "robot.mass", "robot mass in kg");
    return TLDR_OK;
}

static tldr_status load_world(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"gravity"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "world", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "world", keys, COUNT(keys), seen, &k, path));
        TRY(pv_positive(c, map->items[2 * i], map->items[2 * i + 1], path, "m/s^2", &p->world.gravity_mps2));
    }
    return TLDR_OK;
}

static tldr_status load_task(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"type", "distance"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "task", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "task", keys, COUNT(keys), seen, &k, path));
        const yt_node *v = map->items[2 * i + 1], *kn = map->items[2 * i];
        if (k == 0) {
            int type;
            TRY(pv_enum(c, kn, v, path, &tldr_task_type_names, NULL, &type));
            p->task.type = (tldr_task_type)type;
        } else {
            TRY(pv_positive(c, kn, v, path, "m", &p->task.distance_m));
            p->task.distance_loc = loc_of(v);
        }
    }
    if (!seen[0]) return missing(c, key, "task.type", "accepted: roll");
    if (!seen[1]) return missing(c, key, "task.distance", "rest-to-rest distance in m");
    return TLDR_OK;
}

static tldr_status load_limits(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"max_force"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "limits", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "limits", keys, COUNT(keys), seen, &k, path));
        const yt_node *v = map->items[2 * i + 1];
        TRY(pv_positive(c, map->items[2 * i], v, path, "N", &p->limits.max_force_N));
        p->limits.max_force_loc = loc_of(v);
    }
    if (!seen[0]) return missing(c, key, "limits.max_force", "actuator force bound in N");
    return TLDR_OK;
}

static tldr_status load_transcription(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"method", "intervals"};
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
        } else {
            TRY(pv_int(c, kn, v, path, 1, MAX_INTERVALS, &p->transcription.intervals));
        }
    }
    return TLDR_OK;
}

static tldr_status load_solver(const pv_ctx *c, const yt_node *key, const yt_node *map, tldr_problem *p)
{
    static const char *const keys[] = {"tol", "max_iter", "print_level", "max_cpu_time", "hessian",
                                       "derivative_test", "linear_solver"};
    const yt_node *seen[PV_MAX_KEYS] = {0};
    char path[PV_PATH_LEN];
    TRY(pv_section(c, key, map, "solver", keys, COUNT(keys)));
    for (size_t i = 0; i < map->n / 2; i++) {
        size_t k;
        TRY(pv_key(c, map, i, "solver", keys, COUNT(keys), seen, &k, path));
        const yt_node *v = map->items[2 * i + 1], *kn = map->items[2 * i];
        int hessian;
        switch (k) {
        case 0: TRY(pv_positive(c, kn, v, path, NULL, &p->solver.tol)); break;
        case 1: TRY(pv_int(c, kn, v, path, 0, INT_MAX, &p->solver.max_iter)); break;
        case 2: TRY(pv_int(c, kn, v, path, 0, 12, &p->solver.print_level)); break; /* Ipopt's range */
        case 3: TRY(pv_positive(c, kn, v, path, "s", &p->solver.max_cpu_time_s)); break;
        case 4:
            TRY(pv_enum(c, kn, v, path, &tldr_hessian_kind_names, NULL, &hessian));
            p->solver.hessian = (tldr_hessian_kind)hessian;
            break;
        case 5: TRY(pv_bool(c, kn, v, path, &p->solver.derivative_test)); break;
        default: {
            int only_mumps;
            TRY(pv_enum(c, kn, v, path, &tldr_linear_solver_names, NULL, &only_mumps));
            break;
        }
        }
    }
    return TLDR_OK;
}

enum top_key { K_NAME, K_ROBOT, K_WORLD, K_TASK, K_MODEL, K_LIMITS, K_OBJECTIVE, K_HORIZON, K_TRANSCRIPTION, K_SOLVER };

static const char *const top_keys[] = {"name",   "robot",     "world",   "task",          "model",
                                       "limits", "objective", "horizon", "transcription", "solver"};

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
        TRY(pv_enum(c, kn, v, path, &tldr_model_kind_names, &tldr_planned_model_names, &e));
        p->model = (tldr_model_kind)e;
        return TLDR_OK;
    case K_LIMITS: return load_limits(c, kn, v, p);
    case K_OBJECTIVE:
        TRY(pv_enum(c, kn, v, path, &tldr_objective_kind_names, NULL, &e));
        p->objective = (tldr_objective_kind)e;
        return TLDR_OK;
    case K_HORIZON:
        TRY(pv_positive(c, kn, v, path, "s", &p->horizon_s));
        p->horizon_given = 1;
        return TLDR_OK;
    case K_TRANSCRIPTION: return load_transcription(c, kn, v, p);
    case K_SOLVER: return load_solver(c, kn, v, p);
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
    if (!seen[K_LIMITS]) return pv_fail(c, doc_line, doc_col, "missing required section limits (max_force)");

    if (p->objective == TLDR_OBJ_MIN_EFFORT && !p->horizon_given) {
        const yt_node *v = NULL;
        for (size_t i = 0; i < root->n / 2; i++)
            if (root->items[2 * i] == seen[K_OBJECTIVE]) v = root->items[2 * i + 1];
        return pv_fail(c, v->line, v->col,
                       "objective min_effort needs horizon (the fixed final time in s), e.g. \"horizon: 4.0\"");
    }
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

/* Reads the whole file; the parser then works from memory, so read errors (EISDIR, EIO) surface here with errno. */
static tldr_status read_file(const char *path, char **text, size_t *len, tldr_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f) return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot open problem file: %s", path, strerror(errno));
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    tldr_status st = buf ? TLDR_OK : TLDR_ERR_NOMEM;
    int done = 0;
    while (st == TLDR_OK && !done) {
        if (n == cap) {
            char *bigger = cap < MAX_FILE_BYTES ? realloc(buf, 2 * cap) : NULL;
            if (!bigger) {
                st = cap < MAX_FILE_BYTES ? TLDR_ERR_NOMEM : TLDR_ERR_INPUT;
                break;
            }
            buf = bigger;
            cap *= 2;
        }
        n += fread(buf + n, 1, cap - n, f);
        if (ferror(f))
            st = tldr_error_set(err, TLDR_ERR_IO, "%s: cannot read problem file: %s", path, strerror(errno));
        else if (feof(f))
            done = 1;
    }
    fclose(f);
    if (st == TLDR_ERR_NOMEM) tldr_error_set(err, st, "%s: out of memory reading the problem file", path);
    if (st == TLDR_ERR_INPUT)
        tldr_error_set(err, st, "%s:1:1: problem file is larger than %u MiB", path, MAX_FILE_BYTES >> 20);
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
