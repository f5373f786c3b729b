/* canrx.c - IMU, radar, balise and GNSS frames from the vehicle bus, per interfaces/can/odosil.dbc. */
#include <stddef.h>
#include "canrx.h"
#include "e2e.h"
#include "odo_config.h"

#define CANRX_ACCEL_LSB 0.001f
#define CANRX_GYRO_LSB  0.0001f
#define CANRX_KMH100_TO_MPS (0.01f / 3.6f) /* RADAR_SPEED_Speed LSB 0.01 km/h [m/s] */
#define CANRX_KMH10_TO_MPS  (0.1f / 3.6f)  /* GNSS_PVT_Speed LSB 0.1 km/h [m/s] */

/* Little-endian signed 32 bits of b[0..3]. */
static int64_t canrx_le_i32(const uint8_t *b)
{
    const uint32_t raw = ((uint32_t)b[0] | ((uint32_t)b[1] << 8U)) |
                         (((uint32_t)b[2] << 16U) | ((uint32_t)b[3] << 24U));
    int64_t v = (int64_t)raw;
    if (raw >= 0x80000000U)
    {
        v -= (int64_t)0x100000000LL;
    }
    return v;
}

/* Signed speed from a magnitude and the DBC direction (1 towards A, 2 towards B); false when
   the direction is unknown (0) or invalid (3). */
static bool canrx_signed_speed(float mag, uint32_t dir, float *v)
{
    bool ok = true;
    if (dir == 1U)
    {
        *v = mag;
    }
    else if (dir == 2U)
    {
        *v = -mag;
    }
    else
    {
        ok = false;
    }
    return ok;
}

static int16_t canrx_le_i16(const uint8_t *b)
{
    const uint16_t u = (uint16_t)((uint16_t)b[0] | (uint16_t)((uint16_t)b[1] << 8U));
    int16_t s;
    if (u >= 0x8000U)
    {
        const int32_t wide = (int32_t)u - 65536; /* two's complement of 16 bits, in range */
        s = (int16_t)wide;
    }
    else
    {
        s = (int16_t)u;
    }
    return s;
}

static void canrx_stream_init(canrx_stream_t *st)
{
    st->have_rx = false;
    st->last_rx_us = 0U;
    st->held = 0U;
}

/* Arrival of a frame of a periodic stream whose sender sends at least every period_max_us:
   true when the frame may be used as to its age. A frame continuing the stream after a
   longer silence than period_max_us + ODO_CFG_CAN_STALE_US was sent no later than
   period_max_us after the last one received, so it is stale however fresh its rx stamp; so
   may be every frame the sender's transmit buffer held through the silence. The first
   ODO_CFG_CAN_TX_BUFFER_FRAMES frames received after the silence are therefore not used,
   whatever their checks give (a corrupted one was one of them too). Wrap-safe. */
static bool canrx_arrival(canrx_state_t *rx, canrx_stream_t *st, const odo_hal_can_frame_t *f,
                          uint32_t period_max_us)
{
    bool fresh = true;
    if (st->have_rx && ((f->rx_us - st->last_rx_us) > (period_max_us + ODO_CFG_CAN_STALE_US)))
    {
        st->held = ODO_CFG_CAN_TX_BUFFER_FRAMES;
    }
    st->have_rx = true;
    st->last_rx_us = f->rx_us;
    if (st->held > 0U)
    {
        st->held--;
        rx->status |= ODO_SS_CAN_STALE;
        fresh = false;
    }
    return fresh;
}

