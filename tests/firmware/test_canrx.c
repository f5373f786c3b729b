/* Requirements: IMU, RADAR_SPEED and GNSS_PVT frames decoded per interfaces/can/odosil.dbc; bad
 * CRC, repeated or skipped counter and stale frames rejected with status bits; IMU and radar
 * timeouts; a radar speed used only when valid, with a direction and a good quality; the frames
 * a sender's transmit buffer held through a silence of its stream not used. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>
#include "canrx.h"
#include "e2e.h"
#include "fake_hal.h"
#include "odo_config.h"

static odo_hal_can_frame_t take(void)
{
    odo_hal_can_frame_t f;
    assert_int_equal(odo_hal_can_receive(&f), ODO_OK);
    return f;
}

static void test_canrx_decodes_imu_accel_per_dbc(void **s)
{
    canrx_state_t rx;
    bool ok;
    odo_hal_can_frame_t f;
    (void)s;
    fake_reset();
    canrx_init(&rx);
    canrx_begin_step(&rx);
    /* x = -1.234 m/s^2: raw -1234 = 0xFB2E little-endian 2E FB; z = 9.81: raw 9810 = 0x2652 */
    fake_imu_accel(0U, -1.234f, 1000U);
    f = take();
    assert_int_equal(f.data[2], 0x2E);
    assert_int_equal(f.data[3], 0xFB);
    assert_int_equal(f.data[6], 0x52);
    assert_int_equal(f.data[7], 0x26);
    canrx_frame(&rx, &f, 2000U);
    canrx_end_step(&rx, 2000U, &ok);
    assert_true(ok);
    assert_float_equal(rx.accel_mps2[0], -1.234, 1e-6);
    assert_float_equal(rx.accel_mps2[2], 9.81, 1e-6);
    assert_int_equal(rx.status & (ODO_SS_IMU_TIMEOUT | ODO_SS_CAN_CRC_ERROR), 0);
}

static void test_canrx_decodes_imu_gyro_per_dbc(void **s)
{
    canrx_state_t rx;
    bool ok;
    uint8_t d[8] = {0, 0, 0x39, 0x30, 0xC7, 0xCF, 0, 0}; /* x 12345, y -12345 (0.0001 rad/s) */
    (void)s;
    fake_reset();
    canrx_init(&rx);
    canrx_begin_step(&rx);
    e2e_protect(0x101U, 0U, d);
    fake_rx_push(0x101U, d, 10U);
    {
        odo_hal_can_frame_t f = take();
        canrx_frame(&rx, &f, 20U);
    }
    canrx_end_step(&rx, 20U, &ok);
    assert_float_equal(rx.gyro_rps[0], 1.2345, 1e-6);
    assert_float_equal(rx.gyro_rps[1], -1.2345, 1e-6);
    assert_false(rx.status & ODO_SS_GYRO_TIMEOUT);
}

static void test_canrx_rejects_bad_crc(void **s)
{
    canrx_state_t rx;
    bool ok;
    odo_hal_can_frame_t f;
    (void)s;
    fake_reset();
    canrx_init(&rx);
    canrx_begin_step(&rx);
    fake_imu_accel(0U, 1.0f, 0U);
    f = take();
    f.data[0] ^= 0xFFU;
    canrx_frame(&rx, &f, 100U);
    canrx_end_step(&rx, 100U, &ok);
    assert_false(ok);
    assert_true(rx.status & ODO_SS_CAN_CRC_ERROR);
    assert_int_equal(rx.accel_n, 0);
}

static void test_canrx_rejects_repeated_counter(void **s)
{
    canrx_state_t rx;
    bool ok;
    odo_hal_can_frame_t f;
    (void)s;
    fake_reset();
    canrx_init(&rx);
    canrx_begin_step(&rx);
    fake_imu_accel(5U, 1.0f, 0U);
    fake_imu_accel(5U, 3.0f, 10U);
    f = take(); canrx_frame(&rx, &f, 100U);
    f = take(); canrx_frame(&rx, &f, 100U);
    canrx_end_step(&rx, 100U, &ok);
    assert_true(rx.status & ODO_SS_CAN_COUNTER_ERROR);
    assert_int_equal(rx.accel_n, 1);
    assert_float_equal(rx.accel_mps2[0], 1.0, 1e-6);
}

