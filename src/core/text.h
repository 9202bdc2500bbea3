/* Appending to fixed-size message buffers (warnings lists, notes). */
#ifndef TLDR_CORE_TEXT_H
#define TLDR_CORE_TEXT_H

#include <stdarg.h>
#include <stddef.h>

/* Appends the formatted text to buf (size bytes, NUL-terminated), preceded by sep when buf is not empty; truncates
 * silently at the end of the buffer. */
void tldr_text_append(char *buf, size_t size, const char *sep, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
void tldr_text_vappend(char *buf, size_t size, const char *sep, const char *fmt, va_list ap);

#endif
