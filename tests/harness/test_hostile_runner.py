"""Hostile inputs of the firmware runner (issue #9): its parameter file with NaN, +-inf, huge
or negative values is refused (exit 2, the message names the file, line and key), and event
streams whose messages lie about their own sizes are reported as damaged (exit 1) without
a crash, a leak or an allocation from the lie - regression tests of the fuzz_runner findings
(docs/reliability.md)."""

from __future__ import annotations

import struct
import subprocess

import pytest

GOOD_PARAMS = {"cycle_us": "10000", "tacho_count": "2", "tacho.0.wheel_diameter_m": "0.92",
               "tacho.0.pulses_per_rev": "100", "tacho.1.wheel_diameter_m": "0.92",
               "tacho.1.pulses_per_rev": "100", "wheel_diameter_tolerance": "0.01",
               "imu.present": "1", "port.timer_start_us": "0"}


def _params(tmp_path, **changes):
    p = dict(GOOD_PARAMS, **changes)
    f = tmp_path / "firmware.params"
    f.write_text("".join(f"{k}={v}\n" for k, v in p.items()))
    return f


def _event(num: int, channel: str, data: bytes) -> bytes:
    ch = channel.encode()
    return struct.pack(">IqqII", 0xEDA1DA01, num, 0, len(ch), len(data)) + ch + data


def _run(runner, tmp_path, params, stream: bytes):
    src = tmp_path / "in.lcmlog"
    src.write_bytes(stream)
    return subprocess.run([runner, "--params", str(params), "--in", str(src), "--out", str(tmp_path / "out.lcmlog")],
                          capture_output=True, text=True, timeout=60)


@pytest.mark.parametrize("key", ["tacho.0.wheel_diameter_m", "tacho.1.wheel_diameter_m", "wheel_diameter_tolerance"])
@pytest.mark.parametrize("value", ["nan", "NaN", "inf", "-inf", "infinity", "1e308", "-0.92", "1e-320"])
def test_params_file_float_hostile_values_refused_exit_2(runner, tmp_path, key, value):
    f = _params(tmp_path, **{key: value})
    done = _run(runner, tmp_path, f, b"")
    assert done.returncode == 2, done.stderr
    assert str(f) in done.stderr and f"key '{key}'" in done.stderr


@pytest.mark.parametrize("key", ["cycle_us", "tacho.0.pulses_per_rev", "imu.present", "port.timer_start_us"])
@pytest.mark.parametrize("value", ["-1", "4294967296", "18446744073709551617", "1e3", "nan"])
def test_params_file_integer_hostile_values_refused_exit_2(runner, tmp_path, key, value):
    f = _params(tmp_path, **{key: value})
    done = _run(runner, tmp_path, f, b"")
    assert done.returncode == 2, done.stderr
    assert f"key '{key}'" in done.stderr


def test_git_edges_with_a_negative_count_is_a_damaged_stream(runner, tmp_path):
    from odosil.lcmtypes import types
    g = types().git_edges_t()
    g.t_ns, g.tacho, g.n, g.edge_t_ns, g.edge = 10_000_000, 0, 1, [5_000_000], [1]
    data = bytearray(g.encode())
    data[17:21] = struct.pack(">i", -1)  # n = -1: the decoder would allocate 2^64 - 8 bytes
    done = _run(runner, tmp_path, _params(tmp_path), _event(0, "ODOSIL_GIT", bytes(data)))
    assert done.returncode == 1, done.stderr
    assert "damaged event stream" in done.stderr


def test_header_with_a_string_longer_than_its_message_is_a_damaged_stream(runner, tmp_path):
    from odosil.lcmtypes import types
    h = types().header_t()
    h.t_ns, h.scenario, h.seed, h.cycle_ns, h.producer = 0, "x", 1, 10_000_000, "test"
    data = bytearray(h.encode())
    data[16:20] = struct.pack(">i", 0x5D7D_0000)  # 1.5 GB scenario name in a 60-byte message
    done = _run(runner, tmp_path, _params(tmp_path), _event(0, "ODOSIL_HEADER", bytes(data)))
    assert done.returncode == 1, done.stderr
    assert "damaged event stream" in done.stderr