static void test_canrx_rejects_skipped_counter(void **s)
{
    canrx_state_t rx;
    bool ok;
    odo_hal_can_frame_t f;
    (void)s;
    fake_reset();
    canrx_init(&rx);
    canrx_begin_step(&rx);
    fake_imu_accel(1U, 1.0f, 0U);
    fake_imu_accel(3U, 3.0f, 10U);
    f = take(); canrx_frame(&rx, &f, 100U);
    f = take(); canrx_frame(&rx, &f, 100U);
    canrx_end_step(&rx, 100U, &ok);
    assert_true(rx.status & ODO_SS_CAN_COUNTER_ERROR);
    assert_int_equal(rx.accel_n, 1);
}

static void test_canrx_rejects_stale_frame(void **s)
{
    canrx_state_t rx;
    bool ok;
    odo_hal_can_frame_t f;
    (void)s;
    fake_reset();
    canrx_init(&rx);
    canrx_begin_step(&rx);
    fake_imu_accel(1U, 1.0f, 0xFFFFFF00U); /* received before a timer wrap, 60 ms old */
    f = take();
    canrx_frame(&rx, &f, 60000U - 256U);
    canrx_end_step(&rx, 60000U - 256U, &ok);
    assert_true(rx.status & ODO_SS_CAN_STALE);
    assert_false(ok);
}

static void test_canrx_imu_timeout_when_frames_stop(void **s)
{
    canrx_state_t rx;
    bool ok;
    odo_hal_can_frame_t f;
    (void)s;
    fake_reset();
    canrx_init(&rx);
    canrx_begin_step(&rx);
    fake_imu_accel(1U, 1.0f, 0U);
    f = take();
    canrx_frame(&rx, &f, 10U);
    canrx_end_step(&rx, 10U, &ok);
    assert_true(ok);
    canrx_begin_step(&rx);
    canrx_end_step(&rx, 100011U, &ok);
    assert_false(ok);
    assert_true(rx.status & ODO_SS_IMU_TIMEOUT);
}

static void test_canrx_flags_saturation_and_ignores_other_ids(void **s)
{
    canrx_state_t rx;
    bool ok;
    odo_hal_can_frame_t f;
    uint8_t d[8] = {0, 0, 0xFF, 0x7F, 0, 0, 0, 0};
    (void)s;
    fake_reset();
    canrx_init(&rx);
    canrx_begin_step(&rx);
    e2e_protect(0x100U, 0U, d);
    fake_rx_push(0x100U, d, 0U);
    fake_rx_push(0x300U, d, 0U); /* no frame of the DBC: not this receiver's */
    f = take(); canrx_frame(&rx, &f, 5U);
    f = take(); assert_int_equal(canrx_frame(&rx, &f, 5U), ODO_OK);
    canrx_end_step(&rx, 5U, &ok);
    assert_true(rx.status & ODO_SS_IMU_SATURATED);
    assert_false(ok);
    assert_int_equal(canrx_frame(NULL, &f, 0U), ODO_E_NULL);
}

/* One step with the queued frames, at now_us. */
static void step_all(canrx_state_t *rx, uint32_t now_us)
{
    odo_hal_can_frame_t f;
    bool ok;
    canrx_begin_step(rx);
    while (odo_hal_can_receive(&f) == ODO_OK)
    {
        canrx_frame(rx, &f, now_us);
    }
    canrx_end_step(rx, now_us, &ok);
}

/* RADAR_SPEED by the DBC's bit positions: Quality 12|4, Speed 16|16 (0.01 km/h),
   Direction 32|2, Valid 34|1. */
