/* Requirements: SCMT (firmware.md, algorithm 1), through odo_step with synthetic pulse trains
 * and IMU frames generated from closed-form kinematics (piecewise-constant acceleration). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>
#include "odo/odo.h"
#include "fake_hal.h"

#define L_TRUE 0.0036128315516282622

typedef enum { SLIP_NONE, SLIDE_AXLE1, SLIP_AXLE0, LOCK_BOTH, LOCK_BOTH_CREEP, SAWTOOTH_BOTH_THEN_LOCK, SLIDE_BOTH_THEN_LOCK, NOISE_BURST_THEN_LOCK, WSP_BOTH_STEADY } fault_t;

typedef struct
{
    double v0, a_trac, v_top, t_cruise, a_brake; /* profile */
    double grad;                                  /* sin(theta) */
    fault_t fault;
    int imu;
    /* results */
    int contained_all;
    int speed_contained_all;     /* v_true in [v_min, v_max] every cycle (1 mm/s tolerance) */
    int speed_contained_strict;  /* the same without tolerance */
    uint32_t first_mode;         /* mode of the first report */
    float first_v_min, first_v_max;
    uint32_t modes_after_first;  /* modes of every report but the first */
    double worst_half_width_ratio;
    double d_true, d_est;
    uint32_t modes_seen;
    uint32_t mode_at_check;
    float v_est_at_check, v_true_at_check;
} scen_t;

static odo_state_t st;

static double truth_a(const scen_t *sc, double t, double v, int *phase)
{
    /* traction to v_top, cruise t_cruise, brake to rest */
    static double t_cruise_end;
    if (*phase == 0)
    {
        if (v >= sc->v_top) { *phase = 1; t_cruise_end = t + sc->t_cruise; }
        else return sc->a_trac;
    }
    if (*phase == 1)
    {
        if (t >= t_cruise_end) *phase = 2;
        else return 0.0;
    }
    if (*phase == 2)
    {
        if (v <= 0.0) { *phase = 3; return 0.0; }
        return -sc->a_brake;
    }
    return 0.0;
}

