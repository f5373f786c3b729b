/* odo_report.c - the rules around the algorithms' reports (odo_report.h). */
#include <stddef.h>
#include "odo_report.h"

void odo_report_clear(odo_report_t *r, odo_status_t status, uint32_t now_us)
{
    r->status = status;
    r->timestamp_us = now_us;
    r->d_est_um = 0;
    r->d_min_um = 0;
    r->d_max_um = 0;
    r->v_est_mps = 0.0f;
    r->v_min_mps = 0.0f;
    r->v_max_mps = 0.0f;
    r->a_mps2 = 0.0f;
    r->direction = (uint8_t)ODO_DIR_UNKNOWN;
    r->standstill = false;
    r->resolution_m = 0.0f;
    r->age_us = 0U;
    r->sensor_status = 0U;
    r->mode = 0U;
}

uint32_t odo_report_bus_status(bool imu_present, uint32_t canrx_status, bool *accel_ok)
{
    uint32_t ss;
    if (imu_present)
    {
        ss = canrx_status;
    }
    else
    {
        *accel_ok = false;
        ss = ODO_SS_IMU_NOT_PRESENT | (canrx_status & ODO_SS_BALISE_ERROR);
    }
    return ss;
}

void odo_report_scmt_done(odo_report_t *rep, odo_status_t rc, uint32_t ss)
{
    rep->sensor_status |= ss;
    if (((rep->mode & ODO_MODE_DEAD_RECKONING) != 0U) || ((ss & ODO_SS_IMU_TIMEOUT) != 0U))
    {
        rep->mode |= ODO_MODE_DEGRADED;
    }
    rep->status = rc;
}

odo_status_t odo_report_ins_status(odo_status_t ins_rc, odo_status_t rc)
{
    odo_status_t s = ins_rc;
    if ((ins_rc == ODO_OK) && (rc != ODO_E_TX))
    {
        s = rc;
    }
    return s;
}

odo_status_t odo_report_tx_done(odo_report_t *rep, odo_status_t tx_rc, odo_status_t rc)
{
    odo_status_t out = rc;
    if (tx_rc != ODO_OK)
    {
        rep->sensor_status |= ODO_SS_CAN_TX_ERROR;
        if (rep->status == ODO_OK)
        {
            rep->status = tx_rc;
        }
        if (rc == ODO_OK)
        {
            out = tx_rc;
        }
    }
    return out;
}

const odo_report_t *odo_report_scmt_if_good(const odo_report_t *scmt, const odo_report_t *otherwise)
{
    return (scmt->status == ODO_OK) ? scmt : otherwise;
}
