"""Hostile recordings (issue #20, items 1, 2 and 12): every damaged recording ends by
itself, bounded, with exit 0, 1 or 2 and a message naming the recording and the place
(line N / byte N). Each test is named after the requirement it checks and failed on the
code before its fix. The property test over real exports is test_replay_properties.py."""

from __future__ import annotations

import os
import resource
import struct
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SYNC = 0xEDA1DA01
PARAMS = ("cycle_us=10000\ntacho_count=0\nwheel_diameter_tolerance=0.01\nimu.present=1\n"
          "port.timer_start_us=0\n")


def _candump(n: int = 60, t0: float = 1.0, step: float = 0.005) -> str:
    """A clean candump log of IMU frames (ids 0x100 and 0x101 alternating)."""
    return "".join(f"({t0 + i * step:.6f}) can0 {0x100 + i % 2:03X}#{i % 256:02X}00000000000000\n"
                   for i in range(n))


def _mapping(tmp_path: Path, extra: str = "") -> Path:
    m = tmp_path / "m.yaml"
    m.write_text("name: t\n" + ("" if "tachometers:" in extra else
                                "tachometers: {source: none}\n") + extra)
    return m


def _stream(tmp_path: Path, n: int = 60) -> Path:
    """A bench event stream (header, CAN frames, ticks) made by the replay's encoder."""
    from odosil.replay.recordings.can_logs import read_can_log
    from odosil.replay.field import build, load_mapping, write_stream
    log = tmp_path / "src.log"
    log.write_text(_candump(n))
    m = load_mapping(_mapping(tmp_path))
    out = tmp_path / "stream.lcmlog"
    write_stream(out, build(read_can_log(log, "log"), m), m, "log")
    return out


def _events(buf: bytes) -> list[tuple[int, int, int]]:
    """(offset, channel length, data length) of each event, walked by the lengths."""
    out, at = [], 0
    while at < len(buf):
        _, _, _, chlen, dlen = struct.unpack_from(">IqqII", buf, at)
        out.append((at, chlen, dlen))
        at += 28 + chlen + dlen
    return out


def _odosil(args: list[str], cwd: Path, timeout: float = 60.0,
            mem_bytes: int = 2 << 30) -> subprocess.CompletedProcess:
    """The command line in its own process, bounded in time and address space."""
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO / "harness" / "src") + os.pathsep + env.get("PYTHONPATH", "")

    def limit():
        resource.setrlimit(resource.RLIMIT_AS, (mem_bytes, mem_bytes))
    return subprocess.run([sys.executable, "-m", "odosil.cli"] + args, cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout,
                          preexec_fn=limit)


# ---- item 1: LCM channel names --------------------------------------------------------
def test_lcm_channel_names_with_bytes_above_0x7f_are_listed_in_one_pass(tmp_path):
    """Events.names ends after at most one round per event whatever the name's bytes (it
    looped for ever on a name holding a byte >= 0x80: decoded to text and encoded back,
    the name no longer matched its own event)."""
    code = ("import sys; sys.path.insert(0, sys.argv[1]); "
            "from odosil.replay.recordings.lcm_logs import index_events; import struct; "
            "ev = lambda ch, d: struct.pack('>IqqII', 0xEDA1DA01, 0, 0, len(ch), len(d)) + ch + d; "
            "buf = ev(b'ODOSIL_HEADER', b'x') + ev(b'ODO\\xffSIL', b'yy') + ev(b'\\x80', b'') "
            "+ ev(b'ODO\\xffSIL', b'z'); "
            "e = index_events(buf); print(len(e.names), e.channel.tolist(), e.raw_names)")
    done = subprocess.run([sys.executable, "-c", code, str(REPO / "harness" / "src")],
                          capture_output=True, text=True, timeout=30)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "3 [0, 1, 2, 1] [b'ODOSIL_HEADER', b'ODO\\xffSIL', b'\\x80']"


