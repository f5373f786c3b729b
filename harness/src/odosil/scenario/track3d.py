"""Scenario keys of the 3D track and vehicle: horizontal alignment, vertical profile,
irregularities (``track.horizontal``, ``track.vertical``, ``track.irregularities``), the
vehicle file's ``full3d`` block and ``min_curve_radius_m``; their checks beyond each key's
type, and their plant-input form (docs/interfaces.md, "Plant input").

The limits below are the plant's (plant/include/odosil/plant/track/track_geometry.hpp
``TrackGeometryLimits``, track_irregularity.hpp ``IrregularityLimits``): the plant checks
them again and exits 2 with the same key path if a plant input breaks them.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from odosil.errors import describe
from odosil.schema import ABSENT, Field, REQUIRED, Validator, fpath

__all__ = ["MAX_CANT_MM", "MAX_GRADIENT_PERMILLE", "MIN_VERTICAL_RADIUS_M",
           "DEFAULT_MIN_CURVE_RADIUS_M", "LAMBDA_MIN_M", "LAMBDA_MAX_M", "MIN_COMPONENTS",
           "MAX_COMPONENTS", "MAX_A_M_RAD", "MAX_PATTERN_ABS_MM", "B176_OMEGA_C",
           "B176_OMEGA_R", "B176_A", "CHANNELS", "ELEMENT_KINDS", "VEHICLE_MODELS",
           "ELEMENT", "HORIZONTAL", "BREAK", "VERTICAL", "CHANNEL", "IRREGULARITIES",
           "FULL3D", "MIN_CURVE_RADIUS", "MAX_PATTERN_SAMPLES", "MAX_PATTERN_FILE_BYTES",
           "pattern_samples_mm", "check", "plant_track", "plant_vehicle",
           "b176_periodic_pattern"]

# ---- limits (the plant's, see the module comment) -------------------------------------
MAX_CANT_MM = 180.0                 # TrackGeometryLimits::max_cant_m
MAX_GRADIENT_PERMILLE = 40.0        # TrackGeometryLimits::max_gradient_permille
MIN_VERTICAL_RADIUS_M = 500.0       # TrackGeometryLimits::min_vertical_radius_m
DEFAULT_MIN_CURVE_RADIUS_M = 150.0  # VehicleParams::min_curve_radius_m
LAMBDA_MIN_M, LAMBDA_MAX_M = 0.5, 1000.0
MIN_COMPONENTS, MAX_COMPONENTS = 16, 100000
MAX_A_M_RAD = 1e-4
MAX_PATTERN_ABS_MM = 50.0
# ERRI B176 (plant.md; track_irregularity.hpp Erri176Psd presets): A [m rad] by channel, level.
B176_OMEGA_C, B176_OMEGA_R = 0.8246, 0.0206
B176_A = {("alignment", "low"): 2.119e-7, ("vertical", "low"): 4.032e-7,
          ("alignment", "high"): 6.125e-7, ("vertical", "high"): 1.080e-6}
CHANNELS = ("alignment", "vertical", "gauge", "cant")
ELEMENT_KINDS = ("straight", "clothoid", "circular")
VEHICLE_MODELS = ("longitudinal", "full3d")


def _f(doc: str, default: Any = REQUIRED, **kw: Any) -> Field:
    return Field("float", doc, default, **kw)


_POS = {"minimum": 0, "exclusive_minimum": True}

# ---- track keys -----------------------------------------------------------------------
ELEMENT = Field("map", "one alignment element", REQUIRED, fields={
    "kind": Field("str", "`straight`, `clothoid` (curvature and cant linear from the previous "
                  "element's end values to this element's) or `circular`", choices=ELEMENT_KINDS),
    "length_m": _f("length along the track", **_POS, maximum=1e7),
    "radius_m": _f("radius at the element's end, signed: > 0 curves left, < 0 right "
                   "(circular: required; clothoid: absent = ends on a straight; straight: "
                   "absent)", ABSENT),
    "cant_mm": _f("cant (superelevation of the outer rail) at the element's end; changes "
                  "only in clothoids", 0.0, minimum=0, maximum=MAX_CANT_MM),
})
HORIZONTAL = Field("list", "horizontal alignment, elements in order from the track's start "
                   "(absent: a straight); lengths must cover `track.length_m`; needs "
                   "`vehicle.model: full3d` to have lateral effects", ABSENT, item=ELEMENT,
                   min_items=1)
BREAK = Field("map", "one gradient break", REQUIRED, fields={
    "station_m": _f("position of the break (first: 0)", minimum=0),
    "permille": _f("gradient after the break, rising positive",
                   minimum=-MAX_GRADIENT_PERMILLE, maximum=MAX_GRADIENT_PERMILLE),
    "vertical_radius_m": _f("vertical-curve radius centred on the station (0: sharp break)",
                            0.0, minimum=0),
})
VERTICAL = Field("list", "vertical profile with vertical curves (instead of `track.gradient`; "
                 "both models use it)", ABSENT, item=BREAK, min_items=1)
CHANNEL = Field("map", "one irregularity channel", ABSENT, fields={
    "kind": Field("str", "`none`, `pattern` (repeated samples) or `psd` (ERRI B176 spectrum, "
                  "sum of cosines)", choices=("none", "pattern", "psd")),
    "file": Field("str", "pattern: a text file of samples in mm, one per line, `#` comments "
                  "(relative to the scenario)", ABSENT),
    "samples_mm": Field("list", "pattern: the samples inline, in mm", ABSENT,
                        item=_f("a sample"), min_items=2, max_items=100000),
    "spacing_m": _f("pattern: distance between samples", ABSENT, **_POS),
    "start_m": _f("pattern: position of the first sample", 0.0),
    "level": Field("str", "psd: ERRI B176 level (alignment and vertical only; gauge and cant "
                   "need `A_m_rad`)", ABSENT, choices=("low", "high")),
    "A_m_rad": _f("psd: roughness factor A, instead of `level`", ABSENT, **_POS,
                  maximum=MAX_A_M_RAD),
    "lambda_min_m": _f("psd: shortest wavelength", 3.0, minimum=LAMBDA_MIN_M),
    "lambda_max_m": _f("psd: longest wavelength", 150.0, maximum=LAMBDA_MAX_M),
    "n_components": Field("int", "psd: number of cosines", 600, minimum=MIN_COMPONENTS,
                          maximum=MAX_COMPONENTS),
    "seed": Field("int", "psd: seed of the frequencies and phases (absent: the scenario's "
                  "seed)", ABSENT, minimum=0, maximum=2**63 - 1),
})
IRREGULARITIES = Field("map", "imposed rail displacements (full3d model only): `alignment` "
                       "(both rails laterally), `vertical` (level), `gauge` (right rail), `cant` "
                       "(left rail over right)", ABSENT, fields={c: CHANNEL for c in CHANNELS})

# ---- vehicle file keys ----------------------------------------------------------------
_FULL3D_NUM = {
    "wheelset_mass_kg": ("wheelset mass (with axle-hung parts)", _POS),
    "carbody_cg_height_m": ("carbody centre of mass over top of rail", {**_POS, "maximum": 10.0}),
    "bogie_cg_height_m": ("bogie frame centre of mass over top of rail", {**_POS, "maximum": 5.0}),
    "secondary_height_m": ("air spring top plane over top of rail", {**_POS, "maximum": 10.0}),
    "traction_rod_height_m": ("traction rod over top of rail", {**_POS, "maximum": 10.0}),
    "coupler_height_m": ("rear coupler over top of rail", {**_POS, "maximum": 10.0}),
    "coupler_half_length_m": ("carbody centre to rear coupler", {**_POS, "maximum": 100.0}),
    "primary_half_spacing_m": ("axlebox lateral semi-spacing", {**_POS, "maximum": 3.0}),
    "secondary_half_spacing_m": ("air spring lateral semi-spacing", {**_POS, "maximum": 3.0}),
    "yaw_damper_half_spacing_m": ("anti-yaw damper lateral semi-spacing", {**_POS, "maximum": 3.0}),
    "secondary_lateral_damper_Ns_per_m": ("secondary lateral damper, per bogie", {"minimum": 0}),
    "bump_stop_clearance_m": ("lateral bump stop clearance carbody-bogie",
                              {"minimum": 0, "maximum": 1.0}),
    "bump_stop_k_N_per_m": ("lateral bump stop stiffness beyond the clearance", {"minimum": 0}),
    "anti_roll_bar_Nm_per_rad": ("anti-roll bar, per bogie", {"minimum": 0}),
    "yaw_damper_Ns_per_m": ("anti-yaw damper, per damper", {"minimum": 0}),
    "yaw_damper_blow_off_N": ("anti-yaw damper blow-off force", _POS),
    "traction_rod_k_N_per_m": ("traction rod stiffness, per bogie", _POS),
    "traction_rod_c_Ns_per_m": ("traction rod damping, per bogie", {"minimum": 0}),
    "young_modulus_Pa": ("Young's modulus of wheel and rail", _POS),
    "poisson_ratio": ("Poisson's ratio of wheel and rail", {"minimum": 0, "exclusive_minimum": True,
                                                             "maximum": 0.5}),
    "shear_modulus_Pa": ("shear modulus of wheel and rail", _POS),
    "kalker_c11": ("Kalker's coefficient c11", {**_POS, "maximum": 100.0}),
    "kalker_c22": ("Kalker's coefficient c22", {**_POS, "maximum": 100.0}),
    "rail_inclination": ("rail inclination, tan of the rail cant (1:20 = 0.05)",
                         {"minimum": 0, "maximum": 0.2}),
}
_FULL3D_VEC = {  # (doc, items, the plant's bounds of each item: input_vehicle.cpp read_vehicle3d)
    "carbody_inertia_kgm2": ("carbody moments of inertia: roll, pitch, yaw", 3, 1e-3, 1e9),
    "wheelset_inertia_kgm2": ("wheelset moments of inertia: roll, yaw", 2, 1e-3, 1e7),
    "bogie_inertia_kgm2": ("bogie frame moments of inertia: roll, pitch, yaw", 3, 1e-3, 1e8),
    "primary_k_N_per_m": ("primary stiffness per axlebox: x, y, z", 3, 1.0, 1e12),
    "primary_c_Ns_per_m": ("primary damping per axlebox: x, y, z", 3, 0.0, 1e9),
    "secondary_k_N_per_m": ("secondary stiffness per air spring: x, y, z", 3, 1.0, 1e12),
    "secondary_c_Ns_per_m": ("secondary damping per air spring: x, y, z", 3, 0.0, 1e9),
}
FULL3D = Field("map", "bodies, suspensions and contact constants of the full 3D model "
               "(vehicle3d_params.hpp); with `carbody_mass_kg`, `bogie_wheelbase_m`, "
               "`bogie_distance_m` above; required by `vehicle.model: full3d`", ABSENT, fields={
                   **{k: _f(doc, **kw) for k, (doc, kw) in _FULL3D_NUM.items()},
                   **{k: Field("list", f"{doc} ({n} numbers)",
                               item=_f("a value", minimum=lo, maximum=hi),
                               min_items=n) for k, (doc, n, lo, hi) in _FULL3D_VEC.items()},
               })
MIN_CURVE_RADIUS = _f("tightest horizontal curve the vehicle can run (checks "
                      "`track.horizontal`)", ABSENT, minimum=1.0)


# ---- checks ---------------------------------------------------------------------------
MAX_PATTERN_SAMPLES = 1000000         # a pattern file's samples (the plant: 10 000 000)
MAX_PATTERN_FILE_BYTES = 32 * 1024 * 1024


def _read_pattern_file(v: Validator, path: Path, key: str) -> list[float] | None:
    try:
        with open(path, "rb") as fh:
            data = fh.read(MAX_PATTERN_FILE_BYTES + 1)
        if len(data) > MAX_PATTERN_FILE_BYTES:
            v.problem(key, f"a pattern file of at most {MAX_PATTERN_FILE_BYTES} bytes",
                      f"{path}: larger")
            return None
        text = data.decode("utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        v.problem(key, "a readable pattern file (samples in mm, one per line)", f"{path}: {exc}")
        return None
    out: list[float] = []
    for n, line in enumerate(text.splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        try:
            x = float(line)
        except ValueError:
            v.problem(key, "a pattern file of numbers (mm), one per line", f"{path} line {n}: {line!r}")
            return None
        if x != x or abs(x) == float("inf"):
            v.problem(key, "finite samples", f"{path} line {n}: {line!r}")
            return None
        if len(out) == MAX_PATTERN_SAMPLES:
            v.problem(key, f"a pattern file of at most {MAX_PATTERN_SAMPLES} samples",
                      f"{path}: more (line {n})")
            return None
        out.append(x)
    return out


def pattern_samples_mm(ch: dict, here: Path) -> list[float] | None:
    """The pattern's samples (inline or from its file), for a channel already checked."""
    if "samples_mm" in ch:
        return list(ch["samples_mm"])
    return _read_pattern_file(Validator(""), here / ch["file"], "")


