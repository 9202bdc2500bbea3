/* schedule.csv -> tldr_solution (solution_csv.h). */
#include "schedule/solution_csv.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_LINE = 1 << 16, MAX_COLS = 2048 };

/* Splits a line at commas in place; empty cells stay empty strings. */
static int split(char *line, char **cell, int max)
{
    int n = 0;
    char *p = line;
    for (;;) {
        if (n < max) cell[n] = p;
        n++;
        char *c = strchr(p, ',');
        if (!c) break;
        *c = '\0';
        p = c + 1;
    }
    return n;
}

typedef struct csv_data {
    int ncols;
    char (*name)[64];     /* "theta [rad]" */
    int rows, cap;
    double *t;
    int *phase;
    double *v;            /* rows * ncols, NAN where empty */
} csv_data;

static void csv_free(csv_data *d)
{
    free(d->name);
    free(d->t);
    free(d->phase);
    free(d->v);
}

static tldr_status read_all(FILE *f, const char *path, csv_data *d, tldr_error *err)
{
    memset(d, 0, sizeof *d);
    char *line = malloc(MAX_LINE), **cell = malloc(sizeof(char *) * MAX_COLS);
    tldr_status st = line && cell ? TLDR_OK : tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory", path);
    if (st == TLDR_OK && !fgets(line, MAX_LINE, f)) st = tldr_error_set(err, TLDR_ERR_INPUT, "%s: empty file", path);
    if (st == TLDR_OK) {
        line[strcspn(line, "\r\n")] = '\0';
        d->ncols = split(line, cell, MAX_COLS) - 2;
        if (d->ncols < 1 || d->ncols > MAX_COLS - 2 || strcmp(cell[0], "t [s]") != 0 || strcmp(cell[1], "phase") != 0)
            st = tldr_error_set(err, TLDR_ERR_INPUT, "%s:1: not a schedule.csv (its header starts \"t [s],phase\")",
                                path);
        else if (!(d->name = malloc(sizeof *d->name * (size_t)d->ncols)))
            st = tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory", path);
        for (int j = 0; st == TLDR_OK && j < d->ncols; j++) snprintf(d->name[j], sizeof d->name[j], "%s", cell[j + 2]);
    }
    for (int lineno = 2; st == TLDR_OK && fgets(line, MAX_LINE, f); lineno++) {
        line[strcspn(line, "\r\n")] = '\0';
        if (!line[0]) continue;
        if (split(line, cell, MAX_COLS) != d->ncols + 2) {
            st = tldr_error_set(err, TLDR_ERR_INPUT, "%s:%d: %d fields expected", path, lineno, d->ncols + 2);
            break;
        }
        if (d->rows == d->cap) {
            const int cap = d->cap ? 2 * d->cap : 256;
            double *t = realloc(d->t, sizeof(double) * (size_t)cap);
            if (t) d->t = t;
            int *ph = realloc(d->phase, sizeof(int) * (size_t)cap);
            if (ph) d->phase = ph;
            double *v = realloc(d->v, sizeof(double) * (size_t)cap * (size_t)d->ncols);
            if (v) d->v = v;
            if (!t || !ph || !v) {
                st = tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory (%d rows)", path, cap);
                break;
            }
            d->cap = cap;
        }
        char *end;
        d->t[d->rows] = strtod(cell[0], &end);
        d->phase[d->rows] = (int)strtol(cell[1], NULL, 10);
        for (int j = 0; j < d->ncols; j++) {
            const char *c = cell[j + 2];
            d->v[(size_t)d->rows * d->ncols + j] = c[0] ? strtod(c, NULL) : NAN;
        }
        d->rows++;
    }
    free(line);
    free(cell);
    if (st != TLDR_OK) csv_free(d);
    return st;
}

/* Column of a model variable by "name [unit]". */
static int column_of(const csv_data *d, const tldr_model *m, tldr_var_kind kind, int i)
{
    const tldr_var_info vi = m->ops->var_info(m, kind, i);
    char want[64];
    snprintf(want, sizeof want, "%s [%s]", vi.name, vi.unit);
    for (int j = 0; j < d->ncols; j++)
        if (strcmp(d->name[j], want) == 0) return j;
    return -1;
}

