/* sim_settings.c — defaults, validation and the robot-derived ("auto") values of the simulator's settings. */
#include <math.h>
#include <string.h>

#include "core/constants.h"
#include "sim/sim_settings.h"

/* Gravity used to size the contacts when the robot's is 0 (a weightless robot still needs a stiffness): the Moon's. */
#define SIM_REFERENCE_GRAVITY 1.62

void tldr_sim_settings_default(tldr_sim_settings *s)
{
    memset(s, 0, sizeof *s);
    s->contact.exponent = 1.5;
    s->contact.penetration_m = 5e-4;
    s->contact.damping_ratio = 1.0;
    s->contact.friction_speed_mps = 1e-3;
    s->end_stop.penetration_m = 2e-4;
    s->end_stop.damping_ratio = 1.0;
    s->actuator.bandwidth_hz = 30.0;
    s->actuator.damping_ratio = 1.0;
    s->actuator.speed_band = 0.1;
    s->integrator.rtol = 1e-6;
    s->integrator.atol_position_m = 1e-8;
    s->integrator.atol_velocity_mps = 1e-6;
    s->integrator.max_step_s = 5e-3;
    s->integrator.max_steps = 1000000;
    s->verify.angle_tol_rad = 0.02;
    s->verify.rate_tol_radps = 0.05;
    s->verify.tracking_tol_m = 5e-3;
    s->verify.saturation_max_s = 0.05;
    s->verify.speed_tol = 0.1;
    s->verify.liftoff_max_s = 0.02;
    s->verify.slip_speed_mps = 0.01;
    s->verify.slip_max_m = 0.01;
    s->verify.spike_factor = 3.0;
    s->verify.touchdown_max_mps = 0.05;
    s->verify.energy_tol = 1e-3;
    s->verify.flush_m = 1e-3;
    s->settle_s = 1.0;
    s->output_rate_hz = 200.0;
}

typedef struct rule {
    const char *key;
    double v;
    double lo;
    int lo_open; /* 1: v > lo, 0: v >= lo */
} rule;

