/* scmt.h - SCMT odometry: two tachometers on independent axles plus the longitudinal accelerometer. */
#ifndef ODO_SCMT_H
#define ODO_SCMT_H

#include <stdint.h>
#include "odo/odo.h"

/** Inputs of one SCMT step. */
typedef struct
{
    git_meas_t axle[ODO_TACHO_MAX]; /**< tachometer measurements of this step */
    bool       imu_ok;              /**< accelerometer present, fresh and not saturated */
    float      accel_x_mps2;        /**< longitudinal specific force (a + g sin(theta)) [m/s^2] */
    uint32_t   imu_age_us;          /**< age of the newest accepted IMU_ACCEL frame [us] */
    uint32_t   dt_us;               /**< step period [us] */
} scmt_input_t;

/** Reset: distance 0, no motion. ODO_OK or ODO_E_NULL. */
odo_status_t scmt_init(scmt_state_t *s);

/** One step. Fills every field of `r` except status, timestamp and the CAN/IMU status bits. ODO_OK or ODO_E_NULL / ODO_E_PARAM_RANGE. */
odo_status_t scmt_step(scmt_state_t *s, const odo_params_t *p, const scmt_input_t *in, odo_report_t *r);
/** SCMT's report r of this step (from scmt_step) with, while a braking's dead-reckoned edges are
    held (scmt_brake_hold), those edges of speed and distance in the direction of travel. */
void scmt_held_report(const scmt_state_t *s, odo_report_t *r);

#endif
