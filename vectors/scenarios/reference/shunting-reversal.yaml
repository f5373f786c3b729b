# Reference case: push-pull / shunting with reversals (issue #15, item 1) on the full 3D
# plant. From rest at track position 1000 m on a level straight: forward (towards A) to
# 30 km/h, cruise to 1300 m, stop; reversal (the direction handle flips at rest, brake held
# 5 s); back (towards B) to 30 km/h, cruise to 800 m, and a reversal phase while still
# moving (the handle's interlock brakes to rest at full service first), held 5 s; forward
# again to 20 km/h, stop, hold. About 150 s simulated; both algorithms, default IMU, radar.
name: ref-shunting-reversal
seed: 15
max_duration_s: 300

vehicle:
  preset: hs-bobo
  model: full3d

track:
  length_m: 2500
  horizontal:
    - {kind: straight, length_m: 2500}
  adhesion:
    - {from_m: 0, mu: 0.3}

driver:
  initial_speed_kmh: 0
  initial_position_m: 1000
  phases:
    - {mode: traction, effort: 1.0, until: {speed_kmh: 30}}
    - {mode: cruise, until: {distance_m: 1300}}
    - {mode: brake, demand: 0.8, until: {standstill: true}}
    - {mode: reversal, until: {duration_s: 5}}
    - {mode: traction, effort: 1.0, until: {speed_kmh: 30}}
    - {mode: cruise, until: {distance_m: 800}}
    - {mode: reversal, until: {duration_s: 5}}
    - {mode: traction, effort: 0.8, until: {speed_kmh: 20}}
    - {mode: brake, demand: 0.8, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 3}}

sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 200}
    - {wheelset: 3, pulses_per_rev: 200}
  radar: {}

firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
