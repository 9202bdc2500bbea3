/* Reading files, strict scalars, building and editing yt_node trees; see yaml_doc.h. */
#include "io/yaml_doc.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/scalar.h"

static const char *kind_of_file(mode_t mode)
{
    if (S_ISFIFO(mode)) return "fifo";
    if (S_ISCHR(mode)) return "character device";
    if (S_ISBLK(mode)) return "block device";
    if (S_ISSOCK(mode)) return "socket";
    if (S_ISDIR(mode)) return "directory";
    return "not a file";
}

/* O_NONBLOCK: opening a fifo must not wait for a writer; fstat then refuses it. */
static tldr_status open_regular(const char *path, const char *what, int *fd_out, tldr_error *err)
{
    struct stat st;
    const int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        const int saved = errno;
        if (stat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s: not a regular file (%s)", path, kind_of_file(st.st_mode));
        return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot open %s: %s", path, what, strerror(saved));
    }
    if (fstat(fd, &st) != 0) {
        const int saved = errno;
        close(fd);
        return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot read %s: %s", path, what, strerror(saved));
    }
    if (!S_ISREG(st.st_mode)) {
        close(fd);
        if (S_ISDIR(st.st_mode))
            return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot read %s: %s", path, what, strerror(EISDIR));
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: not a regular file (%s)", path, kind_of_file(st.st_mode));
    }
    const int flags = fcntl(fd, F_GETFL);
    if (flags >= 0) fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    *fd_out = fd;
    return TLDR_OK;
}

tldr_status tldr_text_file_read(const char *path, const char *what, char **text, size_t *len, tldr_error *err)
{
    *text = NULL;
    *len = 0;
    int fd = -1;
    tldr_status st = open_regular(path, what, &fd, err);
    if (st != TLDR_OK) return st;
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    if (!buf) st = tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory reading the %s", path, what);
    while (st == TLDR_OK) {
        if (n + 1 >= cap) {
            char *bigger = realloc(buf, 2 * cap);
            if (!bigger) {
                st = tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory reading the %s", path, what);
                break;
            }
            buf = bigger;
            cap *= 2;
        }
        const ssize_t got = read(fd, buf + n, cap - 1 - n);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) st = tldr_error_set(err, TLDR_ERR_IO, "%s: cannot read %s: %s", path, what, strerror(errno));
        else if (got == 0) break;
        else n += (size_t)got;
        if (n > TLDR_TEXT_FILE_MAX_BYTES)
            st = tldr_error_set(err, TLDR_ERR_INPUT, "%s:1:1: %s is larger than %u MiB", path, what,
                                TLDR_TEXT_FILE_MAX_BYTES >> 20);
    }
    close(fd);
    if (st != TLDR_OK) {
        free(buf);
        return st;
    }
    buf[n] = '\0';
    *text = buf;
    *len = n;
    return TLDR_OK;
}

static const char *scalar_problem(scalar_result r)
{
    switch (r) {
    case SCALAR_OK: return NULL;
    case SCALAR_NOT_NUMBER: return "not a decimal number";
    case SCALAR_NON_FINITE: return "not finite";
    case SCALAR_OUT_OF_RANGE: return "out of range";
    case SCALAR_LEADING_ZERO: return "a leading zero: write it without";
    case SCALAR_NOT_INTEGER: return "not a whole number";
    }
    return "not a number";
}

static const char *number_node_problem(const yt_node *n)
{
    if (!n) return "missing";
    if (n->kind == YT_MAPPING) return "a mapping";
    if (n->kind == YT_SEQUENCE) return "a list";
    if (yt_is_null(n)) return "empty";
    if (!n->plain) return "quoted: remove the quotes";
    return NULL;
}

const char *yt_read_number(const yt_node *n, double *out)
{
    const char *why = number_node_problem(n);
    return why ? why : scalar_problem(scalar_number(n->text, n->len, out));
}

const char *yt_read_integer(const yt_node *n, long *out)
{
    const char *why = number_node_problem(n);
    return why ? why : scalar_problem(scalar_integer(n->text, n->len, out));
}

yt_node *yt_new_scalar(const char *text, int plain, int line, int col, int origin)
{
    yt_node *n = calloc(1, sizeof *n);
    if (!n) return NULL;
    n->kind = YT_SCALAR;
    n->len = strlen(text);
    n->text = malloc(n->len + 1);
    if (!n->text) {
        free(n);
        return NULL;
    }
    memcpy(n->text, text, n->len + 1);
    n->plain = plain;
    n->line = line;
    n->col = col;
    n->origin = origin;
    return n;
}

yt_node *yt_new_mapping(int line, int col, int origin)
{
    yt_node *n = calloc(1, sizeof *n);
    if (!n) return NULL;
    n->kind = YT_MAPPING;
    n->line = line;
    n->col = col;
    n->origin = origin;
    return n;
}

