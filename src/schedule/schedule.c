/* The schedule type (schedule.h). */
#include "schedule/schedule.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct phase_map {
    const tldr_model *model;
    int *index; /* per column: the index in the model's kind, or -1 */
} phase_map;

struct tldr_schedule {
    const tldr_solution *sol;
    int ncols, cap;
    tldr_schedule_column *cols;
    phase_map *phases;
    double *x, *u, *y; /* evaluation buffers, sized for the largest phase */
};

void tldr_schedule_free(tldr_schedule *s)
{
    if (!s) return;
    for (int p = 0; s->phases && p < s->sol->nphases; p++) free(s->phases[p].index);
    free(s->phases);
    free(s->cols);
    free(s->x);
    free(s);
}

static int model_count(const tldr_model *m, tldr_var_kind kind)
{
    return kind == TLDR_VAR_STATE ? m->nx : kind == TLDR_VAR_CONTROL ? m->nu : m->nc;
}

static int find_col(const tldr_schedule *s, const char *name)
{
    for (int j = 0; j < s->ncols; j++)
        if (strcmp(s->cols[j].name, name) == 0) return j;
    return -1;
}

static tldr_status add_columns(tldr_schedule *s, tldr_var_kind kind, tldr_error *err)
{
    for (int p = 0; p < s->sol->nphases; p++) {
        const tldr_model *m = s->phases[p].model;
        for (int i = 0; i < model_count(m, kind); i++) {
            const tldr_var_info vi = m->ops->var_info(m, kind, i);
            const int j = find_col(s, vi.name);
            if (j >= 0) {
                if (s->cols[j].kind != kind || strcmp(s->cols[j].unit, vi.unit) != 0)
                    return tldr_error_set(err, TLDR_ERR_INVALID, "schedule: %s is a %s [%s] in one phase and another "
                                          "kind or unit in phase %d", vi.name, kind == TLDR_VAR_STATE ? "state" :
                                          kind == TLDR_VAR_CONTROL ? "control" : "output", s->cols[j].unit, p);
                continue;
            }
            if (s->ncols == s->cap) {
                int cap = s->cap ? 2 * s->cap : 64;
                tldr_schedule_column *nc = realloc(s->cols, sizeof *nc * (size_t)cap);
                if (!nc) return tldr_error_set(err, TLDR_ERR_NOMEM, "schedule: out of memory");
                s->cols = nc;
                s->cap = cap;
            }
            tldr_schedule_column *c = &s->cols[s->ncols++];
            snprintf(c->name, sizeof c->name, "%s", vi.name);
            snprintf(c->unit, sizeof c->unit, "%s", vi.unit);
            c->kind = kind;
        }
    }
    return TLDR_OK;
}

tldr_status tldr_schedule_create(tldr_schedule **out, const tldr_ocp *ocp, const tldr_solution *sol, tldr_error *err)
{
    *out = NULL;
    if (tldr_ocp_num_phases(ocp) != sol->nphases)
        return tldr_error_set(err, TLDR_ERR_INVALID, "schedule: the solution has %d phases, the ocp %d", sol->nphases,
                              tldr_ocp_num_phases(ocp));
    tldr_schedule *s = calloc(1, sizeof *s);
    if (!s) return tldr_error_set(err, TLDR_ERR_NOMEM, "schedule: out of memory");
    s->sol = sol;
    s->phases = calloc((size_t)sol->nphases, sizeof *s->phases);
    tldr_status st = s->phases ? TLDR_OK : tldr_error_set(err, TLDR_ERR_NOMEM, "schedule: out of memory");
    int nx = 1, nu = 1, nc = 1;
    for (int p = 0; p < sol->nphases && st == TLDR_OK; p++) {
        const tldr_model *m = tldr_ocp_phase_const(ocp, p)->model;
        s->phases[p].model = m;
        if (m->nx > nx) nx = m->nx;
        if (m->nu > nu) nu = m->nu;
        if (m->nc > nc) nc = m->nc;
    }
    for (int kind = TLDR_VAR_STATE; kind <= TLDR_VAR_OUTPUT && st == TLDR_OK; kind++)
        st = add_columns(s, (tldr_var_kind)kind, err);
    for (int p = 0; p < sol->nphases && st == TLDR_OK; p++) {
        phase_map *pm = &s->phases[p];
        pm->index = malloc(sizeof(int) * (size_t)(s->ncols + 1));
        if (!pm->index) {
            st = tldr_error_set(err, TLDR_ERR_NOMEM, "schedule: out of memory");
            break;
        }
        for (int j = 0; j < s->ncols; j++)
            pm->index[j] = tldr_model_find(pm->model, s->cols[j].kind, s->cols[j].name);
    }
    if (st == TLDR_OK) {
        s->x = malloc(sizeof(double) * (size_t)(nx + nu + nx + nc)); /* x, u, y = [f; c] */
        if (!s->x) st = tldr_error_set(err, TLDR_ERR_NOMEM, "schedule: out of memory");
        else {
            s->u = s->x + nx;
            s->y = s->u + nu;
        }
    }
    if (st != TLDR_OK) {
        tldr_schedule_free(s);
        return st;
    }
    *out = s;
    return TLDR_OK;
}

