/* See rs_fixture.h. */
#define _GNU_SOURCE
#include "rs_fixture.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

tldr_status rs_write(const char *dir, const rs_spec *spec, const tldr_result_set_settings *s, tldr_error *err)
{
    tldr_result_set *rs;
    tldr_status st = tldr_result_set_begin_with(&rs, dir, s, err);
    if (st != TLDR_OK) return st;
    for (int i = 0; i < spec->nfiles; i++) {
        char name[64];
        snprintf(name, sizeof name, "%s%d.txt", spec->prefix, i);
        FILE *f;
        st = tldr_result_set_open(rs, name, &f, err);
        if (st != TLDR_OK) break;
        fprintf(f, "%s %d\n", spec->tag, i);
        /* unchecked writes, as a writer does: the close must catch the failure */
        for (int k = 0; i == spec->big && k < 64; k++) fprintf(f, "%01023d\n", k);
        st = tldr_result_set_close(rs, f, err);
        if (st != TLDR_OK) break;
    }
    if (st != TLDR_OK) {
        tldr_result_set_abort(&rs);
        return st;
    }
    return tldr_result_set_commit(&rs, err);
}

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

void rs_describe(const char *dir, char *out, size_t size)
{
    out[0] = '\0';
    DIR *d = opendir(dir);
    if (!d) {
        snprintf(out, size, errno == ENOENT ? "<absent>" : "<unreadable>");
        return;
    }
    char *names[256];
    int n = 0;
    struct dirent *e;
    while (n < 256 && (e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) names[n++] = strdup(e->d_name);
    closedir(d);
    qsort(names, (size_t)n, sizeof names[0], by_name);
    size_t o = 0;
    for (int i = 0; i < n; i++) {
        char path[8192], text[256] = "";
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        struct stat st;
        const char *kind = "?";
        if (lstat(path, &st) == 0) {
            if (S_ISDIR(st.st_mode)) kind = "/";
            else if (S_ISLNK(st.st_mode)) kind = "@";
            else kind = "=";
        }
        if (strcmp(names[i], TLDR_RESULT_SET_MARKER) == 0 && kind[0] == '=') {
            snprintf(text, sizeof text, "<marker>");
        } else if (kind[0] == '=') {
            FILE *f = fopen(path, "r");
            size_t k = f ? fread(text, 1, sizeof text - 1, f) : 0;
            if (f) fclose(f);
            text[k] = '\0';
            char *nl = strchr(text, '\n');
            if (nl) *nl = '\0'; /* first line only */
        }
        if (o < size)
            o += (size_t)snprintf(out + o, size - o, "%s%s%s%s", i ? "|" : "", names[i], kind[0] == '=' ? "=" : kind,
                                  text);
        free(names[i]);
    }
}

void rs_expected(const rs_spec *spec, char *out, size_t size)
{
    /* names sort as ".tldropt-results" first, then <prefix>0.txt ... (fewer than 10 files per test set) */
    size_t o = (size_t)snprintf(out, size, "%s=<marker>", TLDR_RESULT_SET_MARKER);
    for (int i = 0; i < spec->nfiles && o < size; i++)
        o += (size_t)snprintf(out + o, size - o, "|%s%d.txt=%s %d", spec->prefix, i, spec->tag, i);
}

int rs_siblings(const char *parent, const char *base)
{
    DIR *d = opendir(parent);
    if (!d) return -1;
    int n = 0;
    size_t nb = strlen(base);
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        if (strncmp(e->d_name, base, nb) == 0 &&
            (strncmp(e->d_name + nb, ".tmp-", 5) == 0 || strncmp(e->d_name + nb, ".old-", 5) == 0))
            n++;
    closedir(d);
    return n;
}

typedef struct stop_ctx {
    int fd;
    tldr_result_set_point point;
    int index;
} stop_ctx;

/* Tells the parent where we are, then waits for its SIGKILL. */
static void stop_here(void *ctx, tldr_result_set_point point, int index)
{
    const stop_ctx *k = ctx;
    if (point != k->point || (point == TLDR_RESULT_SET_FILE_CLOSED && index != k->index)) return;
    if (write(k->fd, "x", 1) != 1) _exit(3);
    for (;;) pause();
}

int rs_write_killed(const char *dir, const rs_spec *spec, const tldr_result_set_settings *s,
                    tldr_result_set_point point, int index)
{
    int p[2];
    if (pipe(p) != 0) return 0;
    fflush(stdout);
    pid_t pid = fork();
    if (pid < 0) return 0;
    if (pid == 0) {
        close(p[0]);
        stop_ctx k = {p[1], point, index};
        tldr_result_set_settings cs;
        if (s) cs = *s;
        else tldr_result_set_settings_default(&cs);
        cs.checkpoint = stop_here;
        cs.checkpoint_ctx = &k;
        tldr_error err = {0};
        rs_write(dir, spec, &cs, &err);
        _exit(0); /* the point was never reached */
    }
    close(p[1]);
    char c;
    int reached = read(p[0], &c, 1) == 1;
    if (reached) kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    close(p[0]);
    return reached && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

static void rmtree_at(int dirfd, const char *name)
{
    int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW);
    if (fd >= 0) {
        DIR *d = fdopendir(fd);
        struct dirent *e;
        while (d && (e = readdir(d)) != NULL) {
            if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
            if (unlinkat(fd, e->d_name, 0) != 0) rmtree_at(fd, e->d_name);
        }
        if (d) closedir(d);
        else close(fd);
    }
    unlinkat(dirfd, name, AT_REMOVEDIR);
}

void rs_rmtree(const char *path) { rmtree_at(AT_FDCWD, path); }
