# Base of the fault campaign (faults.yaml): cruise 3 s at 80 km/h, then service braking
# (demand 0.7) to a stop, about 25 s and 350 m. Every sensor the plant can inject a fault
# into is fitted: two tachometers, the IMU (always), a Doppler radar, a GNSS receiver and
# a balise group every 50 m (for the BTM). SCMT and INS/GIT both run. The campaign sets
# the adhesion and one fault (sensors.faults or sensors.can.faults) per run.
name: fault-sensors
seed: 1
max_duration_s: 120
vehicle: {preset: hs-bobo}
train: {trailing_mass_kg: 300000, trailing_brake_decel_mps2: 0.9}
track:
  length_m: 6000
  adhesion: [{from_m: 0, mu: 0.30}]
  balises:
    - {position_m: 50, group_id: 1}
    - {position_m: 100, group_id: 2}
    - {position_m: 150, group_id: 3}
    - {position_m: 200, group_id: 4}
    - {position_m: 250, group_id: 5}
    - {position_m: 300, group_id: 6}
    - {position_m: 350, group_id: 7}
    - {position_m: 400, group_id: 8}
driver:
  initial_speed_kmh: 80
  phases:
    - {mode: cruise, until: {duration_s: 3}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 100}
    - {wheelset: 3, pulses_per_rev: 100}
  radar: {}
  gnss: {}
firmware:
  algorithms: [scmt, ins_git]
