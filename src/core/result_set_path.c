/* Path rules and directory helpers for result sets; see result_set.h for the rules and why they exist. */
#define _GNU_SOURCE /* d_type in struct dirent */
#include "core/result_set_internal.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

void tldr_result_set_settings_default(tldr_result_set_settings *s)
{
    memset(s, 0, sizeof *s);
    s->exchange = 1;
    s->replace_unmarked = 0;
}

static tldr_status refuse(tldr_error *err, const char *dir, const char *why)
{
    return tldr_error_set(err, TLDR_ERR_INPUT, "output directory %.200s%s: %s", dir, strlen(dir) > 200 ? "..." : "",
                          why);
}

int rs_replaceable(int dirfd, const char *name)
{
    int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return 0;
    struct stat st;
    if (fstatat(fd, TLDR_RESULT_SET_MARKER, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode)) {
        close(fd);
        return 1;
    }
    DIR *d = fdopendir(fd);
    if (!d) {
        close(fd);
        return 0;
    }
    int empty = 1;
    struct dirent *e;
    while (empty && (e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) empty = 0;
    closedir(d);
    return empty;
}

/* Splits out->dir into parent and base; the caller has removed trailing slashes. */
static void split(rs_path *out)
{
    char *slash = strrchr(out->dir, '/');
    const char *base = slash ? slash + 1 : out->dir;
    size_t n = strlen(base);
    if (n > NAME_MAX) n = NAME_MAX; /* cannot happen: components were checked against NAME_MAX first */
    memcpy(out->base, base, n);
    out->base[n] = '\0';
    if (!slash) {
        snprintf(out->parent, sizeof out->parent, ".");
        return;
    }
    size_t plen = (size_t)(slash - out->dir);
    while (plen > 0 && out->dir[plen - 1] == '/') plen--;
    if (plen == 0) {
        snprintf(out->parent, sizeof out->parent, "/");
        return;
    }
    memcpy(out->parent, out->dir, plen);
    out->parent[plen] = '\0';
}

/* Walks the existing prefix of dir: every existing component must be a directory, dir itself (if it exists) a
 * directory that a set may replace, and the deepest existing directory writable. */
static tldr_status walk_prefix(const rs_path *p, const tldr_result_set_settings *s, tldr_error *err)
{
    const char *dir = p->dir;
    size_t len = strlen(dir);
    char prefix[PATH_MAX], deepest[PATH_MAX];
    snprintf(deepest, sizeof deepest, "%s", dir[0] == '/' ? "/" : ".");
    int dir_exists = 1;
    for (size_t i = 1; i <= len; i++) {
        if (i < len && dir[i] != '/') continue;
        if (dir[i - 1] == '/') continue; /* "a//b" */
        memcpy(prefix, dir, i);
        prefix[i] = '\0';
        const int last = i == len;
        struct stat st;
        if ((last ? lstat(prefix, &st) : stat(prefix, &st)) != 0) {
            if (errno == ENOENT) {
                dir_exists = 0;
                break;
            }
            char why[PATH_MAX + 128];
            snprintf(why, sizeof why, "%.200s: %s", prefix, strerror(errno));
            return refuse(err, dir, why);
        }
        if (last && S_ISLNK(st.st_mode))
            return refuse(err, dir, "is a symbolic link; give the directory it points to (the set replaces DIR "
                                    "whole, and would replace the link)");
        if (!S_ISDIR(st.st_mode)) {
            if (last) return refuse(err, dir, "exists and is not a directory");
            char why[PATH_MAX + 64];
            snprintf(why, sizeof why, "%.200s is not a directory", prefix);
            return refuse(err, dir, why);
        }
        memcpy(deepest, prefix, i + 1);
    }
    if (dir_exists) {
        if (!s->replace_unmarked && !rs_replaceable(AT_FDCWD, dir)) {
            char why[256];
            snprintf(why, sizeof why,
                     "exists and holds files that are not a tldropt result set (no %s in it); results replace "
                     "their directory whole, so give a new or empty directory",
                     TLDR_RESULT_SET_MARKER);
            return refuse(err, dir, why);
        }
        snprintf(deepest, sizeof deepest, "%s", p->parent);
    }
    if (access(deepest, W_OK | X_OK) != 0)
        return tldr_error_set(err, TLDR_ERR_IO, "output directory %.200s: cannot create anything in %.200s: %s", dir,
                              deepest, strerror(errno));
    return TLDR_OK;
}

tldr_status rs_path_check(const char *dir, const tldr_result_set_settings *s, rs_path *out, tldr_error *err)
{
    tldr_result_set_settings defaults;
    if (!s) {
        tldr_result_set_settings_default(&defaults);
        s = &defaults;
    }
    if (!dir || !dir[0]) return tldr_error_set(err, TLDR_ERR_INPUT, "output directory: the path is empty");
    size_t len = strlen(dir);
    if (len > PATH_MAX - RS_PATH_ROOM)
        return tldr_error_set(err, TLDR_ERR_INPUT,
                              "output directory %.40s...: the path is %zu characters long; at most %d are accepted",
                              dir, len, PATH_MAX - RS_PATH_ROOM);
    memcpy(out->dir, dir, len + 1);
    while (len > 1 && out->dir[len - 1] == '/') out->dir[--len] = '\0';
    if (strcmp(out->dir, "/") == 0) return refuse(err, dir, "cannot be the root directory");
    for (size_t i = 0, start = 0; i <= len; i++) {
        if (i < len && out->dir[i] != '/') continue;
        if (i - start > NAME_MAX) return refuse(err, dir, "a path component is longer than NAME_MAX (255)");
        start = i + 1;
    }
    split(out);
    if (strcmp(out->base, ".") == 0 || strcmp(out->base, "..") == 0)
        return refuse(err, dir, "must name a directory, not '.' or '..' (results replace their directory whole)");
    if (strlen(out->base) > NAME_MAX - RS_NAME_ROOM)
        return refuse(err, dir, "its last component is longer than 239 characters (room is kept for the temporary "
                                "sibling's suffix)");
    return walk_prefix(out, s, err);
}

tldr_status tldr_result_set_check(const char *dir, const tldr_result_set_settings *s, tldr_error *err)
{
    rs_path p;
    return rs_path_check(dir, s, &p, err);
}

tldr_status tldr_output_dir_check(const char *dir, tldr_error *err) { return tldr_result_set_check(dir, NULL, err); }

/* After a failed mkdir of `failed`: removes what was created above it. */
static void undo_created(char *failed, char *created_top)
{
    char *slash = strrchr(failed, '/');
    if (slash && created_top[0]) {
        *slash = '\0';
        rs_remove_created(failed, created_top);
    }
    created_top[0] = '\0';
}

tldr_status rs_mkdir_parents(const char *path, char *created_top, tldr_error *err)
{
    char buf[PATH_MAX];
    size_t n = strlen(path);
    created_top[0] = '\0';
    if (n == 0 || n >= sizeof buf) return tldr_error_set(err, TLDR_ERR_INPUT, "invalid directory path");
    memcpy(buf, path, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (i < n && buf[i] != '/') continue;
        if (buf[i - 1] == '/') continue;
        char c = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0777) == 0) {
            if (!created_top[0]) memcpy(created_top, buf, i + 1);
        } else if (errno != EEXIST) {
            tldr_status st = tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot create directory: %s", buf,
                                            strerror(errno));
            undo_created(buf, created_top);
            return st;
        } else {
            struct stat st;
            if (stat(buf, &st) != 0 || !S_ISDIR(st.st_mode)) {
                tldr_status rc = tldr_error_set(err, TLDR_ERR_INPUT, "%.300s: not a directory", buf);
                undo_created(buf, created_top);
                return rc;
            }
        }
        buf[i] = c;
    }
    return TLDR_OK;
}

