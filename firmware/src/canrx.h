/* canrx.h - decode of the IMU (IMU_ACCEL 0x100, IMU_GYRO 0x101), RADAR_SPEED (0x110), BTM_BALISE (0x120)
 * and GNSS_PVT (0x130) frames with E2E checks. */
#ifndef ODO_CANRX_H
#define ODO_CANRX_H

#include <stdint.h>
#include "odo/odo.h"
#include "odo/odo_hal.h"

#define CANRX_ID_IMU_ACCEL 0x100U
#define CANRX_ID_IMU_GYRO  0x101U
#define CANRX_ID_RADAR_SPEED 0x110U
#define CANRX_ID_BTM_BALISE 0x120U
#define CANRX_ID_GNSS_PVT   0x130U

/** Reset the receiver. ODO_OK or ODO_E_NULL. */
odo_status_t canrx_init(canrx_state_t *rx);

/** Start a step: clears the per-step status and sums. ODO_OK or ODO_E_NULL. */
odo_status_t canrx_begin_step(canrx_state_t *rx);

/** Check and decode one received frame (other identifiers are ignored). ODO_OK or ODO_E_NULL. */
odo_status_t canrx_frame(canrx_state_t *rx, const odo_hal_can_frame_t *f, uint32_t now_us);

/** End a step: timeouts (IMU, radar, GNSS), mean acceleration. `accel_ok` tells whether accel_mps2 is usable now.
    Sets ODO_SS_RADAR_NOT_USED when a fitted radar gave no usable speed this step, ODO_SS_GNSS_NO_FIX likewise. */
odo_status_t canrx_end_step(canrx_state_t *rx, uint32_t now_us, bool *accel_ok);

#endif
