"""Scoring of odometry estimates against the SUBSET-041 §5.3 accuracy envelopes.

The definitions are those of ``shared/spec/ertms-scoring.md``; this module is their one
implementation in the harness. The report (``report/html.py``) and the JUnit writer
(``report/junit.py``) take figure names, clauses, units and pass limits from the tables here
(``FIGURES``, ``CRITERIA``), never from their own copies.

Conventions chosen where the definitions are silent (also in the docstrings below):

* Above 500 km/h the allowed speed error is held at 12 km/h: the clause defines the
  envelope up to 500 km/h and holding its last value never widens it.
* A cycle's duration is the time since the previous report; the first cycle lasts as
  long as the second (the firmware's nominal cycle), so ``duration_s`` is
  ``t[-1] - t[0]`` plus one cycle and, for reports at ``k·T`` (k = 1..N), ``N·T``.
* A non-finite value (NaN, inf) in any input of a figure makes that figure
  "not computable": it is written as ``null`` and the figure, its section and the run
  fail. A cycle whose ratio is not computable counts as outside the envelope (for
  ``time_outside_s``) and as not contained (for containments).
* The speed-interval containment (v_min ≤ v_true ≤ v_max) is reported but does not
  gate ``speed.pass``: ertms-scoring.md gives it no pass criterion, whereas it gives
  one for the distance interval (containment must be 1.0).
"""

from __future__ import annotations

import math
from typing import Any, Iterable, NamedTuple

import numpy as np

from odosil.errors import InputError
from odosil.protocol import MODE_NO_MOTION_DATA

__all__ = ["KMH_PER_MPS", "SPEED_ALLOWED_LOW_KMH", "SPEED_KNEE_KMH", "SPEED_TOP_KMH",
           "SPEED_ALLOWED_TOP_KMH", "DISTANCE_ALLOWED_FIXED_M", "DISTANCE_ALLOWED_FRACTION",
           "AGE_LIMIT_S", "CLAUSE_DISTANCE", "CLAUSE_SPEED", "CLAUSE_AGE", "CLAUSES",
           "STANDARD", "STANDARD_ISSUE", "REQUIREMENTS", "INTERPRETATIONS",
           "SECTIONS", "Figure", "FIGURES", "DEFINITIONS", "Criterion", "CRITERIA",
           "LOWER_IS_WORSE", "allowed_speed_error_kmh", "allowed_distance_error_m",
           "cycle_durations", "reset_indices", "distance_since_reset", "passes",
           "figure_value", "format_value", "failure_message", "criterion_text",
           "interval_cycles", "initialisation_cycle_count", "contained", "CHUNK", "score_run", "failed_figures",
           "clause_passes", "worst_ratio", "expectation_problems", "compare_expected",
           "all_as_expected", "expectation_text", "PERCENTILES", "WORST_COUNT", "summarise"]

KMH_PER_MPS = 3.6

# SUBSET-041 §5.3.1.2 (speed)
SPEED_ALLOWED_LOW_KMH = 2.0
SPEED_KNEE_KMH = 30.0
SPEED_TOP_KMH = 500.0
SPEED_ALLOWED_TOP_KMH = 12.0
# SUBSET-041 §5.3.1.1 (distance)
DISTANCE_ALLOWED_FIXED_M = 5.0
DISTANCE_ALLOWED_FRACTION = 0.05
# SUBSET-041 §5.3.1.3 (age)
AGE_LIMIT_S = 1.0

CLAUSE_DISTANCE = "SUBSET-041 §5.3.1.1"
CLAUSE_SPEED = "SUBSET-041 §5.3.1.2"
CLAUSE_AGE = "SUBSET-041 §5.3.1.3"
CLAUSES = (CLAUSE_DISTANCE, CLAUSE_SPEED, CLAUSE_AGE)

# The standard, and each clause's requirement as the bench applies it (the project's
# statement of SUBSET-041 §5.3: ../shared/spec/ertms-scoring.md). That statement names
# no issue of the document: a test record says so rather than guess one.
STANDARD = ("UNISIG SUBSET-041, ERTMS/ETCS Performance Requirements for Interoperability, "
            "§5.3")
STANDARD_ISSUE = ("not stated: the bench's requirement texts are its specification's "
                  "(shared/spec/ertms-scoring.md), which cites §5.3 without an issue")
REQUIREMENTS: dict[str, str] = {
    CLAUSE_DISTANCE: "For every measured distance s, the accuracy is at least ±(5 m + 5 % "
    "of s): both the over-reading and the under-reading amounts are at most 5 m + 0.05·s; "
    "s is the distance travelled since the last reset of the interval (the start of the "
    "run, or the last balise group used as reference).",
    CLAUSE_SPEED: "Speed accuracy ±2 km/h below 30 km/h, then growing linearly to ±12 km/h "
    "at 500 km/h: allowed(v) = 2 + (v − 30)·10/470 km/h for v ≥ 30 km/h.",
    CLAUSE_AGE: "The speed and position used in a report are estimated less than 1 s "
    "before it is sent.",
}

SECTIONS = ("speed", "distance", "interval", "age")


class Figure(NamedTuple):
    """One scored figure: the requirement clause it evidences, a short name, its unit."""

    clause: str
    description: str
    unit: str