odo_status_t canrx_init(canrx_state_t *rx)
{
    uint32_t i;
    if (rx == NULL)
    {
        return ODO_E_NULL;
    }
    rx->accel_e2e.have_counter = false;
    rx->accel_e2e.last_counter = 0U;
    rx->gyro_e2e.have_counter = false;
    rx->gyro_e2e.last_counter = 0U;
    canrx_stream_init(&rx->accel_arrival);
    canrx_stream_init(&rx->gyro_arrival);
    canrx_stream_init(&rx->radar_arrival);
    rx->last_accel_us = 0U;
    rx->last_gyro_us = 0U;
    rx->have_accel = false;
    rx->have_gyro = false;
    for (i = 0U; i < 3U; i++)
    {
        rx->accel_sum[i] = 0.0f;
        rx->accel_mps2[i] = 0.0f;
        rx->gyro_rps[i] = 0.0f;
    }
    rx->accel_n = 0U;
    rx->balise_e2e.have_counter = false;
    rx->balise_e2e.last_counter = 0U;
    rx->balise.pending = false;
    rx->balise.group_id = 0U;
    rx->balise.position_um = 0;
    rx->balise.accuracy_m = 0.0f;
    rx->balise.rx_us = 0U;
    rx->radar_e2e.have_counter = false;
    rx->radar_e2e.last_counter = 0U;
    rx->radar_fitted = false;
    rx->radar_pending = false;
    rx->radar_usable = false;
    rx->radar_v_mps = 0.0f;
    rx->radar_quality = 0U;
    rx->radar_rx_us = 0U;
    rx->last_radar_us = 0U;
    rx->gnss_e2e.have_counter = false;
    rx->gnss_e2e.last_counter = 0U;
    rx->gnss_fitted = false;
    rx->gnss_fix = false;
    rx->gnss_pos_um = 0;
    rx->gnss_v_mps = 0.0f;
    rx->gnss_accuracy_m = 0.0f;
    rx->last_gnss_us = 0U;
    rx->status = 0U;
    return ODO_OK;
}

odo_status_t canrx_begin_step(canrx_state_t *rx)
{
    uint32_t i;
    if (rx == NULL)
    {
        return ODO_E_NULL;
    }
    for (i = 0U; i < 3U; i++)
    {
        rx->accel_sum[i] = 0.0f;
    }
    rx->accel_n = 0U;
    rx->balise.pending = false;
    rx->radar_pending = false;
    rx->status = 0U;
    return ODO_OK;
}

static uint32_t canrx_e2e_status(e2e_result_t r)
{
    uint32_t s = 0U;
    switch (r)
    {
    case E2E_BAD_CRC:
        s = ODO_SS_CAN_CRC_ERROR;
        break;
    case E2E_REPEATED:
    case E2E_SKIPPED:
        s = ODO_SS_CAN_COUNTER_ERROR;
        break;
    case E2E_BAD_LENGTH:
        s = ODO_SS_CAN_BAD_FRAME;
        break;
    case E2E_OK:
    default:
        s = 0U;
        break;
    }
    return s;
}

/* E2E and age of one frame: true when it may be decoded; otherwise the reason is in status.
   `arrived` is false for a frame set aside by canrx_arrival (its E2E state is still kept). */
static bool canrx_accept(canrx_state_t *rx, e2e_rx_state_t *e2e, const odo_hal_can_frame_t *f, uint32_t now_us,
                         bool arrived)
{
    const e2e_result_t r = e2e_check(e2e, (uint16_t)f->id, f->data, f->dlc);
    bool ok = false;
    if (r != E2E_OK)
    {
        rx->status |= canrx_e2e_status(r);
    }
    else if (!arrived)
    {
        /* reason (ODO_SS_CAN_STALE) in status */
    }
    else if ((now_us - f->rx_us) > ODO_CFG_CAN_STALE_US)
    {
        rx->status |= ODO_SS_CAN_STALE;
    }
    else
    {
        ok = true;
    }
    return ok;
}

/* RADAR_SPEED (DBC): quality nibble, speed u16 x 0.01 km/h, direction 2 bits, valid bit. A
   speed is usable when valid, with a known direction and a quality of at least
   ODO_CFG_RADAR_MIN_QUALITY (a poor surface biases the reading: not used). */
