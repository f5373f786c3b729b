# Counterexample of issue #15 found by `odosil falsify vectors/spaces/default.yaml --out DIR
# --budget 240 --workers 2 --seed 15` on 8570a1d: run r000095 (guided; not shrunk). The train
# coasts up 32.5 permille at mu 0.027 (energy model), stops, rolls back, and is held by a
# brake that cannot stop it; then traction is applied forward while it rolls back at 21 m/s:
# the force opposes the motion and both motored tachometer axles under-read together (9 m/s
# against 22). INS/GIT, dead-reckoning with an interval too wide to judge them, took them:
# its acceleration against its speed said "traction", where an under-reading wheel is the
# credible one, and two axles agreeing passed (755 cycles outside its speed interval on
# 8b0ac37). Fixed in ins.c: a wheel beyond its gate is taken only on the side the
# accelerometer's specific force makes credible (it opposes the motion here: a slide's side).
name: falsify-slipping-wheels-taken-under-traction-against-a-roll-back
seed: 773317475256180
max_duration_s: 250.0
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 0.75176781}
      1: {wheel_diameter_m: 1.028057091}
      2: {wheel_diameter_m: 1.06629219}
      3: {wheel_diameter_m: 0.75176781}
train:
  trailing_mass_kg: 312000.0
  trailing_brake_decel_mps2: 0.506
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 69000.0
  gradient:
  - {from_m: 0.0, permille: 32.5}
  adhesion:
  - {from_m: 0.0, model: energy, mu_d: 0.0275, mu_r: 0.111}
  - {from_m: 2904.941, model: energy, mu_d: 0.291, mu_r: 0.364}
  - {from_m: 5559.926, model: energy, mu_d: 0.0266, mu_r: 0.138}
  - {from_m: 6663.086, mu: 0.396}
driver:
  initial_speed_kmh: 78.84
  phases:
  - mode: coast
    until: {duration_s: 58.165}
  - mode: coast
    until: {duration_s: 77.787}
  - mode: hold
    until: {duration_s: 35.452}
  - mode: traction
    effort: 0.473
    until: {duration_s: 68.593}
sensors:
  tachometers:
  - {wheelset: 2, pulses_per_rev: 268, tooth_error_sigma_rad: 0.000971}
  - {wheelset: 3, pulses_per_rev: 268, tooth_error_sigma_rad: 0.000971}
  imu: {latency_s: 0.007883, accel_noise_density_mps2_per_rthz: 0.004823, accel_bias_turn_on_sigma_mps2: 0.2383,
    accel_bias_random_walk_mps2_per_rts: 0.0007311, gyro_noise_density_rps_per_rthz: 0.0004528, gyro_bias_turn_on_sigma_rps: 0.02326,
    gyro_bias_random_walk_rps_per_rts: 3.354e-05}
  can:
    faults:
    - {kind: duplicate, from_s: 236.9, until_s: 240.3, probability: 0.0546}
    - {kind: lost, from_s: 21.78, until_s: 22.75, probability: 0.221}
firmware:
  cycle_ms: 20.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.90903
  wheel_diameter_tolerance: 0.173
  timer_start_us: 1242571834
