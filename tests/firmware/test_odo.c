/* Requirements: odo_init/odo_step contract, report frames per the DBC with E2E, the state
 * accessors (odo.h). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>
#include "odo/odo.h"
#include "e2e.h"
#include "fake_hal.h"

static odo_state_t st;

static void test_odo_init_rejects_null_and_bad_params(void **s)
{
    odo_params_t p;
    odo_output_t o;
    (void)s;
    fake_reset();
    fake_default_params(&p, 0U);
    assert_int_equal(odo_init(NULL, &p), ODO_E_NULL);
    assert_int_equal(odo_init(&st, NULL), ODO_E_NULL);
    p.crc32 ^= 1U;
    assert_int_equal(odo_init(&st, &p), ODO_E_PARAM_CRC);
    assert_int_equal(odo_step(&st, &o), ODO_E_NOT_INIT);
    assert_int_equal(odo_step(NULL, &o), ODO_E_NULL);
}

static void test_odo_init_fails_when_capture_unreadable(void **s)
{
    odo_params_t p;
    (void)s;
    fake_reset();
    fake_default_params(&p, 0U);
    fake.capture_fail = 1;
    assert_int_equal(odo_init(&st, &p), ODO_E_HAL);
}

static void test_odo_step_reports_every_algorithm(void **s)
{
    odo_params_t p;
    odo_output_t o;
    (void)s;
    fake_reset();
    fake_default_params(&p, 0U);
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    fake.timer_us = 10000U;
    assert_int_equal(odo_step(&st, &o), ODO_OK);
    assert_int_equal(o.report[ODO_ALGO_SCMT].status, ODO_OK);
    assert_int_equal(o.report[ODO_ALGO_SCMT].timestamp_us, 10000U);
    assert_true(o.report[ODO_ALGO_SCMT].sensor_status & ODO_SS_IMU_NOT_PRESENT);
    assert_int_equal(o.report[ODO_ALGO_INS_GIT].status, ODO_OK);
    assert_int_equal(o.report[ODO_ALGO_INS_GIT].timestamp_us, 10000U);
    assert_true(o.report[ODO_ALGO_INS_GIT].sensor_status & ODO_SS_IMU_NOT_PRESENT);
    /* first cycle at power-up: no speed measured yet */
    assert_true(o.report[ODO_ALGO_INS_GIT].mode & ODO_MODE_NO_MOTION_DATA);
}

/* odo_ins_balises: 0 for NULL, for a state odo_init() refused, and before any balise (the
   count after balises: test_ins.c, test_ins_two_balises_calibrate_wheel_diameter_to_0_2_percent). */
static void test_odo_ins_balises_is_0_without_an_accepted_state_or_a_balise(void **s)
{
    odo_params_t p;
    odo_output_t o;
    (void)s;
    fake_reset();
    fake_default_params(&p, 0U);
    assert_int_equal(odo_ins_balises(NULL), 0U);
    p.crc32 ^= 1U;
    assert_int_equal(odo_init(&st, &p), ODO_E_PARAM_CRC);
    assert_int_equal(odo_ins_balises(&st), 0U);
    p.crc32 ^= 1U;
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    fake.timer_us = 10000U;
    assert_int_equal(odo_step(&st, &o), ODO_OK);
    assert_int_equal(odo_ins_balises(&st), 0U);
}

static void test_odo_step_transmits_report_frames_with_crc_and_counter(void **s)
{
    odo_params_t p;
    odo_output_t o;
    e2e_rx_state_t rx[4];
    const uint32_t ids[4] = {0x200U, 0x201U, 0x202U, 0x210U};
    (void)s;
    memset(rx, 0, sizeof(rx));
    fake_reset();
    fake_default_params(&p, 0U);
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    for (int k = 1; k <= 20; k++)
    {
        fake.tx_len = 0;
        fake.timer_us = (uint32_t)k * 10000U;
        assert_int_equal(odo_step(&st, &o), ODO_OK);
        /* SCMT's four frames, then INS/GIT's on the same identifiers (algorithm bit set);
           each identifier's alive counter counts +1 per frame sent */
        assert_int_equal(fake.tx_len, 8);
        for (int i = 0; i < 8; i++)
        {
            assert_int_equal(fake.tx[i].id, ids[i % 4]);
            assert_int_equal(fake.tx[i].dlc, 8);
            assert_int_equal(fake.tx[i].data[1] & 0x0F, (2 * (k - 1) + i / 4) & 15);
            assert_int_equal(e2e_check(&rx[i % 4], (uint16_t)ids[i % 4], fake.tx[i].data, 8U), E2E_OK);
        }
        assert_int_equal(fake.tx[4].data[1] & 0x80, 0x80); /* REPORT_A algorithm bit: ins_git */
    }
    /* at rest: distance 0, direction unknown, standstill after 0.5 s, SCMT algorithm bit 0 */
    assert_int_equal(fake.tx[0].data[2] | fake.tx[0].data[3] | fake.tx[0].data[4] | fake.tx[0].data[5], 0);
    assert_int_equal(fake.tx[3].data[7], ODO_OK);
}

