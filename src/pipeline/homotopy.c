/* The homotopy on the complementarity relaxation: a stage per rung eps_k of the task's ladder, each warm-started
 * from the previous one's primal and dual solution on the same mesh.
 *
 * Step control: a decade step can be too long for the relaxed complementarity (Ipopt ends locally infeasible
 * although the next rung is reachable from a closer one). A rung that fails is then approached through
 * geometric midpoints eps = sqrt(eps_done eps_try) from the last solved relaxation, up to MAX_CUTS (2) midpoints per
 * rung, after each success aiming at the rung again; the first rung has nothing to step from and is not cut. */
#include "pipeline/steps.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { MAX_CUTS = 2 };

static void account(tldr_solve_record *rec, const tldr_stage_output *o)
{
    rec->last = o->solver;
    rec->iterations += o->solver.iterations;
    rec->solve_seconds += o->solver.solve_seconds;
    tldr_solver_timing_add(&rec->timing, &o->solver.timing);
}

static int stopped(tldr_status st) { return st == TLDR_ERR_INTERRUPTED || st == TLDR_ERR_TERMINATED; }

tldr_status tldr_pipeline_homotopy(const tldr_task *t, int first, const tldr_stage_start *start,
                                   const tldr_solver_settings *ss, double rung_tol, tldr_stage_output *out,
                                   tldr_solve_record *rec, tldr_error *err)
{
    memset(out, 0, sizeof *out);
    if (t->nladder == 0) { /* nothing relaxed: one solve */
        tldr_solver_settings one = *ss;
        if (!one.stage) one.stage = "solve";
        tldr_status st = tldr_stage_solve(t, NULL, NAN, start, &one, out, err);
        account(rec, out);
        return st;
    }
    tldr_solver_settings ws = *ss;
    tldr_status st = TLDR_OK;
    const int nsteps = t->nladder - first;
    int have = 0; /* *out holds the last solved relaxation */
    for (int k = first; k < t->nladder && st == TLDR_OK; k++) {
        const int step = k - first;
        const double target = t->ladder[k];
        double eps_done = k > first ? t->ladder[k - 1] : NAN, eps_try = target;
        rec->eps[step] = target;
        rec->step_iterations[step] = rec->step_cuts[step] = 0;
        rec->nsteps = step + 1;
        for (;;) {
            tldr_stage_start from = *start;
            if (have) { /* the last solved relaxation's iterate and multipliers, as they are */
                from = (tldr_stage_start){NULL, NULL, out->x, out->lambda, out->z_lo, out->z_hi, out->n, out->m};
                ws.warm_start = 1;
            }
            char label[96];
            if (eps_try == target) snprintf(label, sizeof label, "homotopy step %d of %d", step + 1, nsteps);
            else snprintf(label, sizeof label, "homotopy step %d of %d (via %.3g)", step + 1, nsteps, eps_try);
            if (!ss->stage) ws.stage = label;
            /* a relaxation the homotopy only passes through needs no tighter solve than its successor's warm start
             * can use; only the last rung is solved to solver.tol */
            const int last = k == t->nladder - 1 && eps_try == target;
            ws.tol = last ? ss->tol : fmax(ss->tol, rung_tol);
            if (eps_try == target) rec->step_tol[step] = ws.tol;
            tldr_stage_output next;
            tldr_error e1 = {0};
            st = tldr_stage_solve(t, NULL, eps_try, &from, &ws, &next, &e1);
            account(rec, &next);
            rec->step_iterations[step] += next.solver.iterations;
            if (st == TLDR_OK) {
                tldr_stage_output_free(out);
                *out = next;
                have = 1;
                if (eps_try == target) break;
                eps_done = eps_try;
                eps_try = target;
                continue;
            }
            if (!stopped(st) && have && rec->step_cuts[step] < MAX_CUTS) { /* cut the step and try again */
                tldr_stage_output_free(&next);
                rec->step_cuts[step]++;
                eps_try = sqrt(eps_done * eps_try);
                continue;
            }
            /* give up: the failed attempt is what the caller reports */
            tldr_stage_output_free(out);
            *out = next;
            if (err) *err = e1;
            if (!stopped(st)) { /* the monitor's message says where */
                if (rec->step_cuts[step])
                    tldr_error_prefix(err, "homotopy step %d of %d (parameter %g; %d intermediate relaxations "
                                      "tried; solved down to %.3g, the last try %.3g failed): ", step + 1,
                                      nsteps, target, rec->step_cuts[step], eps_done, eps_try);
                else
                    tldr_error_prefix(err, "homotopy step %d of %d (parameter %g): ", step + 1, nsteps, target);
            }
            break;
        }
    }
    return st;
}
