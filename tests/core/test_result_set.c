/* Result sets (src/core/result_set.h): after every failure, kill and race below, DIR is exactly the old set or
 * exactly the new one, and no temporary directory is left once a later begin/commit has run.
 * Covers: a full tmpfs at each file in turn (ENOSPC at close), a directory or symlink planted in the way of each
 * file, SIGKILL between the writes and between the renames (both swap methods), two concurrent writers and a
 * reader, stale files of an earlier set, path checks before anything is created, API misuse. */
#define _GNU_SOURCE /* unshare, CLONE_NEWNS, mount */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <sched.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/result_set.h"
#include "rs_fixture.h"
#include "tap.h"

#define DESC 4096

static char g_root[512];

static int exists(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
}

/* DIR equals the committed spec exactly, and no temporary sibling is left. */
static int is_set(const char *parent, const char *base, const rs_spec *spec, const char *what)
{
    char dir[1024], got[DESC], want[DESC];
    snprintf(dir, sizeof dir, "%s/%s", parent, base);
    rs_describe(dir, got, sizeof got);
    rs_expected(spec, want, sizeof want);
    int left = rs_siblings(parent, base);
    int ok = tap_ok(strcmp(got, want) == 0 && left == 0, "%s", what);
    if (!ok) tap_diag("got  %s (%d temporary siblings)\n# want %s", got, left, want);
    return ok;
}

static void basics(void)
{
    char parent[1024], dir[1100];
    snprintf(parent, sizeof parent, "%s/basic/a/b", g_root);
    snprintf(dir, sizeof dir, "%s/out", parent);
    tldr_error err = {0};
    rs_spec one = {"r", "first", 3, -1}, two = {"s", "second", 2, -1};
    tap_ok(rs_write(dir, &one, NULL, &err) == TLDR_OK, "a set is committed into a new DIR with new parents");
    is_set(parent, "out", &one, "DIR holds exactly the first set and its marker");
    struct stat st;
    stat(dir, &st);
    mode_t mask = umask(0);
    umask(mask);
    tap_ok((st.st_mode & 0777) == (0777 & ~mask), "DIR gets mkdir's mode 0777 & ~umask, not mkdtemp's 0700 (mode %o)",
           (unsigned)(st.st_mode & 0777));

    tap_ok(rs_write(dir, &two, NULL, &err) == TLDR_OK, "a second set replaces the first");
    is_set(parent, "out", &two, "no file of the first set survives (the stale-plot case): DIR is the second set");

    /* abort: DIR untouched, the temporary directory gone, parents created by the begin removed */
    tldr_result_set *rs;
    tap_ok(tldr_result_set_begin(&rs, dir, &err) == TLDR_OK, "begin");
    char tmp[1200];
    snprintf(tmp, sizeof tmp, "%s", tldr_result_set_path(rs));
    tap_ok(strncmp(tmp, dir, strlen(dir)) == 0 && strstr(tmp, ".tmp-") && exists(tmp),
           "the temporary directory is DIR.tmp-XXXXXX (%s)", tmp + strlen(parent) + 1);
    FILE *f;
    tldr_result_set_open(rs, "x.txt", &f, &err);
    fputs("x\n", f);
    tldr_result_set_abort(&rs);
    tap_ok(rs == NULL && !exists(tmp), "abort (with a file still open) removes the temporary directory");
    is_set(parent, "out", &two, "after abort DIR is the second set");

    char deep[1100], top[1024];
    snprintf(top, sizeof top, "%s/basic/new1", g_root);
    snprintf(deep, sizeof deep, "%s/new2/new3/out", top);
    tap_ok(tldr_result_set_begin(&rs, deep, &err) == TLDR_OK, "begin into three missing parents");
    tldr_result_set_abort(&rs);
    tap_ok(!exists(top), "abort removes the parents the begin created");

    /* a writer that saves by path (the SVG writer) is part of the set and is fsync'ed by the commit */
    tap_ok(tldr_result_set_begin(&rs, dir, &err) == TLDR_OK, "begin for a by-path writer");
    char path[1200];
    snprintf(path, sizeof path, "%s/plot.svg", tldr_result_set_path(rs));
    f = fopen(path, "w");
    fputs("<svg/>\n", f);
    fclose(f);
    tap_ok(tldr_result_set_commit(&rs, &err) == TLDR_OK && rs == NULL, "commit");
    char got[DESC];
    snprintf(path, sizeof path, "%s", dir);
    rs_describe(path, got, sizeof got);
    tap_ok(strcmp(got, TLDR_RESULT_SET_MARKER "=<marker>|plot.svg=<svg/>") == 0, "DIR = the by-path file (%s)", got);
}

