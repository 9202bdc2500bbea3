#include "core/status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

const char *tldr_status_string(tldr_status code)
{
    switch (code) {
    case TLDR_OK: return "ok";
    case TLDR_ERR_NOT_CONVERGED: return "solver did not converge";
    case TLDR_ERR_INPUT: return "input error";
    case TLDR_ERR_IO: return "I/O error";
    case TLDR_ERR_NOMEM: return "out of memory";
    case TLDR_ERR_INVALID: return "invalid argument";
    case TLDR_ERR_NUMERIC: return "numerical failure";
    case TLDR_ERR_INFEASIBLE: return "task infeasible";
    case TLDR_ERR_INTERRUPTED: return "interrupted";
    case TLDR_ERR_TERMINATED: return "terminated";
    }
    return "unknown status";
}

int tldr_status_exit_code(tldr_status code)
{
    switch (code) {
    case TLDR_OK: return 0;
    case TLDR_ERR_NOT_CONVERGED:
    case TLDR_ERR_INFEASIBLE:
    case TLDR_ERR_NUMERIC: return 1;
    case TLDR_ERR_INPUT:
    case TLDR_ERR_INVALID: return 2;
    case TLDR_ERR_IO:
    case TLDR_ERR_NOMEM: return 3;
    case TLDR_ERR_INTERRUPTED: return 130;
    case TLDR_ERR_TERMINATED: return 143;
    }
    return 1;
}

tldr_status tldr_error_set(tldr_error *err, tldr_status code, const char *fmt, ...)
{
    if (!err) return code;
    err->code = code;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    return code;
}

tldr_status tldr_error_prefix(tldr_error *err, const char *fmt, ...)
{
    if (!err) return TLDR_OK;
    char prefix[256];
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(prefix, sizeof prefix, fmt, ap);
    va_end(ap);
    if (k <= 0) return err->code;
    size_t plen = (size_t)k < sizeof prefix ? (size_t)k : sizeof prefix - 1;
    size_t old = strnlen(err->msg, sizeof err->msg - 1);
    if (plen + old >= sizeof err->msg) old = sizeof err->msg - 1 - plen; /* keep the prefix, cut the tail */
    memmove(err->msg + plen, err->msg, old);
    memcpy(err->msg, prefix, plen);
    err->msg[plen + old] = '\0';
    return err->code;
}