tldr_status tldr_sim_settings_check(const tldr_sim_settings *s, tldr_error *err)
{
    if (!s) return tldr_error_set(err, TLDR_ERR_INVALID, "simulate: settings are NULL");
    const rule rules[] = {
        {"simulate.contact.exponent", s->contact.exponent, 1.0, 0},
        {"simulate.contact.penetration", s->contact.penetration_m, 0.0, 1},
        {"simulate.contact.stiffness", s->contact.stiffness, 0.0, 0},
        {"simulate.contact.damping_ratio", s->contact.damping_ratio, 0.0, 0},
        {"simulate.contact.damping", s->contact.damping_spm, 0.0, 0},
        {"simulate.contact.friction_speed", s->contact.friction_speed_mps, 0.0, 1},
        {"simulate.end_stop.penetration", s->end_stop.penetration_m, 0.0, 1},
        {"simulate.end_stop.stiffness", s->end_stop.stiffness, 0.0, 0},
        {"simulate.end_stop.damping_ratio", s->end_stop.damping_ratio, 0.0, 0},
        {"simulate.end_stop.damping", s->end_stop.damping_spm, 0.0, 0},
        {"simulate.actuator.bandwidth", s->actuator.bandwidth_hz, 0.0, 1},
        {"simulate.actuator.damping_ratio", s->actuator.damping_ratio, 0.0, 0},
        {"simulate.actuator.kp", s->actuator.kp_Npm, 0.0, 0},
        {"simulate.actuator.kd", s->actuator.kd_Nspm, 0.0, 0},
        {"simulate.actuator.speed_band", s->actuator.speed_band, 0.0, 1},
        {"simulate.actuator.hold", s->actuator.hold_s, 0.0, 0},
        {"simulate.integrator.rtol", s->integrator.rtol, 0.0, 1},
        {"simulate.integrator.atol_position", s->integrator.atol_position_m, 0.0, 1},
        {"simulate.integrator.atol_velocity", s->integrator.atol_velocity_mps, 0.0, 1},
        {"simulate.integrator.max_step", s->integrator.max_step_s, 0.0, 1},
        {"simulate.verify.angle_tol", s->verify.angle_tol_rad, 0.0, 1},
        {"simulate.verify.rate_tol", s->verify.rate_tol_radps, 0.0, 1},
        {"simulate.verify.tracking_tol", s->verify.tracking_tol_m, 0.0, 1},
        {"simulate.verify.saturation_max", s->verify.saturation_max_s, 0.0, 0},
        {"simulate.verify.speed_tol", s->verify.speed_tol, 0.0, 0},
        {"simulate.verify.liftoff_max", s->verify.liftoff_max_s, 0.0, 0},
        {"simulate.verify.slip_speed", s->verify.slip_speed_mps, 0.0, 1},
        {"simulate.verify.slip_max", s->verify.slip_max_m, 0.0, 0},
        {"simulate.verify.spike_factor", s->verify.spike_factor, 0.0, 1},
        {"simulate.verify.touchdown_max", s->verify.touchdown_max_mps, 0.0, 1},
        {"simulate.verify.energy_tol", s->verify.energy_tol, 0.0, 1},
        {"simulate.verify.flush", s->verify.flush_m, 0.0, 0},
        {"simulate.settle", s->settle_s, 0.0, 0},
        {"simulate.output_rate", s->output_rate_hz, 0.0, 1},
    };
    for (size_t k = 0; k < sizeof rules / sizeof rules[0]; k++) {
        const rule *r = &rules[k];
        int ok = isfinite(r->v) && (r->lo_open ? r->v > r->lo : r->v >= r->lo);
        if (!ok)
            return tldr_error_set(err, TLDR_ERR_INPUT, "%s = %g: must be finite and %s %g", r->key, r->v,
                                  r->lo_open ? ">" : ">=", r->lo);
    }
    if (s->integrator.max_steps <= 0)
        return tldr_error_set(err, TLDR_ERR_INPUT, "simulate.integrator.max_steps = %ld: must be > 0",
                              s->integrator.max_steps);
    if (s->actuator.force_only != 0 && s->actuator.force_only != 1)
        return tldr_error_set(err, TLDR_ERR_INPUT, "simulate.actuator.force_only = %d: must be 0 or 1",
                              s->actuator.force_only);
    return TLDR_OK;
}

tldr_status tldr_sim_settings_resolve(const tldr_sim_settings *s, const tldr_consistent_params *robot,
                                      tldr_sim_settings *out, tldr_error *err)
{
    tldr_status st = tldr_sim_settings_check(s, err);
    if (st != TLDR_OK) return st;
    if ((st = tldr_consistent_params_check(robot, err)) != TLDR_OK) return st;
    *out = *s;
    const double g = robot->g > 0.0 ? robot->g : SIM_REFERENCE_GRAVITY, n = s->contact.exponent;
    const double weight = (robot->M + robot->K * robot->m_r) * g;
    /* contact: the whole weight on one contact compresses it by `penetration`; c makes the robot's vertical bounce
     * on that contact (linearised stiffness n m g / delta0) have the given damping ratio */
    if (out->contact.stiffness == 0.0) out->contact.stiffness = weight / pow(s->contact.penetration_m, n);
    if (out->contact.damping_spm == 0.0)
        out->contact.damping_spm = 2.0 * s->contact.damping_ratio * sqrt(n / (g * s->contact.penetration_m));
    /* end stop: F_max compresses it by its `penetration`; c damps the moving mass on the loaded stop */
    if (out->end_stop.stiffness == 0.0) out->end_stop.stiffness = robot->F_max / pow(s->end_stop.penetration_m, n);
    if (out->end_stop.damping_spm == 0.0)
        out->end_stop.damping_spm =
            2.0 * s->end_stop.damping_ratio * sqrt(n * robot->m_r / (robot->F_max * s->end_stop.penetration_m));
    /* position loop: a second-order system of bandwidth f on the moving mass */
    const double w = TLDR_TWO_PI * s->actuator.bandwidth_hz;
    if (out->actuator.kp_Npm == 0.0) out->actuator.kp_Npm = robot->m_r * w * w;
    if (out->actuator.kd_Nspm == 0.0) out->actuator.kd_Nspm = 2.0 * s->actuator.damping_ratio * robot->m_r * w;
    return TLDR_OK;
}
