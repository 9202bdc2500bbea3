/* Result sets: write into DIR.tmp-XXXXXX, swap into DIR whole. The guarantees are stated in result_set.h. */
#define _GNU_SOURCE /* renameat2 and RENAME_EXCHANGE (glibc >= 2.28), flock, d_type */
#include "core/result_set.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/result_set_internal.h"

#define TMP_TAG ".tmp-"
#define OLD_TAG ".old-"
#define RS_MAX_STALE 64 /* dead siblings handled per clean-up; more are left for the next one */

typedef struct rs_file {
    FILE *fp;
    char name[NAME_MAX + 1];
} rs_file;

struct tldr_result_set {
    tldr_result_set_settings s;
    rs_path path;
    char tmp_name[NAME_MAX + 1];   /* base.tmp-XXXXXX, in the parent */
    char tmp_path[PATH_MAX + NAME_MAX + 32]; /* parent/tmp_name */
    char created_top[PATH_MAX];    /* the highest parent directory the begin created, "" if none */
    int parent_fd, tmp_fd;         /* tmp_fd holds the flock that marks the set as alive */
    rs_file *open;                 /* files opened and not yet closed */
    size_t nopen, cap;
    int closed;                    /* files closed so far */
    int write_failed;              /* a close reported an error: the set can only be aborted */
};

static void checkpoint(const tldr_result_set *rs, tldr_result_set_point point, int index)
{
    if (rs->s.checkpoint) rs->s.checkpoint(rs->s.checkpoint_ctx, point, index);
}

/* The process umask, read without changing it (umask(2) can only be read by setting it, which would race with
 * other threads creating files). mkdtemp makes 0700 directories; a result set gets what mkdir would give. */
static int read_umask(mode_t *mask)
{
    FILE *f = fopen("/proc/self/status", "re");
    if (!f) return 0;
    char line[256];
    int found = 0;
    unsigned int m = 0;
    while (!found && fgets(line, sizeof line, f)) found = sscanf(line, "Umask: %o", &m) == 1;
    fclose(f);
    if (found) *mask = (mode_t)m;
    return found;
}

/* 1 if name is base + tag + 6 characters (a sibling made by mkdtemp for this DIR). */
static int is_sibling(const char *name, const char *base, const char *tag)
{
    size_t nb = strlen(base), nt = strlen(tag);
    return strncmp(name, base, nb) == 0 && strncmp(name + nb, tag, nt) == 0 && strlen(name + nb + nt) == 6;
}

/* Under the parent's flock: removes DIR.tmp-* whose flock can be taken (their owner died) and DIR.old-* (left by a
 * fallback swap that died between its two renames; every swap runs under the parent's flock, so one seen here is
 * dead). If DIR is missing, the first DIR.old-* is the old set: it is renamed back first. Best effort: a sibling
 * that cannot be removed is left for the next clean-up. */
static void clean_stale(tldr_result_set *rs)
{
    int fd = dup(rs->parent_fd);
    if (fd < 0) return;
    DIR *d = fdopendir(fd);
    if (!d) {
        close(fd);
        return;
    }
    rewinddir(d); /* the descriptor shares its offset with parent_fd, which an earlier clean-up read to the end */
    char (*names)[NAME_MAX + 1] = malloc(RS_MAX_STALE * sizeof *names);
    int is_old[RS_MAX_STALE];
    int n = 0;
    struct dirent *e;
    while (names && n < RS_MAX_STALE && (e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, rs->tmp_name) == 0) continue;
        int tmp = is_sibling(e->d_name, rs->path.base, TMP_TAG), old = is_sibling(e->d_name, rs->path.base, OLD_TAG);
        if (!tmp && !old) continue;
        snprintf(names[n], sizeof names[n], "%s", e->d_name);
        is_old[n++] = old;
    }
    closedir(d);
    struct stat st;
    int dir_missing = fstatat(rs->parent_fd, rs->path.base, &st, AT_SYMLINK_NOFOLLOW) != 0 && errno == ENOENT;
    for (int i = 0; i < n; i++) {
        if (is_old[i]) {
            if (dir_missing && renameat(rs->parent_fd, names[i], rs->parent_fd, rs->path.base) == 0) dir_missing = 0;
            else rs_remove_tree(rs->parent_fd, names[i]);
            continue;
        }
        int sfd = openat(rs->parent_fd, names[i], O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (sfd < 0) continue;
        if (flock(sfd, LOCK_EX | LOCK_NB) == 0) rs_remove_tree(rs->parent_fd, names[i]);
        close(sfd);
    }
    free(names);
}

