/* algo.h - pieces shared by the estimators (scmt_, ins_) and the tachometer module (git_):
 * argument checks, min/max/abs, the per-step scan of the axle measurements, direction of motion, rounding
 * of distances, the square-root bound. Internal to the core. */
#ifndef ODO_ALGO_H
#define ODO_ALGO_H

#include <stdbool.h>
#include <stdint.h>
#include "odo/odo.h"

/** |x| (NaN stays NaN). Cannot fail. Inline: it is on every estimator's hot path. */
static inline float algo_absf(float x)
{
    return (x < 0.0f) ? -x : x;
}

/** The smaller and the larger of a and b (b where they do not compare: a NaN). Cannot fail.
    One copy for the whole core (issue #18: each module had its own). */
static inline float algo_minf(float a, float b)
{
    return (a < b) ? a : b;
}

static inline float algo_maxf(float a, float b)
{
    return (a > b) ? a : b;
}

static inline int64_t algo_min64(int64_t a, int64_t b)
{
    return (a < b) ? a : b;
}

static inline int64_t algo_max64(int64_t a, int64_t b)
{
    return (a > b) ? a : b;
}

/** A positive distance [m] rounded up to whole micrometres (plus one against truncation); 0 for
    d_m <= 0 or NaN. Cannot fail. */
static inline int64_t algo_ceil_um(float d_m)
{
    const float um = d_m * 1.0e6f;
    int64_t r = 0;
    if (um > 0.0f)
    {
        r = (int64_t)um + 1;
    }
    return r;
}

/** An upper bound of sqrt(x), at most 0.1 % above it, for 0 < x < 1e38 (x itself beyond, which
    is >= its root); 0 for x <= 0 or NaN. No libm in the core: x is brought into [1, 4) by exact
    powers of 4 (its root by the same powers of 2), where three Newton steps from the chord
    (m + 2)/3 (at most 6 % low: 1.7e-3, 1.4e-6, 1e-12) leave less than a float's rounding (each
    step lands at or above the root); the result is then raised by 0.1 % so that rounding never
    leaves it below. Cannot fail. */
float algo_sqrt_upper(float x);

/** A length len_m [m] of the nominal wheel's edges (one edge, or an edge and its flank errors)
    on the largest wheel the parameter block's diameter tolerance admits. Cannot fail. */
static inline float algo_largest_edge_m(float len_m, const odo_params_t *p)
{
    return len_m * (1.0f + p->wheel_diameter_tolerance);
}

/** The common checks of an estimator step: ODO_E_NULL when !ptrs_ok, ODO_E_PARAM_RANGE for a zero
    step or a tachometer count other than ODO_TACHO_MAX, otherwise ODO_OK. */
odo_status_t algo_check_step(bool ptrs_ok, const odo_params_t *p, uint32_t dt_us);

/** Copy each axle's status bits to st[], and tell whether every axle is at standstill, the
    longest edge length [m] and the largest edge slack [m] (an edge and the flank errors at its
    two ends, L + 2 flank_m). Cannot fail (pointers are the caller's locals). */
void algo_scan_axles(const git_meas_t axle[ODO_TACHO_MAX], uint32_t st[ODO_TACHO_MAX], bool *all_still, float *len_m,
                     float *slack_m);

/** Mode bits the axles' status bits imply: ODO_MODE_SLIP, ODO_MODE_SLIDE, and ODO_MODE_DEGRADED for
    a channel or capture fault. Cannot fail. */
uint32_t algo_axle_modes(const uint32_t st[ODO_TACHO_MAX]);

/** Speed bounds [m/s] of a step before any speed measurement, from the axles whose registers
    were read and accepted (status without ODO_SS_TACHO_HAL_FAULT): the union of their intervals,
    each widened by the relative wheel-diameter tolerance `tol` (the tachometer bounds rest on
    the nominal edge length), at most ODO_CFG_V_MAX_MPS; and *grow when one of them saw an edge.
    With no such axle the step's motion is unknown: [-ODO_CFG_V_MAX_MPS, +ODO_CFG_V_MAX_MPS] and
    *grow (the distance allowance must take the bound over the step). Cannot fail (pointers are
    the caller's locals). */
void algo_powerup_bounds(const git_meas_t axle[ODO_TACHO_MAX], float tol, float *lo, float *hi, bool *grow);

/** One step before any speed measurement, as both estimators count it: the distance of the axle
    that moved most (d_um, counted on the nominal wheel), its share of the diameter tolerance
    (tol_um), and where algo_powerup_bounds says the interval grows, what the speed bounds allow
    beyond the counted distance either way over the step (over_um: less motion, lo * dt;
    under_um: more, hi * dt; both 0 otherwise). lo, hi: algo_powerup_bounds'. Cannot fail. */
typedef struct
{
    int64_t d_um;
    int64_t tol_um;
    int64_t over_um;
    int64_t under_um;
    float lo_mps;
    float hi_mps;
} algo_powerup_step_t;
void algo_powerup_step(const git_meas_t axle[ODO_TACHO_MAX], float tol, float dt, algo_powerup_step_t *ps);

/** Direction of motion of a signed speed (odo_direction_t); `at_rest` when v is 0. */
uint8_t algo_direction(float v_mps, uint8_t at_rest);

#endif
