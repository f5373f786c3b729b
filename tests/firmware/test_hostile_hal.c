/* Requirements (issue #9, hostile values): HAL inputs no wheel or clock can produce and
 * parameter blocks with NaN, +-inf, huge or negative values are refused at the boundary
 * with a status, and never reach a report as a non-finite or disordered figure. Also the
 * regression tests of the fuzz findings (fuzz/fuzz_git.c, fuzz/fuzz_odo_step.c;
 * docs/reliability.md lists them). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <cmocka.h>
#include "git.h"
#include "odo_config.h"
#include "fake_hal.h"

static const odo_tacho_params_t tp = {0.92f, 200U, 0.0f}; /* L = pi*0.92/800 = 3.613 mm */

/* A wheel at v (signed) for one 10 ms step: edges split over both channels, stamps inside the step. */
static void wheel_step(odo_hal_capture_t *c, uint32_t now, uint32_t edges, int dir)
{
    c->edge_count[0] += (edges + 1U) / 2U;
    c->edge_count[1] += edges / 2U;
    c->quad_count += (dir < 0) ? (uint32_t)(-(int32_t)edges) : edges;
    if (edges > 0U) c->last_edge_us[0] = now - 100U;
    if (edges > 1U) c->last_edge_us[1] = now - 50U;
}

static void git_start(git_state_t *g, odo_hal_capture_t *c, uint32_t t0)
{
    c->edge_count[0] = c->edge_count[1] = 7U;
    c->quad_count = 14U;
    c->last_edge_us[0] = c->last_edge_us[1] = t0;
    c->level[0] = c->level[1] = 0U;
    assert_int_equal(git_init(g, &tp, c, t0), ODO_OK);
}

static void assert_meas_sane(const git_meas_t *m)
{
    assert_true(isfinite(m->v_mps) && isfinite(m->v_lo_mps) && isfinite(m->v_hi_mps) && isfinite(m->a_mps2));
    assert_true(m->v_lo_mps <= m->v_mps);
    assert_true(m->v_mps <= m->v_hi_mps);
}

/* 2 * 125 m/s over 10 ms is 2.5 m = 692 edges of 3.613 mm (+4): 100 m/s (277 edges) passes,
   a jump of 10 000 edges on one channel does not. */
static void test_counter_jump_beyond_twice_the_fastest_train_is_refused(void **s)
{
    git_state_t g;
    odo_hal_capture_t c;
    git_meas_t m;
    uint32_t t = 50000U;
    (void)s;
    git_start(&g, &c, t);
    t += 10000U;
    wheel_step(&c, t, 277U, 1);
    assert_int_equal(git_update(&g, &c, t, 10000U, &m), ODO_OK);
    t += 10000U;
    c.edge_count[0] += 10000U;
    c.quad_count += 10000U;
    c.last_edge_us[0] = t - 10U;
    assert_int_equal(git_update(&g, &c, t, 10000U, &m), ODO_E_HAL);
    assert_int_equal(m.status, ODO_SS_TACHO_HAL_FAULT);
    /* resynchronised: the next consistent step is accepted, with nothing of the jump counted */
    t += 10000U;
    wheel_step(&c, t, 10U, 1);
    assert_int_equal(git_update(&g, &c, t, 10000U, &m), ODO_OK);
    assert_true(m.d_step_um <= (int64_t)(11.0 * 3613.0));
    assert_meas_sane(&m);
}

static void test_counter_going_backwards_is_refused(void **s)
{
    git_state_t g;
    odo_hal_capture_t c;
    git_meas_t m;
    (void)s;
    git_start(&g, &c, 1000U);
    c.edge_count[1] -= 1U; /* mod 2^32: 4294967295 edges */
    c.quad_count -= 1U;
    assert_int_equal(git_update(&g, &c, 11000U, 10000U, &m), ODO_E_HAL);
}

static void test_quadrature_count_beyond_the_edges_is_refused(void **s)
{
    git_state_t g;
    odo_hal_capture_t c;
    git_meas_t m;
    (void)s;
    git_start(&g, &c, 1000U);
    c.quad_count += 5U; /* no edge on A or B */
    assert_int_equal(git_update(&g, &c, 11000U, 10000U, &m), ODO_E_HAL);
    git_start(&g, &c, 1000U);
    wheel_step(&c, 11000U, 4U, 1);
    c.quad_count += 1U; /* 5 quadrature counts from 4 edges */
    assert_int_equal(git_update(&g, &c, 11000U, 10000U, &m), ODO_E_HAL);
}

