# Fault campaign (issue #7): every injectable fault x two severities x three start times
# x good and degraded adhesion, SCMT and INS/GIT: 19 fault kinds x 2 x 3 x 2 = 228 runs.
# - sensor faults (sensors.faults, docs/interfaces.md "Sensor faults"): tachometer
#   missing/extra pulses, dead channel, dead, stuck, noise burst; IMU outage and bias
#   step; radar outage, dropout, bias step (scale); BTM missed balise; GNSS outage and
#   dropout. Mild: a 2 s window (or a low probability / small bias / low rate); severe:
#   from the start time to the end of the run (and the highest probability, bias, rate).
# - CAN bus faults (sensors.can.faults): lost, corrupt, duplicate, jitter, babble, mild
#   and severe, from the start time to the end of the run.
# - start times t = 1 s (cruise at 80 km/h), 4 s (braking begins at 3 s), 8 s (braking);
#   adhesion mu 0.08 (degraded, WSP active) and 0.30 (good).
# Base scenario: scenarios/fault-sensors.yaml. Run ids: <sensor>-<kind>-<severity>.t=<s>.mu=<mu>.
# Listed run by run: a matrix key applies to every run, and CAN and sensor faults have
# different keys (only the adhesion is a matrix axis).
# Run it with: odosil campaign vectors/campaigns/faults.yaml --out out/faults --workers 2
name: faults
seed: 5005
runs:
  - id: tacho0-missing_pulses-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "missing_pulses", "from_s": 1.0, "until_s": 3.0, "probability": 0.1}]}
  - id: tacho0-missing_pulses-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "missing_pulses", "from_s": 4.0, "until_s": 6.0, "probability": 0.1}]}
  - id: tacho0-missing_pulses-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "missing_pulses", "from_s": 8.0, "until_s": 10.0, "probability": 0.1}]}
  - id: tacho0-missing_pulses-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "missing_pulses", "from_s": 1.0, "probability": 1.0}]}
  - id: tacho0-missing_pulses-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "missing_pulses", "from_s": 4.0, "probability": 1.0}]}
  - id: tacho0-missing_pulses-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "missing_pulses", "from_s": 8.0, "probability": 1.0}]}
  - id: tacho0-extra_pulses-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "extra_pulses", "from_s": 1.0, "until_s": 3.0, "probability": 0.1}]}
  - id: tacho0-extra_pulses-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "extra_pulses", "from_s": 4.0, "until_s": 6.0, "probability": 0.1}]}
  - id: tacho0-extra_pulses-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "extra_pulses", "from_s": 8.0, "until_s": 10.0, "probability": 0.1}]}
  - id: tacho0-extra_pulses-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "extra_pulses", "from_s": 1.0, "probability": 1.0}]}
  - id: tacho0-extra_pulses-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "extra_pulses", "from_s": 4.0, "probability": 1.0}]}
  - id: tacho0-extra_pulses-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "extra_pulses", "from_s": 8.0, "probability": 1.0}]}
  - id: tacho0-dead_channel-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead_channel", "from_s": 1.0, "until_s": 3.0, "channel": 0}]}
  - id: tacho0-dead_channel-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead_channel", "from_s": 4.0, "until_s": 6.0, "channel": 0}]}
  - id: tacho0-dead_channel-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead_channel", "from_s": 8.0, "until_s": 10.0, "channel": 0}]}
  - id: tacho0-dead_channel-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead_channel", "from_s": 1.0, "channel": 1}]}
  - id: tacho0-dead_channel-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead_channel", "from_s": 4.0, "channel": 1}]}
  - id: tacho0-dead_channel-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead_channel", "from_s": 8.0, "channel": 1}]}
  - id: tacho0-dead-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead", "from_s": 1.0, "until_s": 3.0}]}
  - id: tacho0-dead-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead", "from_s": 4.0, "until_s": 6.0}]}
  - id: tacho0-dead-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead", "from_s": 8.0, "until_s": 10.0}]}
  - id: tacho0-dead-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead", "from_s": 1.0}]}
  - id: tacho0-dead-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead", "from_s": 4.0}]}
  - id: tacho0-dead-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho0", "kind": "dead", "from_s": 8.0}]}
  - id: tacho1-stuck-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "stuck", "from_s": 1.0, "until_s": 3.0}]}
  - id: tacho1-stuck-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "stuck", "from_s": 4.0, "until_s": 6.0}]}
  - id: tacho1-stuck-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "stuck", "from_s": 8.0, "until_s": 10.0}]}
  - id: tacho1-stuck-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "stuck", "from_s": 1.0}]}
  - id: tacho1-stuck-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "stuck", "from_s": 4.0}]}
  - id: tacho1-stuck-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "stuck", "from_s": 8.0}]}
  - id: tacho1-noise_burst-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "noise_burst", "from_s": 1.0, "until_s": 3.0, "rate_hz": 200.0}]}
  - id: tacho1-noise_burst-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "noise_burst", "from_s": 4.0, "until_s": 6.0, "rate_hz": 200.0}]}
  - id: tacho1-noise_burst-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "noise_burst", "from_s": 8.0, "until_s": 10.0, "rate_hz": 200.0}]}
  - id: tacho1-noise_burst-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "noise_burst", "from_s": 1.0, "rate_hz": 5000.0}]}
  - id: tacho1-noise_burst-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "noise_burst", "from_s": 4.0, "rate_hz": 5000.0}]}
  - id: tacho1-noise_burst-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "tacho1", "kind": "noise_burst", "from_s": 8.0, "rate_hz": 5000.0}]}
  - id: imu-outage-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "outage", "from_s": 1.0, "until_s": 3.0}]}
  - id: imu-outage-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "outage", "from_s": 4.0, "until_s": 6.0}]}
  - id: imu-outage-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "outage", "from_s": 8.0, "until_s": 10.0}]}
  - id: imu-outage-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "outage", "from_s": 1.0}]}
  - id: imu-outage-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "outage", "from_s": 4.0}]}
  - id: imu-outage-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "outage", "from_s": 8.0}]}
  - id: imu-bias_step-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "bias_step", "from_s": 1.0, "until_s": 3.0, "accel_bias_mps2": [0.05, 0.0, 0.0], "gyro_bias_rps": [0.0, 0.0, 0.001]}]}
  - id: imu-bias_step-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "bias_step", "from_s": 4.0, "until_s": 6.0, "accel_bias_mps2": [0.05, 0.0, 0.0], "gyro_bias_rps": [0.0, 0.0, 0.001]}]}
  - id: imu-bias_step-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "bias_step", "from_s": 8.0, "until_s": 10.0, "accel_bias_mps2": [0.05, 0.0, 0.0], "gyro_bias_rps": [0.0, 0.0, 0.001]}]}
  - id: imu-bias_step-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "bias_step", "from_s": 1.0, "accel_bias_mps2": [0.5, 0.0, 0.0], "gyro_bias_rps": [0.0, 0.0, 0.01]}]}
  - id: imu-bias_step-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "bias_step", "from_s": 4.0, "accel_bias_mps2": [0.5, 0.0, 0.0], "gyro_bias_rps": [0.0, 0.0, 0.01]}]}
  - id: imu-bias_step-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "imu", "kind": "bias_step", "from_s": 8.0, "accel_bias_mps2": [0.5, 0.0, 0.0], "gyro_bias_rps": [0.0, 0.0, 0.01]}]}
  - id: radar-outage-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "outage", "from_s": 1.0, "until_s": 3.0}]}
  - id: radar-outage-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "outage", "from_s": 4.0, "until_s": 6.0}]}
  - id: radar-outage-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "outage", "from_s": 8.0, "until_s": 10.0}]}
  - id: radar-outage-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "outage", "from_s": 1.0}]}
  - id: radar-outage-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "outage", "from_s": 4.0}]}
  - id: radar-outage-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "outage", "from_s": 8.0}]}
  - id: radar-dropout-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "dropout", "from_s": 1.0, "until_s": 3.0, "probability": 0.3}]}
  - id: radar-dropout-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "dropout", "from_s": 4.0, "until_s": 6.0, "probability": 0.3}]}
  - id: radar-dropout-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "dropout", "from_s": 8.0, "until_s": 10.0, "probability": 0.3}]}
  - id: radar-dropout-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "dropout", "from_s": 1.0, "probability": 1.0}]}
  - id: radar-dropout-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "dropout", "from_s": 4.0, "probability": 1.0}]}
  - id: radar-dropout-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "dropout", "from_s": 8.0, "probability": 1.0}]}
  - id: radar-bias_step-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "bias_step", "from_s": 1.0, "until_s": 3.0, "scale_error": 0.02}]}
  - id: radar-bias_step-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "bias_step", "from_s": 4.0, "until_s": 6.0, "scale_error": 0.02}]}
  - id: radar-bias_step-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "bias_step", "from_s": 8.0, "until_s": 10.0, "scale_error": 0.02}]}
  - id: radar-bias_step-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "bias_step", "from_s": 1.0, "scale_error": 0.2}]}
  - id: radar-bias_step-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "bias_step", "from_s": 4.0, "scale_error": 0.2}]}
  - id: radar-bias_step-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "radar", "kind": "bias_step", "from_s": 8.0, "scale_error": 0.2}]}
  - id: btm-missed_balise-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "btm", "kind": "missed_balise", "from_s": 1.0, "until_s": 3.0, "probability": 0.5}]}
  - id: btm-missed_balise-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "btm", "kind": "missed_balise", "from_s": 4.0, "until_s": 6.0, "probability": 0.5}]}
  - id: btm-missed_balise-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "btm", "kind": "missed_balise", "from_s": 8.0, "until_s": 10.0, "probability": 0.5}]}
  - id: btm-missed_balise-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "btm", "kind": "missed_balise", "from_s": 1.0, "probability": 1.0}]}
  - id: btm-missed_balise-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "btm", "kind": "missed_balise", "from_s": 4.0, "probability": 1.0}]}
  - id: btm-missed_balise-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "btm", "kind": "missed_balise", "from_s": 8.0, "probability": 1.0}]}
  - id: gnss-outage-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "outage", "from_s": 1.0, "until_s": 3.0}]}
  - id: gnss-outage-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "outage", "from_s": 4.0, "until_s": 6.0}]}
  - id: gnss-outage-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "outage", "from_s": 8.0, "until_s": 10.0}]}
  - id: gnss-outage-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "outage", "from_s": 1.0}]}
  - id: gnss-outage-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "outage", "from_s": 4.0}]}
  - id: gnss-outage-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "outage", "from_s": 8.0}]}
  - id: gnss-dropout-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "dropout", "from_s": 1.0, "until_s": 3.0, "probability": 0.3}]}
  - id: gnss-dropout-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "dropout", "from_s": 4.0, "until_s": 6.0, "probability": 0.3}]}
  - id: gnss-dropout-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "dropout", "from_s": 8.0, "until_s": 10.0, "probability": 0.3}]}
  - id: gnss-dropout-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "dropout", "from_s": 1.0, "probability": 1.0}]}
  - id: gnss-dropout-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "dropout", "from_s": 4.0, "probability": 1.0}]}
  - id: gnss-dropout-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.faults": [{"sensor": "gnss", "kind": "dropout", "from_s": 8.0, "probability": 1.0}]}
  - id: can-lost-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "lost", "from_s": 1.0, "probability": 0.2}]}
  - id: can-lost-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "lost", "from_s": 4.0, "probability": 0.2}]}
  - id: can-lost-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "lost", "from_s": 8.0, "probability": 0.2}]}
  - id: can-lost-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "lost", "from_s": 1.0, "probability": 1.0}]}
  - id: can-lost-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "lost", "from_s": 4.0, "probability": 1.0}]}
  - id: can-lost-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "lost", "from_s": 8.0, "probability": 1.0}]}
  - id: can-corrupt-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "corrupt", "from_s": 1.0, "probability": 0.2}]}
  - id: can-corrupt-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "corrupt", "from_s": 4.0, "probability": 0.2}]}
  - id: can-corrupt-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "corrupt", "from_s": 8.0, "probability": 0.2}]}
  - id: can-corrupt-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "corrupt", "from_s": 1.0, "probability": 1.0}]}
  - id: can-corrupt-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "corrupt", "from_s": 4.0, "probability": 1.0}]}
  - id: can-corrupt-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "corrupt", "from_s": 8.0, "probability": 1.0}]}
  - id: can-duplicate-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "duplicate", "from_s": 1.0, "probability": 0.2}]}
  - id: can-duplicate-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "duplicate", "from_s": 4.0, "probability": 0.2}]}
  - id: can-duplicate-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "duplicate", "from_s": 8.0, "probability": 0.2}]}
  - id: can-duplicate-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "duplicate", "from_s": 1.0, "probability": 1.0}]}
  - id: can-duplicate-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "duplicate", "from_s": 4.0, "probability": 1.0}]}
  - id: can-duplicate-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "duplicate", "from_s": 8.0, "probability": 1.0}]}
  - id: can-jitter-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "jitter", "from_s": 1.0, "max_jitter_ms": 2.0}]}
  - id: can-jitter-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "jitter", "from_s": 4.0, "max_jitter_ms": 2.0}]}
  - id: can-jitter-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "jitter", "from_s": 8.0, "max_jitter_ms": 2.0}]}
  - id: can-jitter-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "jitter", "from_s": 1.0, "max_jitter_ms": 20.0}]}
  - id: can-jitter-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "jitter", "from_s": 4.0, "max_jitter_ms": 20.0}]}
  - id: can-jitter-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "jitter", "from_s": 8.0, "max_jitter_ms": 20.0}]}
  - id: can-babble-mild.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "babble", "from_s": 1.0, "babble_id": 2047, "babble_dlc": 0}]}
  - id: can-babble-mild.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "babble", "from_s": 4.0, "babble_id": 2047, "babble_dlc": 0}]}
  - id: can-babble-mild.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "babble", "from_s": 8.0, "babble_id": 2047, "babble_dlc": 0}]}
  - id: can-babble-severe.t=1
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "babble", "from_s": 1.0, "babble_id": 0, "babble_dlc": 8}]}
  - id: can-babble-severe.t=4
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "babble", "from_s": 4.0, "babble_id": 0, "babble_dlc": 8}]}
  - id: can-babble-severe.t=8
    scenario: scenarios/fault-sensors.yaml
    overrides: {"sensors.can.faults": [{"kind": "babble", "from_s": 8.0, "babble_id": 0, "babble_dlc": 8}]}
matrix:
  track.adhesion.0.mu: [0.08, 0.30]    # degraded and good adhesion
