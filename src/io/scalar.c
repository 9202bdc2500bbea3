/* Strict scalar readers; see scalar.h. */
#include "io/scalar.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int is_digit(char ch) { return ch >= '0' && ch <= '9'; }

static int lower(char ch) { return (ch >= 'A' && ch <= 'Z') ? ch - 'A' + 'a' : ch; }

/* Case-insensitive "nan", "inf" or "infinity", with an optional sign and YAML's optional leading dot. */
static int looks_non_finite(const char *t, size_t len)
{
    size_t i = 0;
    if (i < len && (t[i] == '+' || t[i] == '-')) i++;
    if (i < len && t[i] == '.') i++;
    char word[9];
    size_t n = len - i;
    if (n != 3 && n != 8) return 0;
    for (size_t k = 0; k < n; k++) word[k] = (char)lower(t[i + k]);
    word[n] = '\0';
    return strcmp(word, "nan") == 0 || strcmp(word, "inf") == 0 || strcmp(word, "infinity") == 0;
}

/* Matches the decimal grammar; reports whether a fraction/exponent was present and whether the integer part has a
 * superfluous leading zero. */
static int match_decimal(const char *t, size_t len, int *is_integer, int *leading_zero)
{
    size_t i = 0, int_digits = 0, frac_digits = 0;
    int has_dot = 0, has_exp = 0;
    if (i < len && (t[i] == '+' || t[i] == '-')) i++;
    size_t int_start = i;
    while (i < len && is_digit(t[i])) i++, int_digits++;
    if (i < len && t[i] == '.') {
        has_dot = 1;
        i++;
        while (i < len && is_digit(t[i])) i++, frac_digits++;
    }
    if (int_digits == 0 && frac_digits == 0) return 0;
    if (int_digits == 0 && !has_dot) return 0;
    if (i < len && (t[i] == 'e' || t[i] == 'E')) {
        has_exp = 1;
        i++;
        if (i < len && (t[i] == '+' || t[i] == '-')) i++;
        size_t exp_digits = 0;
        while (i < len && is_digit(t[i])) i++, exp_digits++;
        if (exp_digits == 0) return 0;
    }
    if (i != len) return 0;
    *is_integer = !has_dot && !has_exp;
    *leading_zero = *is_integer && int_digits > 1 && t[int_start] == '0';
    return 1;
}

scalar_result scalar_number(const char *text, size_t len, double *out)
{
    int is_integer, leading_zero;
    if (strlen(text) != len) return SCALAR_NOT_NUMBER; /* embedded NUL */
    if (!match_decimal(text, len, &is_integer, &leading_zero))
        return looks_non_finite(text, len) ? SCALAR_NON_FINITE : SCALAR_NOT_NUMBER;
    if (leading_zero) return SCALAR_LEADING_ZERO;
    errno = 0;
    double x = strtod(text, NULL);
    /* ERANGE also flags underflow to a subnormal or zero; only overflow loses the value entirely. */
    if (errno == ERANGE && isinf(x)) return SCALAR_OUT_OF_RANGE;
    *out = x;
    return SCALAR_OK;
}

scalar_result scalar_integer(const char *text, size_t len, long *out)
{
    int is_integer, leading_zero;
    if (strlen(text) != len) return SCALAR_NOT_NUMBER;
    if (!match_decimal(text, len, &is_integer, &leading_zero))
        return looks_non_finite(text, len) ? SCALAR_NON_FINITE : SCALAR_NOT_NUMBER;
    if (!is_integer) return SCALAR_NOT_INTEGER;
    if (leading_zero) return SCALAR_LEADING_ZERO;
    errno = 0;
    long v = strtol(text, NULL, 10);
    if (errno == ERANGE) return SCALAR_OUT_OF_RANGE;
    *out = v;
    return SCALAR_OK;
}

int scalar_bool(const char *text, int *out)
{
    static const char *const yes[] = {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
    static const char *const no[] = {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
    for (size_t i = 0; i < sizeof yes / sizeof yes[0]; i++) {
        if (strcmp(text, yes[i]) == 0) {
            *out = 1;
            return 1;
        }
        if (strcmp(text, no[i]) == 0) {
            *out = 0;
            return 1;
        }
    }
    return 0;
}