static void test_edge_stamp_ahead_of_the_timer_or_before_the_step_is_refused(void **s)
{
    git_state_t g;
    odo_hal_capture_t c;
    git_meas_t m;
    (void)s;
    git_start(&g, &c, 1000U);
    wheel_step(&c, 11000U, 4U, 1);
    c.last_edge_us[0] = 11001U; /* 1 us in the future */
    assert_int_equal(git_update(&g, &c, 11000U, 10000U, &m), ODO_E_HAL);
    git_start(&g, &c, 1000U);
    wheel_step(&c, 11000U, 4U, 1);
    c.last_edge_us[1] = 999U; /* before the previous step: went backwards */
    assert_int_equal(git_update(&g, &c, 11000U, 10000U, &m), ODO_E_HAL);
}

static void test_stamps_across_the_timer_wrap_are_accepted(void **s)
{
    git_state_t g;
    odo_hal_capture_t c;
    git_meas_t m;
    (void)s;
    git_start(&g, &c, 0xFFFFF000U);
    wheel_step(&c, 0xFFFFF000U + 10000U, 20U, 1); /* now = 5904 after the wrap */
    assert_int_equal(git_update(&g, &c, 0xFFFFF000U + 10000U, 10000U, &m), ODO_OK);
}

/* fuzz_git finding: a zero time step with no edge gave the rest bound as the interval,
   which did not hold the last measured speed (v = -18.8 m/s outside [-0.13, 0]). */
static void test_zero_time_step_without_edges_bounds_nothing(void **s)
{
    git_state_t g;
    odo_hal_capture_t c;
    git_meas_t m;
    uint32_t t = 1000U;
    (void)s;
    git_start(&g, &c, t);
    for (int k = 0; k < 3; k++)
    {
        t += 10000U;
        wheel_step(&c, t, 52U, -1); /* -18.8 m/s */
        c.last_edge_us[0] = c.last_edge_us[1] = t; /* newest edge at the step: no time since */
        assert_int_equal(git_update(&g, &c, t, 10000U, &m), ODO_OK);
    }
    assert_int_equal(git_update(&g, &c, t, 0U, &m), ODO_OK);
    assert_meas_sane(&m);
    assert_true(m.v_lo_mps <= -ODO_CFG_V_MAX_MPS + 1e-3f);
}

/* fuzz_git finding: a back-and-forth (last edge against the measured speed), then no edge:
   the interval [-b, 0] of the last direction did not hold the measured +0.17 m/s. */
static void test_back_and_forth_then_idle_keeps_the_speed_inside(void **s)
{
    git_state_t g;
    odo_hal_capture_t c;
    git_meas_t m;
    uint32_t t = 1000U;
    (void)s;
    git_start(&g, &c, t);
    for (int k = 0; k < 2; k++) /* forwards; the second step measures a speed */
    {
        t += 10000U;
        wheel_step(&c, t, 3U, 1);
        c.last_edge_us[0] = c.last_edge_us[1] = t;
        assert_int_equal(git_update(&g, &c, t, 10000U, &m), ODO_OK);
    }
    /* 5 more edges forwards latched in the same microsecond as the reference edge (no
       measurement: no time between them), then one edge backwards: the measured speed is
       (5 - 1) edges forwards, the last direction backwards */
    t += 10000U;
    wheel_step(&c, t, 5U, 1);
    c.last_edge_us[0] = c.last_edge_us[1] = t - 10000U;
    assert_int_equal(git_update(&g, &c, t, 10000U, &m), ODO_OK);
    t += 10000U;
    wheel_step(&c, t, 1U, -1);
    assert_int_equal(git_update(&g, &c, t, 10000U, &m), ODO_OK);
    assert_true(m.v_mps > 0.0f);
    assert_int_equal(m.dir, -1);
    for (int k = 0; k < 5; k++)
    {
        t += 10000U;
        assert_int_equal(git_update(&g, &c, t, 10000U, &m), ODO_OK);
        assert_meas_sane(&m);
    }
}

/* ---- the whole core through the fake HAL ---- */

static void assert_report_sane(const odo_report_t *r)
{
    assert_true(isfinite(r->v_est_mps) && isfinite(r->v_min_mps) && isfinite(r->v_max_mps) && isfinite(r->a_mps2));
    assert_true(r->v_min_mps <= r->v_est_mps);
    assert_true(r->v_est_mps <= r->v_max_mps);
    assert_true(r->d_min_um <= r->d_est_um);
    assert_true(r->d_est_um <= r->d_max_um);
}

