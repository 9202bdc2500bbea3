/* The verification of a solved rod schedule: the firmware table played through the player (what is flashed is what
 * is verified) into the CVODES plant (src/sim), the schedule as the plan it is compared with. */
#ifndef TLDR_REPORT_VERIFICATION_H
#define TLDR_REPORT_VERIFICATION_H

#include "export/export.h"
#include "schedule/schedule.h"
#include "sim/spread.h"
#include "task/task.h"

typedef struct tldr_verification tldr_verification;

/* Sets the replay up (t, s and table are borrowed: they must outlive v). */
tldr_status tldr_verification_create(tldr_verification **v, const tldr_task *t, tldr_schedule *s,
                                     const tldr_export_table *table, const tldr_sim_settings *settings,
                                     tldr_error *err);
/* One replay of the plan; the verdict is in tldr_sim_get_verification(tldr_verification_sim(v)). */
tldr_status tldr_verification_run(tldr_verification *v, tldr_error *err);
/* Replays on perturbed robots (src/sim/spread.h); *out owned by the caller (tldr_sim_spread_free). */
tldr_status tldr_verification_spread(tldr_verification *v, const tldr_sim_spread_settings *spread,
                                     tldr_sim_spread_result **out, tldr_error *err);
const tldr_sim *tldr_verification_sim(const tldr_verification *v);
/* The plan the replay compares with at t_s (rows tabulated at 32 per collocation interval, linear between them). */
tldr_status tldr_verification_plan_at(const tldr_verification *v, double t_s, tldr_sim_plan_point *pp,
                                      tldr_error *err);
void tldr_verification_free(tldr_verification *v);

#endif
