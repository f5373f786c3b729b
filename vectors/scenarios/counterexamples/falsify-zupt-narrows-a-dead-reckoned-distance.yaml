# Found by `odosil falsify vectors/spaces/default.yaml --out DIR --budget 120 --workers 2`
# (issue #15, round 2, on the firmware of 95b05dc): run r000021, random, found after 22 runs.
# An emergency brake from 52.8 km/h started in motion (pitch and gyro bias never observed at
# rest; gyro bias 0.027 rad/s): INS/GIT dead-reckoned the stop 220 m short, and at rest the
# zero-velocity update pulled the distance along its correlation with the speed, the interval
# narrowing away from the truth (from cycle 3320, -0.29 half-widths; containment 0.20).
# Fixed by the report by construction (ins.c ins_carry_report: the distance interval carried by
# the speed interval; narrowed only by a confirmed balise pair). Kept as the falsify point.
name: falsify-zupt-narrows-a-dead-reckoned-distance
seed: 1565079535100609
max_duration_s: 179.0
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 0.98292012}
      1: {wheel_diameter_m: 0.944975425}
      2: {wheel_diameter_m: 0.901777633}
      3: {wheel_diameter_m: 0.950587478}
train:
  trailing_mass_kg: 161000.0
  trailing_brake_decel_mps2: 0.158
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 36000.0
  gradient:
  - {from_m: 0.0, permille: 13.4}
  - {from_m: 2373.9, permille: 35.1}
  adhesion:
  - {from_m: 0.0, mu: 0.0849}
  radar_surface:
  - {from_m: 0.0, surface: water}
driver:
  initial_speed_kmh: 52.77
  phases:
  - mode: emergency
    until: {duration_s: 96.606}
  - mode: coast
    until: {duration_s: 10.232}
  - mode: traction
    effort: 0.721
    until: {duration_s: 61.326}
sensors:
  tachometers:
  - {wheelset: 0, pulses_per_rev: 392, tooth_error_sigma_rad: 0.00106}
  - {wheelset: 1, pulses_per_rev: 392, tooth_error_sigma_rad: 0.00106}
  imu: {latency_s: 0.007256, accel_noise_density_mps2_per_rthz: 0.004244, accel_bias_turn_on_sigma_mps2: 0.1131,
    accel_bias_random_walk_mps2_per_rts: 0.0006185, gyro_noise_density_rps_per_rthz: 0.00026, gyro_bias_turn_on_sigma_rps: 0.02656,
    gyro_bias_random_walk_rps_per_rts: 6.649e-05}
  radar: {rate_hz: 25.11, mounting_pitch_error_rad: -0.0005935, noise_floor_mps: 0.0001063, noise_fraction: 0.01039,
    min_speed_mps: 1.709, latency_s: 0.01715}
  can:
    faults:
    - {kind: duplicate, from_s: 11.23, until_s: 20.97, probability: 0.914}
firmware:
  cycle_ms: 10.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.90011
  wheel_diameter_tolerance: 0.092
  timer_start_us: 4162669673