static void test_params_with_nan_inf_huge_or_negative_are_refused(void **s)
{
    static const float hostile[] = {NAN, INFINITY, -INFINITY, 1.0e30f, -0.92f, -1.0e30f, 0.0f};
    odo_state_t st;
    odo_output_t out;
    (void)s;
    for (size_t i = 0; i < sizeof(hostile) / sizeof(hostile[0]); i++)
    {
        odo_params_t p;
        fake_reset();
        fake_default_params(&p, 1U);
        p.tacho[1].wheel_diameter_m = hostile[i];
        p.crc32 = odo_params_crc32(&p); /* a matching CRC: only the range check stands */
        assert_int_equal(odo_init(&st, &p), ODO_E_PARAM_RANGE);
        assert_int_equal(odo_step(&st, &out), ODO_E_NOT_INIT);
        fake_default_params(&p, 1U);
        p.wheel_diameter_tolerance = hostile[i];
        p.crc32 = odo_params_crc32(&p);
        if (hostile[i] != 0.0f) assert_int_equal(odo_init(&st, &p), ODO_E_PARAM_RANGE);
    }
}

/* fuzz_odo_step finding: a timer jump far beyond ODO_CFG_MAX_STEP_US was integrated as such
   (the INS distance overflowed int64: UBSan, ins.c). It is a timing fault; the algorithms see
   at most ODO_CFG_MAX_STEP_US and every report stays finite and ordered. */
static void test_timer_jump_is_a_timing_fault_and_reports_stay_finite(void **s)
{
    odo_state_t st;
    odo_output_t out;
    odo_params_t p;
    (void)s;
    fake_reset();
    fake_default_params(&p, 1U);
    fake.params = p;
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    for (int k = 0; k < 200; k++)
    {
        fake.timer_us += (k % 2 == 0) ? 0x7FFFFFFFU : 0xFFFFFFF0U;
        fake_imu_accel((uint8_t)(k & 0x0F), 30.0f, fake.timer_us); /* hard acceleration, every step */
        assert_int_equal(odo_step(&st, &out), ODO_E_TIMING);
        for (int a = 0; a < 2; a++)
        {
            assert_true((out.report[a].sensor_status & ODO_SS_TIMING) != 0U);
            assert_report_sane(&out.report[a]);
        }
    }
}

static void test_capture_read_failure_is_a_hal_fault_in_the_report(void **s)
{
    odo_state_t st;
    odo_output_t out;
    odo_params_t p;
    (void)s;
    fake_reset();
    fake_default_params(&p, 1U);
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    fake.capture_fail = 1;
    fake.timer_us += 10000U;
    assert_int_equal(odo_step(&st, &out), ODO_E_HAL);
    assert_true((out.report[ODO_ALGO_SCMT].sensor_status & ODO_SS_TACHO_HAL_FAULT) != 0U);
    assert_report_sane(&out.report[ODO_ALGO_SCMT]);
}

/* One 10 ms cycle of both wheels at the constant speed v from s = v t (1 us steps); the
   timer reads the cycle's end. */
static void both_wheels_cycle(wheel_t w[2], uint32_t *t, double v)
{
    for (int i = 0; i < 10000; i++)
    {
        (*t)++;
        fake_wheel_move(&w[0], 0U, v * (double)*t * 1e-6, *t);
        fake_wheel_move(&w[1], 1U, v * (double)*t * 1e-6, *t);
    }
    fake.timer_us = *t;
}

/* Requirement (safe intervals, SUBSET-041 5.3.1.1/5.3.1.2): while the capture registers
   cannot be read (ODO_E_HAL, both tachometers) the train goes on moving; the reports must
   still hold its true speed and distance, at power-up and once speeds are measured. A
   train at a constant 20 m/s from before power-up; reads fail in cycles 0-2 and 300-304.
   Reference: s = v t. */