def check(v: Validator, d: dict, vehicle: dict, here: Path) -> None:
    """Checks of the 3D keys beyond their types (key paths as in the scenario)."""
    track = d["track"]
    _check_vehicle_model(v, d, vehicle)
    _check_horizontal(v, track, vehicle)
    _check_vertical(v, track)
    irr = track.get("irregularities") or {}
    for c in CHANNELS:
        if irr.get(c):
            _check_irregularity(v, c, irr[c], here)


def _check_vehicle_model(v: Validator, d: dict, vehicle: dict) -> None:
    """full3d: the vehicle file has what the 3D model needs; longitudinal: no irregularities."""
    track = d["track"]
    model = d["vehicle"].get("model", "longitudinal")
    if model == "full3d":
        for key in ("carbody_mass_kg", "bogie_wheelbase_m", "bogie_distance_m", "full3d"):
            if key not in vehicle:
                v.problem("vehicle.model", f"a vehicle file with {key} (required by full3d)",
                          f"full3d with a vehicle without {key}")
        if len(vehicle.get("wheelsets", [])) != 4:
            v.problem("vehicle.model", "a vehicle with 4 wheelsets for full3d (Bo-Bo)",
                      f"{len(vehicle.get('wheelsets', []))} wheelsets")
        f3 = vehicle.get("full3d") or {}
        for key, (_, n, _lo, _hi) in _FULL3D_VEC.items():
            if key in f3 and len(f3[key]) != n:
                v.problem(f"vehicle: full3d.{key}", f"a list of {n} numbers", describe(f3[key]))
        if "carbody_mass_kg" in vehicle and "wheelset_mass_kg" in f3 and not (
                vehicle["mass_kg"] > vehicle["carbody_mass_kg"] + 4 * f3["wheelset_mass_kg"]):
            v.problem("vehicle: mass_kg", "more than carbody_mass_kg + 4 "
                      "full3d.wheelset_mass_kg (the bogie frames weigh the rest)",
                      describe(vehicle["mass_kg"]))
    elif track.get("irregularities"):
        v.problem("track.irregularities", "vehicle.model: full3d (the longitudinal model has "
                  "no lateral or vertical dynamics)", "vehicle.model: longitudinal")