void rs_remove_created(const char *path, const char *created_top)
{
    if (!created_top[0]) return;
    char buf[PATH_MAX];
    snprintf(buf, sizeof buf, "%s", path);
    for (;;) {
        size_t n = strlen(buf);
        while (n > 1 && buf[n - 1] == '/') buf[--n] = '\0';
        /* a directory above created_top was there before: stop there, and at the first one not empty */
        if (n < strlen(created_top) || rmdir(buf) != 0 || strcmp(buf, created_top) == 0) return;
        char *slash = strrchr(buf, '/');
        if (!slash) return;
        *slash = '\0';
    }
}

/* Deeper trees are never written by a set; the limit keeps a hostile tree from exhausting the stack. */
#define RS_MAX_TREE_DEPTH 16

static int remove_tree_depth(int dirfd, const char *name, int depth)
{
    if (depth > RS_MAX_TREE_DEPTH) {
        errno = ELOOP;
        return -1;
    }
    int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return -1;
    DIR *d = fdopendir(fd);
    if (!d) {
        close(fd);
        return -1;
    }
    int rc = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
        int is_dir = e->d_type == DT_DIR;
        if (e->d_type == DT_UNKNOWN) {
            struct stat st;
            is_dir = fstatat(fd, e->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(st.st_mode);
        }
        if ((is_dir ? remove_tree_depth(fd, e->d_name, depth + 1) : unlinkat(fd, e->d_name, 0)) != 0) rc = -1;
    }
    closedir(d);
    if (unlinkat(dirfd, name, AT_REMOVEDIR) != 0) rc = -1;
    return rc;
}

int rs_remove_tree(int dirfd, const char *name) { return remove_tree_depth(dirfd, name, 0); }