static int push_item(yt_node *parent, yt_node *item)
{
    if (parent->n == parent->cap) {
        const size_t cap = parent->cap ? 2 * parent->cap : 8;
        yt_node **items = realloc(parent->items, cap * sizeof *items);
        if (!items) return -1;
        parent->items = items;
        parent->cap = cap;
    }
    parent->items[parent->n++] = item;
    return 0;
}

yt_node *yt_copy(const yt_node *n, int origin)
{
    if (!n) return NULL;
    yt_node *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->kind = n->kind;
    c->line = n->line;
    c->col = n->col;
    c->plain = n->plain;
    c->origin = origin >= 0 ? origin : n->origin;
    if (n->text) {
        c->text = malloc(n->len + 1);
        if (!c->text) {
            free(c);
            return NULL;
        }
        memcpy(c->text, n->text, n->len + 1);
        c->len = n->len;
    }
    for (size_t i = 0; i < n->n; i++) {
        yt_node *item = yt_copy(n->items[i], origin);
        if (!item || push_item(c, item) != 0) {
            yt_free(item);
            yt_free(c);
            return NULL;
        }
    }
    return c;
}

static int key_is(const yt_node *key, const char *name, size_t len)
{
    return key->kind == YT_SCALAR && key->plain && key->len == len && memcmp(key->text, name, len) == 0;
}

static yt_node **mapping_slot(yt_node *map, const char *name, size_t len)
{
    if (!map || map->kind != YT_MAPPING) return NULL;
    for (size_t i = 0; i + 1 < map->n; i += 2)
        if (key_is(map->items[i], name, len)) return &map->items[i + 1];
    return NULL;
}

yt_node *yt_mapping_get(const yt_node *map, const char *key)
{
    yt_node **slot = mapping_slot((yt_node *)map, key, strlen(key));
    return slot ? *slot : NULL;
}

static tldr_status nomem(tldr_error *err)
{
    return tldr_error_set(err, TLDR_ERR_NOMEM, "out of memory while editing a YAML tree");
}

/* Appends "name: value" to map; takes value (freed on failure). */
static tldr_status append_pair(yt_node *map, const char *name, size_t len, yt_node *value, int line, int col,
                               tldr_error *err)
{
    char key_text[256];
    if (len >= sizeof key_text) {
        yt_free(value);
        return tldr_error_set(err, TLDR_ERR_INPUT, "key '%.40s...' is longer than %zu characters", name,
                              sizeof key_text - 1);
    }
    memcpy(key_text, name, len);
    key_text[len] = '\0';
    yt_node *key = yt_new_scalar(key_text, 1, line, col, value->origin);
    if (!key || push_item(map, key) != 0) {
        yt_free(key);
        yt_free(value);
        return nomem(err);
    }
    if (push_item(map, value) != 0) {
        map->n--;
        yt_free(key);
        yt_free(value);
        return nomem(err);
    }
    return TLDR_OK;
}

tldr_status yt_set_path(yt_node **root, const char *path, yt_node *value, int line, int col, tldr_error *err)
{
    if (!*root || yt_is_null(*root)) {
        yt_node *map = yt_new_mapping(line, col, value->origin);
        if (!map) {
            yt_free(value);
            return nomem(err);
        }
        yt_free(*root);
        *root = map;
    }
    yt_node *map = *root;
    const char *part = path;
    for (;;) {
        const char *dot = strchr(part, '.');
        const size_t len = dot ? (size_t)(dot - part) : strlen(part);
        if (len == 0) {
            yt_free(value);
            return tldr_error_set(err, TLDR_ERR_INPUT, "'%s' has an empty key (a.b.c, keys separated by single dots)",
                                  path);
        }
        if (map->kind != YT_MAPPING) {
            yt_free(value);
            const char *kind = map->kind == YT_SEQUENCE ? "list" : "value";
            if (part == path)
                return tldr_error_set(err, TLDR_ERR_INPUT, "the top level is a %s, not a mapping of keys", kind);
            return tldr_error_set(err, TLDR_ERR_INPUT, "%.*s is a %s, not a section with keys", (int)(part - 1 - path),
                                  path, kind);
        }
        yt_node **slot = mapping_slot(map, part, len);
        if (!dot) {
            if (!slot) return append_pair(map, part, len, value, line, col, err);
            yt_free(*slot);
            *slot = value;
            return TLDR_OK;
        }
        if (!slot) {
            yt_node *section = yt_new_mapping(line, col, value->origin);
            if (!section) {
                yt_free(value);
                return nomem(err);
            }
            tldr_status st = append_pair(map, part, len, section, line, col, err);
            if (st != TLDR_OK) {
                yt_free(value);
                return st;
            }
            slot = &map->items[map->n - 1];
        } else if (yt_is_null(*slot)) { /* "rods:" with nothing under it: a section to fill */
            yt_node *section = yt_new_mapping(line, col, value->origin);
            if (!section) {
                yt_free(value);
                return nomem(err);
            }
            yt_free(*slot);
            *slot = section;
        }
        map = *slot;
        part = dot + 1;
    }
}
