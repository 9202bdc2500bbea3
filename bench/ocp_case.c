/* One known-optimum problem of tests/ocp solved in-process, for bench/run: the same trapezoidal transcription
 * bench/peer_scipy.py solves, so the two solvers' times compare like with like (no file I/O, plots or start-up).
 *
 *   ocp_case ideal-push N     rest-to-rest roll of the ideal pusher, min int F^2 dt at T = 4 s, |F| <= 20 N
 *                             (problems/roll-effort.yaml; the bound is inactive at the optimum)
 *   ocp_case block-move N     p'' = a, (0,0) -> (1,0) in 1 s, min int a^2 dt (J* = 12)
 *
 * Prints one line of JSON: objective, exact optimum, Ipopt iterations, CPU and wall seconds of the solve (process
 * CPU time, tldr_solver_timing) and of the whole case (build + solve + extract), and the callbacks' CPU share. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model/ideal_push.h"
#include "ocp/ocp.h"
#include "problems.h"
#include "solver/solver.h"
#include "toy_models.h"

static double now(clockid_t clock)
{
    struct timespec ts;
    clock_gettime(clock, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    if (argc != 3 || (strcmp(argv[1], "ideal-push") != 0 && strcmp(argv[1], "block-move") != 0) || atoi(argv[2]) < 1) {
        fprintf(stderr, "usage: ocp_case ideal-push|block-move N\n");
        return 2;
    }
    const int N = atoi(argv[2]);
    const int ideal = strcmp(argv[1], "ideal-push") == 0;
    const double c0 = now(CLOCK_PROCESS_CPUTIME_ID), w0 = now(CLOCK_MONOTONIC);
    tldr_error err = {0};
    tldr_model model;
    /* problems/roll-effort.yaml: r = 0.4 m, M = 25 kg, I = 1.6 kg m^2, D = 1 m, T = 4 s */
    const tldr_ideal_push_params ip = {0.4, 25.0, 1.6};
    ideal_push_task task = {&model, 0, 1.0, 20.0, 4.0, 0};
    tldr_status st = ideal ? tldr_ideal_push_create(&model, &ip, &err) : toy_double_integrator(&model, &err);
    double exact = BLOCK_MOVE_J;
    if (ideal) {
        task.m_eff_kg = tldr_ideal_push_effective_mass(&ip);
        exact = 12 * task.m_eff_kg * task.m_eff_kg * task.distance_m * task.distance_m /
                (task.duration_s * task.duration_s * task.duration_s);
    }
    tldr_ocp_settings os;
    tldr_ocp_settings_default(&os);
    os.transcription = TLDR_TRAPEZOID;
    tldr_ocp *o = NULL;
    if (st == TLDR_OK) st = tldr_ocp_create(&o, &os, &err);
    if (st == TLDR_OK) st = ideal ? prob_ideal_push(o, N, &task, &err) : prob_block_move(o, N, &model, &err);
    if (st == TLDR_OK && ideal) { /* roll-effort's force bound, as the tool's task sets it */
        tldr_phase *ph = tldr_ocp_phase(o, 0);
        ph->u_lo[0] = -task.force_max_N;
        ph->u_hi[0] = task.force_max_N;
    }
    if (st == TLDR_OK) st = tldr_ocp_build(o, &err);
    tldr_nlp nlp;
    if (st == TLDR_OK) st = tldr_ocp_nlp(o, &nlp, &err);
    double *x = st == TLDR_OK ? malloc(sizeof(double) * (size_t)nlp.n) : NULL;
    if (st == TLDR_OK && !x) st = tldr_error_set(&err, TLDR_ERR_NOMEM, "out of memory");
    if (st == TLDR_OK) st = tldr_ocp_initial_guess(o, x, &err);
    tldr_solver_settings ss;
    tldr_solver_settings_default(&ss);
    tldr_solver_result r;
    memset(&r, 0, sizeof r);
    if (st == TLDR_OK) st = tldr_solver_solve(&nlp, &ss, x, NULL, NULL, NULL, &r, &err);
    tldr_solution sol;
    memset(&sol, 0, sizeof sol);
    if (st == TLDR_OK) st = tldr_ocp_extract(o, x, &sol, &err);
    const double cpu = now(CLOCK_PROCESS_CPUTIME_ID) - c0, wall = now(CLOCK_MONOTONIC) - w0;
    if (st != TLDR_OK) {
        fprintf(stderr, "ocp_case %s %d: %s\n", argv[1], N, err.msg);
        return 1;
    }
    printf("{\"case\": \"%s\", \"N\": %d, \"n\": %d, \"m\": %d, \"objective\": %.15g, \"exact\": %.15g, "
           "\"iterations\": %d, \"solve_cpu_s\": %.6f, \"solve_wall_s\": %.6f, \"callbacks_cpu_s\": %.6f, "
           "\"case_cpu_s\": %.6f, \"case_wall_s\": %.6f}\n",
           argv[1], N, nlp.n, nlp.m, r.objective, exact, r.iterations, r.timing.solve_cpu_s, r.solve_seconds,
           r.timing.callbacks_cpu_s, cpu, wall);
    tldr_solution_free(&sol);
    free(x);
    tldr_ocp_free(o);
    tldr_model_destroy(&model);
    return 0;
}
