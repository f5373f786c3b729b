# Fault scenario (issue #6, 'Done when'): degraded-braking-200 with Doppler radar fitted; the beam crosses standing water, slab and snow.
# Both algorithms; required: interval containment 1.0 and the matching status flags
# (tests/e2e/test_firmware_faults.py).
name: degraded-braking-200-radar-poor-surface
seed: 2
max_duration_s: 300
vehicle: {preset: hs-bobo}
track:
  length_m: 5000
  adhesion:
  - {from_m: 0, mu: 0.05}
  radar_surface:
  - {from_m: 0.0, surface: ballast}
  - {from_m: 800.0, surface: water}
  - {from_m: 1400.0, surface: ballast}
  - {from_m: 2000.0, surface: slab}
  - {from_m: 2600.0, surface: snow}
  - {from_m: 3000.0, surface: ballast}
driver:
  initial_speed_kmh: 200
  phases:
  - mode: coast
    until: {duration_s: 3}
  - mode: brake
    demand: 0.8
    until: {standstill: true}
  - mode: hold
    until: {duration_s: 3}
sensors:
  tachometers:
  - {wheelset: 0, pulses_per_rev: 200}
  - {wheelset: 3, pulses_per_rev: 200}
  radar: {}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
