/* odo.c - init and step of the odometry core: the order of one cycle (timer, axles, bus,
 * SCMT, INS/GIT, frames). What is decided on the way is in its own module: the axles as a pair
 * (odo_axles.c), the rules of the reports (odo_report.c), the frames (odo_frames.c). */
#include <stddef.h>
#include "odo/odo.h"
#include "odo/odo_hal.h"
#include "odo_config.h"
#include "git.h"
#include "odo_frames.h"
#include "canrx.h"
#include "scmt.h"
#include "ins.h"
#include "algo.h"
#include "ins_unaided.h"
#include "odo_axles.h"
#include "odo_report.h"

#define ODO_INIT_MAGIC 0x0D0C0DE5U

odo_status_t odo_init(odo_state_t *st, const odo_params_t *params)
{
    odo_internal_t *c;
    odo_status_t rc;
    uint32_t i;
    uint32_t now;
    if ((st == NULL) || (params == NULL))
    {
        return ODO_E_NULL;
    }
    c = &st->internal;
    c->init_magic = 0U;
    rc = odo_params_check(params);
    if (rc != ODO_OK)
    {
        return rc;
    }
    c->params = *params;
    now = odo_hal_timer_us();
    for (i = 0U; i < ODO_TACHO_MAX; i++)
    {
        odo_hal_capture_t cap;
        rc = odo_hal_capture_read(i, &cap);
        if (rc != ODO_OK)
        {
            return ODO_E_HAL;
        }
        rc = git_init(&c->git[i], &params->tacho[i], &cap, now);
        if (rc != ODO_OK)
        {
            return rc;
        }
    }
    rc = canrx_init(&c->canrx);
    if (rc != ODO_OK)
    {
        return rc;
    }
    rc = scmt_init(&c->scmt);
    if (rc != ODO_OK)
    {
        return rc;
    }
    rc = ins_init(&c->ins, params, NULL);
    if (rc != ODO_OK)
    {
        return rc;
    }
    odo_frames_init(c->tx_counter);
    c->tacho_dead[0] = false;
    c->tacho_dead[1] = false;
    c->kin_valid = false;
    c->kin_dmin_um = 0;
    c->kin_dmax_um = 0;
    c->kin_vmin = 0.0f;
    c->kin_vmax = 0.0f;
    c->prev_timer_us = now;
    c->init_magic = ODO_INIT_MAGIC;
    return ODO_OK;
}

static odo_status_t odo_read_can(odo_internal_t *c, uint32_t now, uint32_t *ss)
{
    odo_status_t rc = ODO_OK;
    bool done = false;
    uint32_t n;
    (void)canrx_begin_step(&c->canrx);
    for (n = 0U; (n < ODO_CFG_CAN_RX_MAX_PER_STEP) && (!done); n++)
    {
        odo_hal_can_frame_t f;
        const odo_status_t r = odo_hal_can_receive(&f);
        if (r == ODO_E_EMPTY)
        {
            done = true;
        }
        else if (r != ODO_OK)
        {
            rc = ODO_E_HAL;
            done = true;
        }
        else
        {
            (void)canrx_frame(&c->canrx, &f, now);
        }
    }
    if (!done)
    {
        *ss |= ODO_SS_CAN_RX_OVERFLOW;
    }
    return rc;
}

/* The step's period from the timer: ODO_E_TIMING (and ODO_SS_TIMING) when it is zero or above
   ODO_CFG_MAX_STEP_US; the algorithms then see 1 us, or at most ODO_CFG_MAX_STEP_US. */
static uint32_t odo_period(odo_internal_t *c, uint32_t now, odo_status_t *rc, uint32_t *ss)
{
    uint32_t dt = now - c->prev_timer_us; /* wrap-safe */
    c->prev_timer_us = now;
    if ((dt == 0U) || (dt > ODO_CFG_MAX_STEP_US))
    {
        *rc = ODO_E_TIMING;
        *ss |= ODO_SS_TIMING;
        if (dt == 0U)
        {
            dt = 1U;
        }
        else
        {
            /* a longer step (timer jump) is not integrated as such: the algorithms see at
               most ODO_CFG_MAX_STEP_US, which keeps every integral finite (issue #9) */
            dt = ODO_CFG_MAX_STEP_US;
        }
    }
    return dt;
}

/* Each axle's registers to its measurement; ODO_E_HAL when one could not be read or was
   refused (rc kept if already set), the dead tachometers marked. */
static odo_status_t odo_read_axles(odo_internal_t *c, uint32_t now, uint32_t dt, git_meas_t axle[ODO_TACHO_MAX],
                                   odo_status_t rc)
{
    odo_status_t out = rc;
    uint32_t i;
    for (i = 0U; i < ODO_TACHO_MAX; i++)
    {
        odo_hal_capture_t cap;
        odo_status_t r = odo_hal_capture_read(i, &cap);
        if (r == ODO_OK)
        {
            r = git_update(&c->git[i], &cap, now, dt, &axle[i]);
        }
        if (r != ODO_OK)
        {
            odo_axles_unread(&c->git[i], &axle[i]);
            if (out == ODO_OK)
            {
                out = ODO_E_HAL;
            }
        }
    }
    odo_axles_dead(c->tacho_dead, c->git, axle);
    return out;
}

