/* Helpers of the sweep tests: scratch folders, small files, sweep.csv rows. Header-only, one copy per test. */
#ifndef TLDR_TESTS_SWEEP_UTIL_H
#define TLDR_TESTS_SWEEP_UTIL_H

#define _XOPEN_SOURCE 700 /* nftw */
#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static inline int su_remove_one(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)flag;
    (void)ftw;
    return remove(path);
}

static inline void su_rm_rf(const char *dir) { nftw(dir, su_remove_one, 16, FTW_DEPTH | FTW_PHYS); }

/* A fresh folder under $TMPDIR (or /tmp); path gets its name. */
static inline int su_scratch(char *path, size_t n, const char *tag)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(path, n, "%s/tldr-%s-XXXXXX", tmp && tmp[0] ? tmp : "/tmp", tag);
    return mkdtemp(path) ? 0 : -1;
}

static inline int su_write(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    fputs(text, f);
    return fclose(f);
}

/* The whole file (freed by the caller), NULL when it cannot be read. */
static inline char *su_read(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    for (size_t got; buf && (got = fread(buf + n, 1, cap - 1 - n, f)) > 0;) {
        n += got;
        if (n + 1 == cap) {
            char *b = realloc(buf, 2 * cap);
            if (!b) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = b;
            cap *= 2;
        }
    }
    fclose(f);
    if (buf) buf[n] = '\0';
    return buf;
}

static inline int su_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* Field `col` (0-based) of a CSV line without quoted commas, into out; 0 when the line has fewer fields. */
static inline int su_csv_field(const char *line, int col, char *out, size_t n)
{
    for (int c = 0; c < col; c++) {
        line = strchr(line, ',');
        if (!line) return 0;
        line++;
    }
    size_t len = strcspn(line, ",\n");
    if (len >= n) len = n - 1;
    memcpy(out, line, len);
    out[len] = '\0';
    return 1;
}

/* The text with the last field of every line removed (sweep.csv without its CPU seconds). */
static inline char *su_without_last_column(const char *text)
{
    char *out = malloc(strlen(text) + 1);
    if (!out) return NULL;
    size_t o = 0;
    for (const char *line = text; *line;) {
        const char *end = strchr(line, '\n');
        if (!end) end = line + strlen(line);
        const char *comma = end;
        while (comma > line && *comma != ',') comma--;
        memcpy(out + o, line, (size_t)(comma - line));
        o += (size_t)(comma - line);
        out[o++] = '\n';
        line = *end ? end + 1 : end;
    }
    out[o] = '\0';
    return out;
}

#endif
