/* plan.json: writing it from a sweep, reading it back; see plan.h. */
#include "sweep/plan.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/json.h"
#include "sweep/json_read.h"
#include "sweep/sweep_internal.h"

static const char *const combine_names[] = {"grid", "zip", "sample"};

tldr_status sweep_plan_text(const tldr_sweep *sw, char **text, size_t *len, tldr_error *err)
{
    FILE *f = open_memstream(text, len);
    if (!f) return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory");
    fputs("{\n  \"sweep\": ", f);
    tldr_json_string(f, sw->name);
    fprintf(f, ",\n  \"combine\": \"%s\",\n  \"axes\": [", combine_names[sw->combine]);
    for (int a = 0; a < sw->naxes; a++) {
        const sweep_axis *ax = &sw->axis[a];
        fprintf(f, "%s\n    {\"key\": ", a ? "," : "");
        tldr_json_string(f, ax->key);
        fputs(", \"unit\": ", f);
        tldr_json_string(f, ax->unit);
        fputs(", \"values\": [", f);
        const int listed = !(sw->combine == TLDR_SWEEP_SAMPLE && ax->is_range);
        for (int k = 0; listed && k < ax->nvalues; k++) {
            if (k) fputs(", ", f);
            tldr_json_string(f, ax->values[k].text);
        }
        fputs("]}", f);
    }
    fprintf(f, "\n  ],\n  \"points\": [");
    for (int p = 0; p < sw->npoints; p++) {
        fprintf(f, "%s\n    {\"id\": \"%s\", \"values\": [", p ? "," : "", tldr_sweep_point_id(sw, p));
        for (int a = 0; a < sw->naxes; a++) {
            if (a) fputs(", ", f);
            tldr_json_string(f, tldr_sweep_value(sw, p, a));
        }
        fputs("]}", f);
    }
    fputs("\n  ]\n}\n", f);
    if (fclose(f) != 0 || !*text) {
        free(*text);
        *text = NULL;
        return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory");
    }
    return TLDR_OK;
}

void sweep_plan_free(sweep_plan *plan)
{
    for (int a = 0; a < plan->naxes; a++) {
        for (int k = 0; k < plan->axis[a].nvalues; k++) free(plan->axis[a].values[k]);
        free(plan->axis[a].values);
    }
    for (int p = 0; plan->ids && p < plan->npoints; p++) free(plan->ids[p]);
    for (long k = 0; plan->values && k < (long)plan->npoints * plan->naxes; k++) free(plan->values[k]);
    free(plan->ids);
    free(plan->values);
    memset(plan, 0, sizeof *plan);
}

static char *dup_string(const sj_value *v) { return v && v->kind == SJ_STRING ? strdup(v->string) : NULL; }

static tldr_status bad(const char *path, const char *what, tldr_error *err)
{
    return tldr_error_set(err, TLDR_ERR_INPUT, "%s: not a sweep plan (%s)", path, what);
}

static tldr_status read_axes(const sj_value *axes, const char *path, sweep_plan *plan, tldr_error *err)
{
    if (!axes || axes->kind != SJ_ARRAY || axes->n == 0 || axes->n > TLDR_SWEEP_MAX_AXES) return bad(path, "axes", err);
    for (size_t a = 0; a < axes->n; a++) {
        const sj_value *ax = &axes->items[a];
        const char *key = sj_get_string(ax, "key"), *unit = sj_get_string(ax, "unit");
        const sj_value *values = sj_get(ax, "values");
        if (!key || !values || values->kind != SJ_ARRAY) return bad(path, "an axis without key or values", err);
        sweep_plan_axis *pa = &plan->axis[plan->naxes++];
        snprintf(pa->key, sizeof pa->key, "%s", key);
        snprintf(pa->unit, sizeof pa->unit, "%s", unit ? unit : "");
        pa->values = calloc(values->n + 1, sizeof *pa->values);
        if (!pa->values) return tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory", path);
        for (size_t k = 0; k < values->n; k++) {
            if (!(pa->values[k] = dup_string(&values->items[k]))) return bad(path, "an axis value", err);
            pa->nvalues++;
        }
    }
    return TLDR_OK;
}

static tldr_status read_points(const sj_value *points, const char *path, sweep_plan *plan, tldr_error *err)
{
    if (!points || points->kind != SJ_ARRAY || points->n == 0 || points->n > TLDR_SWEEP_MAX_POINTS)
        return bad(path, "points", err);
    plan->ids = calloc(points->n, sizeof *plan->ids);
    plan->values = calloc(points->n * (size_t)plan->naxes, sizeof *plan->values);
    if (!plan->ids || !plan->values) return tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory", path);
    for (size_t p = 0; p < points->n; p++) {
        const sj_value *pt = &points->items[p], *values = sj_get(pt, "values");
        plan->npoints = (int)p + 1;
        plan->ids[p] = dup_string(sj_get(pt, "id"));
        if (!plan->ids[p] || strchr(plan->ids[p], '/') || plan->ids[p][0] == '.' || !values ||
            values->kind != SJ_ARRAY || values->n != (size_t)plan->naxes)
            return bad(path, "a point without id or with the wrong number of values", err);
        for (int a = 0; a < plan->naxes; a++)
            if (!(plan->values[p * (size_t)plan->naxes + (size_t)a] = dup_string(&values->items[a])))
                return bad(path, "a point value", err);
    }
    return TLDR_OK;
}

tldr_status sweep_plan_read(const char *dir, sweep_plan *plan, tldr_error *err)
{
    memset(plan, 0, sizeof *plan);
    char path[4200];
    tldr_status st = sweep_path(path, sizeof path, err, "%s/points/plan.json", dir);
    char *text = NULL;
    int missing = 0;
    if (st == TLDR_OK) st = sweep_read_small(path, &text, &missing, err);
    if (st != TLDR_OK) return st;
    if (missing)
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s is not a sweep's folder (it has no points/plan.json; "
                              "`tldropt sweep run` makes one)", dir);
    sj_value *v = NULL;
    st = sj_parse(text, path, &v, err);
    free(text);
    if (st != TLDR_OK) return st;
    const char *name = sj_get_string(v, "sweep"), *combine = sj_get_string(v, "combine");
    if (!name || !combine) st = bad(path, "no sweep name or combine", err);
    if (st == TLDR_OK) {
        snprintf(plan->name, sizeof plan->name, "%s", name);
        int c = -1;
        for (int i = 0; i < 3; i++)
            if (strcmp(combine, combine_names[i]) == 0) c = i;
        if (c < 0) st = bad(path, "combine", err);
        plan->combine = (tldr_sweep_combine)(c < 0 ? 0 : c);
    }
    if (st == TLDR_OK) st = read_axes(sj_get(v, "axes"), path, plan, err);
    if (st == TLDR_OK) st = read_points(sj_get(v, "points"), path, plan, err);
    sj_free(v);
    if (st != TLDR_OK) sweep_plan_free(plan);
    return st;
}
