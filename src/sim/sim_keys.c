/* The simulate: block's keys onto tldr_sim_settings (sim_settings.h, tldr_sim_settings_set): one row per key. */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/sim_settings.h"

typedef enum { KEY_NUMBER, KEY_AUTO_NUMBER, KEY_BOOL, KEY_LONG } key_kind;

static const struct sim_key {
    const char *name;
    key_kind kind;
    size_t offset;
} keys[] = {
#define K(name, kind, field) {name, kind, offsetof(tldr_sim_settings, field)}
    K("settle", KEY_NUMBER, settle_s),
    K("output_rate", KEY_NUMBER, output_rate_hz),
    K("contact.exponent", KEY_NUMBER, contact.exponent),
    K("contact.penetration", KEY_NUMBER, contact.penetration_m),
    K("contact.stiffness", KEY_AUTO_NUMBER, contact.stiffness),
    K("contact.damping_ratio", KEY_NUMBER, contact.damping_ratio),
    K("contact.damping", KEY_AUTO_NUMBER, contact.damping_spm),
    K("contact.friction_speed", KEY_NUMBER, contact.friction_speed_mps),
    K("end_stop.penetration", KEY_NUMBER, end_stop.penetration_m),
    K("end_stop.stiffness", KEY_AUTO_NUMBER, end_stop.stiffness),
    K("end_stop.damping_ratio", KEY_NUMBER, end_stop.damping_ratio),
    K("end_stop.damping", KEY_AUTO_NUMBER, end_stop.damping_spm),
    K("actuator.bandwidth", KEY_NUMBER, actuator.bandwidth_hz),
    K("actuator.damping_ratio", KEY_NUMBER, actuator.damping_ratio),
    K("actuator.kp", KEY_AUTO_NUMBER, actuator.kp_Npm),
    K("actuator.kd", KEY_AUTO_NUMBER, actuator.kd_Nspm),
    K("actuator.speed_band", KEY_NUMBER, actuator.speed_band),
    K("actuator.hold", KEY_NUMBER, actuator.hold_s),
    K("actuator.force_only", KEY_BOOL, actuator.force_only),
    K("integrator.rtol", KEY_NUMBER, integrator.rtol),
    K("integrator.atol_position", KEY_NUMBER, integrator.atol_position_m),
    K("integrator.atol_velocity", KEY_NUMBER, integrator.atol_velocity_mps),
    K("integrator.max_step", KEY_NUMBER, integrator.max_step_s),
    K("integrator.max_steps", KEY_LONG, integrator.max_steps),
    K("verify.angle_tol", KEY_NUMBER, verify.angle_tol_rad),
    K("verify.rate_tol", KEY_NUMBER, verify.rate_tol_radps),
    K("verify.tracking_tol", KEY_NUMBER, verify.tracking_tol_m),
    K("verify.saturation_max", KEY_NUMBER, verify.saturation_max_s),
    K("verify.speed_tol", KEY_NUMBER, verify.speed_tol),
    K("verify.liftoff_max", KEY_NUMBER, verify.liftoff_max_s),
    K("verify.slip_speed", KEY_NUMBER, verify.slip_speed_mps),
    K("verify.slip_max", KEY_NUMBER, verify.slip_max_m),
    K("verify.spike_factor", KEY_NUMBER, verify.spike_factor),
    K("verify.touchdown_max", KEY_NUMBER, verify.touchdown_max_mps),
    K("verify.energy_tol", KEY_NUMBER, verify.energy_tol),
    K("verify.flush", KEY_NUMBER, verify.flush_m),
#undef K
};

const char *tldr_sim_settings_key(int k) { return k >= 0 && k < (int)(sizeof keys / sizeof keys[0]) ? keys[k].name : NULL; }

tldr_status tldr_sim_settings_set(tldr_sim_settings *s, const char *key, const char *value, tldr_error *err)
{
    const struct sim_key *k = NULL;
    for (size_t i = 0; i < sizeof keys / sizeof keys[0] && !k; i++)
        if (strcmp(keys[i].name, key) == 0) k = &keys[i];
    if (!k) {
        char list[1536] = "";
        for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "", keys[i].name);
        return tldr_error_set(err, TLDR_ERR_INPUT, "unknown key simulate.%s; accepted keys in simulate: %s", key, list);
    }
    char *field = (char *)s + k->offset, *end = NULL;
    if (k->kind == KEY_BOOL) {
        const int yes = strcmp(value, "true") == 0, no = strcmp(value, "false") == 0;
        if (!yes && !no) return tldr_error_set(err, TLDR_ERR_INPUT, "simulate.%s must be true or false (got %s)", key, value);
        *(int *)(void *)field = yes;
        return TLDR_OK;
    }
    if (k->kind == KEY_AUTO_NUMBER && strcmp(value, "auto") == 0) {
        *(double *)(void *)field = 0.0; /* 0 = derived from the robot (sim_settings.h) */
        return TLDR_OK;
    }
    errno = 0;
    const double v = strtod(value, &end);
    if (end == value || *end || errno || !isfinite(v))
        return tldr_error_set(err, TLDR_ERR_INPUT, "simulate.%s must be a finite number%s (got %s)", key,
                              k->kind == KEY_AUTO_NUMBER ? " or auto" : "", value);
    if (k->kind == KEY_LONG) {
        if (v != floor(v) || v < 1 || v > 1e12)
            return tldr_error_set(err, TLDR_ERR_INPUT, "simulate.%s must be a positive integer (got %s)", key, value);
        *(long *)(void *)field = (long)v;
    } else {
        *(double *)(void *)field = v;
    }
    /* the range of each value is the settings check's, with its message */
    return tldr_sim_settings_check(s, err);
}
