#include "core/text.h"

#include <stdio.h>
#include <string.h>

void tldr_text_vappend(char *buf, size_t size, const char *sep, const char *fmt, va_list ap)
{
    size_t n = strnlen(buf, size);
    if (n && sep) {
        const size_t k = strlen(sep);
        if (n + k >= size) return;
        memcpy(buf + n, sep, k + 1);
        n += k;
    }
    if (n < size) vsnprintf(buf + n, size - n, fmt, ap);
}

void tldr_text_append(char *buf, size_t size, const char *sep, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    tldr_text_vappend(buf, size, sep, fmt, ap);
    va_end(ap);
}
