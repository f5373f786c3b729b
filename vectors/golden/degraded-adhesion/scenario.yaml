# Golden vector: full braking from 80 km/h onto a low-adhesion zone (mu 0.05 from 50 m):
# the wheels slide; whatever wheel-slide protection the vehicle preset has acts (6 s).
name: degraded-adhesion
seed: 103
max_duration_s: 60
vehicle: {preset: hs-bobo}
train: {trailing_mass_kg: 300000, trailing_brake_decel_mps2: 0.9}
track:
  length_m: 2000
  adhesion: [{from_m: 0, mu: 0.30}, {from_m: 50, mu: 0.05}]
driver:
  initial_speed_kmh: 80
  phases:
    - {mode: brake, demand: 1.0, until: {duration_s: 6}}
sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 100}
    - {wheelset: 3, pulses_per_rev: 100}
  imu: {rate_hz: 100}
expected:
  scmt:
    verdict: fail
    figures: [interval.max_halfwidth_ratio]
    reason: "SCMT holds the speed and distance edges it dead-reckoned through the braking
      while the braking lasts (a wheel taken back may slide with the others): its interval
      is 1.13 times the half-width limit here (issue #15, scmt_brake_hold)"
