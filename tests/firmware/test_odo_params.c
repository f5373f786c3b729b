/* Requirements: the parameter block's integrity word and range checks (odo.h). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <math.h>
#include <cmocka.h>
#include "odo/odo.h"
#include "fake_hal.h"

static void reseal(odo_params_t *p) { p->crc32 = odo_params_crc32(p); }

static void test_params_crc32_matches_ieee_crc_of_little_endian_fields(void **s)
{
    odo_params_t p;
    (void)s;
    fake_default_params(&p, 1U);
    /* zlib.crc32 of the little-endian serialisation, computed outside the firmware:
       struct.pack('<II', 10000, 2) + struct.pack('<fIf', 0.92, 200, 0.0) * 2 + struct.pack('<fI', 0.01, 1) */
    assert_int_equal(odo_params_crc32(&p), 0x99150db8U);
}

static void test_params_valid_block_accepted(void **s)
{
    odo_params_t p;
    (void)s;
    fake_default_params(&p, 1U);
    assert_int_equal(odo_params_check(&p), ODO_OK);
}

static void test_params_crc_mismatch_rejected(void **s)
{
    odo_params_t p;
    (void)s;
    fake_default_params(&p, 1U);
    p.tacho[1].wheel_diameter_m = 0.93f; /* changed without resealing */
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_CRC);
}

static void test_params_nan_diameter_rejected(void **s)
{
    odo_params_t p;
    (void)s;
    fake_default_params(&p, 1U);
    p.tacho[0].wheel_diameter_m = NAN;
    reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
}

static void test_params_flank_error_is_a_fraction_of_the_edge_spacing_in_0_to_0_5(void **s)
{
    odo_params_t p;
    (void)s;
    fake_default_params(&p, 1U);
    p.tacho[1].flank_error = 0.5f; /* an edge half-way to its neighbour: still an edge */
    reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_OK);
    p.tacho[1].flank_error = 0.51f;
    reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
    p.tacho[1].flank_error = -0.01f;
    reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
    p.tacho[1].flank_error = NAN;
    reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
}

static void test_params_infinite_tolerance_rejected(void **s)
{
    odo_params_t p;
    (void)s;
    fake_default_params(&p, 1U);
    p.wheel_diameter_tolerance = INFINITY;
    reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
    p.wheel_diameter_tolerance = -INFINITY;
    reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
}

static void test_params_out_of_range_fields_rejected(void **s)
{
    odo_params_t p;
    (void)s;
    fake_default_params(&p, 1U); p.cycle_us = 999U; reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
    fake_default_params(&p, 1U); p.tacho_count = 1U; reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
    fake_default_params(&p, 1U); p.tacho[1].pulses_per_rev = 0U; reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
    fake_default_params(&p, 1U); p.tacho[0].wheel_diameter_m = 1.6f; reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
    fake_default_params(&p, 1U); p.imu.present = 2U; reseal(&p);
    assert_int_equal(odo_params_check(&p), ODO_E_PARAM_RANGE);
}

static void test_params_null_rejected(void **s)
{
    (void)s;
    assert_int_equal(odo_params_check(NULL), ODO_E_NULL);
    assert_int_equal(odo_params_crc32(NULL), 0U);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_params_crc32_matches_ieee_crc_of_little_endian_fields),
        cmocka_unit_test(test_params_valid_block_accepted),
        cmocka_unit_test(test_params_crc_mismatch_rejected),
        cmocka_unit_test(test_params_nan_diameter_rejected),
        cmocka_unit_test(test_params_flank_error_is_a_fraction_of_the_edge_spacing_in_0_to_0_5),
        cmocka_unit_test(test_params_infinite_tolerance_rejected),
        cmocka_unit_test(test_params_out_of_range_fields_rejected),
        cmocka_unit_test(test_params_null_rejected),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
