/* Task `roll` with the ideal pusher: from rest at x = 0 to rest at x = distance, |F| <= max_force. */
#include "task/builder.h"

#include "model/ideal_push.h"

tldr_status tldr_build_roll_ideal_push(tldr_task *t, const tldr_problem *p, tldr_error *err)
{
    tldr_ideal_push_params mp = {p->robot.radius_m, p->robot.mass_kg, p->robot.inertia_kgm2};
    tldr_model made;
    tldr_status st = tldr_ideal_push_create(&made, &mp, err);
    if (st != TLDR_OK) return st;
    const tldr_model *m = tldr_task_keep(t, &made, err);
    if (!m) return err ? err->code : TLDR_ERR_INVALID;
    tldr_phase *ph;
    if ((st = tldr_task_add_phase(t, m, "push", -1, p->transcription.intervals, &ph, err)) != TLDR_OK) return st;
    const double D = p->task.target_roll_given ? p->task.target_roll_rad * p->robot.radius_m : p->task.distance_m;
    const double F = p->limits.max_force_N;
    ph->x0_lo[0] = ph->x0_hi[0] = 0.0; /* x [m] */
    ph->x0_lo[1] = ph->x0_hi[1] = 0.0; /* v [m/s] */
    ph->xf_lo[0] = ph->xf_hi[0] = D;
    if (p->task.end_at_rest) ph->xf_lo[1] = ph->xf_hi[1] = 0.0;
    ph->u_lo[0] = -F;
    ph->u_hi[0] = F;
    return tldr_task_add_role(t, 0, TLDR_ROLE_ACTUATOR_FORCE, TLDR_VAR_CONTROL, 0, F, err);
}
