# Found by `odosil falsify vectors/spaces/default.yaml --out DIR --budget 240 --workers 2` on
# the firmware of 816f3e2: run r000101 (the 102nd run), shrunk in 24 runs. Four more of the
# 240 runs are the same class (r000163, r000166 for SCMT, r000178, r000234): a start in motion
# below 13 km/h, a 5 ms cycle, and a tooth-spacing error of 0.0019-0.0024 rad, that is 25-45 %
# of the edge spacing (2 pi / (4 x pulses_per_rev)). The tachometer's period bound (git.c:
# 1 us stamps and the adhesion bound over the window) had no term for the flank position
# error: at one or two edges per cycle a single period was off by tens of per cent; at cycle 1
# INS/GIT's speed interval was [1.28, 1.90] m/s against a true 1.277 m/s, and its distance
# interval missed by 0.012 half-widths from cycle 22 (SCMT the same from cycle 26 in r000166).
# Fixed by the parameter block's flank-error bound (odo_tacho_params_t.flank_error, here the
# default: the tachometer's 3-sigma bound clipped at 0.45 of the spacing) in git.c's speed,
# idle and first-edge bounds, in the reports' one-edge allowance and in INS/GIT's wheel noise.
# Both intervals now hold in every cycle. SCMT still fails its accuracy figures here: its
# wheel-acceleration check takes the flank noise of 5-cycle differences for slip and slide,
# and the run is dead-reckoned from the first second on (the interval holds, wide).
name: falsify-flank-error-low-speed-start
seed: 1809434781232433
max_duration_s: 68.0
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 0.902034493}
      1: {wheel_diameter_m: 0.90209576}
      2: {wheel_diameter_m: 0.90194466}
      3: {wheel_diameter_m: 0.901357685}
track:
  length_m: 6000.0
  gradient:
  - {from_m: 0.0, permille: -0.112}
  adhesion:
  - {from_m: 0.0, mu: 0.394}
driver:
  initial_speed_kmh: 4.584
  phases:
  - mode: coast
    until: {duration_s: 57.725}
sensors:
  tachometers:
  - {wheelset: 0, pulses_per_rev: 212, tooth_error_sigma_rad: 0.00207}
  - {wheelset: 1, pulses_per_rev: 212, tooth_error_sigma_rad: 0.00207}
  imu: {latency_s: 0.005086, accel_noise_density_mps2_per_rthz: 0.004802, accel_bias_turn_on_sigma_mps2: 0.2363,
    accel_bias_random_walk_mps2_per_rts: 0.0003111, gyro_noise_density_rps_per_rthz: 5.279e-05, gyro_bias_turn_on_sigma_rps: 0.01156,
    gyro_bias_random_walk_rps_per_rts: 5.53e-05}
firmware:
  cycle_ms: 5.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.90169
  wheel_diameter_tolerance: 0.00045
  timer_start_us: 0
