/* fuzz_odo_step - a whole firmware cycle, odo_init() then odo_step() repeatedly, with every
 * HAL input arbitrary: the timer (steps of 0, in range, or wrapping), both tachometers'
 * capture registers (consistent wheels, jumps, stamps backwards), capture read failures,
 * CAN frames (arbitrary, or E2E-protected IMU and balise frames with any payload), and
 * transmit failures. The parameter block is drawn too, and sometimes spoiled with NaN,
 * +-inf, huge or negative values (then odo_init must refuse it with ODO_E_PARAM_RANGE).
 * Checked after every step, for each algorithm's report:
 *   - status is one of the documented step results, never ODO_E_NULL / ODO_E_NOT_INIT;
 *   - timestamp_us is the HAL timer of that step;
 *   - d_est, v_est, a, resolution, v_min, v_max are finite;
 *   - the intervals are ordered and hold the estimate: d_min <= d_est <= d_max,
 *     v_min <= v_est <= v_max. */
#include <string.h>
#include "fuzz_input.h"
#include "odo/odo.h"
#include "odo/odo_hal.h"
#include "e2e.h"

#define FZ_RX_MAX 16

static struct
{
    uint32_t timer;
    odo_hal_capture_t cap[ODO_TACHO_MAX];
    uint8_t cap_fail;
    odo_hal_can_frame_t rx[FZ_RX_MAX];
    int rx_n, rx_i;
    uint8_t tx_fail;
    odo_params_t params;
} hal;

uint32_t odo_hal_timer_us(void) { return hal.timer; }

odo_status_t odo_hal_capture_read(uint32_t tacho, odo_hal_capture_t *cap)
{
    if (cap == NULL) return ODO_E_NULL;
    if ((tacho >= ODO_TACHO_MAX) || ((hal.cap_fail >> tacho) & 1U)) return ODO_E_HAL;
    *cap = hal.cap[tacho];
    return ODO_OK;
}

odo_status_t odo_hal_can_receive(odo_hal_can_frame_t *frame)
{
    if (frame == NULL) return ODO_E_NULL;
    if (hal.rx_i >= hal.rx_n) return ODO_E_EMPTY;
    *frame = hal.rx[hal.rx_i++];
    return ODO_OK;
}

odo_status_t odo_hal_can_transmit(const odo_hal_can_frame_t *frame)
{
    if (frame == NULL) return ODO_E_NULL;
    return hal.tx_fail ? ODO_E_TX : ODO_OK;
}

odo_status_t odo_hal_params_read(odo_params_t *params)
{
    if (params == NULL) return ODO_E_NULL;
    *params = hal.params;
    return ODO_OK;
}

static float hostile_float(uint8_t k)
{
    static const float v[8] = {NAN, INFINITY, -INFINITY, 1.0e30f, -1.0f, -1.0e30f, 0.0f, 3.0e38f};
    return v[k & 7U];
}

