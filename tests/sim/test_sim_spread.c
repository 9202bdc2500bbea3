/* Robustness sampling: deterministic per (seed, sample), byte-identical results for any number of worker processes,
 * factors within the requested fractions, and a worst case that is a failing sample when there is one. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/spread.h"
#include "synthetic.h"
#include "tap.h"

static synth S;

/* JSON and CSV of one spread run, concatenated into a malloc'd buffer (NULL on failure). */
static char *spread_text(const tldr_sim_spread_settings *sp, tldr_sim_spread_result **keep)
{
    tldr_sim_settings set;
    tldr_sim_settings_default(&set);
    set.settle_s = 0.2;
    tldr_sim_task task;
    synth_task(&S, 0.0, &task);
    tldr_sim_spread_result *res = NULL;
    tldr_error err = {TLDR_OK, ""};
    if (tldr_sim_spread_run(&S.p, &set, &task, sp, synth_setpoints, &S, synth_plan, &S, &res, &err) != TLDR_OK) {
        tap_diag("spread failed: %s", err.msg);
        return NULL;
    }
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    tldr_sim_spread_write_json(res, sp, f, &err);
    fputc('\n', f);
    tldr_sim_spread_write_csv(res, f, &err);
    fclose(f);
    if (keep) *keep = res;
    else tldr_sim_spread_free(res);
    return buf;
}

int main(void)
{
    memset(&S, 0, sizeof S);
    tldr_consistent_params_default(&S.p);
    S.theta0 = 0.12;
    S.v_touch = 0.01;
    S.F_push = 30.0;
    S.zeta_end = 0.30;
    S.v_retract = 0.05;
    S.t_final = 1.6;
    if (!tap_ok(synth_build(&S) == 0, "program fits")) return tap_done();

    tldr_sim_spread_settings sp;
    tldr_sim_spread_settings_default(&sp);
    sp.samples = 8;
    sp.seed = 42;
    sp.friction = 0.2;
    sp.mass = 0.05;
    sp.force = 0.5; /* F_max from 25 N to 75 N against a 30 N push: some samples saturate */
    tldr_sim_spread_result *res = NULL;
    char *one = spread_text(&sp, &res);
    sp.jobs = 2;
    char *two = spread_text(&sp, NULL);
    sp.jobs = 3;
    char *three = spread_text(&sp, NULL);
    if (!tap_ok(one && two && three && res, "spreads ran with 1, 2 and 3 jobs")) return tap_done();
    tap_ok(strcmp(one, two) == 0 && strcmp(one, three) == 0,
           "byte-identical JSON and CSV for 1, 2 and 3 jobs (%zu bytes)", strlen(one));
    int in_range = 1, forces_differ = 0;
    for (int k = 0; k < res->samples; k++) {
        const tldr_sim_spread_sample *s = &res->sample[k];
        const double f[6] = {s->f_mu_s, s->f_mu_t, s->f_mu_E, s->f_mass, s->f_force, s->f_stiffness};
        const double a[6] = {sp.friction, sp.friction, sp.friction, sp.mass, sp.force, sp.stiffness};
        for (int j = 0; j < 6; j++) in_range &= fabs(f[j] - 1.0) <= a[j];
        forces_differ |= s->f_force != res->sample[0].f_force;
        tap_diag("sample %d: friction x(%.3f %.3f %.3f), mass x%.3f, force x%.3f: %s", k, s->f_mu_s, s->f_mu_t,
                 s->f_mu_E, s->f_mass, s->f_force, s->verdict);
    }
    tap_ok(in_range && forces_differ, "every factor within its fraction, and the samples differ");
    tap_ok(res->verified > 0 && res->verified < res->samples,
           "some samples verified, some failed: success rate %.3f (%d of %d)", res->success_rate, res->verified,
           res->samples);
    tap_ok(!res->sample[res->worst].verified && res->sample[res->worst].f_force < 0.65,
           "the worst case is a failing sample with a weak actuator (sample %d, force x%.3f, worst ratio %.2f)",
           res->worst, res->sample[res->worst].f_force, res->sample[res->worst].worst_ratio);
    /* a sample depends on (seed, index) only: perturbing it again gives the same factors */
    tldr_consistent_params rk;
    tldr_sim_settings set, sk;
    tldr_sim_settings_default(&set);
    tldr_sim_spread_sample f;
    tldr_sim_spread_perturb(&S.p, &set, &sp, 5, &rk, &sk, &f, NULL);
    tap_ok(f.f_mu_s == res->sample[5].f_mu_s && f.f_force == res->sample[5].f_force && rk.F_max == S.p.F_max * f.f_force,
           "sample 5 re-derived alone: same factors, F_max %.3f N", rk.F_max);
    sp.seed = 43;
    tldr_sim_spread_perturb(&S.p, &set, &sp, 5, &rk, &sk, &f, NULL);
    tap_ok(f.f_mu_s != res->sample[5].f_mu_s, "another seed draws other factors");
    free(one);
    free(two);
    free(three);
    tldr_sim_spread_free(res);
    return tap_done();
}
