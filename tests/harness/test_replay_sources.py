"""Replay inputs: pulse counters to edges, foreign DBCs, and the vectorised readers and
writers checked against python-can and the lcm-gen generated encoder/decoder."""

from __future__ import annotations

import math
from pathlib import Path

import can
import numpy as np
import pytest

from odosil.replay.recordings import frame_table
from odosil.replay.recordings.can_logs import read_can_log

WHEEL_D_M, PPR = 0.92, 200


@pytest.fixture
def built():
    """The generated LCM types (and the build) are there."""
    import os
    from odosil import lcmtypes
    from odosil.errors import NotBuiltError
    try:
        lcmtypes.types()
    except NotBuiltError as exc:
        if os.environ.get("ODOSIL_REQUIRE_BUILD") == "1":
            pytest.fail(f"ODOSIL_REQUIRE_BUILD=1 but the bench is not built: {exc}")
        pytest.skip(f"bench not built: {exc}")


def _mapping(tmp_path: Path, text: str):
    from odosil.replay.field import load_mapping
    m = tmp_path / "m.yaml"
    m.write_text("name: t\n" + text)
    return load_mapping(m)


COUNTER_DBC = """VERSION ""
BU_: REC
BO_ 768 WHEEL_PULSES: 8 REC
 SG_ Pulses1 : 0|16@1+ (1,0) [0|65535] "" REC
BO_ 769 WHEEL_PULSES_2: 8 REC
 SG_ Pulses2 : 0|16@1+ (1,0) [0|65535] "" REC
"""


def _counter_log(path: Path, counts: list[int], dt: float = 0.01) -> None:
    lines = [f"({1.0 + i * dt:.6f}) can0 300#{c & 0xFF:02X}{(c >> 8) & 0xFF:02X}000000000000\n"
             for i, c in enumerate(counts)]
    path.write_text("".join(lines))


def _counter_mapping(tmp_path: Path):
    (tmp_path / "rec.dbc").write_text(COUNTER_DBC)
    return _mapping(tmp_path, "recording: {dbc: rec.dbc}\ncan: {passthrough: []}\n"
                    "tachometers: {source: pulse_counts, wheels: [{wheel_diameter_m: 0.92, "
                    "pulses_per_rev: 200}, {}], counters: [{id: 0x300, signal: Pulses1}, "
                    "{id: 0x301, signal: Pulses2}]}\n")


def test_pulse_counter_gives_four_quadrature_edges_per_pulse_across_the_wrap(tmp_path):
    from odosil.replay.field import build
    # 10 m/s on a 0.92 m wheel with 200 pulses/rev: v / (pi D) * ppr pulses per second,
    # counted by a 16-bit counter that starts near its wrap
    rate = 10.0 / (math.pi * WHEEL_D_M) * PPR
    start = 65536 - 500
    counts = [(start + int(rate * 0.01 * i)) % 65536 for i in range(101)]
    f = tmp_path / "c.log"
    _counter_log(f, counts)
    rec = read_can_log(f, "log")
    b = build(rec, _counter_mapping(tmp_path))
    assert [p for p in rec.problems if p.kind != "gap"] == []
    edges, second = b.edges        # the second counter is not in the recording
    assert second == []
    pulses = int(rate * 1.0)                         # counted over the 1 s
    assert len(edges) == 4 * pulses
    assert [c for _, c in edges[:8]] == [2, 3, 0, 1, 2, 3, 0, 1]   # A↑ B↑ A↓ B↓
    t = np.array([e[0] for e in edges])
    assert np.all(np.diff(t) >= 0) and t[-1] == 1_000_000_000       # last at the last sample
    # distance from the edges against v·t, within one pulse
    assert abs(len(edges) / 4 / PPR * math.pi * WHEEL_D_M - 10.0) < math.pi * WHEEL_D_M / PPR


def test_falling_pulse_count_gives_b_leading_edges_and_keeps_the_phase(tmp_path):
    from odosil.replay.field import pulse_count_edges
    fwd_then_back = pulse_count_edges([(0, 10), (1000, 11), (2000, 10)], 65536)
    assert [c for _, c in fwd_then_back] == [2, 3, 0, 1, 3, 2, 1, 0]
    # levels: replaying the codes from both low returns to both low
    level = [0, 0]
    for _, c in fwd_then_back:
        level[c & 1] = c >> 1
    assert level == [0, 0]
    assert [t for t, _ in fwd_then_back] == [250, 500, 750, 1000, 1250, 1500, 1750, 2000]


