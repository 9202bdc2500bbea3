/* Result sets: the files of one run, written into a fresh temporary directory and swapped into place as a whole.
 *
 * A writer calls tldr_result_set_begin(DIR), creates its files with tldr_result_set_open/close, and ends with
 * tldr_result_set_commit (or tldr_result_set_abort on any error). The guarantees, for readers and after a crash:
 *
 *  - DIR is always one complete set: the old one until the commit's swap, the new one after it. The files are
 *    written into DIR.tmp-XXXXXX (mkdtemp, a sibling of DIR, so the swap is a rename within one file system),
 *    fsync'ed, the directory fsync'ed, then swapped in with renameat2(RENAME_EXCHANGE), one atomic step, and the
 *    parent fsync'ed. Nothing is ever written into DIR itself, so a failed or killed run never mixes old and new
 *    files, and no stale file of an earlier run can survive a commit (DIR is replaced whole).
 *  - On a file system without RENAME_EXCHANGE the swap falls back to two renames (DIR to DIR.old-XXXXXX, then the
 *    new set to DIR). A crash between the two leaves DIR absent for a moment; the next begin or commit into DIR
 *    renames the old set back before it does anything else.
 *  - On any failure (ENOSPC at a write or at close, a name that cannot be created, a failed fsync or rename) the
 *    temporary directory is removed, the directories the begin created are removed again, and DIR is untouched.
 *  - A killed run leaves only its DIR.tmp-XXXXXX. Each live set holds an flock on its temporary directory, so the
 *    next begin or commit into the same DIR removes the temporaries whose flock it can take (their owner is dead)
 *    and leaves live ones alone.
 *  - Two processes committing into one DIR take turns: the swap and the clean-up run under an exclusive flock on
 *    DIR's parent directory. The final DIR is the complete set of whichever committed last.
 *  - Files are created with O_CREAT|O_EXCL|O_NOFOLLOW: a name planted in the temporary directory (a symlink, a
 *    directory) makes the open fail; nothing outside the set is ever written through it.
 *  - Paths are checked before anything is created: empty, longer than PATH_MAX - 64, a component longer than
 *    NAME_MAX (DIR's own name: NAME_MAX - 16, to leave room for the temporary suffix), '.' or '..' as DIR, an
 *    existing prefix that is not a directory, DIR a symlink or a file: all refused with TLDR_ERR_INPUT; a
 *    deepest existing directory without write permission with TLDR_ERR_IO.
 *  - Only a set replaces a set: an existing DIR is replaced only if it is empty or holds the marker file
 *    TLDR_RESULT_SET_MARKER, which every committed set carries; any other directory (a home directory given as
 *    -o by mistake) is refused before anything is created, unless settings.replace_unmarked says otherwise.
 *
 * Not thread-safe for one handle; separate handles (in one process or many) may target the same DIR. */
#ifndef TLDR_CORE_RESULT_SET_H
#define TLDR_CORE_RESULT_SET_H

#include <stdio.h>

#include "core/status.h"

/* Every committed set holds this small file; its presence tells the next commit that DIR may be replaced. */
#define TLDR_RESULT_SET_MARKER ".tldropt-results"

typedef struct tldr_result_set tldr_result_set; /* opaque */

/* Points in a set's life at which settings.checkpoint is called. */
typedef enum tldr_result_set_point {
    TLDR_RESULT_SET_FILE_CLOSED = 0, /* a file was closed; index = number of files closed so far (1, 2, ...) */
    TLDR_RESULT_SET_OLD_ASIDE = 1,   /* rename fallback only: the old set is at DIR.old-*, DIR is absent */
    TLDR_RESULT_SET_SWAPPED = 2      /* the new set is at DIR; the old one is not yet removed */
} tldr_result_set_point;

typedef struct tldr_result_set_settings {
    int exchange;         /* 1 (default): swap with renameat2(RENAME_EXCHANGE) and fall back to two renames only
                             where the file system refuses it; 0: always the two renames */
    int replace_unmarked; /* 0 (default): an existing non-empty DIR without TLDR_RESULT_SET_MARKER is refused;
                             1: any existing directory DIR is replaced */
    /* Called at each tldr_result_set_point with checkpoint_ctx; NULL (default) in production. It exists for fault
     * injection: the tests stop the process here (SIGKILL) to prove what DIR holds after a crash at that point. */
    void (*checkpoint)(void *ctx, tldr_result_set_point point, int index);
    void *checkpoint_ctx;
} tldr_result_set_settings;

void tldr_result_set_settings_default(tldr_result_set_settings *s);

/* Checks that DIR can receive a set (the path rules above), creating nothing. s may be NULL (defaults).
 * TLDR_ERR_INPUT (a path rule) or TLDR_ERR_IO (no permission) with a message naming the path and the reason. */
tldr_status tldr_result_set_check(const char *dir, const tldr_result_set_settings *s, tldr_error *err);

/* The same check with default settings: what a command line calls on `-o DIR` before a long solve. */
tldr_status tldr_output_dir_check(const char *dir, tldr_error *err);

/* Checks DIR, creates its missing parents (removed again by abort or a failed begin), creates and locks
 * DIR.tmp-XXXXXX, and removes dead temporaries of earlier runs into DIR. *rs is NULL on failure. */
tldr_status tldr_result_set_begin(tldr_result_set **rs, const char *dir, tldr_error *err);
tldr_status tldr_result_set_begin_with(tldr_result_set **rs, const char *dir, const tldr_result_set_settings *s,
                                       tldr_error *err);

/* Creates the file `name` (one path component, not TLDR_RESULT_SET_MARKER) in the temporary directory and opens
 * it for writing. TLDR_ERR_IO if it cannot be created (it exists, a symlink or directory is planted there, ...),
 * TLDR_ERR_INVALID for a bad name. */
tldr_status tldr_result_set_open(tldr_result_set *rs, const char *name, FILE **fp, tldr_error *err);

/* fflush + fsync + fclose of a file from tldr_result_set_open, every error checked: a failed write at any time
 * (ENOSPC in a buffered write, at the flush or at close) is TLDR_ERR_IO naming the file. fp is closed either way.
 * After a failed close the set can only be aborted (commit refuses it). */
tldr_status tldr_result_set_close(tldr_result_set *rs, FILE *fp, tldr_error *err);

/* The temporary directory, for writers that save by path (an SVG writer); files written there by path are
 * fsync'ed by the commit like the others. */
const char *tldr_result_set_path(const tldr_result_set *rs);

/* Writes the marker, fsyncs every file and the temporary directory, and swaps the set into DIR (see above); then
 * removes the old set and dead temporaries. On failure the temporary directory is removed and DIR is untouched.
 * Frees *rs and sets it to NULL in every case. Files still open are an error (TLDR_ERR_INVALID). */
tldr_status tldr_result_set_commit(tldr_result_set **rs, tldr_error *err);

/* Closes any open files, removes the temporary directory and the parents the begin created; DIR is untouched.
 * Frees *rs and sets it to NULL; a NULL *rs is a no-op. */
void tldr_result_set_abort(tldr_result_set **rs);

#endif
