/* schedule.csv: one row per collocation point (Hermite–Simpson: nodes and midpoints) of every phase, the union of
 * the phases' columns with units in the header; a column a phase lacks is an empty cell in its rows. Numbers are
 * written in the shortest form that reads back exactly, so the file is the solution itself: `tldropt export` and
 * `simulate` rebuild the transcription's interpolant from it bit for bit. */
#include "report/report.h"

#include "core/json.h"

#include <math.h>

tldr_status tldr_write_schedule_csv(const tldr_report *r, FILE *f, tldr_error *err)
{
    (void)err;
    const tldr_schedule *s = r->schedule;
    const int nc = tldr_schedule_ncolumns(s);
    fprintf(f, "t [s],phase");
    for (int j = 0; j < nc; j++) {
        const tldr_schedule_column *c = tldr_schedule_column_info(s, j);
        fprintf(f, ",%s [%s]", c->name, c->unit);
    }
    fputc('\n', f);
    for (int p = 0; p < tldr_schedule_nphases(s); p++)
        for (int q = 0; q < tldr_schedule_npoints(s, p); q++) {
            char num[40];
            fprintf(f, "%s,%d", tldr_json_format_number(tldr_schedule_time(s, p, q), num, sizeof num), p);
            for (int j = 0; j < nc; j++) {
                if (tldr_schedule_has(s, p, j))
                    fprintf(f, ",%s", tldr_json_format_number(tldr_schedule_value(s, p, q, j), num, sizeof num));
                else fputc(',', f);
            }
            fputc('\n', f);
        }
    return TLDR_OK;
}
