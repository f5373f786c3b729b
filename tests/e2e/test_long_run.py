"""Long run (issue #9): 3 hours of simulated service (vectors/scenarios/long-service.yaml:
12 legs of start, run-up, cruise, coast, brake to a stop and dwell, two reversals (roll-backs
on rising gradients), a balise group every 5 km, CAN faults in windows)
on the longitudinal plant, with the firmware's 32-bit microsecond timer wrapping twice.

What it promises, each checked against an independent figure:
  - the run completes and every firmware cycle has its report: 1 080 001 cycles of 10 ms,
    the report timestamps step by exactly the cycle, 10 000 us, modulo 2^32 (the contract's
    timer: timer_start_us + k*T mod 2^32), and they wrap exactly twice;
  - the safe distance interval holds the true distance at every cycle (containment 1.0),
    for every algorithm run (SUBSET-041 5.3.1.1);
  - memory stays flat: the plant's and the runner's resident set (VmRSS, sampled from
    /proc every 0.25 s) grows by less than 2 MiB between the first and the last third of
    the simulation; the harness's too while it streams the run;
  - the harness's peak over its whole life (the kernel's high-water mark VmHWM, so a short
    peak between samples counts), reading the streams, scoring, writing
    trace.npz and the report included, is within 8 MiB of its peak on the first leg
    alone (12.5 min of service): it reads and scores the run in chunks (trace.py,
    scoring.py), so its memory does not grow with the run's length (issue #9).
Takes about 140 s of CPU (2.5 min wall on an idle 2-core machine); marked slow."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

SCENARIOS = Path(__file__).resolve().parents[2] / "vectors" / "scenarios"

pytestmark = [pytest.mark.slow, pytest.mark.e2e]

CYCLE_US = 10_000
TIMER_START_US = 1_294_967_296
DURATION_S = 10_800
RSS_GROWTH_LIMIT_KB = 2048
HARNESS_PEAK_MARGIN_KB = 8 * 1024
SAMPLE_S = 0.25


def _children(pid: int) -> list[int]:
    out = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            out += [int(c) for c in (task / "children").read_text().split()]
        except OSError:
            pass
    return out


def _rss_kb(pid: int) -> tuple[str, int] | None:
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return None
    fields = dict(line.split(":", 1) for line in status.splitlines() if ":" in line)
    if "VmRSS" not in fields:
        return None
    return fields["Name"].strip(), int(fields["VmRSS"].split()[0])


def _sampled_run(scenario: Path, out: Path):
    """``odosil run`` with the resident set of it and its children sampled from /proc."""
    cmd = [sys.executable, "-m", "odosil.cli", "run", str(scenario), "--out", str(out)]
    import resource
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    samples: list[tuple[float, str, int, bool]] = []  # (t, process, rss kB, children alive)
    harness_hwm_kb = 0
    while proc.poll() is None:
        # VmHWM is the kernel's high-water mark of the harness's resident set since its
        # exec: a short peak between two samples still counts (only growth in the last
        # sampling period before exit could be missed)
        try:
            status = Path(f"/proc/{proc.pid}/status").read_text()
            harness_hwm_kb = max(harness_hwm_kb, int(status.split("VmHWM:")[1].split()[0]))
        except (OSError, IndexError, ValueError):
            pass
        kids = _children(proc.pid)
        for pid in [proc.pid] + kids:
            got = _rss_kb(pid)
            if got is not None:
                samples.append((time.monotonic() - t0, got[0], got[1], bool(kids)))
        time.sleep(SAMPLE_S)
    stdout, stderr = proc.communicate()
    wall_s = time.monotonic() - t0
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu_s = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    peak = {}
    for _, name, kb, _ in samples:
        peak[name] = max(peak.get(name, 0), kb)
    peak["harness_hwm"] = harness_hwm_kb
    figures = {"wall_s": round(wall_s, 1), "cpu_s": round(cpu_s, 1), "peak_rss_kb": peak}
    print(f"{scenario.name} figures: {json.dumps(figures)}")
    return proc.returncode, out, samples, figures, stderr


@pytest.fixture(scope="module")
def long_run(built, tmp_path_factory):
    out = tmp_path_factory.mktemp("long") / "run"
    yield _sampled_run(SCENARIOS / "long-service.yaml", out)
    # the run's logs are large (about 3 GB): do not keep them in the temporary folder
    import shutil
    shutil.rmtree(out, ignore_errors=True)


@pytest.fixture(scope="module")
def first_leg(built, tmp_path_factory):
    """The same service cut after its first leg (5 phases, 749 s simulated)."""
    import yaml
    base = tmp_path_factory.mktemp("leg")
    data = yaml.safe_load((SCENARIOS / "long-service.yaml").read_text())
    data["name"] = "long-service-first-leg"
    data["driver"]["phases"] = data["driver"]["phases"][:5]
    scenario = base / "first-leg.yaml"
    scenario.write_text(yaml.safe_dump(data, sort_keys=False))
    return _sampled_run(scenario, base / "run")


def _summary(samples, name_prefix, streaming_only):
    pts = [(t, kb) for t, n, kb, alive in samples if n.startswith(name_prefix) and (alive or not streaming_only)]
    return pts


def test_long_service_completes_within_ci_budget(long_run):
    code, out, samples, figures, stderr = long_run
    assert code in (0, 1), stderr[-2000:]
    assert (out / "result.json").is_file(), stderr[-2000:]
    print(f"long run: {figures}")
    # CPU time of the whole process tree (plant, runner, harness): the wall time depends on
    # the machine's load (2.5 min alone, 14 min with 12 runnable processes on 2 cores)
    assert figures["cpu_s"] < 300, f"the long run took {figures['cpu_s']} s of CPU (CI budget 300 s)"


def test_service_has_stops_reversals_and_balise_passages(long_run):
    """The service the issue asks for: stops and starts, reversals (two roll-backs on rising
    gradients) and balises (a group every 5 km): counted from the ground truth."""
    import yaml
    _, out, *_ = long_run
    with np.load(out / "trace.npz") as tr:
        v = tr["v_true_mps"]
        s = tr["s_true_m"]
    rolling_back = v < -0.05
    episodes = int(np.count_nonzero(rolling_back[1:] & ~rolling_back[:-1]))
    assert episodes == 2, f"{episodes} reversals, expected 2"
    still = np.abs(v) < 1e-3
    stops = int(np.count_nonzero(still[1:] & ~still[:-1]))
    assert stops >= 14, f"{stops} stops"  # 12 legs and the 2 stops after rolling back
    data = yaml.safe_load((SCENARIOS / "long-service.yaml").read_text())
    passed = [b for b in data["track"]["balises"] if b["position_m"] <= float(np.max(s))]
    assert len(passed) >= 40, f"{len(passed)} balise groups passed"


def test_reports_every_cycle_and_timestamps_step_by_the_cycle_mod_2_32(long_run):
    _, out, *_ = long_run
    with np.load(out / "trace.npz") as tr:
        cycle = tr["cycle"]
    n = DURATION_S * 1_000_000 // CYCLE_US  # 1 080 000 cycles of 10 ms in 3 h
    assert cycle.shape[0] >= n, f"{cycle.shape[0]} cycles, expected at least {n}"
    assert np.array_equal(cycle, np.arange(cycle[0], cycle[0] + cycle.shape[0])), "a cycle is missing or repeated"
    # the reports' timer, from reports.lcmlog: timestamp_us of cycle k is start + k*T mod 2^32
    import lcm
    from odosil import paths
    sys.path.insert(0, str(paths.lcmtypes_python_dir()))
    from odosil_lcm import odo_report_t
    stamps = {}
    log = lcm.EventLog(str(out / "reports.lcmlog"), "r")
    try:
        for ev in log:
            if ev.channel == "ODOSIL_REPORT_SCMT":
                m = odo_report_t.decode(ev.data)
                stamps[m.cycle] = m.timestamp_us & 0xFFFFFFFF
    finally:
        log.close()
    ks = np.array(sorted(stamps), dtype=np.int64)
    ts = np.array([stamps[k] for k in ks], dtype=np.int64)
    assert np.array_equal(ks, np.arange(ks[0], ks[0] + ks.shape[0])), "a report is missing"
    expected = (TIMER_START_US + ks * CYCLE_US) % (1 << 32)  # tick k is at t = k*T
    assert np.array_equal(ts, expected), f"first wrong stamp at cycle {int(ks[np.argmax(ts != expected)])}"
    steps = np.diff(ts) % (1 << 32)
    assert np.all(steps == CYCLE_US)
    wraps = int(np.sum(np.diff(ts) < 0))
    assert wraps == 2, f"the timer wrapped {wraps} times"


def test_safe_interval_holds_the_true_distance_at_every_cycle(long_run):
    _, out, *_ = long_run
    result = json.loads((out / "result.json").read_text())
    for r in result["results"]:
        assert r["interval"]["containment"] == 1.0, (r["algorithm"], r["interval"])
    # and directly from the trace: d_min <= s_true <= d_max for SCMT, every cycle
    with np.load(out / "trace.npz") as tr:
        s = tr["s_true_m"]
        lo, hi = tr["scmt.d_min_m"], tr["scmt.d_max_m"]
    outside = np.flatnonzero((s < lo - 1e-6) | (s > hi + 1e-6))
    assert outside.size == 0, f"{outside.size} cycles outside, first {int(outside[0])}"


@pytest.mark.parametrize("process", ["odosil-plant", "odosil-fw-runn", "python"])
def test_memory_is_flat_over_three_hours(long_run, process):
    _, _, samples, _, _ = long_run
    pts = _summary(samples, process, streaming_only=True)
    assert len(pts) >= 30, f"only {len(pts)} RSS samples of {process}"
    third = len(pts) // 3
    first = max(kb for _, kb in pts[:third])
    last = max(kb for _, kb in pts[-third:])
    print(f"{process}: VmRSS first third max {first} kB, last third max {last} kB ({len(pts)} samples)")
    assert last - first < RSS_GROWTH_LIMIT_KB, f"{process} grew from {first} kB to {last} kB"


def test_harness_peak_memory_does_not_grow_with_the_run_length(first_leg, long_run):
    code_short, _, short_samples, short_figures, stderr = first_leg
    assert code_short in (0, 1), stderr[-2000:]
    _, _, samples, figures, _ = long_run
    short_peak = short_figures["peak_rss_kb"]["harness_hwm"]
    long_peak = figures["peak_rss_kb"]["harness_hwm"]
    print(f"harness peak resident set (VmHWM): first leg (749 s) {short_peak} kB, "
          f"3 h {long_peak} kB")
    assert long_peak - short_peak < HARNESS_PEAK_MARGIN_KB, \
        f"the harness peaked at {long_peak} kB for 3 h, {short_peak} kB for one leg"
