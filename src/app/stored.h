/* A solved schedule as stored in a results folder (private to src/app): the problem's task rebuilt, its
 * schedule.csv read back into a solution (schedule/solution_csv.h). What `export` and `simulate` start from. */
#ifndef TLDR_APP_STORED_H
#define TLDR_APP_STORED_H

#include "io/problem.h"
#include "schedule/schedule.h"
#include "task/task.h"

typedef struct tldr_stored {
    tldr_problem problem;
    tldr_task *task;
    tldr_solution solution;
    tldr_schedule *schedule;
    char dir[4096]; /* where schedule.csv was read */
} tldr_stored;

/* Loads the problem at path, builds its task and reads <dir>/schedule.csv (dir NULL: results/<name>). */
tldr_status tldr_stored_load(tldr_stored *s, const char *path, const char *dir, tldr_error *err);
void tldr_stored_free(tldr_stored *s);

/* The export settings of a problem's export: block (app/stored.c). */
struct tldr_export_settings;
void tldr_app_export_settings(const tldr_problem *p, struct tldr_export_settings *es);

/* The verification's settings: the defaults with the problem's simulate: keys applied (spread.* to the spread), each
 * checked by src/sim; a refused key gives "FILE:LINE:COL: message" (TLDR_ERR_INPUT). spread may be NULL. */
struct tldr_sim_settings;
struct tldr_sim_spread_settings;
tldr_status tldr_app_sim_settings(const tldr_problem *p, struct tldr_sim_settings *s,
                                  struct tldr_sim_spread_settings *spread, tldr_error *err);

#endif
