# Golden vector: a train stops and starts the other way (issue #15, item 1). The power car
# alone, from rest at track position 500 m: traction forward (towards A) at 50 % for 3 s
# (about 9 km/h), a full-service stop, the direction handle flips at rest (reversal, 1 s
# held), traction in reverse (towards B) at 50 % for 3 s (the brake releases first), coast
# 1 s. Longitudinal model, both algorithms, IMU at 100 Hz; about 11 s.
name: reversal
seed: 115
max_duration_s: 60
vehicle: {preset: hs-bobo}
track: {length_m: 2000}
driver:
  initial_speed_kmh: 0
  initial_position_m: 500
  phases:
    - {mode: traction, effort: 0.5, until: {duration_s: 3}}
    - {mode: brake, demand: 1.0, until: {standstill: true}}
    - {mode: reversal, until: {duration_s: 1}}
    - {mode: traction, effort: 0.5, until: {duration_s: 3}}
    - {mode: coast, until: {duration_s: 1}}
sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 100}
    - {wheelset: 3, pulses_per_rev: 100}
  imu: {rate_hz: 100}
firmware:
  algorithms: [scmt, ins_git]
