/* Reading a solution back from schedule.csv (what `tldropt export` and `tldropt simulate` start from).
 *
 * schedule.csv holds every collocation point of every phase: time, phase, and the states, controls and outputs of
 * the phase's model by name and unit (report/csv_schedule.c). Given the task's OCP description (its phases' models
 * and the transcription), the states and controls are read by name, the mesh follows from the point times (trapezoid:
 * every point is a node; Hermite–Simpson: nodes and midpoints alternate), and the outputs and state derivatives are
 * re-evaluated from the model: the CSV holds every number exactly, so the interpolant is the solve's. */
#ifndef TLDR_SCHEDULE_SOLUTION_CSV_H
#define TLDR_SCHEDULE_SOLUTION_CSV_H

#include <stdio.h>

#include "ocp/ocp.h"

/* Reads f (named `path` in messages) into *sol (free with tldr_solution_free). TLDR_ERR_INPUT with "PATH:LINE: ..."
 * when the file does not fit the description (another problem's schedule, a missing column, a phase with too few
 * points); the objective is unknown (NAN). */
tldr_status tldr_solution_read_csv(const tldr_ocp *ocp, FILE *f, const char *path, tldr_solution *sol,
                                   tldr_error *err);

#endif
