# Counterexample of issue #15 found by `odosil falsify vectors/spaces/default.yaml --out DIR
# --budget 240 --workers 2 --seed 15` on 8570a1d: run r000121 (guided; not shrunk). A start in
# motion at 11.7 km/h under a brake on 30.4 permille at mu 0.054: no rest before the train
# moves, so the gyro's pitch-rate bias is not seen, and the pitch the filter integrates ran to
# 0.45 rad (-4.4 m/s^2 on a train at rest, its wheels refused). When the train rolled back
# slowly its wheels were taken, and the runaway acceleration carried the narrow interval off
# the truth within half a second (3 418 cycles outside INS/GIT's speed interval on 8b0ac37).
# Fixed in ins.c: no pitch estimate beyond the steepest gradient and the carbody's pitch
# (INS_PITCH_MAX_RAD), the variance raised to the bound when it is reached. SCMT misses one
# cycle at power-up (its known class: both axles sliding from the first cycles).
name: falsify-pitch-run-away-at-rest
seed: 1970120553958930
max_duration_s: 643.0
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 0.72914229}
      1: {wheel_diameter_m: 0.999120338}
      2: {wheel_diameter_m: 1.09143771}
      3: {wheel_diameter_m: 0.72914229}
train:
  trailing_mass_kg: 267000.0
  trailing_brake_decel_mps2: 0.489
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 834000.0
  gradient:
  - {from_m: 0.0, permille: 30.4}
  adhesion:
  - {from_m: 0.0, model: energy, mu_d: 0.0541, mu_r: 0.14}
  - {from_m: 419607.4, model: energy, mu_d: 0.318, mu_r: 0.361}
  - {from_m: 421797.2, model: energy, mu_d: 0.09, mu_r: 0.146}
  - {from_m: 422128.7, mu: 0.342}
driver:
  initial_speed_kmh: 11.73
  initial_position_m: 417000.0
  phases:
  - mode: brake
    demand: 0.944
    until: {duration_s: 44.218}
  - mode: reversal
    until: {standstill: true}
  - mode: coast
    until: {duration_s: 67.749}
  - mode: cruise
    until: {duration_s: 79.138}
  - mode: cruise
    until: {duration_s: 41.346}
sensors:
  tachometers:
  - {wheelset: 2, pulses_per_rev: 318, tooth_error_sigma_rad: 0.00198}
  - {wheelset: 3, pulses_per_rev: 318, tooth_error_sigma_rad: 0.00198}
  imu: {latency_s: 0.008564, accel_noise_density_mps2_per_rthz: 0.004844, accel_bias_turn_on_sigma_mps2: 0.2727,
    accel_bias_random_walk_mps2_per_rts: 0.0006676, gyro_noise_density_rps_per_rthz: 0.0004217, gyro_bias_turn_on_sigma_rps: 0.01794,
    gyro_bias_random_walk_rps_per_rts: 5.427e-05}
  can:
    faults:
    - {kind: duplicate, from_s: 209.7, until_s: 214.2, probability: 0.93}
    - {kind: lost, from_s: 53.96, until_s: 56.0, probability: 0.143}
firmware:
  cycle_ms: 10.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.91029
  wheel_diameter_tolerance: 0.199
  timer_start_us: 1569531726
