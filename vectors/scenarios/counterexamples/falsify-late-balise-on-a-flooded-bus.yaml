# Found by `odosil falsify vectors/spaces/default.yaml --out DIR --budget 120 --workers 2`
# (issue #15, round 2, on the firmware of 95b05dc): run r000018, random, found after 19 runs.
# CAN babble from 33.0 s to 40.4 s held back the BTM_BALISE frame of the group at 2217.9 m:
# it reached the firmware 2.3 s (137 m) after the passage (the frame has no passage time).
# INS/GIT's gate refused it and flagged the fault, but the recovery then moved the filter to
# the late balise: the interval missed the truth by 0.42 half-widths until the next balise.
# Fixed: on a contradicted balise the report holds the interval carried as if the balise were
# wrong too; a confirmed reference balise and an agreeing later one narrow it again.
name: falsify-late-balise-on-a-flooded-bus
seed: 2222620170244611
max_duration_s: 250.0
vehicle:
  preset: hs-bobo
  model: full3d
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 0.862971831}
      1: {wheel_diameter_m: 1.01179461}
      2: {wheel_diameter_m: 0.922215078}
      3: {wheel_diameter_m: 0.920826793}
train:
  trailing_mass_kg: 274000.0
  trailing_brake_decel_mps2: 0.845
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 78000.0
  gradient:
  - {from_m: 0.0, permille: -18.4}
  adhesion:
  - {from_m: 0.0, model: energy, mu_d: 0.248, mu_r: 0.319}
  - {from_m: 1757.464, mu: 0.346}
  - {from_m: 3601.386, model: hysteretic, mu: 0.26, mu_k: 0.188}
  - {from_m: 4652.904, mu: 0.233}
  balises:
  - {position_m: 448.532569, group_id: 1, accuracy_m: 3.98}
  - {position_m: 1333.20785, group_id: 2, accuracy_m: 3.98}
  - {position_m: 2217.88313, group_id: 3, accuracy_m: 3.98}
  - {position_m: 3102.55841, group_id: 4, accuracy_m: 3.98}
  - {position_m: 3987.23369, group_id: 5, accuracy_m: 3.98}
  - {position_m: 4871.90897, group_id: 6, accuracy_m: 3.98}
  - {position_m: 5756.58425, group_id: 7, accuracy_m: 3.98}
  - {position_m: 6641.25953, group_id: 8, accuracy_m: 3.98}
  - {position_m: 7525.93481, group_id: 9, accuracy_m: 3.98}
  - {position_m: 8410.6101, group_id: 10, accuracy_m: 3.98}
  - {position_m: 9295.28538, group_id: 11, accuracy_m: 3.98}
  - {position_m: 10179.9607, group_id: 12, accuracy_m: 3.98}
  - {position_m: 11064.6359, group_id: 13, accuracy_m: 3.98}
  - {position_m: 11949.3112, group_id: 14, accuracy_m: 3.98}
  - {position_m: 12833.9865, group_id: 15, accuracy_m: 3.98}
  - {position_m: 13718.6618, group_id: 16, accuracy_m: 3.98}
  - {position_m: 14603.3371, group_id: 17, accuracy_m: 3.98}
  - {position_m: 15488.0123, group_id: 18, accuracy_m: 3.98}
  - {position_m: 16372.6876, group_id: 19, accuracy_m: 3.98}
  - {position_m: 17257.3629, group_id: 20, accuracy_m: 3.98}
  - {position_m: 18142.0382, group_id: 21, accuracy_m: 3.98}
  - {position_m: 19026.7135, group_id: 22, accuracy_m: 3.98}
  - {position_m: 19911.3887, group_id: 23, accuracy_m: 3.98}
  - {position_m: 20796.064, group_id: 24, accuracy_m: 3.98}
  - {position_m: 21680.7393, group_id: 25, accuracy_m: 3.98}
  - {position_m: 22565.4146, group_id: 26, accuracy_m: 3.98}
  - {position_m: 23450.0899, group_id: 27, accuracy_m: 3.98}
  - {position_m: 24334.7651, group_id: 28, accuracy_m: 3.98}
  - {position_m: 25219.4404, group_id: 29, accuracy_m: 3.98}
  - {position_m: 26104.1157, group_id: 30, accuracy_m: 3.98}
  - {position_m: 26988.791, group_id: 31, accuracy_m: 3.98}
  - {position_m: 27873.4663, group_id: 32, accuracy_m: 3.98}
  - {position_m: 28758.1416, group_id: 33, accuracy_m: 3.98}
  - {position_m: 29642.8168, group_id: 34, accuracy_m: 3.98}
  - {position_m: 30527.4921, group_id: 35, accuracy_m: 3.98}
  - {position_m: 31412.1674, group_id: 36, accuracy_m: 3.98}
  - {position_m: 32296.8427, group_id: 37, accuracy_m: 3.98}
  - {position_m: 33181.518, group_id: 38, accuracy_m: 3.98}
  - {position_m: 34066.1932, group_id: 39, accuracy_m: 3.98}
  - {position_m: 34950.8685, group_id: 40, accuracy_m: 3.98}
  - {position_m: 35835.5438, group_id: 41, accuracy_m: 3.98}
  - {position_m: 36720.2191, group_id: 42, accuracy_m: 3.98}
  - {position_m: 37604.8944, group_id: 43, accuracy_m: 3.98}
  - {position_m: 38489.5696, group_id: 44, accuracy_m: 3.98}
  - {position_m: 39374.2449, group_id: 45, accuracy_m: 3.98}
  - {position_m: 40258.9202, group_id: 46, accuracy_m: 3.98}
  - {position_m: 41143.5955, group_id: 47, accuracy_m: 3.98}
  - {position_m: 42028.2708, group_id: 48, accuracy_m: 3.98}
  - {position_m: 42912.946, group_id: 49, accuracy_m: 3.98}
  - {position_m: 43797.6213, group_id: 50, accuracy_m: 3.98}
  - {position_m: 44682.2966, group_id: 51, accuracy_m: 3.98}
  - {position_m: 45566.9719, group_id: 52, accuracy_m: 3.98}
  - {position_m: 46451.6472, group_id: 53, accuracy_m: 3.98}
  - {position_m: 47336.3224, group_id: 54, accuracy_m: 3.98}
  - {position_m: 48220.9977, group_id: 55, accuracy_m: 3.98}
  - {position_m: 49105.673, group_id: 56, accuracy_m: 3.98}
  - {position_m: 49990.3483, group_id: 57, accuracy_m: 3.98}
  - {position_m: 50875.0236, group_id: 58, accuracy_m: 3.98}
  - {position_m: 51759.6989, group_id: 59, accuracy_m: 3.98}
  - {position_m: 52644.3741, group_id: 60, accuracy_m: 3.98}
  - {position_m: 53529.0494, group_id: 61, accuracy_m: 3.98}
  - {position_m: 54413.7247, group_id: 62, accuracy_m: 3.98}
  - {position_m: 55298.4, group_id: 63, accuracy_m: 3.98}
  - {position_m: 56183.0753, group_id: 64, accuracy_m: 3.98}
  - {position_m: 57067.7505, group_id: 65, accuracy_m: 3.98}
  - {position_m: 57952.4258, group_id: 66, accuracy_m: 3.98}
  - {position_m: 58837.1011, group_id: 67, accuracy_m: 3.98}
  - {position_m: 59721.7764, group_id: 68, accuracy_m: 3.98}
  - {position_m: 60606.4517, group_id: 69, accuracy_m: 3.98}
  - {position_m: 61491.1269, group_id: 70, accuracy_m: 3.98}
  - {position_m: 62375.8022, group_id: 71, accuracy_m: 3.98}
  - {position_m: 63260.4775, group_id: 72, accuracy_m: 3.98}
  - {position_m: 64145.1528, group_id: 73, accuracy_m: 3.98}
  - {position_m: 65029.8281, group_id: 74, accuracy_m: 3.98}
  - {position_m: 65914.5033, group_id: 75, accuracy_m: 3.98}
  - {position_m: 66799.1786, group_id: 76, accuracy_m: 3.98}
  - {position_m: 67683.8539, group_id: 77, accuracy_m: 3.98}
  - {position_m: 68568.5292, group_id: 78, accuracy_m: 3.98}
  - {position_m: 69453.2045, group_id: 79, accuracy_m: 3.98}
  - {position_m: 70337.8797, group_id: 80, accuracy_m: 3.98}
  - {position_m: 71222.555, group_id: 81, accuracy_m: 3.98}
  - {position_m: 72107.2303, group_id: 82, accuracy_m: 3.98}
  - {position_m: 72991.9056, group_id: 83, accuracy_m: 3.98}
  - {position_m: 73876.5809, group_id: 84, accuracy_m: 3.98}
  - {position_m: 74761.2561, group_id: 85, accuracy_m: 3.98}
  - {position_m: 75645.9314, group_id: 86, accuracy_m: 3.98}
  - {position_m: 76530.6067, group_id: 87, accuracy_m: 3.98}
