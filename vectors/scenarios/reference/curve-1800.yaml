# Reference case 3 (plant.md): a left curve of 1800 m radius with 150 mm cant and 250 m
# clothoid transitions, run at 200 km/h on the full 3D model. Non-compensated lateral
# acceleration of a rigid vehicle in the curve: a_nc = V^2/R - g h/s
# = 55.556^2/1800 - 9.80665 * 0.150/1.5 = 0.734 m/s^2; the carbody rolls outward on its
# suspension, so the accelerometer reads more (tests/harness/test_scenario_track_curve_e2e.py, tests/e2e/test_sensor_imu_curve.py).
name: ref-curve-1800
seed: 3
max_duration_s: 120

vehicle:
  preset: hs-bobo
  model: full3d

track:
  length_m: 3200
  horizontal:
    - {kind: straight, length_m: 500}
    - {kind: clothoid, length_m: 250, radius_m: 1800, cant_mm: 150}
    - {kind: circular, length_m: 1200, radius_m: 1800, cant_mm: 150}
    - {kind: clothoid, length_m: 250}
    - {kind: straight, length_m: 1000}
  adhesion:
    - {from_m: 0, mu: 0.3}

driver:
  initial_speed_kmh: 200
  phases:
    - {mode: cruise, until: {distance_m: 3100}}

sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 200}
    - {wheelset: 3, pulses_per_rev: 200}
  radar: {}

firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
