/* odo_axles.h - what the core decides about the axles as a pair, before the estimators: the
 * measurement of an axle whose registers could not be read, and the dead tachometer.
 * Internal to the core. */
#ifndef ODO_AXLES_H
#define ODO_AXLES_H

#include <stdbool.h>
#include "odo/odo.h"

/** The measurement of an axle whose capture registers could not be read or were refused
    (git_update failed): no speed, no distance, ODO_SS_TACHO_HAL_FAULT; the tachometer's
    constants and whether it has measured come from its state `g`. Cannot fail. */
void odo_axles_unread(const git_state_t *g, git_meas_t *m);

/** A tachometer silent (both channels) for ODO_CFG_TACHO_DEAD_US while the other, healthy axle
    rolls faster than ODO_CFG_TACHO_DEAD_MIN_MPS is dead: both channel-fault bits are set in its
    measurement (odo.h), so that every algorithm isolates it as a fault rather than as a wheel at
    rest. It stays dead (`dead[i]`) until it gives an edge again. Cannot fail. */
void odo_axles_dead(bool dead[ODO_TACHO_MAX], const git_state_t git[ODO_TACHO_MAX], git_meas_t axle[ODO_TACHO_MAX]);

#endif
