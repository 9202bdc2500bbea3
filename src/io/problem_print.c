/* Writes a tldr_problem as a problem file that loads back to the same values.
 *
 * Numbers use the shortest %.{1..17}g form that strtod reads back to the same double, so the output is both exact
 * and readable (0.4, not 0.40000000000000002). Two values are derived defaults with a *_given flag: inertia
 * (2/5 m r^2) and, for min_time, horizon (100 s). When the file did not set them they are printed as comments, so
 * reloading recomputes them from the same inputs (same bits, same flag = 0) and an edited mass or radius still moves
 * the inertia. Provenance fields (source_path, *_loc) describe the file read and are not printed. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "io/problem.h"
#include "io/problem_names.h"

#define COMMENT_COLUMN 28 /* comments start here (1-based), as in problems/roll-ideal.yaml */

/* Shortest round-trip digits, in fixed notation for magnitudes 1e-5..1e17 ("1500", "0.4") and %g's exponent form
 * outside ("1e-09"). */
static void format_number(double x, char *buf, size_t size)
{
    if (isnan(x)) {
        snprintf(buf, size, ".nan");
        return;
    }
    if (isinf(x)) {
        snprintf(buf, size, x > 0 ? ".inf" : "-.inf");
        return;
    }
    int digits = 17;
    for (int prec = 1; prec < 17; prec++) {
        snprintf(buf, size, "%.*e", prec - 1, x);
        if (strtod(buf, NULL) == x) {
            digits = prec;
            break;
        }
    }
    snprintf(buf, size, "%.*e", digits - 1, x);
    int exponent = atoi(strchr(buf, 'e') + 1);
    if (exponent >= -5 && exponent < 17) {
        int decimals = digits - 1 - exponent;
        snprintf(buf, size, "%.*f", decimals > 0 ? decimals : 0, x);
        if (strtod(buf, NULL) == x) return;
    }
    snprintf(buf, size, "%.*g", digits, x);
}

/* "<indent><key>: <value>" padded to the comment column, then "# comment" (comment may be NULL). A commented-out
 * entry starts with "# " so it reads as a disabled line. */
static void entry(FILE *out, int indent, int disabled, const char *key, const char *value, const char *comment)
{
    int n = fprintf(out, "%*s%s%s: %s", indent, "", disabled ? "# " : "", key, value);
    if (comment) fprintf(out, "%*s# %s", n < COMMENT_COLUMN - 1 ? COMMENT_COLUMN - 1 - n : 1, "", comment);
    fputc('\n', out);
}

/* A section of options (problem.h) as nested YAML: "contact.penetration" under "contact:". */
static void print_options(FILE *out, const char *section, const tldr_problem_options *o, const char *comment)
{
    if (!o->n) return;
    int n = fprintf(out, "%s:", section);
    fprintf(out, "%*s# %s\n", n < COMMENT_COLUMN - 1 ? COMMENT_COLUMN - 1 - n : 1, "", comment);
    char group[64] = "";
    for (int i = 0; i < o->n; i++) {
        const char *dot = strchr(o->item[i].key, '.');
        if (dot && (strncmp(group, o->item[i].key, (size_t)(dot - o->item[i].key)) != 0 ||
                    group[dot - o->item[i].key] != '\0')) {
            snprintf(group, sizeof group, "%.*s", (int)(dot - o->item[i].key), o->item[i].key);
            fprintf(out, "  %s:\n", group);
        }
        if (!dot) group[0] = '\0';
        entry(out, dot ? 4 : 2, 0, dot ? dot + 1 : o->item[i].key, o->item[i].value, NULL);
    }
}

static void number_entry(FILE *out, int indent, int disabled, const char *key, double x, const char *comment)
{
    char buf[64];
    format_number(x, buf, sizeof buf);
    entry(out, indent, disabled, key, buf, comment);
}