static void misuse(void)
{
    char dir[1024];
    snprintf(dir, sizeof dir, "%s/misuse/out", g_root);
    tldr_error err = {0};
    tldr_result_set *rs;
    FILE *f, *other = tmpfile();
    tap_ok(tldr_result_set_begin(&rs, dir, &err) == TLDR_OK, "begin");
    tldr_status st = tldr_result_set_open(rs, "a/b", &f, &err);
    tap_ok(st == TLDR_ERR_INVALID, "a name with '/' is refused: %s", err.msg);
    tap_ok(tldr_result_set_open(rs, TLDR_RESULT_SET_MARKER, &f, &err) == TLDR_ERR_INVALID, "the marker's name is refused");
    tap_ok(tldr_result_set_open(rs, "..", &f, &err) == TLDR_ERR_INVALID, "'..' is refused");
    tap_ok(tldr_result_set_close(rs, other, &err) == TLDR_ERR_INVALID, "closing a file of no set is refused");
    tap_ok(tldr_result_set_open(rs, "a.txt", &f, &err) == TLDR_OK, "open a.txt");
    FILE *g;
    st = tldr_result_set_open(rs, "a.txt", &g, &err);
    tap_ok(st == TLDR_ERR_IO && strstr(err.msg, "File exists"), "a second a.txt is refused (O_EXCL): %s", err.msg);
    char tmp[1024];
    snprintf(tmp, sizeof tmp, "%s", tldr_result_set_path(rs));
    st = tldr_result_set_commit(&rs, &err);
    tap_ok(st == TLDR_ERR_INVALID && strstr(err.msg, "still open") && rs == NULL, "commit with a file open fails: %s",
           err.msg);
    tap_ok(!exists(tmp) && !exists(dir), "... and removes the temporary directory; DIR never appears");
    fclose(other);
}