static void radar_frame(uint8_t counter, uint32_t quality, uint32_t kmh100, uint32_t dir, uint32_t valid,
                        uint32_t rx_us)
{
    uint8_t d[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    d[1] = (uint8_t)(quality << 4U);
    d[2] = (uint8_t)(kmh100 & 0xFFU);
    d[3] = (uint8_t)(kmh100 >> 8U);
    d[4] = (uint8_t)(dir | (valid << 2U));
    fake_push_e2e(0x110U, counter, d, rx_us);
}

static void test_canrx_decodes_radar_speed_per_dbc(void **s)
{
    canrx_state_t rx;
    (void)s;
    fake_reset();
    canrx_init(&rx);
    step_all(&rx, 0U);
    assert_false(rx.status & ODO_SS_RADAR_NOT_USED); /* no radar fitted: nothing to say */
    /* 123.45 km/h towards B = -34.2917 m/s */
    radar_frame(0U, 15U, 12345U, 2U, 1U, 1000U);
    step_all(&rx, 2000U);
    assert_true(rx.radar_pending);
    assert_float_equal(rx.radar_v_mps, -123.45 / 3.6, 1e-4);
    assert_int_equal(rx.radar_quality, 15);
    assert_int_equal(rx.radar_rx_us, 1000);
    assert_false(rx.status & ODO_SS_RADAR_NOT_USED);
    /* next step without a frame: nothing new, the last one still good */
    step_all(&rx, 12000U);
    assert_false(rx.radar_pending);
    assert_false(rx.status & ODO_SS_RADAR_NOT_USED);
    /* no frame for more than ODO_CFG_RADAR_TIMEOUT_US: radar lost */
    step_all(&rx, 1000U + ODO_CFG_RADAR_TIMEOUT_US + 1U);
    assert_true(rx.status & ODO_SS_RADAR_NOT_USED);
}

static void test_canrx_radar_poor_quality_invalid_or_no_direction_is_not_used(void **s)
{
    canrx_state_t rx;
    (void)s;
    fake_reset();
    canrx_init(&rx);
    radar_frame(0U, ODO_CFG_RADAR_MIN_QUALITY - 1U, 10000U, 1U, 1U, 100U); /* poor surface */
    step_all(&rx, 200U);
    assert_false(rx.radar_pending);
    assert_true(rx.status & ODO_SS_RADAR_NOT_USED);
    radar_frame(1U, ODO_CFG_RADAR_MIN_QUALITY, 10000U, 1U, 1U, 300U); /* good enough */
    step_all(&rx, 400U);
    assert_true(rx.radar_pending);
    assert_float_equal(rx.radar_v_mps, 100.0 / 3.6, 1e-4);
    assert_false(rx.status & ODO_SS_RADAR_NOT_USED);
    radar_frame(2U, 0U, 0U, 0U, 0U, 500U); /* no valid output (near standstill) */
    step_all(&rx, 600U);
    assert_false(rx.radar_pending);
    assert_true(rx.status & ODO_SS_RADAR_NOT_USED);
    radar_frame(3U, 15U, 10000U, 0U, 1U, 700U); /* valid but direction unknown */
    step_all(&rx, 800U);
    assert_false(rx.radar_pending);
    assert_true(rx.status & ODO_SS_RADAR_NOT_USED);
}

static void test_canrx_radar_bad_crc_and_stale_frames_rejected(void **s)
{
    canrx_state_t rx;
    uint8_t d[8] = {0, 0xF0, 0x10, 0x27, 0x05, 0, 0, 0};
    (void)s;
    fake_reset();
    canrx_init(&rx);
    radar_frame(0U, 15U, 10000U, 1U, 1U, 100U);
    step_all(&rx, 200U);
    assert_true(rx.radar_pending);
    e2e_protect(0x110U, 1U, d);
    d[2] ^= 0x01U; /* one bit inverted after protection */
    fake_rx_push(0x110U, d, 300U);
    step_all(&rx, 400U);
    assert_false(rx.radar_pending);
    assert_true(rx.status & ODO_SS_CAN_CRC_ERROR);
    radar_frame(1U, 15U, 10000U, 1U, 1U, 500U); /* the counter state did not move on the bad CRC */
    step_all(&rx, 500U + ODO_CFG_CAN_STALE_US + 1U);
    assert_false(rx.radar_pending);
    assert_true(rx.status & ODO_SS_CAN_STALE);
}

/* A radar at 25 Hz is held off the bus for 9.4 s (a babbling node, the case of falsify run
   r000054): its transmit buffer then sends the three frames it held, counters running on
   and rx stamps fresh, and they read the speed of 9.4 s before. None of them may be used;
   the stream is used again from the first frame sent after the silence. */
static void test_canrx_frames_that_waited_out_a_silence_are_not_used(void **s)
{
    canrx_state_t rx;
    uint32_t k;
    const uint32_t end_us = 213200000U; /* the silence: 203.8 s to 213.2 s */
    (void)s;
    fake_reset();
    canrx_init(&rx);
    for (k = 0U; k < 5U; k++) /* the stream before: 40 ms apart, 40.00 km/h */
    {
        radar_frame((uint8_t)k, 15U, 4000U, 1U, 1U, 203640000U + (40000U * k));
        step_all(&rx, 203640000U + (40000U * k) + 1000U);
        assert_true(rx.radar_pending);
    }
    for (k = 0U; k < ODO_CFG_CAN_TX_BUFFER_FRAMES; k++) /* 40.00 km/h, 9.4 s old */
    {
        radar_frame((uint8_t)(5U + k), 15U, 4000U, 1U, 1U, end_us + (230U * k));
        step_all(&rx, end_us + (230U * k) + 100U);
        assert_false(rx.radar_pending);
        assert_true(rx.status & ODO_SS_CAN_STALE);
        assert_false(rx.status & (ODO_SS_CAN_COUNTER_ERROR | ODO_SS_CAN_CRC_ERROR));
    }
    radar_frame(8U, 15U, 4300U, 1U, 1U, end_us + 20000U); /* sent after the silence: 43.00 km/h */
    step_all(&rx, end_us + 21000U);
    assert_true(rx.radar_pending);
    assert_float_equal(rx.radar_v_mps, 43.0 / 3.6, 1e-4);
    assert_false(rx.status & ODO_SS_CAN_STALE);
}

/* The same for the IMU, at 100 Hz, and a silence just over the bound: the frames are not
   averaged into the acceleration. A gap within the period bound sets nothing aside. */
static void test_canrx_imu_frames_that_waited_out_a_silence_are_not_used(void **s)
{
    canrx_state_t rx;
    bool ok;
    uint32_t k;
    const uint32_t gap_us = ODO_CFG_IMU_PERIOD_MAX_US + ODO_CFG_CAN_STALE_US + 1U;
    (void)s;
    fake_reset();
    canrx_init(&rx);
    fake_imu_accel(0U, 0.5f, 10000U);
    canrx_begin_step(&rx);
    { odo_hal_can_frame_t f = take(); canrx_frame(&rx, &f, 10100U); }
    canrx_end_step(&rx, 10100U, &ok);
    assert_true(ok);
    fake_imu_accel(1U, 0.5f, 10000U + ODO_CFG_IMU_PERIOD_MAX_US); /* a slow IMU's gap: used */
    canrx_begin_step(&rx);
    { odo_hal_can_frame_t f = take(); canrx_frame(&rx, &f, 10100U + ODO_CFG_IMU_PERIOD_MAX_US); }
    canrx_end_step(&rx, 10100U + ODO_CFG_IMU_PERIOD_MAX_US, &ok);
    assert_int_equal(rx.accel_n, 1);
    assert_false(rx.status & ODO_SS_CAN_STALE);
    canrx_begin_step(&rx);
    for (k = 0U; k < ODO_CFG_CAN_TX_BUFFER_FRAMES; k++) /* held through the silence: -3.0 */
    {
        odo_hal_can_frame_t f;
        fake_imu_accel((uint8_t)(2U + k), -3.0f, 10000U + ODO_CFG_IMU_PERIOD_MAX_US + gap_us + (230U * k));
        f = take();
        canrx_frame(&rx, &f, 10000U + ODO_CFG_IMU_PERIOD_MAX_US + gap_us + 1000U);
    }
    fake_imu_accel(5U, 0.25f, 10000U + ODO_CFG_IMU_PERIOD_MAX_US + gap_us + 900U);
    { odo_hal_can_frame_t f = take(); canrx_frame(&rx, &f, 10000U + ODO_CFG_IMU_PERIOD_MAX_US + gap_us + 1000U); }
    canrx_end_step(&rx, 10000U + ODO_CFG_IMU_PERIOD_MAX_US + gap_us + 1000U, &ok);
    assert_true(rx.status & ODO_SS_CAN_STALE);
    assert_int_equal(rx.accel_n, 1);
    assert_float_equal(rx.accel_mps2[0], 0.25, 1e-6);
}

/* GNSS_PVT by the DBC: Valid 12|1, Direction 13|2, Position 16|32 signed (0.01 m), Speed 48|12
   (0.1 km/h), Accuracy 60|4 (m). */
static void test_canrx_decodes_gnss_pvt_per_dbc_and_reports_no_fix(void **s)
{
    canrx_state_t rx;
    uint8_t d[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    const int32_t pos_cm = -123456; /* -1234.56 m */
    const uint32_t u = (uint32_t)pos_cm;
    const uint32_t w = 1000U | (3U << 12U); /* 100.0 km/h, 3 m */
    (void)s;
    fake_reset();
    canrx_init(&rx);
    d[1] = (uint8_t)(0x10U | (1U << 5U));
    d[2] = (uint8_t)(u & 0xFFU);
    d[3] = (uint8_t)((u >> 8U) & 0xFFU);
    d[4] = (uint8_t)((u >> 16U) & 0xFFU);
    d[5] = (uint8_t)((u >> 24U) & 0xFFU);
    d[6] = (uint8_t)(w & 0xFFU);
    d[7] = (uint8_t)(w >> 8U);
    fake_push_e2e(0x130U, 0U, d, 100U);
    step_all(&rx, 200U);
    assert_true(rx.gnss_fix);
    assert_true(rx.gnss_pos_um == -1234560000LL);
    assert_float_equal(rx.gnss_v_mps, 100.0 / 3.6, 1e-4);
    assert_float_equal(rx.gnss_accuracy_m, 3.0, 0.0);
    assert_false(rx.status & ODO_SS_GNSS_NO_FIX);
    memset(d, 0, sizeof(d)); /* tunnel: Valid 0, all fields 0 */
    fake_push_e2e(0x130U, 1U, d, 300U);
    step_all(&rx, 400U);
    assert_false(rx.gnss_fix);
    assert_true(rx.status & ODO_SS_GNSS_NO_FIX);
    d[1] = 0x10U; /* a fix again, then silence beyond the timeout */
    fake_push_e2e(0x130U, 2U, d, 500U);
    step_all(&rx, 600U);
    assert_false(rx.status & ODO_SS_GNSS_NO_FIX);
    step_all(&rx, 500U + ODO_CFG_GNSS_TIMEOUT_US + 1U);
    assert_true(rx.status & ODO_SS_GNSS_NO_FIX);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_canrx_decodes_imu_accel_per_dbc),
        cmocka_unit_test(test_canrx_decodes_imu_gyro_per_dbc),
        cmocka_unit_test(test_canrx_rejects_bad_crc),
        cmocka_unit_test(test_canrx_rejects_repeated_counter),
        cmocka_unit_test(test_canrx_rejects_skipped_counter),
        cmocka_unit_test(test_canrx_rejects_stale_frame),
        cmocka_unit_test(test_canrx_imu_timeout_when_frames_stop),
        cmocka_unit_test(test_canrx_flags_saturation_and_ignores_other_ids),
        cmocka_unit_test(test_canrx_decodes_radar_speed_per_dbc),
        cmocka_unit_test(test_canrx_radar_poor_quality_invalid_or_no_direction_is_not_used),
        cmocka_unit_test(test_canrx_radar_bad_crc_and_stale_frames_rejected),
        cmocka_unit_test(test_canrx_decodes_gnss_pvt_per_dbc_and_reports_no_fix),
        cmocka_unit_test(test_canrx_frames_that_waited_out_a_silence_are_not_used),
        cmocka_unit_test(test_canrx_imu_frames_that_waited_out_a_silence_are_not_used),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