def test_pulse_counts_need_one_counter_per_tachometer(tmp_path):
    from odosil.errors import InputErrors
    (tmp_path / "rec.dbc").write_text(COUNTER_DBC)
    with pytest.raises(InputErrors) as exc:
        _mapping(tmp_path, "recording: {dbc: rec.dbc}\ntachometers: {source: pulse_counts, "
                 "wheels: [{}, {}], counters: [{id: 0x300, signal: Pulses1}]}\n")
    assert "tachometers.counters" in str(exc.value)


FOREIGN_DBC = """VERSION ""
BU_: SENS
BO_ 1104 ACC: 8 SENS
 SG_ AccX : 0|16@1- (0.01,0) [-327.68|327.67] "m/s2" SENS
 SG_ AccY : 16|16@1- (0.01,0) [-327.68|327.67] "m/s2" SENS
 SG_ AccZ : 32|16@1- (0.01,0) [-327.68|327.67] "m/s2" SENS
BO_ 1105 GYR: 8 SENS
 SG_ RateX : 0|16@1- (0.01,0) [-327.68|327.67] "deg/s" SENS
 SG_ RateY : 16|16@1- (0.01,0) [-327.68|327.67] "deg/s" SENS
 SG_ RateZ : 32|16@1- (0.01,0) [-327.68|327.67] "deg/s" SENS
"""


def test_foreign_dbc_sensors_are_reencoded_into_the_bench_imu_frames(tmp_path):
    import cantools
    from odosil.replay.field import build
    from odosil.protocol import crc8_j1850
    (tmp_path / "foreign.dbc").write_text(FOREIGN_DBC)
    # sensor mounted upside down (z down) and facing left: bench x = sensor -y,
    # bench y = sensor +x, bench z = sensor -z; gyro in deg/s
    lines = []
    for i in range(20):
        ax, ay, az = 0.5 + 0.01 * i, -0.25, -9.81
        gx, gy, gz = 1.0, -2.0, 0.5 * i
        acc = b"".join(int(round(v / 0.01)).to_bytes(2, "little", signed=True)
                       for v in (ax, ay, az)) + bytes(2)
        gyr = b"".join(int(round(v / 0.01)).to_bytes(2, "little", signed=True)
                       for v in (gx, gy, gz)) + bytes(2)
        lines.append(f"({2.0 + 0.005 * i:.6f}) can0 450#{acc.hex().upper()}\n")
        lines.append(f"({2.0 + 0.005 * i + 0.0001:.6f}) can0 451#{gyr.hex().upper()}\n")
    f = tmp_path / "foreign.log"
    f.write_text("".join(lines))
    m = _mapping(tmp_path, "recording: {dbc: foreign.dbc}\ncan:\n  passthrough: []\n"
                 "  sensors:\n    - {id: 0x450, sensor: accel, signals: [AccX, AccY, AccZ]}\n"
                 "    - {id: 0x451, sensor: gyro, signals: [RateX, RateY, RateZ]}\n"
                 f"imu: {{gyro_scale: {math.pi / 180!r}, axes: [-y, +x, -z]}}\n"
                 "tachometers: {source: none}\n")
    rec = read_can_log(f, "log")
    b = build(rec, m)
    assert rec.problems == []
    bench = cantools.database.load_file(str(Path(__file__).resolve().parents[2] / "interfaces"
                                            / "can" / "odosil.dbc"))
    acc = [x for x in b.frames if x[1] == 0x100]
    gyr = [x for x in b.frames if x[1] == 0x101]
    assert len(acc) == len(gyr) == 20
    for i, (t_ns, fid, ext, dlc, data) in enumerate(acc):
        sig = bench.decode_message(fid, data)
        assert sig["IMU_ACCEL_X"] == pytest.approx(0.25, abs=0.0011)
        assert sig["IMU_ACCEL_Y"] == pytest.approx(0.5 + 0.01 * i, abs=0.0011)
        assert sig["IMU_ACCEL_Z"] == pytest.approx(9.81, abs=0.0011)
        assert sig["IMU_ACCEL_Counter"] == i % 16
        assert data[0] == crc8_j1850(bytes((0x00, 0x01)) + data[1:8])
        assert t_ns == round(0.005 * i * 1e9)
    for i, (_, fid, _, _, data) in enumerate(gyr):
        sig = bench.decode_message(fid, data)
        assert sig["IMU_GYRO_X"] == pytest.approx(math.radians(2.0), abs=0.00011)
        assert sig["IMU_GYRO_Y"] == pytest.approx(math.radians(1.0), abs=0.00011)
        assert sig["IMU_GYRO_Z"] == pytest.approx(-math.radians(0.5 * i), abs=0.00011)
        assert data[0] == crc8_j1850(bytes((0x01, 0x01)) + data[1:8])