static void paths(void)
{
    tldr_error err = {0};
    tldr_result_set *rs = (tldr_result_set *)&err;
    tldr_status st = tldr_result_set_begin(&rs, "", &err);
    tap_ok(st == TLDR_ERR_INPUT && rs == NULL, "empty path refused: %s", err.msg);
    st = tldr_output_dir_check(".", &err);
    tap_ok(st == TLDR_ERR_INPUT, "'.' refused: %s", err.msg);
    st = tldr_output_dir_check("/", &err);
    tap_ok(st == TLDR_ERR_INPUT, "'/' refused: %s", err.msg);

    /* a path exactly at the limit works (and abort removes what it created); one character more creates nothing */
    char top[1024], path[PATH_MAX + 8];
    snprintf(top, sizeof top, "%s/long", g_root);
    size_t limit = PATH_MAX - 64;
    int n = snprintf(path, sizeof path, "%s", top);
    while ((size_t)n < limit) {
        size_t room = limit - (size_t)n - 1;
        size_t comp = room > 200 ? 200 : room;
        if (room > 200 && room - 200 < 2) comp = room - 2; /* leave room for a last component of >= 1 char */
        path[n++] = '/';
        memset(path + n, 'd', comp);
        n += (int)comp;
        path[n] = '\0';
    }
    tap_ok(strlen(path) == limit, "a path of exactly %zu characters", limit);
    st = tldr_result_set_begin(&rs, path, &err);
    tap_ok(st == TLDR_OK, "is accepted (%s)", st == TLDR_OK ? "begin ok" : err.msg);
    tldr_result_set_abort(&rs);
    tap_ok(!exists(top), "abort removes its %zu-character chain of parents", limit);
    strcat(path, "e");
    st = tldr_result_set_begin(&rs, path, &err);
    tap_ok(st == TLDR_ERR_INPUT && strstr(err.msg, "characters long; at most 4032") != NULL,
           "%zu characters are refused: %s", limit + 1, err.msg);
    tap_ok(!exists(top), "and nothing was created");
    tap_ok(tldr_output_dir_check(path, &err) == TLDR_ERR_INPUT, "tldr_output_dir_check refuses it too");

    char file[1024], under[1100];
    snprintf(file, sizeof file, "%s/paths-file", g_root);
    FILE *f = fopen(file, "w");
    fclose(f);
    snprintf(under, sizeof under, "%s/sub/out", file);
    st = tldr_result_set_begin(&rs, under, &err);
    tap_ok(st == TLDR_ERR_INPUT && strstr(err.msg, "paths-file is not a directory"),
           "a prefix that is a file is refused (...%s)", err.msg + strlen(err.msg) - 30);
    tap_ok(tldr_result_set_begin(&rs, file, &err) == TLDR_ERR_INPUT && strstr(err.msg, "exists and is not a directory"),
           "DIR that is a file is refused");

    char name[400];
    memset(name, 'n', 300);
    name[300] = '\0';
    snprintf(under, sizeof under, "%s/%s", g_root, name);
    tap_ok(tldr_output_dir_check(under, &err) == TLDR_ERR_INPUT && strstr(err.msg, "NAME_MAX"),
           "a component longer than NAME_MAX is refused");

    /* only a set replaces a set */
    char mine[1024], keep[1100];
    snprintf(mine, sizeof mine, "%s/my-documents", g_root);
    mkdir(mine, 0777);
    snprintf(keep, sizeof keep, "%s/thesis.tex", mine);
    f = fopen(keep, "w");
    fputs("precious\n", f);
    fclose(f);
    st = tldr_result_set_begin(&rs, mine, &err);
    tap_ok(st == TLDR_ERR_INPUT && strstr(err.msg, "not a tldropt result set"),
           "a directory of other files is not replaced: ...%s", strstr(err.msg, ": exists"));
    tap_ok(exists(keep) && rs_siblings(g_root, "my-documents") == 0, "... and nothing was created beside it");
    tldr_result_set_settings s;
    tldr_result_set_settings_default(&s);
    s.replace_unmarked = 1;
    rs_spec spec = {"m", "mine", 1, -1};
    tap_ok(rs_write(mine, &spec, &s, &err) == TLDR_OK && !exists(keep), "replace_unmarked = 1 replaces it");
    char empty[1024];
    snprintf(empty, sizeof empty, "%s/empty", g_root);
    mkdir(empty, 0777);
    tap_ok(rs_write(empty, &spec, NULL, &err) == TLDR_OK, "an empty directory is replaced");
    is_set(g_root, "empty", &spec, "it holds the set");

    char link[1024];
    snprintf(link, sizeof link, "%s/link-to-empty", g_root);
    symlink(empty, link);
    tap_ok(tldr_result_set_begin(&rs, link, &err) == TLDR_ERR_INPUT && strstr(err.msg, "symbolic link"),
           "DIR that is a symlink is refused");
}

/* A directory in the way of each output file in turn: in the old DIR (irrelevant now: DIR is replaced whole) and
 * in the temporary directory (the open fails, the set is aborted, DIR stays the old set). */