static void check_report(const odo_report_t *r, odo_status_t step_rc, uint32_t now, int algo)
{
    FUZZ_REQUIRE(r->status != ODO_E_NULL && r->status != ODO_E_NOT_INIT && r->status < ODO_STATUS_COUNT,
                 "algo %d status %d", algo, (int)r->status);
    FUZZ_REQUIRE(step_rc != ODO_E_NULL && step_rc != ODO_E_NOT_INIT, "step status %d", (int)step_rc);
    FUZZ_REQUIRE(r->timestamp_us == now, "algo %d timestamp %u at timer %u", algo, (unsigned)r->timestamp_us, (unsigned)now);
    FUZZ_REQUIRE(isfinite(r->v_est_mps) && isfinite(r->v_min_mps) && isfinite(r->v_max_mps) && isfinite(r->a_mps2) &&
                     isfinite(r->resolution_m),
                 "algo %d non-finite: v=%g [%g, %g] a=%g res=%g", algo, (double)r->v_est_mps, (double)r->v_min_mps,
                 (double)r->v_max_mps, (double)r->a_mps2, (double)r->resolution_m);
    FUZZ_REQUIRE(r->v_min_mps <= r->v_est_mps && r->v_est_mps <= r->v_max_mps, "algo %d v=%g outside [%g, %g]", algo,
                 (double)r->v_est_mps, (double)r->v_min_mps, (double)r->v_max_mps);
    FUZZ_REQUIRE(r->d_min_um <= r->d_est_um && r->d_est_um <= r->d_max_um, "algo %d d=%lld outside [%lld, %lld]", algo,
                 (long long)r->d_est_um, (long long)r->d_min_um, (long long)r->d_max_um);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_in_t in = {data, size, 0};
    static odo_state_t st;
    odo_output_t out;
    odo_params_t *p = &hal.params;
    uint8_t spoil;
    uint8_t counter[3] = {0, 0, 0};
    uint32_t i;
    odo_status_t rc;
    memset(&hal, 0, sizeof(hal));
    p->cycle_us = 1000U + (fuzz_u16(&in) % 99001U);
    p->tacho_count = 2U;
    for (i = 0U; i < ODO_TACHO_MAX; i++)
    {
        p->tacho[i].wheel_diameter_m = 0.3f + 1.2f * ((float)fuzz_u16(&in) / 65535.0f);
        p->tacho[i].pulses_per_rev = 1U + (fuzz_u16(&in) % 1024U);
        p->tacho[i].flank_error = 0.5f * ((float)fuzz_u8(&in) / 255.0f);
    }
    p->wheel_diameter_tolerance = 0.2f * ((float)fuzz_u8(&in) / 255.0f);
    p->imu.present = fuzz_u8(&in) & 1U;
    spoil = fuzz_u8(&in);
    if ((spoil & 0xF0U) == 0xF0U)
    {
        /* a hostile value in one float field, CRC made to match: the range check must refuse it */
        const float h = hostile_float(spoil);
        if (h >= 0.3f && h <= 1.5f) return 0; /* 0.0 etc. fall outside; never inside, but keep the rule explicit */
        if (spoil & 0x08U) p->tacho[spoil & 1U].wheel_diameter_m = h;
        else if (!(h >= 0.0f && h <= 0.2f)) p->wheel_diameter_tolerance = h;
        else p->tacho[0].wheel_diameter_m = h;
        p->crc32 = odo_params_crc32(p);
        FUZZ_REQUIRE(odo_init(&st, p) == ODO_E_PARAM_RANGE, "hostile parameter accepted");
        FUZZ_REQUIRE(odo_step(&st, &out) == ODO_E_NOT_INIT, "step after a refused init");
        return 0;
    }
    p->crc32 = odo_params_crc32(p);
    hal.timer = fuzz_u32(&in);
    for (i = 0U; i < ODO_TACHO_MAX; i++)
    {
        hal.cap[i].edge_count[0] = fuzz_u32(&in);
        hal.cap[i].edge_count[1] = fuzz_u32(&in);
        hal.cap[i].quad_count = fuzz_u32(&in);
        hal.cap[i].last_edge_us[0] = hal.timer;
        hal.cap[i].last_edge_us[1] = hal.timer;
    }
    rc = odo_init(&st, p);
    FUZZ_REQUIRE(rc == ODO_OK, "init refused a valid block (%d)", (int)rc);
    while (fuzz_more(&in))
    {
        const uint8_t mode = fuzz_u8(&in);
        const uint32_t prev = hal.timer;
        uint32_t dt;
        int n;
        if ((mode & 3U) == 3U) dt = fuzz_u32(&in);              /* any step: 0, huge, wrapping */
        else dt = p->cycle_us + (uint32_t)(int8_t)fuzz_u8(&in); /* the cycle with jitter */
        hal.timer = prev + dt;
        for (i = 0U; i < ODO_TACHO_MAX; i++)
        {
            odo_hal_capture_t *c = &hal.cap[i];
            if (mode & 4U)
            {
                c->edge_count[0] += fuzz_u32(&in); /* jumps */
                c->edge_count[1] += fuzz_u32(&in);
                c->quad_count += fuzz_u32(&in);
                c->last_edge_us[0] = fuzz_u32(&in); /* anywhere, backwards or ahead of the timer */
                c->last_edge_us[1] = fuzz_u32(&in);
            }
            else
            {
                const uint8_t e = fuzz_u8(&in);
                const uint32_t k = e & 0x1FU;
                const uint32_t span = (dt > 0U) ? dt : 1U;
                c->edge_count[0] += (k + 1U) / 2U;
                c->edge_count[1] += k / 2U;
                c->quad_count += (e & 0x80U) ? (uint32_t)(-(int32_t)k) : k;
                if (k > 0U) c->last_edge_us[0] = hal.timer - ((uint32_t)fuzz_u8(&in) * 64U) % span;
                if (k > 1U) c->last_edge_us[1] = hal.timer - ((uint32_t)fuzz_u8(&in) * 64U) % span;
            }
        }
        hal.cap_fail = (mode & 8U) ? (uint8_t)(fuzz_u8(&in) & 3U) : 0U;
        hal.tx_fail = (uint8_t)((mode >> 4) & 1U);
        hal.rx_n = (mode & 0x20U) ? (int)(fuzz_u8(&in) % (FZ_RX_MAX + 1)) : 0;
        hal.rx_i = 0;
        for (n = 0; n < hal.rx_n; n++)
        {
            odo_hal_can_frame_t *f = &hal.rx[n];
            const uint8_t sel = fuzz_u8(&in);
            static const uint32_t ids[4] = {0x100U, 0x101U, 0x120U, 0x7FFU};
            int b;
            f->id = ids[sel & 3U];
            f->extended = 0U;
            f->dlc = 8U;
            for (b = 0; b < 8; b++) f->data[b] = fuzz_u8(&in);
            f->rx_us = hal.timer - (uint32_t)fuzz_u16(&in);
            if ((sel & 4U) && ((sel & 3U) < 3U))
            {
                const int k = (int)(sel & 3U);
                f->data[1] &= (sel & 8U) ? 0xFFU : 0x0FU; /* status nibble 0 unless asked */
                e2e_protect((uint16_t)f->id, counter[k], f->data);
                counter[k] = (uint8_t)((counter[k] + 1U) & 0x0FU);
            }
            else if (sel & 0x10U)
            {
                f->dlc = (uint8_t)(sel >> 5);
            }
        }
        rc = odo_step(&st, &out);
        check_report(&out.report[ODO_ALGO_SCMT], rc, hal.timer, 0);
        check_report(&out.report[ODO_ALGO_INS_GIT], rc, hal.timer, 1);
    }
    return 0;
}
