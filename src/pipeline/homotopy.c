/* The homotopy on the complementarity relaxation: a stage per rung eps_k of the task's ladder, each warm-started
 * from the previous one's primal and dual solution on the same mesh. */
#include "pipeline/steps.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

tldr_status tldr_pipeline_homotopy(const tldr_task *t, int first, const tldr_stage_start *start,
                                   const tldr_solver_settings *ss, tldr_stage_output *out, tldr_solve_record *rec,
                                   tldr_error *err)
{
    memset(out, 0, sizeof *out);
    if (t->nladder == 0) { /* nothing relaxed: one solve */
        tldr_solver_settings one = *ss;
        if (!one.stage) one.stage = "solve";
        tldr_status st = tldr_stage_solve(t, NULL, NAN, start, &one, out, err);
        rec->last = out->solver;
        rec->iterations += out->solver.iterations;
        rec->solve_seconds += out->solver.solve_seconds;
        tldr_solver_timing_add(&rec->timing, &out->solver.timing);
        return st;
    }
    tldr_solver_settings ws = *ss;
    tldr_status st = TLDR_OK;
    const int nsteps = t->nladder - first;
    for (int k = first; k < t->nladder; k++) {
        tldr_stage_output next;
        tldr_stage_start from = *start;
        if (k > first) { /* the previous rung's iterate and multipliers, as they are */
            from = (tldr_stage_start){NULL, NULL, out->x, out->lambda, out->z_lo, out->z_hi, out->n, out->m};
            ws.warm_start = 1;
        }
        const int step = k - first;
        char label[64];
        snprintf(label, sizeof label, "homotopy step %d of %d", step + 1, nsteps);
        if (!ss->stage) ws.stage = label;
        st = tldr_stage_solve(t, NULL, t->ladder[k], &from, &ws, &next, err);
        rec->last = next.solver;
        rec->iterations += next.solver.iterations;
        rec->solve_seconds += next.solver.solve_seconds;
        tldr_solver_timing_add(&rec->timing, &next.solver.timing);
        rec->eps[step] = t->ladder[k];
        rec->step_iterations[step] = next.solver.iterations;
        rec->nsteps = step + 1;
        tldr_stage_output_free(out);
        *out = next;
        if (st != TLDR_OK) {
            if (st != TLDR_ERR_INTERRUPTED && st != TLDR_ERR_TERMINATED) /* the monitor's message says where */
                tldr_error_prefix(err, "homotopy step %d of %d (parameter %g): ", step + 1, nsteps, t->ladder[k]);
            break;
        }
    }
    return st;
}
