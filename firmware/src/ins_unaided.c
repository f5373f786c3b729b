/* ins_unaided.c - the INS/GIT report in steps without an accelerometer: the kinematic bound
 * and SCMT's interval joined to the filter's (the INS interval policy of odo_step, out of the
 * scheduler: issue #18). */
#include "ins_unaided.h"
#include "algo.h"
#include "odo_config.h"

/* The INS interval in steps without accelerometer. Nothing in the filter then detects a slide
   or slip that develops within the adhesion bound (both axles alike, or tracked cycle by
   cycle), so its own interval is no claim; nor is it after a radar correction of that state
   (fault campaign, imu-outage-severe mu 0.08: true speed 0.3 m/s outside the radar-corrected
   interval). Two bounds are: the kinematic one K, carried from the interval of the last step
   with an accelerometer, with every acceleration within
   +-ODO_CFG_ADHESION_ACCEL_MPS2, and, for the distance, SCMT's interval S (its dead reckoning
   without an accelerometer takes the same bound) joined with the INS's own I. The distance
   reported is K n (S u I) (should the two ever exclude each other, their union), the speed K;
   both widened to hold the estimate. Before any aided step (no IMU fitted) only S u I. */
void ins_unaided_bound(odo_state_t *st, bool accel_ok, const odo_report_t *b, odo_report_t *rep,
                       uint32_t dt_us)
{
    if (accel_ok)
    {
        st->internal.kin_valid = true;
        st->internal.kin_dmin_um = rep->d_min_um;
        st->internal.kin_dmax_um = rep->d_max_um;
        st->internal.kin_vmin = rep->v_min_mps;
        st->internal.kin_vmax = rep->v_max_mps;
    }
    else
    {
        const float dt = (float)dt_us * 1.0e-6f;
        int64_t lo = algo_min64(b->d_min_um, rep->d_min_um);
        int64_t hi = algo_max64(b->d_max_um, rep->d_max_um);
        float vlo = algo_minf(b->v_min_mps, rep->v_min_mps);
        float vhi = algo_maxf(b->v_max_mps, rep->v_max_mps);
        if (st->internal.kin_valid)
        {
            st->internal.kin_vmin -= ODO_CFG_ADHESION_ACCEL_MPS2 * dt;
            st->internal.kin_vmax += ODO_CFG_ADHESION_ACCEL_MPS2 * dt;
            /* the end-of-step speed bounds are the extremes over the step; rounded outwards */
            const float lo_um = (st->internal.kin_vmin * dt) * 1.0e6f;
            const float hi_um = (st->internal.kin_vmax * dt) * 1.0e6f;
            if (lo_um >= 0.0f)
            {
                st->internal.kin_dmin_um += (int64_t)lo_um;
            }
            else
            {
                st->internal.kin_dmin_um -= algo_ceil_um(-st->internal.kin_vmin * dt);
            }
            if (hi_um >= 0.0f)
            {
                st->internal.kin_dmax_um += algo_ceil_um(st->internal.kin_vmax * dt);
            }
            else
            {
                st->internal.kin_dmax_um -= (int64_t)(-hi_um);
            }
            if ((st->internal.kin_dmin_um <= hi) && (st->internal.kin_dmax_um >= lo))
            {
                lo = algo_max64(lo, st->internal.kin_dmin_um);
                hi = algo_min64(hi, st->internal.kin_dmax_um);
            }
            else
            {
                lo = algo_min64(lo, st->internal.kin_dmin_um);
                hi = algo_max64(hi, st->internal.kin_dmax_um);
            }
            /* the speed: K alone. SCMT's speed interval is no bound here: without an
               accelerometer it follows a joint slide that builds within the adhesion bound too
               (fault campaign, can-lost-severe mu 0.08: 0.927 speed containment) */
            vlo = st->internal.kin_vmin;
            vhi = st->internal.kin_vmax;
        }
        rep->d_min_um = algo_min64(lo, rep->d_est_um);
        rep->d_max_um = algo_max64(hi, rep->d_est_um);
        rep->v_min_mps = algo_minf(vlo, rep->v_est_mps);
        rep->v_max_mps = algo_maxf(vhi, rep->v_est_mps);
    }
}