static void run(scen_t *sc, double duration_s)
{
    odo_params_t p;
    odo_output_t o;
    wheel_t w[2] = {{L_TRUE, 0}, {L_TRUE, 0}};
    double s = 0.0, v = sc->v0, sw[2] = {0.0, 0.0}, vw[2] = {v, v};
    int phase = 0;
    double t_brake = -1.0; /* start of the braking phase [s] */
    uint32_t t = 0;
    uint8_t ctr = 0;
    double a = 0.0;
    fake_reset();
    fake_default_params(&p, (uint32_t)sc->imu);
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    sc->contained_all = 1;
    sc->worst_half_width_ratio = 0.0;
    sc->modes_seen = 0;
    sc->speed_contained_all = 1;
    sc->speed_contained_strict = 1;
    sc->modes_after_first = 0;
    const int cycles = (int)(duration_s * 100.0);
    for (int k = 0; k < cycles; k++)
    {
        for (int i = 0; i < 10000; i++)
        {
            const double dt = 1e-6;
            t++;
            a = truth_a(sc, (double)t * 1e-6, v, &phase);
            if ((phase == 2) && (t_brake < 0.0)) t_brake = (double)t * 1e-6;
            v += a * dt;
            if (v < 0.0) v = 0.0;
            s += v * dt;
            for (int j = 0; j < 2; j++)
            {
                double target = v;
                if ((sc->fault == SLIDE_AXLE1) && (j == 1) && (phase == 2)) target = 0.7 * v;
                if ((sc->fault == SLIP_AXLE0) && (j == 0) && (phase == 0) && (t > 2000000U)) target = 1.25 * v;
                if (((sc->fault == LOCK_BOTH) || (sc->fault == SAWTOOTH_BOTH_THEN_LOCK)) && (phase == 2)) target = 0.0;
                /* anti-slip sawtooth on both (powered) axles, half a period apart: the slip
                   builds at 0.6 m/s^2 for 0.5 s (0.3 m/s, 1.2 % of the speed: inside the creep
                   allowance), then the traction cut lets the wheel drop back at the wheel
                   dynamics' rate (as in ref-mixed-20km at mu 0.06) */
                /* both axles slide alike from 2 s into the braking: 1.5 m/s^2 faster than the
                   train for 0.3 s (a wheel deceleration within the adhesion bound, 0.45 m/s
                   inside the creep allowance: credible), then lock */
                if ((sc->fault == SLIDE_BOTH_THEN_LOCK) && (phase == 2))
                {
                    const double tb = ((double)t * 1e-6) - t_brake;
                    target = (tb < 2.0) ? v : ((tb < 2.3) ? (v - 1.5 * (tb - 2.0)) : 0.0);
                }
                if ((sc->fault == NOISE_BURST_THEN_LOCK) && (phase == 2) && ((((double)t * 1e-6) - t_brake) >= 2.03)) target = 0.0;
                /* both axles under a WSP from 1 s into the braking: a slide to 60 % of the
                   train's speed (refused), then back to a steady 85 % that decelerates with the
                   train (0.68 against 0.8 m/s^2: inside every acceleration check) */
                if ((sc->fault == WSP_BOTH_STEADY) && (phase == 2))
                {
                    const double tb = ((double)t * 1e-6) - t_brake;
                    target = (tb < 1.0) ? v : ((tb < 1.3) ? 0.6 * v : 0.85 * v);
                }
                if ((sc->fault == SAWTOOTH_BOTH_THEN_LOCK) && (phase == 1)) target = v + 0.6 * fmod(((double)t * 1e-6) + (0.25 * j), 0.5);
                /* locked but creeping at 2 cm/s (an edge every 0.18 s): reads ~0, not at rest */
                if ((sc->fault == LOCK_BOTH_CREEP) && (phase == 2)) target = 0.02;
                /* wheel dynamics: reaches its target with at most 30 m/s^2 */
                const double dv = target - vw[j];
                const double step = 30.0 * dt;
                vw[j] += (dv > step) ? step : ((dv < -step) ? -step : dv);
                sw[j] += vw[j] * dt;
                /* a noise burst on tachometer 1 from 2 s into the braking: 30 ms of edges
                   counted backwards at 70 m/s (the wheel reads about -47 m/s) */
                if ((sc->fault == NOISE_BURST_THEN_LOCK) && (j == 1) && (phase == 2))
                {
                    const double tb = ((double)t * 1e-6) - t_brake;
                    if ((tb >= 2.0) && (tb < 2.03)) sw[j] -= 70.0 * dt;
                }
                fake_wheel_move(&w[j], (uint32_t)j, sw[j], t);
            }
            if (sc->imu && (t % 5000U) == 0U)
            {
                fake_imu_accel(ctr, (float)(a + 9.81 * sc->grad), t);
                ctr = (uint8_t)((ctr + 1U) & 15U);
            }
        }
        fake.timer_us = t;
        fake.tx_len = 0;
        (void)odo_step(&st, &o);
        const odo_report_t *r = &o.report[ODO_ALGO_SCMT];
        const double dmin = (double)r->d_min_um * 1e-6, dmax = (double)r->d_max_um * 1e-6;
        const double dest = (double)r->d_est_um * 1e-6;
        if (!(dmin <= s && s <= dmax))
        {
            if (sc->contained_all) print_message("cycle %d: truth %.4f outside [%.4f, %.4f] mode 0x%x\n", k, s, dmin, dmax, (unsigned)r->mode);
            sc->contained_all = 0;
        }
        const double hw = fmax(dmax - dest, dest - dmin) / (5.0 + 0.05 * s);
        if (hw > sc->worst_half_width_ratio) sc->worst_half_width_ratio = hw;
        sc->modes_seen |= r->mode;
        if (!(r->v_min_mps <= (float)v + 1e-3f && (float)v - 1e-3f <= r->v_max_mps)) sc->speed_contained_all = 0;
        if (!(r->v_min_mps <= (float)v && (float)v <= r->v_max_mps))
        {
            if (sc->speed_contained_strict) print_message("cycle %d: speed %.5f outside [%.5f, %.5f]\n", k, v, r->v_min_mps, r->v_max_mps);
            sc->speed_contained_strict = 0;
        }
        if (k == 0) { sc->first_mode = r->mode; sc->first_v_min = r->v_min_mps; sc->first_v_max = r->v_max_mps; }
        else sc->modes_after_first |= r->mode;
        if ((phase == 2) && (v < sc->v_top * 0.6) && (sc->mode_at_check == 0U) && (sc->fault != SLIP_AXLE0))
        {
            sc->mode_at_check = r->mode;
            sc->v_est_at_check = r->v_est_mps;
            sc->v_true_at_check = (float)v;
        }
        if ((phase == 0) && (t > 4000000U) && (sc->mode_at_check == 0U) && (sc->fault == SLIP_AXLE0))
        {
            sc->mode_at_check = r->mode;
            sc->v_est_at_check = r->v_est_mps;
            sc->v_true_at_check = (float)v;
        }
        sc->d_true = s;
        sc->d_est = dest;
    }
}

