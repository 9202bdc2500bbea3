/* DIR/points/: the plan and every point's folder with its problem file (docs/sweeps.md, "Folder"). A rerun into the
 * same DIR must find the same sweep there; what differs is rewritten only where no point has results yet. */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "core/atomic_file.h"
#include "sweep/plan.h"
#include "sweep/point_state.h"
#include "sweep/sweep_internal.h"

static int file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* 1 when some point folder under DIR/points has a result set or a recorded outcome. */
static int any_results(const char *points_dir)
{
    DIR *d = opendir(points_dir);
    if (!d) return 0;
    int found = 0;
    for (struct dirent *e; !found && (e = readdir(d));) {
        if (e->d_name[0] == '.') continue;
        char p[4400], o[4500];
        if (snprintf(p, sizeof p, "%s/%s", points_dir, e->d_name) >= (int)sizeof p) continue;
        snprintf(o, sizeof o, "%s/outcome.json", p);
        found = pt_has_result(p) || file_exists(o);
    }
    closedir(d);
    return found;
}

/* DIR itself: absent, empty, or a sweep's folder (with points/plan.json); any other folder (a home directory given
 * as -o by mistake) is refused before anything is written into it. */
static tldr_status check_dir(const char *dir, const char *plan_path, tldr_error *err)
{
    struct stat st;
    if (stat(dir, &st) != 0) return errno == ENOENT ? TLDR_OK : tldr_error_set(err, TLDR_ERR_IO, "%s: %s", dir,
                                                                                strerror(errno));
    if (!S_ISDIR(st.st_mode)) return tldr_error_set(err, TLDR_ERR_INPUT, "%s exists and is not a folder", dir);
    if (file_exists(plan_path)) return TLDR_OK;
    DIR *d = opendir(dir);
    if (!d) return tldr_error_set(err, TLDR_ERR_IO, "%s: %s", dir, strerror(errno));
    int empty = 1;
    for (struct dirent *e; empty && (e = readdir(d));)
        empty = strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0 || strcmp(e->d_name, "points") == 0;
    closedir(d);
    if (!empty)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s is a folder with other files and no sweep in it "
                              "(points/plan.json); give an empty or new folder with -o", dir);
    return TLDR_OK;
}

/* Writes text to path unless the same text is there; a different text is refused when `locked` (results exist). */
static tldr_status write_or_compare(const char *path, const char *text, size_t len, int locked, const char *what,
                                    tldr_error *err)
{
    char *old = NULL;
    int missing = 0;
    tldr_status st = sweep_read_small(path, &old, &missing, err);
    if (st != TLDR_OK) return st;
    const int same = !missing && strlen(old) == len && memcmp(old, text, len) == 0;
    free(old);
    if (same) return TLDR_OK;
    if (!missing && locked)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s differs from what the sweep file makes now, and %s has results "
                              "(the sweep or its base problem changed since): give another -o, or remove the folder "
                              "to start again", path, what);
    return sweep_write_atomic(path, text, len, err);
}

tldr_status tldr_sweep_prepare(const tldr_sweep *sw, const char *dir, int shard_index, int shard_count,
                               tldr_error *err)
{
    if (!sw || !dir) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_sweep_prepare: NULL argument");
    if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
        return tldr_error_set(err, TLDR_ERR_INVALID, "sweep: shard %d/%d", shard_index, shard_count);
    char points[4200], path[4400];
    tldr_status st = sweep_path(points, sizeof points, err, "%s/points", dir);
    if (st == TLDR_OK) st = sweep_path(path, sizeof path, err, "%s/plan.json", points);
    if (st == TLDR_OK) st = check_dir(dir, path, err);
    if (st == TLDR_OK) st = tldr_mkdir_p(points, err);
    char *text = NULL;
    size_t len = 0;
    if (st == TLDR_OK) st = sweep_plan_text(sw, &text, &len, err);
    if (st == TLDR_OK) st = write_or_compare(path, text, len, any_results(points), "the sweep", err);
    free(text);
    for (int p = shard_index; p < sw->npoints && st == TLDR_OK; p += shard_count) {
        char pdir[4400];
        st = sweep_path(pdir, sizeof pdir, err, "%s/%s", points, tldr_sweep_point_id(sw, p));
        if (st == TLDR_OK && mkdir(pdir, 0777) != 0 && errno != EEXIST)
            st = tldr_error_set(err, TLDR_ERR_IO, "%s: cannot create: %s", pdir, strerror(errno));
        if (st == TLDR_OK) st = sweep_path(path, sizeof path, err, "%s/problem.yaml", pdir);
        text = NULL;
        if (st == TLDR_OK) st = tldr_sweep_point_text(sw, p, &text, err);
        if (st == TLDR_OK) {
            char o[4500];
            snprintf(o, sizeof o, "%s/outcome.json", pdir);
            const int locked = pt_has_result(pdir) || file_exists(o);
            char what[64];
            snprintf(what, sizeof what, "point %s", tldr_sweep_point_id(sw, p));
            st = write_or_compare(path, text, strlen(text), locked, what, err);
        }
        free(text);
    }
    return st;
}
