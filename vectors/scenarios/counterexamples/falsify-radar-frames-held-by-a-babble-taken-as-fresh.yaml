# Found by `odosil falsify vectors/spaces/default.yaml --out DIR --budget 60 --workers 2 --seed 15`
# (issue #15, on the firmware of ad351a8): run r000054, guided, the first violation of the
# search (after 55 runs), shrunk. A CAN babble (identifier 0) from 203.8 s to 213.2 s held the
# radar's and the IMU's frames off the bus while the train rolled back down a 23 permille
# gradient. The plant then queued every frame of the window and sent them back to back; the
# firmware took the first RADAR_SPEED frame after it (9.4 s old: its rx stamp was fresh, its
# alive counter ran on) as the present speed: INS/GIT's speed interval missed the truth in 37
# cycles (by 0.6 m/s). Fixed in both places: the plant's senders hold at most three frames
# (a CAN controller's transmit mailboxes: the rest are not sent, their counter skips), and the
# firmware does not use the first ODO_CFG_CAN_TX_BUFFER_FRAMES frames of a stream after a
# silence longer than its period bound plus ODO_CFG_CAN_STALE_US (firmware/README.md, "Frames
# that waited out a silence"). With the plant fixed alone, INS/GIT still missed 35 cycles.
name: falsify-radar-frames-held-by-a-babble-taken-as-fresh
seed: 3140629076345500
max_duration_s: 1050.0
vehicle:
  preset: hs-bobo
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 0.866687502}
      1: {wheel_diameter_m: 0.965913348}
      2: {wheel_diameter_m: 0.859750097}
      3: {wheel_diameter_m: 0.972851748}
train:
  trailing_mass_kg: 318000.0
  trailing_brake_decel_mps2: 0.384
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 2384000.0
  gradient:
  - {from_m: 0.0, permille: -6.74}
  - {from_m: 1194909.0, permille: 23.1}
  adhesion:
  - {from_m: 0.0, mu: 0.059}
  - {from_m: 1194628.0, mu: 0.333}
  - {from_m: 1196656.0, mu: 0.214}
  - {from_m: 1198864.0, model: energy, mu_d: 0.134, mu_r: 0.212}
  radar_surface:
  - {from_m: 0.0, surface: snow}
  - {from_m: 1193089.0, surface: ballast}
  - {from_m: 1195187.0, surface: ballast}
driver:
  initial_speed_kmh: 301.2
  initial_position_m: 1192000.0
  phases:
  - mode: emergency
    until: {duration_s: 59.31}
  - mode: emergency
    until: {duration_s: 85.178}
  - mode: coast
    until: {duration_s: 95.511}
sensors:
  tachometers:
  - {wheelset: 2, pulses_per_rev: 198, tooth_error_sigma_rad: 0.000636}
  - {wheelset: 3, pulses_per_rev: 198, tooth_error_sigma_rad: 0.000636}
  imu: {latency_s: 0.003369, accel_noise_density_mps2_per_rthz: 0.003022, accel_bias_turn_on_sigma_mps2: 0.2202,
    accel_bias_random_walk_mps2_per_rts: 0.0006718, gyro_noise_density_rps_per_rthz: 0.0003245, gyro_bias_turn_on_sigma_rps: 0.00536,
    gyro_bias_random_walk_rps_per_rts: 4.101e-05}
  radar: {rate_hz: 32.57, mounting_pitch_error_rad: 0.01429, noise_floor_mps: 0.02512, noise_fraction: 0.0143,
    min_speed_mps: 1.046, latency_s: 0.04865, dual_beam: true}
  can:
    faults:
    - {kind: babble, from_s: 203.8, until_s: 213.2}
firmware:
  cycle_ms: 10.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.87252
  wheel_diameter_tolerance: 0.188
  timer_start_us: 13091353