# figure id ("section.key" of the result record) -> (clause, description, unit)
FIGURES: dict[str, Figure] = {
    "speed.max_abs_error_kmh": Figure(CLAUSE_SPEED, "max speed error", "km/h"),
    "speed.max_envelope_ratio": Figure(CLAUSE_SPEED, "speed envelope ratio", ""),
    "speed.time_outside_s": Figure(CLAUSE_SPEED, "time outside speed envelope", "s"),
    "speed.interval_containment": Figure(CLAUSE_SPEED, "speed interval containment", ""),
    "distance.max_abs_error_m": Figure(CLAUSE_DISTANCE, "max distance error", "m"),
    "distance.max_envelope_ratio": Figure(CLAUSE_DISTANCE, "distance envelope ratio", ""),
    "distance.final_error_m": Figure(CLAUSE_DISTANCE, "final distance error", "m"),
    "interval.containment": Figure(CLAUSE_DISTANCE, "interval containment", ""),
    "interval.max_halfwidth_ratio": Figure(CLAUSE_DISTANCE, "interval half-width ratio", ""),
    "age.max_age_s": Figure(CLAUSE_AGE, "age", "s"),
    "age.init_s": Figure(CLAUSE_AGE, "initialisation time", "s"),
}

# Longer definitions, shown next to the figures in reports.
DEFINITIONS: dict[str, str] = {
    "speed.max_abs_error_kmh": "max over cycles of |v_est − v_true|",
    "speed.max_envelope_ratio": "max over cycles of |v_est − v_true| / allowed(|v_true|), "
    "allowed = 2 km/h below 30 km/h, 2 + (v − 30)·10/470 km/h up to 12 km/h at 500 km/h",
    "speed.time_outside_s": "total duration of the cycles with speed envelope ratio > 1",
    "speed.interval_containment": "fraction of cycles with v_min ≤ v_true ≤ v_max "
    "(informative, not pass-gating)",
    "distance.max_abs_error_m": "max over cycles of |d_est − d_true|, both since the last reset",
    "distance.max_envelope_ratio": "max over cycles of |d_est − d_true| / (5 m + 0.05·s), "
    "s the path travelled since the last reset",
    "distance.final_error_m": "d_est − d_true at the last cycle, since the last reset",
    "interval.containment": "fraction of cycles with d_min ≤ d_true ≤ d_max",
    "interval.max_halfwidth_ratio": "max over cycles of max(d_max − d_est, d_est − d_min) "
    "/ (5 m + 0.05·s)",
    "age.max_age_s": "max over cycles of the age of the estimate when reported; the "
    "initialisation time counts as an age (no measurement yet)",
    "age.init_s": "time from power-up to the firmware's first speed measurement (its "
    "reports carry the no-motion-data mode bit until then); those first cycles are left "
    "out of the speed figures, never out of the distance and interval figures",
}


class Criterion(NamedTuple):
    """A pass criterion: ``op`` is "le" (value ≤ limit), "lt" (value < limit) or
    "eq" (value == limit)."""

    op: str
    limit: float


# The pass-gating figures and their criteria. Every other figure is informative.
CRITERIA: dict[str, Criterion] = {
    "speed.max_envelope_ratio": Criterion("le", 1.0),
    "distance.max_envelope_ratio": Criterion("le", 1.0),
    "interval.containment": Criterion("eq", 1.0),
    "interval.max_halfwidth_ratio": Criterion("le", 1.0),
    "age.max_age_s": Criterion("lt", AGE_LIMIT_S),
}

# Where a pass criterion is the bench's own reading of the requirement, not its letter
# (a test record marks these): why.
INTERPRETATIONS: dict[str, str] = {
    "interval.containment": "the bench's interpretation: §5.3.1.1 bounds the over- and "
    "under-reading amounts; that the interval [d_min, d_max] holds the true position in "
    "every cycle (containment 1.0) is the safety reading of those amounts",
    "interval.max_halfwidth_ratio": "the bench's interpretation: the over- and "
    "under-reading amounts are taken as the interval's half-widths about the estimate, "
    "max(d_max − d_est, d_est − d_min), against 5 m + 0.05·s",
    "age.max_age_s": "the bench's interpretation: the initialisation time (no measurement "
    "yet since power-up) counts as an age",
    "speed.max_envelope_ratio": "the bench's interpretation in part: the power-up cycles "
    "before the first speed measurement are left out (age.init_s covers them)",
}

# Figures where a smaller value is worse (all others: a larger magnitude is worse).
LOWER_IS_WORSE = frozenset({"interval.containment", "speed.interval_containment"})

_OP_TEXT = {"le": ("≤", ">"), "lt": ("<", "≥"), "eq": ("=", "<")}


# --------------------------------------------------------------------------- envelopes


