# Fault scenario (issue #6, 'Done when'): nominal with 20 % of all CAN frames corrupted (one bit inverted: the E2E CRC fails) from 1 s.
# Both algorithms; required: interval containment 1.0 and the matching status flags
# (tests/e2e/test_firmware_faults.py).
name: nominal-can-crc
seed: 1
max_duration_s: 600
vehicle: {preset: hs-bobo}
train:
  trailing_mass_kg: 300000
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
  trailing_brake_decel_mps2: 0.9
track:
  length_m: 9000
  gradient:
  - {from_m: 0, permille: 0}
  adhesion:
  - {from_m: 0, mu: 0.3}
driver:
  initial_speed_kmh: 0
  phases:
  - mode: traction
    effort: 1.0
    until: {speed_kmh: 160}
  - mode: cruise
    until: {distance_m: 6000}
  - mode: brake
    demand: 0.8
    until: {standstill: true}
  - mode: hold
    until: {duration_s: 5}
sensors:
  tachometers:
  - {wheelset: 0, pulses_per_rev: 200}
  - {wheelset: 3, pulses_per_rev: 200}
  imu: {rate_hz: 200}
  can:
    bitrate_bps: 500000
    faults:
    - {kind: corrupt, probability: 0.2, from_s: 1.0}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
  wheel_diameter_tolerance: 0.01
  timer_start_us: 0
