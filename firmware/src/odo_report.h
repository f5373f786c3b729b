/* odo_report.h - the rules the core applies to the algorithms' reports around their steps:
 * the cleared report, the step's status and sensor-status bits in each report, SCMT's degraded
 * mode, a refused report frame, and when SCMT's report may bound the INS's. Internal to the core. */
#ifndef ODO_REPORT_H
#define ODO_REPORT_H

#include <stdbool.h>
#include <stdint.h>
#include "odo/odo.h"

/** Every field of `r` zero (direction unknown), with `status` and the timestamp `now_us`. Cannot fail. */
void odo_report_clear(odo_report_t *r, odo_status_t status, uint32_t now_us);

/** The step's sensor-status bits of the bus given the IMU's presence in the parameters: with an
    IMU, the receiver's bits (`canrx_status`) as they are; without one, ODO_SS_IMU_NOT_PRESENT and
    only the receiver's ODO_SS_BALISE_ERROR, and `*accel_ok` false. Cannot fail. */
uint32_t odo_report_bus_status(bool imu_present, uint32_t canrx_status, bool *accel_ok);

/** SCMT's report after its step: the step's sensor-status bits `ss` added, ODO_MODE_DEGRADED in
    dead reckoning or on an IMU timeout, and the step's status `rc`. Cannot fail. */
void odo_report_scmt_done(odo_report_t *rep, odo_status_t rc, uint32_t ss);

/** The INS report's status: its own step's `ins_rc` where that failed, else the step's status
    `rc` unless that is SCMT's transmit failure (ODO_E_TX is not the INS's). Cannot fail. */
odo_status_t odo_report_ins_status(odo_status_t ins_rc, odo_status_t rc);

/** A report whose frames the transmitter refused (`tx_rc` not ODO_OK): ODO_SS_CAN_TX_ERROR set,
    and its status ODO_E_TX where it was ODO_OK; returns the step's status `rc` with the same
    rule. Unchanged for ODO_OK. Cannot fail. */
odo_status_t odo_report_tx_done(odo_report_t *rep, odo_status_t tx_rc, odo_status_t rc);

/** SCMT's report where its step was good (status ODO_OK), else `otherwise`: SCMT's interval
    joins the INS's only from a good SCMT step. Cannot fail. */
const odo_report_t *odo_report_scmt_if_good(const odo_report_t *scmt, const odo_report_t *otherwise);

#endif
