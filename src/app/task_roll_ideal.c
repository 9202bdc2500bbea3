/* Task `roll` with the ideal pusher: from rest at x = 0 to rest at x = distance, |F| <= max_force. */
#include "app/task.h"

#include "model/ideal_push.h"

tldr_status tldr_task_roll_ideal_push(const tldr_problem *p, tldr_solve_report *rep, tldr_error *err)
{
    tldr_ideal_push_params mp = {p->robot.radius_m, p->robot.mass_kg, p->robot.inertia_kgm2};
    tldr_status st = tldr_ideal_push_create(&rep->model, &mp, err);
    if (st != TLDR_OK) return st;
    tldr_phase *ph;
    if ((st = tldr_ocp_add_phase(rep->ocp, &rep->model, p->transcription.intervals, &ph, err)) != TLDR_OK) return st;
    const double D = p->task.target_roll_given ? p->task.target_roll_rad * p->robot.radius_m : p->task.distance_m;
    const double F = p->limits.max_force_N;
    ph->x0_lo[0] = ph->x0_hi[0] = 0.0; /* x [m] */
    ph->x0_lo[1] = ph->x0_hi[1] = 0.0; /* v [m/s] */
    ph->xf_lo[0] = ph->xf_hi[0] = D;
    if (p->task.end_at_rest) ph->xf_lo[1] = ph->xf_hi[1] = 0.0;
    ph->u_lo[0] = -F;
    ph->u_hi[0] = F;
    if (p->objective == TLDR_OBJ_MIN_TIME) {
        ph->mayer_duration = 1.0;
        ph->duration_lo_s = 0.0;
        ph->duration_hi_s = p->horizon_s;
    } else {
        ph->duration_lo_s = ph->duration_hi_s = p->horizon_s;
        ph->lag_quad[rep->model.nx + 0] = 1.0; /* integral of F^2 [N^2 s] */
    }
    return TLDR_OK;
}
