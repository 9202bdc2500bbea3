/* Facts about the keys of problem files for the layers above io (a design sweep labels its axes with them). */
#ifndef TLDR_IO_PROBLEM_KEYS_H
#define TLDR_IO_PROBLEM_KEYS_H

/* The SI unit of the numeric key at a key path ("robot.rods.stroke" -> "m", "world.gravity" -> "m/s^2"), as
 * docs/problem-format.md gives it; "" for a dimensionless key (a friction coefficient, a margin) or one that is not
 * a number. Never NULL. */
const char *tldr_problem_key_unit(const char *path);

/* NULL if name is a valid problem name (what results/<name>/ is made of: 1..127 characters of [A-Za-z0-9._-], not
 * "." or ".."), else why not ("may only contain letters, digits, ..."). */
const char *tldr_problem_name_problem(const char *name);

#endif
