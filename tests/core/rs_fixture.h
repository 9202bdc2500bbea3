/* Helpers for the result-set tests: write a set of known files, describe a directory as one string, count the
 * temporary siblings, run a writer in a child that is SIGKILLed at a chosen point. */
#ifndef TLDR_TESTS_RS_FIXTURE_H
#define TLDR_TESTS_RS_FIXTURE_H

#include <stddef.h>

#include "core/result_set.h"

/* A set of `nfiles` files named <prefix><i>.txt holding "<tag> <i>\n"; file `big` (or -1) gets 64 KiB more. */
typedef struct rs_spec {
    const char *prefix, *tag;
    int nfiles;
    int big;
} rs_spec;

/* begin, write every file, commit; on an error the set is aborted. s may be NULL. */
tldr_status rs_write(const char *dir, const rs_spec *spec, const tldr_result_set_settings *s, tldr_error *err);

/* "name=content|name=content|..." of dir's entries in name order ("name/" for a directory, "name@" for a
 * symlink, the marker as "<marker>"); "<absent>" if dir does not exist. */
void rs_describe(const char *dir, char *out, size_t size);

/* What rs_describe gives for a committed spec. */
void rs_expected(const rs_spec *spec, char *out, size_t size);

/* Entries of parent named base.tmp-* or base.old-*. */
int rs_siblings(const char *parent, const char *base);

/* Runs rs_write in a child that is SIGKILLed (by this process) when it reaches `point` (for FILE_CLOSED: after
 * file number `index`). Returns 1 if the child reached the point and died of the SIGKILL. */
int rs_write_killed(const char *dir, const rs_spec *spec, const tldr_result_set_settings *s,
                    tldr_result_set_point point, int index);

/* rm -rf of a test scratch tree (never follows symlinks). */
void rs_rmtree(const char *path);

#endif
