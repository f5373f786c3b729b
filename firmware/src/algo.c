/* algo.c - pieces shared by the estimators (see algo.h). */
#include <stddef.h>
#include "algo.h"
#include "odo_config.h"

odo_status_t algo_check_step(bool ptrs_ok, const odo_params_t *p, uint32_t dt_us)
{
    odo_status_t rc = ODO_OK;
    if ((!ptrs_ok) || (p == NULL))
    {
        rc = ODO_E_NULL;
    }
    else if ((dt_us == 0U) || (p->tacho_count != ODO_TACHO_MAX))
    {
        rc = ODO_E_PARAM_RANGE;
    }
    else
    {
        /* accepted */
    }
    return rc;
}

void algo_scan_axles(const git_meas_t axle[ODO_TACHO_MAX], uint32_t st[ODO_TACHO_MAX], bool *all_still, float *len_m,
                     float *slack_m)
{
    uint32_t i;
    *all_still = true;
    *len_m = 0.0f;
    *slack_m = 0.0f;
    for (i = 0U; i < ODO_TACHO_MAX; i++)
    {
        st[i] = axle[i].status;
        if ((axle[i].status & ODO_SS_TACHO_STANDSTILL) == 0U)
        {
            *all_still = false;
        }
        *len_m = (axle[i].edge_length_m > *len_m) ? axle[i].edge_length_m : *len_m;
        *slack_m = (axle[i].gap_m > *slack_m) ? axle[i].gap_m : *slack_m;
    }
}

uint32_t algo_axle_modes(const uint32_t st[ODO_TACHO_MAX])
{
    uint32_t mode = 0U;
    uint32_t i;
    for (i = 0U; i < ODO_TACHO_MAX; i++)
    {
        if ((st[i] & ODO_SS_TACHO_SLIP) != 0U)
        {
            mode |= ODO_MODE_SLIP;
        }
        if ((st[i] & ODO_SS_TACHO_SLIDE) != 0U)
        {
            mode |= ODO_MODE_SLIDE;
        }
        if ((st[i] & (ODO_SS_TACHO_CH_A_FAULT | ODO_SS_TACHO_CH_B_FAULT | ODO_SS_TACHO_HAL_FAULT)) != 0U)
        {
            mode |= ODO_MODE_DEGRADED;
        }
    }
    return mode;
}

void algo_powerup_bounds(const git_meas_t axle[ODO_TACHO_MAX], float tol, float *lo, float *hi, bool *grow)
{
    uint32_t i;
    bool any = false;
    *lo = -ODO_CFG_V_MAX_MPS;
    *hi = ODO_CFG_V_MAX_MPS;
    *grow = true;
    for (i = 0U; i < ODO_TACHO_MAX; i++)
    {
        if ((axle[i].status & ODO_SS_TACHO_HAL_FAULT) == 0U)
        {
            const float a_lo = axle[i].v_lo_mps - (algo_absf(axle[i].v_lo_mps) * tol);
            const float a_hi = axle[i].v_hi_mps + (algo_absf(axle[i].v_hi_mps) * tol);
            if (!any)
            {
                *lo = a_lo;
                *hi = a_hi;
                *grow = false;
                any = true;
            }
            else
            {
                *lo = (a_lo < *lo) ? a_lo : *lo;
                *hi = (a_hi > *hi) ? a_hi : *hi;
            }
            *grow = *grow || axle[i].fresh;
        }
    }
    *lo = (*lo > -ODO_CFG_V_MAX_MPS) ? *lo : -ODO_CFG_V_MAX_MPS;
    *hi = (*hi < ODO_CFG_V_MAX_MPS) ? *hi : ODO_CFG_V_MAX_MPS;
}

void algo_powerup_step(const git_meas_t axle[ODO_TACHO_MAX], float tol, float dt, algo_powerup_step_t *ps)
{
    const git_meas_t *m0 = &axle[0];
    const git_meas_t *m1 = &axle[1];
    const int64_t a0 = (m0->d_step_um < 0) ? -m0->d_step_um : m0->d_step_um;
    const int64_t a1 = (m1->d_step_um < 0) ? -m1->d_step_um : m1->d_step_um;
    const int64_t dd = (a0 >= a1) ? m0->d_step_um : m1->d_step_um;
    const float dd_m = (float)dd * 1.0e-6f;
    bool grow;
    algo_powerup_bounds(axle, tol, &ps->lo_mps, &ps->hi_mps, &grow);
    ps->d_um = dd;
    ps->tol_um = algo_ceil_um(algo_absf(dd_m) * tol);
    ps->over_um = 0;
    ps->under_um = 0;
    if (grow)
    {
        ps->over_um = algo_ceil_um(dd_m - (ps->lo_mps * dt));
        ps->under_um = algo_ceil_um((ps->hi_mps * dt) - dd_m);
    }
}

uint8_t algo_direction(float v_mps, uint8_t at_rest)
{
    uint8_t d = at_rest;
    if (v_mps > 0.0f)
    {
        d = (uint8_t)ODO_DIR_TOWARDS_A;
    }
    else if (v_mps < 0.0f)
    {
        d = (uint8_t)ODO_DIR_TOWARDS_B;
    }
    else
    {
        /* at rest */
    }
    return d;
}

/* x brought into [1, 4) by even powers of two (each step halves the exponent range that is
   left), its root's scale r by their square roots: exact in float. */
static float algo_sqrt_scale(float x, float *r)
{
    float m = x;
    float s = 1.0f;
    uint32_t i;
    static const float big[6] = {1.8446744e19f, 4294967296.0f, 65536.0f, 256.0f, 16.0f, 4.0f};
    static const float root[6] = {4294967296.0f, 65536.0f, 256.0f, 16.0f, 4.0f, 2.0f};
    if (m < (1.0f / 1.8446744e19f))
    {
        m *= 1.8446744e19f; /* 2^64: the subnormal range needs it twice */
        s *= (1.0f / 4294967296.0f);
    }
    for (i = 0U; i < 6U; i++)
    {
        if (m >= big[i])
        {
            m *= (1.0f / big[i]);
            s *= root[i];
        }
        if (m < (1.0f / big[i]))
        {
            m *= big[i];
            s *= (1.0f / root[i]);
        }
    }
    if (m < 1.0f)
    {
        m *= 4.0f;
        s *= 0.5f;
    }
    *r = s;
    return m;
}

float algo_sqrt_upper(float x)
{
    float y = 0.0f;
    if (x > 0.0f)
    {
        if (x < 1.0e38f)
        {
            float r;
            const float m = algo_sqrt_scale(x, &r);
            uint32_t i;
            y = (m + 2.0f) * (1.0f / 3.0f);
            for (i = 0U; i < 3U; i++)
            {
                y = 0.5f * (y + (m / y));
            }
            y = (y * r) * 1.001f;
        }
        else
        {
            y = x;
        }
    }
    return y;
}