static void canrx_radar(canrx_state_t *rx, const odo_hal_can_frame_t *f, uint32_t now_us)
{
    const bool arrived = canrx_arrival(rx, &rx->radar_arrival, f, ODO_CFG_RADAR_PERIOD_MAX_US);
    if (canrx_accept(rx, &rx->radar_e2e, f, now_us, arrived))
    {
        const uint32_t q = ((uint32_t)f->data[1] >> 4U) & 0x0FU;
        const uint32_t raw = (uint32_t)f->data[2] | ((uint32_t)f->data[3] << 8U);
        const uint32_t dir = (uint32_t)f->data[4] & 0x03U;
        const bool valid = (((uint32_t)f->data[4] & 0x04U) != 0U);
        float v = 0.0f;
        rx->radar_fitted = true;
        rx->last_radar_us = f->rx_us;
        rx->radar_quality = q;
        rx->radar_usable = valid && (q >= ODO_CFG_RADAR_MIN_QUALITY) &&
                           canrx_signed_speed((float)raw * CANRX_KMH100_TO_MPS, dir, &v);
        if (rx->radar_usable)
        {
            rx->radar_pending = true;
            rx->radar_v_mps = v;
            rx->radar_rx_us = f->rx_us;
        }
    }
}

/* GNSS_PVT (DBC): valid bit, direction, position i32 x 0.01 m, speed 12 bits x 0.1 km/h,
   accuracy nibble [m]. Decoded and checked for health only: not fused (firmware/README.md). */
static void canrx_gnss(canrx_state_t *rx, const odo_hal_can_frame_t *f, uint32_t now_us)
{
    if (canrx_accept(rx, &rx->gnss_e2e, f, now_us, true))
    {
        const bool valid = (((uint32_t)f->data[1] & 0x10U) != 0U);
        const uint32_t dir = ((uint32_t)f->data[1] >> 5U) & 0x03U;
        const uint32_t w = (uint32_t)f->data[6] | ((uint32_t)f->data[7] << 8U);
        const uint32_t speed_raw = w & 0x0FFFU;
        const uint32_t acc_raw = (w >> 12U) & 0x0FU;
        const float mag = (float)speed_raw * CANRX_KMH10_TO_MPS;
        float v = 0.0f;
        rx->gnss_fitted = true;
        rx->last_gnss_us = f->rx_us;
        rx->gnss_fix = valid;
        if (valid)
        {
            rx->gnss_pos_um = canrx_le_i32(&f->data[2]) * 10000;
            rx->gnss_v_mps = canrx_signed_speed(mag, dir, &v) ? v : 0.0f;
            rx->gnss_accuracy_m = (float)acc_raw;
        }
    }
}

/* BTM_BALISE (DBC): accuracy nibble x 0.5 m, group id u16, position i32 x 0.01 m. */
static void canrx_balise(canrx_state_t *rx, const odo_hal_can_frame_t *f, uint32_t now_us)
{
    const e2e_result_t r = e2e_check(&rx->balise_e2e, (uint16_t)f->id, f->data, f->dlc);
    if ((r != E2E_OK) || ((now_us - f->rx_us) > ODO_CFG_CAN_STALE_US))
    {
        rx->status |= ODO_SS_BALISE_ERROR;
    }
    else
    {
        const uint32_t acc = ((uint32_t)f->data[1] >> 4U) & 0x0FU;
        const uint32_t gid = (uint32_t)f->data[2] | ((uint32_t)f->data[3] << 8U);
        const int64_t pos_cm = canrx_le_i32(&f->data[4]);
        rx->balise.pending = true;
        rx->balise.group_id = gid;
        rx->balise.position_um = pos_cm * 10000;
        /* a zero accuracy is read as the DBC's resolution (no fix is exact) */
        rx->balise.accuracy_m = (acc == 0U) ? 0.25f : (0.5f * (float)acc);
        rx->balise.rx_us = f->rx_us;
    }
}

