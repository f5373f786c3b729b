"""Replay of recordings into the real firmware: ``odosil replay RECORDING --mapping FILE``.

A recording (CAN log, odosil/LCM event log, or another logger's format through an
importer plugin) is turned into the bench's own event stream (docs/interfaces.md:
``header_t``; per cycle the ``can_frame_t`` of ``ODOSIL_CAN0`` in time order, one
``git_edges_t`` per tachometer, ``truth_t`` only when a reference is given, ``tick_t``)
and fed to ``odosil-fw-runner`` exactly as a simulated run is. The outputs are those
of ``odosil run`` (inputs.lcmlog, reports.lcmlog, trace.npz, result.json, report.html,
junit.xml, logs/) plus replay.json (what was read, skipped and why). Without a
reference, result.json and report.html are a consistency report instead of scores.

Mapping file (YAML; every key in :data:`MAPPING`, see docs/replay.md):

- which CAN identifiers carry which sensor, decoded with a DBC (``can.sensors``) and
  re-encoded into the bench's IMU frames with their E2E CRC and alive counter; frames
  already in the bench's format pass unchanged (``can.passthrough``);
- scale and axes of the IMU (``imu``); the time base (``time_base``: offset, drift);
- the tachometers (``tachometers.source``): ``edges`` (exact edges, in the export
  frames of :mod:`odosil.export` or an event log's ``ODOSIL_GIT``), ``pulse_counts``
  (recorded pulse counters, :func:`pulse_count_edges`), ``reference_speed``
  (a wheel model turns the reference speed into quadrature edges), or ``none``;
- the reference (``reference``): the recording's speed samples, a CSV file, or none.

Time base: ``t_bench = (t_recorder - offset_s) / (1 + drift_ppm * 1e-6)``, where
``offset_s`` is the recorder time of bench t = 0 (default: the first record's time),
and ``drift_ppm`` how fast the recorder's clock runs against the bench's.

Exit status: 0 the replay ran (and, with a reference, passed); 1 a score failed or the
firmware saw a gap in the recording it could not bridge (a sensor timeout inside a
gap); 2 unusable input (bad mapping, nothing replayable in the recording).
"""

from __future__ import annotations

import hashlib
import json
import math
import mmap
import os
import shutil
import struct
import subprocess
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from odosil import __version__, lcmtypes, paths, scoring
from odosil.errors import (EXIT_BAD_INPUT, EXIT_FAILED, EXIT_PASSED, InputError, InputErrors,
    RunError, defer_stop_signals, describe)
from odosil.limits import (CYCLE_MS, FLANK_ERROR, PULSES_PER_REV, SPEED_MPS, TACHO_COUNT,
    TIMER_START_US, WHEEL_DIAMETER_M, WHEEL_DIAMETER_TOLERANCE)
from odosil.pipeline.outputs import (check_replaceable, commit_dir, jsonable, staging_dir,
    write_json)
from odosil.pipeline.processes import binary_sha256, run_pipeline
from odosil.pipeline.trace import REPORT_FLOAT_FIELDS, REPORT_INT_FIELDS, read_trace, write_npz
from odosil.protocol import (ACCEL_LSB_MPS2, CRC8_J1850_TABLE, GYRO_LSB_RPS, ID_EXPORT_EDGE,
    ID_EXPORT_SYNC, ID_IMU_ACCEL, ID_IMU_GYRO, MODE_NO_MOTION_DATA, SS_IMU_TIMEOUTS,
    e2e_protect)
from odosil.replay import importers
from odosil.replay.export import export_run
from odosil.replay.recordings import (CAN_FORMATS, CanRecord, Problem, Recording, Sample,
    format_of, frame_table)
from odosil.replay.recordings.can_logs import read_can_log
from odosil.replay.recordings.lcm_logs import (StreamEncoder, encode_header_event,
    index_events, read_lcm_log)
from odosil.report import html as report, junit
from odosil.report.html import escape, img_figure, meta_table, page_html, plot_svg, write_html
from odosil.scenario.model import (firmware_params as sc_params, load_scenario,
    plant_input_json, read_yaml)
from odosil.schema import ABSENT, Field, Validator

__all__ = ["AXES", "imu_frame", "CAN_SENSOR", "MAPPING", "Mapping", "load_mapping",
           "firmware_params", "read_recording", "BenchFrames", "Built", "to_bench_ns",
           "to_bench_ns_array", "imu_frames", "MAX_PROBLEMS_SHOWN", "MAX_RECORDER_TIME_S",
           "MAX_SPEED_MPS", "MAX_DAMAGED_RUN", "TimeOrder", "nothing_usable", "build",
           "wheel_edges", "pulse_count_edges", "read_reference_csv", "stream_encoder",
           "write_stream", "run_firmware", "REPLAY_ALGORITHMS", "read_reports",
           "unbridged_gaps", "consistency", "write_consistency_report", "replay",
           "exit_code", "bench_blf_frames_per_s"]

AXES = ("+x", "-x", "+y", "-y", "+z", "-z")


def imu_frame(frame_id: int, counter: int, values: tuple, lsb: float) -> bytes:
    raw = [max(-32768, min(32767, int(round(v / lsb)))) for v in values]
    return e2e_protect(frame_id, counter, bytearray(struct.pack("<BBhhh", 0, 0, *raw)))


# ---- mapping schema -----------------------------------------------------------------
def _f(doc: str, default: Any = ABSENT, **kw: Any) -> Field:
    return Field("float", doc, default, **kw)


CAN_SENSOR = Field("map", "one CAN message carrying an IMU sensor", fields={
    "id": Field("int", "CAN identifier in the recording", minimum=0, maximum=2**29 - 1),
    "sensor": Field("str", "what its three signals are", choices=("accel", "gyro")),
    "signals": Field("list", "signal names (DBC) of the sensor's x, y, z axes",
                     item=Field("str", "signal name"), min_items=3),
})
MAPPING = Field("map", "a replay mapping file", fields={
    "name": Field("str", "name of the replay (result folder, reports)"),
    "recording": Field("map", "the recording", {}, fields={
        "format": Field("str", "log, asc, blf, trc, mf4, lcmlog or an importer plugin "
                        "name (default: from the file extension)", ABSENT),
        "dbc": Field("str", "DBC to decode can.sensors with (path relative to this file)",
                     ABSENT),
    }),
    "time_base": Field("map", "recorder time to bench time", {}, fields={
        "offset_s": _f("recorder time of bench t = 0 (default: the earliest record "
                       "kept by the order check)", minimum=-4e9, maximum=4e9),
        "drift_ppm": _f("recorder clock rate error against the bench (+: runs fast)", 0.0,
                        minimum=-100000.0, maximum=100000.0),
        "max_backstep_s": _f("records earlier than the latest by at most this are "
                             "re-sorted; further back they are skipped", 0.01, minimum=0),
        "max_jump_s": _f("a record later than the latest before it by more than this "
                         "is a forward jump: damaged if the records after it come back "
                         "(skipped), else the replay stops before it (docs/replay.md)",
                         10.0, minimum=0, exclusive_minimum=True, maximum=1e6),
        "max_gap_s": _f("a sensor silent longer than this is a gap", 0.1,
                        minimum=0, exclusive_minimum=True),
        "resolution_s": _f("the recorder's timestamp quantum: recorder times are rounded "
                           "to a multiple of it first (0: taken as recorded)", 0.0,
                           minimum=0),
    }),
    "firmware": Field("map", "firmware parameters of the replay", {}, fields={
        "cycle_ms": _f("firmware cycle", 10.0, **CYCLE_MS.bounds()),
        "timer_start_us": Field("int", "HAL timer value at bench t = 0", 0,
                                **TIMER_START_US.bounds()),
        "wheel_diameter_tolerance": _f("relative wheel diameter uncertainty", 0.01,
                                       **WHEEL_DIAMETER_TOLERANCE.bounds()),
        "imu_present": Field("bool", "the firmware uses the IMU", True),
    }),
    "can": Field("map", "CAN identifiers of the recording", {}, fields={
        "passthrough": Field("list", "identifiers already in the bench's format "
                             "(E2E protected): forwarded unchanged",
                             [ID_IMU_ACCEL, ID_IMU_GYRO],
                             item=Field("int", "identifier", minimum=0), unique=True),
        "sensors": Field("list", "messages decoded with recording.dbc", [], item=CAN_SENSOR),
        "ignore": Field("list", "identifiers known and not used (not reported)", [],
                        item=Field("int", "identifier", minimum=0), unique=True),
    }),
    "imu": Field("map", "IMU scale and axes", {}, fields={
        "accel_scale": _f("factor from the recording's accelerometer unit to m/s²", 1.0),
        "gyro_scale": _f("factor from the recording's gyroscope unit to rad/s", 1.0),
        "axes": Field("list", "bench x (forward), y (left), z (up) as sensor axes, "
                      "e.g. [+x, -y, -z]", ["+x", "+y", "+z"],
                      item=Field("str", "a sensor axis", choices=AXES), min_items=3),
    }),
    "tachometers": Field("map", "where the tachometer edges come from", {}, fields={
        "source": Field("str", "edges (recorded edges), pulse_counts (recorded pulse "
                        "counters, tachometers.counters), reference_speed (wheel model on "
                        "the reference speed) or none", "edges",
                        choices=("edges", "pulse_counts", "reference_speed", "none")),
        "counters": Field("list", "pulse_counts: one counter per tachometer, decoded with "
                          "recording.dbc", [], item=Field("map", "one pulse counter", fields={
                              "id": Field("int", "CAN identifier carrying the counter",
                                          minimum=0, maximum=2**29 - 1),
                              "signal": Field("str", "signal name (DBC) of the counter: "
                                              "pulses of one channel since any origin"),
                              "modulus": Field("int", "the counter wraps at this value",
                                               65536, minimum=2),
                          })),
        "wheels": Field("list", "one entry per tachometer (firmware parameters, and the "
                        "wheel model for reference_speed)", [], item=Field(
                            "map", "one tachometer", fields={
                                "wheel_diameter_m": _f("wheel diameter", 0.92,
                                                       **WHEEL_DIAMETER_M.bounds()),
                                "pulses_per_rev": Field("int", "pulses per revolution per "
                                                        "channel", 200,
                                                        **PULSES_PER_REV.bounds()),
                                "flank_error": _f("bound on an edge's position error, a "
                                                  "fraction of the edge spacing (the pulse "
                                                  "generator's datasheet figure; 0: an "
                                                  "ideal disc)", 0.0,
                                                  **FLANK_ERROR.bounds()),
                            }), unique=False),
        "file": Field("str", "edges: a CAN log of their own holding the edge frames (an "
                      "export's edges.FORMAT; relative to this file), read beside the "
                      "recording", ABSENT),
        "file_offset_s": _f("recorder time of bench t = 0 in tachometers.file (default: "
                            "its earliest frame, an export's t = 0 mark)", ABSENT,
                            minimum=-4e9, maximum=4e9),
        "direction": Field("str", "travel direction of an unsigned reference speed",
                           "a", choices=("a", "b")),
        "zero_below_accuracy": Field("bool", "a speed sample within its stated accuracy "
                                     "of zero is taken as 0 (wheels do not turn)", True),
    }),
    "reference": Field("map", "reference to score against", {}, fields={
        "source": Field("str", "recording (its speed samples), file (CSV t_s,v_mps[,s_m]"
                        "[,path_m]) or none", "none", choices=("recording", "file", "none")),
        "file": Field("str", "CSV file (relative to this file)", ABSENT),
    }),
})


