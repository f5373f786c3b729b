# Counterexample of issue #15 found by `odosil falsify vectors/spaces/default.yaml --out DIR
# --budget 240 --workers 2 --seed 15` on 8570a1d: run r000152 (guided; not shrunk); it held on
# 8b0ac37 and failed on c9cce47 (101 cycles outside INS/GIT's speed interval), the first
# firmware that refuses a wheel beyond its gate in a coast. Tachometer wheels at both ends of
# the 18.5 % tolerance; the train coasts up 30.9 permille, rolls back, and INS/GIT dead-reckons
# for 100 s (its speed -4.9 m/s against -21.6). Under the emergency brake the wheel that reads
# faster is the credible one and was taken at -27.0 m/s; the scale's share of the interval was
# linearised at the filter's -4.9 m/s, five times too small, and the interval's edge fell 2.5 m/s
# from the reading, the truth 5 m/s from it. Fixed in ins.c: for a wheel beyond its gate the
# scale's effect is taken at the reading.
name: falsify-wheel-at-the-tolerance-taken-after-a-long-dead-reckoning
seed: 4384708309383954
max_duration_s: 250.0
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 1.06461585}
      1: {wheel_diameter_m: 0.867877488}
      2: {wheel_diameter_m: 0.73220415}
      3: {wheel_diameter_m: 1.06461585}
train:
  trailing_mass_kg: 317000.0
  trailing_brake_decel_mps2: 0.483
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 66000.0
  gradient:
  - {from_m: 0.0, permille: 30.9}
  adhesion:
  - {from_m: 0.0, model: energy, mu_d: 0.0351, mu_r: 0.0726}
  - {from_m: 2527.938, model: energy, mu_d: 0.272, mu_r: 0.32}
  - {from_m: 4629.327, mu: 0.0881}
  - {from_m: 6292.741, model: energy, mu_d: 0.291, mu_r: 0.328}
  balises:
  - {position_m: 381.85119, group_id: 1, accuracy_m: 5.03}
  - {position_m: 3363.3819, group_id: 2, accuracy_m: 5.03}
  - {position_m: 6344.91261, group_id: 3, accuracy_m: 5.03}
  - {position_m: 9326.44332, group_id: 4, accuracy_m: 5.03}
  - {position_m: 12307.974, group_id: 5, accuracy_m: 5.03}
  - {position_m: 15289.5047, group_id: 6, accuracy_m: 5.03}
  - {position_m: 18271.0355, group_id: 7, accuracy_m: 5.03}
  - {position_m: 21252.5662, group_id: 8, accuracy_m: 5.03}
  - {position_m: 24234.0969, group_id: 9, accuracy_m: 5.03}
  - {position_m: 27215.6276, group_id: 10, accuracy_m: 5.03}
  - {position_m: 30197.1583, group_id: 11, accuracy_m: 5.03}
  - {position_m: 33178.689, group_id: 12, accuracy_m: 5.03}
  - {position_m: 36160.2197, group_id: 13, accuracy_m: 5.03}
  - {position_m: 39141.7504, group_id: 14, accuracy_m: 5.03}
  - {position_m: 42123.2811, group_id: 15, accuracy_m: 5.03}
  - {position_m: 45104.8119, group_id: 16, accuracy_m: 5.03}
  - {position_m: 48086.3426, group_id: 17, accuracy_m: 5.03}
  - {position_m: 51067.8733, group_id: 18, accuracy_m: 5.03}
  - {position_m: 54049.404, group_id: 19, accuracy_m: 5.03}
  - {position_m: 57030.9347, group_id: 20, accuracy_m: 5.03}
  - {position_m: 60012.4654, group_id: 21, accuracy_m: 5.03}
  - {position_m: 62993.9961, group_id: 22, accuracy_m: 5.03}
driver:
  initial_speed_kmh: 28.06
  phases:
  - mode: coast
    until: {duration_s: 61.825}
  - mode: coast
    until: {duration_s: 41.748}
  - mode: emergency
    until: {duration_s: 10.624}
  - mode: hold
    until: {duration_s: 66.323}
  - mode: hold
    until: {duration_s: 59.478}
sensors:
  tachometers:
  - {wheelset: 2, pulses_per_rev: 283, tooth_error_sigma_rad: 0.00177}
  - {wheelset: 3, pulses_per_rev: 283, tooth_error_sigma_rad: 0.00177}
  imu: {latency_s: 0.009718, accel_noise_density_mps2_per_rthz: 0.004361, accel_bias_turn_on_sigma_mps2: 0.2511,
    accel_bias_random_walk_mps2_per_rts: 0.0006547, gyro_noise_density_rps_per_rthz: 0.0004398, gyro_bias_turn_on_sigma_rps: 0.01617,
    gyro_bias_random_walk_rps_per_rts: 5.523e-05}
  can:
    faults:
    - {kind: duplicate, from_s: 148.7, until_s: 150.7, probability: 0.152}
    - {kind: corrupt, from_s: 3.593, until_s: 3.874, probability: 0.418}
firmware:
  cycle_ms: 10.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.89841
  wheel_diameter_tolerance: 0.185
  timer_start_us: 2174099779