odo_status_t canrx_frame(canrx_state_t *rx, const odo_hal_can_frame_t *f, uint32_t now_us)
{
    bool is_accel;
    bool arrived;
    e2e_rx_state_t *e2e;
    if ((rx == NULL) || (f == NULL))
    {
        return ODO_E_NULL;
    }
    if ((f->extended == 0U) && (f->id == CANRX_ID_BTM_BALISE))
    {
        canrx_balise(rx, f, now_us);
        return ODO_OK;
    }
    if ((f->extended == 0U) && (f->id == CANRX_ID_RADAR_SPEED))
    {
        canrx_radar(rx, f, now_us);
        return ODO_OK;
    }
    if ((f->extended == 0U) && (f->id == CANRX_ID_GNSS_PVT))
    {
        canrx_gnss(rx, f, now_us);
        return ODO_OK;
    }
    if ((f->extended != 0U) || ((f->id != CANRX_ID_IMU_ACCEL) && (f->id != CANRX_ID_IMU_GYRO)))
    {
        return ODO_OK; /* not for this receiver */
    }
    is_accel = (f->id == CANRX_ID_IMU_ACCEL);
    e2e = is_accel ? &rx->accel_e2e : &rx->gyro_e2e;
    arrived = canrx_arrival(rx, is_accel ? &rx->accel_arrival : &rx->gyro_arrival, f, ODO_CFG_IMU_PERIOD_MAX_US);
    if (!canrx_accept(rx, e2e, f, now_us, arrived))
    {
        /* reason in status */
    }
    else if ((f->data[1] & 0xF0U) != 0U)
    {
        rx->status |= ODO_SS_IMU_FAULT;
    }
    else
    {
        float v[3];
        uint32_t i;
        for (i = 0U; i < 3U; i++)
        {
            const int16_t raw = canrx_le_i16(&f->data[2U + (2U * i)]);
            v[i] = (float)raw * (is_accel ? CANRX_ACCEL_LSB : CANRX_GYRO_LSB);
            if (is_accel && ((raw == INT16_MAX) || (raw == INT16_MIN)))
            {
                rx->status |= ODO_SS_IMU_SATURATED;
            }
        }
        if (is_accel)
        {
            for (i = 0U; i < 3U; i++)
            {
                rx->accel_sum[i] += v[i];
            }
            rx->accel_n++;
            rx->last_accel_us = f->rx_us;
            rx->have_accel = true;
        }
        else
        {
            for (i = 0U; i < 3U; i++)
            {
                rx->gyro_rps[i] = v[i];
            }
            rx->last_gyro_us = f->rx_us;
            rx->have_gyro = true;
        }
    }
    return ODO_OK;
}

odo_status_t canrx_end_step(canrx_state_t *rx, uint32_t now_us, bool *accel_ok)
{
    if ((rx == NULL) || (accel_ok == NULL))
    {
        return ODO_E_NULL;
    }
    if (rx->accel_n > 0U)
    {
        uint32_t i;
        for (i = 0U; i < 3U; i++)
        {
            rx->accel_mps2[i] = rx->accel_sum[i] / (float)rx->accel_n;
        }
    }
    if ((!rx->have_accel) || ((now_us - rx->last_accel_us) > ODO_CFG_IMU_TIMEOUT_US))
    {
        rx->status |= ODO_SS_IMU_TIMEOUT;
        rx->have_accel = false;
    }
    if ((!rx->have_gyro) || ((now_us - rx->last_gyro_us) > ODO_CFG_IMU_TIMEOUT_US))
    {
        rx->status |= ODO_SS_GYRO_TIMEOUT;
        rx->have_gyro = false;
    }
    if (rx->radar_fitted && ((now_us - rx->last_radar_us) > ODO_CFG_RADAR_TIMEOUT_US))
    {
        rx->radar_usable = false;
    }
    if (rx->radar_fitted && (!rx->radar_usable))
    {
        rx->status |= ODO_SS_RADAR_NOT_USED;
    }
    if (rx->gnss_fitted && ((now_us - rx->last_gnss_us) > ODO_CFG_GNSS_TIMEOUT_US))
    {
        rx->gnss_fix = false;
    }
    if (rx->gnss_fitted && (!rx->gnss_fix))
    {
        rx->status |= ODO_SS_GNSS_NO_FIX;
    }
    *accel_ok = rx->have_accel && ((rx->status & ODO_SS_IMU_SATURATED) == 0U);
    return ODO_OK;
}
