# Open counterexample of issue #15 (INS/GIT's speed interval; a strict xfail in
# tests/e2e/test_counterexamples.py until fixed): `odosil falsify vectors/spaces/default.yaml
# --out DIR --budget 60 --workers 2 --seed 15` on c9cce47, run r000058 (guided; not shrunk).
# It holds on 8b0ac37 and fails on aefec70 (7 868 cycles outside INS/GIT's speed interval): an
# emergency brake from 298 km/h, then a reversal phase braking to standstill with a radar
# (mounting pitch error 0.0088 rad): the filter is 2.3 m/s above the truth, the adhering wheels
# (within 0.05 m/s of it) read below the filter beyond their gate in a braking, which the
# specific-force phase makes the sliding side, and are refused; the filter's interval misses the
# truth by a few cm/s for minutes. Why the filter is high, and why 8b0ac37 held, is not yet read.
name: open-ins-adhering-wheels-refused-below-a-high-filter-in-a-braking
seed: 1348021695288627
max_duration_s: 944.0
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 0.843971289}
      1: {wheel_diameter_m: 0.810465584}
      2: {wheel_diameter_m: 0.7418274}
      3: {wheel_diameter_m: 0.9833526}
train:
  trailing_mass_kg: 330000.0
  trailing_brake_decel_mps2: 0.47
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 1942000.0
  gradient:
  - {from_m: 0.0, permille: -24.4}
  - {from_m: 974480.1, permille: 6.93}
  - {from_m: 977574.4, permille: -33.2}
  adhesion:
  - {from_m: 0.0, model: energy, mu_d: 0.0918, mu_r: 0.358}
  - {from_m: 973735.6, mu: 0.279}
  - {from_m: 974826.7, mu: 0.258}
  - {from_m: 975352.1, model: energy, mu_d: 0.356, mu_r: 0.357}
  radar_surface:
  - {from_m: 0.0, surface: snow}
  - {from_m: 971866.7, surface: ballast}
driver:
  initial_speed_kmh: 298.0
  initial_position_m: 971000.0
  phases:
  - mode: emergency
    until: {duration_s: 25.103}
  - mode: reversal
    until: {standstill: true}
  - mode: traction
    effort: 0.997
    until: {duration_s: 59.341}
  - mode: reversal
    until: {standstill: true}
  - mode: emergency
    until: {duration_s: 49.493}
sensors:
  tachometers:
  - {wheelset: 2, pulses_per_rev: 235, tooth_error_sigma_rad: 0.000883}
  - {wheelset: 3, pulses_per_rev: 235, tooth_error_sigma_rad: 0.000883}
  imu: {latency_s: 0.0007933, accel_noise_density_mps2_per_rthz: 0.003595, accel_bias_turn_on_sigma_mps2: 0.174,
    accel_bias_random_walk_mps2_per_rts: 0.0002963, gyro_noise_density_rps_per_rthz: 7.934e-05, gyro_bias_turn_on_sigma_rps: 0.0172,
    gyro_bias_random_walk_rps_per_rts: 2.243e-05}
  radar: {rate_hz: 29.85, mounting_pitch_error_rad: 0.008835, noise_floor_mps: 0.02823, noise_fraction: 0.01557,
    min_speed_mps: 0.7355, latency_s: 0.03903, dual_beam: true}
  faults:
  - {sensor: radar, kind: outage, from_s: 126.4, until_s: 151.7}
  can:
    faults:
    - {kind: babble, from_s: 6.779, until_s: 7.566}
    - {kind: jitter, from_s: 77.36, until_s: 87.35, probability: 0.904, max_jitter_ms: 48.4}
firmware:
  cycle_ms: 10.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.86259
  wheel_diameter_tolerance: 0.14
  timer_start_us: 985221403
