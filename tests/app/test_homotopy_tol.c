/* solver.homotopy_tol: the homotopy solves every rung before the last to the looser homotopy_tol and only the last
 * to solver.tol, and the optimum it ends at is the one the tight ladder finds. problems/paper-push.yaml (the paper's
 * corrected model, 21 intervals, a five-rung ladder) is solved with the default (1e-5) and with homotopy_tol = tol
 * (every rung at 1e-9, the ladder as it was before the key existed); both must reach the committed reference
 * objective of results/paper-push/reference.json. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "reference_file.h"
#include "solve_util.h"
#include "tap.h"

static void check(const tldr_problem *p, double reference_objective_s, const char *what)
{
    solved sv;
    if (!tap_ok(solve_problem(p, &sv) == TLDR_OK, "%s: solved (%s)", what, sv.err.msg)) {
        solved_free(&sv);
        return;
    }
    const tldr_solve_record *rec = &sv.res.record;
    const double loose = fmax(p->solver.tol, p->solver.homotopy_tol);
    int ok = rec->nsteps >= 2;
    char steps[512] = "";
    for (int k = 0; k < rec->nsteps; k++) {
        const double want = k == rec->nsteps - 1 ? p->solver.tol : loose;
        ok &= rec->step_tol[k] == want;
        const size_t n = strlen(steps);
        snprintf(steps + n, sizeof steps - n, " eps %.0e: tol %.0e, %d its;", rec->eps[k], rec->step_tol[k],
                 rec->step_iterations[k]);
    }
    tap_ok(ok, "%s: %d rungs, each before the last at tol %.0e, the last at %.0e (%s)", what, rec->nsteps, loose,
           p->solver.tol, steps);
    const double J = sv.res.final.solution.objective;
    tap_ok(fabs(J - reference_objective_s) <= 1e-7 * reference_objective_s,
           "%s: objective %.9f s, the reference %.9f s (%d iterations in all)", what, J, reference_objective_s,
           rec->iterations);
    solved_free(&sv);
}

int main(int argc, char **argv)
{
    const char *root = argc > 1 ? argv[1] : ".";
    char path[4096];
    snprintf(path, sizeof path, "%s/results/paper-push/reference.json", root);
    char *json = slurp(path);
    const double reference = json_number(json, "objective");
    free(json);
    if (!tap_ok(isfinite(reference), "%s gives the reference objective (%.9f s)", path, reference)) return tap_done();
    snprintf(path, sizeof path, "%s/problems/paper-push.yaml", root);
    tldr_problem p;
    tldr_error err = {0};
    if (!tap_ok(tldr_problem_load(path, &p, &err) == TLDR_OK, "load %s (%s)", path, err.msg)) return tap_done();
    tap_ok(p.solver.homotopy_tol == 1e-5 && p.solver.tol == 1e-9, "paper-push.yaml keeps the defaults (tol 1e-9, "
           "homotopy_tol 1e-5)");
    check(&p, reference, "homotopy_tol 1e-5");
    p.solver.homotopy_tol = p.solver.tol;
    check(&p, reference, "homotopy_tol = tol");
    return tap_done();
}
