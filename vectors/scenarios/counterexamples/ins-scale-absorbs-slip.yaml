# Counterexample of issue #15 (INS/GIT, found by hand before `odosil falsify`): full traction
# on low adhesion for minutes, the anti-slip working the whole time. The filter explained the
# creeping wheels by a wheel-scale error (k0 -10 % against a 1 % tolerance); its speed drifted
# 9 % low inside a narrow interval and the distance interval missed the truth from 110 s on
# (containment 0.41). Fixed in firmware/src/ins.c: the scales are consider states of the wheel
# updates, clamped to the tolerance, and bound the interval by construction.
name: ins-scale-absorbs-slip
seed: 7
max_duration_s: 200
vehicle: {preset: hs-bobo}
train:
  trailing_mass_kg: 300000
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 5000
  adhesion:
    - {from_m: 0, mu: 0.06}
driver:
  initial_speed_kmh: 0
  phases:
    - {mode: traction, effort: 1.0, until: {duration_s: 150}}
sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 200}
    - {wheelset: 3, pulses_per_rev: 200}
  imu: {rate_hz: 200}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
