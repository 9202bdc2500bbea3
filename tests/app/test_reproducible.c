/* The same problem solved twice gives the same answer to the last bit: problems/leverage.yaml (40 intervals, the
 * KKT system ordered by SCOTCH, the solver's default mumps_pivot_order 3) solved twice in one process must take the
 * same iterations to bit-identical states and controls. SCOTCH 7 orders with one thread per core unless
 * SCOTCH_PTHREAD_NUMBER says otherwise, and its threads made four runs of this problem take 113 to 197 iterations;
 * the solver sets one thread before every solve. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "solve_util.h"
#include "tap.h"

/* 1 if the two solutions hold the same numbers bit for bit. */
static int same_bits(const tldr_solution *a, const tldr_solution *b)
{
    if (a->nphases != b->nphases || memcmp(&a->objective, &b->objective, sizeof a->objective) != 0) return 0;
    for (int p = 0; p < a->nphases; p++) {
        const tldr_phase_solution *x = &a->phases[p], *y = &b->phases[p];
        if (x->npoints != y->npoints || x->nx != y->nx || x->nu != y->nu) return 0;
        const size_t np = (size_t)x->npoints;
        if (memcmp(x->x, y->x, sizeof(double) * np * (size_t)x->nx) != 0 ||
            memcmp(x->u, y->u, sizeof(double) * np * (size_t)x->nu) != 0 ||
            memcmp(x->t, y->t, sizeof(double) * np) != 0)
            return 0;
    }
    return 1;
}

int main(int argc, char **argv)
{
    const char *root = argc > 1 ? argv[1] : ".";
    char path[4096];
    snprintf(path, sizeof path, "%s/problems/leverage.yaml", root);
    tldr_problem p;
    tldr_error err = {0};
    if (!tap_ok(tldr_problem_load(path, &p, &err) == TLDR_OK, "load %s (%s)", path, err.msg)) return tap_done();
    setenv("SCOTCH_PTHREAD_NUMBER", "2", 1); /* what a caller's environment might say; the solver must override it */
    solved a, b;
    memset(&b, 0, sizeof b);
    const int ok_a = solve_problem(&p, &a) == TLDR_OK, ok_b = ok_a && solve_problem(&p, &b) == TLDR_OK;
    if (tap_ok(ok_a && ok_b, "leverage.yaml solved twice (%s)", ok_a ? b.err.msg : a.err.msg)) {
        const char *threads = getenv("SCOTCH_PTHREAD_NUMBER");
        tap_ok(threads && strcmp(threads, "1") == 0, "the solver ordered with SCOTCH_PTHREAD_NUMBER=%s", threads);
        tap_ok(a.res.record.iterations == b.res.record.iterations, "the same iterations (%d and %d)",
               a.res.record.iterations, b.res.record.iterations);
        tap_ok(same_bits(solved_solution(&a), solved_solution(&b)),
               "bit-identical objective (%.9f and %.9f s), states and controls", solved_solution(&a)->objective,
               solved_solution(&b)->objective);
    }
    solved_free(&a);
    solved_free(&b);
    return tap_done();
}
