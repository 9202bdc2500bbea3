/* The verification's files (sim/sim.h writers) as report writers. */
#include "report/report.h"

int tldr_report_verified(const tldr_report *r) { return r->sim != NULL; }

tldr_status tldr_write_simulation_csv(const tldr_report *r, FILE *f, tldr_error *err)
{
    return tldr_sim_write_csv(r->sim, f, err);
}

tldr_status tldr_write_verify_svg(const tldr_report *r, FILE *f, tldr_error *err)
{
    char title[256];
    tldr_report_title(r, title, sizeof title);
    return tldr_sim_plot_write(r->sim, f, title, err);
}
