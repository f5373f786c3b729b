"""One campaign (or search) per output folder (issue #20, item 6): a second `odosil
campaign` on a folder that another one is using, fresh or `--resume`, and a second
`odosil falsify` on a search in progress, are refused with exit 2 and a message naming
the holder (pid, host, command); they change nothing in the folder."""

from __future__ import annotations

import json
import signal
import socket
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from test_stop_signals import DATA, _scenario, _stored, odosil, reap_started, running, \
    stop_and_check, wait_for  # noqa: F401 - reap_started: the fixture, used here too


def _second(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "odosil.cli", *args], capture_output=True,
                          text=True, timeout=120)


def _names_holder(stderr: str, holder: subprocess.Popen, folder: Path, command: str) -> None:
    assert f"{folder}: expected a folder that no other odosil command is using" in stderr, \
        stderr
    assert f"pid {holder.pid} on host {socket.gethostname()}" in stderr, stderr
    assert f"-m odosil.cli {command}" in stderr, stderr


@pytest.mark.e2e
@pytest.mark.slow
def test_a_second_campaign_on_a_folder_in_use_is_refused_naming_the_holder(built, tmp_path):
    short = _scenario(tmp_path, "short-hold", 5)
    long = _scenario(tmp_path, "long-hold", 5000)
    camp = tmp_path / "camp.yaml"
    camp.write_text(yaml.safe_dump({"name": "lock", "seed": 1, "runs": [
        {"id": "a-short", "scenario": short.name},
        {"id": "b-long", "scenario": long.name}]}, sort_keys=False))
    out = tmp_path / "out"
    first = odosil("campaign", str(camp), "--out", str(out), "--workers", "1")

    def mid_run():
        procs = running(first, "odosil-plant", "odosil-fw-runne", every=True)()
        return procs if procs and _stored(out).get("a-short") else None
    wait_for("the first run stored and the second running", mid_run, first)

    def listing() -> list[Path]:  # but the files of the holder's run in progress
        return sorted(p.relative_to(out) for p in out.rglob("*")
                      if not any(part.startswith(".b-long.partial-")
                                 for part in p.relative_to(out).parts))
    files = listing()
    summary = (out / "campaign.json").read_bytes()

    # each would delete the store (fresh) or run the runs again (resume); a bounded
    # --timeout so that, without the lock, it ends (with exit 1) instead of running on
    for extra in ([], ["--resume"], ["--resume", "--retry-errors"]):
        done = _second("campaign", str(camp), "--out", str(out), "--workers", "1",
                       "--timeout", "5", *extra)
        assert done.returncode == 2, (extra, done.returncode, done.stderr[-2000:])
        _names_holder(done.stderr, first, out, "campaign")
        assert "nothing (required key)" not in done.stderr
        assert _stored(out) == {"a-short": "passed"}, extra
        assert (out / "runs" / "a-short" / "result.json").is_file()
        assert (out / "campaign.json").read_bytes() == summary
        assert [p for p in listing() if p not in files] == [], "the refused campaign wrote"
    # the first goes on undisturbed
    assert running(first, "odosil-plant")()
    assert first.poll() is None
    before = running(first, "odosil-plant")()
    stop_and_check(first, before, signal.SIGTERM)

    # and once it has ended, the folder is free: a --resume goes on from its store
    over = yaml.safe_load(camp.read_text())
    over["runs"][1]["overrides"] = {"driver.phases.0.until.duration_s": 2}
    camp.write_text(yaml.safe_dump(over, sort_keys=False))
    done = _second("campaign", str(camp), "--out", str(out), "--resume", "--workers", "1")
    assert done.returncode == 0, done.stderr[-2000:]
    assert _stored(out) == {"a-short": "passed", "b-long": "passed"}


@pytest.mark.e2e
@pytest.mark.slow
def test_a_second_falsify_on_a_search_in_progress_is_refused_naming_the_holder(
        built, tmp_path):
    data = yaml.safe_load((DATA / "space-planted.yaml").read_text())
    data["shrink"] = {"max_counterexamples": 0, "budget": 0}
    space = tmp_path / "space.yaml"
    space.write_text(yaml.safe_dump(data, sort_keys=False))
    out = tmp_path / "search"
    args = ["falsify", str(space), "--budget", "40", "--workers", "1", "--out", str(out)]
    first = odosil(*args)
    wait_for("a run stored", lambda: len(_stored(out)) >= 1, first)
    for extra in ([], ["--resume"]):
        stored = set(_stored(out))
        done = _second(*args, *extra)
        assert done.returncode == 2, (extra, done.returncode, done.stderr[-2000:])
        _names_holder(done.stderr, first, out, "falsify")
        assert stored <= set(_stored(out)), "the refused search dropped stored runs"
        assert json.loads((out / "falsify.json").read_text())["seed"] == data["seed"]
    assert first.poll() is None
    before = running(first, "odosil-plant", "odosil-fw-runne")() or {}
    stop_and_check(first, before, signal.SIGTERM)