def _check_horizontal(v: Validator, track: dict, vehicle: dict) -> None:
    """The horizontal alignment: radii, curve directions, cant, its length."""
    length = track["length_m"]
    r_min = vehicle.get("min_curve_radius_m", DEFAULT_MIN_CURVE_RADIUS_M)
    hz = track.get("horizontal")
    if hz:
        total, prev_k, prev_h = 0.0, 0.0, 0.0
        for i, e in enumerate(hz):
            p = fpath("track.horizontal", i)
            kind, radius, cant = e["kind"], e.get("radius_m"), e["cant_mm"]
            if kind == "straight" and radius is not None:
                v.problem(fpath(p, "radius_m"), "no radius on a straight", describe(radius))
            if kind == "circular" and radius is None:
                v.problem(fpath(p, "radius_m"), "a radius (required on a circular curve)",
                          "nothing (required key)")
            if radius is not None and abs(radius) < r_min:
                v.problem(fpath(p, "radius_m"), f"a radius of at least {r_min:g} m (the "
                          f"vehicle's min_curve_radius_m)", describe(radius))
            # (a zero radius is refused just above: min_curve_radius_m >= 1)
            k = 0.0 if radius is None or radius == 0 else 1.0 / radius
            if kind == "clothoid" and prev_k * k < 0:
                v.problem(fpath(p, "radius_m"), "no change of curve direction inside a clothoid "
                          "(split it at a straight end)", describe(radius))
            if kind != "clothoid" and cant != prev_h:
                v.problem(fpath(p, "cant_mm"), f"{prev_h:g} mm, the previous element's end "
                          "cant (cant changes only in clothoids)", describe(cant))
            if (kind == "straight" or (kind == "clothoid" and radius is None)) and cant != 0:
                v.problem(fpath(p, "cant_mm"), "0 (no cant without curvature)", describe(cant))
            total += e["length_m"]
            prev_k, prev_h = k, cant
        if total < length - 1e-6:
            v.problem("track.horizontal", f"elements covering track.length_m = {length:g} m",
                      f"{total:g} m in all")