# ---- the vectorised readers and writers against the reference implementations ------
def _blf(path: Path, n: int, **kw) -> None:
    rng = np.random.default_rng(7)
    with can.Logger(str(path)) as w:
        w.max_container_size = 4096
        for i in range(n):
            w.on_message_received(can.Message(
                timestamp=1.7e9 + i * 0.000731 + 0.25e-9, arbitration_id=int(rng.integers(0, 0x7FF)),
                is_extended_id=False, dlc=int(rng.integers(0, 9)),
                data=rng.integers(0, 256, 8, dtype=np.uint8).tobytes(), **kw))


def _python_can(path: Path) -> list:
    with can.BLFReader(str(path)) as r:
        return [m for m in r if not (m.is_error_frame or m.is_remote_frame)]


def test_vectorised_blf_reader_gives_python_cans_frames_and_times(tmp_path):
    from odosil.replay.recordings import FrameTable
    f = tmp_path / "x.blf"
    _blf(f, 5000)
    rec = read_can_log(f, "blf")
    assert isinstance(rec.frames, FrameTable) and rec.problems == []
    ref = _python_can(f)
    assert len(rec.frames) == len(ref)
    for got, want in zip(rec.frames, ref):
        assert (got.t_s, got.id, got.dlc, got.data) == \
            (want.timestamp, want.arbitration_id, want.dlc, bytes(want.data))
    # positions: the byte offset of a container (LOBJ of type 10)
    data = f.read_bytes()
    for p in {r.where for r in rec.frames}:
        at = int(p.split()[1])
        assert data[at:at + 4] == b"LOBJ" and int.from_bytes(data[at + 12:at + 16], "little") == 10


def test_blf_with_remote_frames_takes_the_careful_path_with_the_same_result(tmp_path):
    f = tmp_path / "r.blf"
    with can.Logger(str(f)) as w:
        for i in range(300):
            w.on_message_received(can.Message(timestamp=i * 0.001, arbitration_id=0x100,
                                              is_remote_frame=(i % 7 == 0), dlc=8,
                                              data=None if i % 7 == 0 else bytes(8)))
    rec = read_can_log(f, "blf")
    assert len(rec.frames) == len(_python_can(f)) == 300 - len(range(0, 300, 7))


