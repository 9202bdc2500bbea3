/* The points of a sweep: the grid (every combination, the last axis fastest), the zip (the i-th values together) or
 * a Latin hypercube sample (docs/sweeps.md). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sweep/sweep_internal.h"

/* splitmix64 (Steele, Lea, Flood 2014): a seed gives the same sample on every machine and libc, which rand() does
 * not promise. */
typedef struct rng {
    uint64_t s;
} rng;

static uint64_t rng_next(rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* Uniform in [0, 1), 53 bits. */
static double rng_unit(rng *r) { return (double)(rng_next(r) >> 11) * 0x1.0p-53; }

static tldr_status nomem(tldr_error *err) { return tldr_error_set(err, TLDR_ERR_NOMEM, "sweep: out of memory"); }

static tldr_status expand_grid(tldr_sweep *sw, tldr_error *err)
{
    long total = 1;
    for (int a = 0; a < sw->naxes; a++) {
        total *= sw->axis[a].nvalues;
        if (total > TLDR_SWEEP_MAX_POINTS)
            return sweep_fail(sw, sw->axes_line, sw->axes_col, err, "the grid has more than %d points (axes up to %s "
                              "already make %ld); use fewer values, or combine: sample", TLDR_SWEEP_MAX_POINTS,
                              sw->axis[a].key, total);
    }
    sw->npoints = (int)total;
    sw->index = malloc((size_t)total * (size_t)sw->naxes * sizeof *sw->index);
    if (!sw->index) return nomem(err);
    for (long p = 0; p < total; p++) {
        long rest = p;
        for (int a = sw->naxes - 1; a >= 0; a--) {
            sw->index[p * sw->naxes + a] = (int)(rest % sw->axis[a].nvalues);
            rest /= sw->axis[a].nvalues;
        }
    }
    return TLDR_OK;
}

static tldr_status expand_zip(tldr_sweep *sw, tldr_error *err)
{
    const int n = sw->axis[0].nvalues;
    for (int a = 1; a < sw->naxes; a++)
        if (sw->axis[a].nvalues != n)
            return sweep_fail(sw, sw->axis[a].line, sw->axis[a].col, err, "combine: zip needs axes of one length: %s "
                              "has %d values, %s has %d", sw->axis[0].key, n, sw->axis[a].key, sw->axis[a].nvalues);
    sw->npoints = n;
    sw->index = malloc((size_t)n * (size_t)sw->naxes * sizeof *sw->index);
    if (!sw->index) return nomem(err);
    for (int p = 0; p < n; p++)
        for (int a = 0; a < sw->naxes; a++) sw->index[p * sw->naxes + a] = p;
    return TLDR_OK;
}

/* Latin hypercube (McKay, Beckman, Conover 1979): each axis' [0, 1) cut into `samples` equal strata, every stratum
 * used once per axis, a random permutation per axis pairing them, a uniform draw inside each. A range maps u to
 * from + (to - from) u (log: from (to / from)^u); a list takes value floor(u n). */
static tldr_status expand_sample(tldr_sweep *sw, tldr_error *err)
{
    const int n = sw->samples;
    sw->npoints = n;
    sw->index = malloc((size_t)n * (size_t)sw->naxes * sizeof *sw->index);
    int *perm = malloc((size_t)n * sizeof *perm);
    if (!sw->index || !perm) {
        free(perm);
        return nomem(err);
    }
    rng r = {(uint64_t)sw->seed};
    tldr_status st = TLDR_OK;
    for (int a = 0; a < sw->naxes && st == TLDR_OK; a++) {
        sweep_axis *ax = &sw->axis[a];
        for (int i = 0; i < n; i++) perm[i] = i;
        for (int i = n - 1; i > 0; i--) {
            const int j = (int)(rng_unit(&r) * (double)(i + 1));
            const int t = perm[i];
            perm[i] = perm[j];
            perm[j] = t;
        }
        if (ax->is_range) {
            ax->values = calloc((size_t)n, sizeof *ax->values);
            if (!ax->values) st = nomem(err);
        }
        for (int p = 0; p < n && st == TLDR_OK; p++) {
            const double u = ((double)perm[p] + rng_unit(&r)) / (double)n;
            if (!ax->is_range) {
                int k = (int)(u * (double)ax->nvalues);
                sw->index[p * sw->naxes + a] = k < ax->nvalues ? k : ax->nvalues - 1;
                continue;
            }
            const double x = ax->log_scale ? ax->from * pow(ax->to / ax->from, u) : ax->from + (ax->to - ax->from) * u;
            char text[40];
            sweep_format_number(x, text, sizeof text);
            sweep_value *v = &ax->values[p];
            v->text = strdup(text);
            if (!v->text) st = nomem(err);
            v->plain = 1;
            v->line = ax->line;
            v->col = ax->col;
            ax->nvalues = p + 1;
            sw->index[p * sw->naxes + a] = p;
        }
    }
    free(perm);
    return st;
}

tldr_status sweep_expand(tldr_sweep *sw, tldr_error *err)
{
    tldr_status st = sw->combine == TLDR_SWEEP_GRID  ? expand_grid(sw, err)
                     : sw->combine == TLDR_SWEEP_ZIP ? expand_zip(sw, err)
                                                     : expand_sample(sw, err);
    if (st != TLDR_OK) return st;
    sw->id_width = 4;
    for (int m = sw->npoints - 1; m >= 10000; m /= 10) sw->id_width++;
    sw->ids = malloc((size_t)sw->npoints * (size_t)(sw->id_width + 1));
    if (!sw->ids) return nomem(err);
    for (int p = 0; p < sw->npoints; p++)
        snprintf(sw->ids + (size_t)p * (size_t)(sw->id_width + 1), (size_t)sw->id_width + 1, "%0*d", sw->id_width, p);
    return TLDR_OK;
}