static tldr_status fill_phase(const csv_data *d, const tldr_model *m, int p, int first, int np, tldr_transcription tr,
                              const char *path, tldr_phase_solution *ps, tldr_error *err)
{
    const int nx = m->nx, nu = m->nu, nc = m->nc;
    const int N = tr == TLDR_HERMITE_SIMPSON ? (np - 1) / 2 : np - 1;
    if (N < 1 || (tr == TLDR_HERMITE_SIMPSON && np % 2 == 0))
        return tldr_error_set(err, TLDR_ERR_INPUT, "%s: phase %d has %d points, which is no %s mesh", path, p, np,
                              tr == TLDR_HERMITE_SIMPSON ? "Hermite-Simpson" : "trapezoid");
    ps->nx = nx, ps->nu = nu, ps->nc = nc, ps->intervals = N, ps->npoints = np;
    double *b = malloc(sizeof(double) * ((size_t)np * (size_t)(1 + 2 * nx + nu + nc) + (size_t)N + 1));
    if (!b) return tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory", path);
    ps->t = b;
    ps->x = ps->t + np;
    ps->u = ps->x + (size_t)np * nx;
    ps->c = ps->u + (size_t)np * nu;
    ps->xdot = ps->c + (size_t)np * nc;
    ps->mesh = ps->xdot + (size_t)np * nx;
    ps->t0_s = d->t[first];
    ps->duration_s = d->t[first + np - 1] - d->t[first];
    if (!(ps->duration_s > 0)) return tldr_error_set(err, TLDR_ERR_INPUT, "%s: phase %d has no duration", path, p);
    const int stride = tr == TLDR_HERMITE_SIMPSON ? 2 : 1;
    for (int k = 0; k <= N; k++) ps->mesh[k] = (d->t[first + stride * k] - ps->t0_s) / ps->duration_s;
    ps->mesh[0] = 0.0;
    ps->mesh[N] = 1.0;
    for (int k = 0; k < N; k++)
        if (!(ps->mesh[k + 1] > ps->mesh[k]))
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s: phase %d: point times do not increase", path, p);
    int colx[1024], colu[1024];
    if (nx > 1024 || nu > 1024) return tldr_error_set(err, TLDR_ERR_INVALID, "%s: model too large", path);
    for (int i = 0; i < nx; i++)
        if ((colx[i] = column_of(d, m, TLDR_VAR_STATE, i)) < 0)
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s: no column %s of phase %d's model: the file is the "
                                  "schedule of another problem", path, m->ops->var_info(m, TLDR_VAR_STATE, i).name, p);
    for (int i = 0; i < nu; i++)
        if ((colu[i] = column_of(d, m, TLDR_VAR_CONTROL, i)) < 0)
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s: no column %s of phase %d's model: the file is the "
                                  "schedule of another problem", path, m->ops->var_info(m, TLDR_VAR_CONTROL, i).name, p);
    double *y = malloc(sizeof(double) * (size_t)(nx + nc + 1));
    if (!y) return tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory", path);
    tldr_status st = TLDR_OK;
    for (int q = 0; q < np && st == TLDR_OK; q++) {
        const double *row = d->v + (size_t)(first + q) * d->ncols;
        double *x = ps->x + (size_t)q * nx, *u = ps->u + (size_t)q * nu;
        ps->t[q] = d->t[first + q];
        for (int i = 0; i < nx; i++) x[i] = row[colx[i]];
        for (int i = 0; i < nu; i++) u[i] = row[colu[i]];
        for (int i = 0; i < nx && st == TLDR_OK; i++)
            if (!isfinite(x[i])) st = tldr_error_set(err, TLDR_ERR_INPUT, "%s: phase %d point %d: state %d is empty", path, p, q, i);
        if (st == TLDR_OK) st = m->ops->eval(m, x, u, y, err);
        if (st == TLDR_OK) {
            memcpy(ps->xdot + (size_t)q * nx, y, sizeof(double) * (size_t)nx);
            if (nc) memcpy(ps->c + (size_t)q * nc, y + nx, sizeof(double) * (size_t)nc);
        }
    }
    free(y);
    return st;
}

tldr_status tldr_solution_read_csv(const tldr_ocp *ocp, FILE *f, const char *path, tldr_solution *sol,
                                   tldr_error *err)
{
    memset(sol, 0, sizeof *sol);
    csv_data d;
    tldr_status st = read_all(f, path, &d, err);
    if (st != TLDR_OK) return st;
    const int nphases = tldr_ocp_num_phases(ocp);
    sol->phases = calloc((size_t)nphases, sizeof *sol->phases);
    if (!sol->phases) st = tldr_error_set(err, TLDR_ERR_NOMEM, "%s: out of memory", path);
    sol->transcription = tldr_ocp_transcription(ocp);
    int row = 0;
    for (int p = 0; p < nphases && st == TLDR_OK; p++) {
        const int first = row;
        while (row < d.rows && d.phase[row] == p) row++;
        sol->nphases = p + 1;
        st = fill_phase(&d, tldr_ocp_phase_const(ocp, p)->model, p, first, row - first, sol->transcription, path,
                        &sol->phases[p], err);
    }
    if (st == TLDR_OK && row != d.rows)
        st = tldr_error_set(err, TLDR_ERR_INPUT, "%s: rows of phase %d, but the problem has %d phases", path,
                            d.phase[row], nphases);
    if (st == TLDR_OK) {
        const tldr_phase_solution *last = &sol->phases[nphases - 1];
        sol->final_time_s = last->t0_s + last->duration_s;
        sol->objective = NAN;
    }
    csv_free(&d);
    if (st != TLDR_OK) tldr_solution_free(sol);
    return st;
}