static void test_odo_step_reports_tx_failure(void **s)
{
    odo_params_t p;
    odo_output_t o;
    (void)s;
    fake_reset();
    fake_default_params(&p, 0U);
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    fake.tx_fail = 1;
    fake.timer_us = 10000U;
    assert_int_equal(odo_step(&st, &o), ODO_E_TX);
    assert_true(o.report[ODO_ALGO_SCMT].sensor_status & ODO_SS_CAN_TX_ERROR);
}

static void test_odo_step_flags_zero_and_too_long_periods(void **s)
{
    odo_params_t p;
    odo_output_t o;
    (void)s;
    fake_reset();
    fake_default_params(&p, 0U);
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    assert_int_equal(odo_step(&st, &o), ODO_E_TIMING); /* no time passed */
    fake.timer_us = 2000000U;
    assert_int_equal(odo_step(&st, &o), ODO_E_TIMING);
    assert_true(o.report[ODO_ALGO_SCMT].sensor_status & ODO_SS_TIMING);
}

static void test_odo_step_reports_hal_capture_fault(void **s)
{
    odo_params_t p;
    odo_output_t o;
    (void)s;
    fake_reset();
    fake_default_params(&p, 0U);
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    fake.capture_fail = 1;
    fake.timer_us = 10000U;
    assert_int_equal(odo_step(&st, &o), ODO_E_HAL);
    assert_true(o.report[ODO_ALGO_SCMT].sensor_status & ODO_SS_TACHO_HAL_FAULT);
    assert_true(o.report[ODO_ALGO_SCMT].mode & ODO_MODE_DEGRADED);
}

/* Requirement (safe intervals, SUBSET-041 5.3.1.1/5.3.1.2, both algorithms): in every cycle
   the speed interval holds the true speed and the distance interval the true travel, for
   adhering wheels (both axles at the train's speed) on motions in one direction: 2 s phases
   of constant acceleration drawn from [-2.5, 2.5] m/s^2 by a fixed generator, from rest or
   moving at power-up; brakes bring the train to rest and hold it there (no roll-back, no
   start the other way: see docs/reliability.md, "Not done / open", for reversals within
   SCMT's dead reckoning). No IMU. Reference: the closed-form motion (1 us steps). The
   speed check allows 1 mm/s: an axle's period measurement is good to its 1 us stamps,
   which this bound has no term for. */
static uint32_t lcg(uint32_t *x)
{
    *x = (*x * 1664525U) + 1013904223U;
    return *x >> 8U;
}

static void test_adhering_motions_stay_inside_both_intervals_of_both_algorithms(void **s)
{
    const double len = 0.0036128315516282622;
    (void)s;
    for (uint32_t seed = 1U; seed <= 12U; seed++)
    {
        odo_params_t p;
        odo_output_t o;
        wheel_t w[2] = {{len, 0}, {len, 0}};
        uint32_t x = seed;
        uint32_t t = 0U;
        double v = (seed % 3U == 0U) ? 0.0 : 0.5 * (double)(lcg(&x) % 40U); /* 0..19.5 m/s */
        double d = 0.0;
        double a = 0.0;
        fake_reset();
        fake_default_params(&p, 0U);
        assert_int_equal(odo_init(&st, &p), ODO_OK);
        for (int c = 0; c < 1000; c++)
        {
            if (c % 200 == 0)
            {
                a = -2.5 + 5.0 * (double)(lcg(&x) % 1001U) / 1000.0;
            }
            for (int i = 0; i < 10000; i++)
            {
                /* at rest, braking holds the train */
                const double a_now = ((v <= 0.0) && (a < 0.0)) ? 0.0 : a;
                t++;
                d += v * 1e-6 + 0.5 * a_now * 1e-12;
                v += a_now * 1e-6;
                if (v < 0.0)
                {
                    v = 0.0; /* stopped within this microsecond */
                }
                fake_wheel_move(&w[0], 0U, d, t);
                fake_wheel_move(&w[1], 1U, d, t);
            }
            fake.timer_us = t;
            fake.tx_len = 0;
            assert_int_equal(odo_step(&st, &o), ODO_OK);
            for (int k = 0; k < (int)ODO_ALGO_COUNT; k++)
            {
                const odo_report_t *r = &o.report[k];
                const double d_um = d * 1e6;
                if (!((double)r->v_min_mps - 1e-3 <= v && v <= (double)r->v_max_mps + 1e-3 &&
                      (double)r->d_min_um <= d_um && d_um <= (double)r->d_max_um))
                {
                    fail_msg("seed %u algorithm %d cycle %d (a %.3f): v %.4f in [%.4f, %.4f]? "
                             "d %.0f um in [%lld, %lld]?", (unsigned)seed, k, c, a, v,
                             (double)r->v_min_mps, (double)r->v_max_mps, d_um,
                             (long long)r->d_min_um, (long long)r->d_max_um);
                }
            }
        }
    }
}

