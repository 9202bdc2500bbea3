/* The firmware table of the shipped climb does not push with a rod whose tip the plan has in the air: where a tip is
 * above the ground at one collocation point (gap > TLDR_TOUCHDOWN_GAP_M) and pushes on it at the next, the force
 * feed-forward stays at the airborne value over that interval and steps at the landing point, an event of the table
 * (report/export_plan.c). The trapezoid interpolant would ramp the contact force in while the tip is still in the
 * air. Checked on the committed results/obstacle schedule, through the export's source and through the player. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "stored_replay.h"
#include "report/rod_usage.h"
#include "tap.h"

static int has_event(const tldr_export_source *src, double t_s)
{
    for (int e = 0; e < src->nevents; e++)
        if (src->event_t_s[e] == t_s) return 1;
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        tap_ok(0, "usage: test_touchdown_hold PROJECT_ROOT");
        return tap_done();
    }
    tldr_error err = {0};
    stored_replay r;
    tldr_status st = stored_replay_open(&r, argv[1], "obstacle", &err);
    tldr_player player = {0};
    if (!tap_ok(st == TLDR_OK && tldr_player_init(&player, tldr_export_table_player(r.table)) == TLDR_PLAYER_OK,
                "the committed obstacle schedule loads, and its export plan and table build (%s)", err.msg)) {
        stored_replay_free(&r);
        return tap_done();
    }
    const tldr_export_plan *plan = r.plan;
    const tldr_export_table *table = r.table;
    const tldr_export_source *src = tldr_export_plan_source(plan);
    const double f_lsb_N = tldr_export_table_player(table)->f_lsb_uN * 1e-6;
    const int K = r.s.task->rods.K;
    const double contact_N = 1e-3 * r.s.task->rods.M * r.s.task->rods.g;
    int holds = 0, held = 0, stepped = 0, evented = 0, played = 0, airborne = 0;
    double worst_play_N = 0.0;
    for (int i = 0; i < K; i++) {
        const int ig = tldr_schedule_findf(r.s.schedule, "gap_%d", i), iF = tldr_schedule_findf(r.s.schedule, "F_%d", i);
        const int il = tldr_schedule_findf(r.s.schedule, "lambda_%d", i);
        for (int ph = 0; ph < tldr_schedule_nphases(r.s.schedule) && ig >= 0; ph++) {
            for (int q = 0; q + 1 < tldr_schedule_npoints(r.s.schedule, ph); q++) {
                if (!(tldr_schedule_value(r.s.schedule, ph, q, ig) > TLDR_TOUCHDOWN_GAP_M &&
                      tldr_schedule_value(r.s.schedule, ph, q + 1, ig) <= TLDR_TOUCHDOWN_GAP_M &&
                      tldr_schedule_value(r.s.schedule, ph, q + 1, il) > contact_N))
                    continue;
                holds++;
                const double t0 = tldr_schedule_time(r.s.schedule, ph, q), t1 = tldr_schedule_time(r.s.schedule, ph, q + 1);
                const double F0 = tldr_schedule_value(r.s.schedule, ph, q, iF);
                /* at a phase's last point the right-hand side is the next phase's first */
                const int next = q + 2 == tldr_schedule_npoints(r.s.schedule, ph) && ph + 1 < tldr_schedule_nphases(r.s.schedule);
                const double F1 = next ? tldr_schedule_value(r.s.schedule, ph + 1, 0, iF)
                                       : tldr_schedule_value(r.s.schedule, ph, q + 1, iF);
                int ok_hold = 1, ok_air = 1;
                for (int k = 1; k < 10; k++) {
                    tldr_export_sample x;
                    if (src->eval(src->ctx, t0 + (t1 - t0) * k / 10.0, 1, &x, &err) != TLDR_OK) ok_hold = 0;
                    ok_hold &= x.force_N[i] == F0;
                    ok_air &= !x.contact[i];
                }
                tldr_export_sample before, after;
                const int ok_ends = src->eval(src->ctx, t1, -1, &before, &err) == TLDR_OK &&
                                    src->eval(src->ctx, t1, 1, &after, &err) == TLDR_OK;
                held += ok_hold;
                airborne += ok_air;
                stepped += ok_ends && before.force_N[i] == F0 && fabs(after.force_N[i] - F1) < 1e-9 * (1 + fabs(F1));
                evented += has_event(src, t1);
                /* the player, as the firmware and the replay read it, half way through the interval */
                const double tm = 0.5 * (t0 + t1);
                tldr_player_output out;
                if (tldr_player_step(&player, (uint32_t)lround((tm - src->t0_s) * 1e6), &out) == TLDR_PLAYER_OK) {
                    const double dev = fabs(out.f_mN[i] * 1e-3 - F0);
                    worst_play_N = fmax(worst_play_N, dev);
                    played += dev <= 2.0 * f_lsb_N + 1e-3;
                }
            }
        }
    }
    tap_ok(holds >= 1, "the obstacle plan has tips that land from the air with a push at the landing point (%d)", holds);
    tap_ok(held == holds, "the force feed-forward holds the airborne value over each such interval (%d of %d)", held,
           holds);
    tap_ok(airborne == holds, "the contact flag stays off over the interval (%d of %d)", airborne, holds);
    tap_ok(stepped == holds, "it steps to the plan's force at the landing point (%d of %d)", stepped, holds);
    tap_ok(evented == holds, "each landing point is an event of the table (%d of %d)", evented, holds);
    tap_ok(played == holds, "the player gives the airborne force half way (%d of %d, worst %.4f N, lsb %.4f N)", played,
           holds, worst_play_N, f_lsb_N);
    stored_replay_free(&r);
    return tap_done();
}