def allowed_speed_error_kmh(v_kmh: np.ndarray) -> np.ndarray:
    """Allowed speed error (km/h) at speed ``v_kmh`` (SUBSET-041 §5.3.1.2).

    2 km/h below 30 km/h, then 2 + (v − 30)·10/470 km/h, reaching 12 km/h at 500 km/h.
    Above 500 km/h the value is held at 12 km/h (the clause stops at 500 km/h; holding
    never widens the envelope). The speed's sign is ignored (the envelope is for the
    magnitude); NaN gives NaN.
    """
    v = np.abs(np.asarray(v_kmh, dtype=float))
    slope = (SPEED_ALLOWED_TOP_KMH - SPEED_ALLOWED_LOW_KMH) / (SPEED_TOP_KMH - SPEED_KNEE_KMH)
    grown = SPEED_ALLOWED_LOW_KMH + (v - SPEED_KNEE_KMH) * slope
    out = np.where(v < SPEED_KNEE_KMH, SPEED_ALLOWED_LOW_KMH,
                   np.where(v > SPEED_TOP_KMH, SPEED_ALLOWED_TOP_KMH, grown))
    return np.where(np.isnan(v), np.nan, out)


def allowed_distance_error_m(s_m: np.ndarray) -> np.ndarray:
    """Allowed distance error (m) after a travelled distance ``s_m`` (SUBSET-041
    §5.3.1.1): 5 m + 0.05·s. A negative distance is not a distance travelled and gives
    NaN (so that a figure using it fails rather than passing against a shrunk
    envelope)."""
    s = np.asarray(s_m, dtype=float)
    out = DISTANCE_ALLOWED_FIXED_M + DISTANCE_ALLOWED_FRACTION * s
    return np.where(s < 0.0, np.nan, out)


# --------------------------------------------------------------------------- helpers


def cycle_durations(t_s: np.ndarray) -> np.ndarray:
    """Duration of each cycle: time since the previous report; the first cycle lasts as
    long as the second. One cycle alone lasts 0 s."""
    t = np.asarray(t_s, dtype=float)
    if t.size < 2:
        return np.zeros(t.size)
    dt = np.diff(t)
    return np.concatenate(([dt[0]], dt))


def _array(trace: dict[str, Any], key: str, n: int | None) -> np.ndarray:
    if key not in trace:
        raise ValueError(f"trace: missing key {key!r}")
    a = np.asarray(trace[key], dtype=float)
    if a.ndim != 1:
        raise ValueError(f"trace[{key!r}]: expected one value per cycle, got shape {a.shape}")
    if n is not None and a.size != n:
        raise ValueError(f"trace[{key!r}]: expected {n} values (one per cycle), got {a.size}")
    return a


def reset_indices(trace: dict[str, Any], algorithm: str, n: int) -> np.ndarray:
    """The sorted cycle indices where ``algorithm``'s interval was reset (may be empty)."""
    key = f"{algorithm}.reset_index"
    if key not in trace or trace[key] is None:
        return np.zeros(0, dtype=np.int64)
    raw = np.asarray(trace[key]).ravel()
    if raw.size == 0:
        return np.zeros(0, dtype=np.int64)
    if not np.issubdtype(raw.dtype, np.integer):
        if not np.all(np.isfinite(raw.astype(float))) or np.any(raw != np.round(raw)):
            raise ValueError(f"trace[{key!r}]: expected integer cycle indices")
    idx = np.unique(raw.astype(np.int64))
    if idx[0] < 0 or idx[-1] >= n:
        raise ValueError(f"trace[{key!r}]: cycle indices must be in [0, {n - 1}], "
                         f"got {int(idx[0])}..{int(idx[-1])}")
    return idx


def distance_since_reset(trace: dict[str, Any], algorithm: str) -> dict[str, np.ndarray]:
    """True and estimated distances of ``algorithm`` since the last reset, per cycle.

    Returns ``s`` (path travelled since the reset), ``d_true``, ``d_est``, ``d_min``,
    ``d_max`` and ``resets`` (the reset cycle indices). Before the first reset (or with
    no ``ALGO.reset_index``) the reference is the start: firmware distance 0 is s_true
    0 and s is ``path_true_m``. From a reset cycle r on: d_true = s_true − s_true[r],
    d_est/d_min/d_max are taken minus d_est[r], and s = path − path[r].
    """
    s_true = _array(trace, "s_true_m", None)
    n = s_true.size
    path = _array(trace, "path_true_m", n)
    d_est = _array(trace, f"{algorithm}.d_est_m", n)
    d_min = _array(trace, f"{algorithm}.d_min_m", n)
    d_max = _array(trace, f"{algorithm}.d_max_m", n)
    resets = reset_indices(trace, algorithm, n)

    # For each cycle, the index of the last reset at or before it (-1: the start).
    ref = np.full(n, -1, dtype=np.int64)
    if resets.size:
        pos = np.searchsorted(resets, np.arange(n), side="right") - 1
        ref = np.where(pos >= 0, resets[np.clip(pos, 0, None)], -1)
    started = ref >= 0
    r = np.clip(ref, 0, None)
    off_true = np.where(started, s_true[r] if n else 0.0, 0.0)
    off_est = np.where(started, d_est[r] if n else 0.0, 0.0)
    off_path = np.where(started, path[r] if n else 0.0, 0.0)
    return {
        "s": path - off_path,
        "d_true": s_true - off_true,
        "d_est": d_est - off_est,
        "d_min": d_min - off_est,
        "d_max": d_max - off_est,
        "resets": resets,
    }


