/* The committed rod schedules verify as the firmware plays them: results/<name>/schedule.csv with problems/<name>.yaml,
 * the firmware table built from it with the problem's export settings, played through the player into the plant with
 * the problem's simulate settings (report/verification.c, what `tldropt solve` and `tldropt simulate` run). Every
 * shipped rod problem must say "verified"; a schedule that fails is a bug in the formulation. Under a second of CPU. */
#include <stdio.h>
#include <string.h>

#include "app/stored.h"
#include "export/export.h"
#include "report/export_plan.h"
#include "report/verification.h"
#include "tap.h"

static void verdict_of(const char *root, const char *name)
{
    char yaml[4096], dir[4096];
    snprintf(yaml, sizeof yaml, "%s/problems/%s.yaml", root, name);
    snprintf(dir, sizeof dir, "%s/results/%s", root, name);
    tldr_error err = {0};
    tldr_stored s;
    if (!tap_ok(tldr_stored_load(&s, yaml, dir, &err) == TLDR_OK, "%s: the committed schedule loads (%s)", name,
                err.msg))
        return;
    tldr_export_plan *plan = NULL;
    tldr_export_table *table = NULL;
    tldr_verification *v = NULL;
    tldr_export_settings es;
    tldr_app_export_settings(&s.problem, &es);
    tldr_sim_settings ss;
    tldr_status st = tldr_app_sim_settings(&s.problem, &ss, NULL, &err);
    if (st == TLDR_OK) st = tldr_export_plan_create(&plan, s.task, s.schedule, &err);
    if (st == TLDR_OK) st = tldr_export_build(&table, tldr_export_plan_source(plan), &es, &err);
    if (st == TLDR_OK) st = tldr_verification_create(&v, s.task, s.schedule, table, &ss, &err);
    if (st == TLDR_OK) st = tldr_verification_run(v, &err);
    if (tap_ok(st == TLDR_OK, "%s: the replay runs (%s)", name, err.msg)) {
        const tldr_sim_verification *ver = tldr_sim_get_verification(tldr_verification_sim(v));
        tap_ok(ver->verified && strcmp(ver->verdict, "verified") == 0,
               "%s: the shipped schedule verifies as the firmware plays it (%s; worst criterion at %.2f of its limit)",
               name, ver->verdict, ver->worst_ratio);
    }
    tldr_verification_free(v);
    tldr_export_table_free(table);
    tldr_export_plan_free(plan);
    tldr_stored_free(&s);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_shipped_verdicts PROJECT_ROOT");
        return tap_done();
    }
    const char *const rods[] = {"roll", "leverage", "obstacle"};
    for (size_t k = 0; k < sizeof rods / sizeof rods[0]; k++) verdict_of(argv[1], rods[k]);
    return tap_done();
}