/* A train that comes to rest and starts the other way (the driver's direction handle, shunting,
   push-pull) or rolls back through rest on a gradient: every acceleration within the adhesion
   bound, either sign, starting at rest or moving either way; phases of 2 s that either hold the
   train at rest once braking has stopped it, or pass through rest. Without an IMU (SCMT's dead
   reckoning and INS/GIT's unaided bound carry the train through the slides the reversals look
   like). Issue #15: SCMT's dead reckoning clamped its interval to the sign it began with (seed 3,
   cycle 400: 0.0145 m/s outside [-2.6, 0]). */
static void test_motions_that_stop_and_start_the_other_way_stay_inside_both_intervals(void **s)
{
    const double len = 0.0036128315516282622;
    (void)s;
    for (uint32_t seed = 1U; seed <= 12U; seed++)
    {
        odo_params_t p;
        odo_output_t o;
        wheel_t w[2] = {{len, 0}, {len, 0}};
        uint32_t x = seed * 7919U;
        uint32_t t = 0U;
        double v = (seed % 3U == 0U) ? 0.0 : (0.25 * (double)(lcg(&x) % 41U) - 5.0); /* -5..+5 m/s */
        double d = 0.0;
        double a = 0.0;
        int hold = 0;
        fake_reset();
        fake_default_params(&p, 0U);
        assert_int_equal(odo_init(&st, &p), ODO_OK);
        for (int c = 0; c < 1000; c++)
        {
            if (c % 200 == 0)
            {
                a = -2.5 + 5.0 * (double)(lcg(&x) % 1001U) / 1000.0;
                hold = (int)(lcg(&x) % 2U); /* 1: braking holds the train once it has stopped */
                if ((seed % 2U) == 0U)
                {
                    /* a roll-back under gravity (at most 0.4 m/s^2), then a start either way */
                    a = ((c / 200) % 2 == 0) ? (-0.4 + 0.8 * (double)(lcg(&x) % 1001U) / 1000.0) : a;
                }
            }
            for (int i = 0; i < 10000; i++)
            {
                double a_now = a;
                if (hold && (v == 0.0))
                {
                    a_now = 0.0;
                }
                t++;
                {
                    const double v1 = v + a_now * 1e-6;
                    if (hold && (v != 0.0) && ((v > 0.0) != (v1 > 0.0)) && (v * a_now < 0.0))
                    {
                        d += 0.5 * v * 1e-6; /* stopped within this microsecond */
                        v = 0.0;
                    }
                    else
                    {
                        d += v * 1e-6 + 0.5 * a_now * 1e-12;
                        v = v1;
                    }
                }
                fake_wheel_move(&w[0], 0U, d, t);
                fake_wheel_move(&w[1], 1U, d, t);
            }
            fake.timer_us = t;
            fake.tx_len = 0;
            assert_int_equal(odo_step(&st, &o), ODO_OK);
            for (int k = 0; k < (int)ODO_ALGO_COUNT; k++)
            {
                const odo_report_t *r = &o.report[k];
                const double d_um = d * 1e6;
                if (!((double)r->v_min_mps - 1e-3 <= v && v <= (double)r->v_max_mps + 1e-3 &&
                      (double)r->d_min_um <= d_um && d_um <= (double)r->d_max_um))
                {
                    fail_msg("seed %u algorithm %d cycle %d (a %.3f hold %d): v %.4f in [%.4f, %.4f]? "
                             "d %.0f um in [%lld, %lld]?", (unsigned)seed, k, c, a, hold, v,
                             (double)r->v_min_mps, (double)r->v_max_mps, d_um,
                             (long long)r->d_min_um, (long long)r->d_max_um);
                }
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_odo_init_rejects_null_and_bad_params),
        cmocka_unit_test(test_odo_init_fails_when_capture_unreadable),
        cmocka_unit_test(test_odo_step_reports_every_algorithm),
        cmocka_unit_test(test_odo_ins_balises_is_0_without_an_accepted_state_or_a_balise),
        cmocka_unit_test(test_odo_step_transmits_report_frames_with_crc_and_counter),
        cmocka_unit_test(test_odo_step_reports_tx_failure),
        cmocka_unit_test(test_odo_step_flags_zero_and_too_long_periods),
        cmocka_unit_test(test_odo_step_reports_hal_capture_fault),
        cmocka_unit_test(test_adhering_motions_stay_inside_both_intervals_of_both_algorithms),
        cmocka_unit_test(test_motions_that_stop_and_start_the_other_way_stay_inside_both_intervals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
