/* `tldropt paper`: the table to out, the figures into outdir. */
#include "app/app.h"

#include <stdio.h>

#include "core/result_set.h"
#include "report/paper.h"

tldr_status tldr_app_paper(const char *outdir, FILE *out, tldr_error *err)
{
    tldr_status st = tldr_paper_table(out, err);
    if (st != TLDR_OK || !outdir) return st;
    tldr_result_set *rs = NULL;
    if ((st = tldr_result_set_begin(&rs, outdir, err)) != TLDR_OK) return st;
    static const struct {
        const char *file;
        tldr_status (*write)(FILE *, tldr_error *);
    } figures[] = {{"phase_portrait.svg", tldr_paper_phase_portrait}, {"force_vs_geometry.svg", tldr_paper_force_vs_geometry}};
    for (size_t i = 0; i < sizeof figures / sizeof figures[0] && st == TLDR_OK; i++) {
        FILE *f = NULL;
        if ((st = tldr_result_set_open(rs, figures[i].file, &f, err)) != TLDR_OK) break;
        if ((st = figures[i].write(f, err)) != TLDR_OK) tldr_error_prefix(err, "paper figure %s: ", figures[i].file);
        const tldr_status cst = tldr_result_set_close(rs, f, err);
        if (st == TLDR_OK) st = cst;
    }
    if (st == TLDR_OK) st = tldr_result_set_commit(&rs, err);
    else tldr_result_set_abort(&rs);
    for (size_t i = 0; i < sizeof figures / sizeof figures[0] && st == TLDR_OK && out; i++)
        fprintf(out, "%swrote %s/%s\n", i == 0 ? "\n" : "", outdir, figures[i].file);
    return st;
}
