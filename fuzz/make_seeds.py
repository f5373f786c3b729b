"""Writes the seed corpora of the fuzz targets (fuzz/corpus/<target>/) from real streams:
the first events of golden vectors' event streams (vectors/golden/*/inputs.lcmlog) and the
IMU frames and tachometer edge counts found in them, each in its target's input format
(see the comment at the top of fuzz/fuzz_<target>.c), and the plant inputs
(plant_input.json) of golden vectors' scenarios for fuzz_plant_input. Run once after a
contract change:

    .venv/bin/python fuzz/make_seeds.py build/host
"""
import struct
import sys
from pathlib import Path

import lcm

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "build/host").resolve() / "lcmtypes/python"))
from odosil_lcm import can_frame_t, git_edges_t  # noqa: E402

VECTORS = ["nominal", "timer-wrap", "imu-absent", "rollback", "braking-to-stop"]
# plant inputs: a longitudinal run, the 3D track and vehicle, irregularities, sensor and
# CAN faults, a reversal, the radar's surfaces
PLANT_VECTORS = ["nominal", "curve", "irregular", "fault-pulse-loss", "fault-can-crc",
                 "fault-radar-poor-surface", "reversal", "degraded-adhesion"]
OUT = ROOT / "fuzz/corpus"


def events(name, limit):
    log = lcm.EventLog(str(ROOT / "vectors/golden" / name / "inputs.lcmlog"), "r")
    out = []
    for ev in log:
        out.append(ev)
        if len(out) >= limit:
            break
    log.close()
    return out


def lcm_log_bytes(evs):
    b = bytearray()
    for i, ev in enumerate(evs):
        ch = ev.channel.encode()
        b += struct.pack(">IqqII", 0xEDA1DA01, i, ev.timestamp, len(ch), len(ev.data)) + ch + ev.data
    return bytes(b)


def write(target, name, data):
    d = OUT / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data)


def main():
    for name in VECTORS:
        evs = events(name, 150)
        # runner: the stream itself, cut after whole cycles (first 40 events, then 150)
        write("fuzz_runner", f"{name}-40", lcm_log_bytes(evs[:40]))
        write("fuzz_runner", f"{name}-150", lcm_log_bytes(evs))
        # canrx: every CAN frame of those events, one step per tick
        recs = bytearray(struct.pack("<I", 1000))
        edges_per_tick = []
        n_edges = 0
        for ev in evs:
            if ev.channel == "ODOSIL_CAN0":
                f = can_frame_t.decode(ev.data)
                sel = {0x100: 0, 0x101: 1, 0x120: 2}.get(f.id, 3)
                recs += bytes([0, sel]) + (bytes([f.id >> 6 & 0xFF]) if sel == 3 else b"")
                recs += bytes([f.dlc]) + bytes(f.data[:8]) + struct.pack("<HH", 200, 0)
            elif ev.channel == "ODOSIL_GIT":
                g = git_edges_t.decode(ev.data)
                if g.tacho == 0:
                    n_edges += g.n
            elif ev.channel == "ODOSIL_TICK":
                if recs and len(recs) > 4:
                    recs[-15 if recs[-14] != 3 else -16] |= 2  # end the step after the last frame
                recs += b""
                edges_per_tick.append(n_edges)
                n_edges = 0
        write("fuzz_canrx", name, bytes(recs))
        # git: 0.92 m wheel, 200 pulses, the edge counts per 10 ms cycle of axle 0
        g = bytearray(struct.pack("<HHIIII", int((0.92 - 0.3) / 1.2 * 65535), 199, 5000000, 0, 0, 0))
        for n in edges_per_tick:
            g += bytes([0]) + struct.pack("<H", 9000) + bytes([min(n, 63)]) + struct.pack("<HH", 100, 50)
        write("fuzz_git", name, bytes(g))
        # odo_step: valid block (10 ms, 0.92 m, 200 pulses, 1 %, IMU), the same wheel on both axles
        o = bytearray(struct.pack("<HHHHHBBB", 9000, int((0.92 - 0.3) / 1.2 * 65535), 199,
                                  int((0.92 - 0.3) / 1.2 * 65535), 199, 13, 1, 0))
        o += struct.pack("<I", 5000000) + bytes(24)
        for k, n in enumerate(edges_per_tick):
            n = min(n, 31)
            o += bytes([0x20, 0])  # mode: CAN frames, cycle with no jitter
            for _ in range(2):
                o += bytes([n]) + (bytes([10]) if n > 0 else b"") + (bytes([20]) if n > 1 else b"")
            o += bytes([1, 4 | 0]) + struct.pack("<hhh", 0, 0, 0) + bytes([0, 0]) + struct.pack("<H", 100)
        write("fuzz_odo_step", name, bytes(o))


def plant_input_seeds():
    sys.path.insert(0, str(ROOT / "harness/src"))
    from odosil.scenario import load_scenario, plant_input_json
    for name in PLANT_VECTORS:
        sc = load_scenario(ROOT / "vectors/golden" / name / "scenario.yaml")
        write("fuzz_plant_input", name + ".json", plant_input_json(sc).encode())


if __name__ == "__main__":
    main()
    plant_input_seeds()
