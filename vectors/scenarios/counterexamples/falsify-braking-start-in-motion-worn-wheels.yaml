# Counterexample of issue #15 found by `odosil falsify vectors/spaces/default.yaml` (run
# r000003 of a search with seed 15, shrunk; after 4 runs): INS/GIT powered up at 217 km/h
# with the brake held, the two tachometer wheels 13 % larger and 4 % smaller than the
# configured 0.884 m (tolerance 16.3 %), the gyro biased by up to 0.05 rad/s. The wheel that
# read low by its diameter was taken as sliding, then both were refused against an INS
# acceleration that drifted to +3.9 m/s^2 (the pitch integrated the unseen gyro bias); the
# speed ran to 230 m/s and, after a balise, the distance interval missed the truth
# (containment 0.94). Fixed in firmware/src/ins.c (ins_wheel: the scale bound in the slide
# and slip rule; no acceleration check against an INS acceleration no train can have).
name: falsify-braking-start-in-motion-worn-wheels
seed: 2578137699854344
max_duration_s: 250.0
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 0.935568041}
      1: {wheel_diameter_m: 0.913831282}
      2: {wheel_diameter_m: 1.001805807}
      3: {wheel_diameter_m: 0.848459637}
train:
  trailing_mass_kg: 345000.0
  trailing_brake_decel_mps2: 0.637
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 79000.0
  gradient:
  - {from_m: 0.0, permille: 3.66}
  adhesion:
  - {from_m: 0.0, model: energy, mu_d: 0.167, mu_r: 0.366}
  balises:
  - {position_m: 541.693802, group_id: 1, accuracy_m: 1.79}
  - {position_m: 2050.82955, group_id: 2, accuracy_m: 1.79}
  - {position_m: 3559.9653, group_id: 3, accuracy_m: 1.79}
  - {position_m: 5069.10104, group_id: 4, accuracy_m: 1.79}
  - {position_m: 6578.23679, group_id: 5, accuracy_m: 1.79}
  - {position_m: 8087.37254, group_id: 6, accuracy_m: 1.79}
  - {position_m: 9596.50829, group_id: 7, accuracy_m: 1.79}
  - {position_m: 11105.644, group_id: 8, accuracy_m: 1.79}
  - {position_m: 12614.7798, group_id: 9, accuracy_m: 1.79}
  - {position_m: 14123.9155, group_id: 10, accuracy_m: 1.79}
  - {position_m: 15633.0513, group_id: 11, accuracy_m: 1.79}
  - {position_m: 17142.187, group_id: 12, accuracy_m: 1.79}
  - {position_m: 18651.3228, group_id: 13, accuracy_m: 1.79}
  - {position_m: 20160.4585, group_id: 14, accuracy_m: 1.79}
  - {position_m: 21669.5943, group_id: 15, accuracy_m: 1.79}
  - {position_m: 23178.73, group_id: 16, accuracy_m: 1.79}
  - {position_m: 24687.8658, group_id: 17, accuracy_m: 1.79}
  - {position_m: 26197.0015, group_id: 18, accuracy_m: 1.79}
  - {position_m: 27706.1373, group_id: 19, accuracy_m: 1.79}
  - {position_m: 29215.273, group_id: 20, accuracy_m: 1.79}
  - {position_m: 30724.4087, group_id: 21, accuracy_m: 1.79}
  - {position_m: 32233.5445, group_id: 22, accuracy_m: 1.79}
  - {position_m: 33742.6802, group_id: 23, accuracy_m: 1.79}
  - {position_m: 35251.816, group_id: 24, accuracy_m: 1.79}
  - {position_m: 36760.9517, group_id: 25, accuracy_m: 1.79}
  - {position_m: 38270.0875, group_id: 26, accuracy_m: 1.79}
  - {position_m: 39779.2232, group_id: 27, accuracy_m: 1.79}
  - {position_m: 41288.359, group_id: 28, accuracy_m: 1.79}
  - {position_m: 42797.4947, group_id: 29, accuracy_m: 1.79}
  - {position_m: 44306.6305, group_id: 30, accuracy_m: 1.79}
  - {position_m: 45815.7662, group_id: 31, accuracy_m: 1.79}
  - {position_m: 47324.902, group_id: 32, accuracy_m: 1.79}
  - {position_m: 48834.0377, group_id: 33, accuracy_m: 1.79}
  - {position_m: 50343.1735, group_id: 34, accuracy_m: 1.79}
  - {position_m: 51852.3092, group_id: 35, accuracy_m: 1.79}
  - {position_m: 53361.445, group_id: 36, accuracy_m: 1.79}
  - {position_m: 54870.5807, group_id: 37, accuracy_m: 1.79}
  - {position_m: 56379.7164, group_id: 38, accuracy_m: 1.79}
  - {position_m: 57888.8522, group_id: 39, accuracy_m: 1.79}
  - {position_m: 59397.9879, group_id: 40, accuracy_m: 1.79}
  - {position_m: 60907.1237, group_id: 41, accuracy_m: 1.79}
  - {position_m: 62416.2594, group_id: 42, accuracy_m: 1.79}
  - {position_m: 63925.3952, group_id: 43, accuracy_m: 1.79}
  - {position_m: 65434.5309, group_id: 44, accuracy_m: 1.79}
  - {position_m: 66943.6667, group_id: 45, accuracy_m: 1.79}
  - {position_m: 68452.8024, group_id: 46, accuracy_m: 1.79}
  - {position_m: 69961.9382, group_id: 47, accuracy_m: 1.79}
  - {position_m: 71471.0739, group_id: 48, accuracy_m: 1.79}
  - {position_m: 72980.2097, group_id: 49, accuracy_m: 1.79}
  - {position_m: 74489.3454, group_id: 50, accuracy_m: 1.79}
  - {position_m: 75998.4812, group_id: 51, accuracy_m: 1.79}
  - {position_m: 77507.6169, group_id: 52, accuracy_m: 1.79}
driver:
  initial_speed_kmh: 217.4
  phases:
  - mode: hold
    until: {duration_s: 58.586}
sensors:
  tachometers:
  - {wheelset: 2, pulses_per_rev: 221, tooth_error_sigma_rad: 0.0013}
  - {wheelset: 3, pulses_per_rev: 221, tooth_error_sigma_rad: 0.0013}
  imu: {latency_s: 0.009055, accel_noise_density_mps2_per_rthz: 0.0006853, accel_bias_turn_on_sigma_mps2: 0.05426,
    accel_bias_random_walk_mps2_per_rts: 0.0007434, gyro_noise_density_rps_per_rthz: 0.0002269, gyro_bias_turn_on_sigma_rps: 0.04708,
    gyro_bias_random_walk_rps_per_rts: 8.765e-05}
firmware:
  cycle_ms: 10.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.88417
  wheel_diameter_tolerance: 0.163
  timer_start_us: 2406371896