static void int_entry(FILE *out, int indent, const char *key, int v, const char *comment)
{
    char buf[24];
    snprintf(buf, sizeof buf, "%d", v);
    entry(out, indent, 0, key, buf, comment);
}

/* Double-quoted so that names like "1.5", "yes" or "-" stay strings; escapes keep odd bytes printable. */
static void print_name(FILE *out, const char *name)
{
    fputs("name: \"", out);
    for (const unsigned char *s = (const unsigned char *)name; *s; s++) {
        if (*s == '"' || *s == '\\')
            fprintf(out, "\\%c", *s);
        else if (*s < 0x20 || *s == 0x7F)
            fprintf(out, "\\x%02X", *s);
        else
            fputc(*s, out);
    }
    fputs("\"\n", out);
}

/* contact.schedule as a flow list ([0, none, 9]), or `auto` when derived from the geometry. */
static void print_schedule(FILE *out, const tldr_problem *p)
{
    char buf[TLDR_MAX_SCHEDULE * 8 + 8] = "auto";
    if (p->contact.schedule_given) {
        size_t o = (size_t)snprintf(buf, sizeof buf, "[");
        for (int i = 0; i < p->contact.schedule_len && o < sizeof buf; i++) {
            const int rod = p->contact.schedule[i];
            if (rod == TLDR_SCHEDULE_NONE)
                o += (size_t)snprintf(buf + o, sizeof buf - o, "%snone", i ? ", " : "");
            else
                o += (size_t)snprintf(buf + o, sizeof buf - o, "%s%d", i ? ", " : "", rod);
        }
        if (o < sizeof buf) snprintf(buf + o, sizeof buf - o, "]");
    }
    entry(out, 2, 0, "schedule", buf, "pushing rod per phase (none: coast); auto: from the geometry");
}

