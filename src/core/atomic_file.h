/* Atomic file writing: write to "<path>.tmp.<pid>" (created with O_EXCL|O_NOFOLLOW), fsync, then rename over
 * <path>, so a reader (or a crash) never sees a half-written file. For one file; a run's files go together through
 * core/result_set.h. */
#ifndef TLDR_CORE_ATOMIC_FILE_H
#define TLDR_CORE_ATOMIC_FILE_H

#include <stdio.h>

#include "core/status.h"

typedef struct tldr_atomic_file {
    FILE *fp;              /* write through this */
    char path[4096];       /* final destination */
    char tmp_path[4096];   /* temporary file in the same directory (rename is atomic within one file system) */
} tldr_atomic_file;

/* Opens the temporary file. On failure fills err (TLDR_ERR_IO, naming the path and errno text). */
tldr_status tldr_atomic_open(tldr_atomic_file *f, const char *path, tldr_error *err);

/* Flushes, closes and renames into place. On any failure the temporary file is removed and the destination is left
 * untouched. */
tldr_status tldr_atomic_commit(tldr_atomic_file *f, tldr_error *err);

/* Closes and removes the temporary file without touching the destination (for error paths). Safe to call twice. */
void tldr_atomic_abort(tldr_atomic_file *f);

/* Creates a directory and its parents (like mkdir -p). */
tldr_status tldr_mkdir_p(const char *path, tldr_error *err);

#endif
