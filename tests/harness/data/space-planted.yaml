# A small space for the planted-defect test (tests/harness/test_falsify.py, "the planted
# defect"): good adhesion, no faults, the longitudinal model, short runs; balises in half
# of the runs (the defect needs one passed above 216 km/h).
name: planted
seed: 3
search: {random_share: 0.3, batch: 2, objective: distance.ins_git}
shrink: {max_counterexamples: 1, budget: 6}
bounds: {max_drive_s: 30}
vehicle: {full3d_share: 0, trailing_mass_kg: [0, 0], trailing_brake_decel_mps2: [0, 0]}
driver:
  initial_speed_kmh: [0, 350]
  phases: [1, 3]
  modes: [traction, cruise, coast, brake]
  duration_s: [2, 15]
adhesion: {zones: [1, 1], models: [polach], mu: [0.3, 0.4]}
gradient: {zones: [1, 1], permille: [0, 0]}
balises: {share: 0.5, spacing_m: [500, 3000], first_m: [100, 1500], accuracy_m: [1, 1]}
wheels: {configured_diameter_m: [0.92, 0.92], tolerance: [0.01, 0.01], edge_share: 0}
tachometers: {pairs: ["0-3"], pulses_per_rev: [200, 200], tooth_error_sigma_rad: [0, 0]}
radar: {share: 0}
gnss: {share: 0}
faults: {count: [0, 0]}
can_faults: {count: [0, 0]}
firmware: {cycle_ms: [10], timer_start: [zero]}
