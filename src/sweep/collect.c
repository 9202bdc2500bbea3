/* `sweep collect`: DIR/sweep.csv, DIR/summary.json and the plots from DIR/points alone (docs/sweeps.md,
 * "Outputs"). Whatever ran the points (one run, shards on several machines, a Slurm array), the table is the same. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/atomic_file.h"
#include "core/json.h"
#include "sweep/collect.h"
#include "sweep/sweep_internal.h"

int sweep_row_verification_failed(const sweep_row *r)
{
    return r->status == PT_SOLVED && strncmp(r->sum.verdict, "failed", 6) == 0;
}

static tldr_status gather(const char *dir, const sweep_plan *plan, sweep_row *rows, tldr_error *err)
{
    for (int p = 0; p < plan->npoints; p++) {
        sweep_row *r = &rows[p];
        memset(r, 0, sizeof *r);
        r->sum.objective = r->sum.final_time_s = r->sum.peak_force_N = NAN;
        r->cpu_s = NAN;
        char pdir[4400];
        tldr_status st = sweep_path(pdir, sizeof pdir, err, "%s/points/%s", dir, plan->ids[p]);
        if (st != TLDR_OK) return st;
        pt_outcome o;
        int present = 0;
        if ((st = pt_read_outcome(pdir, &o, &present, err)) != TLDR_OK) return st;
        if (present) r->cpu_s = o.cpu_s;
        if (pt_has_result(pdir)) {
            if ((st = pt_read_summary(pdir, &r->sum, err)) != TLDR_OK) return st;
            r->status = PT_SOLVED;
            snprintf(r->status_text, sizeof r->status_text, "%s", r->sum.status);
            if (present && o.status != PT_SOLVED) r->cpu_s = NAN; /* a failure recorded before a retry solved it */
        } else {
            r->status = present ? o.status : PT_PENDING;
            if (r->status == PT_SOLVED) r->status = PT_PENDING; /* its result set was removed since */
            snprintf(r->status_text, sizeof r->status_text, "%s", pt_status_name(r->status));
            if (r->status == PT_PENDING) r->cpu_s = NAN;
        }
    }
    return TLDR_OK;
}

/* RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled (verdicts have commas). */
static void csv_field(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static void csv_number(FILE *f, const char *fmt, double v)
{
    fputc(',', f);
    if (isfinite(v)) fprintf(f, fmt, v);
}

static void write_csv(FILE *f, const sweep_plan *plan, const sweep_row *rows)
{
    fputs("point", f);
    for (int a = 0; a < plan->naxes; a++) {
        char h[200];
        if (plan->axis[a].unit[0]) snprintf(h, sizeof h, "%s [%s]", plan->axis[a].key, plan->axis[a].unit);
        else snprintf(h, sizeof h, "%s", plan->axis[a].key);
        fputc(',', f);
        csv_field(f, h);
    }
    fputs(",status,objective,objective_unit,final_time [s],peak_force [N],verification,cpu [s]\n", f);
    for (int p = 0; p < plan->npoints; p++) {
        const sweep_row *r = &rows[p];
        csv_field(f, plan->ids[p]);
        for (int a = 0; a < plan->naxes; a++) {
            fputc(',', f);
            csv_field(f, plan->values[p * plan->naxes + a]);
        }
        fputc(',', f);
        csv_field(f, r->status_text);
        csv_number(f, "%.10g", r->sum.objective);
        fputc(',', f);
        csv_field(f, r->sum.objective_unit);
        csv_number(f, "%.10g", r->sum.final_time_s);
        csv_number(f, "%.6g", r->sum.peak_force_N);
        fputc(',', f);
        csv_field(f, r->sum.verdict);
        csv_number(f, "%.3f", r->cpu_s);
        fputc('\n', f);
    }
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void count(const sweep_plan *plan, const sweep_row *rows, tldr_sweep_totals *t, double *median_cpu_s,
                  int *best)
{
    double *cpu = malloc((size_t)plan->npoints * sizeof *cpu);
    int ncpu = 0;
    t->points = plan->npoints;
    *best = -1;
    for (int p = 0; p < plan->npoints; p++) {
        const sweep_row *r = &rows[p];
        switch (r->status) {
        case PT_SOLVED: t->solved++; break;
        case PT_NOT_CONVERGED: t->not_converged++; break;
        case PT_REFUSED: t->refused++; break;
        case PT_ERROR: t->errors++; break;
        case PT_PENDING: t->pending++; break;
        }
        t->verification_failed += sweep_row_verification_failed(r);
        if (isfinite(r->cpu_s)) {
            t->cpu_s += r->cpu_s;
            if (cpu) cpu[ncpu++] = r->cpu_s;
        }
        if (r->status == PT_SOLVED && isfinite(r->sum.objective) &&
            (*best < 0 || r->sum.objective < rows[*best].sum.objective))
            *best = p;
    }
    *median_cpu_s = NAN;
    if (ncpu) {
        qsort(cpu, (size_t)ncpu, sizeof *cpu, cmp_double);
        *median_cpu_s = ncpu % 2 ? cpu[ncpu / 2] : 0.5 * (cpu[ncpu / 2 - 1] + cpu[ncpu / 2]);
    }
    free(cpu);
}

static void write_summary(FILE *f, const sweep_plan *plan, const sweep_row *rows, const tldr_sweep_totals *t,
                          double median_cpu_s, int best)
{
    static const char *const combine[] = {"grid", "zip", "sample"};
    fputs("{\n  \"sweep\": ", f);
    tldr_json_string(f, plan->name);
    fprintf(f, ",\n  \"combine\": \"%s\",\n  \"axes\": [", combine[plan->combine]);
    for (int a = 0; a < plan->naxes; a++) {
        fputs(a ? ", {\"key\": " : "{\"key\": ", f);
        tldr_json_string(f, plan->axis[a].key);
        fputs(", \"unit\": ", f);
        tldr_json_string(f, plan->axis[a].unit);
        fputc('}', f);
    }
    fprintf(f, "],\n  \"points\": %d,\n  \"solved\": %d,\n  \"not_converged\": %d,\n  \"refused\": %d,\n"
               "  \"errors\": %d,\n  \"pending\": %d,\n  \"verification_failed\": %d,\n  \"cpu_s\": ",
            t->points, t->solved, t->not_converged, t->refused, t->errors, t->pending, t->verification_failed);
    tldr_json_number(f, t->cpu_s);
    fputs(",\n  \"cpu_s_median\": ", f);
    tldr_json_number(f, median_cpu_s);
    if (best >= 0) {
        fputs(",\n  \"best\": {\"point\": ", f);
        tldr_json_string(f, plan->ids[best]);
        fputs(", \"objective\": ", f);
        tldr_json_number(f, rows[best].sum.objective);
        fputs(", \"objective_unit\": ", f);
        tldr_json_string(f, rows[best].sum.objective_unit);
        fputs(", \"values\": {", f);
        for (int a = 0; a < plan->naxes; a++) {
            if (a) fputs(", ", f);
            tldr_json_string(f, plan->axis[a].key);
            fputs(": ", f);
            tldr_json_string(f, plan->values[best * plan->naxes + a]);
        }
        fputs("}}", f);
    }
    fputs(",\n  \"files\": [\"sweep.csv\", \"summary.json\"", f);
    for (int k = 0; k < 2; k++)
        if (t->plots[k][0]) fprintf(f, ", \"%s\"", t->plots[k]);
    fputs("]\n}\n", f);
}

static tldr_status write_file(const char *dir, const char *name, const sweep_plan *plan, const sweep_row *rows,
                              const tldr_sweep_totals *t, double median_cpu_s, int best, tldr_error *err)
{
    char path[4400];
    tldr_status st = sweep_path(path, sizeof path, err, "%s/%s", dir, name);
    tldr_atomic_file af;
    if (st == TLDR_OK) st = tldr_atomic_open(&af, path, err);
    if (st != TLDR_OK) return st;
    if (strcmp(name, "sweep.csv") == 0) write_csv(af.fp, plan, rows);
    else write_summary(af.fp, plan, rows, t, median_cpu_s, best);
    return tldr_atomic_commit(&af, err);
}

tldr_status tldr_sweep_collect(const char *dir, tldr_sweep_totals *totals, tldr_error *err)
{
    tldr_sweep_totals local;
    if (!totals) totals = &local;
    memset(totals, 0, sizeof *totals);
    if (!dir) return tldr_error_set(err, TLDR_ERR_INVALID, "tldr_sweep_collect: NULL argument");
    sweep_plan plan;
    tldr_status st = sweep_plan_read(dir, &plan, err);
    if (st != TLDR_OK) return st;
    sweep_row *rows = malloc((size_t)plan.npoints * sizeof *rows);
    if (!rows) st = tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory");
    if (st == TLDR_OK) st = gather(dir, &plan, rows, err);
    double median_cpu_s = NAN;
    int best = -1;
    snprintf(totals->name, sizeof totals->name, "%s", plan.name);
    if (st == TLDR_OK) {
        count(&plan, rows, totals, &median_cpu_s, &best);
        st = write_file(dir, "sweep.csv", &plan, rows, totals, median_cpu_s, best, err);
    }
    if (st == TLDR_OK) st = sweep_plots_write(&plan, rows, dir, totals->plots, err);
    if (st == TLDR_OK) st = write_file(dir, "summary.json", &plan, rows, totals, median_cpu_s, best, err);
    free(rows);
    sweep_plan_free(&plan);
    return st;
}
