#include "core/atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

tldr_status tldr_atomic_open(tldr_atomic_file *f, const char *path, tldr_error *err)
{
    memset(f, 0, sizeof *f);
    if (strlen(path) + 32 >= sizeof f->tmp_path)
        return tldr_error_set(err, TLDR_ERR_IO, "%s: path too long", path);
    snprintf(f->path, sizeof f->path, "%s", path);
    snprintf(f->tmp_path, sizeof f->tmp_path, "%s.tmp.%ld", path, (long)getpid());
    /* O_EXCL|O_NOFOLLOW: a name planted at the (predictable) temporary path, a symlink above all, makes the open
     * fail instead of being followed */
    int fd = open(f->tmp_path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot create: %s", f->tmp_path, strerror(errno));
    f->fp = fdopen(fd, "w");
    if (!f->fp) {
        int saved = errno;
        close(fd);
        remove(f->tmp_path);
        return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot open: %s", f->tmp_path, strerror(saved));
    }
    return TLDR_OK;
}

tldr_status tldr_atomic_commit(tldr_atomic_file *f, tldr_error *err)
{
    if (!f->fp) return tldr_error_set(err, TLDR_ERR_INVALID, "%s: atomic file not open", f->path);
    int bad = ferror(f->fp);
    int saved = bad ? EIO : 0;
    if (fflush(f->fp) != 0 && !saved) { bad = 1; saved = errno; }
    if (fsync(fileno(f->fp)) != 0 && !saved) { bad = 1; saved = errno; }
    if (fclose(f->fp) != 0 && !saved) { bad = 1; saved = errno; }
    f->fp = NULL;
    if (bad) {
        remove(f->tmp_path);
        return tldr_error_set(err, TLDR_ERR_IO, "%s: write failed: %s", f->path, strerror(saved));
    }
    if (rename(f->tmp_path, f->path) != 0) {
        saved = errno;
        remove(f->tmp_path);
        return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot rename into place: %s", f->path, strerror(saved));
    }
    return TLDR_OK;
}

void tldr_atomic_abort(tldr_atomic_file *f)
{
    if (f->fp) {
        fclose(f->fp);
        f->fp = NULL;
        remove(f->tmp_path);
    }
}

tldr_status tldr_mkdir_p(const char *path, tldr_error *err)
{
    char buf[4096];
    size_t n = strlen(path);
    if (n == 0 || n >= sizeof buf) return tldr_error_set(err, TLDR_ERR_IO, "invalid directory path '%s'", path);
    memcpy(buf, path, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (buf[i] == '/' || buf[i] == '\0') {
            char c = buf[i];
            buf[i] = '\0';
            if (mkdir(buf, 0777) != 0 && errno != EEXIST)
                return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot create directory: %s", buf, strerror(errno));
            buf[i] = c;
        }
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode))
        return tldr_error_set(err, TLDR_ERR_IO, "%s: not a directory", path);
    return TLDR_OK;
}
