/* schedule.csv of a two-phase climb (roll to the edge, pivot): every row has the header's number of fields, and each
 * named column holds that quantity in both phases — a column a phase's model lacks is empty in its rows. The
 * schedule is the task's initial guess transcribed and evaluated (no solve needed: the point is the bookkeeping). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report/report.h"
#include "tap.h"

static const char *yaml =
    "name: csv-climb\n"
    "robot: {radius: 0.4, mass: 25.0, rods: {count: 6, stroke: 0.1, max_force: 50.0}}\n"
    "world: {gravity: 1.62, friction: {tip: 0.0}}\n"
    "task: {type: climb, step_height: 0.06, step_distance: 0.2}\n"
    "horizon: 60\n"
    "transcription: {intervals: 4}\n";

/* Splits a CSV line in place into fields (no quoting in schedule.csv); returns the count. */
static int split(char *line, char **field, int max)
{
    int n = 0;
    for (char *p = line;; p++) {
        if (n < max) field[n] = p;
        n++;
        p = strchr(p, ',');
        if (!p) break;
        *p = '\0';
    }
    return n;
}

static int column(char **head, int n, const char *prefix)
{
    const size_t k = strlen(prefix);
    for (int j = 0; j < n; j++)
        if (strncmp(head[j], prefix, k) == 0 && head[j][k] == ' ') return j;
    return -1;
}

int main(void)
{
    tldr_problem p;
    tldr_error err = {0};
    tldr_task *task = NULL;
    tldr_status st = tldr_problem_parse_string(yaml, "csv-climb", &p, &err);
    if (st == TLDR_OK) st = tldr_task_build(&task, &p, &err);
    if (!tap_ok(st == TLDR_OK && task->nphases == 2, "two-phase climb task built (%s)", err.msg)) return tap_done();

    tldr_pipeline_result res;
    memset(&res, 0, sizeof res);
    st = tldr_ocp_copy(task->spec, &res.final.ocp, &err);
    if (st == TLDR_OK) st = tldr_ocp_build(res.final.ocp, &err);
    tldr_nlp nlp;
    if (st == TLDR_OK) st = tldr_ocp_nlp(res.final.ocp, &nlp, &err);
    double *x = st == TLDR_OK ? malloc(sizeof(double) * (size_t)nlp.n) : NULL;
    if (x) st = tldr_ocp_initial_guess(res.final.ocp, x, &err);
    if (x && st == TLDR_OK) st = tldr_ocp_extract(res.final.ocp, x, &res.final.solution, &err);
    free(x);
    res.solved = st == TLDR_OK;
    tldr_report r = {.task = task, .result = &res};
    if (st == TLDR_OK) st = tldr_schedule_create(&r.schedule, res.final.ocp, &res.final.solution, &err);
    FILE *f = tmpfile();
    if (st == TLDR_OK && f) st = tldr_write_schedule_csv(&r, f, &err);
    tap_ok(st == TLDR_OK && f, "schedule.csv written (%s)", err.msg);

    enum { MAXF = 512 };
    char *head[MAXF], *row[MAXF], hline[16384], line[16384];
    int nh = 0, rows = 0, bad_width = 0;
    double worst_ns = 0, worst_rn = 0;
    int ns_empty_in_pivot = 1, rn_empty_in_roll = 1, ns_rows = 0, rn_rows = 0;
    if (f) {
        rewind(f);
        if (fgets(hline, sizeof hline, f)) {
            hline[strcspn(hline, "\n")] = '\0';
            nh = split(hline, head, MAXF);
        }
        const int ins = column(head, nh, "N_s"), irn = column(head, nh, "R_n"), ith = column(head, nh, "theta");
        tap_ok(ins >= 0 && irn >= 0 && ith >= 0, "the header has theta, N_s (rolling) and R_n (pivoting)");
        const tldr_solution *sol = &res.final.solution;
        for (int ph = 0; ph < sol->nphases && ins >= 0 && irn >= 0; ph++) {
            const tldr_model *m = tldr_task_phase_model(task, ph);
            const int mns = tldr_model_find(m, TLDR_VAR_OUTPUT, "N_s"), mrn = tldr_model_find(m, TLDR_VAR_OUTPUT, "R_n");
            const tldr_phase_solution *ps = &sol->phases[ph];
            double y[1024];
            for (int q = 0; q < ps->npoints && fgets(line, sizeof line, f); q++, rows++) {
                line[strcspn(line, "\n")] = '\0';
                const int n = split(line, row, MAXF);
                bad_width += n != nh;
                if (n != nh) continue;
                /* the phase's own model at this point, independently of the schedule */
                m->ops->eval(m, ps->x + (size_t)q * ps->nx, ps->u + (size_t)q * ps->nu, y, &err);
                if (mns >= 0) {
                    worst_ns = fmax(worst_ns, fabs(strtod(row[ins], NULL) - y[m->nx + mns]));
                    ns_rows++;
                } else if (row[ins][0] != '\0') {
                    ns_empty_in_pivot = 0;
                }
                if (mrn >= 0) {
                    worst_rn = fmax(worst_rn, fabs(strtod(row[irn], NULL) - y[m->nx + mrn]));
                    rn_rows++;
                } else if (row[irn][0] != '\0') {
                    rn_empty_in_roll = 0;
                }
            }
        }
        fclose(f);
    }
    int points = 0;
    for (int ph = 0; ph < res.final.solution.nphases; ph++) points += res.final.solution.phases[ph].npoints;
    tap_ok(rows == points && bad_width == 0, "every one of the %d rows has the header's %d fields (%d do not)", rows, nh,
           bad_width);
    tap_ok(ns_rows > 0 && worst_ns <= 1e-6 * (1 + 25 * 1.62), "N_s in the rolling phase is the model's N_s (worst %.2e N)",
           worst_ns);
    tap_ok(rn_rows > 0 && worst_rn <= 1e-6 * (1 + 25 * 1.62), "R_n in the pivot phase is the model's R_n (worst %.2e N)",
           worst_rn);
    tap_ok(ns_empty_in_pivot, "N_s is empty in the pivot phase's rows");
    tap_ok(rn_empty_in_roll, "R_n is empty in the rolling phase's rows");
    tldr_schedule_free(r.schedule);
    tldr_pipeline_result_free(&res);
    tldr_task_free(task);
    return tap_done();
}
