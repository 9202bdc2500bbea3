/* Small file helpers of the sweep: paths inside DIR, reading a small file whole, writing one atomically. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/atomic_file.h"
#include "sweep/sweep_internal.h"

tldr_status sweep_path(char *out, size_t n, tldr_error *err, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const int k = vsnprintf(out, n, fmt, ap);
    va_end(ap);
    if (k < 0 || (size_t)k >= n)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%.200s...: the path is longer than %zu characters", out, n - 1);
    return TLDR_OK;
}

tldr_status sweep_read_small(const char *path, char **text, int *missing, tldr_error *err)
{
    *text = NULL;
    if (missing) *missing = 0;
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (errno == ENOENT && missing) {
            *missing = 1;
            return TLDR_OK;
        }
        return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    }
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    tldr_status st = buf ? TLDR_OK : tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory", path);
    while (st == TLDR_OK) {
        if (n + 1 == cap) {
            char *bigger = cap < TLDR_TEXT_FILE_MAX_BYTES ? realloc(buf, 2 * cap) : NULL;
            if (!bigger) {
                st = tldr_error_set(err, TLDR_ERR_IO, "%s: too large, or out of memory", path);
                break;
            }
            buf = bigger;
            cap *= 2;
        }
        const size_t got = fread(buf + n, 1, cap - 1 - n, f);
        n += got;
        if (got == 0) {
            if (ferror(f)) st = tldr_error_set(err, TLDR_ERR_IO, "%s: cannot read: %s", path, strerror(errno));
            break;
        }
    }
    fclose(f);
    if (st != TLDR_OK) {
        free(buf);
        return st;
    }
    buf[n] = '\0';
    *text = buf;
    return TLDR_OK;
}

tldr_status sweep_write_atomic(const char *path, const char *text, size_t len, tldr_error *err)
{
    tldr_atomic_file af;
    tldr_status st = tldr_atomic_open(&af, path, err);
    if (st != TLDR_OK) return st;
    fwrite(text, 1, len, af.fp);
    return tldr_atomic_commit(&af, err);
}