static void planted(void)
{
    char parent[1024], dir[1100];
    snprintf(parent, sizeof parent, "%s/planted", g_root);
    snprintf(dir, sizeof dir, "%s/out", parent);
    rs_spec old = {"f", "old", 3, -1}, new = {"f", "new", 3, -1};
    tldr_error err = {0};
    for (int k = 0; k < 3; k++) {
        rs_write(dir, &old, NULL, &err);
        char in_old[1200];
        snprintf(in_old, sizeof in_old, "%s/f%d.txt", dir, k);
        unlink(in_old);
        mkdir(in_old, 0777);
        strcat(in_old, "/inside");
        FILE *f = fopen(in_old, "w");
        fclose(f);
        tap_ok(rs_write(dir, &new, NULL, &err) == TLDR_OK, "directory f%d.txt/ in the old DIR: commit succeeds", k);
        is_set(parent, "out", &new, "DIR is exactly the new set");
    }
    for (int k = 0; k < 3; k++) {
        rs_write(dir, &old, NULL, &err);
        tldr_result_set *rs;
        tldr_result_set_begin(&rs, dir, &err);
        tldr_status st = TLDR_OK;
        for (int i = 0; i < 3 && st == TLDR_OK; i++) {
            char name[32], way[1200];
            snprintf(name, sizeof name, "f%d.txt", i);
            if (i == k) {
                snprintf(way, sizeof way, "%s/%s", tldr_result_set_path(rs), name);
                mkdir(way, 0777);
            }
            FILE *f;
            st = tldr_result_set_open(rs, name, &f, &err);
            if (st == TLDR_OK) {
                fprintf(f, "new %d\n", i);
                st = tldr_result_set_close(rs, f, &err);
            }
        }
        tldr_result_set_abort(&rs);
        tap_ok(st == TLDR_ERR_IO && strstr(err.msg, "File exists"), "directory planted at f%d.txt in the temporary "
                                                                    "directory: open fails: %s", k, strstr(err.msg, "f"));
        is_set(parent, "out", &old, "after abort DIR is exactly the old set");
    }
    /* a symlink planted at a file name is not followed: its target is untouched */
    char victim[1024];
    snprintf(victim, sizeof victim, "%s/victim.txt", g_root);
    FILE *v = fopen(victim, "w");
    fputs("untouched\n", v);
    fclose(v);
    for (int k = 0; k < 3; k++) {
        tldr_result_set *rs;
        tldr_result_set_begin(&rs, dir, &err);
        char way[1200], name[32];
        snprintf(name, sizeof name, "f%d.txt", k);
        snprintf(way, sizeof way, "%s/%s", tldr_result_set_path(rs), name);
        symlink(victim, way);
        FILE *f;
        tldr_status st = tldr_result_set_open(rs, name, &f, &err);
        tldr_result_set_abort(&rs);
        char got[64] = "";
        v = fopen(victim, "r");
        if (!fgets(got, sizeof got, v)) got[0] = '\0';
        fclose(v);
        tap_ok(st == TLDR_ERR_IO && strcmp(got, "untouched\n") == 0 && exists(victim),
               "symlink planted at %s: refused, its target untouched", name);
    }
    is_set(parent, "out", &old, "DIR is still the old set");
}

