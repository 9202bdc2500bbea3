/* Minimal TAP producer for meson's `protocol: 'tap'` tests. Header-only; one test program = one TAP stream.
 * Diagnostics must go through tap_diag (prefixed with '#'): any other stdout line makes meson report ERROR. */
#ifndef TLDR_TESTS_TAP_H
#define TLDR_TESTS_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

typedef struct tap_state {
    int count;
    int failed;
} tap_state;

static tap_state tap_g_state; /* test-program-local; tests are single-threaded processes */

static void tap_vreport(int pass, const char *fmt, va_list ap)
{
    tap_g_state.count++;
    if (!pass) tap_g_state.failed++;
    printf("%s %d - ", pass ? "ok" : "not ok", tap_g_state.count);
    vprintf(fmt, ap);
    printf("\n");
    fflush(stdout);
}

static inline int tap_ok(int pass, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    tap_vreport(pass, fmt, ap);
    va_end(ap);
    return pass;
}

static inline void tap_diag(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    printf("# ");
    vprintf(fmt, ap);
    printf("\n");
    va_end(ap);
    fflush(stdout);
}

/* Passes when |got - want| <= rtol * max(|want|, tiny) (relative) — reports both numbers either way. */
static inline int tap_close(double got, double want, double rtol, const char *fmt, ...)
{
    double scale = fabs(want) > 1e-300 ? fabs(want) : 1.0;
    int pass = isfinite(got) && fabs(got - want) <= rtol * scale;
    va_list ap;
    va_start(ap, fmt);
    char name[512];
    vsnprintf(name, sizeof name, fmt, ap);
    va_end(ap);
    return tap_ok(pass, "%s (got %.10g, want %.10g, rel err %.3g, tol %.3g)", name, got, want,
                  fabs(got - want) / scale, rtol);
}

/* Prints the plan line and returns the process exit status. */
static inline int tap_done(void)
{
    printf("1..%d\n", tap_g_state.count);
    return tap_g_state.failed ? 1 : 0;
}

#endif
