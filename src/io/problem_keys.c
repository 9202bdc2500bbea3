/* Units of the numeric problem keys; see problem_keys.h. The units are those of problem_ranges.h. */
#include "io/problem_keys.h"

#include <string.h>

#include "io/problem_values.h"

static const struct {
    const char *path, *unit;
} key_units[] = {
    {"robot.radius", "m"},
    {"robot.mass", "kg"},
    {"robot.inertia", "kg m^2"},
    {"robot.rods.phase", "rad"},
    {"robot.rods.moving_mass", "kg"},
    {"robot.rods.mass_radius", "m"},
    {"robot.rods.stroke", "m"},
    {"robot.rods.max_speed", "m/s"},
    {"robot.rods.max_accel", "m/s^2"},
    {"robot.rods.max_force", "N"},
    {"world.gravity", "m/s^2"},
    {"task.distance", "m"},
    {"task.target_roll", "rad"},
    {"task.step_height", "m"},
    {"task.step_distance", "m"},
    {"task.margin", "m"},
    {"limits.max_force", "N"},
    {"limits.touchdown_speed", "m/s"},
    {"limits.touchdown_time", "s"},
    {"limits.tip_clearance", "m"},
    {"horizon", "s"},
    {"export.rate", "Hz"},
    {"export.extension_bound", "m"},
    {"export.velocity_bound", "m/s"},
    {"export.force_bound", "N"},
    {"solver.max_cpu_time", "s"},
};

const char *tldr_problem_key_unit(const char *path)
{
    for (size_t i = 0; i < sizeof key_units / sizeof key_units[0]; i++)
        if (strcmp(key_units[i].path, path) == 0) return key_units[i].unit;
    return "";
}

const char *tldr_problem_name_problem(const char *name) { return pv_name_problem(name, strlen(name), 128); }
