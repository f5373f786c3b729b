# Counterexample of issue #15 found by `odosil falsify vectors/spaces/default.yaml --out DIR
# --budget 240 --workers 2 --seed 15` on 8570a1d: run r000190 (guided; not shrunk). Tachometer
# wheels at both ends of the 18.9 % tolerance (the axles disagree by 47 %: INS/GIT refuses
# both and dead-reckons from the start, honestly wide); the train coasts up 32.3 permille,
# stops and rolls back; at 37 m/s back the emergency brake locks the wheels. INS/GIT took a
# locking wheel at 0.005 m/s against its -31 +- 20 m/s: its own acceleration (pitch off by a few
# tenths of a degree) was under the coast threshold, so no phase judged the wheel, and the
# innovation gate of the wide interval passed it; then the still wheels were rest (7 535
# cycles outside its speed interval on 8b0ac37). Fixed in ins.c: a wheel beyond its gate is
# judged by the phase of the accelerometer's specific force less its bias (here the brake,
# opposing the motion: wheels can under-read), not by the filter's acceleration.
name: falsify-locked-wheel-taken-in-an-emergency-brake-rolling-back
seed: 3211325035500634
max_duration_s: 250.0
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 1.08518841}
      1: {wheel_diameter_m: 0.74019159}
      2: {wheel_diameter_m: 0.74019159}
      3: {wheel_diameter_m: 1.08518841}
train:
  trailing_mass_kg: 277000.0
  trailing_brake_decel_mps2: 0.452
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 66000.0
  gradient:
  - {from_m: 0.0, permille: 32.3}
  adhesion:
  - {from_m: 0.0, model: energy, mu_d: 0.0637, mu_r: 0.118}
  - {from_m: 2842.374, model: energy, mu_d: 0.248, mu_r: 0.286}
  - {from_m: 4289.45, mu: 0.122}
  - {from_m: 6251.453, model: energy, mu_d: 0.23, mu_r: 0.279}
driver:
  initial_speed_kmh: 27.95
  phases:
  - mode: coast
    until: {duration_s: 94.347}
  - mode: coast
    until: {duration_s: 48.358}
  - mode: cruise
    until: {duration_s: 1.875}
  - mode: coast
    until: {duration_s: 15.455}
  - mode: emergency
    until: {duration_s: 79.962}
sensors:
  tachometers:
  - {wheelset: 2, pulses_per_rev: 332, tooth_error_sigma_rad: 0.00205}
  - {wheelset: 3, pulses_per_rev: 332, tooth_error_sigma_rad: 0.00205}
  imu: {latency_s: 0.01104, accel_noise_density_mps2_per_rthz: 0.004539, accel_bias_turn_on_sigma_mps2: 0.2627,
    accel_bias_random_walk_mps2_per_rts: 0.0005947, gyro_noise_density_rps_per_rthz: 0.0004377, gyro_bias_turn_on_sigma_rps: 0.01853,
    gyro_bias_random_walk_rps_per_rts: 5.065e-05}
  can:
    faults:
    - {kind: jitter, from_s: 187.2, until_s: 190.5, probability: 0.366, max_jitter_ms: 30.0}
    - {kind: lost, from_s: 6.433, until_s: 7.54, probability: 0.65}
firmware:
  cycle_ms: 10.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.91269
  wheel_diameter_tolerance: 0.189
  timer_start_us: 4271094913
