/* The accepted range of every numeric key of a problem file, in SI units (docs/problem-format.md, "Ranges").
 * Private to src/io (the loader).
 *
 * Why ranges and not only signs: a value no robot has (radius 1e308, horizon 1e308, a 1e308 N force bound) gives an
 * NLP whose scales overflow or whose solve runs to the iteration limit instead of failing at the file. The ranges are
 * wide (a robot of a gram to ten tonnes, a millimetre to ten metres) so that no real problem meets them, and
 * finite so that every scale the transcription forms from them stays far from overflow. */
#ifndef TLDR_IO_PROBLEM_RANGES_H
#define TLDR_IO_PROBLEM_RANGES_H

#include "io/problem_values.h"

#define TLDR_TWO_PI_IO 6.283185307179586

static const pv_range range_radius = {1e-3, 10.0, "m"};             /* 1 mm .. 10 m */
static const pv_range range_mass = {1e-3, 1e4, "kg"};               /* 1 g .. 10 t */
static const pv_range range_inertia = {1e-10, 1e6, "kg m^2"};       /* covers m r^2 over the two ranges above */
static const pv_range range_rod_phase = {-TLDR_TWO_PI_IO, TLDR_TWO_PI_IO, "rad"}; /* one turn either way */
static const pv_range range_rod_mass = {0.0, 1e4, "kg"};
static const pv_range range_rod_mass_radius = {0.0, 10.0, "m"};
static const pv_range range_stroke = {1e-4, 10.0, "m"};             /* 0.1 mm .. 10 m */
static const pv_range range_rod_speed = {1e-4, 100.0, "m/s"};       /* 0.1 mm/s .. 100 m/s */
static const pv_range range_rod_accel = {1e-4, 1e4, "m/s^2"};       /* up to about 1000 g */
static const pv_range range_force = {1e-3, 1e6, "N"};               /* 1 mN .. 1 MN */
static const pv_range range_gravity = {1e-2, 100.0, "m/s^2"};       /* 0.01 .. 100 m/s^2 */
static const pv_range range_friction = {0.0, 10.0, NULL};           /* Coulomb coefficients */
static const pv_range range_distance = {1e-3, 1e4, "m"};            /* roll distance: 1 mm .. 10 km */
static const pv_range range_target_roll = {1e-3, 1e4, "rad"};
static const pv_range range_step_height = {1e-4, 10.0, "m"};        /* and below robot.radius */
static const pv_range range_step_distance = {0.0, 1e4, "m"};
static const pv_range range_margin = {0.0, 10.0, "m"};
static const pv_range range_horizon = {1e-3, 86400.0, "s"};         /* 1 ms .. 1 day */
static const pv_range range_weight = {0.0, 1e6, NULL};              /* regularization weights */
static const pv_range range_eps = {1e-12, 1.0, NULL};               /* contact relaxation, fraction of M g r */
static const pv_range range_tol = {1e-14, 1.0, NULL};               /* Ipopt's tol */
static const pv_range range_cpu_time = {1e-3, 1e6, "s"};            /* Ipopt's max_cpu_time (its default is 1e6) */

static const pv_range range_load_fraction = {0.0, 0.9, NULL};     /* share of the robot's weight M g */
static const pv_range range_friction_margin = {0.0, 0.9, NULL};   /* friction, force, speed use <= 1 - margin */
static const pv_range range_touchdown_speed = {0.0, 10.0, "m/s"};
static const pv_range range_touchdown_time = {1e-4, 10.0, "s"};
static const pv_range range_tip_clearance = {0.0, 0.05, "m"};
static const pv_range range_push_start = {0.0, 10.0, NULL}; /* share of M g; 10 = the force bound, no cap */

#endif