static void free_set(tldr_result_set *rs)
{
    for (size_t i = 0; i < rs->nopen; i++) fclose(rs->open[i].fp);
    free(rs->open);
    if (rs->tmp_fd >= 0) close(rs->tmp_fd);
    if (rs->parent_fd >= 0) close(rs->parent_fd);
    free(rs);
}

/* Removes the temporary directory and the parents the begin created. */
static void discard(tldr_result_set *rs)
{
    for (size_t i = 0; i < rs->nopen; i++) fclose(rs->open[i].fp);
    rs->nopen = 0;
    if (rs->tmp_name[0]) rs_remove_tree(rs->parent_fd, rs->tmp_name);
    rs_remove_created(rs->path.parent, rs->created_top);
}

static tldr_status make_tmp(tldr_result_set *rs, tldr_error *err)
{
    snprintf(rs->tmp_path, sizeof rs->tmp_path, "%s/%s" TMP_TAG "XXXXXX", rs->path.parent, rs->path.base);
    if (!mkdtemp(rs->tmp_path)) {
        rs->tmp_path[0] = '\0';
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot create its temporary directory: %s", rs->path.dir,
                              strerror(errno));
    }
    snprintf(rs->tmp_name, sizeof rs->tmp_name, "%s", strrchr(rs->tmp_path, '/') + 1);
    rs->tmp_fd = openat(rs->parent_fd, rs->tmp_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (rs->tmp_fd < 0 || flock(rs->tmp_fd, LOCK_EX | LOCK_NB) != 0)
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot open and lock it: %s", rs->tmp_path, strerror(errno));
    mode_t mask;
    if (read_umask(&mask)) fchmod(rs->tmp_fd, 0777 & ~mask);
    return TLDR_OK;
}

tldr_status tldr_result_set_begin_with(tldr_result_set **out, const char *dir, const tldr_result_set_settings *s,
                                       tldr_error *err)
{
    if (!out) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_result_set_begin: NULL handle pointer");
    *out = NULL;
    tldr_result_set *rs = calloc(1, sizeof *rs);
    if (!rs) return tldr_error_set(err, TLDR_ERR_NOMEM, "result set: out of memory");
    rs->parent_fd = rs->tmp_fd = -1;
    if (s) rs->s = *s;
    else tldr_result_set_settings_default(&rs->s);

    tldr_status st = rs_path_check(dir, &rs->s, &rs->path, err);
    if (st == TLDR_OK) st = rs_mkdir_parents(rs->path.parent, rs->created_top, err);
    if (st == TLDR_OK) {
        rs->parent_fd = open(rs->path.parent, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (rs->parent_fd < 0)
            st = tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot open the output directory's parent: %s",
                                rs->path.parent, strerror(errno));
    }
    /* The temporary directory is created and locked under the parent's flock, so that a clean-up (which runs
     * under it too) never sees it unlocked and takes it for a dead one. */
    if (st == TLDR_OK && flock(rs->parent_fd, LOCK_EX) != 0)
        st = tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot lock: %s", rs->path.parent, strerror(errno));
    if (st == TLDR_OK) {
        clean_stale(rs);
        st = make_tmp(rs, err);
        flock(rs->parent_fd, LOCK_UN);
    }
    if (st != TLDR_OK) {
        if (rs->parent_fd >= 0) discard(rs);
        else rs_remove_created(rs->path.parent, rs->created_top);
        free_set(rs);
        return st;
    }
    *out = rs;
    return TLDR_OK;
}