/* The INS/GIT step's inputs: the axles as SCMT had them, the receiver's IMU, balise and radar,
   and SCMT's report of the step without its braking hold (scmt_held_report). */
static void odo_ins_input(const odo_internal_t *c, const scmt_input_t *in, uint32_t now, const odo_report_t *scmt,
                          ins_input_t *ins_in)
{
    uint32_t i;
    ins_in->axle[0] = in->axle[0];
    ins_in->axle[1] = in->axle[1];
    ins_in->imu_ok = in->imu_ok;
    ins_in->gyro_ok = in->imu_ok && c->canrx.have_gyro;
    for (i = 0U; i < 3U; i++)
    {
        ins_in->f_mps2[i] = c->canrx.accel_mps2[i];
        ins_in->w_rps[i] = c->canrx.gyro_rps[i];
    }
    ins_in->imu_age_us = in->imu_age_us;
    ins_in->balise = &c->canrx.balise;
    ins_in->balise_age_us = now - c->canrx.balise.rx_us;
    ins_in->radar_ok = c->canrx.radar_pending;
    ins_in->radar_v_mps = c->canrx.radar_v_mps;
    ins_in->radar_age_us = now - c->canrx.radar_rx_us;
    ins_in->dt_us = in->dt_us;
    ins_in->brake_bound = odo_report_scmt_if_good(scmt, NULL);
}

odo_status_t odo_step(odo_state_t *st, odo_output_t *out)
{
    odo_status_t rc = ODO_OK;
    odo_status_t r;
    scmt_input_t in;
    ins_input_t ins_in;
    odo_report_t scmt_unheld;
    uint32_t ss = 0U;
    uint32_t now;
    uint32_t dt;
    bool accel_ok = false;
    odo_report_t *rep;
    odo_internal_t *c;
    if ((st == NULL) || (out == NULL))
    {
        return ODO_E_NULL;
    }
    c = &st->internal;
    if (c->init_magic != ODO_INIT_MAGIC)
    {
        return ODO_E_NOT_INIT;
    }
    now = odo_hal_timer_us();
    dt = odo_period(c, now, &rc, &ss);
    rc = odo_read_axles(c, now, dt, in.axle, rc);
    /* the bus is read in every case: balise fixes come on it too */
    r = odo_read_can(c, now, &ss);
    rc = (rc == ODO_OK) ? r : rc;
    (void)canrx_end_step(&c->canrx, now, &accel_ok);
    ss |= odo_report_bus_status(c->params.imu.present != 0U, c->canrx.status, &accel_ok);
    in.imu_ok = accel_ok;
    in.accel_x_mps2 = c->canrx.accel_mps2[0];
    in.imu_age_us = now - c->canrx.last_accel_us;
    in.dt_us = dt;

    rep = &out->report[ODO_ALGO_SCMT];
    odo_report_clear(rep, ODO_OK, now);
    r = scmt_step(&c->scmt, &c->params, &in, rep);
    rc = (rc == ODO_OK) ? r : rc;
    odo_report_scmt_done(rep, rc, ss);
    scmt_unheld = *rep;
    scmt_held_report(&c->scmt, rep);
    r = odo_frames_transmit(c->tx_counter, rep, (uint32_t)ODO_ALGO_SCMT);
    rc = odo_report_tx_done(rep, r, rc);
    scmt_unheld.status = rep->status;
    scmt_unheld.sensor_status = rep->sensor_status;

    odo_ins_input(c, &in, now, &scmt_unheld, &ins_in);
    rep = &out->report[ODO_ALGO_INS_GIT];
    odo_report_clear(rep, ODO_OK, now);
    r = ins_step(&c->ins, &c->params, &ins_in, rep);
    if (r == ODO_OK)
    {
        ins_unaided_bound(st, accel_ok, odo_report_scmt_if_good(&scmt_unheld, rep), rep, dt);
    }
    rep->status = odo_report_ins_status(r, rc);
    rc = (rc == ODO_OK) ? r : rc;
    rep->sensor_status |= ss;
    r = odo_frames_transmit(c->tx_counter, rep, (uint32_t)ODO_ALGO_INS_GIT);
    return odo_report_tx_done(rep, r, rc);
}

uint32_t odo_ins_balises(const odo_state_t *st)
{
    uint32_t n = 0U;
    if ((st != NULL) && (st->internal.init_magic == ODO_INIT_MAGIC))
    {
        n = st->internal.ins.balises;
    }
    return n;
}