def test_lcm_log_without_mapping_with_a_non_ascii_channel_name_exits_2_at_its_byte_offset(
        tmp_path, runner):
    rec = _stream(tmp_path)
    buf = bytearray(rec.read_bytes())
    at = _events(bytes(buf))[3][0]
    buf[at + 28] |= 0x80                         # a flipped top bit in a channel name
    rec.write_bytes(bytes(buf))
    (tmp_path / "fw.params").write_text(PARAMS)
    done = _odosil(["replay", str(rec), "--params", "fw.params", "--out", "o"], tmp_path)
    assert done.returncode == 2, done.stderr
    assert f"{rec}: byte {at}: " in done.stderr and "not printable ASCII" in done.stderr
    assert not (tmp_path / "o").exists() and not list(tmp_path.glob(".o.*"))


# ---- item 12: LCM logs ----------------------------------------------------------------
def test_truncated_lcm_log_without_mapping_exits_2_naming_the_recording_and_byte_offset(
        tmp_path, runner):
    rec = _stream(tmp_path)
    buf = rec.read_bytes()
    last = _events(buf)[-1][0]
    rec.write_bytes(buf[:last + 30])             # cut inside the last event
    (tmp_path / "fw.params").write_text(PARAMS)
    done = _odosil(["replay", str(rec), "--params", "fw.params", "--out", "o"], tmp_path)
    assert done.returncode == 2, done.stderr
    assert f"{rec}: byte {last}: " in done.stderr and "truncated" in done.stderr
    assert "Traceback" not in done.stderr and not (tmp_path / "o").exists()


def test_lcm_event_length_0x7fffffff_is_reported_in_the_recording_at_its_byte_offset(
        tmp_path, runner):
    """Without a mapping: exit 2 naming the recording (not the staging copy) and the
    event's offset. With a mapping: the events after it are read (the walk resumes at
    the next sync word), the damage is a problem at that offset."""
    from odosil.replay.recordings.lcm_logs import read_lcm_log
    rec = _stream(tmp_path)
    buf = bytearray(rec.read_bytes())
    ev = _events(bytes(buf))
    at = ev[10][0]
    struct.pack_into(">I", buf, at + 24, 0x7FFFFFFF)
    rec.write_bytes(bytes(buf))
    (tmp_path / "fw.params").write_text(PARAMS)
    done = _odosil(["replay", str(rec), "--params", "fw.params", "--out", "o"], tmp_path)
    assert done.returncode == 2, done.stderr
    assert f"{rec}: byte {at}: " in done.stderr and ".partial-" not in done.stderr
    r = read_lcm_log(rec)
    assert [(p.kind, p.where) for p in r.problems] == [("corrupted", f"byte {at}")]
    assert r.frames.pos.max() > at               # what follows the damage is read


@pytest.mark.parametrize("content", [b"", bytes(4096)], ids=["empty", "all-zero"])
def test_empty_or_all_zero_lcm_log_is_refused_as_not_an_lcm_log_at_byte_0(
        tmp_path, runner, content):
    rec = tmp_path / "x.lcmlog"
    rec.write_bytes(content)
    (tmp_path / "fw.params").write_text(PARAMS)
    done = _odosil(["replay", str(rec), "--params", "fw.params", "--out", "o"], tmp_path)
    assert done.returncode == 2
    assert f"{rec}: byte 0: expected an LCM log" in done.stderr, done.stderr
    assert "--mapping and --out are required" not in done.stderr


