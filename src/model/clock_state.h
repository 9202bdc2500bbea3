/* A model wrapper that appends one state, clock [s], with d clock/dt = 1, after the inner model's states.
 *
 * The OCP engine bounds each phase's duration only. A clock state, continuous across phases, from 0 at the start,
 * turns "the durations sum to (at most) the horizon" into a state bound: multi-phase tasks with a fixed horizon
 * (a min_effort roll on a fixed contact schedule) need exactly that. The clock comes after the inner states, so
 * the inner state, control and output indices are unchanged; its name is "clock". Work buffers are allocated once
 * at creation, so evaluation does not allocate. Derivatives are the inner model's, re-indexed (the clock row is
 * constant). */
#ifndef TLDR_MODEL_CLOCK_STATE_H
#define TLDR_MODEL_CLOCK_STATE_H

#include "model/model.h"

/* Wraps `inner` (borrowed: must outlive out). Free with tldr_model_destroy. */
tldr_status tldr_clock_model_create(tldr_model *out, const tldr_model *inner, tldr_error *err);

#endif