tldr_status tldr_result_set_begin(tldr_result_set **rs, const char *dir, tldr_error *err)
{
    return tldr_result_set_begin_with(rs, dir, NULL, err);
}

const char *tldr_result_set_path(const tldr_result_set *rs) { return rs ? rs->tmp_path : NULL; }

static int valid_name(const char *name)
{
    size_t n = name ? strlen(name) : 0;
    return n > 0 && n <= NAME_MAX && !strchr(name, '/') && strcmp(name, ".") != 0 && strcmp(name, "..") != 0 &&
           strcmp(name, TLDR_RESULT_SET_MARKER) != 0;
}

tldr_status tldr_result_set_open(tldr_result_set *rs, const char *name, FILE **fp, tldr_error *err)
{
    if (fp) *fp = NULL;
    if (!rs || !fp) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_result_set_open: NULL argument");
    if (!valid_name(name))
        return tldr_error_set(err, TLDR_ERR_INVALID, "result set: \"%.100s\" is not a file name for a set (one path "
                                                     "component, not %s)", name ? name : "(null)",
                              TLDR_RESULT_SET_MARKER);
    if (rs->nopen == rs->cap) {
        size_t cap = rs->cap ? 2 * rs->cap : 8;
        rs_file *bigger = realloc(rs->open, cap * sizeof *bigger);
        if (!bigger) return tldr_error_set(err, TLDR_ERR_NOMEM, "result set: out of memory");
        rs->open = bigger;
        rs->cap = cap;
    }
    int fd = openat(rs->tmp_fd, name, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0)
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s/%s: cannot create (in %s): %s", rs->path.dir, name,
                              rs->tmp_name, strerror(errno));
    FILE *f = fdopen(fd, "w");
    if (!f) {
        int saved = errno;
        close(fd);
        unlinkat(rs->tmp_fd, name, 0);
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s/%s: cannot open: %s", rs->path.dir, name, strerror(saved));
    }
    rs->open[rs->nopen].fp = f;
    snprintf(rs->open[rs->nopen].name, sizeof rs->open[rs->nopen].name, "%s", name);
    rs->nopen++;
    *fp = f;
    return TLDR_OK;
}

tldr_status tldr_result_set_close(tldr_result_set *rs, FILE *fp, tldr_error *err)
{
    if (!rs || !fp) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_result_set_close: NULL argument");
    size_t i = 0;
    while (i < rs->nopen && rs->open[i].fp != fp) i++;
    if (i == rs->nopen)
        return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_result_set_close: the file is not open in this set");
    char name[NAME_MAX + 1];
    memcpy(name, rs->open[i].name, sizeof name);
    rs->open[i] = rs->open[--rs->nopen];

    /* ferror catches a write that failed while buffered (its errno may be long gone); fflush, fsync and fclose
     * catch the rest, ENOSPC or EIO at the last moment included. */
    int earlier = ferror(fp), saved = 0;
    errno = 0;
    if (fflush(fp) != 0) saved = errno;
    if (fsync(fileno(fp)) != 0 && !saved) saved = errno;
    if (fclose(fp) != 0 && !saved) saved = errno;
    if (earlier || saved) {
        rs->write_failed = 1;
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s/%s: write failed: %s", rs->path.dir, name,
                              saved ? strerror(saved) : "an earlier write to it failed");
    }
    rs->closed++;
    checkpoint(rs, TLDR_RESULT_SET_FILE_CLOSED, rs->closed);
    return TLDR_OK;
}