static void test_scmt_interval_contains_true_distance_in_nominal_run(void **s)
{
    scen_t sc = {0.0, 0.8, 25.0, 10.0, 1.0, 0.0, SLIP_NONE, 1, .contained_all = 0};
    (void)s;
    run(&sc, 70.0);
    assert_true(sc.contained_all);
    assert_true(sc.worst_half_width_ratio <= 1.0);
    assert_float_equal(sc.d_est, sc.d_true, 0.005 * sc.d_true + 0.05);
    assert_false(sc.modes_seen & ODO_MODE_DEAD_RECKONING);
}

/* At low speed the period measurement spans tens of milliseconds (one edge is 3.6 mm): the mean
   speed over the window lags the speed now by the acceleration times the window (and the time
   since its newest edge). Starting from rest at 0.262 m/s^2 (the nominal run's power car), the
   speed interval must hold the true speed in every cycle, without tolerance. */
static void test_scmt_speed_interval_holds_while_accelerating_from_rest(void **s)
{
    scen_t sc = {0.0, 0.262, 3.0, 1.0, 0.8, 0.0, SLIP_NONE, 1, .contained_all = 0};
    (void)s;
    run(&sc, 16.0);
    assert_true(sc.speed_contained_strict);
    assert_true(sc.contained_all);
}

static void test_scmt_selects_faster_axle_in_braking(void **s)
{
    scen_t sc = {0.0, 0.8, 25.0, 5.0, 1.0, 0.0, SLIDE_AXLE1, 1, .contained_all = 0};
    (void)s;
    run(&sc, 60.0);
    assert_true(sc.mode_at_check & ODO_MODE_TACHO0_USED);
    assert_true(sc.mode_at_check & ODO_MODE_SLIDE);
    assert_float_equal(sc.v_est_at_check, sc.v_true_at_check, 0.1);
}

static void test_scmt_interval_contains_true_distance_when_axle_slides(void **s)
{
    scen_t sc = {0.0, 0.8, 25.0, 5.0, 1.0, 0.0, SLIDE_AXLE1, 1, .contained_all = 0};
    (void)s;
    run(&sc, 60.0);
    assert_true(sc.contained_all);
    assert_true(sc.worst_half_width_ratio <= 1.0);
}

static void test_scmt_selects_slower_axle_in_traction(void **s)
{
    scen_t sc = {0.0, 0.8, 25.0, 5.0, 1.0, 0.0, SLIP_AXLE0, 1, .contained_all = 0};
    (void)s;
    run(&sc, 30.0);
    assert_true(sc.mode_at_check & ODO_MODE_TACHO1_USED);
    assert_true(sc.mode_at_check & ODO_MODE_SLIP);
    assert_float_equal(sc.v_est_at_check, sc.v_true_at_check, 0.1);
    assert_true(sc.contained_all);
}

