/* Small JSON writing helpers shared by every writer (summary.json, setpoints.json, verification blocks), so that
 * strings are escaped and numbers printed the same way everywhere. */
#ifndef TLDR_CORE_JSON_H
#define TLDR_CORE_JSON_H

#include <stdio.h>

/* A JSON string literal: quotes, backslashes and control characters escaped (UTF-8 passes through). */
void tldr_json_string(FILE *f, const char *s);

/* A number in the shortest form that reads back to the same double (%.15g, %.16g or %.17g); JSON has no NaN or
 * infinity, so those are written as null. */
void tldr_json_number(FILE *f, double v);

/* The same formatting into a buffer (n >= 32 is always enough); returns buf. */
char *tldr_json_format_number(double v, char *buf, size_t n);

#endif
