# Fault scenario (issue #6, 'Done when'): degraded-braking-200 with 20 % of all CAN frames corrupted (one bit inverted: the E2E CRC fails) from 1 s.
# Both algorithms; required: interval containment 1.0 and the matching status flags
# (tests/e2e/test_firmware_faults.py).
name: degraded-braking-200-can-crc
seed: 2
max_duration_s: 300
vehicle: {preset: hs-bobo}
track:
  length_m: 5000
  adhesion:
  - {from_m: 0, mu: 0.05}
driver:
  initial_speed_kmh: 200
  phases:
  - mode: coast
    until: {duration_s: 3}
  - mode: brake
    demand: 0.8
    until: {standstill: true}
  - mode: hold
    until: {duration_s: 3}
sensors:
  tachometers:
  - {wheelset: 0, pulses_per_rev: 200}
  - {wheelset: 3, pulses_per_rev: 200}
  can:
    bitrate_bps: 500000
    faults:
    - {kind: corrupt, probability: 0.2, from_s: 1.0}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
