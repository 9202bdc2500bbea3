/* Climbing a step: the pivot phase ends on the top with the centre of mass beyond the edge, the edge reaction stays
 * in its cone, and the pre-solve physics checks turn hopeless climbs into clear messages (exit status 1). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/constants.h"
#include "model/consistent.h"
#include "model/consistent_impact.h"
#include "solve_util.h"
#include "tap.h"

static const char *yaml =
    "name: climb-test\n"
    "robot:\n"
    "  radius: 0.4\n"
    "  mass: 25.0\n"
    "  rods: {count: 10, stroke: %g, max_force: %g, moving_mass: 0.1}\n"
    "world:\n"
    "  gravity: 1.62\n"
    "  friction: {sphere: 0.5, tip: 0.0, edge: 0.9}\n"
    "task:\n"
    "  type: climb\n"
    "  step_height: 0.06\n"
    "  step_distance: %g\n"
    "horizon: 60\n"
    "transcription:\n"
    "  intervals: 20\n";

static tldr_status run(double stroke, double force, double distance, solved *rep, tldr_error *err)
{
    char text[2048];
    snprintf(text, sizeof text, yaml, stroke, force, distance);
    tldr_problem p;
    memset(rep, 0, sizeof *rep);
    tldr_status st = tldr_problem_parse_string(text, "climb-test", &p, err);
    if (st != TLDR_OK) return st;
    st = solve_problem(&p, rep);
    *err = rep->err;
    return st;
}

/* A post-solve finding by group and key (NAN if absent). */
static int out(const tldr_model *m, const char *name) { return tldr_model_find(m, TLDR_VAR_OUTPUT, name); }