@dataclass
class Mapping:
    file: Path
    data: dict

    @property
    def cycle_ns(self) -> int:
        return int(round(self.data["firmware"]["cycle_ms"] * 1_000_000))

    def rel(self, text: str) -> Path:
        p = Path(text)
        return p if p.is_absolute() else self.file.parent / p


def load_mapping(path: str | Path) -> Mapping:

    path = Path(path)
    raw = read_yaml(path, "replay mapping file")
    if not isinstance(raw, dict):
        raise InputErrors([InputError(path, "", "a mapping of replay keys", describe(raw))])
    v = Validator(str(path))
    data = v.check(MAPPING, raw, "")
    if not v.problems:
        axes = data["imu"]["axes"]
        if len(axes) != 3 or len({a[1] for a in axes}) != 3:
            v.problem("imu.axes", "three different sensor axes", describe(axes))
        n = len(data["tachometers"]["wheels"])
        # the firmware is configured with exactly TACHO_COUNT tachometers (ODO_TACHO_MAX):
        # it refused another count once the replay had started
        if data["tachometers"]["source"] != "none" and n != TACHO_COUNT:
            v.problem("tachometers.wheels", f"{TACHO_COUNT} tachometers (the firmware's "
                      "count: SCMT reads two axles)", describe(data["tachometers"]["wheels"]))
        elif n not in (0, TACHO_COUNT):
            v.problem("tachometers.wheels", f"none or {TACHO_COUNT} tachometers (the "
                      "firmware's count)", describe(data["tachometers"]["wheels"]))
        if data["reference"]["source"] == "file" and "file" not in data["reference"]:
            v.problem("reference.file", "a CSV file (reference.source is file)",
                      "nothing (required key)")
        if data["tachometers"]["source"] == "pulse_counts" and \
                len(data["tachometers"]["counters"]) != n:
            v.problem("tachometers.counters", f"one counter per tachometer ({n})",
                      describe(data["tachometers"]["counters"]))
        if data["tachometers"]["source"] == "pulse_counts" and "dbc" not in data["recording"]:
            v.problem("recording.dbc", "a DBC file to decode tachometers.counters",
                      "nothing (required key)")
        if data["can"]["sensors"] and "dbc" not in data["recording"]:
            v.problem("recording.dbc", "a DBC file to decode can.sensors",
                      "nothing (required key)")
        for key in ("dbc",):
            if key in data["recording"] and not Path(path.parent, data["recording"][key]
                                                     ).is_file():
                v.problem(f"recording.{key}", "an existing file",
                          describe(data["recording"][key]))
        if "file" in data["reference"] and not Path(path.parent, data["reference"]["file"]
                                                    ).is_file():
            v.problem("reference.file", "an existing file", describe(data["reference"]["file"]))
    if v.problems:
        raise InputErrors(v.problems)
    return Mapping(path, data)


def _field_of_wheel() -> Field:
    return MAPPING.fields["tachometers"].fields["wheels"].item


def firmware_params(m: Mapping) -> str:
    """The firmware parameter file of a replay: the mapping's tachometers.wheels (without
    them, tachometers.source none, the firmware's TACHO_COUNT tachometers of the default
    wheel, to which no edge comes)."""
    fw, wheels = m.data["firmware"], m.data["tachometers"]["wheels"]
    if not wheels:   # tachometers.source none: no edges reach the firmware's tachometers
        default = {k: f.default for k, f in _field_of_wheel().fields.items()}
        wheels = [default] * TACHO_COUNT
    lines = [f"# firmware parameters of replay {m.data['name']} (odosil {__version__})",
             f"cycle_us={m.cycle_ns // 1000}", f"tacho_count={len(wheels)}"]
    for i, w in enumerate(wheels):
        lines.append(f"tacho.{i}.wheel_diameter_m={w['wheel_diameter_m']!r}")
        lines.append(f"tacho.{i}.pulses_per_rev={w['pulses_per_rev']}")
        lines.append(f"tacho.{i}.flank_error={w['flank_error']!r}")
    lines.append(f"wheel_diameter_tolerance={fw['wheel_diameter_tolerance']!r}")
    lines.append(f"imu.present={1 if fw['imu_present'] else 0}")
    lines.append(f"port.timer_start_us={fw['timer_start_us']}")
    return "\n".join(lines) + "\n"


# ---- reading ------------------------------------------------------------------------
def read_recording(path: Path, m: Mapping, forced: str | None = None) -> Recording:
    """The recording through its reader; InputErrors if it cannot be read at all."""
    fmt = format_of(str(path), forced or m.data["recording"].get("format"))
    if not path.is_file():
        raise InputErrors([InputError(path, "", "an existing recording", "no such file")])
    if fmt in CAN_FORMATS:
        return read_can_log(path, fmt)
    if fmt == "lcmlog":
        return _read_lcm(path)
    try:
        plugin = importers.load(fmt)
    except KeyError:
        raise InputErrors([InputError(
            m.file, "recording.format", "one of " + ", ".join(
                list(CAN_FORMATS) + ["lcmlog"] + sorted(importers.available())),
            describe(fmt or "(no known file extension)"))])
    rec = plugin.read(path, {})
    rec.format = fmt
    return rec


def _read_lcm(path: Path) -> Recording:
    """LCM event logs, through the reader ``odosil replay REC.lcmlog`` without a mapping
    uses too (:func:`odosil.recordings.lcm_logs.index_events`, byte offsets)."""
    return read_lcm_log(path)


# ---- building the event stream ------------------------------------------------------
class BenchFrames:
    """The frames the firmware gets, in time order, as columns: ``t_ns`` (bench time),
    ``id``, ``extended``, ``dlc``, ``data`` (n, 8). Item i is the tuple
    ``(t_ns, id, extended, dlc, data bytes)``."""

    def __init__(self, t_ns, fid, ext, dlc, data):
        self.t_ns = np.asarray(t_ns, dtype=np.int64)
        self.id = np.asarray(fid, dtype=np.int64)
        self.extended = np.asarray(ext, dtype=bool)
        self.dlc = np.asarray(dlc, dtype=np.int64)
        self.data = np.asarray(data, dtype=np.uint8).reshape(-1, 8)

    def __len__(self) -> int:
        return int(self.t_ns.size)

    def _item(self, i: int) -> tuple:
        return (int(self.t_ns[i]), int(self.id[i]), bool(self.extended[i]), int(self.dlc[i]),
                self.data[i].tobytes())

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self._item(j) for j in range(*i.indices(len(self)))]
        return self._item(i if i >= 0 else i + len(self))

    def __iter__(self):
        return (self._item(i) for i in range(len(self)))


@dataclass
class Built:
    frames: BenchFrames   # sorted by time
    edges: list[list]     # per tachometer: (t_ns, code) sorted
    ticks: int
    reference: dict | None
    gaps: list[dict]
    summary: dict


def to_bench_ns(t_s: float, offset_s: float, drift_ppm: float,
                resolution_s: float = 0.0) -> int:
    """Bench ns of recorder time ``t_s``. With ``resolution_s``, the recorder time and
    bench t = 0 are counted in whole quanta first (exact integers in float64 up to
    2**53 quanta), so a time on a large epoch (a real date, ~1.8e9 s, where a float64
    second is good to ±119 ns) keeps its quantum exactly."""
    if resolution_s > 0:
        steps = round(t_s / resolution_s) - round(offset_s / resolution_s)
        return int(round(steps * resolution_s / (1.0 + drift_ppm * 1e-6) * 1e9))
    return int(round((t_s - offset_s) / (1.0 + drift_ppm * 1e-6) * 1e9))


def to_bench_ns_array(t_s: np.ndarray, offset_s: float, drift_ppm: float,
                      resolution_s: float = 0.0) -> np.ndarray:
    """:func:`to_bench_ns` element-wise (the same IEEE operations, round half to even)."""
    t_s = np.asarray(t_s, dtype=np.float64)
    if resolution_s > 0:
        steps = np.rint(t_s / resolution_s) - np.rint(offset_s / resolution_s)
        return np.rint(steps * resolution_s / (1.0 + drift_ppm * 1e-6) * 1e9).astype(np.int64)
    return np.rint((t_s - offset_s) / (1.0 + drift_ppm * 1e-6) * 1e9).astype(np.int64)


_CRC8_DIV = np.array(CRC8_J1850_TABLE, dtype=np.uint8)  # protocol.crc8_j1850, vectorised


