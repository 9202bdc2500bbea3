/* Test helper: a committed result set (problems/<name>.yaml with results/<name>/schedule.csv) made ready to play as
 * `tldropt simulate` plays it: the stored schedule, its export plan, the firmware table with the problem's export
 * settings, and the verification with the problem's simulate settings. */
#ifndef TLDR_TESTS_STORED_REPLAY_H
#define TLDR_TESTS_STORED_REPLAY_H

#include <stdio.h>
#include <string.h>

#include "app/stored.h"
#include "export/export.h"
#include "report/export_plan.h"
#include "report/verification.h"

typedef struct stored_replay {
    tldr_stored s;
    int loaded;
    tldr_export_plan *plan;
    tldr_export_table *table;
    tldr_verification *v;
} stored_replay;

static inline void stored_replay_free(stored_replay *r)
{
    tldr_verification_free(r->v);
    tldr_export_table_free(r->table);
    tldr_export_plan_free(r->plan);
    if (r->loaded) tldr_stored_free(&r->s);
    memset(r, 0, sizeof *r);
}

/* Loads the committed result set `name` under root and builds what plays it. On failure everything built so far
 * is freed and err says which step failed. */
static inline tldr_status stored_replay_open(stored_replay *r, const char *root, const char *name, tldr_error *err)
{
    memset(r, 0, sizeof *r);
    char yaml[4096], dir[4096];
    snprintf(yaml, sizeof yaml, "%s/problems/%s.yaml", root, name);
    snprintf(dir, sizeof dir, "%s/results/%s", root, name);
    tldr_status st = tldr_stored_load(&r->s, yaml, dir, err);
    if (st != TLDR_OK) return st;
    r->loaded = 1;
    tldr_export_settings es;
    tldr_app_export_settings(&r->s.problem, &es);
    tldr_sim_settings ss;
    st = tldr_app_sim_settings(&r->s.problem, &ss, NULL, err);
    if (st == TLDR_OK) st = tldr_export_plan_create(&r->plan, r->s.task, r->s.schedule, err);
    if (st == TLDR_OK) st = tldr_export_build(&r->table, tldr_export_plan_source(r->plan), &es, err);
    if (st == TLDR_OK) st = tldr_verification_create(&r->v, r->s.task, r->s.schedule, r->table, &ss, err);
    if (st != TLDR_OK) stored_replay_free(r);
    return st;
}

#endif
