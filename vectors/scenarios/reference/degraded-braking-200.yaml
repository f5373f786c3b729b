# Reference case 1 (plant.md): braking in degraded adhesion from 200 km/h on a straight,
# level track without irregularities, full 3D model: brief coasting, then braking at
# demand 0.8 to a stop (about 3 km) with mu = 0.05 under every wheel. Mirrors
# vectors/scenarios/degraded-braking-200.yaml (the longitudinal model's run).
name: ref-degraded-braking-200
seed: 2
max_duration_s: 300

vehicle:
  preset: hs-bobo
  model: full3d

track:
  length_m: 5000
  horizontal:
    - {kind: straight, length_m: 5000}
  adhesion:
    - {from_m: 0, mu: 0.05}

driver:
  initial_speed_kmh: 200
  phases:
    - {mode: coast, until: {duration_s: 3}}
    - {mode: brake, demand: 0.8, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 3}}

sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 200}
    - {wheelset: 3, pulses_per_rev: 200}
  radar: {}

firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
