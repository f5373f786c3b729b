"""The runner's event-stream reader (odosil-fw-runner --in FILE|-), the input path of
`odosil replay` (docs/replay.md, "Throughput"): LCM-log framing (docs/interfaces.md)
walked in a refilled buffer, events handed to the firmware without a copy.

Checked against the stream's own definition, not against the runner's output:
- damage is reported at the byte offset of the event that cannot be decoded, and every
  tick before it (and none after it) reached the firmware, however far into the stream
  the damage is (no read-ahead decides what is stepped);
- an event larger than the reader's initial 1 MiB buffer is read whole;
- a stream piped in small pieces gives the same reports as the same file, and --record
  writes back the bytes that were read."""

from __future__ import annotations

import re
import struct
import subprocess

import pytest

PARAMS = {"cycle_us": "10000", "tacho_count": "2", "tacho.0.wheel_diameter_m": "0.92",
          "tacho.0.pulses_per_rev": "100", "tacho.1.wheel_diameter_m": "0.92",
          "tacho.1.pulses_per_rev": "100", "wheel_diameter_tolerance": "0.01",
          "imu.present": "1", "port.timer_start_us": "0"}
SYNC = 0xEDA1DA01


@pytest.fixture()
def params(tmp_path):
    f = tmp_path / "firmware.params"
    f.write_text("".join(f"{k}={v}\n" for k, v in PARAMS.items()))
    return f


def _event(num: int, channel: str, data: bytes) -> bytes:
    """One LCM-log event: sync, event number, timestamp, lengths, channel, data."""
    ch = channel.encode()
    return struct.pack(">IqqII", SYNC, num, 0, len(ch), len(data)) + ch + data


def _tick(k: int) -> bytes:
    from odosil.lcmtypes import types
    t = types().tick_t()
    t.t_ns, t.cycle = k * 10_000_000, k
    return t.encode()


def _events(path) -> list[tuple[int, str, bytes]]:
    """(offset, channel, data) of every event of a log, walked by its length fields."""
    b = path.read_bytes()
    out, at = [], 0
    while at < len(b):
        sync, _, _, chl, dl = struct.unpack_from(">IqqII", b, at)
        assert sync == SYNC
        out.append((at, b[at + 28:at + 28 + chl].decode(), b[at + 28 + chl:at + 28 + chl + dl]))
        at += 28 + chl + dl
    assert at == len(b)
    return out


def _run(runner, params, tmp_path, src, *extra, stdin=None):
    args = [runner, "--params", str(params), "--in", "-" if stdin is not None else str(src),
            "--out", str(tmp_path / "out.lcmlog"), *extra]
    return subprocess.run(args, input=stdin, capture_output=True, timeout=120)


def test_damage_is_reported_at_the_offset_of_the_undecodable_event_after_every_earlier_tick(
        runner, params, tmp_path):
    good_ticks = 400                             # about 26 kB of ticks before the damage
    stream = b"".join(_event(k - 1, "ODOSIL_TICK", _tick(k)) for k in range(1, good_ticks + 1))
    bad_at = len(stream)
    stream += _event(good_ticks, "ODOSIL_CAN0", b"\x00" * 5)   # can_frame_t needs 31 bytes
    stream += b"".join(_event(k, "ODOSIL_TICK", _tick(k + 1))
                       for k in range(good_ticks, 2 * good_ticks))
    src = tmp_path / "in.lcmlog"
    src.write_bytes(stream)
    done = _run(runner, params, tmp_path, src)
    assert done.returncode == 1, done.stderr
    m = re.search(rb"damaged event stream at byte offset (\d+)", done.stderr)
    assert m and int(m.group(1)) == bad_at, done.stderr
    reports = [e for e in _events(tmp_path / "out.lcmlog") if e[1] == "ODOSIL_REPORT_SCMT"]
    assert len(reports) == good_ticks


def test_event_larger_than_the_input_buffer_is_read_whole(runner, params, tmp_path):
    big = bytes(range(256)) * (3 * 4096 + 7)      # 3 MiB + 1792 bytes, > the 1 MiB buffer
    stream = _event(0, "ODOSIL_TICK", _tick(1)) + _event(1, "ODOSIL_BALISE", big) + \
        _event(2, "ODOSIL_TICK", _tick(2))
    src = tmp_path / "in.lcmlog"
    src.write_bytes(stream)
    done = _run(runner, params, tmp_path, src, "--record", str(tmp_path / "rec.lcmlog"))
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "rec.lcmlog").read_bytes() == stream
    ticks = [struct.unpack_from(">q", d, 16)[0] for _, ch, d in _events(tmp_path / "out.lcmlog")
             if ch == "ODOSIL_REPORT_SCMT"]          # odo_report_t: fingerprint, t_ns, cycle
    assert ticks == [1, 2]
    # cut inside the big event: a damaged stream at the big event's offset
    src.write_bytes(stream[:len(stream) - 100_000])
    done = _run(runner, params, tmp_path, src)
    assert done.returncode == 1
    assert f"byte offset {len(_event(0, 'ODOSIL_TICK', _tick(1)))}".encode() in done.stderr


def test_stream_piped_in_small_pieces_gives_the_reports_of_the_file(runner, tmp_path):
    from odosil.paths import repo_root
    golden = repo_root() / "vectors" / "golden" / "nominal"
    stream = (golden / "inputs.lcmlog").read_bytes()
    p = golden / "firmware.params"
    from_file = _run(runner, p, tmp_path, golden / "inputs.lcmlog")
    assert from_file.returncode == 0, from_file.stderr
    want = (tmp_path / "out.lcmlog").read_bytes()
    proc = subprocess.Popen([runner, "--params", str(p), "--in", "-",
                             "--out", str(tmp_path / "out.lcmlog"),
                             "--record", str(tmp_path / "rec.lcmlog")],
                            stdin=subprocess.PIPE, stderr=subprocess.PIPE)
    for i in range(0, len(stream), 997):          # pieces that cut headers and bodies
        proc.stdin.write(stream[i:i + 997])
        proc.stdin.flush()
    proc.stdin.close()
    assert proc.wait(timeout=120) == 0, proc.stderr.read()
    proc.stderr.close()
    assert (tmp_path / "out.lcmlog").read_bytes() == want
    assert (tmp_path / "rec.lcmlog").read_bytes() == stream
