/* Status codes and error messages shared by every layer.
 *
 * Every fallible function returns a tldr_status and, when given a non-NULL tldr_error, fills it with a message
 * that says what went wrong and where (file:line:col for input, phase/node/rod for solver diagnostics).
 * The numeric values of the codes that reach the process exit status are part of the CLI contract. */
#ifndef TLDR_CORE_STATUS_H
#define TLDR_CORE_STATUS_H

#include <stddef.h>

typedef enum tldr_status {
    TLDR_OK = 0,
    TLDR_ERR_NOT_CONVERGED = 1, /* solver stopped without an optimal point, or problem infeasible */
    TLDR_ERR_INPUT = 2,         /* bad input file, bad option, bad usage */
    TLDR_ERR_IO = 3,            /* file could not be read or written */
    TLDR_ERR_NOMEM = 4,         /* allocation failed */
    TLDR_ERR_INVALID = 5,       /* API misuse: bad argument, wrong dimension, call out of order */
    TLDR_ERR_NUMERIC = 6,       /* NaN/Inf in a model evaluation, singular matrix, integrator failure */
    TLDR_ERR_INFEASIBLE = 7,    /* a pre-solve check proved the task impossible */
    TLDR_ERR_INTERRUPTED = 8,   /* stopped by SIGINT (the user pressed Ctrl-C) */
    TLDR_ERR_TERMINATED = 9     /* stopped by SIGTERM */
} tldr_status;

#define TLDR_ERROR_MSG_LEN 1024

typedef struct tldr_error {
    tldr_status code;
    char msg[TLDR_ERROR_MSG_LEN];
} tldr_error;

/* Short, constant description of a status code ("ok", "input error", ...). Never NULL. */
const char *tldr_status_string(tldr_status code);

/* Process exit status for a code: 0 ok, 1 not converged / infeasible, 2 bad input or usage, 3 I/O error,
 * 130 interrupted (SIGINT), 143 terminated (SIGTERM): 128 + the signal's number, as a shell reports a process the
 * signal killed. */
int tldr_status_exit_code(tldr_status code);

/* Sets err->code and formats err->msg (printf-style); returns code so callers can `return tldr_error_set(...)`.
 * err may be NULL, in which case only the code is returned. */
tldr_status tldr_error_set(tldr_error *err, tldr_status code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Prefixes an existing message with context ("phase 1: " + old message). No-op when err is NULL. */
tldr_status tldr_error_prefix(tldr_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
