/* odo_frames.c - the CAN frames of one report (odo_frames.h). Scales: speed in 0.01 km/h
 * (magnitude, saturated at 65535), distance in mm (signed, truncated towards zero, saturated
 * to int32), the interval's half-widths in mm rounded up (saturated to 24 bits), acceleration
 * in mm/s^2 (rounded half away from zero, saturated to int16). */
#include <stddef.h>
#include "odo_frames.h"
#include "odo/odo_hal.h"
#include "e2e.h"

void odo_frames_init(uint8_t counter[ODO_TX_FRAMES])
{
    uint32_t i;
    for (i = 0U; i < ODO_TX_FRAMES; i++)
    {
        counter[i] = 0U;
    }
}

static void odo_put_le(uint8_t data[8], uint32_t first, uint32_t nbytes, uint32_t value)
{
    uint32_t i;
    for (i = 0U; (i < nbytes) && ((first + i) < 8U); i++)
    {
        data[first + i] = (uint8_t)((value >> (8U * i)) & 0xFFU);
    }
}

static uint32_t odo_kmh100(float v_mps)
{
    const float x = ((v_mps < 0.0f) ? -v_mps : v_mps) * 360.0f;
    uint32_t r = 65535U;
    if (x < 65535.0f)
    {
        r = (uint32_t)(x + 0.5f);
    }
    return r;
}

static uint32_t odo_mm_u24_ceil(int64_t um)
{
    uint32_t r = 0xFFFFFFU;
    if (um <= 0)
    {
        r = 0U;
    }
    else if (um < ((int64_t)0xFFFFFF * 1000))
    {
        const int64_t mm = (um + 999) / 1000;
        r = (uint32_t)mm;
    }
    else
    {
        /* saturated */
    }
    return r;
}

static uint32_t odo_i32_bits(int32_t v)
{
    return (v < 0) ? (0xFFFFFFFFUL - (uint32_t)(-(v + 1))) : (uint32_t)v;
}

static int32_t odo_mm_i32(int64_t um)
{
    const int64_t mm = um / 1000;
    int32_t r;
    if (mm > (int64_t)INT32_MAX)
    {
        r = INT32_MAX;
    }
    else if (mm < (int64_t)INT32_MIN)
    {
        r = -INT32_MAX - 1;
    }
    else
    {
        r = (int32_t)mm;
    }
    return r;
}

static int32_t odo_accel_mps2_1000(float a)
{
    const float x = a * 1000.0f;
    int32_t r;
    if (!(x > -32767.0f))
    {
        r = -32768; /* also NaN */
    }
    else if (x > 32767.0f)
    {
        r = 32767;
    }
    else
    {
        float xr = x + 0.5f; /* round half away from zero */
        if (x < 0.0f)
        {
            xr = x - 0.5f;
        }
        r = (int32_t)xr;
    }
    return r;
}

static odo_status_t odo_send(uint8_t counter[ODO_TX_FRAMES], uint32_t slot, uint32_t id, uint8_t data[8])
{
    odo_hal_can_frame_t f;
    uint32_t i;
    e2e_protect((uint16_t)id, counter[slot], data);
    counter[slot] = (uint8_t)((counter[slot] + 1U) & 0x0FU);
    f.id = id;
    f.extended = 0U;
    f.dlc = 8U;
    for (i = 0U; i < 8U; i++)
    {
        f.data[i] = data[i];
    }
    f.rx_us = 0U;
    return odo_hal_can_transmit(&f);
}

odo_status_t odo_frames_transmit(uint8_t counter[ODO_TX_FRAMES], const odo_report_t *r, uint32_t algo)
{
    uint8_t d[8];
    uint32_t i;
    odo_status_t rc = ODO_OK;
    float smin;
    float smax;
    const float lo = (r->v_min_mps < 0.0f) ? -r->v_min_mps : r->v_min_mps;
    const float hi = (r->v_max_mps < 0.0f) ? -r->v_max_mps : r->v_max_mps;

    for (i = 0U; i < 8U; i++) { d[i] = 0U; }
    d[1] = (uint8_t)(((uint32_t)r->direction & 3U) << 4U);
    d[1] |= (uint8_t)(r->standstill ? 0x40U : 0U);
    d[1] |= (uint8_t)((algo & 1U) << 7U);
    odo_put_le(d, 2U, 4U, odo_i32_bits(odo_mm_i32(r->d_est_um)));
    odo_put_le(d, 6U, 2U, odo_kmh100(r->v_est_mps));
    if (odo_send(counter, 0U, ODO_ID_REPORT_A, d) != ODO_OK) { rc = ODO_E_TX; }

    for (i = 0U; i < 8U; i++) { d[i] = 0U; }
    d[1] = (uint8_t)((algo & 1U) << 4U);
    odo_put_le(d, 2U, 3U, odo_mm_u24_ceil(r->d_est_um - r->d_min_um));
    odo_put_le(d, 5U, 3U, odo_mm_u24_ceil(r->d_max_um - r->d_est_um));
    if (odo_send(counter, 1U, ODO_ID_REPORT_B, d) != ODO_OK) { rc = ODO_E_TX; }

    if ((r->v_min_mps <= 0.0f) && (r->v_max_mps >= 0.0f))
    {
        smin = 0.0f;
        smax = (lo > hi) ? lo : hi;
    }
    else
    {
        smin = (lo < hi) ? lo : hi;
        smax = (lo > hi) ? lo : hi;
    }
    for (i = 0U; i < 8U; i++) { d[i] = 0U; }
    d[1] = (uint8_t)((algo & 1U) << 4U);
    odo_put_le(d, 2U, 2U, odo_kmh100(smin));
    odo_put_le(d, 4U, 2U, odo_kmh100(smax));
    odo_put_le(d, 6U, 2U, odo_i32_bits(odo_accel_mps2_1000(r->a_mps2)) & 0xFFFFU);
    if (odo_send(counter, 2U, ODO_ID_REPORT_C, d) != ODO_OK) { rc = ODO_E_TX; }

    for (i = 0U; i < 8U; i++) { d[i] = 0U; }
    d[1] = (uint8_t)((algo & 1U) << 4U);
    odo_put_le(d, 2U, 4U, r->sensor_status);
    d[6] = (uint8_t)(r->mode & 0xFFU);
    d[7] = (uint8_t)r->status;
    if (odo_send(counter, 3U, ODO_ID_DIAG, d) != ODO_OK) { rc = ODO_E_TX; }
    return rc;
}
