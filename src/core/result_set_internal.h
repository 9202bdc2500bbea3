/* Path rules and directory helpers behind result_set.c. Private to src/core. */
#ifndef TLDR_CORE_RESULT_SET_INTERNAL_H
#define TLDR_CORE_RESULT_SET_INTERNAL_H

#include <limits.h>

#include "core/result_set.h"

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif
#ifndef NAME_MAX
#define NAME_MAX 255
#endif

/* Room kept below PATH_MAX for the temporary suffix and the file names inside a set. */
#define RS_PATH_ROOM 64
/* DIR's own name leaves room for ".tmp-XXXXXX" (and ".old-XXXXXX") within NAME_MAX. */
#define RS_NAME_ROOM 16

/* DIR split into the parts the set works with. */
typedef struct rs_path {
    char dir[PATH_MAX];      /* DIR without trailing slashes */
    char parent[PATH_MAX];   /* its parent directory ("." for a bare name) */
    char base[NAME_MAX + 1]; /* its last component */
} rs_path;

/* Validates dir (the rules in result_set.h) and splits it; creates nothing. */
tldr_status rs_path_check(const char *dir, const tldr_result_set_settings *s, rs_path *out, tldr_error *err);

/* 1 if the directory `name` in dirfd is empty or holds TLDR_RESULT_SET_MARKER (a set may replace it). */
int rs_replaceable(int dirfd, const char *name);

/* mkdir -p of path; the highest directory it created goes to created_top ("" if none). */
tldr_status rs_mkdir_parents(const char *path, char *created_top, tldr_error *err);

/* Removes the directories from path up to and including created_top, deepest first, while they are empty. */
void rs_remove_created(const char *path, const char *created_top);

/* Removes the directory `name` in dirfd and everything in it, never following a symlink. 0 or -1 (errno). */
int rs_remove_tree(int dirfd, const char *name);

#endif