def imu_frames(frame_id: int, values: np.ndarray, lsb: float, first_counter: int = 0
               ) -> np.ndarray:
    """:func:`imu_frame` for n samples at once: (n, 8) E2E-protected payloads, alive
    counters first_counter, +1, ... (mod 16)."""
    raw = np.clip(np.rint(values / lsb), -32768, 32767).astype("<i2")
    data = np.zeros((values.shape[0], 8), dtype=np.uint8)
    data[:, 2:8] = raw.view(np.uint8).reshape(-1, 6)
    data[:, 1] = (first_counter + np.arange(values.shape[0])) & 0x0F
    crc = np.full(values.shape[0], 0xFF, dtype=np.uint8)
    for col in [np.full(values.shape[0], frame_id & 0xFF, dtype=np.uint8),
                np.full(values.shape[0], (frame_id >> 8) & 0xFF, dtype=np.uint8)] + \
            [data[:, j] for j in range(1, 8)]:
        crc = _CRC8_DIV[crc ^ col]
    data[:, 0] = crc ^ 0xFF
    return data


MAX_PROBLEMS_SHOWN = 20
# Recorder times beyond this are damage: with any offset and drift the bench time stays
# inside int64 nanoseconds (2**63 ns = 9.2e9 s); 4e9 s is the year 2096 as a Unix time.
MAX_RECORDER_TIME_S = 4e9
# A speed sample beyond this is damage (twice the firmware's ODO_CFG_V_MAX_MPS, 125 m/s,
# odosil.limits.SPEED_MPS): the wheel model of tachometers.source reference_speed turns
# speed into edges.
MAX_SPEED_MPS = 2.0 * SPEED_MPS.hi
# A run of at most this many records ahead of the timeline, followed by one back on it,
# is taken as damaged times (time_base.max_jump_s, docs/replay.md).
MAX_DAMAGED_RUN = 16


class TimeOrder:
    """The order check of one sequence of record times (bench ns, file order).

    ``keep`` says which records are replayed; ``problems`` is (index, Problem) in file
    order. Rules (docs/replay.md, "Time order and forward jumps"), with B =
    ``max_backstep_s`` and J = ``max_jump_s``:

    - a record at most B earlier than the latest kept is re-sorted; further back it is
      skipped (``backwards``);
    - a run of at most MAX_DAMAGED_RUN records more than B ahead of the latest kept,
      followed by a record back on the timeline (not earlier than latest - B, and more
      than B before the run), has damaged times: skipped (``jump``), whatever its size;
    - any other record more than J after the latest kept is a forward jump the mapping
      does not allow: the replay stops before it, and it and every record after it are
      skipped (one ``jump`` problem at its place, with the count);
    - the timeline starts at the first of three records in a row no more than J apart
      (within the first MAX_DAMAGED_RUN); records before it are skipped (``jump``).

    Vectorised when no record goes back by more than B or ahead by more than J; else
    one pass in Python (each record visited once, a look-ahead of at most
    MAX_DAMAGED_RUN records where a step exceeds B)."""

    def __init__(self, t: np.ndarray, back_ns: int, jump_ns: int, jump_s: float,
                 where, what):
        t = np.asarray(t, dtype=np.int64)
        n = int(t.size)
        self.keep = np.ones(n, dtype=bool)
        self.problems: list[tuple[int, Problem]] = []
        if n == 0:
            return
        prev = np.maximum.accumulate(np.concatenate((t[:1], t)))[:-1]
        step = t - prev
        if np.all(step >= -back_ns) and np.all(step <= jump_ns):
            for j in np.flatnonzero(step < 0).tolist():
                self.problems.append((j, Problem("backwards", where(j), f"{what(j)} "
                                                 f"{-int(step[j]) / 1e3:.0f} µs earlier "
                                                 "than the record before: re-sorted", 0)))
            return
        self.keep[:] = False
        tl = t.tolist()
        start = 0
        for a in range(min(n, MAX_DAMAGED_RUN)):
            if a + 2 >= n or (abs(tl[a + 1] - tl[a]) <= jump_ns and
                              abs(tl[a + 2] - tl[a + 1]) <= jump_ns):
                start = a
                break
        for j in range(start):
            self.problems.append((j, Problem("jump", where(j), f"{what(j)} at "
                                             f"{tl[j] / 1e9:.6f} s, more than "
                                             f"time_base.max_jump_s ({jump_s:g} s) from the "
                                             "records after it: its time is damaged; "
                                             "skipped", 1)))
        latest = tl[start]
        self.keep[start] = True
        j = start + 1
        while j < n:
            tn = tl[j]
            if tn < latest - back_ns:
                self.problems.append((j, Problem("backwards", where(j), f"{what(j)} at "
                                                 f"{tn / 1e9:.6f} s, {(latest - tn) / 1e9:.6f}"
                                                 " s before an earlier record: skipped", 1)))
                j += 1
                continue
            if tn > latest + back_ns:
                w = t[j + 1:j + 1 + MAX_DAMAGED_RUN]
                back_on = np.flatnonzero((w >= latest - back_ns) & (w < tn - back_ns))
                if back_on.size:                  # a run of damaged times
                    k = j + 1 + int(back_on[0])
                    for r in range(j, k):
                        self.problems.append((r, Problem(
                            "jump", where(r), f"{what(r)} at {tl[r] / 1e9:.6f} s, "
                            f"{(tl[r] - latest) / 1e9:.6f} s after the record before it, "
                            f"while the record after it is back at {tl[k] / 1e9:.6f} s: "
                            "its time is damaged; skipped", 1)))
                    j = k
                    continue
                if tn > latest + jump_ns:         # the recording goes on far later
                    self.problems.append((j, Problem(
                        "jump", where(j), f"{what(j)} at {tn / 1e9:.6f} s, "
                        f"{(tn - latest) / 1e9:.6f} s after the record before it, more than "
                        f"time_base.max_jump_s ({jump_s:g} s): the replay stops before it; "
                        f"the {n - j} records from here on are skipped (replay them apart "
                        "with their own time_base.offset_s, or raise time_base.max_jump_s)",
                        n - j)))
                    break
            elif tn < latest:
                self.problems.append((j, Problem("backwards", where(j), f"{what(j)} "
                                                 f"{(latest - tn) / 1e3:.0f} µs earlier than "
                                                 "the record before: re-sorted", 0)))
            latest = max(latest, tn)
            self.keep[j] = True
            j += 1


def nothing_usable(rec: Recording, why: str = "") -> None:
    """InputErrors: no usable record is left; each problem (the first
    MAX_PROBLEMS_SHOWN) at its place, then the verdict."""
    shown = [InputError(rec.file, p.where, "a usable record", f"{p.kind}: {p.detail}")
             for p in rec.problems[:MAX_PROBLEMS_SHOWN]]
    more = len(rec.problems) - len(shown)
    raise InputErrors(shown + [InputError(
        rec.file, "", "at least one usable record" + why,
        ("none" + (f" (the first {len(shown)} of {len(rec.problems)} problems "
                   "above)" if more else " (the problems above)"))
        if rec.problems else "none (no record in it)")])


def build(rec: Recording, m: Mapping, reference_csv: Path | None = None,
          edge_rec: Recording | None = None) -> Built:
    """Bench frames and edges from a recording (and the edge frames of ``edge_rec``, the
    mapping's ``tachometers.file``); problems appended to ``rec.problems``.

    Column-wise (numpy) over the frames; the order check (records further back than
    ``max_backstep_s`` are skipped, nearer ones re-sorted) runs as a loop only when a
    record goes further back than that. The steps, in the order their problems are
    reported, are the methods of :class:`_FieldBuild`."""
    b = _FieldBuild(rec, m)
    b.check_recorder_times()
    b.read_mapping()
    b.classify_frames()
    b.check_order()
    b.export_edges(edge_rec)
    b.decode_frames()
    b.take_samples()
    b.recorded_edges()
    frames = b.bench_frames()
    ticks, gaps = b.ticks_and_gaps(frames)
    edges = b.tachometer_edges(ticks)
    reference = b.reference(ticks, reference_csv)
    summary = {"offset_s": b.offset, "drift_ppm": b.drift, "cycles": ticks, **b.counts,
               "frames_to_firmware": len(frames), "speed_samples": len(b.speed)}
    return Built(frames, edges, ticks, reference, gaps, summary)


