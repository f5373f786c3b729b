# Golden vector: a curve on the full 3D plant. 100 m straight, 150 m clothoid into a left
# curve of 1000 m radius with 100 mm cant, 200 m into the circular curve, cruising at
# 160 km/h (about 10 s); both algorithms, default IMU.
name: curve
seed: 111
max_duration_s: 30
vehicle: {preset: hs-bobo, model: full3d}
track:
  length_m: 600
  horizontal:
    - {kind: straight, length_m: 100}
    - {kind: clothoid, length_m: 150, radius_m: 1000, cant_mm: 100}
    - {kind: circular, length_m: 350, radius_m: 1000, cant_mm: 100}
  adhesion: [{from_m: 0, mu: 0.30}]
driver:
  initial_speed_kmh: 160
  phases:
    - {mode: cruise, until: {distance_m: 450}}
sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 100}
    - {wheelset: 3, pulses_per_rev: 100}
  imu: {rate_hz: 100}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
