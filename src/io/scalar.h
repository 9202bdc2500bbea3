/* Strict readers for the plain-scalar types of problem files (numbers, integers, booleans). Private to src/io.
 *
 * Numbers follow the YAML 1.2 core schema's decimal forms, [-+]?(.D+|D+(.D*)?)([eE][-+]?D+)?, and nothing else:
 * no hex, no digit separators, no "nan"/"inf" spellings, so that a typo can never turn into a value. */
#ifndef TLDR_IO_SCALAR_H
#define TLDR_IO_SCALAR_H

#include <stddef.h>

typedef enum scalar_result {
    SCALAR_OK = 0,
    SCALAR_NOT_NUMBER,   /* not a decimal number at all ("abc", "0x10", "1_000", "1.2.3") */
    SCALAR_NON_FINITE,   /* .nan, .inf, -.Inf, nan, Infinity, ... */
    SCALAR_OUT_OF_RANGE, /* overflows a double (1e999) or the integer type */
    SCALAR_LEADING_ZERO, /* "010": octal in YAML 1.1, decimal in 1.2, so ambiguous */
    SCALAR_NOT_INTEGER   /* a valid number with a fraction or exponent where an integer is needed ("100.0") */
} scalar_result;

/* Reads a decimal number (integers too). text[0..len) must hold the whole scalar. */
scalar_result scalar_number(const char *text, size_t len, double *out);

/* Reads a decimal integer [-+]?D+ that fits in a long. */
scalar_result scalar_integer(const char *text, size_t len, long *out);

/* Reads true/false, also YAML 1.1's yes/no and on/off, each lower case, Capitalised or UPPER CASE.
 * Returns 1 and sets *out on success, 0 otherwise. */
int scalar_bool(const char *text, int *out);

#endif
