# Golden vector: tachometer 1 loses 5 % of its pulses from 3 s.
# Nominal running in good adhesion (traction from 80 km/h 2 s, cruise 6 s, coast 2 s);
# both algorithms.
name: fault-pulse-loss
seed: 113
max_duration_s: 60
vehicle: {preset: hs-bobo}
train: {trailing_mass_kg: 300000, trailing_brake_decel_mps2: 0.9}
track:
  length_m: 3000
  adhesion: [{from_m: 0, mu: 0.30}]

driver:
  initial_speed_kmh: 80
  phases:
    - {mode: traction, effort: 1.0, until: {duration_s: 2}}
    - {mode: cruise, until: {duration_s: 6}}
    - {mode: coast, until: {duration_s: 2}}
sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 100}
    - {wheelset: 3, pulses_per_rev: 100}
  imu: {rate_hz: 100}
  faults:
    - {sensor: tacho1, kind: missing_pulses, probability: 0.05, from_s: 3.0}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