static void kills(void)
{
    char parent[1024], dir[1100];
    snprintf(parent, sizeof parent, "%s/killed", g_root);
    snprintf(dir, sizeof dir, "%s/out", parent);
    rs_spec old = {"f", "old", 3, -1}, new = {"f", "new", 4, -1}, next = {"g", "next", 2, -1};
    tldr_error err = {0};
    tldr_result_set_settings fallback;
    tldr_result_set_settings_default(&fallback);
    fallback.exchange = 0;
    for (int k = 1; k <= 4; k++) {
        rs_write(dir, &old, NULL, &err);
        int died = rs_write_killed(dir, &new, NULL, TLDR_RESULT_SET_FILE_CLOSED, k);
        char got[DESC], want[DESC];
        rs_describe(dir, got, sizeof got);
        rs_expected(&old, want, sizeof want);
        tap_ok(died && strcmp(got, want) == 0 && rs_siblings(parent, "out") == 1,
               "SIGKILL after file %d of 4: DIR is exactly the old set, one dead temporary left", k);
        tap_ok(rs_write(dir, &next, NULL, &err) == TLDR_OK, "the next set commits");
        is_set(parent, "out", &next, "and the dead temporary directory is gone");
    }
    /* between the renames: RENAME_EXCHANGE is one step, so DIR is the new set the moment it is swapped */
    rs_write(dir, &old, NULL, &err);
    int died = rs_write_killed(dir, &new, NULL, TLDR_RESULT_SET_SWAPPED, 0);
    char got[DESC], want[DESC];
    rs_describe(dir, got, sizeof got);
    rs_expected(&new, want, sizeof want);
    tap_ok(died && strcmp(got, want) == 0, "SIGKILL after the exchange: DIR is exactly the new set");
    tldr_result_set *rs;
    tap_ok(tldr_result_set_begin(&rs, dir, &err) == TLDR_OK && rs_siblings(parent, "out") == 1,
           "a later begin removes the old set left at the dead temporary name (only its own is left)");
    tldr_result_set_abort(&rs);
    is_set(parent, "out", &new, "after that abort DIR is still the new set, nothing left beside it");

    /* the two-rename fallback: killed between them, DIR is absent until the next begin puts the old set back */
    rs_write(dir, &old, NULL, &err);
    died = rs_write_killed(dir, &new, &fallback, TLDR_RESULT_SET_OLD_ASIDE, 0);
    rs_describe(dir, got, sizeof got);
    tap_ok(died && strcmp(got, "<absent>") == 0 && rs_siblings(parent, "out") == 2,
           "fallback, SIGKILL between the renames: DIR absent, old set aside, new set in its dead temporary");
    tap_ok(tldr_result_set_begin(&rs, dir, &err) == TLDR_OK, "a later begin");
    tldr_result_set_abort(&rs);
    is_set(parent, "out", &old, "restores the old set exactly and removes the dead temporary");
    died = rs_write_killed(dir, &new, &fallback, TLDR_RESULT_SET_SWAPPED, 0);
    rs_describe(dir, got, sizeof got);
    tap_ok(died && strcmp(got, want) == 0, "fallback, SIGKILL after the second rename: DIR is exactly the new set");
    tap_ok(rs_write(dir, &next, &fallback, &err) == TLDR_OK, "the fallback commits over it");
    is_set(parent, "out", &next, "DIR is the next set, the old one aside removed");
}

/* Two writers committing into one DIR, and a reader that checks every snapshot it takes of DIR. */
enum { ROUNDS = 12 };

static void nap(void *ctx, tldr_result_set_point point, int index)
{
    (void)ctx, (void)point, (void)index;
    struct timespec ts = {0, 1000000};
    nanosleep(&ts, NULL);
}

static pid_t writer(const char *dir, const char *prefix, int nfiles)
{
    fflush(stdout);
    pid_t pid = fork();
    if (pid != 0) return pid;
    tldr_result_set_settings s;
    tldr_result_set_settings_default(&s);
    s.checkpoint = nap;
    for (int r = 0; r < ROUNDS; r++) {
        char tag[32];
        snprintf(tag, sizeof tag, "%s-round%d", prefix, r);
        rs_spec spec = {prefix, tag, nfiles, -1};
        tldr_error err = {0};
        if (rs_write(dir, &spec, &s, &err) != TLDR_OK) _exit(1);
    }
    _exit(0);
}