void tldr_problem_print(FILE *out, const tldr_problem *p)
{
    fputs("# tldropt problem with every default filled in; numbers are SI (m, kg, s, N).\n"
          "# Commented-out entries are derived defaults: they follow the other values when those change.\n",
          out);
    print_name(out, p->name);

    fputs("robot:\n", out);
    number_entry(out, 2, 0, "radius", p->robot.radius_m, "m");
    number_entry(out, 2, 0, "mass", p->robot.mass_kg, "kg");
    double solid_ball = tldr_default_inertia(p->robot.mass_kg, p->robot.radius_m);
    if (!p->robot.inertia_given && p->robot.inertia_kgm2 == solid_ball)
        number_entry(out, 2, 1, "inertia", p->robot.inertia_kgm2,
                     "kg m^2 about the centre; default 2/5 m r^2, follows mass and radius");
    else
        number_entry(out, 2, 0, "inertia", p->robot.inertia_kgm2, "kg m^2 about the centre");
    if (p->robot.rods.given) {
        fputs("  rods:\n", out);
        int_entry(out, 4, "count", p->robot.rods.count, "rods on the rolling great circle");
        number_entry(out, 4, 0, "phase", p->robot.rods.phase_rad, "rad, body angle of rod 0 from the downward vertical");
        number_entry(out, 4, 0, "moving_mass", p->robot.rods.moving_mass_kg, "kg per rod");
        if (!p->robot.rods.mass_radius_given && p->robot.rods.mass_radius_m == p->robot.radius_m)
            number_entry(out, 4, 1, "mass_radius", p->robot.rods.mass_radius_m,
                         "m, centre to moving mass at l = 0; default: the radius");
        else
            number_entry(out, 4, 0, "mass_radius", p->robot.rods.mass_radius_m, "m, centre to moving mass at l = 0");
        number_entry(out, 4, 0, "stroke", p->robot.rods.stroke_m, "m");
        number_entry(out, 4, 0, "max_speed", p->robot.rods.max_speed_mps, "m/s");
        number_entry(out, 4, 0, "max_accel", p->robot.rods.max_accel_mps2, "m/s^2");
        number_entry(out, 4, 0, "max_force", p->robot.rods.max_force_N, "N");
    }

    fputs("world:\n", out);
    number_entry(out, 2, 0, "gravity", p->world.gravity_mps2, "m/s^2");
    fputs("  friction:\n", out);
    number_entry(out, 4, 0, "sphere", p->world.friction.sphere, "sphere-ground coefficient");
    number_entry(out, 4, 0, "tip", p->world.friction.tip, "rod tip-ground coefficient");
    number_entry(out, 4, 0, "edge", p->world.friction.edge, "sphere-step edge coefficient");

    fputs("task:\n", out);
    entry(out, 2, 0, "type", tldr_task_type_name(p->task.type), NULL);
    if (p->task.type == TLDR_TASK_CLIMB) {
        number_entry(out, 2, 0, "step_height", p->task.step_height_m, "m");
        number_entry(out, 2, 0, "step_distance", p->task.step_distance_m, "m of centre travel before the edge");
        number_entry(out, 2, 0, "margin", p->task.margin_m, "m, final centre of mass beyond the edge");
        entry(out, 2, 0, "arrive_at_rest", p->task.arrive_at_rest ? "true" : "false",
              "false: meeting the edge moving is an inelastic impact");
    } else {
        if (p->task.target_roll_given)
            number_entry(out, 2, 0, "target_roll", p->task.target_roll_rad, "rad");
        else
            number_entry(out, 2, 0, "distance", p->task.distance_m, "m");
        entry(out, 2, 0, "end_at_rest", p->task.end_at_rest ? "true" : "false", NULL);
        if (p->robot.rods.given)
            entry(out, 2, 0, "leverage_only", p->task.leverage_only ? "true" : "false", "true: no rod touches the ground");
    }

    entry(out, 0, 0, "model", tldr_model_kind_name(p->model), NULL);

    fputs("limits:\n", out);
    if (!p->robot.rods.given) {
        number_entry(out, 2, 0, "max_force", p->limits.max_force_N, "N");
    } else {
        number_entry(out, 2, 0, "min_shell_force", p->limits.min_shell_force, "share of M g the shell carries while rolling");
        number_entry(out, 2, 0, "min_edge_force", p->limits.min_edge_force, "share of M g the edge carries while pivoting");
        number_entry(out, 2, 0, "friction_margin", p->limits.friction_margin, "friction use <= 1 - margin (shell, edge)");
        number_entry(out, 2, 0, "touchdown_speed", p->limits.touchdown_speed_mps, "m/s, fastest tip touch-down");
        number_entry(out, 2, 0, "touchdown_time", p->limits.touchdown_time_s, "s, tip approach <= gap / time + speed");
        number_entry(out, 2, 0, "force_margin", p->limits.force_margin, "plan forces <= (1 - margin) max_force");
        number_entry(out, 2, 0, "speed_margin", p->limits.speed_margin, "plan rod speeds <= (1 - margin) max_speed");
        number_entry(out, 2, 0, "rest_preload", p->limits.rest_preload, "share of M g each side holds at a rest");
        number_entry(out, 2, 0, "rest_preload_max", p->limits.rest_preload_max, "at most, the side with the longer lever");
        number_entry(out, 2, 0, "hover_weight", p->limits.hover_weight, "weight of the idle-tip term");
        number_entry(out, 2, 0, "tip_clearance", p->limits.tip_clearance_m, "m, leverage-only: extended tips off the ground");
        number_entry(out, 2, 0, "pivot_push_start", p->limits.pivot_push_start,
                     "share of M g, scheduled climbs: a pivot push starts with at most this");
        entry(out, 2, 0, "pivot_land_first", p->limits.pivot_land_first ? "true" : "false",
              "climbs: a rod pushes in the pivot only once its tip is down");
    }

    entry(out, 0, 0, "objective", tldr_objective_kind_name(p->objective), NULL);
    int effort = p->objective != TLDR_OBJ_MIN_TIME;
    const char *horizon_note = effort ? "s, fixed final time" : "s, upper bound on the final time";
    if (!p->horizon_given && !effort && p->horizon_s == TLDR_DEFAULT_HORIZON_S)
        number_entry(out, 0, 1, "horizon", p->horizon_s, "s, default upper bound on the final time");
    else
        number_entry(out, 0, 0, "horizon", p->horizon_s, horizon_note);

    if (p->robot.rods.given) {
        number_entry(out, 0, 0, "regularization", p->regularization, "weight of the rod-acceleration term");
        number_entry(out, 0, 0, "jerk_regularization", p->jerk_regularization, "weight of its rate term");
        fputs("contact:\n", out);
        number_entry(out, 2, 0, "eps_start", p->contact.eps_start, "first complementarity relaxation");
        number_entry(out, 2, 0, "eps_final", p->contact.eps_final, "last one (decade steps)");
        entry(out, 2, 0, "sequencing", tldr_sequencing_kind_name(p->contact.sequencing),
              "implicit: the optimiser orders the pushes; scheduled: fixed order");
        print_schedule(out, p);
        entry(out, 2, 0, "warm_start", tldr_warm_start_kind_name(p->contact.warm_start),
              "implicit: start from the scheduled solution?");
        fputs("export:\n", out);
        entry(out, 2, 0, "enabled", p->export_.enabled ? "true" : "false", "firmware setpoint tables beside the schedule");
        if (p->export_.rate_given)
            number_entry(out, 2, 0, "rate", p->export_.rate_hz, "Hz");
        else
            number_entry(out, 2, 1, "rate", p->export_.rate_hz, "Hz, default: raised to the lowest rate that meets "
                         "every bound when it does not");
        char formats[64] = "[";
        static const char *const names[] = {"header", "csv", "json"};
        for (unsigned k = 0, n = 0; k < 3; k++)
            if (p->export_.formats & (1u << k))
                snprintf(formats + strlen(formats), sizeof formats - strlen(formats), "%s%s", n++ ? ", " : "", names[k]);
        strcat(formats, "]");
        entry(out, 2, 0, "formats", formats, NULL);
        number_entry(out, 2, 0, "extension_bound", p->export_.extension_bound_m, "m, player vs plan");
        number_entry(out, 2, 0, "velocity_bound", p->export_.velocity_bound_mps, "m/s");
        number_entry(out, 2, 0, "force_bound", p->export_.force_bound_N, "N");
        int_entry(out, 2, "check_points", p->export_.check_points, "comparison times per knot interval");
        print_options(out, "simulate", &p->simulate, "the verification replay (docs/simulation.md); defaults not shown");
    }

    fputs("transcription:\n", out);
    entry(out, 2, 0, "method", tldr_transcription_kind_name(p->transcription.method), NULL);
    int_entry(out, 2, "intervals", p->transcription.intervals, NULL);
    number_entry(out, 2, 0, "refine_tol", p->transcription.refine_tol, "fraction of each constraint's scale, 0 = off");
    int_entry(out, 2, "refine_passes", p->transcription.refine_passes, "mesh-refinement re-solves at most");

    fputs("solver:\n", out);
    number_entry(out, 2, 0, "tol", p->solver.tol, "Ipopt tol");
    number_entry(out, 2, 0, "homotopy_tol", p->solver.homotopy_tol, "Ipopt tol of the homotopy's rungs before the last");
    int_entry(out, 2, "max_iter", p->solver.max_iter, NULL);
    int_entry(out, 2, "print_level", p->solver.print_level, "Ipopt, 0..12");
    number_entry(out, 2, 0, "max_cpu_time", p->solver.max_cpu_time_s, "s");
    entry(out, 2, 0, "hessian", tldr_hessian_kind_name(p->solver.hessian), NULL);
    entry(out, 2, 0, "derivative_test", p->solver.derivative_test ? "true" : "false", NULL);
    entry(out, 2, 0, "linear_solver", "mumps", "the only one Debian's Ipopt has");
}