class _FieldBuild:
    """The state of one :func:`build`, step by step (each method one step; its problems
    appended to the recording's in the order of the steps)."""

    def __init__(self, rec: Recording, m: Mapping) -> None:
        self.rec = rec
        self.m = m
        self.d = m.data
        self.tb = self.d["time_base"]
        self.cycle = m.cycle_ns
        self.ft = frame_table(rec.frames)
        if not (len(self.ft) or rec.samples or rec.edges):
            nothing_usable(rec)

    def check_recorder_times(self) -> None:
        """Recorder times the bench can represent (int64 ns after any time base): beyond
        them a time is damage (1e308 once read as "backwards at -9223372036.85 s")."""
        rec, ft = self.rec, self.ft
        frame_ok = np.abs(ft.t_s) <= MAX_RECORDER_TIME_S             # NaN: False
        for i in np.flatnonzero(~frame_ok)[:MAX_PROBLEMS_SHOWN].tolist():
            rec.problems.append(Problem("corrupted", ft.where(i), f"frame time "
                                        f"{float(ft.t_s[i])!r} s is beyond "
                                        f"±{MAX_RECORDER_TIME_S:.0e} s: skipped", 1))
        if np.count_nonzero(~frame_ok) > MAX_PROBLEMS_SHOWN:
            rec.problems.append(Problem("corrupted", ft.where(int(np.flatnonzero(~frame_ok)[
                MAX_PROBLEMS_SHOWN])), f"{np.count_nonzero(~frame_ok) - MAX_PROBLEMS_SHOWN} "
                "more frames with such times from here on: skipped", 0))

        def time_ok(x: Sample) -> bool:
            good = math.isfinite(x.t_s) and abs(x.t_s) <= MAX_RECORDER_TIME_S
            if not good:
                rec.problems.append(Problem("corrupted", x.where, f"{x.kind} time {x.t_s!r} "
                                            f"s is beyond ±{MAX_RECORDER_TIME_S:.0e} s: "
                                            "skipped", 1))
            return good
        self.frame_ok = frame_ok
        self.samples = [x for x in rec.samples if time_ok(x)]
        self.rec_edges = [x for x in rec.edges if time_ok(x)]

    def read_mapping(self) -> None:
        """The time base, the provisional offset, the sensors, the DBC and the IMU axes."""
        d, tb, ft = self.d, self.tb, self.ft
        self.drift = tb["drift_ppm"]
        self.res = tb["resolution_s"]
        self.back_ns = int(round(tb["max_backstep_s"] * 1e9))
        self.jump_ns = int(round(tb["max_jump_s"] * 1e9))
        # the order check runs on a provisional time base; without offset_s the bench's
        # t = 0 is then the earliest record the check kept
        first = [float(ft.t_s[self.frame_ok][0])] if np.any(self.frame_ok) else []
        first += [x.t_s for x in self.samples[:1]] + [x.t_s for x in self.rec_edges[:1]]
        self.offset = tb["offset_s"] if "offset_s" in tb else (first[0] if first else 0.0)
        self.sensors = {s["id"]: s for s in d["can"]["sensors"]}
        self.source = d["tachometers"]["source"]
        self.dbc = None
        if self.sensors or self.source == "pulse_counts":
            import cantools
            self.dbc = cantools.database.load_file(str(self.m.rel(d["recording"]["dbc"])),
                                                   strict=False)
        self.axes = [(("xyz".index(a[1])), -1.0 if a[0] == "-" else 1.0)
                     for a in d["imu"]["axes"]]
        self.n_tacho = 0 if self.source == "none" else len(d["tachometers"]["wheels"])
        self.counts = {"frames_read": len(ft), "samples_read": len(self.rec.samples),
                       "passthrough": 0, "decoded": 0, "edges": 0}

    def classify_frames(self) -> None:
        """Bench times of the frames, and which are export markers, edge frames,
        passthrough, pulse counters, sensors, or none of those (``rest``)."""
        d, ft, frame_ok = self.d, self.ft, self.frame_ok
        self.t_rec = np.where(frame_ok, ft.t_s, self.offset)
        self.t_ns = to_bench_ns_array(self.t_rec, self.offset, self.drift, self.res)
        std = ~ft.extended & frame_ok
        self.is_sync = std & (ft.id == ID_EXPORT_SYNC)
        self.is_edge = std & (ft.id == ID_EXPORT_EDGE)
        self.is_pass = std & np.isin(ft.id, list(d["can"]["passthrough"])) & \
            ~self.is_sync & ~self.is_edge
        rest = ~(self.is_sync | self.is_edge | self.is_pass) & frame_ok
        self.counters = {c["id"]: (i, c) for i, c in enumerate(d["tachometers"]["counters"])} \
            if self.source == "pulse_counts" else {}
        self.is_count = rest & np.isin(ft.id, list(self.counters))
        rest &= ~self.is_count
        self.is_sens = rest & np.isin(ft.id, list(self.sensors))
        rest &= ~self.is_sens & ~np.isin(ft.id, list(d["can"]["ignore"]))
        self.rest = rest

    def check_order(self) -> None:
        """Order check over the export, edge, passthrough and sensor frames, then the
        samples (TimeOrder: re-sorted, skipped backwards, damaged times, forward jumps);
        the recorded edges apart; then the time base's offset from the records kept."""
        ft, tb, samples = self.ft, self.tb, self.samples
        checked = np.flatnonzero(self.is_sync | self.is_edge | self.is_pass | self.is_sens |
                                 self.is_count)
        tc = self.t_ns[checked]
        self.ordered: list[tuple[int, Problem]] = []   # (frame index, problem), frame order

        def what(i: int) -> str:
            return "edge frame" if self.is_edge[i] else f"frame 0x{int(ft.id[i]):X}"

        ts = to_bench_ns_array([x.t_s for x in samples], self.offset, self.drift, self.res)
        seq = TimeOrder(np.concatenate((tc, ts)), self.back_ns, self.jump_ns, tb["max_jump_s"],
                        lambda j: ft.where(int(checked[j])) if j < tc.size else
                        samples[j - tc.size].where,
                        lambda j: what(int(checked[j])) if j < tc.size else
                        f"{samples[j - tc.size].kind} sample")
        keep, keep_samples = seq.keep[:tc.size], seq.keep[tc.size:]
        self.ordered.extend((int(checked[j]), p) for j, p in seq.problems if j < tc.size)
        self.sample_problems = [p for j, p in seq.problems if j >= tc.size]
        et_all = np.asarray([int(x.values[2]) for x in self.rec_edges], dtype=np.int64)
        self.eseq = TimeOrder(et_all, self.back_ns, self.jump_ns, tb["max_jump_s"],
                              lambda j: self.rec_edges[j].where, lambda j: "tachometer edge")
        self.rec_edges = [x for x, k in zip(self.rec_edges, self.eseq.keep) if k]
        if "offset_s" not in tb:                  # t = 0 at the earliest record kept
            kept_t = np.concatenate((self.t_rec[checked[keep]], np.asarray(
                [x.t_s for x, k in zip(samples, keep_samples) if k], dtype=np.float64)))
            base = float(kept_t.min()) if kept_t.size else \
                (min(x.t_s for x in self.rec_edges) if self.rec_edges else self.offset)
            if base != self.offset:
                self.offset = base
                self.t_ns = to_bench_ns_array(self.t_rec, self.offset, self.drift, self.res)
                ts = to_bench_ns_array([x.t_s for x in samples], self.offset, self.drift,
                                       self.res)
        self.checked, self.keep, self.keep_samples, self.ts = checked, keep, keep_samples, ts
        self.marks = self.t_ns[checked[keep & self.is_sync[checked]]].tolist()  # markers kept
        self.accepted = np.zeros(len(ft), dtype=bool)
        self.accepted[checked[keep]] = True

    def export_edges(self, edge_rec: Recording | None) -> None:
        """Tachometer edges from the export's edge frames (and those of ``edge_rec``)."""
        ft, n_tacho = self.ft, self.n_tacho
        self.edge_arrays = [(np.zeros(0, np.int64), np.zeros(0, np.int64))
                            for _ in range(n_tacho)]
        if self.source != "edges":
            return
        sel = np.flatnonzero(self.is_edge & self.accepted)
        et = np.zeros(sel.size, dtype=np.int64)
        for k in range(6):
            et |= ft.data[sel, 2 + k].astype(np.int64) << (8 * k)
        # the edge's time (payload, bench ns) and the frame's own time agree in an export
        # (docs/replay.md): one that does not is damaged, never a far edge to step to
        off = np.abs(et - self.t_ns[sel]) > self.back_ns
        for i in sel[off][:MAX_PROBLEMS_SHOWN].tolist():
            self.ordered.append((i, Problem("corrupted", ft.where(i), "edge frame: its edge "
                                            "time and its frame time differ by more than "
                                            "time_base.max_backstep_s: skipped", 1)))
        if np.count_nonzero(off) > MAX_PROBLEMS_SHOWN:
            i = int(sel[off][MAX_PROBLEMS_SHOWN])
            more = int(np.count_nonzero(off)) - MAX_PROBLEMS_SHOWN
            self.ordered.append((i, Problem("corrupted", ft.where(i), f"{more} more such "
                                            "edge frames from here on: skipped", 0)))
        sel, et = sel[~off], et[~off]
        tacho = ft.data[sel, 0].astype(np.int64)
        code = ft.data[sel, 1].astype(np.int64)
        self.edge_arrays = [(et[tacho == i], code[tacho == i]) for i in range(n_tacho)]
        if edge_rec is not None:
            more_edges, more_marks = _edges_of_file(edge_rec, self.d["tachometers"],
                                                    self.drift, self.res, self.back_ns,
                                                    n_tacho, self.rec.problems)
            self.edge_arrays = [(np.concatenate((a[0], b[0])), np.concatenate((a[1], b[1])))
                                for a, b in zip(self.edge_arrays, more_edges)]
            self.marks += more_marks

    def decode_frames(self) -> None:
        """IMU samples from the DBC-decoded frames, edges from the pulse counters; then
        the frames' problems in frame order and the identifiers not in the mapping."""
        ft, rec, t_ns = self.ft, self.rec, self.t_ns
        self.phys_t: list[int] = []
        self.phys_kind: list[str] = []
        self.phys_v: list[tuple] = []
        for i in np.flatnonzero(self.is_sens & self.accepted).tolist():
            fid = int(ft.id[i])
            s = self.sensors[fid]
            try:
                sig = self.dbc.decode_message(fid, ft[i].data, decode_choices=False)
                vals = tuple(float(sig[name]) for name in s["signals"][:3])
            except Exception as exc:  # cantools raises several kinds
                self.ordered.append((i, Problem("corrupted", ft.where(i), f"frame 0x{fid:X} "
                                                f"not decodable with the DBC: {exc}", 1)))
                continue
            self.phys_t.append(int(t_ns[i]))
            self.phys_kind.append(s["sensor"])
            self.phys_v.append(vals)
        counts_seen: list[list] = [[] for _ in range(self.n_tacho)]   # (t_ns, count)/tacho
        for i in np.flatnonzero(self.is_count & self.accepted).tolist():
            fid = int(ft.id[i])
            tacho, c = self.counters[fid]
            try:
                value = self.dbc.decode_message(fid, ft[i].data,
                                                decode_choices=False)[c["signal"]]
                counts_seen[tacho].append((int(t_ns[i]), int(round(float(value)))))
            except Exception as exc:  # cantools raises several kinds
                self.ordered.append((i, Problem("corrupted", ft.where(i), f"frame 0x{fid:X}: "
                                                "pulse counter not decodable with the DBC: "
                                                f"{exc}", 1)))
        if self.source == "pulse_counts":
            self.edge_arrays = []
            for tacho, seen in enumerate(counts_seen):
                e = pulse_count_edges(sorted(seen, key=lambda x: x[0]),
                                      self.d["tachometers"]["counters"][tacho]["modulus"])
                self.edge_arrays.append((np.asarray([x[0] for x in e], dtype=np.int64),
                                         np.asarray([x[1] for x in e], dtype=np.int64)))
        self.ordered.sort(key=lambda x: x[0])
        rec.problems.extend(p for _, p in self.ordered)
        unknown = np.flatnonzero(self.rest)
        if unknown.size:
            ids, first, cnt = np.unique(ft.id[unknown], return_index=True, return_counts=True)
            for fid, f0, count in zip(ids.tolist(), first.tolist(), cnt.tolist()):
                rec.problems.append(Problem("unknown_id", ft.where(int(unknown[f0])),
                                            f"identifier 0x{fid:X} is not in the mapping: "
                                            f"{count} frames skipped (first here)", count))

    def take_samples(self) -> None:
        """The importer's samples kept by the order check: speeds, and IMU samples."""
        rec = self.rec
        self.speed: list = []      # (t_ns, v, accuracy, where)
        rec.problems.extend(self.sample_problems)
        for j, sm in enumerate(self.samples):
            if not self.keep_samples[j]:
                continue
            tn = int(self.ts[j])
            if sm.kind == "speed":
                v = float(sm.values[0])
                if not (math.isfinite(v) and abs(v) <= MAX_SPEED_MPS):
                    # the wheel model would make |v|·t/(quarter pulse) edges of it
                    rec.problems.append(Problem("corrupted", sm.where, f"speed sample {v!r} "
                                                f"m/s: beyond ±{MAX_SPEED_MPS:g} m/s, "
                                                "skipped", 1))
                    continue
                self.speed.append((tn, v, sm.accuracy, sm.where))
            elif sm.kind in ("accel", "gyro"):
                self.phys_t.append(tn)
                self.phys_kind.append(sm.kind)
                self.phys_v.append(sm.values)

    def recorded_edges(self) -> None:
        """The recorded edges (an event log's ODOSIL_GIT) lie on the frames' and samples'
        timeline: not more than max_jump_s after its end (a damaged edge time is not a
        cycle count); with time_base.offset_s the recording must begin near bench t = 0.
        The edges kept join the export's, each tachometer's sorted by time."""
        rec, tb, keep, keep_samples = self.rec, self.tb, self.keep, self.keep_samples
        t_ns, ts, checked, jump_ns = self.t_ns, self.ts, self.checked, self.jump_ns
        rec.problems.extend(p for _, p in self.eseq.problems)
        spine = [int(t_ns[checked[keep]].max())] if np.any(keep) else []
        spine += [int(ts[keep_samples].max())] if np.any(keep_samples) else []
        if spine and self.rec_edges:
            late = [x for x in self.rec_edges if x.values[2] > max(spine) + jump_ns]
            if late:
                rec.problems.append(Problem("jump", late[0].where, f"{len(late)} tachometer "
                                            "edges more than time_base.max_jump_s after the "
                                            "last frame or sample: skipped (first here)",
                                            len(late)))
                self.rec_edges = [x for x in self.rec_edges
                                  if x.values[2] <= max(spine) + jump_ns]
        if "offset_s" in tb:            # the recording must begin near bench t = 0
            starts = [(int(t_ns[checked[keep]].min()), self.ft.where(int(checked[keep][0])))
                      if np.any(keep) else None,
                      (int(ts[keep_samples].min()),
                       self.samples[int(np.argmax(keep_samples))].where)
                      if np.any(keep_samples) else None]
            starts = [x for x in starts if x is not None]
            if starts and min(starts)[0] > jump_ns:
                t0, where0 = min(starts)
                raise InputErrors([InputError(
                    rec.file, where0, f"a first record within time_base.max_jump_s "
                    f"({tb['max_jump_s']:g} s) of bench t = 0 (time_base.offset_s = "
                    f"{tb['offset_s']!r} in {self.m.file})",
                    f"one at bench t = {t0 / 1e9:.6f} s")])
        if self.source == "edges" and self.rec_edges:
            extra = [[] for _ in range(self.n_tacho)]
            for s in self.rec_edges:
                tacho, code, et = s.values
                if tacho < self.n_tacho:
                    extra[tacho].append((int(et), int(code)))
            self.edge_arrays = [
                (np.concatenate((e[0], np.asarray([x[0] for x in x_], np.int64))),
                 np.concatenate((e[1], np.asarray([x[1] for x in x_], np.int64))))
                for e, x_ in zip(self.edge_arrays, extra)]
        for i, (et, code) in enumerate(self.edge_arrays):
            o = np.argsort(et, kind="stable")
            self.edge_arrays[i] = (et[o], code[o])

    def bench_frames(self) -> BenchFrames:
        """The physical samples in time order encoded as the bench's IMU frames, merged
        with the passthrough frames; the speed samples sorted by time."""
        ft, imu = self.ft, self.d["imu"]
        pt = np.asarray(self.phys_t, dtype=np.int64)
        order = np.argsort(pt, kind="stable")
        pk = np.asarray(self.phys_kind, dtype=object)[order] if pt.size else np.zeros(0, object)
        pv = np.asarray(self.phys_v, dtype=np.float64).reshape(-1, 3)[order]
        pt = pt[order]
        sensor_v = np.zeros_like(pv)
        scale = np.where(pk == "accel", imu["accel_scale"], imu["gyro_scale"]
                         ).astype(np.float64)
        for out_axis, (i, sign) in enumerate(self.axes):
            sensor_v[:, out_axis] = sign * pv[:, i] * scale
        dec_id = np.where(pk == "accel", ID_IMU_ACCEL, ID_IMU_GYRO).astype(np.int64)
        dec_data = np.zeros((pt.size, 8), dtype=np.uint8)
        for fid, lsb in ((ID_IMU_ACCEL, ACCEL_LSB_MPS2), (ID_IMU_GYRO, GYRO_LSB_RPS)):
            sel = dec_id == fid
            dec_data[sel] = imu_frames(fid, sensor_v[sel], lsb)
        self.counts["decoded"] = int(pt.size)

        ps = np.flatnonzero(self.is_pass & self.accepted)
        f_t = np.concatenate((self.t_ns[ps], pt))
        f_id = np.concatenate((ft.id[ps], dec_id))
        f_dlc = np.concatenate((ft.dlc[ps], np.full(pt.size, 8, dtype=np.int64)))
        f_data = np.concatenate((ft.data[ps], dec_data))
        # Stable sort: frames recorded in order keep it; re-sorted ones were reported above.
        if f_t.size > 1 and np.any(f_t[1:] < f_t[:-1]):
            o = np.argsort(f_t, kind="stable")
            f_t, f_id, f_dlc, f_data = f_t[o], f_id[o], f_dlc[o], f_data[o]
        self.counts["passthrough"] = int(ps.size)
        self.speed.sort(key=lambda x: x[0])
        return BenchFrames(f_t, f_id, np.zeros(f_t.size, dtype=bool), f_dlc, f_data)

    def ticks_and_gaps(self, frames: BenchFrames) -> tuple[int, list[dict]]:
        """The firmware cycles the replay runs (to its last record) and the sensors'
        silent gaps, reported."""
        f_t = frames.t_ns
        t_end = max(([int(f_t[-1])] if f_t.size else []) +
                    [int(e[0][-1]) for e in self.edge_arrays if e[0].size] +
                    [s[0] for s in self.speed[-1:]] + self.marks + [0])
        ticks = max(1, -(-t_end // self.cycle))
        gaps = _find_gaps(frames, self.speed, self.tb["max_gap_s"], ticks * self.cycle)
        for g in gaps:
            self.rec.problems.append(Problem("gap", g["where"], f"{g['sensor']} silent from "
                                             f"{g['from_s']:.6f} s to {g['to_s']:.6f} s "
                                             "(bench time)"))
        return ticks, gaps

    def tachometer_edges(self, ticks: int) -> list[list]:
        """Each tachometer's (t_ns, code) edges: from the reference speed's wheel model,
        or the edges gathered above."""
        tachos = self.d["tachometers"]
        if self.source == "reference_speed":
            if not self.speed:
                nothing_usable(self.rec, f" with speed samples ({self.m.file}: "
                               "tachometers.source is reference_speed)")
            edges = [wheel_edges(self.speed, w["wheel_diameter_m"], w["pulses_per_rev"],
                                 tachos["direction"], tachos["zero_below_accuracy"],
                                 ticks * self.cycle)
                     for w in tachos["wheels"]]
        else:
            edges = [list(zip(et.tolist(), code.tolist())) for et, code in self.edge_arrays]
        self.counts["edges"] = sum(len(e) for e in edges)
        return edges

    def reference(self, ticks: int, reference_csv: Path | None) -> dict | None:
        """The reference speed at each cycle: the recording's, a file's, or none."""
        src = self.d["reference"]["source"]
        tick_t = np.arange(1, ticks + 1, dtype=np.int64) * self.cycle
        if src == "recording":
            if not self.speed:
                nothing_usable(self.rec, f" with speed samples ({self.m.file}: "
                               "reference.source is recording)")
            return _reference_from_speed(self.speed, self.d["tachometers"]["direction"],
                                         tick_t)
        if src == "file" or reference_csv is not None:
            return read_reference_csv(reference_csv or self.m.rel(self.d["reference"]["file"]),
                                      tick_t)
        return None


def _edges_of_file(er: Recording, tachos: dict, drift: float, res: float, back_ns: int,
                   n_tacho: int, problems: list[Problem]) -> tuple[list, list[int]]:
    """The edges of the edge frames in a file of their own (``tachometers.file``) and its
    t = 0 / last-tick marks in bench ns: bench t = 0 is ``tachometers.file_offset_s`` or
    the file's earliest frame. An edge whose payload time and frame time differ by more
    than max_backstep_s is damaged (skipped, named with the file); the edges are taken
    from their payload times, in any order (they are sorted afterwards)."""
    ft = frame_table(er.frames)
    name = Path(er.file).name
    problems.extend(Problem(p.kind, f"{name}: {p.where}", p.detail, p.skipped)
                    for p in er.problems)
    empty = [(np.zeros(0, np.int64), np.zeros(0, np.int64)) for _ in range(n_tacho)]
    ok = np.isfinite(ft.t_s) & (np.abs(ft.t_s) <= MAX_RECORDER_TIME_S)
    if not np.any(ok):
        return empty, []
    offset = tachos["file_offset_s"] if "file_offset_s" in tachos else \
        float(ft.t_s[ok].min())
    t_ns = to_bench_ns_array(np.where(ok, ft.t_s, offset), offset, drift, res)
    std = ~ft.extended & ok
    marks = t_ns[std & (ft.id == ID_EXPORT_SYNC)].tolist()
    sel = np.flatnonzero(std & (ft.id == ID_EXPORT_EDGE))
    et = np.zeros(sel.size, dtype=np.int64)
    for k in range(6):
        et |= ft.data[sel, 2 + k].astype(np.int64) << (8 * k)
    off = np.abs(et - t_ns[sel]) > back_ns
    for i in sel[off][:MAX_PROBLEMS_SHOWN].tolist():
        problems.append(Problem("corrupted", f"{name}: {ft.where(i)}", "edge frame: its "
                                "edge time and its frame time differ by more than "
                                "time_base.max_backstep_s: skipped", 1))
    sel, et = sel[~off], et[~off]
    tacho = ft.data[sel, 0].astype(np.int64)
    code = ft.data[sel, 1].astype(np.int64)
    return [(et[tacho == i], code[tacho == i]) for i in range(n_tacho)], marks


def _find_gaps(frames: BenchFrames, speed: list, max_gap_s: float, t_end_ns: int
               ) -> list[dict]:
    """Sensor streams silent for longer than max_gap_s (between their first and last)."""
    gap_ns = int(round(max_gap_s * 1e9))
    out = []
    for fid in np.unique(frames.id).tolist():
        t = frames.t_ns[frames.id == fid]
        if t.size < 2:
            continue
        for i in np.nonzero(np.diff(t) > gap_ns)[0]:
            out.append({"sensor": f"CAN 0x{fid:X}", "from_s": t[i] / 1e9,
                        "to_s": t[i + 1] / 1e9, "where": f"bench t {t[i + 1] / 1e9:.6f} s"})
    return out


def wheel_edges(speed: list, diameter_m: float, ppr: int, direction: str,
                zero_below_accuracy: bool, t_end_ns: int) -> list:
    """Quadrature edges of a wheel rolling at the reference speed (docs/interfaces.md).

    Speed is linear between samples and held before the first and after the last; a
    sample with |v| within its stated accuracy counts as 0 when ``zero_below_accuracy``.
    The wheel starts with both channels low, half a quarter pulse before the first edge;
    edges every quarter pulse ``pi·D / (4·ppr)`` of distance: towards A the order is A↑
    B↑ A↓ B↓ (codes 2, 3, 0, 1), towards B it is B↑ A↑ B↓ A↓ (3, 2, 1, 0).
    """
    t = [0] + [s[0] for s in speed] + [t_end_ns]
    v = []
    for s in speed:
        val = abs(s[1])
        if zero_below_accuracy and s[2] is not None and val <= s[2]:
            val = 0.0
        v.append(val)
    v = [v[0]] + v + [v[-1]]
    tt = np.asarray(t, dtype=np.float64) / 1e9
    vv = np.asarray(v, dtype=np.float64)
    q = math.pi * diameter_m / (4 * ppr)
    seq = (2, 3, 0, 1) if direction == "a" else (3, 2, 1, 0)
    out = []
    s0 = 0.0
    k = 0  # next edge index; edge k at distance (k + 0.5) q
    for i in range(len(tt) - 1):
        t0, t1 = tt[i], tt[i + 1]
        if t1 <= t0:
            continue
        v0, v1 = vv[i], vv[i + 1]
        a = (v1 - v0) / (t1 - t0)
        s1 = s0 + 0.5 * (v0 + v1) * (t1 - t0)
        while (k + 0.5) * q <= s1:
            target = (k + 0.5) * q - s0
            if abs(a) < 1e-12:
                tau = target / v0
            else:
                tau = (-v0 + math.sqrt(max(0.0, v0 * v0 + 2 * a * target))) / a
            et = int(round((t0 + tau) * 1e9))
            out.append((max(1, min(et, int(t1 * 1e9))), seq[k % 4]))
            k += 1
        s0 = s1
    return out


# Quadrature state after each forward edge (A↑ B↑ A↓ B↓ from both low): the edge code
# (bit 0 channel, bit 1 level after) taking phase p to p + 1; backwards the reverse.
_FORWARD = (2, 3, 0, 1)
_BACKWARD = (3, 0, 1, 2)   # from phase p to p - 1: B↑ (from 0), A↓ (from 1), B↓, A↑


def pulse_count_edges(counts: list, modulus: int) -> list:
    """Quadrature edges from a recorded pulse counter: ``counts`` is (t_ns, value) in
    time order, the value counting pulses of one channel (4 edges each) modulo
    ``modulus``. Between two samples the change, taken as the step of least magnitude
    modulo ``modulus`` (negative: towards B), is 4·|change| edges spread evenly over
    the interval, the last at the later sample; the phase carries on across direction
    changes. Both channels are low at the first sample."""
    out = []
    phase = 0
    for (t0, c0), (t1, c1) in zip(counts, counts[1:]):
        step = (c1 - c0) % modulus
        if step > modulus // 2:
            step -= modulus
        n = 4 * abs(step)
        for m in range(1, n + 1):
            et = t0 + (t1 - t0) * m // n
            if step > 0:
                out.append((et, _FORWARD[phase]))
                phase = (phase + 1) % 4
            else:
                out.append((et, _BACKWARD[phase]))
                phase = (phase - 1) % 4
    return out


def _reference_from_speed(speed: list, direction: str, tick_t: np.ndarray) -> dict:
    ts = np.asarray([s[0] for s in speed], dtype=np.float64) / 1e9
    vs = np.asarray([abs(s[1]) for s in speed], dtype=np.float64) * \
        (1.0 if direction == "a" else -1.0)
    t = tick_t / 1e9
    v = np.interp(t, ts, vs)
    return _integrate(t, v)


def _integrate(t: np.ndarray, v: np.ndarray) -> dict:
    dt = np.diff(np.concatenate(([0.0], t)))
    v_prev = np.concatenate(([v[0]], v[:-1]))
    s = np.cumsum(0.5 * (v + v_prev) * dt)
    path = np.cumsum(np.abs(0.5 * (v + v_prev)) * dt)
    a = np.gradient(v, t) if t.size > 1 else np.zeros_like(v)
    return {"v_mps": v, "s_m": s, "path_m": path, "a_mps2": a}


def read_reference_csv(path: Path, tick_t: np.ndarray) -> dict:
    """CSV with a header row: t_s, v_mps and optionally s_m, path_m (bench time)."""
    try:
        text = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise InputErrors([InputError(path, "", "a readable reference CSV", str(exc))])
    head = [h.strip() for h in text[0].split(",")] if text else []
    if "t_s" not in head or "v_mps" not in head:
        raise InputErrors([InputError(path, "line 1", "a header with t_s and v_mps",
                                      describe(",".join(head)))])
    rows = []
    for n, line in enumerate(text[1:], start=2):
        if not line.strip():
            continue
        try:
            vals = [float(x) for x in line.split(",")]
        except ValueError:
            raise InputErrors([InputError(path, f"line {n}", "numbers", describe(line))])
        if len(vals) != len(head):
            raise InputErrors([InputError(path, f"line {n}", f"{len(head)} columns",
                                          str(len(vals)))])
        rows.append(vals)
    if not rows:
        raise InputErrors([InputError(path, "", "at least one reference row", "none")])
    arr = np.asarray(rows, dtype=np.float64)
    col = {h: arr[:, i] for i, h in enumerate(head)}
    t = tick_t / 1e9
    if np.any(np.diff(col["t_s"]) <= 0):
        raise InputErrors([InputError(path, "t_s", "strictly increasing times", "not")])
    v = np.interp(t, col["t_s"], col["v_mps"])
    ref = _integrate(t, v)
    for key in ("s_m", "path_m", "a_mps2"):
        if key in col:
            ref[key] = np.interp(t, col["t_s"], col[key])
    return ref


def stream_encoder(b: Built, m: Mapping, source: str) -> "StreamEncoder":
    """The replay's event stream (docs/interfaces.md) as byte chunks."""

    t = lcmtypes.types()
    h = t.header_t()
    h.t_ns, h.scenario, h.seed, h.cycle_ns = 0, m.data["name"], 0, m.cycle_ns
    h.producer = f"odosil replay {__version__} ({source})"
    edges = [(np.asarray([e[0] for e in es], dtype=np.int64),
              np.asarray([e[1] for e in es], dtype=np.int64)) for es in b.edges]
    f = b.frames
    return StreamEncoder(encode_header_event(h), m.cycle_ns, b.ticks, f.t_ns, f.id,
                         f.extended, f.dlc, f.data, edges, b.reference)


def write_stream(path: Path, b: Built, m: Mapping, source: str) -> None:
    with open(path, "wb") as fh:
        for chunk in stream_encoder(b, m, source).chunks():
            fh.write(chunk)


# ---- the firmware and the outputs ---------------------------------------------------
_RUNNER_CMD = ["--params", "firmware.params", "--in", "-", "--out", "reports.lcmlog"]


def run_firmware(folder: Path, timeout_s: float | None = None, chunks=None) -> None:
    """``odosil-fw-runner`` on the event stream: ``chunks`` (byte arrays) are written to
    ``folder/inputs.lcmlog`` and piped into the runner as they are made; without them
    the runner reads ``folder/inputs.lcmlog``."""

    runner = paths.binary(paths.FW_RUNNER)
    logs = folder / "logs"
    logs.mkdir(exist_ok=True)
    cmd = [str(runner)] + _RUNNER_CMD
    if chunks is None:
        cmd[cmd.index("-")] = "inputs.lcmlog"
    (logs / "commands.txt").write_text(" ".join(cmd) + "\n", encoding="utf-8")
    deadline = None if timeout_s is None else time.monotonic() + timeout_s
    with open(logs / "fw-runner.stderr.log", "wb") as err:
        proc = None
        watchdog = None
        try:
            with defer_stop_signals():  # a stop signal is raised once proc is known
                proc = subprocess.Popen(cmd, cwd=folder, stdin=subprocess.PIPE
                                        if chunks is not None else subprocess.DEVNULL,
                                        stdout=subprocess.DEVNULL, stderr=err)
            # a runner that stops reading would block the pipe: the watchdog kills it
            if timeout_s is not None:
                watchdog = threading.Timer(timeout_s, proc.kill)
                watchdog.start()
            if chunks is not None:
                with open(folder / "inputs.lcmlog", "wb") as fh:
                    pipe_open = True
                    for chunk in chunks:
                        fh.write(chunk)
                        if pipe_open:
                            try:
                                proc.stdin.write(chunk)
                            except BrokenPipeError:   # the runner stopped: its exit says why
                                pipe_open = False
                        if deadline is not None and time.monotonic() > deadline:
                            raise subprocess.TimeoutExpired(cmd, timeout_s)
                try:
                    proc.stdin.close()
                except BrokenPipeError:
                    pass
            left = None if deadline is None else max(0.0, deadline - time.monotonic())
            code = proc.wait(timeout=left)
            if deadline is not None and time.monotonic() > deadline:
                raise subprocess.TimeoutExpired(cmd, timeout_s)
        except BaseException:
            if proc is not None:
                proc.kill()
                proc.wait()
            raise
        finally:
            if watchdog is not None:
                watchdog.cancel()
    if code != 0:
        tail = (logs / "fw-runner.stderr.log").read_text(errors="replace")[-800:]
        e = RunError(f"odosil-fw-runner exited {code}: {tail}")
        e.exit_code = EXIT_BAD_INPUT if code == 2 else EXIT_FAILED
        raise e


def _report_dtype(algorithm: str) -> np.dtype:
    """odo_report_t in the lcm-gen encoding, for one algorithm name (fixed size)."""
    return np.dtype([("fp", "S8"), ("t_ns", ">i8"), ("cycle", ">i8"), ("alg_len", ">u4"),
                     ("algorithm", f"S{len(algorithm) + 1}"), ("timestamp_us", ">i8"),
                     ("d_est_m", ">f8"), ("d_min_m", ">f8"), ("d_max_m", ">f8"),
                     ("v_est_mps", ">f8"), ("v_min_mps", ">f8"), ("v_max_mps", ">f8"),
                     ("a_mps2", ">f8"), ("direction", "i1"), ("standstill", "i1"),
                     ("resolution_m", ">f8"), ("age_us", ">i8"), ("sensor_status", ">i4"),
                     ("mode", ">i4"), ("status", ">i4")])


# the firmware runs both in every replay, as in every run
REPLAY_ALGORITHMS = ("scmt", "ins_git")


def read_reports(path: Path, algorithm: str = "scmt") -> dict[str, np.ndarray]:
    """The firmware's reports of one algorithm, one row per cycle (decoded column-wise;
    RunError if one is not an ``odo_report_t`` of that algorithm)."""


    t = lcmtypes.types()
    with open(path, "rb") as fh:    # mapped, not copied (a long replay's reports: 100s of MB)
        size = os.fstat(fh.fileno()).st_size
        buf = mmap.mmap(fh.fileno(), 0, access=mmap.ACCESS_READ) if size else b""
    ev = index_events(buf)
    if ev.problems:
        raise RunError(f"{path}: {ev.problems[0].where}: {ev.problems[0].detail}")
    idx = ev.of(lcmtypes.report_channel(algorithm))
    dt = _report_dtype(algorithm)
    if np.any(ev.size[idx] != dt.itemsize):
        raise RunError(f"{path}: a report of {algorithm} is not {dt.itemsize} bytes")
    r = np.ascontiguousarray(ev.rows(idx, dt.itemsize)).view(dt).ravel()
    if np.any(r["fp"] != t.odo_report_t._get_packed_fingerprint()) or \
            np.any(r["algorithm"] != algorithm.encode()):
        raise RunError(f"{path}: a report on {lcmtypes.report_channel(algorithm)} is not an "
                       f"odo_report_t of {algorithm}")
    out = {"cycle": r["cycle"].astype(np.int64),
           "t_s": r["t_ns"].astype(np.int64) / 1e9,
           "age_s": r["age_us"].astype(np.int64) / 1e6,
           "standstill": r["standstill"] != 0}
    for name in REPORT_FLOAT_FIELDS:
        out[name] = r[name].astype(np.float64)
    for name in REPORT_INT_FIELDS:
        out[name] = r[name].astype(np.int64)
    return out


def unbridged_gaps(gaps: list[dict], rep: dict[str, np.ndarray]) -> list[dict]:
    """Gaps during which the firmware reported an IMU timeout it had not reported just
    before the gap: the firmware could not bridge them."""
    out = []
    t, ss = rep["t_s"], rep["sensor_status"]
    for g in gaps:
        inside = (t > g["from_s"]) & (t <= g["to_s"])
        before = np.nonzero(t <= g["from_s"])[0]
        had = bool(before.size) and bool(ss[before[-1]] & SS_IMU_TIMEOUTS)
        if np.any(ss[inside] & SS_IMU_TIMEOUTS) and not had:
            out.append(g)
    return out


def consistency(rep: dict[str, np.ndarray], cycle_s: float) -> dict:
    """Sensor health, standstill periods and interval growth of one algorithm's reports.

    The power-up cycles (the leading run of reports with ODO_MODE_NO_MOTION_DATA: no speed
    measurement since power-up, the firmware claims neither motion nor standstill) are
    counted as the scorer counts them (``age.init_s``, odosil.scoring) and the standstill
    fraction is also given for the cycles after them."""

    n = rep["t_s"].size
    ss = rep["sensor_status"]
    bits = {}
    names = {0x20: "tacho0.standstill", 0x2000: "tacho1.standstill", 1 << 16: "axles_disagree",
             1 << 17: "imu_not_present", 1 << 18: "imu_timeout", 1 << 19: "can_crc_error",
             1 << 20: "can_counter_error", 1 << 21: "can_stale", 1 << 22: "can_bad_frame",
             1 << 23: "imu_saturated", 1 << 24: "imu_fault", 1 << 25: "gyro_timeout",
             1 << 26: "can_rx_overflow", 1 << 28: "timing", 0x04: "tacho0.not_credible",
             0x400: "tacho1.not_credible"}
    for bit, name in names.items():
        bits[name] = float(np.count_nonzero(ss & bit)) / n if n else None
    st = rep["standstill"]
    edge = np.diff(np.concatenate(([0], st.astype(np.int8), [0])))
    first, last = np.flatnonzero(edge == 1), np.flatnonzero(edge == -1) - 1
    periods = [{"from_s": float(rep["t_s"][i]), "to_s": float(rep["t_s"][j]),
                "cycles": int(j - i + 1)} for i, j in zip(first, last)]
    width = rep["d_max_m"] - rep["d_min_m"]
    dur = float(rep["t_s"][-1] - rep["t_s"][0]) if n > 1 else 0.0
    mode = rep.get("mode")
    power_up = (np.cumprod((mode.astype(np.int64) & MODE_NO_MOTION_DATA) != 0).astype(bool)
                if mode is not None else np.zeros(n, dtype=bool))
    n_up = int(np.count_nonzero(power_up))
    return {
        "cycles": n,
        "sensor_status_fraction": bits,
        "power_up_cycles": n_up,
        "power_up_s": n_up * cycle_s,
        "standstill_fraction": float(np.count_nonzero(st)) / n if n else None,
        "standstill_fraction_after_power_up": float(np.count_nonzero(st[n_up:])) / (n - n_up)
        if n > n_up else None,
        "standstill_periods": periods,
        "distance_moved_m": float(rep["d_est_m"][-1] - rep["d_est_m"][0]) if n else None,
        "max_abs_distance_m": float(np.max(np.abs(rep["d_est_m"]))) if n else None,
        "interval_width_start_m": float(width[0]) if n else None,
        "interval_width_end_m": float(width[-1]) if n else None,
        "interval_growth_m_per_s": float((width[-1] - width[0]) / dur) if dur > 0 else None,
        "speed_interval_contains_zero_fraction": float(np.count_nonzero(
            (rep["v_min_mps"] <= 0.0) & (rep["v_max_mps"] >= 0.0))) / n if n else None,
        "max_age_s": float(np.max(rep["age_s"])) if n else None,
    }


def _plot_view(rep: dict, buckets: int = 2000) -> dict:
    """What the plots draw of a long replay: per bucket of cycles the first estimate and
    the envelope of the intervals (lowest min, highest max), so no interval is drawn
    narrower than it was; short replays are drawn as they are."""
    n = rep["t_s"].size
    if n <= 2 * buckets:
        return rep
    starts = np.linspace(0, n, buckets, endpoint=False).astype(np.int64)
    view = {k: rep[k][starts] for k in ("t_s", "d_est_m", "v_est_mps")}
    for lo, hi in (("d_min_m", "d_max_m"), ("v_min_mps", "v_max_mps")):
        view[lo] = np.minimum.reduceat(rep[lo], starts)
        view[hi] = np.maximum.reduceat(rep[hi], starts)
    return view


def write_consistency_report(path: Path, name: str, cons: dict, rep: dict, replay: dict,
                             meta: dict) -> None:

    def draw_distance(fig, r):
        ax = fig.add_subplot(1, 1, 1)
        ax.fill_between(r["t_s"], r["d_min_m"], r["d_max_m"], alpha=0.3, label="[d_min, d_max]")
        ax.plot(r["t_s"], r["d_est_m"], label="d_est")
        ax.set_xlabel("bench time [s]")
        ax.set_ylabel("distance [m]")
        ax.legend(loc="best")

    def draw_speed(fig, r):
        ax = fig.add_subplot(1, 1, 1)
        ax.fill_between(r["t_s"], r["v_min_mps"] * 3.6, r["v_max_mps"] * 3.6, alpha=0.3,
                        label="[v_min, v_max]")
        ax.plot(r["t_s"], r["v_est_mps"] * 3.6, label="v_est")
        ax.set_xlabel("bench time [s]")
        ax.set_ylabel("speed [km/h]")
        ax.legend(loc="best")

    rows = "".join(f"<tr><th>{escape(k)}</th><td>{escape(v)}</td></tr>"
                   for k, v in cons.items() if k not in ("sensor_status_fraction",
                                                         "standstill_periods"))
    health = "".join(f"<tr><th>{escape(k)}</th><td>{'' if v is None else f'{v:.4f}'}</td></tr>"
                     for k, v in cons["sensor_status_fraction"].items())
    periods = "".join(f"<tr><td>{p['from_s']:.3f}</td><td>{p['to_s']:.3f}</td>"
                      f"<td>{p['cycles']}</td></tr>" for p in cons["standstill_periods"])
    probs = "".join(f"<tr><td>{escape(p['kind'])}</td><td>{escape(p['where'])}</td>"
                    f"<td>{escape(p['detail'])}</td><td>{p['skipped']}</td></tr>"
                    for p in replay["problems"])
    n = rep["t_s"].size
    body = [f"<h1>odosil replay consistency report: {escape(name)}</h1>",
            "<p class=\"small\">No reference was given: the firmware's reports over the "
            "recording are checked for consistency, not scored.</p>"]
    if n:
        view = _plot_view(rep)
        body += [img_figure(plot_svg(draw_distance, view), "distance", "Distance estimate with its "
                      "safe interval against bench time."),
                 img_figure(plot_svg(draw_speed, view), "speed", "Speed estimate with its interval.")]
    body += ["<h2>Consistency</h2>", f"<table>{rows}</table>",
             "<h2>Sensor health (fraction of cycles with the status bit)</h2>",
             f"<table>{health}</table>",
             "<h2>Standstill periods</h2><table><tr><th>from [s]</th><th>to [s]</th>"
             f"<th>cycles</th></tr>{periods}</table>",
             "<h2>Recording problems</h2><table><tr><th>kind</th><th>where</th><th>what</th>"
             f"<th>skipped</th></tr>{probs}</table>",
             "<h2>Provenance</h2>", meta_table(meta)]
    write_html(path, page_html(f"odosil replay {name}", body))


def replay(recording: Path, mapping: Mapping, out: Path, forced_format: str | None = None,
           reference_csv: Path | None = None, timeout_s: float | None = None) -> dict:
    """Replay one recording into the firmware; returns replay.json's content."""

    out = Path(out).absolute()
    check_replaceable(out, "replay.json")
    paths.binary(paths.FW_RUNNER)
    rec = read_recording(Path(recording), mapping, forced_format)
    fatal = [p for p in rec.problems if p.where == "byte 0" and p.kind == "corrupted"]
    if fatal:
        raise InputErrors([InputError(rec.file, p.where, "a readable recording", p.detail)
                           for p in fatal])
    edge_rec = None
    tachos = mapping.data["tachometers"]
    if tachos.get("file") and tachos["source"] == "edges":
        edge_path = mapping.rel(tachos["file"])
        if not edge_path.is_file():
            raise InputErrors([InputError(mapping.file, "tachometers.file",
                                          "an existing CAN log of edge frames",
                                          f"{edge_path}: no such file")])
        edge_rec = read_recording(edge_path, mapping, format_of(str(edge_path)))
    built = build(rec, mapping, reference_csv, edge_rec)
    name = mapping.data["name"]
    tmp = staging_dir(out)
    try:
        (tmp / "mapping.yaml").write_bytes(mapping.file.read_bytes())
        (tmp / "firmware.params").write_text(firmware_params(mapping), encoding="utf-8")
        run_firmware(tmp, timeout_s, stream_encoder(built, mapping, rec.format).chunks())
        # both algorithms, side by side, as `odosil run` scores them (issue #17: only SCMT
        # was kept and scored)
        reps = {a: read_reports(tmp / "reports.lcmlog", a) for a in REPLAY_ALGORITHMS}
        rep = reps["scmt"]
        unbridged = unbridged_gaps(built.gaps, rep)
        meta = {"odosil_version": __version__, "fw_runner_version": _runner_version(),
                "fw_runner_sha256": binary_sha256(paths.binary(paths.FW_RUNNER)),
                "recording": str(recording), "recording_sha256":
                hashlib.sha256(Path(recording).read_bytes()).hexdigest(),
                "format": rec.format, "mapping_file": str(mapping.file),
                "cycle_ns": mapping.cycle_ns}
        info = {"replay": name, "recording": str(recording), "format": rec.format,
                "summary": built.summary,
                "problems": [p.as_dict() for p in rec.problems],
                "gaps": built.gaps, "unbridged_gaps": unbridged, "scored": False}
        if built.reference is not None:
            trace = read_trace(tmp / "inputs.lcmlog", tmp / "reports.lcmlog",
                               list(REPLAY_ALGORITHMS), [], expect_cycle_ns=mapping.cycle_ns)
            write_npz(tmp / "trace.npz", trace)
            results = [jsonable(scoring.score_run(trace, a, name)) for a in REPLAY_ALGORITHMS]
            result = {"scenario": name, "pass": all(bool(r.get("pass")) for r in results),
                      "results": results, "meta": meta}
            write_json(tmp / "result.json", result)
            report.write_run_report(tmp / "report.html", name, results, trace, meta)
            junit.write_junit(tmp / "junit.xml", name, properties=junit.record_properties(meta), cases=[
                {"name": f"{name}.{a}", "classname": name, "result": r}
                for a, r in zip(REPLAY_ALGORITHMS, results)])
            info["scored"], info["pass"] = True, result["pass"]
        else:
            write_npz(tmp / "trace.npz", {f"{a}.{k}": v for a, r in reps.items()
                                          for k, v in r.items()})
            cons = consistency(rep, mapping.cycle_ns / 1e9)
            info["consistency"] = cons  # SCMT's (the report's); both below
            info["consistency_by_algorithm"] = {
                a: (cons if a == "scmt" else consistency(r, mapping.cycle_ns / 1e9))
                for a, r in reps.items()}
            write_json(tmp / "result.json", {"scenario": name, "pass": not unbridged,
                                            "consistency": cons, "meta": meta})
            write_consistency_report(tmp / "report.html", name, cons, rep, jsonable(info), meta)
        write_json(tmp / "replay.json", info)
        commit_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return info


def _runner_version() -> Any:
    done = subprocess.run([str(paths.binary(paths.FW_RUNNER)), "--version"],
                          capture_output=True, text=True, check=False)
    try:
        return json.loads(done.stdout)
    except ValueError:
        return done.stdout.strip()


def exit_code(info: dict) -> int:
    if info["unbridged_gaps"]:
        return EXIT_FAILED
    if info.get("scored") and not info.get("pass"):
        return EXIT_FAILED
    return EXIT_PASSED


def bench_blf_frames_per_s(scratch: Path, repeats: int, min_frames: int = 1_000_000) -> float:
    """``replay.frames_per_s``: a bench stream of the IMU frames of ``odosil-plant`` on
    vectors/scenarios/nominal.yaml, exported to BLF and repeated (times shifted by the
    run's length) until it holds ``min_frames`` CAN frames, then replayed end to end
    (BLF read, re-timing, event stream, odosil-fw-runner); best wall time of ``repeats``."""

    import can


    folder = scratch / "replay-bench"
    folder.mkdir(exist_ok=True)
    sc = load_scenario(paths.repo_root() / "vectors" / "scenarios" / "nominal.yaml")
    (folder / "plant_input.json").write_text(plant_input_json(sc), encoding="utf-8")
    (folder / "firmware.params").write_text(sc_params(sc), encoding="utf-8")
    run_pipeline(folder)
    export_run(folder, "blf")
    one = read_can_log(folder / "export" / "run.blf", "blf")
    # the bus log's sensor frames (not the firmware's own), back on bench time
    t0 = load_mapping(folder / "export" / "mapping.yaml").data["time_base"]["offset_s"]
    frames = [CanRecord(round((f.t_s - t0) * 1e6) / 1e6, f.id, f.extended, f.dlc, f.data,
                        f.where) for f in one.frames if f.id in (ID_IMU_ACCEL, ID_IMU_GYRO)]
    span = frames[-1].t_s + 0.01
    big = folder / "big.blf"
    n = 0
    with can.Logger(str(big)) as w:
        rep = 0
        while n < min_frames:
            for f in frames:
                w.on_message_received(can.Message(timestamp=f.t_s + rep * span + 0.25e-9,
                                                  arbitration_id=f.id, is_extended_id=False,
                                                  dlc=f.dlc, data=f.data))
            n += len(frames)
            rep += 1
    mapping = folder / "bench-mapping.yaml"
    mapping.write_text("name: bench\ntachometers: {source: edges, wheels: [{}, {}]}\n"
                       "time_base: {offset_s: 0.0}\n",
                       encoding="utf-8")
    m = load_mapping(mapping)
    best = float("inf")
    for i in range(repeats):
        out = folder / f"out{i}"
        start = time.perf_counter()
        info = replay(big, m, out)
        best = min(best, time.perf_counter() - start)
        if info["summary"]["frames_to_firmware"] != n:
            raise RunError(f"replay bench: {info['summary']['frames_to_firmware']} of {n} "
                           "frames reached the firmware")
        shutil.rmtree(out, ignore_errors=True)
    return n / best
