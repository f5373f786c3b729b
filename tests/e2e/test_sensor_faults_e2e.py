"""Sensor faults end to end: a dead tachometer and a 2 s IMU outage injected from the
scenario into a short braking run set the firmware's status bits (odo.h ODO_SS_*) in
trace.npz, and the SCMT interval still contains the true distance.

The tachometer dies at two instants a few pulses apart (2.000 s, where its falling edge
lands on a tick, and 2.003 s): the requirement holds whatever the wheel's angle when the
sensor dies. (A firmware of this round's working tree failed it for some death phases,
NOT_CREDIBLE cleared again after 0.1 s for ~500 cycles, found 2026-12-13 by death
instants 2.0, 2.003, 2.5 and 3.0117 s; the firmware at 06:57 UTC passes all four.)"""

from __future__ import annotations

import numpy as np
import pytest

SS_TACHO0_NOT_CREDIBLE = 0x04       # ODO_SS_TACHO_NOT_CREDIBLE << ODO_SS_TACHO_SHIFT(0)
SS_AXLES_DISAGREE = 0x00010000
SS_IMU_TIMEOUT = 0x00040000
SS_GYRO_TIMEOUT = 0x02000000

SCENARIO = """
name: dead-tacho-imu-outage
vehicle: {preset: hs-bobo}
track: {length_m: 3000}
driver:
  initial_speed_kmh: 100
  phases:
    - {mode: brake, demand: 0.6, until: {standstill: true}}
sensors:
  tachometers: [{wheelset: 0, pulses_per_rev: 200}, {wheelset: 3, pulses_per_rev: 200}]
  faults:
    - {sensor: tacho0, kind: dead, from_s: DEATH_S}
    - {sensor: imu, kind: outage, from_s: 5.0, until_s: 7.0}
"""


@pytest.mark.parametrize("death_s", [2.0, 2.003])
def test_dead_tachometer_and_imu_outage_set_status_bits_and_interval_holds(built, tmp_path,
                                                                           death_s):
    from odosil.cli import main
    sc = tmp_path / "faults.yaml"
    sc.write_text(SCENARIO.replace("DEATH_S", repr(death_s)))
    out = tmp_path / "out"
    assert main(["run", str(sc), "--out", str(out)]) in (0, 1)  # scored: may fail the envelope
    tr = np.load(out / "trace.npz")
    t, ss = tr["t_s"], tr["scmt.sensor_status"].astype(np.int64)
    before = ss[(t > 0.1) & (t < 1.9)]  # after the power-up cycle
    assert not np.any(before & (SS_TACHO0_NOT_CREDIBLE | SS_IMU_TIMEOUT | SS_GYRO_TIMEOUT))
    dead = ss[t > 2.5]
    assert np.all(dead & SS_TACHO0_NOT_CREDIBLE), "tachometer 0 not taken out after it died"
    outage = ss[(t > 5.3) & (t < 7.0)]
    assert np.all(outage & SS_IMU_TIMEOUT) and np.all(outage & SS_GYRO_TIMEOUT)
    after = ss[t > 7.5]
    assert not np.any(after & SS_IMU_TIMEOUT), "IMU timeout not cleared after the outage"
    s, lo, hi = tr["s_true_m"], tr["scmt.d_min_m"], tr["scmt.d_max_m"]
    assert np.all((lo <= s) & (s <= hi)), "interval excludes the truth"