static void test_scmt_dead_reckons_on_accelerometer_when_both_axles_lock(void **s)
{
    /* uphill 10 permille: the accelerometer reads a + g sin(theta); the offset is calibrated
       against the adhering axles before the lock */
    scen_t sc = {0.0, 0.8, 25.0, 5.0, 0.8, 0.01, LOCK_BOTH, 1, .contained_all = 0};
    (void)s;
    run(&sc, 80.0);
    assert_true(sc.mode_at_check & ODO_MODE_DEAD_RECKONING);
    assert_true(sc.mode_at_check & ODO_MODE_IMU_USED);
    assert_true(sc.contained_all);
    assert_float_equal(sc.v_est_at_check, sc.v_true_at_check, 1.0);
}

/* Requirement: the dead-reckoning interval contains the truth (firmware.md, SCMT: "the
   confidence interval grows faster while speed is not measured") also after an anti-slip
   sawtooth on both axles. Regression (ref-mixed-20km): the offset was calibrated from the
   wheel acceleration of the steps where both axles were credible, i.e. only while the slip
   built up (the drop-back is beyond the adhesion bound), and followed the build-up
   acceleration; dead reckoning on that offset then ran 1.2 m/s^2 off with a 0.35 m/s^2 bound. */
static void test_scmt_dead_reckoning_contains_truth_after_anti_slip_sawtooth_on_both_axles(void **s)
{
    /* level track: the accelerometer reads the train's acceleration; 30 s of sawtooth in
       the cruise, then both axles lock in braking at 0.8 m/s^2 */
    scen_t sc = {0.0, 0.8, 25.0, 60.0, 0.8, 0.0, SAWTOOTH_BOTH_THEN_LOCK, 1, .contained_all = 0};
    (void)s;
    run(&sc, 130.0);
    assert_true(sc.mode_at_check & ODO_MODE_DEAD_RECKONING);
    assert_true(sc.mode_at_check & ODO_MODE_IMU_USED);
    assert_true(sc.speed_contained_strict);
    assert_true(sc.contained_all);
}

/* Requirement: the dead-reckoning interval without an accelerometer contains the truth
   (firmware.md, SCMT: "or the last trusted deceleration"). Regression (fault campaign, CAN
   frames lost at mu 0.08): the last trusted acceleration was that of axles already sliding
   within the adhesion bound (2.3 m/s^2 against the train's 0.8), and +-1.2 m/s^2 around it
   excluded the train's deceleration; without an accelerometer the bounds must take every
   acceleration within the adhesion bound. */
static void test_scmt_no_imu_dead_reckoning_contains_truth_after_axles_slid_before_locking(void **s)
{
    scen_t sc = {0.0, 0.8, 25.0, 5.0, 0.8, 0.0, SLIDE_BOTH_THEN_LOCK, 0, .contained_all = 0};
    (void)s;
    run(&sc, 80.0);
    assert_true(sc.modes_seen & ODO_MODE_DEAD_RECKONING);
    assert_true(sc.speed_contained_strict);
    assert_true(sc.contained_all);
}

/* Requirement: the dead-reckoning interval contains the truth after a noise burst. Regression
   (fault campaign, tacho1 noise_burst severe): entering dead reckoning restarted from the
   largest history speed of either axle, here the burst's backward one, and took its sign for
   the direction, so the interval was clamped to the wrong side of zero. Only a history speed
   with the sign of the estimate may widen the restart. */
static void test_scmt_dead_reckoning_after_a_backward_noise_burst_keeps_the_direction(void **s)
{
    scen_t sc = {0.0, 0.8, 25.0, 5.0, 0.8, 0.0, NOISE_BURST_THEN_LOCK, 1, .contained_all = 0};
    (void)s;
    run(&sc, 80.0);
    assert_true(sc.modes_seen & ODO_MODE_DEAD_RECKONING);
    assert_true(sc.speed_contained_strict);
    assert_true(sc.contained_all);
}

