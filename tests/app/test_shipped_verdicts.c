/* The committed rod schedules verify as the firmware plays them: results/<name>/schedule.csv with problems/<name>.yaml,
 * the firmware table built from it with the problem's export settings, played through the player into the plant with
 * the problem's simulate settings (report/verification.c, what `tldropt solve` and `tldropt simulate` run). Every
 * shipped rod problem must say "verified"; a schedule that fails is a bug in the formulation. Under a second of CPU. */
#include <string.h>

#include "stored_replay.h"
#include "tap.h"

static void verdict_of(const char *root, const char *name)
{
    tldr_error err = {0};
    stored_replay r;
    tldr_status st = stored_replay_open(&r, root, name, &err);
    if (st == TLDR_OK) st = tldr_verification_run(r.v, &err);
    if (tap_ok(st == TLDR_OK, "%s: the committed schedule loads and replays (%s)", name, err.msg)) {
        const tldr_sim_verification *ver = tldr_sim_get_verification(tldr_verification_sim(r.v));
        tap_ok(ver->verified && strcmp(ver->verdict, "verified") == 0,
               "%s: the shipped schedule verifies as the firmware plays it (%s; worst criterion at %.2f of its limit)",
               name, ver->verdict, ver->worst_ratio);
    }
    stored_replay_free(&r);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_shipped_verdicts PROJECT_ROOT");
        return tap_done();
    }
    const char *const rods[] = {"roll", "leverage", "obstacle", "climb-scheduled"};
    for (size_t k = 0; k < sizeof rods / sizeof rods[0]; k++) verdict_of(argv[1], rods[k]);
    return tap_done();
}
