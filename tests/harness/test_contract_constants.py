"""Requirement (issue #18, "one source for every contract constant"): every copy of a wire
constant in C, C++ and Python equals its source. The CAN identifiers are the CAN database's
(interfaces/can/odosil.dbc): the plant's sensor headers that send the frames, the firmware's
receive header and its own transmitted frames (the harness's protocol module is checked against
the DBC in test_protocol.py, not again here); the LCM log
sync word of the SIL runner is the harness's (whose value test_protocol.py checks against the
log lcm itself writes). A copy edited on its own fails here, which the last test shows on an
edited copy of a header."""

from __future__ import annotations

import re
from pathlib import Path

import cantools
import pytest

from odosil import protocol

REPO = Path(__file__).resolve().parents[2]
DBC = REPO / "interfaces" / "can" / "odosil.dbc"
SENSORS = "plant/include/odosil/plant/sensors"

# (file, the copy's name in it, the DBC message it must equal)
CAN_ID_COPIES = [
    (f"{SENSORS}/imu.hpp", "kImuAccelId", "IMU_ACCEL"),
    (f"{SENSORS}/imu.hpp", "kImuGyroId", "IMU_GYRO"),
    (f"{SENSORS}/radar.hpp", "kRadarSpeedId", "RADAR_SPEED"),
    (f"{SENSORS}/balise.hpp", "kBtmBaliseId", "BTM_BALISE"),
    (f"{SENSORS}/gnss.hpp", "kGnssPvtId", "GNSS_PVT"),
    ("firmware/src/canrx.h", "CANRX_ID_IMU_ACCEL", "IMU_ACCEL"),
    ("firmware/src/canrx.h", "CANRX_ID_IMU_GYRO", "IMU_GYRO"),
    ("firmware/src/canrx.h", "CANRX_ID_RADAR_SPEED", "RADAR_SPEED"),
    ("firmware/src/canrx.h", "CANRX_ID_BTM_BALISE", "BTM_BALISE"),
    ("firmware/src/canrx.h", "CANRX_ID_GNSS_PVT", "GNSS_PVT"),
    ("firmware/src/odo_frames.h", "ODO_ID_REPORT_A", "ODO_REPORT_A"),
    ("firmware/src/odo_frames.h", "ODO_ID_REPORT_B", "ODO_REPORT_B"),
    ("firmware/src/odo_frames.h", "ODO_ID_REPORT_C", "ODO_REPORT_C"),
    ("firmware/src/odo_frames.h", "ODO_ID_DIAG", "ODO_DIAG"),
]


def copy_value(text: str, name: str) -> int | None:
    """The value a C `#define NAME 0x...U` or a C++ `constexpr std::uint32_t NAME = 0x...;`
    gives, or None where the text has no such definition."""
    m = re.search(rf"(?:#define\s+{name}\s+|constexpr\s+std::uint\d+_t\s+{name}\s*=\s*)"
                  r"(0x[0-9A-Fa-f]+|\d+)[uU]?\b", text)
    return int(m.group(1), 0) if m else None


def drift(copies, read, dbc) -> list[str]:
    """Every copy whose value is not its DBC message's identifier, as 'file: NAME = value,
    the DBC's MESSAGE is id'."""
    out = []
    for path, name, message in copies:
        value = copy_value(read(path), name)
        want = dbc.get_message_by_name(message).frame_id
        if value != want:
            out.append(f"{path}: {name} = {value if value is None else hex(value)}, "
                       f"the DBC's {message} is {hex(want)}")
    return out


@pytest.fixture(scope="module")
def dbc():
    return cantools.database.load_file(str(DBC))


def _read(path: str) -> str:
    return (REPO / path).read_text()


def test_every_can_identifier_copy_is_the_dbc_s(dbc):
    assert drift(CAN_ID_COPIES, _read, dbc) == []


def test_every_dbc_message_the_plant_or_the_firmware_use_has_its_copies_checked(dbc):
    """The list above covers every message of the bus: a message added to the DBC without its
    copies in this test fails here."""
    assert {m.name for m in dbc.messages} == {message for _, _, message in CAN_ID_COPIES}


def test_the_sil_runner_s_lcm_sync_word_is_the_harness_s():
    assert copy_value(_read("firmware/ports/sil/odosil_fw_runner.c"), "LOG_MAGIC") == protocol.LCM_SYNC


def test_a_copy_edited_on_its_own_is_reported_with_its_file_name_and_both_values(dbc):
    edited = _read("firmware/src/canrx.h").replace(
        "#define CANRX_ID_RADAR_SPEED 0x110U", "#define CANRX_ID_RADAR_SPEED 0x111U")
    assert edited != _read("firmware/src/canrx.h")

    def read(path: str) -> str:
        return edited if path == "firmware/src/canrx.h" else _read(path)

    assert drift(CAN_ID_COPIES, read, dbc) == [
        "firmware/src/canrx.h: CANRX_ID_RADAR_SPEED = 0x111, the DBC's RADAR_SPEED is 0x110"]
    # and a copy that is gone is reported too
    gone = _read(f"{SENSORS}/gnss.hpp").replace("kGnssPvtId", "kGnssId")
    assert drift([(f"{SENSORS}/gnss.hpp", "kGnssPvtId", "GNSS_PVT")],
                 lambda p: gone, dbc) == [
        f"{SENSORS}/gnss.hpp: kGnssPvtId = None, the DBC's GNSS_PVT is 0x130"]