/* A snapshot is whole when its files are exactly <p>0..<p>(n-1) of one writer's round, with the marker. */
static int whole(const char *desc)
{
    static const struct { const char *prefix; int n; } sets[2] = {{"a", 5}, {"b", 3}};
    for (int w = 0; w < 2; w++) {
        for (int r = 0; r < ROUNDS; r++) {
            char tag[32], want[DESC];
            snprintf(tag, sizeof tag, "%s-round%d", sets[w].prefix, r);
            rs_spec spec = {sets[w].prefix, tag, sets[w].n, -1};
            rs_expected(&spec, want, sizeof want);
            if (strcmp(desc, want) == 0) return 1;
        }
    }
    return 0;
}

static void concurrent(void)
{
    char parent[1024], dir[1100];
    snprintf(parent, sizeof parent, "%s/race", g_root);
    snprintf(dir, sizeof dir, "%s/out", parent);
    int stop[2], result[2];
    if (pipe(stop) || pipe(result)) return;
    fflush(stdout);
    pid_t reader = fork();
    if (reader == 0) {
        close(stop[1]);
        fcntl(stop[0], F_SETFL, O_NONBLOCK);
        int counts[3] = {0, 0, 0}; /* whole, torn, skipped (DIR replaced while it was read) */
        char c;
        while (read(stop[0], &c, 1) != 0) {
            struct stat before, after;
            if (stat(dir, &before) != 0) continue;
            char desc[DESC];
            rs_describe(dir, desc, sizeof desc);
            if (stat(dir, &after) != 0 || after.st_ino != before.st_ino) counts[2]++;
            else counts[whole(desc) ? 0 : 1]++;
            if (counts[1] == 1 && !whole(desc)) fprintf(stderr, "torn snapshot: %s\n", desc);
        }
        if (write(result[1], counts, sizeof counts) != (ssize_t)sizeof counts) _exit(2);
        _exit(0);
    }
    close(stop[0]);
    pid_t a = writer(dir, "a", 5), b = writer(dir, "b", 3);
    int sa = -1, sb = -1;
    waitpid(a, &sa, 0);
    waitpid(b, &sb, 0);
    close(stop[1]);
    int counts[3] = {0, 0, 0};
    if (read(result[0], counts, sizeof counts) != (ssize_t)sizeof counts) counts[1] = -1;
    waitpid(reader, NULL, 0);
    tap_ok(WIFEXITED(sa) && WEXITSTATUS(sa) == 0 && WIFEXITED(sb) && WEXITSTATUS(sb) == 0,
           "two writers commit %d sets each into one DIR, all succeed", ROUNDS);
    tap_ok(counts[1] == 0 && counts[0] > 0, "a reader saw only whole sets: %d whole, %d torn (%d reads skipped: DIR "
                                            "was replaced during the read)", counts[0], counts[1], counts[2]);
    char got[DESC];
    rs_describe(dir, got, sizeof got);
    char wa[DESC], wb[DESC];
    rs_spec la = {"a", "a-round11", 5, -1}, lb = {"b", "b-round11", 3, -1};
    rs_expected(&la, wa, sizeof wa);
    rs_expected(&lb, wb, sizeof wb);
    if (!tap_ok((strcmp(got, wa) == 0 || strcmp(got, wb) == 0) && rs_siblings(parent, "out") == 0,
                "the final DIR equals one writer's last solo set, no temporaries left"))
        tap_diag("got %s", got);
}

