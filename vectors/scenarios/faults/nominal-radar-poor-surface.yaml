# Fault scenario (issue #6, 'Done when'): nominal with Doppler radar fitted; the beam crosses standing water, slab and snow.
# Both algorithms; required: interval containment 1.0 and the matching status flags
# (tests/e2e/test_firmware_faults.py).
name: nominal-radar-poor-surface
seed: 1
max_duration_s: 600
vehicle: {preset: hs-bobo}
train:
  trailing_mass_kg: 300000
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
  trailing_brake_decel_mps2: 0.9
track:
  length_m: 9000
  gradient:
  - {from_m: 0, permille: 0}
  adhesion:
  - {from_m: 0, mu: 0.3}
  radar_surface:
  - {from_m: 0.0, surface: ballast}
  - {from_m: 1500.0, surface: water}
  - {from_m: 2500.0, surface: ballast}
  - {from_m: 4000.0, surface: slab}
  - {from_m: 5500.0, surface: ballast}
  - {from_m: 6300.0, surface: snow}
  - {from_m: 7000.0, surface: ballast}
driver:
  initial_speed_kmh: 0
  phases:
  - mode: traction
    effort: 1.0
    until: {speed_kmh: 160}
  - mode: cruise
    until: {distance_m: 6000}
  - mode: brake
    demand: 0.8
    until: {standstill: true}
  - mode: hold
    until: {duration_s: 5}
sensors:
  tachometers:
  - {wheelset: 0, pulses_per_rev: 200}
  - {wheelset: 3, pulses_per_rev: 200}
  imu: {rate_hz: 200}
  can: {bitrate_bps: 500000}
  radar: {}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
  wheel_diameter_tolerance: 0.01
  timer_start_us: 0