static void test_capture_read_failure_keeps_the_moving_train_inside_both_intervals(void **s)
{
    odo_state_t st;
    odo_output_t out;
    odo_params_t p;
    wheel_t w[2] = {{0.0036128315516282622, 0}, {0.0036128315516282622, 0}};
    const double v = 20.0;
    uint32_t t = 0U;
    (void)s;
    fake_reset();
    fake_default_params(&p, 0U);
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    for (int c = 0; c < 400; c++)
    {
        both_wheels_cycle(w, &t, v);
        fake.capture_fail = ((c < 3) || ((c >= 300) && (c < 305))) ? 1 : 0;
        (void)odo_step(&st, &out);
        for (int a = 0; a < ODO_ALGO_COUNT; a++)
        {
            const odo_report_t *r = &out.report[a];
            const double d_true_um = v * (double)t; /* um: v [m/s] * t [us] */
            assert_report_sane(r);
            if (!((double)r->v_min_mps <= v && v <= (double)r->v_max_mps &&
                  (double)r->d_min_um <= d_true_um + 1.0 && d_true_um - 1.0 <= (double)r->d_max_um))
            {
                fail_msg("algorithm %d cycle %d (reads %s): v 20 in [%g, %g]? d %.0f um in [%lld, %lld]?",
                         a, c, fake.capture_fail ? "failing" : "working", (double)r->v_min_mps,
                         (double)r->v_max_mps, d_true_um, (long long)r->d_min_um, (long long)r->d_max_um);
            }
        }
    }
}

/* Requirement (safe intervals before and after a speed is measured): the tachometer bounds
   and the counted distance rest on the nominal edge length; a wheel up to the parameter
   block's diameter tolerance larger covers more per edge. At power-up a wheel 19 % larger
   (tolerance 0.2) at 0.214 m/s, from an edge: its next edge comes after 20.1 ms, so at 20 ms
   the nominal no-edge bound L/tau + a_max tau/2 = 0.206 m/s is below the true speed, and the
   true 4.28 mm beyond the one nominal edge (3.61 mm) the report allowed. Both reports must
   hold speed and distance for 3 s. Reference: s = v t. */
static void test_power_up_bounds_hold_a_wheel_larger_than_nominal_within_the_tolerance(void **s)
{
    odo_state_t st;
    odo_output_t out;
    odo_params_t p;
    const double len = 0.0036128315516282622 * 1.19;
    wheel_t w[2] = {{len, 0}, {len, 0}};
    const double v = 0.214;
    uint32_t t = 0U;
    (void)s;
    fake_reset();
    fake_default_params(&p, 0U);
    p.wheel_diameter_tolerance = 0.2f;
    p.crc32 = odo_params_crc32(&p);
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    for (int c = 0; c < 300; c++)
    {
        both_wheels_cycle(w, &t, v);
        fake.tx_len = 0; /* the report frames of the cycle before: taken by the bus */
        assert_int_equal(odo_step(&st, &out), ODO_OK);
        for (int a = 0; a < ODO_ALGO_COUNT; a++)
        {
            const odo_report_t *r = &out.report[a];
            const double d_um = v * (double)t; /* um */
            if (!((double)r->v_min_mps <= v && v <= (double)r->v_max_mps))
            {
                fail_msg("algorithm %d cycle %d: v %g outside [%g, %g]", a, c, v, (double)r->v_min_mps,
                         (double)r->v_max_mps);
            }
            if (!((double)r->d_min_um <= d_um && d_um <= (double)r->d_max_um))
            {
                fail_msg("algorithm %d cycle %d: d %.0f um outside [%lld, %lld]", a, c, d_um,
                         (long long)r->d_min_um, (long long)r->d_max_um);
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_counter_jump_beyond_twice_the_fastest_train_is_refused),
        cmocka_unit_test(test_counter_going_backwards_is_refused),
        cmocka_unit_test(test_quadrature_count_beyond_the_edges_is_refused),
        cmocka_unit_test(test_edge_stamp_ahead_of_the_timer_or_before_the_step_is_refused),
        cmocka_unit_test(test_stamps_across_the_timer_wrap_are_accepted),
        cmocka_unit_test(test_zero_time_step_without_edges_bounds_nothing),
        cmocka_unit_test(test_back_and_forth_then_idle_keeps_the_speed_inside),
        cmocka_unit_test(test_params_with_nan_inf_huge_or_negative_are_refused),
        cmocka_unit_test(test_timer_jump_is_a_timing_fault_and_reports_stay_finite),
        cmocka_unit_test(test_capture_read_failure_keeps_the_moving_train_inside_both_intervals),
        cmocka_unit_test(test_power_up_bounds_hold_a_wheel_larger_than_nominal_within_the_tolerance),
        cmocka_unit_test(test_capture_read_failure_is_a_hal_fault_in_the_report),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
