/* `tldropt simulate`: a stored schedule replayed through the plant, once or on a spread of perturbed robots. */
#include "app/app.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

#include "app/stored.h"
#include "core/json.h"
#include "core/result_set.h"
#include "report/export_plan.h"
#include "report/verification.h"

/* "friction=0.2,mass=0.05" onto the spread settings. */
static tldr_status parse_spread(const char *text, tldr_sim_spread_settings *s, tldr_error *err)
{
    char buf[512];
    if (snprintf(buf, sizeof buf, "%s", text) >= (int)sizeof buf)
        return tldr_error_set(err, TLDR_ERR_INPUT, "--spread: too long");
    for (char *item = strtok(buf, ","); item; item = strtok(NULL, ",")) {
        char *eq = strchr(item, '=');
        if (!eq) return tldr_error_set(err, TLDR_ERR_INPUT, "--spread: '%s' is not name=fraction", item);
        *eq = '\0';
        tldr_status st = tldr_sim_spread_settings_set(s, item, eq + 1, err);
        if (st != TLDR_OK) return tldr_error_prefix(err, "--spread: ");
    }
    return TLDR_OK;
}

/* Writes the files of a replay (and its spread) as one set into dir. */
static tldr_status write_set(const char *dir, const tldr_stored *s, const tldr_sim *sim,
                             const tldr_sim_spread_result *spread, const tldr_sim_spread_settings *ss, tldr_error *err)
{
    tldr_result_set *rs = NULL;
    tldr_status st = tldr_result_set_begin(&rs, dir, err);
    FILE *f = NULL;
    if (st == TLDR_OK && (st = tldr_result_set_open(rs, "simulation.csv", &f, err)) == TLDR_OK) {
        st = tldr_sim_write_csv(sim, f, err);
        const tldr_status c = tldr_result_set_close(rs, f, err);
        if (st == TLDR_OK) st = c;
    }
    if (st == TLDR_OK && (st = tldr_result_set_open(rs, "verify.svg", &f, err)) == TLDR_OK) {
        st = tldr_sim_plot_write(sim, f, s->task->info.name, err);
        const tldr_status c = tldr_result_set_close(rs, f, err);
        if (st == TLDR_OK) st = c;
    }
    if (st == TLDR_OK && (st = tldr_result_set_open(rs, "summary.json", &f, err)) == TLDR_OK) {
        fputs("{\n  \"problem\": ", f);
        tldr_json_string(f, s->task->info.name);
        fputs(",\n  \"schedule\": ", f);
        tldr_json_string(f, s->dir);
        fputs(",\n  ", f);
        st = tldr_sim_write_verification_json(sim, f, err);
        if (st == TLDR_OK && spread) {
            fputs(",\n  ", f);
            st = tldr_sim_spread_write_json(spread, ss, f, err);
        }
        fputs("\n}\n", f);
        const tldr_status c = tldr_result_set_close(rs, f, err);
        if (st == TLDR_OK) st = c;
    }
    if (st == TLDR_OK && spread && (st = tldr_result_set_open(rs, "spread.csv", &f, err)) == TLDR_OK) {
        st = tldr_sim_spread_write_csv(spread, f, err);
        const tldr_status c = tldr_result_set_close(rs, f, err);
        if (st == TLDR_OK) st = c;
    }
    if (st == TLDR_OK) return tldr_result_set_commit(&rs, err);
    tldr_result_set_abort(&rs);
    return st;
}

tldr_status tldr_app_simulate(const char *path, const tldr_app_simulate_options *opt, tldr_error *err)
{
    tldr_stored s;
    tldr_status st = tldr_stored_load(&s, path, opt ? opt->schedule_dir : NULL, err);
    tldr_sim_settings sim_settings;
    tldr_sim_spread_settings spread;
    char out[4200] = "";
    if (st == TLDR_OK) st = tldr_app_sim_settings(&s.problem, &sim_settings, &spread, err);
    if (st == TLDR_OK && !s.task->has_rods)
        st = tldr_error_set(err, TLDR_ERR_INPUT, "%s: model %s has no rods to replay", path, s.task->info.model_kind);
    const int spreading = opt && (opt->spread || opt->samples || opt->seed || opt->jobs);
    if (st == TLDR_OK && opt && opt->spread) st = parse_spread(opt->spread, &spread, err);
    if (st == TLDR_OK && opt && opt->samples) st = tldr_sim_spread_settings_set(&spread, "samples", opt->samples, err);
    if (st == TLDR_OK && opt && opt->seed) st = tldr_sim_spread_settings_set(&spread, "seed", opt->seed, err);
    if (st == TLDR_OK && opt && opt->jobs) st = tldr_sim_spread_settings_set(&spread, "jobs", opt->jobs, err);
    if (st == TLDR_OK) {
        if (snprintf(out, sizeof out, "%s", opt && opt->outdir ? opt->outdir : "") >= (int)sizeof out)
            st = tldr_error_set(err, TLDR_ERR_INPUT, "-o: path too long");
        if (!out[0]) snprintf(out, sizeof out, "%s/simulation", s.dir);
        if (st == TLDR_OK) st = tldr_output_dir_check(out, err);
    }
    /* the setpoints are what the firmware plays: the export table at the problem's settings, through the player */
    tldr_export_settings es;
    tldr_app_export_settings(&s.problem, &es);
    tldr_export_plan *plan = NULL;
    tldr_export_table *table = NULL;
    tldr_verification *v = NULL;
    tldr_sim_spread_result *sr = NULL;
    if (st == TLDR_OK) st = tldr_export_plan_create(&plan, s.task, s.schedule, err);
    if (st == TLDR_OK) st = tldr_export_build(&table, tldr_export_plan_source(plan), &es, err);
    const clock_t c0 = clock();
    if (st == TLDR_OK) st = tldr_verification_create(&v, s.task, s.schedule, table, &sim_settings, err);
    if (st == TLDR_OK) st = tldr_verification_run(v, err);
    const double replay_s = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (st == TLDR_OK && spreading) st = tldr_verification_spread(v, &spread, &sr, err);
    if (st == TLDR_OK) st = write_set(out, &s, tldr_verification_sim(v), sr, &spread, err);
    if (st == TLDR_OK && opt && opt->out) {
        const tldr_sim_verification *ver = tldr_sim_get_verification(tldr_verification_sim(v));
        fprintf(opt->out, "%s: %s (replay %.2f s CPU)\n", s.task->info.name, ver->verdict, replay_s);
        if (sr)
            fprintf(opt->out, "spread: %d of %d samples verified (%.0f%%; friction +-%g, mass +-%g, force +-%g, "
                    "stiffness +-%g, seed %llu); worst: sample %d, %s (%.2f s CPU in all)\n",
                    sr->verified, sr->samples, 100.0 * sr->success_rate, spread.friction, spread.mass, spread.force,
                    spread.stiffness, (unsigned long long)spread.seed, sr->worst, sr->sample[sr->worst].verdict,
                    sr->cpu_s);
        fprintf(opt->out, "wrote %s/ (simulation.csv, verify.svg, summary.json%s)\n", out, sr ? ", spread.csv" : "");
    }
    tldr_sim_spread_free(sr);
    tldr_verification_free(v);
    tldr_export_table_free(table);
    tldr_export_plan_free(plan);
    tldr_stored_free(&s);
    return st;
}
