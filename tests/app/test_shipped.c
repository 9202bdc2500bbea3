/* Regression on the shipped problems: each problems/<name>.yaml, solved with its own settings, must reproduce the
 * committed reference optimum results/<name>/reference.json (objective within 1e-6 relative) and schedule
 * results/<name>/schedule.csv (every state column within 1e-4 of that column's largest magnitude, at every
 * collocation point). Regenerate the references with `build/tldropt solve problems/<name>.yaml` after an intended
 * change of the optimum, and say why in the commit. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "reference_file.h"
#include "solve_util.h"
#include "tap.h"

static const char *const shipped[] = {"roll-ideal", "roll-effort", "leverage", "paper-push", "roll", "obstacle",
                                      "climb-scheduled"};

/* Compares the solution's states with the reference CSV (rows = collocation points in phase order). */
static double schedule_deviation(const tldr_solution *s, const char *csv, int *rows_out)
{
    const char *line = strchr(csv, '\n'); /* skip the header */
    double worst = 0;
    int rows = 0;
    /* column magnitudes first */
    int nx = s->phases[0].nx;
    double *mag = calloc((size_t)nx, sizeof(double)), *ref = malloc(sizeof(double) * (size_t)nx * 4096);
    for (int p = 0; p < s->nphases && line; p++)
        for (int q = 0; q < s->phases[p].npoints && line && rows < 4096; q++, rows++) {
            char *end;
            const char *c = line + 1;
            strtod(c, &end); /* t */
            c = end + 1;
            strtod(c, &end); /* phase */
            for (int i = 0; i < nx; i++) {
                c = end + 1;
                ref[(size_t)rows * nx + i] = strtod(c, &end);
                mag[i] = fmax(mag[i], fabs(ref[(size_t)rows * nx + i]));
            }
            line = strchr(line + 1, '\n');
        }
    int k = 0;
    for (int p = 0; p < s->nphases; p++)
        for (int q = 0; q < s->phases[p].npoints && k < rows; q++, k++)
            for (int i = 0; i < nx && i < s->phases[p].nx; i++) {
                double d = fabs(s->phases[p].x[(size_t)q * s->phases[p].nx + i] - ref[(size_t)k * nx + i]);
                worst = fmax(worst, d / fmax(mag[i], 1e-12));
            }
    free(mag);
    free(ref);
    *rows_out = rows;
    return worst;
}

/* The margins of limits: hold between the points on every shipped mesh (docs/ocp.md 5d): the shell's and the edge's
 * minimum normal forces, the shell's, the tips' and the edge's friction cones, the rods' force ceiling (the last two
 * with their back-off at the points) and the rod speeds. (The soft touch-downs do not on the unrefined rolls and
 * climbs; the table there has the numbers.) */
static void between_margins(const char *name, const tldr_refine_record *rr)
{
    static const char *const held[] = {"output N_s ", "output R_n ", "output sphere_cone_", "output tip_cone_",
                                       "output edge_cone_", "output F_", "state ldot_"};
    const double tol = 1e-4;
    double worst = 0;
    char what[96] = "none";
    for (int k = 0; k < rr->neach; k++)
        for (size_t h = 0; h < sizeof held / sizeof held[0]; h++)
            if (strncmp(rr->each[k].what, held[h], strlen(held[h])) == 0 && rr->each[k].worst > worst) {
                worst = rr->each[k].worst;
                snprintf(what, sizeof what, "%s at %.4f s", rr->each[k].what, rr->each[k].t_s);
            }
    /* a full list whose last entry is above tol could hide a margin further down */
    const int complete = rr->neach < TLDR_BETWEEN_EACH_MAX || rr->each[rr->neach - 1].worst <= tol;
    tap_ok(complete && worst <= tol, "%s: between the points the normal-force, friction-cone, force-ceiling and rod speed "
           "margins hold within %.0e of scale (worst %.2e: %s; %d quantities violated at all%s)", name, tol, worst, what,
           rr->neach, complete ? "" : ", list full above tol");
}

int main(int argc, char **argv)
{
    const char *root = argc > 1 ? argv[1] : ".";
    for (size_t k = 0; k < sizeof shipped / sizeof shipped[0]; k++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/problems/%s.yaml", root, shipped[k]);
        tldr_problem p;
        tldr_error err = {0};
        solved rep;
        if (tldr_problem_load(path, &p, &err) != TLDR_OK) {
            tap_ok(0, "%s: loads (%s)", shipped[k], err.msg);
            continue;
        }
        tldr_status st = solve_problem(&p, &rep);
        tap_ok(st == TLDR_OK, "%s: solves with its own settings (%s; %d iterations, %.2f s)", shipped[k], rep.err.msg,
               rep.res.record.iterations, rep.res.record.solve_seconds);
        snprintf(path, sizeof path, "%s/results/%s/reference.json", root, shipped[k]);
        char *json = slurp(path);
        snprintf(path, sizeof path, "%s/results/%s/schedule.csv", root, shipped[k]);
        char *csv = slurp(path);
        tap_ok(json && csv, "%s: committed reference.json and schedule.csv exist", shipped[k]);
        if (st == TLDR_OK && json && csv) {
            tap_close(rep.res.final.solution.objective, json_number(json, "objective"), 1e-6, "%s: objective matches the reference",
                      shipped[k]);
            int rows = 0;
            double dev = schedule_deviation(&rep.res.final.solution, csv, &rows);
            int points = 0;
            for (int ph = 0; ph < rep.res.final.solution.nphases; ph++) points += rep.res.final.solution.phases[ph].npoints;
            tap_ok(rows == points && dev <= 1e-4, "%s: schedule matches the reference (%d rows, worst state deviation "
                   "%.2e of its column's magnitude)", shipped[k], rows, dev);
        }
        if (st == TLDR_OK) between_margins(shipped[k], &rep.res.record.refine);
        free(json);
        free(csv);
        solved_free(&rep);
    }
    return tap_done();
}