/* A full file system at each file in turn (and at the marker): ENOSPC, caught at close, leaves the old set. */
static void full_disk(void)
{
    char mnt[1024], dir[1100];
    snprintf(mnt, sizeof mnt, "%s/tmpfs", g_root);
    snprintf(dir, sizeof dir, "%s/out", mnt);
    mkdir(mnt, 0777);
    const char *why = NULL;
    char buf[256];
    if (unshare(CLONE_NEWNS) != 0) why = "unshare(CLONE_NEWNS)";
    else if (mount("none", "/", NULL, MS_REC | MS_PRIVATE, NULL) != 0) why = "making / private";
    else if (mount("tldr-test", mnt, "tmpfs", 0, "size=16k") != 0) why = "mount -t tmpfs -o size=16k";
    if (why) {
        snprintf(buf, sizeof buf, "%s: %s", why, strerror(errno));
        printf("ok %d - # SKIP full tmpfs tests: %s (needs root or CAP_SYS_ADMIN)\n", ++tap_g_state.count, buf);
        return;
    }
    tldr_error err = {0};
    rs_spec old = {"o", "old", 1, -1}; /* 2 of the 4 pages: the file and the marker */
    tap_ok(rs_write(dir, &old, NULL, &err) == TLDR_OK, "old set committed on a 16 KiB tmpfs");
    struct statvfs before, after;
    statvfs(mnt, &before);
    for (int k = 0; k <= 2; k++) {
        /* files before k take one page each; file k wants 64 KiB; k = 2 with 2 files: the marker finds no room */
        rs_spec new = {"n", "new", k == 2 ? 2 : 3, k == 2 ? -1 : k};
        tldr_status st = rs_write(dir, &new, NULL, &err);
        char want[64];
        if (k < 2) snprintf(want, sizeof want, "n%d.txt: write failed: No space left on device", k);
        else snprintf(want, sizeof want, TLDR_RESULT_SET_MARKER ": write failed: No space left on device");
        if (!tap_ok(st == TLDR_ERR_IO && strstr(err.msg, want), "full at %s: TLDR_ERR_IO \"...%s\"",
                    k < 2 ? (k ? "file 2" : "file 1") : "the marker", want))
            tap_diag("status %d: %s", (int)st, err.msg);
        is_set(mnt, "out", &old, "DIR is exactly the old set");
        statvfs(mnt, &after);
        tap_ok(after.f_bfree == before.f_bfree, "the space is free again (%lu blocks)", (unsigned long)after.f_bfree);
    }
    umount2(mnt, MNT_DETACH);
}

/* The single-file writer kept beside result sets: a symlink planted at its temporary name is not followed. */
static void atomic_single(void)
{
    char path[1024], tmp[1100], victim[1024];
    snprintf(path, sizeof path, "%s/single.txt", g_root);
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    snprintf(victim, sizeof victim, "%s/single-victim.txt", g_root);
    FILE *v = fopen(victim, "w");
    fputs("untouched\n", v);
    fclose(v);
    symlink(victim, tmp);
    tldr_atomic_file f;
    tldr_error err = {0};
    tldr_status st = tldr_atomic_open(&f, path, &err);
    char got[64] = "";
    v = fopen(victim, "r");
    if (!fgets(got, sizeof got, v)) got[0] = '\0';
    fclose(v);
    tap_ok(st == TLDR_ERR_IO && strstr(err.msg, "File exists") && strcmp(got, "untouched\n") == 0,
           "tldr_atomic_open refuses a symlink planted at its temporary name, target untouched");
    unlink(tmp);
    st = tldr_atomic_open(&f, path, &err);
    if (st == TLDR_OK) fputs("written\n", f.fp);
    st = st == TLDR_OK ? tldr_atomic_commit(&f, &err) : st;
    v = fopen(path, "r");
    if (!v || !fgets(got, sizeof got, v)) got[0] = '\0';
    if (v) fclose(v);
    tap_ok(st == TLDR_OK && strcmp(got, "written\n") == 0 && !exists(tmp), "tldr_atomic_commit renames into place");
}

int main(void)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(g_root, sizeof g_root, "%s/tldr-rs-XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
    if (!tap_ok(mkdtemp(g_root) != NULL, "scratch directory %s", g_root)) return tap_done();
    basics();
    misuse();
    paths();
    planted();
    kills();
    concurrent();
    atomic_single();
    full_disk();
    rs_rmtree(g_root);
    return tap_done();
}
