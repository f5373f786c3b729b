"""CAN transport: injected bus faults reach the firmware's status, python-can's player puts
a recording onto the bench bus intact, and the runner's SocketCAN port on a vcan."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]
ODO_SS_CAN_CRC_ERROR = 0x00080000  # firmware/include/odo/odo.h
IMU_ACCEL, IMU_GYRO = 0x100, 0x101  # interfaces/can/odosil.dbc


def tiny_scenario(folder: Path, faults: list | None = None) -> Path:
    """The nominal scenario cut to 4.8 s: traction 2.5 s, brake to rest, hold 0.5 s."""
    doc = yaml.safe_load((REPO / "vectors" / "scenarios" / "nominal.yaml").read_text())
    doc["name"] = "transport-can"
    doc["driver"]["phases"] = [
        {"mode": "traction", "effort": 1.0, "until": {"duration_s": 2.5}},
        {"mode": "brake", "demand": 0.8, "until": {"standstill": True}},
        {"mode": "hold", "until": {"duration_s": 0.5}}]
    if faults is not None:
        doc["sensors"]["can"]["faults"] = faults
    path = folder / "scenario.yaml"
    path.write_text(yaml.safe_dump(doc), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def corrupt_run(built, tmp_path_factory):
    """Every IMU_ACCEL frame ready in [1.0 s, 2.0 s) corrupted (one payload bit inverted)."""
    from odosil.cli import main
    base = tmp_path_factory.mktemp("corrupt")
    sc = tiny_scenario(base, [{"kind": "corrupt", "from_s": 1.0, "until_s": 2.0,
                               "ids": [IMU_ACCEL]}])
    code = main(["run", str(sc), "--out", str(base / "pipe")])
    return code, base, sc


def test_corrupted_can_frames_raise_the_crc_error_bit_only_inside_the_fault_window(corrupt_run):
    code, base, _ = corrupt_run
    assert code in (0, 1)
    tr = np.load(base / "pipe" / "trace.npz")
    t, status = tr["t_s"], tr["scmt.sensor_status"].astype(np.uint64)
    crc = (status & ODO_SS_CAN_CRC_ERROR) != 0
    # two IMU_ACCEL frames per 10 ms cycle (200 Hz), each reaching the firmware within a few
    # ms of its ready time (2 ms sensor latency, < 0.3 ms on the wire): every cycle whose
    # frames were all ready inside the window sees a bad CRC, none well outside it does
    inside = (t > 1.01) & (t <= 2.0)
    outside = (t < 0.99) | (t > 2.02)
    assert inside.sum() == 99 and crc[inside].all()
    assert not crc[outside].any(), t[outside & crc][:5]


def test_the_safe_interval_contains_the_truth_through_corrupted_frames(corrupt_run):
    _, base, _ = corrupt_run
    tr = np.load(base / "pipe" / "trace.npz")
    s = tr["s_true_m"]
    assert np.all((tr["scmt.d_min_m"] <= s) & (s <= tr["scmt.d_max_m"]))


def test_corrupted_frames_over_udpm_give_the_same_firmware_outputs_as_the_pipe(corrupt_run):
    from odosil.cli import main
    _, base, sc = corrupt_run
    assert main(["run", str(sc), "--out", str(base / "udpm"), "--transport", "udpm"]) in (0, 1)
    assert (base / "udpm" / "reports.lcmlog").read_bytes() == \
        (base / "pipe" / "reports.lcmlog").read_bytes()


def test_can_player_sends_a_recording_that_an_lcm_subscriber_receives_intact(built, tmp_path):
    import can
    import lcm
    from odosil import lcmtypes
    from odosil.pipeline.transport import run_url
    t = lcmtypes.types()
    # a candump recording (microsecond timestamps): IMU-like frames, a short one, an
    # extended identifier
    frames = [can.Message(timestamp=1000.0 + 0.0025 * i,
                          arbitration_id=IMU_ACCEL if i % 2 == 0 else IMU_GYRO,
                          is_extended_id=False, data=bytes((i * 7 + k) & 0xFF for k in range(8)), channel="can0")
              for i in range(200)]
    frames.append(can.Message(timestamp=1000.5, arbitration_id=0x123, is_extended_id=False,
                              data=b"\x01\x02\x03", channel="can0"))
    frames.append(can.Message(timestamp=1000.6, arbitration_id=0x18FF1234, is_extended_id=True,
                              data=b"\xaa\x55", channel="can0"))
    rec = tmp_path / "recording.log"
    with can.CanutilsLogWriter(str(rec)) as w:
        for m in frames:
            w.on_message_received(m)
    url = run_url()
    lc = lcm.LCM(url)
    got = []
    sub = lc.subscribe("ODOSIL_CAN0", lambda _c, d: got.append(t.can_frame_t.decode(d)))
    sub.set_queue_capacity(0)
    player = subprocess.Popen([sys.executable, "-m", "can.player", "-i", "odosil",
                               "-c", "ODOSIL_CAN0", "--bus-kwargs", f"lcm_url={url}",
                               "--ignore-timestamps", str(rec)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    while player.poll() is None or lc.handle_timeout(200) > 0:
        lc.handle_timeout(50)
    err = player.communicate()[1]
    lc.unsubscribe(sub)
    assert player.returncode == 0, err.decode()[-500:]
    assert len(got) == len(frames)
    for f, m in zip(got, frames):
        assert (f.id, bool(f.extended), f.dlc) == (m.arbitration_id, m.is_extended_id, m.dlc)
        assert bytes(b & 0xFF for b in f.data[:f.dlc]) == bytes(m.data)
        assert abs(f.t_ns - m.timestamp * 1e9) <= 1000  # the recorded time, to the µs
        assert f.bus == 0


def _vcan0_reason() -> str | None:
    """Why the SocketCAN test cannot run here, or None if vcan0 exists and is up."""
    if not Path("/sys/class/net/vcan0").exists():
        done = subprocess.run(["ip", "link", "add", "dev", "vcan0", "type", "vcan"],
                              capture_output=True, text=True) if shutil.which("ip") else None
        if done is None or done.returncode != 0:
            why = "no ip command" if done is None else done.stderr.strip()
            return (f"no vcan0 on this host and `ip link add dev vcan0 type vcan` failed "
                    f"({why}): the vcan kernel module or the permission is missing")
    up = subprocess.run(["ip", "link", "set", "up", "vcan0"], capture_output=True, text=True)
    if up.returncode != 0 and "UP" not in Path("/sys/class/net/vcan0/operstate").read_text():
        return f"vcan0 exists but cannot be brought up ({up.stderr.strip()})"
    return None


def test_runner_names_a_missing_can_interface_and_how_to_create_it(built, tmp_path):
    from odosil import paths
    (tmp_path / "firmware.params").write_text(
        (REPO / "vectors" / "golden").joinpath(next(
            p.name for p in sorted((REPO / "vectors" / "golden").iterdir())
            if (p / "firmware.params").is_file()), "firmware.params").read_text())
    done = subprocess.run([str(paths.binary(paths.FW_RUNNER)), "--params", "firmware.params",
                           "--in", "-", "--out", "r.lcmlog", "--can-socket", "odosilnone9"],
                          cwd=tmp_path, input=b"", capture_output=True, timeout=30)
    assert done.returncode == 2
    err = done.stderr.decode()
    assert "--can-socket odosilnone9" in err
    assert ("ip link add dev odosilnone9 type vcan" in err) or ("no SocketCAN" in err)
    assert not (tmp_path / "r.lcmlog").exists()


def test_runner_over_socketcan_sends_the_firmware_frames_on_vcan0(built, tmp_path):
    reason = _vcan0_reason()
    if reason is not None:
        pytest.skip(reason)
    import can
    from odosil import lcmtypes, paths
    t = lcmtypes.types()
    golden = next(p for p in sorted((REPO / "vectors" / "golden").iterdir())
                  if (p / "inputs.lcmlog").is_file())
    for f in ("firmware.params", "inputs.lcmlog"):
        shutil.copy(golden / f, tmp_path / f)
    with can.Bus(interface="socketcan", channel="vcan0", receive_own_messages=False) as bus:
        done = subprocess.run([str(paths.binary(paths.FW_RUNNER)), "--params",
                               "firmware.params", "--in", "inputs.lcmlog", "--out",
                               "reports.lcmlog", "--can-socket", "vcan0"],
                              cwd=tmp_path, capture_output=True, timeout=300)
        assert done.returncode == 0, done.stderr.decode()[-500:]
        heard = []
        while (m := bus.recv(timeout=0.5)) is not None:
            heard.append((m.arbitration_id, bytes(m.data)))
    import lcm
    log = lcm.EventLog(str(tmp_path / "reports.lcmlog"), "r")
    sent = [(int(f.id), bytes(b & 0xFF for b in f.data[:f.dlc]))
            for f in (t.can_frame_t.decode(ev.data) for ev in log
                      if ev.channel == "ODOSIL_CAN0_TX")]
    log.close()
    assert len(sent) > 0 and heard == sent


def test_a_babbling_node_over_udpm_gives_the_same_firmware_outputs_as_the_pipe(built, tmp_path):
    """A babbling node puts ~45 frames on the bus per 10 ms cycle (111 bits each at
    500 kbit/s), more than liblcm's default queue of 30 messages per subscription: the
    runner's subscription has no limit, so the lockstep loses nothing."""
    from odosil.cli import main
    sc = tiny_scenario(tmp_path, [{"kind": "babble", "from_s": 1.0, "until_s": 1.5,
                                   "babble_id": 0x050}])
    codes = [main(["run", str(sc), "--out", str(tmp_path / t), "--transport", t])
             for t in ("pipe", "udpm")]
    assert codes[0] in (0, 1) and codes[1] == codes[0]
    import lcm
    from odosil import lcmtypes
    can_frame_t = lcmtypes.types().can_frame_t
    log = lcm.EventLog(str(tmp_path / "pipe" / "inputs.lcmlog"), "r")
    n_babble = sum(1 for ev in log if ev.channel == "ODOSIL_CAN0"
                   and can_frame_t.decode(ev.data).id == 0x050)
    log.close()
    assert n_babble > 0.5 * 500000 / 111 * 0.9  # the babble is on the bus
    assert (tmp_path / "udpm" / "inputs.lcmlog").read_bytes() == \
        (tmp_path / "pipe" / "inputs.lcmlog").read_bytes()
    assert (tmp_path / "udpm" / "reports.lcmlog").read_bytes() == \
        (tmp_path / "pipe" / "reports.lcmlog").read_bytes()
