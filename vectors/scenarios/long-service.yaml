# Long service (issue #9, tests/e2e/test_long_run.py): 3 hours of simulated service on the
# longitudinal plant - 12 station-to-station legs (start, run up, cruise, coast, brake to a
# stop, dwell) over a hilly line, with CAN faults (lost, corrupt, jitter) in windows. The
# firmware's 32-bit microsecond timer starts 3000 s before it wraps: it wraps at t = 3000 s
# (at speed) and t = 7294.967296 s, twice in the run. Balise groups every 5 km (2.5 km,
# 7.5 km, ...; 45 of them are passed). Two reversals: after the stops of legs 2 and 7, both
# on a rising gradient (8 permille at ~42.8 km, 5 permille at ~137.5 km), the driver
# releases the brake for 12 s and the train rolls back, then brakes to a stop again.
name: long-service
seed: 9009
max_duration_s: 11000
vehicle: {preset: hs-bobo}
train:
  trailing_mass_kg: 300000
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
  trailing_brake_decel_mps2: 0.9
track:
  length_m: 400000
  gradient:
    - {from_m: 0, permille: 0}
    - {from_m: 20000, permille: 8}
    - {from_m: 45000, permille: -6}
    - {from_m: 80000, permille: 0}
    - {from_m: 120000, permille: 5}
    - {from_m: 140000, permille: -10}
    - {from_m: 170000, permille: 0}
  adhesion:
    - {from_m: 0, mu: 0.30}
    - {from_m: 60000, mu: 0.12}
    - {from_m: 65000, mu: 0.30}
  balises:
    - {position_m: 2500, group_id: 1}
    - {position_m: 7500, group_id: 2}
    - {position_m: 12500, group_id: 3}
    - {position_m: 17500, group_id: 4}
    - {position_m: 22500, group_id: 5}
    - {position_m: 27500, group_id: 6}
    - {position_m: 32500, group_id: 7}
    - {position_m: 37500, group_id: 8}
    - {position_m: 42500, group_id: 9}
    - {position_m: 47500, group_id: 10}
    - {position_m: 52500, group_id: 11}
    - {position_m: 57500, group_id: 12}
    - {position_m: 62500, group_id: 13}
    - {position_m: 67500, group_id: 14}
    - {position_m: 72500, group_id: 15}
    - {position_m: 77500, group_id: 16}
    - {position_m: 82500, group_id: 17}
    - {position_m: 87500, group_id: 18}
    - {position_m: 92500, group_id: 19}
    - {position_m: 97500, group_id: 20}
    - {position_m: 102500, group_id: 21}
    - {position_m: 107500, group_id: 22}
    - {position_m: 112500, group_id: 23}
    - {position_m: 117500, group_id: 24}
    - {position_m: 122500, group_id: 25}
    - {position_m: 127500, group_id: 26}
    - {position_m: 132500, group_id: 27}
    - {position_m: 137500, group_id: 28}
    - {position_m: 142500, group_id: 29}
    - {position_m: 147500, group_id: 30}
    - {position_m: 152500, group_id: 31}
    - {position_m: 157500, group_id: 32}
    - {position_m: 162500, group_id: 33}
    - {position_m: 167500, group_id: 34}
    - {position_m: 172500, group_id: 35}
    - {position_m: 177500, group_id: 36}
    - {position_m: 182500, group_id: 37}
    - {position_m: 187500, group_id: 38}
    - {position_m: 192500, group_id: 39}
    - {position_m: 197500, group_id: 40}
    - {position_m: 202500, group_id: 41}
    - {position_m: 207500, group_id: 42}
    - {position_m: 212500, group_id: 43}
    - {position_m: 217500, group_id: 44}
    - {position_m: 222500, group_id: 45}
driver:
  initial_speed_kmh: 0
  phases:
    # leg 1
    - {mode: traction, effort: 1.0, until: {speed_kmh: 120}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # leg 2
    - {mode: traction, effort: 1.0, until: {speed_kmh: 140}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # reversal: released on the rising gradient, the train rolls back, then stops
    - {mode: coast, until: {duration_s: 12}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 10}}
    # leg 3
    - {mode: traction, effort: 1.0, until: {speed_kmh: 100}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # leg 4
    - {mode: traction, effort: 1.0, until: {speed_kmh: 140}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # leg 5
    - {mode: traction, effort: 1.0, until: {speed_kmh: 80}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # leg 6
    - {mode: traction, effort: 1.0, until: {speed_kmh: 140}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # leg 7
    - {mode: traction, effort: 1.0, until: {speed_kmh: 120}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # reversal: released on the rising gradient, the train rolls back, then stops
    - {mode: coast, until: {duration_s: 12}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 10}}
    # leg 8
    - {mode: traction, effort: 1.0, until: {speed_kmh: 60}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # leg 9
    - {mode: traction, effort: 1.0, until: {speed_kmh: 140}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # leg 10
    - {mode: traction, effort: 1.0, until: {speed_kmh: 100}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # leg 11
    - {mode: traction, effort: 1.0, until: {speed_kmh: 140}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    # leg 12
    - {mode: traction, effort: 1.0, until: {speed_kmh: 120}}
    - {mode: cruise, until: {duration_s: 420}}
    - {mode: coast, until: {duration_s: 60}}
    - {mode: brake, demand: 0.7, until: {standstill: true}}
    - {mode: hold, until: {duration_s: 90}}
    - {mode: hold, until: {time_s: 10800}}
sensors:
  tachometers:
    - {wheelset: 0, pulses_per_rev: 200}
    - {wheelset: 3, pulses_per_rev: 200}
  imu: {rate_hz: 100}
  can:
    bitrate_bps: 500000
    faults:
      - {kind: lost, from_s: 1200, until_s: 1260, probability: 0.5}
      - {kind: corrupt, from_s: 4000, until_s: 4100, probability: 0.2}
      - {kind: jitter, from_s: 6000, until_s: 6300, max_jitter_ms: 5.0}
      - {kind: lost, from_s: 9000, until_s: 9030, probability: 1.0}
firmware:
  cycle_ms: 10
  algorithms: [scmt, ins_git]
  wheel_diameter_tolerance: 0.01
  timer_start_us: 1294967296
