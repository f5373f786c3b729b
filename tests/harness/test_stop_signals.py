"""SIGTERM and SIGHUP (what `timeout`, systemd and CI runners send; a closed terminal)
end `odosil run`, `campaign`, `replay` and `falsify` as SIGINT does (issue #20, item 5):
no process the command started survives it, no staging folder is left, the exit code is
128 + the signal (README.md, "Exit codes"), and a campaign's or a search's store can be
resumed afterwards.

Each test starts the command in a session of its own, waits (on a condition, with a
deadline) until it is mid-run, with its odosil-plant or odosil-fw-runner running, takes
the set of its descendants from /proc, sends the signal and checks that none of them is
left once the command has exited."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

import importlib.util

# the shared valid scenario of tests/harness/conftest.py, loaded by path: "conftest" is
# ambiguous when tests/e2e is collected in the same session
_spec = importlib.util.spec_from_file_location("odosil_harness_conftest",
                                               Path(__file__).with_name("conftest.py"))
_conftest = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_conftest)
BASE_SCENARIO = _conftest.BASE_SCENARIO

DATA = Path(__file__).parent / "data"
WAIT_S = 120.0


# ---- processes, from /proc ------------------------------------------------------------
def _stat(pid: int) -> tuple[int, str, str, int, int] | None:
    """(ppid, comm, state, session, start time) of a live process, or None."""
    try:
        with open(f"/proc/{pid}/stat", "rb") as fh:
            raw = fh.read()
    except OSError:
        return None
    comm = raw[raw.index(b"(") + 1:raw.rindex(b")")].decode(errors="replace")
    rest = raw[raw.rindex(b")") + 2:].split()
    return int(rest[1]), comm, rest[0].decode(), int(rest[3]), int(rest[19])


def _all() -> dict[int, tuple]:
    out = {}
    for name in os.listdir("/proc"):
        if name.isdigit():
            st = _stat(int(name))
            if st is not None:
                out[int(name)] = st
    return out


def descendants(root: int) -> dict[int, tuple]:
    """Every live descendant of ``root`` (by parent pid), with its stat."""
    procs = _all()
    children: dict[int, list[int]] = {}
    for pid, st in procs.items():
        children.setdefault(st[0], []).append(pid)
    found, todo = {}, [root]
    while todo:
        for child in children.get(todo.pop(), []):
            if child not in found:
                found[child] = procs[child]
                todo.append(child)
    return found


def survivors(before: dict[int, tuple], sessions: set[int]) -> list[str]:
    """Processes of ``before`` still running (same pid and start time, not a zombie),
    and any process left in one of ``sessions``."""
    left = []
    for pid, st in _all().items():
        if st[2] == "Z":
            continue
        if (pid in before and before[pid][4] == st[4]) or st[3] in sessions:
            left.append(f"{pid} {st[1]} (parent {st[0]}, session {st[3]})")
    return left


_STARTED: list[subprocess.Popen] = []


@pytest.fixture(autouse=True)
def reap_started():
    """After each test: SIGKILL the session of every command it started that still runs
    (a failed test must not leave a long run behind)."""
    yield
    while _STARTED:
        proc = _STARTED.pop()
        if proc.poll() is None:
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            proc.communicate()


def odosil(*args: str, **kw) -> subprocess.Popen:
    """``python -m odosil.cli ARGS`` (of the odosil on PYTHONPATH), in a session of its
    own."""
    proc = subprocess.Popen([sys.executable, "-m", "odosil.cli", *args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True, **kw)
    _STARTED.append(proc)
    return proc


def wait_for(what: str, condition, proc: subprocess.Popen, deadline_s: float = WAIT_S):
    """Poll ``condition()`` until it returns something true; fails if ``proc`` ends or
    the deadline passes first."""
    deadline = time.monotonic() + deadline_s
    while time.monotonic() < deadline:
        got = condition()
        if got:
            return got
        if proc.poll() is not None:
            out, err = proc.communicate()
            pytest.fail(f"the command ended ({proc.returncode}) before {what}:\n"
                        f"{err.decode()[-2000:]}")
        time.sleep(0.01)
    proc.kill()
    pytest.fail(f"no {what} within {deadline_s} s")


def running(proc: subprocess.Popen, *names: str, every: bool = False):
    """The command's descendants if one of them (``every``: each) is a live process
    named one of ``names``."""
    def check():
        procs = descendants(proc.pid)
        live = {st[1] for st in procs.values() if st[2] != "Z"}
        if (all if every else any)(name in live for name in names):
            return procs
        return None
    return check


def stop_and_check(proc: subprocess.Popen, before: dict[int, tuple], sig: int) -> str:
    """Send ``sig``; the command exits 128 + sig within a minute, and nothing it started
    is left. Returns its stderr."""
    proc.send_signal(sig)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise
    text = err.decode()
    assert proc.returncode == 128 + sig, (proc.returncode, text[-3000:])
    assert f"stopped by {signal.Signals(sig).name}" in text, text[-2000:]
    sessions = {proc.pid} | {st[3] for st in before.values()}
    left = survivors(before, sessions)
    assert not left, f"still running after the command exited: {left}"
    return text


def partial_folders(*folders: Path) -> list[Path]:
    found = []
    for folder in folders:
        if folder.is_dir():
            found += [p for p in folder.rglob("*") if ".partial" in p.name]
    return found


def _scenario(tmp_path: Path, name: str, hold_s: float) -> Path:
    data = json.loads(json.dumps(BASE_SCENARIO))
    data["name"] = name
    data["max_duration_s"] = hold_s + 10
    data["driver"]["phases"] = [{"mode": "hold", "until": {"duration_s": hold_s}}]
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _stored(folder: Path) -> dict[str, str]:
    db = folder / "campaign.sqlite"
    if not db.is_file():
        return {}
    try:
        with sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=5) as conn:
            return dict(conn.execute("SELECT id, status FROM runs"))
    except sqlite3.OperationalError:
        return {}


# ---- the tests ------------------------------------------------------------------------
@pytest.mark.e2e
@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP])
def test_sigterm_and_sighup_stop_odosil_run_its_plant_runner_and_staging_folder(
        built, tmp_path, sig):
    scenario = _scenario(tmp_path, "long-hold", 5000)
    out = tmp_path / "out"
    proc = odosil("run", str(scenario), "--out", str(out))
    before = wait_for("the plant and the runner",
                      running(proc, "odosil-plant", "odosil-fw-runne", every=True), proc)
    stop_and_check(proc, before, sig)
    assert partial_folders(tmp_path) == []
    assert not out.exists()


@pytest.mark.e2e
@pytest.mark.slow
def test_sigterm_stops_odosil_campaign_its_workers_and_runs_and_the_store_resumes(
        built, tmp_path):
    short = _scenario(tmp_path, "short-hold", 5)
    long = _scenario(tmp_path, "long-hold", 5000)
    camp = {"name": "sig", "seed": 1, "runs": [
        {"id": "a-short", "scenario": short.name},   # runs first (run-id order)
        {"id": "b-long", "scenario": long.name},
        {"id": "c-long", "scenario": long.name}]}
    (tmp_path / "camp.yaml").write_text(yaml.safe_dump(camp, sort_keys=False))
    out = tmp_path / "out"
    proc = odosil("campaign", str(tmp_path / "camp.yaml"), "--out", str(out), "--workers", "2")

    def mid_run():
        procs = running(proc, "odosil-plant", "odosil-fw-runne", every=True)()
        return procs if procs and _stored(out).get("a-short") else None
    before = wait_for("the short run stored and a long one running", mid_run, proc)
    stop_and_check(proc, before, signal.SIGTERM)
    assert partial_folders(out) == []
    assert _stored(out) == {"a-short": "passed"}, "a run stopped by the signal was stored"
    short_result = (out / "runs" / "a-short" / "result.json").stat().st_mtime_ns

    # resumable: the stored run is kept, the others run (made short for the test)
    camp["runs"][1]["overrides"] = camp["runs"][2]["overrides"] = {
        "driver.phases.0.until.duration_s": 2}
    (tmp_path / "camp.yaml").write_text(yaml.safe_dump(camp, sort_keys=False))
    done = subprocess.run([sys.executable, "-m", "odosil.cli", "campaign",
                           str(tmp_path / "camp.yaml"), "--out", str(out), "--resume",
                           "--workers", "2"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "2/3 runs" in done.stderr.splitlines()[0], done.stderr[:500]
    assert "a-short" not in done.stderr, "the stored run ran again"
    assert _stored(out) == {"a-short": "passed", "b-long": "passed", "c-long": "passed"}
    assert (out / "runs" / "a-short" / "result.json").stat().st_mtime_ns == short_result


@pytest.mark.e2e
@pytest.mark.slow
def test_sigterm_stops_odosil_replay_its_runner_and_staging_folder(built, tmp_path):
    # a bench run's recording, long enough for the runner to be caught replaying it
    scenario = _scenario(tmp_path, "hold", 300)
    rec = tmp_path / "rec"
    done = subprocess.run([sys.executable, "-m", "odosil.cli", "run", str(scenario),
                           "--out", str(rec)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    out = tmp_path / "replayed"
    proc = odosil("replay", str(rec / "inputs.lcmlog"), "--params",
                  str(rec / "firmware.params"), "--out", str(out))
    before = wait_for("the runner", running(proc, "odosil-fw-runne"), proc)
    stop_and_check(proc, before, signal.SIGTERM)
    assert partial_folders(tmp_path) == []
    assert not out.exists()


@pytest.mark.e2e
@pytest.mark.slow
def test_sigterm_stops_odosil_falsify_its_workers_and_runs_and_the_search_resumes(
        built, tmp_path):
    data = yaml.safe_load((DATA / "space-planted.yaml").read_text())
    data["shrink"] = {"max_counterexamples": 0, "budget": 0}
    space = tmp_path / "space.yaml"
    space.write_text(yaml.safe_dump(data, sort_keys=False))
    out = tmp_path / "search"
    args = ["falsify", str(space), "--budget", "8", "--workers", "2", "--out", str(out)]
    proc = odosil(*args)

    def mid_run():
        procs = running(proc, "odosil-plant", "odosil-fw-runne")()
        return procs if procs and len(_stored(out)) >= 2 else None
    before = wait_for("two runs stored and one running", mid_run, proc)
    stop_and_check(proc, before, signal.SIGTERM)
    assert partial_folders(out) == []
    stored = _stored(out)
    assert 2 <= len(stored) < 8, stored
    assert "error" not in stored.values(), "a run stopped by the signal was stored"

    done = subprocess.run([sys.executable, "-m", "odosil.cli", *args, "--resume"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode in (0, 1), done.stderr[-3000:]
    assert done.stderr.splitlines()[0].startswith(f"falsify: {len(stored) + 1}/8 runs"), \
        done.stderr[:500]
    assert sorted(_stored(out)) == [f"r{n:06d}" for n in range(8)]
    assert json.loads((out / "summary.json").read_text())["counts"]["runs"] == 8


@pytest.mark.e2e
@pytest.mark.slow
def test_sigterm_to_a_dask_campaign_stops_the_runs_on_its_workers(built, tmp_path):
    """issue #20 item 5 on the Dask engine: the campaign's stop reaches the tasks through
    the scheduler (engines.run_task watches the campaign's distributed.Event): the run on
    the worker, its plant and runner, and its staging folder are gone within the stop's
    wait, and nothing is stored. Before, the task ran on to the end of its scenario after the
    campaign had exited, and then wrote its run folder into the campaign's folder."""
    distributed = pytest.importorskip("distributed")
    long = _scenario(tmp_path, "long-hold", 5000)
    camp = {"name": "sigdask", "seed": 1, "runs": [{"id": "a-long", "scenario": long.name}]}
    (tmp_path / "camp.yaml").write_text(yaml.safe_dump(camp, sort_keys=False))
    out = tmp_path / "out"
    me = os.getpid()

    def on_the_worker():
        procs = descendants(me)
        live = {st[1] for st in procs.values() if st[2] != "Z"}
        return procs if {"odosil-plant", "odosil-fw-runne"} <= live else None

    def run_processes():
        return [f"{pid} {st[1]}" for pid, st in descendants(me).items()
                if st[2] != "Z" and st[1] in ("odosil-plant", "odosil-fw-runne")]

    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        proc = odosil("campaign", str(tmp_path / "camp.yaml"), "--out", str(out),
                      "--scheduler", cluster.scheduler_address)
        wait_for("the run's plant and runner on the Dask worker", on_the_worker, proc)
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
        assert proc.returncode == 128 + signal.SIGTERM, err.decode()[-3000:]
        deadline = time.monotonic() + 15
        while run_processes() and time.monotonic() < deadline:
            time.sleep(0.1)
        assert run_processes() == [], "the run went on on the Dask worker"
        time.sleep(1.0)  # a task that went on would write its folder now
        assert partial_folders(out) == []
        assert not (out / "runs" / "a-long").exists()
        assert _stored(out) == {}