def _check_vertical(v: Validator, track: dict) -> None:
    """The vertical profile: stations, vertical radii, no overlapping curves."""
    length = track["length_m"]
    vt = track.get("vertical")
    if vt:
        if track["gradient"] != [{"from_m": 0.0, "permille": 0.0}]:
            v.problem("track.gradient", "no gradient zones with track.vertical (one vertical "
                      "profile)", describe(track["gradient"]))
        prev_end = 0.0
        for i, b in enumerate(vt):
            p = fpath("track.vertical", i)
            if i == 0:
                if b["station_m"] != 0.0:
                    v.problem(fpath(p, "station_m"), "0 (the first gradient starts at the "
                              "track's start)", describe(b["station_m"]))
                continue
            if not b["station_m"] > vt[i - 1]["station_m"]:
                v.problem(fpath(p, "station_m"), f"a station > {vt[i - 1]['station_m']:g} m "
                          "(stations strictly increasing)", describe(b["station_m"]))
                continue
            rv = b["vertical_radius_m"]
            if 0 < rv < MIN_VERTICAL_RADIUS_M:
                v.problem(fpath(p, "vertical_radius_m"), f"0 (sharp) or at least "
                          f"{MIN_VERTICAL_RADIUS_M:g} m", describe(rv))
                continue
            t = rv * abs(b["permille"] - vt[i - 1]["permille"]) / 1000.0
            if b["station_m"] - t / 2 < prev_end - 1e-9 or b["station_m"] + t / 2 > length + 1e-9:
                v.problem(fpath(p, "vertical_radius_m"), "a vertical curve (length "
                          f"{t:g} m centred on the station) that does not overlap its "
                          "neighbours and lies on the track", describe(rv))
            prev_end = b["station_m"] + t / 2


