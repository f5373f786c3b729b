"""Scenario files: schema, validation, and conversion to the binaries' inputs.

A scenario is one YAML file in user units (the unit is in each key's name:
``speed_kmh``, ``length_m``, ``permille`` ...). :func:`load_scenario` validates all of it
before anything runs, collecting every problem with its key path, resolves the vehicle
preset (``plant/vehicles/<preset>.yaml``) with its overrides, and returns a
:class:`Scenario`. :func:`plant_input` and :func:`firmware_params` turn it into the
plant input JSON and the firmware parameter file of docs/interfaces.md.

The schema below is the single source of the keys: the validator walks it and
``odosil scenario-reference`` writes docs/scenario-reference.md from it.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from odosil import __version__, paths
from odosil.errors import InputError, InputErrors, describe
from odosil.limits import (CYCLE_MS, FLANK_ERROR, PULSES_PER_REV, SPEED_MPS, TACHO_COUNT,
    TIMER_START_US, WHEEL_DIAMETER_M, WHEEL_DIAMETER_TOLERANCE)
from odosil.scenario import sensor_faults as sf, track3d
from odosil.scenario.can_faults import FAULTS as CAN_FAULTS, check_faults, plant_faults
from odosil.schema import (ABSENT, Field, MAX_LIST_ITEMS, REQUIRED, Validator,
    constraint_text, default_text, fpath, text_problem, type_text, walk)

__all__ = ["ALGORITHMS", "EXPECTED", "PHASE_MODES", "REVERSAL_UNTIL_KEYS", "ADHESION_MODELS",
           "UNTIL_KEYS", "CAN_BITRATES", "KMH_PER_MPS", "MAX_SPEED_KMH", "TACHO_MAX",
           "DAVIS", "WHEELSET", "ANTI_SLIP", "TRACTION", "WSP", "BRAKE", "VEHICLE",
           "ZONE_GRADIENT", "ZONE_ADHESION", "UNTIL", "PHASE", "TACHO", "SCENARIO",
           "MAX_YAML_BYTES", "MAX_YAML_DEPTH", "read_yaml", "deep_merge", "set_dotted",
           "INCLUDE_KEY", "INCLUDE_DOC", "MAX_INCLUDE_DEPTH", "read_with_includes",
           "Scenario", "load_scenario", "preset_names", "STREAM_BYTES_PER_CYCLE",
           "STREAM_BYTES_PER_TACHO_CYCLE", "STREAM_BYTES_PER_CAN_FRAME",
           "STREAM_BYTES_PER_EDGE", "EDGE_MARGIN", "V_WHEEL_MAX_MPS", "MAX_STREAM_BYTES",
           "max_stream_bytes", "estimate_stream_bytes", "bytes_text", "plant_input",
           "plant_input_json", "configured_diameters", "PLANT_FLANK_CLIP",
           "tooth_error_max_rad", "plant_tachometer", "configured_flank_errors",
           "firmware_params", "unit_of", "key_table", "FREE_SPACE_TEXT", "reference_lines"]

ALGORITHMS = ("scmt", "ins_git")
PHASE_MODES = ("traction", "cruise", "coast", "brake", "emergency", "hold", "reversal")
# A reversal holds the brake once the handle has flipped: a speed or a position is never reached.
REVERSAL_UNTIL_KEYS = ("duration_s", "time_s", "standstill")
ADHESION_MODELS = ("polach", "energy", "hysteretic")
UNTIL_KEYS = ("speed_kmh", "distance_m", "time_s", "duration_s", "standstill")
CAN_BITRATES = (125000, 250000, 500000, 1000000)
KMH_PER_MPS = 3.6
MAX_SPEED_KMH = SPEED_MPS.hi * KMH_PER_MPS    # ODO_CFG_V_MAX_MPS, 125 m/s (odosil.limits)
TACHO_MAX = TACHO_COUNT  # ODO_TACHO_MAX of firmware/include/odo/odo.h (odosil.limits)


def _f(doc: str, default: Any = REQUIRED, **kw: Any) -> Field:
    return Field("float", doc, default, **kw)


def _map(doc: str, fields: dict[str, Field], default: Any = None) -> Field:
    return Field("map", doc, {} if default is None else default, fields=fields)


# ---- vehicle (the preset files, and the keys an override may change) ------------------
DAVIS = {
    "a_N": _f("Davis resistance, constant term", minimum=0),
    "b_N_per_mps": _f("Davis resistance, term in speed", minimum=0),
    "c_N_per_mps2": _f("Davis resistance, term in speed squared", minimum=0),
}
WHEELSET = Field("map", "one wheelset, leading first", REQUIRED, fields={
    "wheel_diameter_m": _f("true rolling diameter (the firmware's configured diameter defaults to it: the same range)", **WHEEL_DIAMETER_M.bounds()),
    "inertia_kgm2": _f("polar moment of inertia of the wheelset",
                       minimum=0, exclusive_minimum=True),
    "powered": Field("bool", "driven by a traction motor"),
    "braked": Field("bool", "has a brake"),
})
_POS = {"minimum": 0, "exclusive_minimum": True}
# The plant's own bounds (plant/src/input_*.cpp), checked here first so that a problem names
# the scenario's key (tests/harness/test_harness_checks_plant_limits_first.py).
_PERIOD = {"minimum": 1e-4, "maximum": 1.0}           # controller sample periods
_LAG = {"minimum": 1e-3, "maximum": 100.0}            # first-order time constants
_VALVE = {"minimum": 1e-4, "maximum": 10.0}           # EVR, EVS valve lags
ANTI_SLIP = {
    "control_period_s": _f("sample period of the anti-slip controller", **_PERIOD),
    "slip_threshold_min_mps": _f("speed criterion: wheel above the reference by more than "
                                 "max(this, fraction * v_ref)", minimum=0, maximum=50.0),
    "slip_threshold_fraction": _f("speed criterion, part proportional to the reference speed",
                                  minimum=0, maximum=1),
    "accel_threshold_mps2": _f("acceleration criterion: peripheral acceleration above this",
                               **_POS, maximum=100.0),
    "ref_accel_max_mps2": _f("the reference speed rises at most this fast", **_POS,
                             maximum=20.0),
    "torque_reduced_fraction": _f("torque factor set when slip is detected", minimum=0, maximum=1),
    "torque_ramp_per_s": _f("rate at which the torque factor is given back", **_POS,
                            maximum=100.0),
}
TRACTION = {
    "max_torque_per_axle_Nm": _f("traction torque limit per powered axle", minimum=0),
    "max_power_per_axle_W": _f("traction power limit per powered axle", minimum=0),
    "torque_time_constant_s": _f("first-order rise/fall of the motor torque", **_LAG),
    "motor_inertia_kgm2": _f("motor rotor inertia, reduced to the axle as J * gear_ratio^2",
                             minimum=0),
    "gear_ratio": _f("motor speed / axle speed", **_POS, maximum=100.0),
    "anti_slip": Field("map", "anti-slip controller", REQUIRED, fields=ANTI_SLIP),
}
WSP = {
    "control_period_s": _f("sample period of the WSP", **_PERIOD),
    "min_speed_mps": _f("below this reference speed the WSP is idle", minimum=0, maximum=50.0),
    "slip_threshold_min_mps": _f("speed criterion: wheel below the reference by more than "
                                 "max(this, fraction * v_ref)", minimum=0, maximum=50.0),
    "slip_threshold_fraction": _f("speed criterion, part proportional to the reference speed",
                                  minimum=0, maximum=1),
    "decel_threshold_mps2": _f("acceleration criterion: peripheral deceleration above this",
                               **_POS, maximum=100.0),
    "accel_threshold_mps2": _f("acceleration criterion: peripheral re-acceleration above this",
                               **_POS, maximum=100.0),
    "ref_decel_max_mps2": _f("the reference speed falls at most this fast", **_POS,
                             maximum=20.0),
    "ref_accel_max_mps2": _f("the reference speed rises at most this fast", **_POS,
                             maximum=20.0),
    "release_period_s": _f("one braked axle in turn is released every period", **_POS,
                           maximum=1000.0),
    "release_min_duration_s": _f("shortest periodic release", minimum=0, maximum=100.0),
    "release_max_duration_s": _f("longest periodic release (>= release_min_duration_s)",
                                 minimum=0, maximum=100.0),
    "release_end_accel_mps2": _f("a release ends when the axle accelerates less than this",
                                 minimum=0, maximum=100.0),
    "reapply_slip_fraction": _f("slip band: a re-accelerating axle is refilled once its slip "
                                "is below this fraction of the speed criterion (absent or 0: "
                                "held until its re-acceleration ends)", ABSENT, minimum=0,
                                maximum=1),
}
BRAKE = {
    "service_pressure_Pa": _f("brake cylinder pressure at full-service demand 1", minimum=0,
                              maximum=2e6),
    "emergency_pressure_Pa": _f("brake cylinder pressure in emergency", minimum=0, maximum=2e6),
    "distributor_fill_time_constant_s": _f("distributor lag when the pressure rises", **_LAG),
    "distributor_empty_time_constant_s": _f("distributor lag when the pressure falls", **_LAG),
    "evr_time_constant_s": _f("EVR valve (holds / restores pressure) opening lag", **_VALVE),
    "evs_time_constant_s": _f("EVS valve (vents the cylinder) opening lag", **_VALVE),
    "cylinder_fill_time_constant_s": _f("cylinder filling through the open EVR", **_LAG),
    "cylinder_vent_time_constant_s": _f("cylinder venting through the EVS orifice", **_LAG),
    "clamp_force_per_pressure_N_per_Pa": _f("pad clamping force per cylinder pressure",
                                            minimum=0, maximum=100.0),
    "friction_radius_m": _f("effective radius of the pad friction force", **_POS,
                            maximum=2.0),
    "pad_mu": _f("pad friction coefficient at standstill", minimum=0, maximum=1),
    "pad_mu_speed_a_s_per_m": _f("pad friction mu(v) = pad_mu (1 + a|v|)/(1 + b|v|): a",
                                 minimum=0, maximum=10.0),
    "pad_mu_speed_b_s_per_m": _f("pad friction speed law: b", minimum=0, maximum=10.0),
    "wsp": Field("map", "wheel slide protection", REQUIRED, fields=WSP),
}
VEHICLE = Field("map", "a vehicle preset", REQUIRED, fields={
    "name": Field("str", "preset name"),
    "mass_kg": _f("total mass of the vehicle", minimum=0, exclusive_minimum=True),
    "carbody_mass_kg": _f("carbody mass (3D model)", ABSENT, minimum=0, exclusive_minimum=True),
    "bogie_wheelbase_m": _f("wheelbase of a bogie (3D model)", ABSENT,
                            minimum=0, exclusive_minimum=True, maximum=10.0),
    "bogie_distance_m": _f("distance between bogie centres (3D model)", ABSENT,
                           minimum=0, exclusive_minimum=True, maximum=100.0),
    "min_curve_radius_m": track3d.MIN_CURVE_RADIUS,
    "roll_flexibility_coefficient": _f(
        "the vehicle's roll flexibility coefficient s (EN 14363, UIC 505-5): carbody roll relative "
        "to the track plane over the cant (deficiency) angle; stated by the preset with its source, "
        "checked on the 3D model by tests/e2e/test_roll_flexibility.py; not a model input",
        ABSENT, minimum=0, maximum=1),
    "full3d": track3d.FULL3D,
    "wheelsets": Field("list", "wheelsets, leading first", REQUIRED, item=WHEELSET, min_items=1,
                       max_items=64),
    "davis": Field("map", "running resistance of the vehicle", REQUIRED, fields=DAVIS),
    "traction": Field("map", "traction drives (one per powered axle) and anti-slip", REQUIRED,
                      fields=TRACTION),
    "brake": Field("map", "pneumatic brake and wheel slide protection", REQUIRED, fields=BRAKE),
    "contact": Field("map", "wheel-rail contact law (Polach)", REQUIRED, fields={
        "law": Field("str", "creep-force law", choices=("polach",)),
        "kA": _f("Polach reduction factor, adhesion area", **_POS),
        "kS": _f("Polach reduction factor, slip area", **_POS),
        "A": _f("Polach ratio of friction at infinite to zero slip velocity", minimum=0,
                maximum=1.0),
        "B_s_per_m": _f("Polach exponential friction decrease", minimum=0),
        "creep_stiffness_N": _f("creep-force stiffness at small creepage",
                                minimum=0, exclusive_minimum=True),
        "v_reg_mps": _f("speed below which creepage is regularised",
                        minimum=1e-4, maximum=10.0),
    }),
})

# ---- the scenario -------------------------------------------------------------------
ZONE_GRADIENT = Field("map", "a gradient zone", REQUIRED, fields={
    "from_m": _f("start of the zone along the track", minimum=0),
    "permille": _f("gradient, rising positive (towards A)", minimum=-100.0, maximum=100.0),
})
ZONE_ADHESION = Field("map", "an adhesion zone", REQUIRED, fields={
    "from_m": _f("start of the zone along the track", minimum=0),
    "model": Field("str", "adhesion model: `polach` (mu), `energy` (energy-based cleaning, "
                   "mu_d and mu_r) or `hysteretic` (hysteretic transition, mu and mu_k; "
                   "`vehicle.model: full3d` only)", ABSENT, choices=ADHESION_MODELS),
    "mu": _f("polach: available friction coefficient; hysteretic: static friction coefficient",
             ABSENT, minimum=0, exclusive_minimum=True, maximum=1.0),
    "mu_d": _f("energy: degraded friction coefficient", ABSENT,
               minimum=0, exclusive_minimum=True, maximum=1.0),
    "mu_r": _f("energy: recovered friction coefficient (>= mu_d)", ABSENT,
               minimum=0, exclusive_minimum=True, maximum=1.0),
    "mu_k": _f("hysteretic: kinematic friction coefficient at large creepage (<= mu)", ABSENT,
               minimum=0, exclusive_minimum=True, maximum=1.0),
    "creepage_c": _f("hysteretic: creepage of maximum adhesion (plant default 0.005, an estimate)",
                     ABSENT, minimum=0, exclusive_minimum=True, maximum=1.0),
    "slope": _f("hysteretic: exponential slope of the transition per unit relative creepage "
                "(plant default 0.3, an estimate)", ABSENT, minimum=0, exclusive_minimum=True,
                maximum=1000.0),
    "time_constant_s": _f("hysteretic: lag of the creepage seen by the law, xi - tau*dxi/dt "
                          "(plant default 0.1 s, an estimate)", ABSENT, minimum=0,
                          exclusive_minimum=True, maximum=100.0),
})
UNTIL = Field("map", "when the phase ends: exactly one key", REQUIRED, fields={
    "speed_kmh": _f("speed in the direction of travel reached (rising in traction, falling "
                    "in braking): |v| while the train moves the way the direction handle is set",
                    ABSENT, minimum=0, maximum=MAX_SPEED_KMH),
    "distance_m": _f("track position reached, either way (crossed downwards when going back)",
                     ABSENT, minimum=0),
    "time_s": _f("absolute simulated time reached", ABSENT, minimum=0, maximum=1e7),
    "duration_s": _f("time spent in this phase (`reversal`: from the instant the handle "
                     "flips, at rest)", ABSENT, minimum=0, maximum=1e7),
    "standstill": Field("bool", "the train has stopped (must be true)", ABSENT),
})
PHASE = Field("map", "one driver phase", REQUIRED, fields={
    "mode": Field("str", "driver command; `reversal` is the cab's direction handle: a "
                  "full-service brake to rest if moving, then the direction of travel flips "
                  "(forward, towards A, <-> reverse, towards B) and the brake is held until "
                  "`until` (`duration_s`, `time_s` or `standstill`); later `traction` pulls and "
                  "`cruise` holds in the direction selected; the run starts forward",
                  choices=PHASE_MODES),
    "effort": _f("traction effort, fraction of the traction limit (traction only)", ABSENT,
                 minimum=0, maximum=1),
    "demand": _f("brake demand, fraction of full service (brake only; `emergency` is the "
                 "emergency brake)", ABSENT,
                 minimum=0, maximum=1),
    "until": UNTIL,
})
TACHO = Field("map", "one tachometer (GIT)", REQUIRED, fields={
    "wheelset": Field("int", "wheelset it is on, 0-based, 0 leading", minimum=0),
    "pulses_per_rev": Field("int", "pulses per wheel revolution per channel",
                            **PULSES_PER_REV.bounds()),
    "tooth_error_sigma_rad": Field("float", "tooth-spacing error of the pulse disc, 1 sigma "
                                   "per flank, drawn per run (absent: none)", ABSENT, minimum=0,
                                   maximum=0.1),
    "tooth_error_max_rad": Field("float", "bound on each flank's error, the pulse generator's "
                                 "datasheet figure (absent: 3 x tooth_error_sigma_rad); the "
                                 "plant also keeps every flank within 0.45 of the edge spacing",
                                 ABSENT, minimum=0, exclusive_minimum=True, maximum=0.1),
})

# What a scenario (or a campaign entry) expects of each algorithm: checked against the
# scored figures by scoring.compare_expected; the figure ids by scoring.expectation_problems.
EXPECTED_ALGORITHM = Field("map", "the verdict expected of this algorithm", ABSENT, fields={
    "verdict": Field("str", "`pass` or `fail`: the run verdict expected (a run whose "
                     "verdict differs exits 1, a regression)", choices=("pass", "fail")),
    "figures": Field("list", "with `fail`: the pass-gating figures expected to fail (ids "
                     "as in result.json, e.g. `speed.max_envelope_ratio`); any other "
                     "failing, or one of them passing, is a difference; absent: any",
                     ABSENT, item=Field("str", "figure id"), min_items=1, max_items=16,
                     unique=True),
    "reason": Field("str", "why (shown in the console, the reports and junit.xml)", ABSENT),
})
EXPECTED = Field("map", "expected verdicts per algorithm (absent: every algorithm is "
                 "expected to pass); reports show expected and actual side by side",
                 ABSENT, fields={a: EXPECTED_ALGORITHM for a in ALGORITHMS})

SCENARIO = Field("map", "a scenario", REQUIRED, fields={
    "name": Field("str", "scenario name (reports, junit case names)"),
    "seed": Field("int", "seed of every random draw of the run", 1, minimum=0,
                  maximum=2**63 - 1),
    "max_duration_s": _f("simulated time after which the run is an error",
                         900.0, minimum=0, exclusive_minimum=True, maximum=1e7),
    "end_at_max_duration": Field("bool", "the run ends at `max_duration_s` as a finished run "
                                 "(scored) even where its last phase has not ended; false: "
                                 "that is an error. `odosil falsify` sets it: a generated "
                                 "`reversal` a train cannot complete (no stop on a steep "
                                 "gradient in low adhesion) is a scenario to score too", False),
    "wsp": Field("bool", "wheel slide protection on (false: the brake valves always fill)", True),
    "anti_slip": Field("bool", "traction anti-slip on (false: full torque whatever the slip)",
                       True),
    "vehicle": _map("the powered vehicle", {
        "preset": Field("str", "preset name: plant/vehicles/<preset>.yaml", ABSENT),
        "file": Field("str", "a vehicle file instead of a preset (relative to the scenario)",
                      ABSENT),
        "model": Field("str", "vehicle model of the plant: `longitudinal` (fast, along the "
                       "track only) or `full3d` (carbody, bogies, wheelsets on the 3D track; "
                       "needs the vehicle file's `full3d` block)", "longitudinal",
                       choices=track3d.VEHICLE_MODELS),
        "overrides": Field("map", "any preset key with its new value (mappings merge, "
                           "lists replace; `wheelsets: {2: {...}}` changes one wheelset)",
                           ABSENT, fields=VEHICLE.fields, partial=True),
    }, default=REQUIRED),
    "train": _map("the trailing train (coaches), as one mass", {
        "trailing_mass_kg": _f("mass of the trailing train", 0.0, minimum=0),
        "trailing_davis": _map("running resistance of the trailing train", {
            "a_N": _f("constant term", 0.0, minimum=0),
            "b_N_per_mps": _f("term in speed", 0.0, minimum=0),
            "c_N_per_mps2": _f("term in speed squared", 0.0, minimum=0),
        }),
        "trailing_brake_decel_mps2": _f("deceleration the trailing brakes give at full "
                                        "demand", 0.0, minimum=0, maximum=20.0),
    }),
    "track": _map("the track", {
        "length_m": _f("track length", minimum=0, exclusive_minimum=True, maximum=1e7),
        "gradient": Field("list", "gradient zone map, `from_m` strictly increasing from 0",
                          [{"from_m": 0.0, "permille": 0.0}], item=ZONE_GRADIENT, min_items=1),
        "adhesion": Field("list", "adhesion zone map, `from_m` strictly increasing from 0",
                          [{"from_m": 0.0, "mu": 0.3}], item=ZONE_ADHESION, min_items=1),
        "balises": sf.BALISES,
        "radar_surface": sf.RADAR_SURFACE,
        "gnss_available": sf.GNSS_AVAILABLE,
        "horizontal": track3d.HORIZONTAL,
        "vertical": track3d.VERTICAL,
        "irregularities": track3d.IRREGULARITIES,
    }, default=REQUIRED),
    "driver": _map("the driver's commands", {
        "initial_speed_kmh": _f("speed at the start", 0.0, minimum=0, maximum=MAX_SPEED_KMH),
        "initial_position_m": _f("track position of the train at the start (zone maps, "
                                 "balises and faults by position are track positions; the "
                                 "truth `s_true_m` is the displacement from here); absent: 0",
                                 ABSENT, minimum=0),
        "phases": Field("list", "phases in order; the run ends after the last",
                        REQUIRED, item=PHASE, min_items=1),
    }, default=REQUIRED),
    "sensors": _map("the sensors on the vehicle", {
        "tachometers": Field("list", "tachometers (GIT), quadrature", REQUIRED,
                             item=TACHO, min_items=1, max_items=16),
        # Defaults: an automotive-grade MEMS IMU of the class of the ST ASM330LHH recorded on
        # a train in ../shared/field (noise densities measured from that recording: see
        # docs/imu-calibration.md and tests/harness/test_imu_calibration.py); the in-run
        # random walks are class-typical values (1.2 s of recording cannot show them).
        "imu": _map("the inertial measurement unit", {
            "rate_hz": _f("sample rate", 200.0, minimum=0, exclusive_minimum=True,
                          maximum=10000.0),
            "lever_arm_m": Field("vec3", "position from the reference point (x fwd, y left, "
                                 "z up)", [0.0, 0.0, 0.0]),
            "mounting_rpy_rad": Field("vec3", "sensor axes relative to the carbody: roll, "
                                      "pitch, yaw (rad)", [0.0, 0.0, 0.0]),
            "latency_s": _f("sample instant to frame ready for transmission", 0.002,
                            minimum=0, maximum=1.0),
            "accel_noise_density_mps2_per_rthz": _f(
                "accelerometer white noise N (Allan: sigma = N/sqrt(tau)), m/s^2/sqrt(Hz)",
                5.5e-4, minimum=0, maximum=1.0),
            "accel_bias_mps2": Field("vec3", "accelerometer fixed turn-on bias", [0.0, 0.0, 0.0]),
            "accel_bias_turn_on_sigma_mps2": _f(
                "accelerometer random turn-on bias, 1 sigma, drawn per run from the seed",
                0.1, minimum=0, maximum=10.0),
            "accel_bias_random_walk_mps2_per_rts": _f(
                "accelerometer in-run bias random walk K (Allan: K*sqrt(tau/3)), m/s^2/sqrt(s)",
                1e-4, minimum=0, maximum=1.0),
            "accel_scale_factor": Field("vec3", "accelerometer relative scale factor error",
                                        [0.0, 0.0, 0.0]),
            "accel_lsb_mps2": _f("accelerometer resolution (0.061 mg at +/-2 g)", 5.982e-4,
                                 minimum=0, maximum=1.0),
            "accel_range_mps2": _f("accelerometer full scale (+/-2 g)", 19.6133,
                                   minimum=1.0, maximum=10000.0),
            "gyro_noise_density_rps_per_rthz": _f(
                "gyro white noise N (angle random walk), rad/s/sqrt(Hz)", 6.5e-5,
                minimum=0, maximum=1.0),
            "gyro_bias_rps": Field("vec3", "gyro fixed turn-on bias", [0.0, 0.0, 0.0]),
            "gyro_bias_turn_on_sigma_rps": _f(
                "gyro random turn-on bias (zero-rate level), 1 sigma, drawn per run", 0.02,
                minimum=0, maximum=1.0),
            "gyro_bias_random_walk_rps_per_rts": _f(
                "gyro in-run bias random walk K, rad/s/sqrt(s)", 1e-5, minimum=0, maximum=1.0),
            "gyro_scale_factor": Field("vec3", "gyro relative scale factor error", [0.0, 0.0, 0.0]),
            "gyro_lsb_rps": _f("gyro resolution (4.375 mdps at +/-125 dps)", 7.636e-5,
                               minimum=0, maximum=1.0),
            "gyro_range_rps": _f("gyro full scale (+/-125 dps)", 2.1817, minimum=0.01,
                                 maximum=1000.0),
        }),
        "can": _map("the vehicle CAN bus", {
            "bitrate_bps": Field("int", "bit rate", 500000, choices=CAN_BITRATES),
            "faults": CAN_FAULTS,
        }),
        "radar": sf.RADAR,
        "btm": sf.BTM,
        "gnss": sf.GNSS,
        "faults": sf.FAULTS,
    }, default=REQUIRED),
    "expected": EXPECTED,
    "firmware": _map("the odometry firmware's configuration", {
        "cycle_ms": _f("firmware cycle (a whole number of microseconds)", 10.0,
                       **CYCLE_MS.bounds()),
        "algorithms": Field("list", "algorithms scored", ["scmt"],
                            item=Field("str", "algorithm", REQUIRED, choices=ALGORITHMS),
                            min_items=1, unique=True),
        "wheel_diameter_m": Field("number_or_list", "wheel diameter the firmware is "
                                  "configured with, one for all tachometers or one per "
                                  "tachometer (default: the true diameters)", ABSENT,
                                  **WHEEL_DIAMETER_M.bounds()),
        "wheel_diameter_tolerance": _f("relative uncertainty of the configured diameters "
                                       "(0.01 = 1 %)", 0.01,
                                       **WHEEL_DIAMETER_TOLERANCE.bounds()),
        "tacho_flank_error": Field("number_or_list", "bound on an edge's position error the "
                                   "firmware is configured with, a fraction of the edge "
                                   "spacing, one for all tachometers or one per tachometer "
                                   "(default: each tachometer's own bound, tooth_error_max_rad "
                                   "over the edge spacing; 0 without tooth error)", ABSENT,
                                   **FLANK_ERROR.bounds()),
        "imu_present": Field("bool", "the firmware is told an IMU is fitted", True),
        "timer_start_us": Field("int", "HAL microsecond timer at t = 0 (test wrap-around "
                                "with values near 4294967295)", 0,
                                **TIMER_START_US.bounds()),
    }),
})


# ---- YAML ---------------------------------------------------------------------------
# libyaml's parser (PyYAML's C binding) where PyYAML was built with it: the pure-Python
# scanner took 0.2 s for a generated scenario with its includes; the same constructor and
# resolver either way, so the values read are the same.
_SafeBase = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Loader(_SafeBase):  # type: ignore[misc, valid-type]
    """Safe YAML, rejecting duplicate keys, reading ``1.5e7`` as a number (YAML 1.2)."""


def _construct_mapping(loader: _Loader, node: yaml.MappingNode, deep: bool = False) -> dict:
    loader.flatten_mapping(node)
    out: dict = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in out:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r}", key_node.start_mark)
        out[key] = loader.construct_object(value_node, deep=deep)
    return out


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"))


# Bounds of a YAML input file (scenario, include, vehicle, campaign, space, replay mapping):
# real ones are a few kB and nested 6 deep; 1 MiB is 30 times the largest in the repository,
# and parsing 0.9 MB of zones took 2.6 s (libyaml; 10 s in pure Python, 2026-12-24). PyYAML builds nested values recursively (1 000 levels
# were a RecursionError), and a file is read whole (/dev/zero never ends).
MAX_YAML_BYTES = 1024 * 1024
MAX_YAML_DEPTH = 64


def _too_deep(text: str) -> Any:
    """The mark where mappings and sequences nest deeper than MAX_YAML_DEPTH, or None
    (PyYAML's parser, unlike its composer, is not recursive)."""
    depth = 0
    for event in yaml.parse(text, Loader=_Loader):
        if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            depth += 1
            if depth > MAX_YAML_DEPTH:
                return event.start_mark
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            depth -= 1
    return None


def read_yaml(path: Path, what: str) -> Any:
    """Parse a YAML file; a missing, unreadable, too large or too deep file is an
    InputError."""
    try:
        with open(path, "rb") as fh:
            data = fh.read(MAX_YAML_BYTES + 1)
        if len(data) > MAX_YAML_BYTES:
            raise InputErrors([InputError(path, "", f"a {what} of at most {MAX_YAML_BYTES} "
                                          "bytes (1 MiB)", "a larger file")])
        text = data.decode("utf-8")
    except FileNotFoundError:
        raise InputErrors([InputError(path, "", f"an existing {what}", "no such file")])
    except (OSError, UnicodeDecodeError) as exc:
        raise InputErrors([InputError(path, "", f"a readable UTF-8 {what}", str(exc))])
    try:
        mark = _too_deep(text)
        if mark is not None:
            raise InputErrors([InputError(
                path, f"line {mark.line + 1}", f"mappings and lists nested at most "
                f"{MAX_YAML_DEPTH} deep", "deeper")])
        return yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader is a SafeLoader
    except RecursionError:  # not expected below MAX_YAML_DEPTH; one line all the same
        raise InputErrors([InputError(path, "", f"a {what} nested at most {MAX_YAML_DEPTH} "
                                      "deep", "a nesting too deep to read")])
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise InputErrors([InputError(path, where, "valid YAML", str(problem))])


# ---- overrides (used by vehicle overrides and campaign dotted keys) ------------------
def deep_merge(base: Any, over: Any) -> Any:
    """Mappings merge key by key; a list is replaced, or patched by ``{index: value}``."""
    if isinstance(base, dict) and isinstance(over, dict):
        out = dict(base)
        for k, v in over.items():
            out[k] = deep_merge(base[k], v) if k in base else copy.deepcopy(v)
        return out
    if isinstance(base, list) and isinstance(over, dict):
        out_list = list(base)
        for k, v in over.items():
            i = int(k)
            out_list[i] = deep_merge(base[i], v)
        return out_list
    return copy.deepcopy(over)


def set_dotted(doc: dict, dotted: str, value: Any, file: str, where: str) -> None:
    """Set ``a.b.0.c`` in a parsed YAML document; numbers index existing lists."""
    parts = dotted.split(".")
    if not all(parts):
        raise InputErrors([InputError(file, where, "a dotted key like track.length_m",
                                      describe(dotted))])
    node: Any = doc
    for depth, part in enumerate(parts):
        last = depth == len(parts) - 1
        if isinstance(node, list):
            if not part.isdigit() or int(part) >= len(node):
                raise InputErrors([InputError(
                    file, where, f"an index below {len(node)} at {'.'.join(parts[:depth + 1])}",
                    describe(part))])
            if last:
                node[int(part)] = copy.deepcopy(value)
            else:
                node = node[int(part)]
        elif isinstance(node, dict):
            key: Any = int(part) if part.isdigit() and int(part) in node else part
            if last:
                node[key] = copy.deepcopy(value)
            else:
                if key not in node or node[key] is None:
                    node[key] = {}
                node = node[key]
        else:
            raise InputErrors([InputError(
                file, where, f"a mapping or list at {'.'.join(parts[:depth])}",
                describe(node))])


# ---- includes ------------------------------------------------------------------------
INCLUDE_KEY = "include"
INCLUDE_DOC = ("another scenario file, or a list of them, whose keys this file starts "
               "from (paths relative to this file; mappings merge key by key, a list or a "
               "value is replaced; later includes win over earlier ones and this file's "
               "own keys over all; an include may include others; a cycle is an error)")
MAX_INCLUDE_DEPTH = 32


def _include_merge(base: Any, over: Any, path: tuple, origin: dict[tuple, str],
                   file: str) -> Any:
    """``over`` on ``base`` (mappings merge, anything else replaces); ``origin`` records
    the file each replaced value now comes from, by key path."""
    if isinstance(base, dict) and isinstance(over, dict):
        out = dict(base)
        for k, v in over.items():
            out[k] = _include_merge(base[k], v, path + (k,), origin, file) if k in base \
                else _include_merge(None, v, path + (k,), origin, file)
        return out
    for p in [p for p in origin if p[:len(path)] == path]:
        del origin[p]
    origin[path] = file
    return copy.deepcopy(over)


def read_with_includes(path: Path, label: str, what: str = "scenario file",
                       _chain: tuple[Path, ...] = ()) -> tuple[Any, dict[tuple, str]]:
    """A YAML file with its ``include:`` files resolved and merged (see INCLUDE_DOC).

    Returns the merged document and, by key path, the file each value comes from
    (``label`` for this file's own keys), so a problem is reported where it was written.
    """
    raw = read_yaml(path, what)
    if not isinstance(raw, dict) or INCLUDE_KEY not in raw:
        return raw, {}
    chain = _chain + (path.resolve(),)
    inc = raw.pop(INCLUDE_KEY)
    items = inc if isinstance(inc, list) else [inc]
    if not items or not all(isinstance(x, str) and x for x in items):
        raise InputErrors([InputError(label, INCLUDE_KEY, "a file path or a non-empty list "
                                      "of file paths (relative to this file)", describe(inc))])
    merged: Any = {}
    origin: dict[tuple, str] = {}
    for i, rel in enumerate(items):
        where = INCLUDE_KEY if not isinstance(inc, list) else f"{INCLUDE_KEY}[{i}]"
        target = (path.parent / rel) if not Path(rel).is_absolute() else Path(rel)
        if target.resolve() in chain:
            loop = " -> ".join(str(p) for p in chain[chain.index(target.resolve()):]
                               + (target.resolve(),))
            raise InputErrors([InputError(label, where, "an include that does not include "
                                          "itself (directly or through others)",
                                          f"the cycle {loop}")])
        if len(chain) >= MAX_INCLUDE_DEPTH:
            raise InputErrors([InputError(label, where, f"includes nested at most "
                                          f"{MAX_INCLUDE_DEPTH} deep", "deeper")])
        if not target.is_file():
            raise InputErrors([InputError(label, where, f"an existing {what} to include "
                                          f"(relative to {path.parent})",
                                          f"no such file: {target}")])
        sub, sub_origin = read_with_includes(target, str(target), what, chain)
        if not isinstance(sub, dict):
            raise InputErrors([InputError(str(target), "", "a mapping of scenario keys "
                                          f"(included from {label}, {where})", describe(sub))])
        _anchor_file_paths(sub, target.parent)
        merged = _include_merge(merged, sub, (), origin, str(target))
        origin.update(sub_origin)  # what the included file took from its own includes
    merged = _include_merge(merged, raw, (), origin, label)
    return merged, origin


def _anchor_file_paths(doc: dict, base: Path) -> None:
    """A relative file path in an included file is relative to that file, as its includes
    are: made absolute here, before the including file's keys merge over it (an
    irregularity pattern `file` of a reference scenario, included from another folder, was
    looked for next to the including file)."""
    irr = (doc.get("track") or {}).get("irregularities") if isinstance(doc.get("track"), dict) \
        else None
    if not isinstance(irr, dict):
        return
    for ch in irr.values():
        if isinstance(ch, dict) and isinstance(ch.get("file"), str) and ch["file"] \
                and not Path(ch["file"]).is_absolute():
            ch["file"] = str((base / ch["file"]).resolve())


def _key_tuple(key_path: str) -> tuple:
    """``track.adhesion[1].mu`` -> ("track", "adhesion", 1, "mu")."""
    out: list = []
    for part in key_path.split("."):
        m = re.fullmatch(r"([^\[]*)((?:\[\d+\])*)", part)
        name, idx = (m.group(1), m.group(2)) if m else (part, "")
        if name:
            out.append(name)
        out.extend(int(i) for i in re.findall(r"\[(\d+)\]", idx))
    return tuple(out)


def _blame_includes(problems: list[InputError], origin: dict[tuple, str]) -> None:
    """Name the included file a problem's value comes from (its longest key-path prefix)."""
    for prob in problems:
        key = _key_tuple(prob.key_path)
        for n in range(len(key), 0, -1):
            src = origin.get(key[:n])
            if src is not None:
                if src != prob.file:
                    prob.file = f"{src} (included by {prob.file})"
                break


# ---- the scenario -------------------------------------------------------------------
@dataclass
class Scenario:
    """A validated scenario: ``data`` follows SCENARIO with every default filled in,
    ``vehicle`` is the resolved preset with its overrides."""

    file: Path
    name: str
    data: dict
    vehicle: dict
    vehicle_file: Path | None
    file_sha256: str

    @property
    def seed(self) -> int:
        return int(self.data["seed"])

    @property
    def algorithms(self) -> list[str]:
        return list(self.data["firmware"]["algorithms"])

    @property
    def estimated_stream_bytes(self) -> float:
        """Upper estimate of its inputs.lcmlog + reports.lcmlog (estimate_stream_bytes)."""
        return estimate_stream_bytes(self.data, self.vehicle)

    @property
    def cycle_ns(self) -> int:
        return int(round(self.data["firmware"]["cycle_ms"] * 1_000_000))

    @property
    def tacho_wheelsets(self) -> list[int]:
        return [t["wheelset"] for t in self.data["sensors"]["tachometers"]]

    def resolved(self) -> dict:
        """The scenario as run: data with the resolved vehicle (for result folders)."""
        out = copy.deepcopy(self.data)
        out["vehicle"] = {"resolved": copy.deepcopy(self.vehicle), **out["vehicle"]}
        return out

    def resolved_sha256(self) -> str:
        text = json.dumps(self.resolved(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()


def load_scenario(path: str | Path, overrides: dict[str, Any] | None = None,
                  seed: int | None = None, label: str | None = None) -> Scenario:
    """Read and validate a scenario file; raise InputErrors listing every problem.

    ``overrides`` are dotted keys set on the file's content before validation (campaigns),
    ``seed`` replaces the file's seed, ``label`` is how the file is named in messages.
    """
    path = Path(path)
    file = label or str(path)
    raw, origin = read_with_includes(path, file)
    if not isinstance(raw, dict):
        raise InputErrors([InputError(file, "", "a mapping of scenario keys", describe(raw))])
    raw = copy.deepcopy(raw)
    for dotted, value in (overrides or {}).items():
        set_dotted(raw, dotted, value, file, dotted)
        over = tuple(int(x) if x.isdigit() else x for x in dotted.split("."))
        for p in [p for p in origin if p[:len(over)] == over]:
            del origin[p]  # an override is the campaign's value, not the include's
        origin[over] = file
    if seed is not None:
        raw["seed"] = seed
    v = Validator(file)
    data = v.check(SCENARIO, raw, "")
    raw_vehicle = raw.get("vehicle") if isinstance(raw.get("vehicle"), dict) else {}
    vehicle, vehicle_file = _resolve_vehicle(v, data, raw_vehicle.get("overrides"), path.parent)
    if not v.problems:
        _check_semantics(v, data, vehicle)
        track3d.check(v, data, vehicle, path.parent)
    if not v.problems:
        _check_output_size(v, data, vehicle)
    if v.problems:
        _blame_includes(v.problems, origin)
        raise InputErrors(v.problems)
    return Scenario(file=path, name=data["name"], data=data, vehicle=vehicle,
                    vehicle_file=vehicle_file,
                    file_sha256=hashlib.sha256(path.read_bytes()).hexdigest())


def preset_names() -> list[str]:
    return sorted(p.stem for p in paths.vehicles_dir().glob("*.yaml"))


def _resolve_vehicle(v: Validator, data: dict | None, raw_over: Any,
                     here: Path) -> tuple[dict, Path | None]:
    veh = (data or {}).get("vehicle")
    if not isinstance(veh, dict):
        return {}, None
    has_preset, has_file = "preset" in veh, "file" in veh
    if has_preset == has_file:
        v.problem("vehicle", "exactly one of preset, file",
                  "both" if has_preset else "neither")
        return {}, None
    if has_preset:
        name = veh["preset"]
        if name is None:
            return {}, None
        if not re.fullmatch(r"[A-Za-z0-9_.-]+", name) or name.startswith("."):
            v.problem("vehicle.preset", "a preset name", describe(name))
            return {}, None
        vfile = paths.vehicles_dir() / f"{name}.yaml"
        if not vfile.is_file():
            v.problem("vehicle.preset",
                      f"a preset in {paths.vehicles_dir()} ({', '.join(preset_names())})",
                      f"{name!r} (no file {vfile.name})")
            return {}, None
    else:
        if veh["file"] is None:
            return {}, None
        vfile = (here / veh["file"]).resolve()
        if not vfile.is_file():
            v.problem("vehicle.file", "an existing vehicle file", f"{veh['file']!r} "
                      f"(no file {vfile})")
            return {}, None
    try:
        preset_raw = read_yaml(vfile, "vehicle file")
    except InputErrors as exc:
        v.problems.extend(exc.problems)
        return {}, vfile
    pv = Validator(str(vfile))
    preset = pv.check(VEHICLE, preset_raw, "")
    v.problems.extend(pv.problems)
    if pv.problems:
        return {}, vfile
    over = raw_over if isinstance(raw_over, dict) else None
    if over:
        ok = _check_vehicle_overrides(v, over, preset)
        if not ok:
            return {}, vfile
        merged = deep_merge(preset, over)
        mv = Validator(v.file)
        merged = mv.check(VEHICLE, merged, "vehicle.overrides")
        v.problems.extend(mv.problems)
        return merged or {}, vfile
    return preset, vfile


def _check_vehicle_overrides(v: Validator, over: dict, preset: dict) -> bool:
    before = len(v.problems)
    wheelsets = over.get("wheelsets")
    if isinstance(wheelsets, dict):
        # The structural pass rejected it as "a list": patching one wheelset is allowed.
        v.problems[:] = [p for p in v.problems if p.key_path != "vehicle.overrides.wheelsets"]
        before = len(v.problems)
        for k, sub in wheelsets.items():
            p = f"vehicle.overrides.wheelsets.{k}"
            if not str(k).isdigit() or int(k) >= len(preset["wheelsets"]):
                v.problem(p, f"a wheelset index below {len(preset['wheelsets'])}", describe(k))
            else:
                v.check(WHEELSET, sub, p, partial=True)
    return len(v.problems) == before and not any(
        p.key_path.startswith("vehicle.overrides") for p in v.problems)


def _check_zone_map(v: Validator, zones: list[dict], path: str, length_m: float) -> None:
    prev = None
    for i, zone in enumerate(zones):
        start = zone["from_m"]
        p = fpath(fpath(path, i), "from_m")
        if i == 0 and start != 0.0:
            v.problem(p, "0 (the first zone starts at the track's start)", describe(start))
        elif prev is not None and not start > prev:
            v.problem(p, f"a position > {prev:g} (from_m strictly increasing)", describe(start))
        elif start >= length_m:
            v.problem(p, f"a position < track.length_m = {length_m:g}", describe(start))
        prev = start


# ---- what a run writes (issue #20) ----------------------------------------------------
# Bytes in inputs.lcmlog + reports.lcmlog, measured on hs-bobo runs (2026-12-24): per
# firmware cycle a tick, the truth, both algorithms' reports and the 8 CAN frames the
# runner sends (1 450 B), a GIT message per tachometer (55 B), 70 B per CAN frame the
# sensors send (the IMU 2 per sample, the radar 1 per frame, GNSS 2 per fix, at most
# what the bus carries: 130 bits a frame), 9 B per tachometer edge (4 per pulse).
STREAM_BYTES_PER_CYCLE = 1450
STREAM_BYTES_PER_TACHO_CYCLE = 55
STREAM_BYTES_PER_CAN_FRAME = 70
STREAM_BYTES_PER_EDGE = 9
EDGE_MARGIN = 1.5          # slip, slides and roll-backs turn the wheels beyond the track
V_WHEEL_MAX_MPS = SPEED_MPS.hi    # ODO_CFG_V_MAX_MPS: no wheel is read faster
# The most a run's two streams may be estimated to hold: 16 GiB (the 3-hour long-service
# run: about 3 GiB); ODOSIL_MAX_STREAM_BYTES sets another limit.
MAX_STREAM_BYTES = 16 * 1024 ** 3


def max_stream_bytes() -> int:
    text = os.environ.get("ODOSIL_MAX_STREAM_BYTES")
    if text:
        try:
            value = int(float(text))
        except ValueError:
            raise InputErrors([InputError("environment", "ODOSIL_MAX_STREAM_BYTES",
                                          "a number of bytes", repr(text))])
        if value > 0:
            return value
    return MAX_STREAM_BYTES


def estimate_stream_bytes(d: dict, vehicle: dict) -> float:
    """Upper estimate of the bytes of a run's inputs.lcmlog and reports.lcmlog, from its
    validated scenario ``d``: every cycle up to ``max_duration_s``, and the tachometer
    edges of the whole track (times EDGE_MARGIN, at most V_WHEEL_MAX_MPS for the whole
    run) plus noise bursts. docs/scenario-reference.md, "Limits"."""
    duration = float(d["max_duration_s"])
    cycle_s = float(d["firmware"]["cycle_ms"]) / 1000.0
    sensors = d["sensors"]
    tachos = sensors["tachometers"]
    per_cycle = STREAM_BYTES_PER_CYCLE + STREAM_BYTES_PER_TACHO_CYCLE * len(tachos)
    frames = 2.0 * float(sensors["imu"]["rate_hz"])
    if sensors.get("radar"):
        frames += float(sensors["radar"]["rate_hz"])
    if sensors.get("gnss"):
        frames += 2.0 * float(sensors["gnss"]["rate_hz"])
    frames = min(frames, float(sensors["can"]["bitrate_bps"]) / 130.0)
    wheelsets = vehicle.get("wheelsets") or []
    edges = 0.0
    for t in tachos:
        ws = wheelsets[t["wheelset"]] if t["wheelset"] < len(wheelsets) else {}
        circumference = math.pi * float(ws.get("wheel_diameter_m", 0.92))
        metres = min(EDGE_MARGIN * float(d["track"]["length_m"]), V_WHEEL_MAX_MPS * duration)
        edges += 4.0 * float(t["pulses_per_rev"]) * metres / circumference
    for f in sensors.get("faults") or []:
        if f.get("kind") == "noise_burst":
            start = float(f.get("from_s", 0.0))
            end = min(float(f.get("until_s", duration)), duration)
            edges += 4.0 * float(f.get("rate_hz", 0.0)) * max(0.0, end - start)
    return (duration / cycle_s * per_cycle + duration * frames * STREAM_BYTES_PER_CAN_FRAME
            + edges * STREAM_BYTES_PER_EDGE)


def _check_output_size(v: Validator, d: dict, vehicle: dict) -> None:
    limit = max_stream_bytes()
    estimate = estimate_stream_bytes(d, vehicle)
    if estimate > limit:
        v.problem("max_duration_s", f"a run whose streams fit in {bytes_text(limit)} "
                  f"(ODOSIL_MAX_STREAM_BYTES; docs/scenario-reference.md, \"Limits\")",
                  f"{d['max_duration_s']:g} s, for which they are estimated at "
                  f"{bytes_text(estimate)}")


def bytes_text(n: float) -> str:
    for unit, size in (("GiB", 1024 ** 3), ("MiB", 1024 ** 2), ("kiB", 1024)):
        if n >= size:
            return f"{n / size:.1f} {unit}"
    return f"{n:.0f} B"


def _check_semantics(v: Validator, d: dict, vehicle: dict) -> None:
    wsp = vehicle.get("brake", {}).get("wsp", {})
    lo, hi = wsp.get("release_min_duration_s"), wsp.get("release_max_duration_s")
    if isinstance(lo, (int, float)) and isinstance(hi, (int, float)) and hi < lo:
        v.problem("vehicle.overrides.brake.wsp.release_max_duration_s"
                  if "overrides" in d["vehicle"] else "vehicle (its brake.wsp.release_max_duration_s)",
                  f"a number >= release_min_duration_s = {lo:g}", describe(hi))
    check_faults(v, d["sensors"]["can"]["faults"] or [], "sensors.can.faults",
                 d["max_duration_s"])
    track = d["track"]
    sf.check_sensor_faults(v, d["sensors"]["faults"] or [], "sensors.faults",
                           len(d["sensors"]["tachometers"]), d["max_duration_s"], track["length_m"])
    sf.check_track_maps(v, track)
    _check_zone_map(v, track["radar_surface"], "track.radar_surface", track["length_m"])
    _check_zone_map(v, track["gnss_available"], "track.gnss_available", track["length_m"])
    _check_zone_map(v, track["gradient"], "track.gradient", track["length_m"])
    _check_zone_map(v, track["adhesion"], "track.adhesion", track["length_m"])
    for i, zone in enumerate(track["adhesion"]):
        p = fpath("track.adhesion", i)
        model = zone.get("model", "polach")
        need = {"polach": ("mu",), "energy": ("mu_d", "mu_r"),
                "hysteretic": ("mu", "mu_k")}.get(model, ())
        optional = ("creepage_c", "slope", "time_constant_s") if model == "hysteretic" else ()
        for key in ("mu", "mu_d", "mu_r", "mu_k", "creepage_c", "slope", "time_constant_s"):
            if key in need and key not in zone:
                v.problem(fpath(p, key), f"a number (required with model {model})",
                          "nothing (required key)")
            elif key not in need and key not in optional and key in zone:
                v.problem(fpath(p, key), f"no {key} with model {model}", describe(zone[key]))
        if model == "hysteretic" and "mu" in zone and "mu_k" in zone and zone["mu_k"] > zone["mu"]:
            v.problem(fpath(p, "mu_k"), f"a number <= mu = {zone['mu']:g}", describe(zone["mu_k"]))
        if model == "hysteretic" and d["vehicle"].get("model", "longitudinal") != "full3d":
            v.problem(fpath(p, "model"), "polach or energy (hysteretic needs vehicle.model full3d)",
                      describe(model))
        if model == "energy" and "mu_d" in zone and "mu_r" in zone and zone["mu_r"] < zone["mu_d"]:
            v.problem(fpath(p, "mu_r"), f"a number >= mu_d = {zone['mu_d']:g}",
                      describe(zone["mu_r"]))

    for i, ph in enumerate(d["driver"]["phases"]):
        p = fpath("driver.phases", i)
        mode = ph["mode"]
        for key, only in (("effort", "traction"), ("demand", "brake")):
            if mode == only and key not in ph:
                v.problem(fpath(p, key), f"a number 0..1 ({key} is required in {only})",
                          "nothing (required key)")
            elif mode != only and key in ph:
                v.problem(fpath(p, key), f"no {key} (only a {only} phase has one)",
                          f"{key} in a {mode} phase")
        until = ph["until"]
        given = [k for k in UNTIL_KEYS if k in until]
        if len(given) != 1:
            v.problem(fpath(p, "until"), "exactly one of " + ", ".join(UNTIL_KEYS),
                      ", ".join(given) if given else "none")
        elif given[0] == "standstill" and until["standstill"] is not True:
            v.problem(fpath(p, "until.standstill"), "true", describe(until["standstill"]))
        elif mode == "reversal" and given[0] not in REVERSAL_UNTIL_KEYS:
            v.problem(fpath(p, "until"), "one of " + ", ".join(REVERSAL_UNTIL_KEYS)
                      + " in a reversal phase (the brake is held after the handle flips)",
                      given[0])
        elif given[0] == "distance_m" and until["distance_m"] > track["length_m"]:
            v.problem(fpath(p, "until.distance_m"),
                      f"a position <= track.length_m = {track['length_m']:g}",
                      describe(until["distance_m"]))

    s0 = d["driver"].get("initial_position_m")
    if s0 is not None and isinstance(track.get("length_m"), (int, float)) and s0 > track["length_m"]:
        v.problem("driver.initial_position_m",
                  f"a position <= track.length_m = {track['length_m']:g}", describe(s0))

    n_ws = len(vehicle.get("wheelsets", []))
    tachos = d["sensors"]["tachometers"]
    for i, t in enumerate(tachos):
        if t["wheelset"] >= n_ws:
            v.problem(fpath(fpath("sensors.tachometers", i), "wheelset"),
                      f"a wheelset index below {n_ws} (the vehicle has {n_ws})",
                      describe(t["wheelset"]))

    if len(tachos) > TACHO_MAX:
        v.problem("sensors.tachometers", f"at most {TACHO_MAX} tachometers (firmware limit)",
                  describe(tachos))
    elif "scmt" in d["firmware"]["algorithms"] and len(tachos) != TACHO_MAX:
        v.problem("sensors.tachometers", "2 tachometers (SCMT needs two independent axles)",
                  describe(tachos))
    seen: dict[int, int] = {}
    for i, t in enumerate(tachos):
        if t["wheelset"] in seen:
            v.problem(fpath(fpath("sensors.tachometers", i), "wheelset"),
                      f"a wheelset other than tachometer {seen[t['wheelset']]}'s",
                      describe(t["wheelset"]))
        seen.setdefault(t["wheelset"], i)

    fw = d["firmware"]
    cycle_us = fw["cycle_ms"] * 1000.0
    if abs(cycle_us - round(cycle_us)) > 1e-9 * max(1.0, cycle_us):
        v.problem("firmware.cycle_ms", "a whole number of microseconds",
                  describe(fw["cycle_ms"]))
    for key in ("wheel_diameter_m", "tacho_flank_error"):
        val = fw.get(key)
        if isinstance(val, list) and len(val) != len(tachos):
            v.problem(f"firmware.{key}",
                      f"one number or a list of {len(tachos)} (one per tachometer)",
                      describe(val))


# ---- conversion ---------------------------------------------------------------------
def _until_si(until: dict) -> dict:
    if "speed_kmh" in until:
        return {"speed_mps": until["speed_kmh"] / KMH_PER_MPS}
    key = next(k for k in UNTIL_KEYS if k in until)
    return {key: until[key]}


def plant_input(sc: Scenario) -> dict:
    """The plant input JSON of docs/interfaces.md (SI units), as a dict."""
    d, veh = sc.data, sc.vehicle
    phases = []
    for ph in d["driver"]["phases"]:
        out: dict[str, Any] = {"mode": ph["mode"]}
        for key in ("effort", "demand"):
            if key in ph:
                out[key] = ph[key]
        out["until"] = _until_si(ph["until"])
        phases.append(out)
    imu = d["sensors"]["imu"]
    return {
        "scenario": sc.name,
        "seed": d["seed"],
        "cycle_s": sc.cycle_ns / 1e9,
        "max_duration_s": d["max_duration_s"],
        "vehicle": {
            "name": veh["name"],
            "mass_kg": veh["mass_kg"],
            "wheelsets": [dict(w) for w in veh["wheelsets"]],
            "davis": dict(veh["davis"]),
            "traction": copy.deepcopy(veh["traction"]),
            "brake": copy.deepcopy(veh["brake"]),
            "contact": dict(veh["contact"]),
            **track3d.plant_vehicle(d, veh),  # model, full3d: only when given
        },
        "train": {
            "trailing_mass_kg": d["train"]["trailing_mass_kg"],
            "trailing_davis": dict(d["train"]["trailing_davis"]),
            "trailing_brake_decel_mps2": d["train"]["trailing_brake_decel_mps2"],
        },
        "track": {
            "length_m": d["track"]["length_m"],
            # track.vertical replaces the gradient zones (one vertical profile)
            **({} if d["track"].get("vertical") else
               {"gradient": [dict(z) for z in d["track"]["gradient"]]}),
            "adhesion": [dict(z) for z in d["track"]["adhesion"]],
            **sf.plant_track_maps(d["track"]),  # only when given: other inputs stay as they were
            **track3d.plant_track(d["track"], d["seed"], sc.file.parent),
        },
        "driver": {
            "initial_speed_mps": d["driver"]["initial_speed_kmh"] / KMH_PER_MPS,
            # only when given: other plant inputs stay as they were
            **({"initial_position_m": d["driver"]["initial_position_m"]}
               if "initial_position_m" in d["driver"] else {}),
            "phases": phases,
        },
        "sensors": {
            "tachometers": [plant_tachometer(t) for t in d["sensors"]["tachometers"]],
            "imu": dict(imu),
            "can": {"bitrate_bps": d["sensors"]["can"]["bitrate_bps"],
                    # only when there are faults: fault-free plant inputs stay as they were
                    **({"faults": plant_faults(d["sensors"]["can"]["faults"],
                                               d["max_duration_s"])}
                       if d["sensors"]["can"]["faults"] else {})},
            **sf.plant_sensors(d["sensors"], d["max_duration_s"], d["track"]["length_m"]),
        },
        "switches": {"wsp": d["wsp"], "anti_slip": d["anti_slip"],
                     "end_at_max_duration": d["end_at_max_duration"]},
    }


def plant_input_json(sc: Scenario) -> str:
    return json.dumps(plant_input(sc), indent=2) + "\n"


def configured_diameters(sc: Scenario) -> list[float]:
    """Wheel diameter the firmware is given for each tachometer."""
    diam = sc.data["firmware"].get("wheel_diameter_m")
    tachos = sc.data["sensors"]["tachometers"]
    if diam is None:
        return [sc.vehicle["wheelsets"][t["wheelset"]]["wheel_diameter_m"] for t in tachos]
    if isinstance(diam, list):
        return list(diam)
    return [diam] * len(tachos)


# The plant keeps every tooth flank within this fraction of the edge spacing, whatever its
# sigma and bound (plant/include/odosil/plant/sensors/tachometer.hpp: the edges keep their order).
PLANT_FLANK_CLIP = 0.45


def tooth_error_max_rad(tacho: dict) -> float:
    """Bound on each tooth flank's error [rad] of a scenario tachometer (0: an ideal disc)."""
    sigma = tacho.get("tooth_error_sigma_rad", 0.0)
    if not sigma > 0.0:
        return 0.0
    return tacho.get("tooth_error_max_rad", 3.0 * sigma)


def plant_tachometer(tacho: dict) -> dict:
    """A scenario tachometer as the plant takes it: the flank bound written out."""
    out = dict(tacho)
    out.pop("tooth_error_max_rad", None)
    if tooth_error_max_rad(tacho) > 0.0:
        out["tooth_error_max_rad"] = tooth_error_max_rad(tacho)
    return out


def configured_flank_errors(sc: Scenario) -> list[float]:
    """Flank-error bound the firmware is given for each tachometer, a fraction of the edge
    spacing 2 pi / (4 N): firmware.tacho_flank_error, else the tachometer's own bound."""
    given = sc.data["firmware"].get("tacho_flank_error")
    tachos = sc.data["sensors"]["tachometers"]
    if isinstance(given, list):
        return list(given)
    if given is not None:
        return [given] * len(tachos)
    out = []
    for t in tachos:
        spacing = 2.0 * math.pi / (4.0 * t["pulses_per_rev"])
        out.append(min(tooth_error_max_rad(t) / spacing, PLANT_FLANK_CLIP))
    return out


def firmware_params(sc: Scenario) -> str:
    """The firmware parameter file (SIL) of docs/interfaces.md."""
    fw = sc.data["firmware"]
    tachos = sc.data["sensors"]["tachometers"]
    # one "key=value" per line: the name (in a comment) must stay on its line
    bad = text_problem(sc.name) if isinstance(sc.name, str) else "a string"
    if bad:
        raise InputErrors([InputError(sc.file, "name", bad, describe(sc.name))])
    lines = [f"# firmware parameters of scenario {sc.name} (written by odosil {_version()})",
             f"cycle_us={sc.cycle_ns // 1000}",
             f"tacho_count={len(tachos)}"]
    for i, (t, diam, flank) in enumerate(zip(tachos, configured_diameters(sc),
                                             configured_flank_errors(sc))):
        lines.append(f"tacho.{i}.wheel_diameter_m={diam!r}")
        lines.append(f"tacho.{i}.pulses_per_rev={t['pulses_per_rev']}")
        lines.append(f"tacho.{i}.flank_error={flank!r}")
    lines.append(f"wheel_diameter_tolerance={fw['wheel_diameter_tolerance']!r}")
    lines.append(f"imu.present={1 if fw['imu_present'] else 0}")
    lines.append(f"port.timer_start_us={fw['timer_start_us']}")
    return "\n".join(lines) + "\n"


def _version() -> str:
    return __version__


# ---- the generated reference --------------------------------------------------------
_UNIT_SUFFIXES = [
    ("_Ns_per_m", "N·s/m"), ("_N_per_m", "N/m"), ("_Nm_per_rad", "N·m/rad"),
    ("_m_rad", "m·rad"), ("_mm", "mm"),
    ("_N_per_mps2", "N/(m/s)²"), ("_N_per_mps", "N/(m/s)"), ("_s_per_m", "s/m"),
    ("_N_per_Pa", "N/Pa"), ("_per_s", "1/s"), ("_Pa", "Pa"),
    ("_kmh", "km/h"), ("_mps2", "m/s²"), ("_mps", "m/s"), ("_rps", "rad/s"),
    ("_kgm2", "kg·m²"), ("_kg", "kg"), ("_Nm", "N·m"), ("_N", "N"), ("_W", "W"),
    ("_hz", "Hz"), ("_bps", "bit/s"), ("_ms", "ms"), ("_us", "µs"), ("_s", "s"),
    ("_m", "m"), ("permille", "‰"), ("mu", "—"),
]


def unit_of(key_path: str) -> str:
    key = key_path.rsplit(".", 1)[-1].replace("[]", "")
    for suffix, unit in _UNIT_SUFFIXES:
        if key.endswith(suffix) or key == suffix:
            return unit
    return ""


def key_table(root: Field, prefix: str) -> list[str]:
    rows = ["| key | type | unit | default | constraints | meaning |",
            "| --- | --- | --- | --- | --- | --- |"]
    for p, f in walk(root, prefix):
        if p.startswith("vehicle.overrides."):
            continue
        rows.append(f"| `{p}` | {type_text(f)} | {unit_of(p)} | {default_text(f)} | "
                    f"{constraint_text(f)} | {f.doc} |")
    return rows


FREE_SPACE_TEXT = "1.25 x the estimate + 64 MiB free"


def reference_lines() -> list[str]:
    """The scenario's and the vehicle's part of docs/scenario-reference.md, generated from
    the schema (odosil.reference adds the campaign's and the space's)."""
    lines = [
        "# Scenario reference",
        "",
        "Generated by `odosil scenario-reference` from the schema in",
        "`harness/src/odosil/scenario/model.py`; do not edit by hand.",
        "",
        "A scenario is one YAML file. Units are in the key names (`_kmh` km/h, `_m` m,",
        "`_s` s, `permille` ‰ ...). Every key is checked before anything runs: an unknown",
        "key, a wrong type, a negative length or speed, NaN or infinity, a missing file",
        "is reported as `FILE: KEY.PATH: expected ..., got ...`, one line per problem,",
        "and `odosil` exits with status 2. `[]` in a key path stands for each list entry.",
        "",
        "Rules beyond each key's own type:",
        "",
        "- `vehicle`: exactly one of `preset` and `file`.",
        "- zone maps (`track.gradient`, `track.adhesion`): the first `from_m` is 0, each next",
        "  one is strictly greater, all below `track.length_m`.",
        "- `driver.phases[].until`: exactly one key; `standstill` must be `true`; a",
        "  `reversal` phase takes `duration_s`, `time_s` or `standstill` only.",
        "- `driver.initial_position_m` <= `track.length_m`.",
        "- `effort` only and always in a `traction` phase, `demand` only and always in `brake`.",
        "- `sensors.tachometers`: at most 2, exactly 2 with `scmt`, on distinct wheelsets",
        "  that exist on the vehicle.",
        "- `sensors.faults[]`: a window by time (`from_s`, `until_s`) or by position",
        "  (`from_m`, `until_m`), not both; a kind of that sensor; parameters only with the",
        "  kinds that take them (`channel`, `rate_hz` required with `dead_channel`, `noise_burst`).",
        "- `track.balises`: `position_m` strictly increasing; `track.radar_surface` and",
        "  `track.gnss_available` are zone maps like `track.gradient`.",
        "- `track.horizontal`: circular curves need `radius_m`; no radius on a straight;",
        "  |radius| >= the vehicle's `min_curve_radius_m`; cant changes only in clothoids and",
        "  is 0 without curvature; no curve-direction change inside a clothoid; the lengths",
        "  cover `track.length_m`. Curves change nothing in the longitudinal model (no curve",
        "  resistance); `vehicle.model: full3d` runs them.",
        "- `track.vertical` (instead of `track.gradient`): first station 0, strictly",
        "  increasing; `vertical_radius_m` 0 or >= 500; vertical curves (length R |di|,",
        "  centred on the station) do not overlap and lie on the track.",
        "- `track.irregularities.<channel>`: `pattern` needs `spacing_m` and exactly one of",
        "  `file`, `samples_mm`; `psd` exactly one of `level`, `A_m_rad` (`level` for",
        "  alignment and vertical only), `lambda_min_m < lambda_max_m`; full3d only.",
        "- `vehicle.model: full3d`: the vehicle file has `full3d`, `carbody_mass_kg`,",
        "  `bogie_wheelbase_m`, `bogie_distance_m` and 4 wheelsets.",
        "- `firmware.cycle_ms`: a whole number of microseconds.",
        "- `firmware.wheel_diameter_m`, `firmware.tacho_flank_error`: one number, or one per",
        "  tachometer.",
        "",
        "## Limits",
        "",
        "What a scenario may ask for is bounded before anything runs (issue #20):",
        "",
        f"- a YAML file (scenario, include, vehicle, campaign, space) is at most "
        f"{MAX_YAML_BYTES // 1024 ** 2} MiB",
        "  (0.9 MB of zones parse in about 3 s); a larger one is refused without being parsed.",
        f"- every list is bounded (the column \"constraints\" below): {MAX_LIST_ITEMS} entries "
        "unless the",
        "  key says less (wheelsets 64, tachometers 16, sensor faults 256, CAN faults and",
        "  their identifiers 64, inline irregularity samples 100 000; a pattern file at most",
        f"  {track3d.MAX_PATTERN_SAMPLES} samples and {track3d.MAX_PATTERN_FILE_BYTES // 1024 ** 2} MiB). "
        "The plant's own bounds are higher; the harness refuses",
        "  first, naming the key path, without looking at the entries.",
        "- `max_duration_s` <= 1e7, and the run's streams (`inputs.lcmlog` +",
        "  `reports.lcmlog`) are estimated before it starts: every cycle up to",
        f"  `max_duration_s` ({STREAM_BYTES_PER_CYCLE} B a cycle, {STREAM_BYTES_PER_TACHO_CYCLE} B "
        f"more per tachometer), {STREAM_BYTES_PER_CAN_FRAME} B",
        "  per CAN frame of the sensors (IMU 2 per sample, radar 1 per frame, GNSS 2 per fix,",
        f"  at most what the bus carries), {STREAM_BYTES_PER_EDGE} B per tachometer edge "
        f"(4 per pulse, over {EDGE_MARGIN:g} x",
        f"  `track.length_m` and at most {V_WHEEL_MAX_MPS:g} m/s, plus noise bursts). A "
        "scenario estimated",
        f"  above {MAX_STREAM_BYTES // 1024 ** 3} GiB (`ODOSIL_MAX_STREAM_BYTES` sets another "
        "limit, in bytes) is refused at",
        "  `max_duration_s`. For scale: a 30 s hold writes 5.5 MB (estimated 18.6 MB), the",
        "  20 km reference 195 MB in 529 s (estimated 317 MB), the 3-hour long service is",
        "  estimated at 4.9 GB; `max_duration_s: 1e7` with a hold at 1.7 TiB (it would write",
        "  about 5 GB a minute for days).",
        f"- `odosil run` (and each run of a campaign or a search) also needs "
        f"{FREE_SPACE_TEXT} on",
        "  the filesystem of its output folder, or it is refused (exit 2) before it writes",
        "  anything; while it runs it is stopped (exit 1, nothing left) if its streams pass",
        "  the limit or the filesystem gets down to 64 MiB free.",
        "",
        "## Includes",
        "",
        f"`{INCLUDE_KEY}`: {INCLUDE_DOC}. A problem in a value that comes from an",
        "included file names that file (`base.yaml (included by variant.yaml): KEY.PATH:",
        "...`); a missing include or a cycle names the including file and its",
        f"`{INCLUDE_KEY}` entry. A variant of a scenario is then a few lines::",
        "",
        "    include: nominal.yaml",
        "    name: nominal-low-adhesion",
        "    track: {adhesion: [{from_m: 0, mu: 0.05}]}",
        "",
        "## Scenario keys",
        "",
        *key_table(SCENARIO, ""),
        "",
        "## Vehicle keys (preset files `plant/vehicles/*.yaml`, and `vehicle.overrides`)",
        "",
        f"Presets: {', '.join(f'`{n}`' for n in preset_names())}.",
        "",
        *key_table(VEHICLE, ""),
        "",
    ]
    return lines