const tldr_solution *tldr_schedule_solution(const tldr_schedule *s) { return s->sol; }
int tldr_schedule_ncolumns(const tldr_schedule *s) { return s->ncols; }
const tldr_schedule_column *tldr_schedule_column_info(const tldr_schedule *s, int col)
{
    return col >= 0 && col < s->ncols ? &s->cols[col] : NULL;
}
int tldr_schedule_find(const tldr_schedule *s, const char *name) { return find_col(s, name); }
int tldr_schedule_findf(const tldr_schedule *s, const char *fmt, int i)
{
    char name[64];
    snprintf(name, sizeof name, fmt, i);
    return find_col(s, name);
}
int tldr_schedule_nphases(const tldr_schedule *s) { return s->sol->nphases; }
int tldr_schedule_npoints(const tldr_schedule *s, int phase) { return s->sol->phases[phase].npoints; }
double tldr_schedule_time(const tldr_schedule *s, int phase, int point) { return s->sol->phases[phase].t[point]; }
int tldr_schedule_has(const tldr_schedule *s, int phase, int col) { return s->phases[phase].index[col] >= 0; }
const tldr_model *tldr_schedule_model(const tldr_schedule *s, int phase) { return s->phases[phase].model; }

double tldr_schedule_value(const tldr_schedule *s, int phase, int q, int col)
{
    const int i = s->phases[phase].index[col];
    if (i < 0) return NAN;
    const tldr_phase_solution *ps = &s->sol->phases[phase];
    switch (s->cols[col].kind) {
    case TLDR_VAR_STATE: return ps->x[(size_t)q * ps->nx + i];
    case TLDR_VAR_CONTROL: return ps->u[(size_t)q * ps->nu + i];
    default: return ps->c[(size_t)q * ps->nc + i];
    }
}

static tldr_status fill(tldr_schedule *s, int p, double *values, tldr_error *err)
{
    const phase_map *pm = &s->phases[p];
    const tldr_model *m = pm->model;
    tldr_status st = m->ops->eval(m, s->x, s->u, s->y, err);
    if (st != TLDR_OK) return st;
    for (int j = 0; j < s->ncols; j++) {
        const int i = pm->index[j];
        values[j] = i < 0 ? NAN : s->cols[j].kind == TLDR_VAR_STATE ? s->x[i]
                  : s->cols[j].kind == TLDR_VAR_CONTROL             ? s->u[i]
                                                                    : s->y[m->nx + i];
    }
    return TLDR_OK;
}

tldr_status tldr_schedule_eval(tldr_schedule *s, double t_s, double *values, int *phase, tldr_error *err)
{
    int p = 0;
    tldr_status st = tldr_solution_eval(s->sol, t_s, &p, s->x, s->u, err);
    if (st != TLDR_OK) return st;
    if (phase) *phase = p;
    return fill(s, p, values, err);
}

tldr_status tldr_schedule_eval_phase(tldr_schedule *s, int p, double t_s, double *values, tldr_error *err)
{
    if (p < 0 || p >= s->sol->nphases) return tldr_error_set(err, TLDR_ERR_INVALID, "schedule: no phase %d", p);
    tldr_status st = tldr_solution_eval_phase(s->sol, p, t_s, s->x, s->u, err);
    if (st != TLDR_OK) return st;
    return fill(s, p, values, err);
}