# ---- item 12: messages ----------------------------------------------------------------
def test_nothing_usable_left_lists_each_problem_with_its_place(tmp_path, capsys):
    from odosil.cli import main
    f = tmp_path / "x.log"
    f.write_text("(1.0) can0 zz#00\n(1.1) can0 100#0011223344556677889900\n")
    assert main(["replay", str(f), "--mapping", str(_mapping(tmp_path)), "--out",
                 str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert f"{f}: line 1: expected a usable record, got corrupted" in err
    assert f"{f}: line 2: expected a usable record, got corrupted" in err
    assert "at least one usable record, got none (the problems above)" in err


# ---- item 2: forward time jumps --------------------------------------------------------
def _build(tmp_path: Path, text: str, mapping_extra: str = ""):
    from odosil.replay.recordings.can_logs import read_can_log
    from odosil.replay.field import build, load_mapping
    f = tmp_path / "x.log"
    f.write_text(text)
    rec = read_can_log(f, "log")
    return rec, build(rec, load_mapping(_mapping(tmp_path, mapping_extra)))


def _shift(lines: list[str], at: int, by_s: float, only_one: bool) -> str:
    out = []
    for k, ln in enumerate(lines):
        if k == at or (k > at and not only_one):
            t, rest = ln[1:].split(")", 1)
            ln = f"({float(t) + by_s:.6f}){rest}"
        out.append(ln)
    return "".join(out)


@pytest.mark.parametrize("by_s", [1e4, 1e5, 5.0, -1e4])
def test_one_frame_with_a_damaged_time_is_skipped_at_its_line_and_the_frames_after_it_replayed(
        tmp_path, by_s):
    """One candump frame 10^4 s ahead made 10^6 firmware cycles and every real frame after
    it was dropped as "backwards": now that frame alone is skipped ("jump" at its line,
    or "backwards" when it is behind) and the replay keeps its length."""
    lines = _candump(60).splitlines(keepends=True)
    rec, b = _build(tmp_path, _shift(lines, 30, by_s, only_one=True))
    got = [(p.kind, p.where, p.skipped) for p in rec.problems]
    assert got == [("jump" if by_s > 0 else "backwards", "line 31", 1)], got
    assert len(b.frames) == 59
    assert b.ticks == 30                       # 59 frames over 0.295 s: 30 cycles of 10 ms


def test_forward_jump_beyond_max_jump_s_that_persists_stops_the_replay_before_it_at_its_line(
        tmp_path):
    lines = _candump(60).splitlines(keepends=True)
    rec, b = _build(tmp_path, _shift(lines, 30, 1e5, only_one=False))
    [p] = [p for p in rec.problems if p.kind == "jump"]
    assert (p.where, p.skipped) == ("line 31", 30) and "max_jump_s (10 s)" in p.detail
    assert len(b.frames) == 30 and b.ticks == 15


def test_forward_jump_within_max_jump_s_is_a_gap_of_the_recording(tmp_path):
    lines = _candump(60).splitlines(keepends=True)
    rec, b = _build(tmp_path, _shift(lines, 30, 30.0, only_one=False),
                    "time_base: {max_jump_s: 60}\n")
    assert not [p for p in rec.problems if p.kind == "jump"]
    assert len(b.frames) == 60 and {g["sensor"] for g in b.gaps} == {"CAN 0x100", "CAN 0x101"}
    assert b.ticks == 3030


def test_first_frame_with_a_damaged_time_does_not_move_bench_t_0(tmp_path):
    lines = _candump(60).splitlines(keepends=True)
    rec, b = _build(tmp_path, _shift(lines, 0, -5e4, only_one=True))
    assert [(p.kind, p.where) for p in rec.problems] == [("jump", "line 1")]
    assert b.summary["offset_s"] == pytest.approx(1.005) and b.ticks == 29


def test_candump_time_1e308_is_corrupted_at_its_line_without_numpy_warnings(tmp_path):
    import warnings
    lines = _candump(60).splitlines(keepends=True)
    lines[20] = "(1e308)" + lines[20].split(")", 1)[1]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rec, b = _build(tmp_path, "".join(lines))
    [p] = rec.problems
    assert (p.kind, p.where) == ("corrupted", "line 21") and "1e+308" in p.detail
    assert len(b.frames) == 59 and b.ticks == 30


def test_edge_frame_whose_edge_time_disagrees_with_its_frame_time_is_corrupted(tmp_path):
    """An export edge frame carries its edge time in its payload (docs/replay.md): a
    damaged payload time (here 2^47 ns = 39 h) is not an edge to step the firmware to."""
    lines = _candump(60).splitlines(keepends=True)
    lines.insert(21, "(1.100000) can0 7E0#0002" + (1 << 47).to_bytes(6, "little").hex() + "\n")
    text = "".join(lines)
    rec, b = _build(tmp_path, text,
                    "tachometers: {source: edges, wheels: [{}, {}]}\n"
                    "time_base: {offset_s: 1.0}\n")
    [p] = [p for p in rec.problems if p.kind == "corrupted"]
    assert p.where == "line 22" and "edge time" in p.detail
    assert b.ticks == 30 and b.summary["edges"] == 0


def test_pbl_csv_with_30_flipped_characters_replays_in_its_own_length(tmp_path):
    """30 flipped characters in a field recording made 14 million cycles (21 GB)."""
    import random
    from odosil.replay.importers import pbl_csv
    from odosil.replay.field import build, load_mapping
    src = next((REPO / "tests" / "data" / "field").glob("*Modena*.csv"))
    m = load_mapping(REPO / "vectors" / "replay" / "field-pbl.yaml")
    clean = build(pbl_csv.read(src), m).ticks
    for seed in range(4):
        r = random.Random(seed)
        b = bytearray(src.read_bytes())
        for _ in range(30):
            b[r.randrange(len(b))] = r.choice(b"0123456789abcdef:.,")
        f = tmp_path / f"d{seed}.csv"
        f.write_bytes(bytes(b))
        rec = pbl_csv.read(f)
        got = build(rec, m).ticks
        assert got <= clean + 1, (seed, got, [p.as_dict() for p in rec.problems
                                              if p.kind == "jump"])


# ---- item 12 and siblings of item 1: BLF structure --------------------------------------
def _write_blf(path: Path, n: int, compression_level: int = -1, container: int = 1 << 20):
    import can
    w = can.BLFWriter(str(path), compression_level=compression_level)
    w.max_container_size = container
    for i in range(n):
        w.on_message_received(can.Message(timestamp=i * 0.001, arbitration_id=0x100 + i % 2,
                                          is_extended_id=False, data=bytes([i % 256] * 8)))
    w.stop()


def test_one_flipped_bit_in_a_blf_container_keeps_the_frames_inflated_before_it(tmp_path):
    """One container (python-can's default of 128 kB holds 2 600 frames): a bit flipped
    in its compressed data made the whole file unusable. The frames inflated before the
    damage are kept, the damage is reported at the container's byte offset."""
    from odosil.replay.recordings.can_logs import read_can_log
    f = tmp_path / "x.blf"
    _write_blf(f, 2000)
    data = f.read_bytes()
    first = data.find(b"LOBJ", 144)
    assert data.find(b"LOBJ", first + 1) < 0          # a single container
    size = int.from_bytes(data[first + 8:first + 12], "little")
    kept = []
    for frac in (0.5, 0.7, 0.9):
        bad = bytearray(data)
        bad[first + 32 + int((size - 32) * frac)] ^= 0x04
        g = tmp_path / f"b{frac}.blf"
        g.write_bytes(bytes(bad))
        rec = read_can_log(g, "blf")
        assert any(p.where == f"byte {first}" and "container 0 damaged" in p.detail
                   for p in rec.problems), [p.as_dict() for p in rec.problems]
        good = [fr for fr in rec.frames if fr.data == bytes([round(fr.t_s * 1000) % 256] * 8)]
        kept.append(len(good))
    assert min(kept) > 0.4 * 2000, kept


def test_blf_object_of_size_zero_is_reported_and_the_walk_goes_on(tmp_path):
    """python-can's inner loop yields the same frame for ever on an object of size 0
    (memory growing): the walk here reports it and goes on at the next signature."""
    f = tmp_path / "z.blf"
    _write_blf(f, 50, compression_level=0)
    data = bytearray(f.read_bytes())
    first = data.find(b"LOBJ", 144)
    obj = data.find(b"LOBJ", first + 32 + 10 * 48)     # the 11th frame's object
    data[obj + 8:obj + 12] = bytes(4)
    f.write_bytes(bytes(data))
    code = ("import sys; sys.path.insert(0, sys.argv[1]); from pathlib import Path; "
            "from odosil.replay.recordings.can_logs import read_can_log; "
            "r = read_can_log(Path(sys.argv[2]), 'blf'); "
            "print(len(r.frames), [(p.kind, p.where) for p in r.problems])")
    done = subprocess.run([sys.executable, "-c", code, str(REPO / "harness" / "src"), str(f)],
                          capture_output=True, text=True, timeout=60,
                          preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_AS,
                                                                (1 << 30, 1 << 30)))
    assert done.returncode == 0, done.stderr[-500:]
    assert done.stdout.strip() == \
        f"49 [('corrupted', 'byte {first} (+{obj - first - 32} inflated)')]"


# ---- item 12: text logs -----------------------------------------------------------------
def _write_trc(path: Path, n: int) -> list[str]:
    import can
    with can.Logger(str(path)) as w:
        for i in range(n):
            w.on_message_received(can.Message(timestamp=i * 0.001, arbitration_id=0x100,
                                              is_extended_id=False, data=bytes(8)))
    return path.read_text().splitlines(keepends=True)


def test_trc_cut_inside_its_last_line_is_truncated_at_that_line(tmp_path):
    """python-can logs the cut line ("TRCReader: Failed to parse message") and drops it:
    the reader names it as a problem at its line, and python-can says nothing itself."""
    import logging
    from odosil.replay.recordings.can_logs import read_can_log
    f = tmp_path / "x.trc"
    lines = _write_trc(f, 40)
    f.write_text("".join(lines)[:-30])
    seen: list[logging.LogRecord] = []
    handler = logging.Handler()
    handler.emit = seen.append
    logging.getLogger().addHandler(handler)
    try:
        rec = read_can_log(f, "trc")
    finally:
        logging.getLogger().removeHandler(handler)
    assert [(p.kind, p.where) for p in rec.problems] == [("truncated", f"line {len(lines)}")]
    assert len(rec.frames) == 39 and not [r for r in seen if r.levelno >= logging.WARNING]


def test_trc_line_python_can_cannot_parse_is_corrupted_at_its_line(tmp_path):
    from odosil.replay.recordings.can_logs import read_can_log
    f = tmp_path / "x.trc"
    lines = _write_trc(f, 40)
    k = next(i for i, ln in enumerate(lines) if not ln.startswith(";")) + 10
    lines[k] = lines[k][:30] + "\n"
    f.write_text("".join(lines))
    rec = read_can_log(f, "trc")
    assert [(p.kind, p.where) for p in rec.problems] == [("corrupted", f"line {k + 1}")]
    assert len(rec.frames) == 39


# ---- found by test_replay_properties.py -------------------------------------------------
def test_recording_beginning_far_after_bench_t_0_of_offset_s_is_refused_at_its_first_record(
        tmp_path):
    """A flipped bit in an MF4's start time put every frame 2^48 ns late, which with the
    export's ``offset_s: 0.0`` made 28 million cycles (a MemoryError): the first record
    must lie within max_jump_s of bench t = 0."""
    from odosil.errors import InputErrors
    with pytest.raises(InputErrors) as exc:
        _build(tmp_path, _candump(60, t0=281474.97), "time_base: {offset_s: 0.0}\n")
    [p] = exc.value.problems
    assert (p.file, p.key_path) == (str(tmp_path / "x.log"), "line 1")
    assert "within time_base.max_jump_s (10 s) of bench t = 0" in p.expected


def test_mf4_damage_asammdf_logs_is_a_problem_of_the_recording_not_text_on_stderr(
        tmp_path, capfd):
    import can
    from odosil.replay.recordings.can_logs import read_can_log
    f = tmp_path / "x.mf4"
    with can.Logger(str(f)) as w:
        for i in range(50):
            w.on_message_received(can.Message(timestamp=i * 0.001, arbitration_id=0x100,
                                              is_extended_id=False, data=bytes(8)))
    data = bytearray(f.read_bytes())
    at = data.find(b"</HDcomment>")
    assert at > 0
    data[at + 10] ^= 1                         # a mismatched tag: the XML does not parse
    f.write_bytes(bytes(data))
    capfd.readouterr()
    rec = read_can_log(f, "mf4")
    out, err = capfd.readouterr()
    assert "asammdf" not in err and "asammdf" not in out
    assert any(p.where == "whole file" and p.detail.startswith("asammdf: ")
               for p in rec.problems), [p.as_dict() for p in rec.problems]
    assert len(rec.frames) == 50


def test_speed_sample_beyond_twice_the_fastest_train_is_corrupted_not_turned_into_edges(
        tmp_path):
    """A sibling of item 2 (an unbounded count from a recorded number): the wheel model
    makes |v|·t / (quarter pulse) edges, so a speed of 2e6 m/s over a second was 5e8
    edges in a Python list."""
    from odosil.replay.recordings import Recording, Sample
    from odosil.replay.field import build, load_mapping
    m = load_mapping(REPO / "vectors" / "replay" / "field-pbl.yaml")
    rec = Recording(str(tmp_path / "x.csv"), "pbl_csv")
    for i in range(100):
        rec.samples.append(Sample(i * 0.01, "accel", (0.0, 0.0, 9.81), f"line {i + 1}"))
        rec.samples.append(Sample(i * 0.01, "gyro", (0.0, 0.0, 0.0), f"line {i + 1}"))
    rec.samples.append(Sample(0.5, "speed", (2e6,), "line 200", accuracy=0.1))
    rec.samples.append(Sample(0.9, "speed", (0.0,), "line 201", accuracy=0.1))
    rec.samples.sort(key=lambda x: x.t_s)          # in time order, as a recording is
    b = build(rec, m)
    assert [(p.kind, p.where) for p in rec.problems] == [("corrupted", "line 200")]
    assert sum(len(e) for e in b.edges) == 0


def _stream_with_edges(tmp_path: Path) -> Path:
    from odosil.replay.recordings.can_logs import read_can_log
    from odosil.replay.field import build, load_mapping, write_stream
    lines = _candump(60).splitlines(keepends=True)
    for k in (50, 30, 10):                     # three edges, at their frames' times
        t_ns = round((1.0 + k * 0.005 - 1.0) * 1e9) + 1000
        lines.insert(k + 1, f"({1.0 + t_ns / 1e9:.6f}) can0 7E0#0002"
                     + t_ns.to_bytes(6, "little").hex() + "\n")
    log = tmp_path / "src.log"
    log.write_text("".join(lines))
    m = load_mapping(_mapping(tmp_path, "tachometers: {source: edges, wheels: [{}, {}]}\n"
                                        "time_base: {offset_s: 1.0}\n"))
    out = tmp_path / "stream.lcmlog"
    b = build(read_can_log(log, "log"), m)
    assert b.summary["edges"] == 3
    write_stream(out, b, m, "log")
    return out


def test_lcm_log_git_event_too_short_for_its_count_is_corrupted_at_its_byte_offset(tmp_path):
    """Found by test_replay_properties (long run): git_edges_t.decode raises struct.error
    (not ValueError) on a message shorter than its count says: a traceback, exit 1."""
    from odosil.replay.recordings.lcm_logs import read_lcm_log
    rec = _stream_with_edges(tmp_path)
    buf = bytearray(rec.read_bytes())
    git = [e for e in _events(bytes(buf)) if buf[e[0] + 28:e[0] + 28 + e[1]] == b"ODOSIL_GIT"]
    at, chlen, _ = git[3]
    struct.pack_into(">i", buf, at + 28 + chlen + 17, 1000)     # n: 1000 edges
    rec.write_bytes(bytes(buf))
    r = read_lcm_log(rec)
    assert [(p.kind, p.where) for p in r.problems] == [("corrupted", f"byte {at}")]


def test_lcm_log_without_mapping_with_a_damaged_message_fingerprint_exits_2_at_its_offset(
        tmp_path, runner):
    """Found by test_replay_properties (long run): a flipped bit in an ODOSIL_TRUTH or
    ODOSIL_TICK message passed the runner and failed in the trace reader, naming the
    staging copy ("no ODOSIL_TRUTH for cycle 1", or a ValueError traceback)."""
    rec = _stream(tmp_path)
    buf = bytearray(rec.read_bytes())
    tick = [e for e in _events(bytes(buf))
            if buf[e[0] + 28:e[0] + 28 + e[1]] == b"ODOSIL_TICK"][5]
    buf[tick[0] + 28 + tick[1] + 3] ^= 0x10
    rec.write_bytes(bytes(buf))
    (tmp_path / "fw.params").write_text(PARAMS)
    done = _odosil(["replay", str(rec), "--params", "fw.params", "--out", "o"], tmp_path)
    assert done.returncode == 2, done.stderr
    assert f"{rec}: byte {tick[0]}: " in done.stderr and "not a tick_t" in done.stderr
    assert ".partial-" not in done.stderr and "Traceback" not in done.stderr