def _finite_max(x: np.ndarray) -> float | None:
    """max(x) as a float, or None when x is empty or holds any non-finite value."""
    if x.size == 0 or not np.all(np.isfinite(x)):
        return None
    return float(np.max(x))


def _finite(v: float) -> float | None:
    v = float(v)
    return v if math.isfinite(v) else None


def _fraction(mask: np.ndarray) -> float | None:
    return float(np.count_nonzero(mask)) / mask.size if mask.size else None


def passes(figure: str, value: float | None) -> bool:
    """Whether ``value`` of a pass-gating ``figure`` meets its criterion (None fails)."""
    crit = CRITERIA[figure]
    if value is None or not math.isfinite(value):
        return False
    if crit.op == "le":
        return value <= crit.limit
    if crit.op == "lt":
        return value < crit.limit
    return value == crit.limit


def figure_value(record: dict, figure: str) -> float | None:
    """The value of ``figure`` ("section.key") in a score_run record."""
    section, key = figure.split(".", 1)
    return record.get(section, {}).get(key)


def format_value(value: float | None, limit: float | None = None) -> str:
    """A short text for a figure's value; enough digits that a value different from
    ``limit`` never prints as the limit. None prints as "not computable"."""
    if value is None:
        return "not computable"
    text = f"{value:.4g}"
    if limit is not None and value != limit:
        digits = 4
        while digits < 17 and float(text) == limit:
            digits += 1
            text = f"{value:.{digits}g}"
    return text


def failure_message(figure: str, value: float | None) -> str:
    """E.g. "speed envelope ratio 1.37 > 1 (SUBSET-041 §5.3.1.2)"."""
    fig = FIGURES[figure]
    crit = CRITERIA[figure]
    unit = f" {fig.unit}" if fig.unit else ""
    limit = f"{crit.limit:g}{unit}"
    if value is None:
        return (f"{fig.description} not computable: non-finite values (NaN/inf) or no "
                f"cycles; required {_OP_TEXT[crit.op][0]} {limit} ({fig.clause})")
    return (f"{fig.description} {format_value(value, crit.limit)}{unit} "
            f"{_OP_TEXT[crit.op][1]} {limit} ({fig.clause})")


def criterion_text(figure: str) -> str:
    """E.g. "≤ 1" or "< 1 s"."""
    crit = CRITERIA[figure]
    unit = FIGURES[figure].unit
    return f"{_OP_TEXT[crit.op][0]} {crit.limit:g}" + (f" {unit}" if unit else "")


# --------------------------------------------------------------------------- scoring


def _initialisation_cycles(trace: dict[str, np.ndarray], algorithm: str, n: int) -> np.ndarray:
    """Mask of the leading cycles whose report says "no speed measurement since power-up"
    (MODE_NO_MOTION_DATA); all False when the trace has no mode array."""
    mode = trace.get(f"{algorithm}.mode")
    if mode is None:
        return np.zeros(n, dtype=bool)
    mode = np.asarray(mode)
    if mode.shape != (n,):
        raise ValueError(f"trace['{algorithm}.mode']: expected {n} values (one per cycle), "
                         f"got shape {mode.shape}")
    flagged = (mode.astype(np.int64) & MODE_NO_MOTION_DATA) != 0
    return np.cumprod(flagged).astype(bool)  # only the leading run counts


def initialisation_cycle_count(trace: dict[str, Any], algorithm: str) -> int:
    """How many leading cycles the speed figures of :func:`score_run` leave out for
    ``algorithm`` (its reports' MODE_NO_MOTION_DATA since power-up; 0 without a mode
    array), read CHUNK rows at a time."""
    mode = trace.get(f"{algorithm}.mode")
    if mode is None:
        return 0
    n = int(np.shape(mode)[0])
    for i0 in range(0, n, CHUNK):
        flagged = (np.asarray(mode[i0:i0 + CHUNK]).astype(np.int64) & MODE_NO_MOTION_DATA) != 0
        if not flagged.all():
            return i0 + int(np.argmin(flagged))
    return n


def interval_cycles(trace: dict[str, Any], algorithm: str) -> dict[str, dict[str, np.ndarray]]:
    """The cycles, truth and edges that the two containment figures of :func:`score_run`
    count, per interval, as whole arrays: ``{"distance": {...}, "speed": {...}}``, each
    with ``cycle`` (indices into the trace), ``lo``, ``truth``, ``hi`` (and ``est``).

    Distance (``interval.containment``): every cycle, the truth and the interval since the
    last reset (:func:`distance_since_reset`). Speed (``speed.interval_containment``): the
    cycles after the initialisation ones (MODE_NO_MOTION_DATA at power-up), v_true
    against [v_min, v_max]. A cycle is contained exactly when ``lo <= truth <= hi``
    (:func:`contained`), as score_run counts it."""
    rel = distance_since_reset(trace, algorithm)
    n = rel["d_true"].size
    p = f"{algorithm}."
    v_true = _array(trace, "v_true_mps", n)
    v = {k: _array(trace, p + k, n) for k in ("v_est_mps", "v_min_mps", "v_max_mps")}
    scored = ~_initialisation_cycles(trace, algorithm, n)
    return {
        "distance": {"cycle": np.arange(n), "lo": rel["d_min"], "truth": rel["d_true"],
                     "hi": rel["d_max"], "est": rel["d_est"]},
        "speed": {"cycle": np.flatnonzero(scored), "lo": v["v_min_mps"][scored],
                  "truth": v_true[scored], "hi": v["v_max_mps"][scored],
                  "est": v["v_est_mps"][scored]},
    }


