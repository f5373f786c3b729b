# Golden vector: shunting at walking pace with several reversals (issue #15, item 1). From
# rest at track position 300 m: forward, back, forward, back, legs of traction at
# 50 % effort (1.5 s, then 2.5 s: the brake releases first; up to about 5 km/h); each reversal phase starts while the train still moves, so
# the handle's interlock brakes it to rest first (full service), then the handle flips and
# the brake is held 0.5 s. Longitudinal model, both algorithms, IMU at 100 Hz.
name: shunting
seed: 116
max_duration_s: 60
vehicle: {preset: hs-bobo}
track: {length_m: 1000}
driver:
  initial_speed_kmh: 0
  initial_position_m: 300
  phases:
    - {mode: traction, effort: 0.5, until: {duration_s: 1.5}}
    - {mode: reversal, until: {duration_s: 0.5}}
    - {mode: traction, effort: 0.5, until: {duration_s: 2.5}}
    - {mode: reversal, until: {duration_s: 0.5}}
    - {mode: traction, effort: 0.5, until: {duration_s: 2.5}}
    - {mode: reversal, until: {duration_s: 0.5}}
    - {mode: traction, effort: 0.5, until: {duration_s: 2.5}}
    - {mode: brake, demand: 1.0, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 0.5}}
sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 100}
    - {wheelset: 3, pulses_per_rev: 100}
  imu: {rate_hz: 100}
firmware:
  algorithms: [scmt, ins_git]