static void test_scmt_interval_contains_truth_when_both_lock_without_imu(void **s)
{
    scen_t sc = {0.0, 0.8, 25.0, 5.0, 0.8, 0.0, LOCK_BOTH, 0, .contained_all = 0};
    (void)s;
    run(&sc, 80.0);
    assert_true(sc.mode_at_check & ODO_MODE_DEAD_RECKONING);
    assert_true(sc.contained_all);
}

/* Regression (degraded-braking-200 demo): both axles locked while the train slides at
   0.3 m/s^2, the wheels creeping at 2 cm/s. Once the carried speed interval reaches 0
   the locked axles (reading ~0) must not be re-adopted as if the train had stopped: the
   distance interval must contain the truth in every cycle until the real stop. */
static void test_scmt_locked_axles_reading_zero_are_not_taken_for_rest_while_sliding(void **s)
{
    scen_t sc = {0.0, 0.8, 25.0, 5.0, 0.3, 0.0, LOCK_BOTH_CREEP, 1, .contained_all = 0};
    (void)s;
    run(&sc, 130.0); /* 25 m/s at 0.3 m/s^2: 83 s of braking, v_min reaches 0 after ~40 s */
    assert_true(sc.modes_seen & ODO_MODE_DEAD_RECKONING);
    assert_true(sc.contained_all);
}

/* Requirement: locked wheels on a train sliding down a gradient are not rest. On 36.8 permille
   (the offset calibrated on the same gradient while the axles adhered) both axles lock at
   2 m/s and the train slides on at that speed, the sliding friction balancing the gradient:
   still wheels and a quiet accelerometer. Before the fix SCMT took that as rest after
   ODO_CFG_STILL_STEPS, and its speed interval [-0.15, 0.15] m/s missed the truth for the
   rest of the slide (falsify run r000041 of seed 15, sliding back at 1.7-2.5 m/s). */
static void test_scmt_locked_wheels_sliding_down_a_gradient_are_not_rest(void **s)
{
    scen_t sc = {0.0, 0.8, 2.0, 20.0, 0.0, 0.0368, LOCK_BOTH, 1, .contained_all = 0};
    (void)s;
    run(&sc, 60.0);
    assert_true(sc.modes_seen & ODO_MODE_DEAD_RECKONING);
    assert_true(sc.speed_contained_strict);
    assert_true(sc.contained_all);
}

/* Power-up at 55.5 m/s (200 km/h): the first report knows no speed. Its speed interval must
   contain the true speed, it carries ODO_MODE_NO_MOTION_DATA, and no later report does; the
   unknown initial speed must not look like a wheel acceleration (no slip, no dead reckoning). */
/* Requirement (issue #15): under a brake a wheel can only under-read, so an axle taken back in
   a braking that SCMT dead-reckoned through does not lower the speed edge in the direction of
   travel (scmt_brake_hold). Regression (falsify r000055 of seed 15 on 0850df0, and the runaway
   counterexample): both axles sliding together at a steady ratio pass the acceleration checks,
   were taken back, and the interval closed on them 15 % under the train. */
static void test_scmt_an_axle_taken_back_in_a_braking_does_not_lower_the_upper_speed_edge(void **s)
{
    scen_t sc = {0.0, 0.8, 25.0, 10.0, 0.8, 0.0, WSP_BOTH_STEADY, 1, .contained_all = 0};
    (void)s;
    run(&sc, 75.0);
    assert_true(sc.modes_seen & ODO_MODE_DEAD_RECKONING);
    assert_true(sc.speed_contained_strict);
    assert_true(sc.contained_all);
}

