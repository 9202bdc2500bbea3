/* The between-points back-offs (ocp.h c_backoff) apply at the homotopy's last rung only: a relaxation the homotopy
 * passes through is transcribed without them, the last one (and every refined mesh, at the same relaxation) with
 * the task's own. problems/roll.yaml (a force ceiling with a back-off, a five-rung ladder); each stage is run for a
 * single Ipopt iteration, since only its transcription is looked at. */
#include <math.h>
#include <stdio.h>

#include "pipeline/pipeline.h"
#include "pipeline/stage.h"
#include "tap.h"

/* The largest back-off of any output of the ocp, and how many outputs carry one. */
static double largest_backoff(const tldr_ocp *o, int *count)
{
    double top = 0;
    *count = 0;
    for (int p = 0; p < tldr_ocp_num_phases(o); p++) {
        const tldr_phase *ph = tldr_ocp_phase((tldr_ocp *)o, p);
        for (int i = 0; i < ph->nc; i++) {
            if (ph->c_backoff[i] > 0) (*count)++;
            top = fmax(top, ph->c_backoff[i]);
        }
    }
    return top;
}

static void stage_at(const tldr_task *t, double eps, const char *what, int want_backoff, double spec_top, int spec_n)
{
    tldr_solver_settings ss;
    tldr_pipeline_solver_settings(t, NULL, &ss);
    ss.max_iter = 1;
    tldr_stage_output out;
    tldr_error err = {0};
    const tldr_status st = tldr_stage_solve(t, NULL, eps, NULL, &ss, &out, &err);
    int n = 0;
    const double top = out.ocp ? largest_backoff(out.ocp, &n) : NAN;
    const int ok = out.ocp && (st == TLDR_OK || st == TLDR_ERR_NOT_CONVERGED) &&
                   (want_backoff ? top == spec_top && n == spec_n : top == 0 && n == 0);
    tap_ok(ok, "%s (eps %g): %d outputs with a back-off, the largest %g (the task's: %d, %g; %s)", what, eps, n, top,
           spec_n, spec_top, err.msg);
    tldr_stage_output_free(&out);
}

int main(int argc, char **argv)
{
    const char *root = argc > 1 ? argv[1] : ".";
    char path[4096];
    snprintf(path, sizeof path, "%s/problems/roll.yaml", root);
    tldr_problem p;
    tldr_error err = {0};
    if (!tap_ok(tldr_problem_load(path, &p, &err) == TLDR_OK, "load %s (%s)", path, err.msg)) return tap_done();
    tldr_task *t = NULL;
    if (!tap_ok(tldr_task_build(&t, &p, &err) == TLDR_OK, "build the task (%s)", err.msg)) return tap_done();
    int spec_n = 0;
    const double spec_top = largest_backoff(t->spec, &spec_n);
    if (tap_ok(t->nladder >= 2 && spec_n > 0 && spec_top > 0, "roll.yaml: %d rungs, %d outputs with a back-off "
               "(largest %g)", t->nladder, spec_n, spec_top)) {
        stage_at(t, t->ladder[0], "first rung", 0, spec_top, spec_n);
        stage_at(t, sqrt(t->ladder[t->nladder - 2] * t->ladder[t->nladder - 1]), "a midpoint before the last rung", 0,
                 spec_top, spec_n);
        stage_at(t, t->ladder[t->nladder - 1], "last rung", 1, spec_top, spec_n);
    }
    tldr_task_free(t);
    return tap_done();
}