def test_stream_encoder_writes_what_the_generated_lcm_encoder_writes(built):
    """Every event of the vectorised stream against lcm-gen's encoder, byte for byte."""
    from odosil import lcmtypes
    from odosil.protocol import LCM_EVENT_HEADER as EVENT_HEADER, LCM_SYNC as SYNC
    from odosil.replay.recordings.lcm_logs import StreamEncoder, encode_header_event
    t = lcmtypes.types()
    cycle = 10_000_000
    ft = np.array([-5, 0, 3_000_000, 10_000_000, 10_000_001, 25_000_000], dtype=np.int64)
    fid = np.array([0x100, 0x101, 0x100, 0x18FF0001, 0x101, 0x100])
    ext = np.array([0, 0, 0, 1, 0, 0], dtype=bool)
    dlc = np.array([8, 8, 3, 8, 8, 0])
    data = np.arange(48, dtype=np.uint8).reshape(6, 8)
    data[2, 3:] = 0
    data[5] = 0
    edges = [(np.array([1, 9_999_999, 10_000_000, 21_000_000]), np.array([2, 3, 0, 1])),
             (np.zeros(0, np.int64), np.zeros(0, np.int64))]
    ref = {k: np.linspace(0.5, 1.5, 3) * j for j, k in enumerate(("s_m", "path_m", "v_mps",
                                                                   "a_mps2"), 1)}
    h = t.header_t()
    h.t_ns, h.scenario, h.seed, h.cycle_ns, h.producer = 0, "x", 0, cycle, "test"
    enc = StreamEncoder(encode_header_event(h), cycle, 3, ft, fid, ext, dlc, data, edges, ref,
                        chunk=2)
    got = b"".join(bytes(c) for c in enc.chunks())

    out, n = [], 0

    def ev(channel, t_ns, msg):
        nonlocal n
        body = msg.encode()
        out.append(EVENT_HEADER.pack(SYNC, n, t_ns // 1000, len(channel), len(body)) +
                   channel.encode() + body)
        n += 1
    ev(lcmtypes.CH_HEADER, 0, h)
    for k in (1, 2, 3):
        end = k * cycle
        for i in range(6):
            if max(1, -(-int(ft[i]) // cycle)) == k:
                c = t.can_frame_t()
                c.t_ns, c.bus, c.id, c.extended, c.dlc = int(ft[i]), 0, int(fid[i]), \
                    bool(ext[i]), int(dlc[i])
                c.data = data[i].tobytes()
                ev(lcmtypes.CH_CAN0, int(ft[i]), c)
        for i, (et, code) in enumerate(edges):
            g = t.git_edges_t()
            sel = [j for j in range(et.size) if max(1, -(-int(et[j]) // cycle)) == k]
            g.t_ns, g.tacho, g.n = end, i, len(sel)
            g.edge_t_ns = [int(et[j]) for j in sel]
            g.edge = [int(code[j]) for j in sel]
            ev(lcmtypes.CH_GIT, end, g)
        tr = t.truth_t()
        tr.t_ns, tr.cycle, tr.n_wheelsets = end, k, 0
        tr.s_m, tr.path_m = float(ref["s_m"][k - 1]), float(ref["path_m"][k - 1])
        tr.v_mps, tr.a_mps2 = float(ref["v_mps"][k - 1]), float(ref["a_mps2"][k - 1])
        tr.specific_force_mps2 = tr.rate_rps = tr.attitude_rad = [math.nan] * 3
        ev(lcmtypes.CH_TRUTH, end, tr)
        tk = t.tick_t()
        tk.t_ns, tk.cycle = end, k
        ev(lcmtypes.CH_TICK, end, tk)
    assert got == b"".join(out)


def test_columnwise_report_and_event_readers_agree_with_liblcm(built, tmp_path):
    """read_reports and read_lcm_log on a real runner output against liblcm's reader
    and the generated decoder."""
    import lcm
    from odosil import lcmtypes
    from odosil.replay.field import read_reports
    from odosil.replay.recordings.lcm_logs import read_lcm_log
    vec = Path(__file__).resolve().parents[2] / "vectors" / "golden"
    folder = sorted(p for p in vec.iterdir() if (p / "reports.lcmlog").is_file())[0]
    t = lcmtypes.types()
    rep = read_reports(folder / "reports.lcmlog")
    log = lcm.EventLog(str(folder / "reports.lcmlog"), "r")
    want = [t.odo_report_t.decode(e.data) for e in log if e.channel == "ODOSIL_REPORT_SCMT"]
    log.close()
    assert rep["cycle"].size == len(want) > 10
    for name in ("d_est_m", "d_max_m", "v_min_mps", "sensor_status", "direction"):
        assert np.array_equal(rep[name], np.array([getattr(r, name) for r in want]))
    assert np.array_equal(rep["standstill"], np.array([bool(r.standstill) for r in want]))
    rec = read_lcm_log(folder / "inputs.lcmlog")
    log = lcm.EventLog(str(folder / "inputs.lcmlog"), "r")
    frames = [t.can_frame_t.decode(e.data) for e in log if e.channel == "ODOSIL_CAN0"]
    log.close()
    got = frame_table(rec.frames)
    assert len(got) == len(frames) and rec.problems == []
    assert np.array_equal(got.id, [f.id for f in frames])
    assert np.array_equal(np.rint(got.t_s * 1e9), [f.t_ns for f in frames])


def test_damaged_lcm_log_reported_at_byte_offsets(built, tmp_path):
    from odosil.replay.recordings.lcm_logs import index_events
    vec = Path(__file__).resolve().parents[2] / "vectors" / "golden"
    folder = sorted(p for p in vec.iterdir() if (p / "inputs.lcmlog").is_file())[0]
    good = (folder / "inputs.lcmlog").read_bytes()
    ev = index_events(good)
    assert ev.problems == [] and len(ev) > 20
    bad = bytearray(good)
    hit = int(ev.pos[10])
    bad[hit:hit + 4] = b"\0\0\0\0"                       # the 11th event's sync word
    cut = int(ev.pos[-1]) + 5
    damaged = index_events(bytes(bad[:cut]))
    kinds = [(p.kind, p.where) for p in damaged.problems]
    assert kinds[0] == ("corrupted", f"byte {hit}")
    assert f"byte {int(ev.pos[11])}" in damaged.problems[0].detail
    assert len(damaged) == len(ev) - 2                   # that event and the cut last one
    assert kinds[-1] == ("corrupted", f"byte {int(ev.pos[-1])}") or \
        kinds[-1][0] in ("truncated", "corrupted")
