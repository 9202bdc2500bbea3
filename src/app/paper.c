/* `tldropt paper`: the table to out, the figures into outdir. */
#include "app/app.h"

#include <stdio.h>

#include "core/atomic_file.h"
#include "report/paper.h"

tldr_status tldr_app_paper(const char *outdir, FILE *out, tldr_error *err)
{
    tldr_status st = tldr_paper_table(out, err);
    if (st != TLDR_OK || !outdir) return st;
    if ((st = tldr_mkdir_p(outdir, err)) != TLDR_OK) return st;
    static const struct {
        const char *file;
        tldr_status (*write)(FILE *, tldr_error *);
    } figures[] = {{"phase_portrait.svg", tldr_paper_phase_portrait}, {"force_vs_geometry.svg", tldr_paper_force_vs_geometry}};
    for (size_t i = 0; i < sizeof figures / sizeof figures[0]; i++) {
        char path[4096];
        if (snprintf(path, sizeof path, "%s/%s", outdir, figures[i].file) >= (int)sizeof path)
            return tldr_error_set(err, TLDR_ERR_IO, "paper: output path too long under '%s'", outdir);
        tldr_atomic_file f;
        if ((st = tldr_atomic_open(&f, path, err)) != TLDR_OK) return st;
        if ((st = figures[i].write(f.fp, err)) != TLDR_OK) {
            tldr_atomic_abort(&f);
            return tldr_error_prefix(err, "paper figure %s: ", figures[i].file);
        }
        if ((st = tldr_atomic_commit(&f, err)) != TLDR_OK) return st;
        if (out) fprintf(out, "%swrote %s\n", i == 0 ? "\n" : "", path);
    }
    return TLDR_OK;
}
