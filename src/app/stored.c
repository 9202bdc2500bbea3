/* A stored schedule (stored.h). */
#include "app/stored.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "export/export.h"
#include "sim/spread.h"
#include "schedule/solution_csv.h"

void tldr_app_export_settings(const tldr_problem *p, tldr_export_settings *es)
{
    tldr_export_settings_default(es);
    es->rate_hz = p->export_.rate_hz;
    es->formats = p->export_.formats; /* the same bits (io/problem.h) */
    es->extension_bound_m = p->export_.extension_bound_m;
    es->velocity_bound_mps = p->export_.velocity_bound_mps;
    es->force_bound_N = p->export_.force_bound_N;
    es->check_points = p->export_.check_points;
    es->raise_rate = !p->export_.rate_given; /* a default rate is ours to raise; a given one is the user's */
}

tldr_status tldr_app_sim_settings(const tldr_problem *p, tldr_sim_settings *s, tldr_sim_spread_settings *spread,
                                  tldr_error *err)
{
    tldr_sim_settings_default(s);
    tldr_sim_spread_settings local;
    if (!spread) spread = &local;
    tldr_sim_spread_settings_default(spread);
    for (int i = 0; i < p->simulate.n; i++) {
        const tldr_problem_option *o = &p->simulate.item[i];
        const int is_spread = strncmp(o->key, "spread.", 7) == 0;
        tldr_status st = is_spread ? tldr_sim_spread_settings_set(spread, o->key + 7, o->value, err)
                                   : tldr_sim_settings_set(s, o->key, o->value, err);
        if (st != TLDR_OK) {
            const tldr_src_loc at = strstr(err->msg, "unknown") ? o->key_loc : o->value_loc;
            return tldr_error_prefix(err, "%s:%d:%d: ", p->source_path, at.line, at.col);
        }
    }
    return TLDR_OK;
}

void tldr_stored_free(tldr_stored *s)
{
    tldr_schedule_free(s->schedule);
    tldr_solution_free(&s->solution);
    tldr_task_free(s->task);
    memset(s, 0, sizeof *s);
}

tldr_status tldr_stored_load(tldr_stored *s, const char *path, const char *dir, tldr_error *err)
{
    memset(s, 0, sizeof *s);
    tldr_status st = tldr_problem_load(path, &s->problem, err);
    if (st != TLDR_OK) return st;
    if (dir) snprintf(s->dir, sizeof s->dir, "%s", dir);
    else snprintf(s->dir, sizeof s->dir, "results/%s", s->problem.name);
    if ((st = tldr_task_build(&s->task, &s->problem, err)) != TLDR_OK) return st;
    char csv[4200];
    snprintf(csv, sizeof csv, "%s/schedule.csv", s->dir);
    FILE *f = fopen(csv, "r");
    if (!f)
        return tldr_error_set(err, TLDR_ERR_IO, "%s: cannot open (%s): solve %s first, or give --schedule DIR", csv,
                              strerror(errno), path);
    st = tldr_solution_read_csv(s->task->spec, f, csv, &s->solution, err);
    fclose(f);
    if (st == TLDR_OK) st = tldr_schedule_create(&s->schedule, s->task->spec, &s->solution, err);
    return st;
}