driver:
  initial_speed_kmh: 203.6
  phases:
  - mode: coast
    until: {duration_s: 49.912}
  - mode: traction
    effort: 0.0511
    until: {duration_s: 90.398}
  - mode: emergency
    until: {duration_s: 46.312}
  - mode: cruise
    until: {duration_s: 53.376}
sensors:
  tachometers:
  - {wheelset: 0, pulses_per_rev: 191, tooth_error_sigma_rad: 0.000165}
  - {wheelset: 1, pulses_per_rev: 191, tooth_error_sigma_rad: 0.000165}
  imu: {latency_s: 0.00697, accel_noise_density_mps2_per_rthz: 0.003999, accel_bias_turn_on_sigma_mps2: 0.1322,
    accel_bias_random_walk_mps2_per_rts: 0.000227, gyro_noise_density_rps_per_rthz: 5.911e-07, gyro_bias_turn_on_sigma_rps: 0.01383,
    gyro_bias_random_walk_rps_per_rts: 8.502e-08}
  faults:
  - {sensor: imu, kind: outage, from_s: 119.3, until_s: 121.7}
  can:
    faults:
    - {kind: babble, from_s: 33.03, until_s: 40.44}
firmware:
  cycle_ms: 10.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.86257
  wheel_diameter_tolerance: 0.173
  timer_start_us: 4197593649