def _check_irregularity(v: Validator, c: str, ch: dict, here: Path) -> None:
    """One irregularity channel: its keys for its kind, a pattern's samples, a PSD's level."""
    p = fpath("track.irregularities", c)
    kind = ch["kind"]
    allowed = {"none": {"kind"},
               "pattern": {"kind", "file", "samples_mm", "spacing_m", "start_m"},
               "psd": {"kind", "level", "A_m_rad", "lambda_min_m", "lambda_max_m",
                       "n_components", "seed"}}[kind]
    defaults = {"start_m", "lambda_min_m", "lambda_max_m", "n_components"}
    for key in ch:
        if key not in allowed and key not in defaults:
            v.problem(fpath(p, key), f"no {key} with kind {kind}", describe(ch[key]))
    if kind == "pattern":
        if ("file" in ch) == ("samples_mm" in ch):
            v.problem(p, "exactly one of file, samples_mm", "both" if "file" in ch else "neither")
            return
        if "spacing_m" not in ch:
            v.problem(fpath(p, "spacing_m"), "a number > 0 (required with a pattern)",
                      "nothing (required key)")
        samples = ch.get("samples_mm")
        if "file" in ch:
            fp = here / ch["file"]
            if not fp.is_file():
                v.problem(fpath(p, "file"), "an existing pattern file (relative to the "
                          "scenario)", f"{ch['file']!r} (no file {fp})")
                return
            samples = _read_pattern_file(v, fp, fpath(p, "file"))
            if samples is None:
                return
            if len(samples) < 2:
                v.problem(fpath(p, "file"), "at least 2 samples", f"{len(samples)} in {fp}")
        for j, x in enumerate(samples or []):
            if abs(x) > MAX_PATTERN_ABS_MM:
                where = fpath(p, "file") if "file" in ch else fpath(fpath(p, "samples_mm"), j)
                v.problem(where, f"samples within +-{MAX_PATTERN_ABS_MM:g} mm",
                          f"{x:g} mm (sample {j})")
                break
    elif kind == "psd":
        if ("level" in ch) == ("A_m_rad" in ch):
            v.problem(p, "exactly one of level, A_m_rad", "both" if "level" in ch else "neither")
        elif "level" in ch and c in ("gauge", "cant"):
            v.problem(fpath(p, "level"), f"A_m_rad for the {c} channel (B176 levels are "
                      "given for alignment and vertical)", describe(ch["level"]))
        if not ch["lambda_min_m"] < ch["lambda_max_m"]:
            v.problem(fpath(p, "lambda_min_m"), f"a wavelength < lambda_max_m = "
                      f"{ch['lambda_max_m']:g}", describe(ch["lambda_min_m"]))