static tldr_status write_marker(tldr_result_set *rs, tldr_error *err)
{
    static const char text[] = "This directory is a tldropt result set: the next run into it replaces it whole.\n";
    const size_t len = sizeof text - 1;
    int fd = openat(rs->tmp_fd, TLDR_RESULT_SET_MARKER, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0)
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s/%s: cannot create: %s", rs->path.dir, TLDR_RESULT_SET_MARKER,
                              strerror(errno));
    ssize_t n = write(fd, text, len);
    int saved = n == (ssize_t)len ? 0 : n < 0 ? errno : ENOSPC;
    if (!saved && fsync(fd) != 0) saved = errno;
    if (close(fd) != 0 && !saved) saved = errno;
    if (saved)
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s/%s: write failed: %s", rs->path.dir, TLDR_RESULT_SET_MARKER,
                              strerror(saved));
    return TLDR_OK;
}

/* fsync of every regular file in the temporary directory (writers that saved by path) and of the directory. */
static tldr_status sync_tmp(tldr_result_set *rs, tldr_error *err)
{
    int fd = dup(rs->tmp_fd);
    DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
    if (!d) {
        if (fd >= 0) close(fd);
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot list: %s", rs->tmp_path, strerror(errno));
    }
    rewinddir(d);
    tldr_status st = TLDR_OK;
    struct dirent *e;
    while (st == TLDR_OK && (e = readdir(d)) != NULL) {
        if (e->d_type != DT_REG && e->d_type != DT_UNKNOWN) continue;
        int f = openat(rs->tmp_fd, e->d_name, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
        if (f < 0) continue; /* not a regular file after all (DT_UNKNOWN) or gone */
        if (fsync(f) != 0)
            st = tldr_error_set(err, TLDR_ERR_IO, "%.300s/%s: fsync failed: %s", rs->path.dir, e->d_name,
                                strerror(errno));
        close(f);
    }
    closedir(d);
    if (st == TLDR_OK && fsync(rs->tmp_fd) != 0)
        st = tldr_error_set(err, TLDR_ERR_IO, "%.300s: fsync failed: %s", rs->tmp_path, strerror(errno));
    return st;
}

/* The swap, under the parent's flock. On success old_name names where the old set now is ("" if there was none). */
static tldr_status swap_in(tldr_result_set *rs, char *old_name, size_t old_size, tldr_error *err)
{
    const int pfd = rs->parent_fd;
    const char *base = rs->path.base;
    old_name[0] = '\0';
    struct stat st;
    if (fstatat(pfd, base, &st, AT_SYMLINK_NOFOLLOW) != 0) {
        if (errno != ENOENT)
            return tldr_error_set(err, TLDR_ERR_IO, "%.300s: %s", rs->path.dir, strerror(errno));
        if (renameat(pfd, rs->tmp_name, pfd, base) != 0)
            return tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot rename the new set into place: %s", rs->path.dir,
                                  strerror(errno));
        return TLDR_OK;
    }
    /* checked again under the lock: the DIR seen at begin may have been replaced since */
    if (!S_ISDIR(st.st_mode))
        return tldr_error_set(err, TLDR_ERR_INPUT, "output directory %.300s: exists and is not a directory",
                              rs->path.dir);
    if (!rs->s.replace_unmarked && !rs_replaceable(pfd, base))
        return tldr_error_set(err, TLDR_ERR_INPUT, "output directory %.300s: exists and holds files that are not a "
                                                   "tldropt result set (no %s in it)", rs->path.dir,
                              TLDR_RESULT_SET_MARKER);
    if (rs->s.exchange && renameat2(pfd, rs->tmp_name, pfd, base, RENAME_EXCHANGE) == 0) {
        snprintf(old_name, old_size, "%s", rs->tmp_name);
        return TLDR_OK;
    }
    if (rs->s.exchange && errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP)
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot swap the new set into place: %s", rs->path.dir,
                              strerror(errno));
    /* Two renames: the old set onto an empty mkdtemp directory (a rename may replace an empty directory), then the
     * new set to DIR. */
    char aside[PATH_MAX + NAME_MAX + 32];
    snprintf(aside, sizeof aside, "%s/%s" OLD_TAG "XXXXXX", rs->path.parent, base);
    if (!mkdtemp(aside))
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot create a directory to move the old set to: %s",
                              rs->path.dir, strerror(errno));
    const char *aside_name = strrchr(aside, '/') + 1;
    if (renameat(pfd, base, pfd, aside_name) != 0) {
        int saved = errno;
        unlinkat(pfd, aside_name, AT_REMOVEDIR);
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot move the old set aside: %s", rs->path.dir,
                              strerror(saved));
    }
    checkpoint(rs, TLDR_RESULT_SET_OLD_ASIDE, 0);
    if (renameat(pfd, rs->tmp_name, pfd, base) != 0) {
        int saved = errno;
        renameat(pfd, aside_name, pfd, base);
        return tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot rename the new set into place: %s", rs->path.dir,
                              strerror(saved));
    }
    snprintf(old_name, old_size, "%s", aside_name);
    return TLDR_OK;
}

