# Golden vector: irregular track on the full 3D plant. Straight level track with ERRI B176
# low-level alignment and vertical irregularities (sum of cosines, seeded), cruising at
# 160 km/h for 10 s; both algorithms, default IMU.
name: irregular
seed: 112
max_duration_s: 10
vehicle: {preset: hs-bobo, model: full3d}
track:
  length_m: 1000
  adhesion: [{from_m: 0, mu: 0.30}]
  irregularities:
    alignment: {kind: psd, level: low, n_components: 300}
    vertical: {kind: psd, level: low, n_components: 300}
driver:
  initial_speed_kmh: 160
  phases:
    - {mode: cruise, until: {duration_s: 10}}
sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 100}
    - {wheelset: 3, pulses_per_rev: 100}
  imu: {rate_hz: 100}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