# ---- plant input ----------------------------------------------------------------------
def plant_track(track: dict, seed: int, here: Path) -> dict[str, Any]:
    """Plant-input keys of the 3D track (only those given; SI; docs/interfaces.md)."""
    out: dict[str, Any] = {}
    if track.get("horizontal"):
        out["horizontal"] = [{
            "kind": e["kind"], "length_m": e["length_m"],
            "end_curvature_1pm": 0.0 if e.get("radius_m") is None else 1.0 / e["radius_m"],
            "end_cant_m": e["cant_mm"] / 1000.0} for e in track["horizontal"]]
    if track.get("vertical"):
        out["vertical"] = [{"station_m": b["station_m"], "permille": b["permille"],
                            "transition_radius_m": b["vertical_radius_m"]}
                           for b in track["vertical"]]
    irr = track.get("irregularities") or {}
    chans: dict[str, Any] = {}
    for c in CHANNELS:
        ch = irr.get(c)
        if not ch or ch["kind"] == "none":
            continue
        if ch["kind"] == "pattern":
            samples = pattern_samples_mm(ch, here) or []
            chans[c] = {"kind": "pattern", "spacing_m": ch["spacing_m"], "start_m": ch["start_m"],
                        "samples_m": [x / 1000.0 for x in samples]}
        else:
            a = ch["A_m_rad"] if "A_m_rad" in ch else B176_A[(c, ch["level"])]
            chans[c] = {"kind": "psd", "A_m_rad": a, "omega_c_radpm": B176_OMEGA_C,
                        "omega_r_radpm": B176_OMEGA_R, "lambda_min_m": ch["lambda_min_m"],
                        "lambda_max_m": ch["lambda_max_m"], "n_components": ch["n_components"],
                        "seed": ch.get("seed", seed)}
    if chans:
        out["irregularities"] = chans
    return out


def plant_vehicle(d: dict, vehicle: dict) -> dict[str, Any]:
    """Plant-input vehicle keys of the 3D model (only those given)."""
    out: dict[str, Any] = {}
    model = d["vehicle"].get("model", "longitudinal")
    if model != "longitudinal":
        out["model"] = model
    if "min_curve_radius_m" in vehicle and d["track"].get("horizontal"):  # checks the curves
        out["min_curve_radius_m"] = vehicle["min_curve_radius_m"]
    if model == "full3d":
        f3 = dict(vehicle["full3d"])
        for key in ("carbody_mass_kg", "bogie_wheelbase_m", "bogie_distance_m"):
            f3[key] = vehicle[key]
        out["full3d"] = {k: (list(x) if isinstance(x, list) else x) for k, x in f3.items()}
    return out


# ---- periodic B176 patterns (the reference runs' repeated 700 m pattern) --------------
def b176_periodic_pattern(a_m_rad: float, period_m: float, spacing_m: float,
                          lambda_min_m: float, lambda_max_m: float, seed: int) -> list[float]:
    """Samples [mm] of one period of an exactly periodic signal with the ERRI B176 spectrum
    S(W) = A Wc^2 / ((W^2 + Wr^2)(W^2 + Wc^2)) (one-sided, as in the plant): one cosine per
    harmonic W_k = 2 pi k / period inside [2 pi / lambda_max, 2 pi / lambda_min], amplitude
    sqrt(2 * integral of S over the harmonic's bin [W_k - dW/2, W_k + dW/2]), phase uniform
    from numpy's PCG64 seeded with ``seed``. Periodic by construction, so repeating it has no
    jump; its variance is the integral of S over the band (to the bins' edges)."""

    import numpy as np

    wc, wr = B176_OMEGA_C, B176_OMEGA_R
    k0 = a_m_rad * wc * wc / (wc * wc - wr * wr)

    def integral(lo: float, hi: float) -> float:
        f = lambda w: math.atan(w / wr) / wr - math.atan(w / wc) / wc  # noqa: E731
        return k0 * (f(hi) - f(lo))

    dw = 2 * math.pi / period_m
    k_lo = math.ceil((2 * math.pi / lambda_max_m) / dw)
    k_hi = math.floor((2 * math.pi / lambda_min_m) / dw)
    ks = np.arange(k_lo, k_hi + 1)
    amp = np.array([math.sqrt(2 * integral((k - 0.5) * dw, (k + 0.5) * dw)) for k in ks])
    phase = np.random.Generator(np.random.PCG64(seed)).uniform(0, 2 * math.pi, ks.size)
    n = int(round(period_m / spacing_m))
    s = np.arange(n) * spacing_m
    z = (amp[None, :] * np.cos(np.outer(s, ks * dw) + phase[None, :])).sum(axis=1)
    return [float(x) * 1000.0 for x in z]