int main(void)
{
    solved rep;
    tldr_error err = {0};
    tldr_status st = run(0.1, 50.0, 0.0, &rep, &err);
    tap_ok(st == TLDR_OK, "climb from the edge, Moon, 50 N: solved (%s; %d iterations, %.2f s)", err.msg,
           rep.res.record.iterations, rep.res.record.solve_seconds);
    if (st == TLDR_OK) {
        const tldr_consistent_params *cp = &rep.task->rods;
        const tldr_phase_solution *ps = &rep.res.final.solution.phases[rep.res.final.solution.nphases - 1];
        const tldr_model *m = tldr_task_phase_model(rep.task, rep.res.final.solution.nphases - 1);
        const double *xf = ps->x + (size_t)(ps->npoints - 1) * ps->nx;
        const double phi_end = tldr_consistent_edge_phi0(cp) - (xf[0] - tldr_consistent_edge_theta(cp));
        tap_ok(fabs(phi_end) < 1e-8, "ends on the top of the step (phi = %.2e rad)", phi_end);
        const double xcm = ps->c[(size_t)(ps->npoints - 1) * ps->nc + out(m, "x_cm")];
        tap_ok(xcm >= cp->x_e - 1e-7, "centre of mass ends beyond the edge (x_cm - x_e = %.4g m)", xcm - cp->x_e);
        double rn_min = INFINITY, cone_min = INFINITY, clear_min = INFINITY;
        for (int q = 0; q < ps->npoints; q++) {
            const double *c = ps->c + (size_t)q * ps->nc;
            rn_min = fmin(rn_min, c[out(m, "R_n")]);
            cone_min = fmin(cone_min, fmin(c[out(m, "edge_cone_m")], c[out(m, "edge_cone_p")]));
            clear_min = fmin(clear_min, c[out(m, "sphere_clear")]);
        }
        const double Mg = cp->M * cp->g;
        tap_ok(rn_min >= -1e-6 * Mg, "edge pushes (min R_n = %.4g N)", rn_min);
        tap_ok(cone_min >= -1e-6 * Mg, "edge reaction inside its friction cone (min margin %.4g N)", cone_min);
        tap_ok(clear_min >= -1e-8, "sphere stays off the lower ground while pivoting (min clearance %.3g m)", clear_min);
        tap_diag("climb from the edge: final time %.6f s, objective %.9f", rep.res.final.solution.final_time_s, rep.res.final.solution.objective);
        const tldr_findings *fd = &rep.res.findings;
        /* the step guard holds at the points; between them, on this unrefined 20-interval mesh, a forward tip
         * swinging past the corner may graze it (measured 1.12 mm by rod 9), and the check must say so */
        const double dmax = solved_finding(fd, "step_intrusion", "depth_m");
        tap_ok(dmax <= 2e-3 && (dmax == 0.0) == (solved_finding(fd, "step_intrusion", "rod") == -1) &&
                   (dmax == 0.0 || strstr(fd->warnings, "into the step")),
               "rod tips stay within 2 mm of the step between the points, sampled at 10 per interval, and a graze is "
               "reported (deepest %.3g m)", dmax);
        /* the check sees an intrusion: every rod fully extended while pivoting puts the forward tips into the
         * step; the deepest at the points, computed here from the geometry (tip = C + (r + l)(-sin z, -cos z)) */
        tldr_phase_solution *pw = &rep.res.final.solution.phases[rep.res.final.solution.nphases - 1];
        double want = 0;
        for (int q = 0; q < pw->npoints; q++) {
            double *x = pw->x + (size_t)q * pw->nx, *xd = pw->xdot + (size_t)q * pw->nx;
            const double phi = tldr_consistent_edge_phi0(cp) - (x[0] - tldr_consistent_edge_theta(cp));
            const double cx = cp->x_e - cp->r * sin(phi), cy = cp->h + cp->r * cos(phi);
            for (int i = 0; i < cp->K; i++) {
                x[tldr_consistent_ix_l(cp->K, i)] = cp->l_max;
                xd[tldr_consistent_ix_l(cp->K, i)] = 0;
                const double z = x[0] + cp->phase + TLDR_TWO_PI * i / cp->K;
                const double tx = cx - (cp->r + cp->l_max) * sin(z), ty = cy - (cp->r + cp->l_max) * cos(z);
                want = fmax(want, fmin(tx - cp->x_e, cp->h - ty));
            }
        }
        tldr_findings forced = {0};
        int okc = rep.task->post_solve[0](rep.task, rep.res.final.ocp, &rep.res.final.solution, &forced, &err) == TLDR_OK;
        const double depth = solved_finding(&forced, "step_intrusion", "depth_m");
        const double rod = solved_finding(&forced, "step_intrusion", "rod");
        tap_ok(okc && want > 1e-3 && depth >= want - 1e-12 && rod >= 0 && strstr(forced.warnings, "into the step"),
               "rods forced to full stroke: intrusion found, %.4g m by rod %.0f (deepest at the points %.4g m)", depth,
               rod, want);
    }
    solved_free(&rep);

    /* rolling 0.2 m to the step first: the sphere may meet the edge moving, through the impact jump map */
    st = run(0.1, 50.0, 0.2, &rep, &err);
    tap_ok(st == TLDR_OK && rep.res.final.solution.nphases == 2, "roll to the step, impact, pivot: solved (%s; %d iterations, %.2f s)",
           err.msg, rep.res.record.iterations, rep.res.record.solve_seconds);
    if (st == TLDR_OK && rep.res.final.solution.nphases == 2) {
        const tldr_phase_solution *pa = &rep.res.final.solution.phases[0], *pb = &rep.res.final.solution.phases[1];
        const double *xm = pa->x + (size_t)(pa->npoints - 1) * pa->nx, *xp = pb->x;
        const double want = tldr_consistent_impact_theta_dot(&rep.task->rods, xm);
        tap_diag("impact: theta_dot %.6f -> %.6f rad/s (map %.6f); final time %.6f s", xm[1], xp[1], want,
                 rep.res.final.solution.final_time_s);
        tap_ok(fabs(xp[1] - want) < 1e-8 && fabs(xp[0] - xm[0]) < 1e-9, /* the jump rows hold to Ipopt tol 1e-9 */
               "the pivot starts from the impact map's state (theta_dot off by %.1e rad/s, theta by %.1e rad)",
               xp[1] - want, xp[0] - xm[0]);
        tap_ok(xm[1] >= -1e-9, "the sphere meets the edge moving forward or at rest (theta_dot- = %.4f)", xm[1]);
    }
    solved_free(&rep);

    /* pre-solve checks: clear messages, no solver run */
    st = run(0.1, 10.0, 0.0, &rep, &err);
    tap_ok(st == TLDR_ERR_INFEASIBLE && tldr_status_exit_code(st) == 1 && strstr(err.msg, "needs at least") &&
               strstr(err.msg, "max_force is 10.0 N") && rep.res.record.iterations == 0 && !rep.task,
           "max_force below the static pivot-onset force: refused before solving (%s)", err.msg);
    solved_free(&rep);
    st = run(0.05, 50.0, 0.0, &rep, &err);
    tap_ok(st == TLDR_ERR_INFEASIBLE && strstr(err.msg, "must exceed task.step_height"),
           "stroke below the step height: refused (%s)", err.msg);
    solved_free(&rep);
    return tap_done();
}
