/* The committed rod schedules survive a spread of perturbed robots as the firmware plays them (issue: schedules a
 * real robot can follow): results/<name>/schedule.csv replayed, as `tldropt simulate --spread friction=A,mass=0.05
 * --samples 20 --seed 1` does, on 20 robots with every friction coefficient within ±A (A = 10 % and 20 %) and the
 * body's mass and inertia within ±5 %. Each count must not fall below the one measured on the committed schedule
 * (docs/simulation.md; the draws depend on the seed and the sample only, so the counts are reproducible). The
 * spread is deterministic, so a lower count is a formulation that got less robust, or a plant that changed. About
 * 20 s of CPU, hence the slow suite. */
#include <stdio.h>

#include "sim/spread.h"
#include "stored_replay.h"
#include "tap.h"

typedef struct floor_row {
    const char *name;
    int at_10, at_20; /* samples of 20 that verify, measured on the committed schedule */
} floor_row;

static int spread_count(const char *root, const char *name, double friction, char *worst, size_t worst_len)
{
    tldr_error err = {0};
    stored_replay r;
    tldr_sim_spread_result *sr = NULL;
    tldr_sim_spread_settings spread;
    tldr_sim_spread_settings_default(&spread);
    spread.friction = friction;
    spread.mass = 0.05;
    spread.samples = 20;
    spread.seed = 1;
    spread.jobs = 2;
    tldr_status st = stored_replay_open(&r, root, name, &err);
    if (st == TLDR_OK) st = tldr_verification_spread(r.v, &spread, &sr, &err);
    int n = -1;
    if (st == TLDR_OK) {
        n = sr->verified;
        snprintf(worst, worst_len, "sample %d: %.400s", sr->worst, sr->sample[sr->worst].verdict);
    } else {
        snprintf(worst, worst_len, "%.400s", err.msg);
    }
    tldr_sim_spread_free(sr);
    stored_replay_free(&r);
    return n;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_shipped_spread PROJECT_ROOT");
        return tap_done();
    }
    const floor_row rows[] = {
        {"roll", 20, 20},            /* touchdown_time 0.35 s; with 0.3 s 19 and 19 */
        {"climb-scheduled", 20, 20}, /* pivot_push_start 0.5; without it 19 and 19, with speed_margin 0.1 10, 13 */
        {"obstacle", 20, 17},        /* at 20 %: a slip on the top beyond the 10 % friction margin */
        {"leverage", 20, 20},        /* tip_clearance 4 mm; with 2 mm 15 and 15 */
    };
    for (size_t k = 0; k < sizeof rows / sizeof rows[0]; k++) {
        const double fr[2] = {0.1, 0.2};
        const int want[2] = {rows[k].at_10, rows[k].at_20};
        for (int j = 0; j < 2; j++) {
            char worst[512];
            const int n = spread_count(argv[1], rows[k].name, fr[j], worst, sizeof worst);
            tap_ok(n >= want[j], "%s: %d of 20 perturbed robots verify at friction +-%.0f %%, mass +-5 %% (at least %d; "
                   "worst %s)", rows[k].name, n, 100 * fr[j], want[j], worst);
        }
    }
    return tap_done();
}
