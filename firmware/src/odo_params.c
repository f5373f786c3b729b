/* odo_params.c - integrity and range checks of the non-volatile parameter block. */
#include <stddef.h>
#include <string.h>
#include "odo/odo.h"

#define ODO_CRC32_POLY 0xEDB88320U

static uint32_t odo_crc32_byte(uint32_t crc_in, uint8_t b)
{
    uint32_t crc = crc_in ^ (uint32_t)b;
    uint32_t bit;
    for (bit = 0U; bit < 8U; bit++)
    {
        const uint32_t mask = ((crc & 1U) != 0U) ? ODO_CRC32_POLY : 0U;
        crc = (crc >> 1U) ^ mask;
    }
    return crc;
}

static uint32_t odo_crc32_u32(uint32_t crc_in, uint32_t w)
{
    uint32_t crc = crc_in;
    uint32_t i;
    for (i = 0U; i < 4U; i++)
    {
        crc = odo_crc32_byte(crc, (uint8_t)((w >> (8U * i)) & 0xFFU));
    }
    return crc;
}

static uint32_t odo_float_bits(float f)
{
    uint32_t w = 0U;
    (void)memcpy(&w, &f, sizeof(w));
    return w;
}

uint32_t odo_params_crc32(const odo_params_t *params)
{
    uint32_t crc = 0xFFFFFFFFU;
    uint32_t i;
    if (params == NULL)
    {
        return 0U;
    }
    crc = odo_crc32_u32(crc, params->cycle_us);
    crc = odo_crc32_u32(crc, params->tacho_count);
    for (i = 0U; i < ODO_TACHO_MAX; i++)
    {
        crc = odo_crc32_u32(crc, odo_float_bits(params->tacho[i].wheel_diameter_m));
        crc = odo_crc32_u32(crc, params->tacho[i].pulses_per_rev);
        crc = odo_crc32_u32(crc, odo_float_bits(params->tacho[i].flank_error));
    }
    crc = odo_crc32_u32(crc, odo_float_bits(params->wheel_diameter_tolerance));
    crc = odo_crc32_u32(crc, params->imu.present);
    return crc ^ 0xFFFFFFFFU;
}

/* NaN fails both comparisons, infinities fail one: a range check rejects both. */
static bool odo_in_range(float x, float lo, float hi)
{
    return (x >= lo) && (x <= hi);
}

odo_status_t odo_params_check(const odo_params_t *params)
{
    odo_status_t st = ODO_OK;
    uint32_t i;
    if (params == NULL)
    {
        return ODO_E_NULL;
    }
    if (odo_params_crc32(params) != params->crc32)
    {
        return ODO_E_PARAM_CRC;
    }
    if ((params->cycle_us < 1000U) || (params->cycle_us > 100000U))
    {
        st = ODO_E_PARAM_RANGE;
    }
    if (params->tacho_count != ODO_TACHO_MAX)
    {
        st = ODO_E_PARAM_RANGE;
    }
    for (i = 0U; i < ODO_TACHO_MAX; i++)
    {
        if (!odo_in_range(params->tacho[i].wheel_diameter_m, 0.3f, 1.5f))
        {
            st = ODO_E_PARAM_RANGE;
        }
        if ((params->tacho[i].pulses_per_rev < 1U) || (params->tacho[i].pulses_per_rev > 1024U))
        {
            st = ODO_E_PARAM_RANGE;
        }
        if (!odo_in_range(params->tacho[i].flank_error, 0.0f, 0.5f))
        {
            st = ODO_E_PARAM_RANGE;
        }
    }
    if (!odo_in_range(params->wheel_diameter_tolerance, 0.0f, 0.2f))
    {
        st = ODO_E_PARAM_RANGE;
    }
    if (params->imu.present > 1U)
    {
        st = ODO_E_PARAM_RANGE;
    }
    return st;
}