def contained(lo: np.ndarray, truth: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Per cycle, whether the truth lies in [lo, hi] (False where any is NaN)."""
    return (lo <= truth) & (truth <= hi)


# Rows scored at once: score_run's memory does not grow with the run's length (a trace
# of memory-mapped or lazily read columns is read CHUNK rows at a time). A run of at most
# CHUNK cycles is scored in one piece.
CHUNK = 1 << 16


def _check_column(trace: dict[str, Any], key: str, n: int | None) -> int:
    """The length of column ``key`` (one value per cycle), without reading it."""
    if key not in trace:
        raise ValueError(f"trace: missing key {key!r}")
    a = trace[key]
    shape = getattr(a, "shape", None)
    if shape is None:
        shape = np.shape(np.asarray(a, dtype=float))
    if len(shape) != 1:
        raise ValueError(f"trace[{key!r}]: expected one value per cycle, got shape {tuple(shape)}")
    if n is not None and shape[0] != n:
        raise ValueError(f"trace[{key!r}]: expected {n} values (one per cycle), got {shape[0]}")
    return int(shape[0])


def _rows(trace: dict[str, Any], key: str, i0: int, i1: int) -> np.ndarray:
    a = trace[key]
    if isinstance(a, (list, tuple)):
        a = np.asarray(a, dtype=float)
    return np.asarray(a[i0:i1], dtype=float)


class _Max:
    """Streaming ``_finite_max``: None when empty or when any value is not finite."""

    def __init__(self) -> None:
        self.count, self.bad, self.value = 0, False, -math.inf

    def add(self, x: np.ndarray) -> None:
        if x.size == 0:
            return
        self.count += x.size
        if not np.all(np.isfinite(x)):
            self.bad = True
        elif not self.bad:
            self.value = max(self.value, float(np.max(x)))

    def result(self) -> float | None:
        return None if self.count == 0 or self.bad else self.value


def score_run(trace: dict[str, np.ndarray], algorithm: str, scenario: str) -> dict:
    """Score one algorithm of one run against SUBSET-041 §5.3.

    ``trace`` holds per firmware cycle: ``t_s``, ``s_true_m`` (signed along-track
    position since the start), ``path_true_m`` (absolute path length since the start),
    ``v_true_mps`` and, for ``algorithm``, ``ALGO.d_est_m``, ``ALGO.d_min_m``,
    ``ALGO.d_max_m``, ``ALGO.v_est_mps``, ``ALGO.v_min_mps``, ``ALGO.v_max_mps``,
    ``ALGO.age_s`` and optionally ``ALGO.reset_index`` (see ``distance_since_reset``).
    The columns may be arrays, memory maps or anything sliced by rows: they are read
    CHUNK rows at a time.

    Returns the result.json record (architecture.md), JSON-safe: a figure that cannot
    be computed is None and fails. Raises ValueError naming the key for a missing key,
    a length mismatch, a time base that is not finite and strictly increasing, or bad
    reset indices.
    """
    p = f"{algorithm}."
    n, mode = _check_score_columns(trace, algorithm)
    resets = reset_indices(trace, algorithm, n)
    tally = _Tally()
    steps = _TimeSteps(trace, n)
    off = (0.0, 0.0, 0.0)  # s_true, d_est, path at the last reset before the chunk
    for i0 in range(0, n, CHUNK):
        i1 = min(n, i0 + CHUNK)
        t, dt = steps.chunk(i0, i1)
        c = {key: _rows(trace, key, i0, i1) for key in (
            "path_true_m", "v_true_mps", "s_true_m", p + "v_est_mps", p + "v_min_mps",
            p + "v_max_mps", p + "age_s", p + "d_est_m", p + "d_min_m", p + "d_max_m")}
        init = tally.initialisation(mode, i0, i1, t.size)
        rel, off = _chunk_since_reset(resets, i0, i1, c, p, off)
        tally.add(c, p, rel, init, dt)
    return tally.record(scenario, algorithm, n, mode)


def _check_score_columns(trace: dict[str, Any], algorithm: str) -> tuple[int, Any]:
    """The number of cycles of ``trace`` and its ``ALGO.mode`` column (or None), every
    column score_run reads checked for its length."""
    p = f"{algorithm}."
    n = _check_column(trace, "t_s", None)
    for key in ("path_true_m", "v_true_mps", p + "v_est_mps", p + "v_min_mps",
                p + "v_max_mps", p + "age_s"):
        _check_column(trace, key, n)
    mode = trace.get(p + "mode")
    if mode is not None and np.shape(mode) != (n,):
        raise ValueError(f"trace['{algorithm}.mode']: expected {n} values (one per cycle), "
                         f"got shape {np.shape(mode)}")
    n_s = _check_column(trace, "s_true_m", None)
    for key in ("path_true_m", p + "d_est_m", p + "d_min_m", p + "d_max_m"):
        _check_column(trace, key, n_s)
    if n_s != n:
        raise ValueError(f"trace['s_true_m']: expected {n} values (one per cycle), "
                         f"got {n_s}")
    return n, mode


class _TimeSteps:
    """The time base read chunk by chunk: each chunk's times and the time step of each of
    its cycles (the first cycle's step is the second's), checked finite and increasing."""

    def __init__(self, trace: dict[str, Any], n: int) -> None:
        self.trace, self.n = trace, n
        self.prev_t: float | None = None

    def chunk(self, i0: int, i1: int) -> tuple[np.ndarray, np.ndarray]:
        t = _rows(self.trace, "t_s", i0, i1)
        prev_t = self.prev_t
        steps = np.diff(t) if prev_t is None else np.diff(np.concatenate(([prev_t], t)))
        if not np.all(np.isfinite(t)) or np.any(steps <= 0):
            raise ValueError("trace['t_s']: expected finite, strictly increasing times")
        if prev_t is None:
            if steps.size == 0 and self.n > 1:  # a first chunk of one row: the second's step
                second = _rows(self.trace, "t_s", 1, 2)
                steps_1 = second - t
                first_dt = float(steps_1[0])
            else:
                first_dt = float(steps[0]) if steps.size else 0.0
            dt = np.concatenate(([first_dt], steps)) if self.n > 1 else np.zeros(t.size)
        else:
            dt = steps
        self.prev_t = float(t[-1])
        return t, dt


def _chunk_since_reset(resets: np.ndarray, i0: int, i1: int, c: dict[str, np.ndarray],
                       p: str, off: tuple) -> tuple[dict[str, np.ndarray], tuple]:
    """Distances of rows i0..i1 since the last reset (see distance_since_reset): rel_s
    (path), d_true, rel_est, rel_min, rel_max; and the offsets carried to the next chunk."""
    path, s_true, d_est = c["path_true_m"], c["s_true_m"], c[p + "d_est_m"]
    d_min, d_max = c[p + "d_min_m"], c[p + "d_max_m"]
    if not resets.size:
        return {"rel_s": path, "d_true": s_true, "rel_est": d_est, "rel_min": d_min,
                "rel_max": d_max}, off
    pos = np.searchsorted(resets, np.arange(i0, i1), side="right") - 1
    ref = np.where(pos >= 0, resets[np.clip(pos, 0, None)], -1)
    here = ref >= i0
    r = np.clip(ref - i0, 0, None)
    o_true = np.where(here, s_true[r], np.where(ref >= 0, off[0], 0.0))
    o_est = np.where(here, d_est[r], np.where(ref >= 0, off[1], 0.0))
    o_path = np.where(here, path[r], np.where(ref >= 0, off[2], 0.0))
    if ref[-1] >= 0:
        off = (float(o_true[-1]), float(o_est[-1]), float(o_path[-1]))
    return {"rel_s": path - o_path, "d_true": s_true - o_true, "rel_est": d_est - o_est,
            "rel_min": d_min - o_est, "rel_max": d_max - o_est}, off


class _Tally:
    """What score_run gathers over the chunks, and the record it makes of it."""

    def __init__(self) -> None:
        self.speed_err, self.speed_ratio, self.dist_err, self.dist_ratio = (
            _Max(), _Max(), _Max(), _Max())
        self.hw_ratio, self.age_max = _Max(), _Max()
        self.time_outside = self.duration = self.init_s = 0.0
        self.scored_count = self.v_in = self.d_in = 0
        self.final_error: float | None = None
        self.last_path = 0.0
        self.still_init = True

    def initialisation(self, mode: Any, i0: int, i1: int, size: int) -> np.ndarray:
        """The chunk's cycles of the leading MODE_NO_MOTION_DATA run (power-up)."""
        if mode is None or not self.still_init:
            init = np.zeros(size, dtype=bool)
        else:
            flagged = (np.asarray(mode[i0:i1]).astype(np.int64) & MODE_NO_MOTION_DATA) != 0
            init = np.cumprod(flagged).astype(bool)  # only the leading run counts
        if init.size:
            self.still_init = self.still_init and bool(init[-1])
        return init

    def add(self, c: dict[str, np.ndarray], p: str, rel: dict[str, np.ndarray],
            init: np.ndarray, dt: np.ndarray) -> None:
        v_true, v_est = c["v_true_mps"], c[p + "v_est_mps"]
        with np.errstate(invalid="ignore", divide="ignore"):
            # Speed, §5.3.1.2
            e_v_kmh = (v_est - v_true) * KMH_PER_MPS
            allowed_v = allowed_speed_error_kmh(np.abs(v_true) * KMH_PER_MPS)
            ratio_v = np.abs(e_v_kmh) / allowed_v
            outside_v = ~(ratio_v <= 1.0) & ~init  # not computable counts as outside
            v_contained = contained(c[p + "v_min_mps"], v_true, c[p + "v_max_mps"])
            scored_v = ~init

            # Distance, §5.3.1.1
            rel_est, d_true = rel["rel_est"], rel["d_true"]
            e_d = rel_est - d_true
            allowed_d = allowed_distance_error_m(rel["rel_s"])
            ratio_d = np.abs(e_d) / allowed_d
            d_contained = contained(rel["rel_min"], d_true, rel["rel_max"])
            halfwidth = np.maximum(rel["rel_max"] - rel_est, rel_est - rel["rel_min"])
            ratio_hw = halfwidth / allowed_d

        self.speed_err.add(np.abs(e_v_kmh[scored_v]))
        self.speed_ratio.add(ratio_v[scored_v])
        self.time_outside += float(np.sum(dt[outside_v]))
        self.scored_count += int(np.count_nonzero(scored_v))
        self.v_in += int(np.count_nonzero(v_contained[scored_v]))
        self.dist_err.add(np.abs(e_d))
        self.dist_ratio.add(ratio_d)
        self.d_in += int(np.count_nonzero(d_contained))
        self.hw_ratio.add(ratio_hw)
        self.init_s += float(np.sum(dt[init]))
        self.age_max.add(c[p + "age_s"][~init])
        self.duration += float(np.sum(dt))
        self.final_error = _finite(e_d[-1])
        self.last_path = float(c["path_true_m"][-1])

    def record(self, scenario: str, algorithm: str, n: int, mode: Any) -> dict:
        speed = {
            "max_abs_error_kmh": self.speed_err.result(),
            "max_envelope_ratio": self.speed_ratio.result(),
            "time_outside_s": self.time_outside,
            "interval_containment": self.v_in / self.scored_count if self.scored_count
            else None,
        }
        speed["pass"] = passes("speed.max_envelope_ratio", speed["max_envelope_ratio"])

        distance = {
            "max_abs_error_m": self.dist_err.result(),
            "max_envelope_ratio": self.dist_ratio.result(),
            "final_error_m": self.final_error if n else None,
            "pass": False,
        }
        distance["pass"] = passes("distance.max_envelope_ratio",
                                  distance["max_envelope_ratio"])

        interval = {
            "containment": self.d_in / n if n else None,
            "max_halfwidth_ratio": self.hw_ratio.result(),
        }
        interval["pass"] = (passes("interval.containment", interval["containment"])
                            and passes("interval.max_halfwidth_ratio",
                                       interval["max_halfwidth_ratio"]))

        init_s = self.init_s
        max_age = self.age_max.result()
        if max_age is not None and init_s > max_age:
            max_age = init_s
        all_init = n > 0 and self.still_init and mode is not None
        age_section = {"max_age_s": max_age if (n and not all_init) else (init_s or None),
                       "init_s": init_s}
        age_section["pass"] = passes("age.max_age_s", age_section["max_age_s"])

        overall = bool(speed["pass"] and distance["pass"] and interval["pass"]
                       and age_section["pass"])
        return {
            "scenario": scenario,
            "algorithm": algorithm,
            "pass": overall,
            "duration_s": self.duration,
            "distance_m": self.last_path if n else 0.0,
            "speed": speed,
            "distance": distance,
            "interval": interval,
            "age": age_section,
            "clauses": {fid: fig.clause for fid, fig in FIGURES.items()},
        }


def failed_figures(record: dict) -> list[str]:
    """The pass-gating figures of a record that fail, in FIGURES order."""
    return [fid for fid in CRITERIA if not passes(fid, figure_value(record, fid))]


def clause_passes(record: dict, clause: str) -> bool:
    """Whether every pass-gating figure of ``clause`` passes in ``record``."""
    return all(passes(fid, figure_value(record, fid))
               for fid in CRITERIA if FIGURES[fid].clause == clause)


def worst_ratio(record: dict) -> float:
    """The largest envelope or half-width ratio of a record (inf when one is not
    computable): the key that orders runs worst first."""
    worst = -math.inf
    for fid in ("speed.max_envelope_ratio", "distance.max_envelope_ratio",
                "interval.max_halfwidth_ratio"):
        v = figure_value(record, fid)
        worst = max(worst, math.inf if v is None else float(v))
    return worst


# --------------------------------------------------------------------------- campaigns

PERCENTILES = (5, 50, 95, 99)
WORST_COUNT = 5


def _badness(figure: str, value: float | None) -> float:
    if value is None:
        return math.inf
    if figure in LOWER_IS_WORSE:
        return -value
    return abs(value)


def _ordered_unique(items: Iterable[str]) -> list[str]:
    seen: dict[str, None] = {}
    for it in items:
        seen.setdefault(it, None)
    return list(seen)


def summarise(results: list[dict]) -> dict:
    """Campaign statistics per figure and algorithm over score_run records.

    A record may carry a ``run`` key (the campaign's run id); it is repeated in the
    worst-run entries. Returns::

        {"records": N,
         "algorithms": {algo: {"records", "passed", "failed"}},
         "figures": {figure: {algo: {"clause", "unit", "n", "not_computable",
                                     "failed" (pass-gating figures, else None),
                                     "min", "mean", "p5", "p50", "p95", "p99", "max",
                                     "worst": [{"index", "run", "scenario", "value"}]}}},
         "clauses": {clause: {algo: {"records", "passed", "failed"}}}}

    Statistics are over computable values (None where there are none); "worst" lists
    up to five records, not-computable first, then by distance from good (largest
    magnitude, or smallest for containments), ties in input order. Algorithms are in
    order of first appearance. JSON-safe.
    """
    algos = _ordered_unique(r["algorithm"] for r in results)
    by_algo = {a: [(i, r) for i, r in enumerate(results) if r["algorithm"] == a]
               for a in algos}
    out: dict[str, Any] = {"records": len(results), "algorithms": {}, "figures": {},
                           "clauses": {}}
    for a, recs in by_algo.items():
        passed = sum(1 for _, r in recs if r.get("pass") is True)
        out["algorithms"][a] = {"records": len(recs), "passed": passed,
                                "failed": len(recs) - passed}
    for fid, fig in FIGURES.items():
        per_algo = {}
        for a, recs in by_algo.items():
            values = [figure_value(r, fid) for _, r in recs]
            finite = np.array([v for v in values if v is not None and math.isfinite(v)],
                              dtype=float)
            stats: dict[str, Any] = {
                "clause": fig.clause, "unit": fig.unit, "n": len(values),
                "not_computable": len(values) - finite.size,
                "failed": (sum(1 for v in values if not passes(fid, v))
                           if fid in CRITERIA else None),
            }
            if finite.size:
                stats["min"] = float(finite.min())
                stats["mean"] = float(finite.mean())
                for q in PERCENTILES:
                    stats[f"p{q}"] = float(np.percentile(finite, q))
                stats["max"] = float(finite.max())
            else:
                stats["min"] = stats["mean"] = stats["max"] = None
                for q in PERCENTILES:
                    stats[f"p{q}"] = None
            order = sorted(range(len(recs)),
                           key=lambda k: (-_badness(fid, values[k]), k))
            stats["worst"] = [
                {"index": recs[k][0], "run": recs[k][1].get("run"),
                 "scenario": recs[k][1].get("scenario"),
                 "value": None if values[k] is None else float(values[k])}
                for k in order[:WORST_COUNT]
            ]
            per_algo[a] = stats
        out["figures"][fid] = per_algo
    for clause in CLAUSES:
        per_algo = {}
        for a, recs in by_algo.items():
            passed = sum(1 for _, r in recs if clause_passes(r, clause))
            per_algo[a] = {"records": len(recs), "passed": passed,
                           "failed": len(recs) - passed}
        out["clauses"][clause] = per_algo
    return out


# --------------------------------------------------------------------------- expected verdicts


def expectation_problems(file: str, expected: dict | None, algorithms: list[str],
                         key: str = "expected") -> list[InputError]:
    """What is wrong with a scenario's ``expected`` (already checked against the schema:
    scenario.model.EXPECTED): an algorithm that the run does not score, a figure that is
    not a pass-gating figure, figures with a ``pass`` verdict."""
    problems = []
    for algo, exp in (expected or {}).items():
        where = f"{key}.{algo}"
        if algo not in algorithms:
            problems.append(InputError(file, where, "an algorithm the scenario scores "
                                       f"(firmware.algorithms: {', '.join(algorithms)})",
                                       repr(algo)))
        figs = exp.get("figures")
        if figs and exp.get("verdict") != "fail":
            problems.append(InputError(file, f"{where}.figures", "figures only with "
                                       "verdict: fail", f"verdict {exp.get('verdict')!r}"))
        for i, fid in enumerate(figs or []):
            if fid not in CRITERIA:
                problems.append(InputError(file, f"{where}.figures[{i}]", "a pass-gating "
                                           "figure: " + ", ".join(CRITERIA), repr(fid)))
    return problems


def compare_expected(results: list[dict], expected: dict | None) -> dict[str, dict]:
    """Per algorithm of ``results``, the expected verdict against the actual one:
    ``{"declared", "verdict", "figures" (None: any), "reason", "actual",
    "failing_figures", "as_expected"}``. Without a declaration an algorithm is expected to
    pass. With ``figures``, the failing pass-gating figures must be exactly those."""
    out = {}
    for r in results:
        algo = r.get("algorithm")
        exp = (expected or {}).get(algo) or {}
        verdict = exp.get("verdict", "pass")
        failing = failed_figures(r)
        actual = "pass" if r.get("pass") is True else "fail"
        figures = exp.get("figures")
        ok = actual == verdict and (figures is None or actual == "pass"
                                    or sorted(failing) == sorted(figures))
        out[algo] = {"declared": bool(exp), "verdict": verdict,
                     "figures": list(figures) if figures is not None else None,
                     "reason": exp.get("reason"), "actual": actual,
                     "failing_figures": failing, "as_expected": ok}
    return out


def all_as_expected(comparison: dict[str, dict]) -> bool:
    return all(c["as_expected"] for c in comparison.values())


def expectation_text(c: dict) -> str:
    """One line: ``expected FAIL (speed.max_envelope_ratio): reason; as expected``."""
    text = f"expected {c['verdict'].upper()}"
    if c.get("figures"):
        text += f" ({', '.join(c['figures'])})"
    if c.get("reason"):
        text += f": {c['reason']}"
    if c["as_expected"]:
        return text + "; as expected"
    if c["actual"] == c["verdict"]:
        return text + "; DIFFERS: failing figures " + (", ".join(c["failing_figures"]) or "none")
    return text + f"; DIFFERS: {c['actual'].upper()}"
