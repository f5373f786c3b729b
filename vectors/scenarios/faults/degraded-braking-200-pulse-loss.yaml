# Fault scenario (issue #6, 'Done when'): degraded-braking-200 with tachometer 1 loses 5 % of its pulses from 2 s.
# Both algorithms; required: interval containment 1.0 and the matching status flags
# (tests/e2e/test_firmware_faults.py).
name: degraded-braking-200-pulse-loss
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
  faults:
  - {sensor: tacho1, kind: missing_pulses, probability: 0.05, from_s: 2.0}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
