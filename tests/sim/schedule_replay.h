/* Test helper: a solved schedule.csv (results/<name>/schedule.csv of the rod models) as the simulator's setpoint and
 * plan callbacks. Between the points it uses the trapezoid transcription's own interpolant: rates linear, positions
 * quadratic (l = l_k + ldot_k tau + (ldot_k+1 - ldot_k) tau^2 / (2 h)), forces linear. A phase change repeats the
 * switching time; the later row (the new phase) wins there. */
#ifndef TLDR_TESTS_SIM_SCHEDULE_REPLAY_H
#define TLDR_TESTS_SIM_SCHEDULE_REPLAY_H

#include "sim/sim.h"

typedef struct sched {
    int n, K;
    double *t, *th, *thd, *l, *ld, *F, *sup; /* l, ld, F: n x K row-major */
    int *phase;
    tldr_support_mode mode[8]; /* support mode of each phase */
} sched;

/* Reads path; phase p's support is modes[p] (p < 8). Returns 0 or -1 with a message in msg. */
int sched_load(const char *path, int K, const tldr_support_mode *modes, int nmodes, sched *s, char *msg, size_t n);
void sched_free(sched *s);

tldr_status sched_setpoints(void *ctx, double t, tldr_sim_setpoint *sp, tldr_error *err);
tldr_status sched_plan(void *ctx, double t, tldr_sim_plan_point *p, tldr_error *err);

#endif
