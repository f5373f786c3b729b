# Counterexample of issue #15 found by `odosil falsify vectors/spaces/default.yaml --out DIR
# --budget 60 --workers 2 --seed 15` on 8b0ac37: run r000025 (random; not shrunk). An
# emergency brake from 81 m/s at mu 0.0225 (energy model) for 23 s, then weak traction: the
# wheels re-adhere slowly, still 18 % below the train at 31 s. INS/GIT's upper speed edge held
# SCMT's through the braking (ins_brake_bound: a wheel had been refused as sliding), but the
# join ended once its own acceleration fell under the coast threshold (-0.07 m/s^2 against the
# true -0.31: its pitch 0.025 rad off), and its interval closed on a re-adhering wheel taken
# within its scale bound (145 cycles outside its speed interval on 8b0ac37). Fixed in ins.c:
# with an accelerometer the braking's doubt ends at rest or once the specific force drives
# the train, not with the filter's acceleration.
name: falsify-re-adhering-wheel-taken-after-an-emergency-brake
seed: 36498643400898
max_duration_s: 650.0
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 0.773139391}
      1: {wheel_diameter_m: 0.858970143}
      2: {wheel_diameter_m: 0.834874149}
      3: {wheel_diameter_m: 0.72939979}
train:
  trailing_mass_kg: 248000.0
  trailing_brake_decel_mps2: 0.402
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 954000.0
  gradient:
  - {from_m: 0.0, permille: 12.1}
  adhesion:
  - {from_m: 0.0, model: energy, mu_d: 0.0225, mu_r: 0.115}
  - {from_m: 479584.1, model: energy, mu_d: 0.36, mu_r: 0.39}
  - {from_m: 480369.8, model: energy, mu_d: 0.247, mu_r: 0.323}
  - {from_m: 480551.9, model: energy, mu_d: 0.241, mu_r: 0.289}
driver:
  initial_speed_kmh: 291.6
  initial_position_m: 477000.0
  phases:
  - mode: emergency
    until: {duration_s: 23.268}
  - mode: traction
    effort: 0.0629
    until: {duration_s: 95.287}
  - mode: hold
    until: {duration_s: 19.589}
  - mode: cruise
    until: {duration_s: 101.854}
  - mode: reversal
    until: {standstill: true}
sensors:
  tachometers:
  - {wheelset: 2, pulses_per_rev: 233, tooth_error_sigma_rad: 0.000925}
  - {wheelset: 3, pulses_per_rev: 233, tooth_error_sigma_rad: 0.000925}
  imu: {latency_s: 0.0121, accel_noise_density_mps2_per_rthz: 0.003594, accel_bias_turn_on_sigma_mps2: 0.1559,
    accel_bias_random_walk_mps2_per_rts: 0.0004661, gyro_noise_density_rps_per_rthz: 0.0003119, gyro_bias_turn_on_sigma_rps: 0.004088,
    gyro_bias_random_walk_rps_per_rts: 4.024e-05}
  can:
    faults:
    - {kind: lost, from_s: 221.5, until_s: 222.0, probability: 0.997}
    - {kind: lost, from_s: 71.44, until_s: 78.84, probability: 0.601}
firmware:
  cycle_ms: 10.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.87563
  wheel_diameter_tolerance: 0.167
  timer_start_us: 1250091789