static void test_scmt_powerup_while_moving_reports_no_motion_data_and_honest_interval(void **s)
{
    scen_t sc = {55.5, 0.0, 55.5, 5.0, 0.8, 0.0, SLIP_NONE, 1, .contained_all = 0};
    (void)s;
    run(&sc, 3.0);
    assert_true(sc.first_mode & ODO_MODE_NO_MOTION_DATA);
    assert_true(sc.first_v_min <= 55.5f && sc.first_v_max >= 55.5f);
    assert_false(sc.modes_after_first & ODO_MODE_NO_MOTION_DATA);
    assert_false(sc.modes_seen & (ODO_MODE_SLIP | ODO_MODE_DEAD_RECKONING));
    assert_true(sc.contained_all);
    assert_true(sc.speed_contained_all);
}

/* At rest no edge arrives: the wheel has moved less than one edge length since its newest
   edge, which the report's +-L already covers; the over/under-reading amounts must not grow
   by more than one edge (of the largest wheel the diameter tolerance admits).
   10 s at rest from power-up, with the IMU reading rest. */
static void test_scmt_standstill_without_edges_interval_stays_within_initial_plus_one_edge(void **s)
{
    odo_params_t p;
    odo_output_t o;
    int64_t hw0[ODO_ALGO_COUNT] = {0, 0};
    uint8_t c = 0U;
    (void)s;
    fake_reset();
    fake_default_params(&p, 1U);
    fake.timer_us = 1000U;
    assert_int_equal(odo_init(&st, &p), ODO_OK);
    for (int k = 1; k <= 1000; k++)
    {
        fake_imu_accel(c++, 0.0f, fake.timer_us + 5000U);
        fake_imu_accel(c++, 0.0f, fake.timer_us + 10000U);
        fake.timer_us += 10000U;
        fake.tx_len = 0;
        (void)odo_step(&st, &o);
        for (int a = 0; a < (int)ODO_ALGO_COUNT; a++)
        {
            const odo_report_t *r = &o.report[a];
            const int64_t hw = (r->d_max_um - r->d_min_um) / 2;
            assert_true(r->d_min_um <= 0 && r->d_max_um >= 0);
            if (k == 1)
            {
                hw0[a] = hw;
            }
            else
            {
                /* one edge of the largest wheel the diameter tolerance admits */
                const int64_t edge = (int64_t)(L_TRUE * (1.0 + (double)p.wheel_diameter_tolerance) * 1e6) + 1;
                if (!(hw <= hw0[a] + edge)) print_error("algo %d cycle %d: half-width %lld um, initial %lld um\n", a, k, (long long)hw, (long long)hw0[a]);
                assert_true(hw <= hw0[a] + edge);
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scmt_interval_contains_true_distance_in_nominal_run),
        cmocka_unit_test(test_scmt_speed_interval_holds_while_accelerating_from_rest),
        cmocka_unit_test(test_scmt_selects_faster_axle_in_braking),
        cmocka_unit_test(test_scmt_interval_contains_true_distance_when_axle_slides),
        cmocka_unit_test(test_scmt_selects_slower_axle_in_traction),
        cmocka_unit_test(test_scmt_dead_reckons_on_accelerometer_when_both_axles_lock),
        cmocka_unit_test(test_scmt_dead_reckoning_contains_truth_after_anti_slip_sawtooth_on_both_axles),
        cmocka_unit_test(test_scmt_interval_contains_truth_when_both_lock_without_imu),
        cmocka_unit_test(test_scmt_no_imu_dead_reckoning_contains_truth_after_axles_slid_before_locking),
        cmocka_unit_test(test_scmt_dead_reckoning_after_a_backward_noise_burst_keeps_the_direction),
        cmocka_unit_test(test_scmt_locked_axles_reading_zero_are_not_taken_for_rest_while_sliding),
        cmocka_unit_test(test_scmt_locked_wheels_sliding_down_a_gradient_are_not_rest),
        cmocka_unit_test(test_scmt_an_axle_taken_back_in_a_braking_does_not_lower_the_upper_speed_edge),
        cmocka_unit_test(test_scmt_powerup_while_moving_reports_no_motion_data_and_honest_interval),
        cmocka_unit_test(test_scmt_standstill_without_edges_interval_stays_within_initial_plus_one_edge),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