/* Puts the old set back after a swap whose parent fsync failed, so that a failed commit leaves DIR as it was. */
static void unswap(tldr_result_set *rs, const char *old_name)
{
    const int pfd = rs->parent_fd;
    if (!old_name[0]) {
        renameat(pfd, rs->path.base, pfd, rs->tmp_name);
    } else if (strcmp(old_name, rs->tmp_name) == 0) {
        renameat2(pfd, rs->tmp_name, pfd, rs->path.base, RENAME_EXCHANGE);
    } else {
        renameat(pfd, rs->path.base, pfd, rs->tmp_name);
        renameat(pfd, old_name, pfd, rs->path.base);
    }
}

tldr_status tldr_result_set_commit(tldr_result_set **handle, tldr_error *err)
{
    if (!handle || !*handle) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_result_set_commit: no set");
    tldr_result_set *rs = *handle;
    *handle = NULL;
    tldr_status st = TLDR_OK;
    if (rs->nopen)
        st = tldr_error_set(err, TLDR_ERR_INVALID, "%.300s: %zu file(s) of the set still open at commit (%s, ...)",
                            rs->path.dir, rs->nopen, rs->open[0].name);
    else if (rs->write_failed)
        st = tldr_error_set(err, TLDR_ERR_IO, "%.300s: a file of the set failed to write; nothing committed",
                            rs->path.dir);
    if (st == TLDR_OK) st = write_marker(rs, err);
    if (st == TLDR_OK) st = sync_tmp(rs, err);
    if (st == TLDR_OK && flock(rs->parent_fd, LOCK_EX) != 0)
        st = tldr_error_set(err, TLDR_ERR_IO, "%.300s: cannot lock: %s", rs->path.parent, strerror(errno));
    if (st != TLDR_OK) {
        discard(rs);
        free_set(rs);
        return st;
    }
    char old_name[NAME_MAX + 1];
    st = swap_in(rs, old_name, sizeof old_name, err);
    if (st == TLDR_OK && fsync(rs->parent_fd) != 0) {
        st = tldr_error_set(err, TLDR_ERR_IO, "%.300s: fsync failed: %s", rs->path.parent, strerror(errno));
        unswap(rs, old_name);
    }
    if (st != TLDR_OK) {
        discard(rs);
        flock(rs->parent_fd, LOCK_UN);
        free_set(rs);
        return st;
    }
    checkpoint(rs, TLDR_RESULT_SET_SWAPPED, 0);
    if (old_name[0]) rs_remove_tree(rs->parent_fd, old_name);
    rs->tmp_name[0] = '\0'; /* the new set is DIR now; nothing of it is temporary */
    clean_stale(rs);
    flock(rs->parent_fd, LOCK_UN);
    free_set(rs);
    return TLDR_OK;
}

void tldr_result_set_abort(tldr_result_set **handle)
{
    if (!handle || !*handle) return;
    tldr_result_set *rs = *handle;
    *handle = NULL;
    discard(rs);
    free_set(rs);
}
