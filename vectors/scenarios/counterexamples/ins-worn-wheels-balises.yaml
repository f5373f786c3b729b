# Counterexample of issue #15 (INS/GIT, found by hand before `odosil falsify`): wheels worn to
# 0.85 m against a configured 0.92 m (-7.6 %, inside the tolerance of 10 %), balise groups every
# 2.5 km, 300 km/h. The first wheel measurement set the speed as known (its scale's
# uncertainty left out): the interval missed the truth from the first kilometre, and every
# balise was refused by the innovation gate. Fixed in firmware/src/ins.c (first measurement
# correlated with the scales; the scale bound added to the interval; a balise outside the
# interval flagged and recovered from).
name: ins-worn-wheels-balises
seed: 8
max_duration_s: 120
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets: {0: {wheel_diameter_m: 0.85}, 3: {wheel_diameter_m: 0.85}}
track:
  length_m: 12000
  balises:
    - {position_m: 2500, group_id: 1, accuracy_m: 1.0}
    - {position_m: 5000, group_id: 2, accuracy_m: 1.0}
    - {position_m: 7500, group_id: 3, accuracy_m: 1.0}
driver:
  initial_speed_kmh: 300
  phases:
    - {mode: cruise, until: {distance_m: 9000}}
sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 200}
    - {wheelset: 3, pulses_per_rev: 200}
  imu: {rate_hz: 200}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.92
  wheel_diameter_tolerance: 0.1
