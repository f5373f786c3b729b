# Reference case 4 (plant.md): a straight of 20 km with +-30 permille gradients joined by
# vertical curves (radius 15 000 m) and mixed adhesion (good and degraded stretches
# alternating, Polach mu 0.30 / 0.06, one energy-model stretch), balise groups every 2 km;
# full 3D model, hs-bobo with a trailing train. Run up from 100 km/h, cruise at 160 km/h,
# brake to a stop near the end. The RTF benchmark of issue #3 (plant.rtf.full3d) runs it.
name: ref-mixed-20km
seed: 4
max_duration_s: 900

vehicle:
  preset: hs-bobo
  model: full3d

train:
  trailing_mass_kg: 200000
  trailing_davis: {a_N: 3000, b_N_per_mps: 50, c_N_per_mps2: 4}
  trailing_brake_decel_mps2: 0.8

track:
  length_m: 20000
  horizontal:
    - {kind: straight, length_m: 20000}
  vertical:
    - {station_m: 0, permille: 0}
    - {station_m: 2000, permille: 30, vertical_radius_m: 15000}
    - {station_m: 5000, permille: 0, vertical_radius_m: 15000}
    - {station_m: 7000, permille: -30, vertical_radius_m: 15000}
    - {station_m: 10000, permille: 0, vertical_radius_m: 15000}
    - {station_m: 12000, permille: 30, vertical_radius_m: 15000}
    - {station_m: 14000, permille: 0, vertical_radius_m: 15000}
    - {station_m: 15500, permille: -30, vertical_radius_m: 15000}
    - {station_m: 17500, permille: 0, vertical_radius_m: 15000}
  adhesion:
    - {from_m: 0, mu: 0.30}
    - {from_m: 3000, mu: 0.06}
    - {from_m: 4500, mu: 0.30}
    - {from_m: 8000, mu: 0.06}
    - {from_m: 9000, mu: 0.30}
    - {from_m: 13000, model: energy, mu_d: 0.06, mu_r: 0.28}
    - {from_m: 14500, mu: 0.30}
    - {from_m: 18500, mu: 0.06}
  balises:
    - {position_m: 1000, group_id: 1}
    - {position_m: 3000, group_id: 2}
    - {position_m: 5000, group_id: 3}
    - {position_m: 7000, group_id: 4}
    - {position_m: 9000, group_id: 5}
    - {position_m: 11000, group_id: 6}
    - {position_m: 13000, group_id: 7}
    - {position_m: 15000, group_id: 8}
    - {position_m: 17000, group_id: 9}
    - {position_m: 19000, group_id: 10}

driver:
  initial_speed_kmh: 100
  phases:
    - {mode: traction, effort: 1.0, until: {speed_kmh: 160}}
    - {mode: cruise, until: {distance_m: 17800}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 3}}

sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 200}
    - {wheelset: 3, pulses_per_rev: 200}
  radar: {}

firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
