"""A warm worker SIGKILLed (the OOM killer, an operator) in the middle of a run (issue
#20, item 8): the run is recorded as an error, its process group (run child, plant,
runner) is ended and its staging folder runs/.ID.partial-PID removed then, not left
until the next campaign starts; the campaign goes on with the other runs."""

from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest
import yaml

from test_stop_signals import _scenario, _stat, _stored, descendants, odosil, \
    reap_started, running, survivors, wait_for  # noqa: F401 - reap_started: the fixture


@pytest.mark.e2e
@pytest.mark.slow
def test_a_run_whose_worker_is_killed_is_an_error_and_leaves_no_staging_folder(
        built, tmp_path):
    long = _scenario(tmp_path, "long-hold", 5000)
    short = _scenario(tmp_path, "short-hold", 5)
    camp = tmp_path / "camp.yaml"
    camp.write_text(yaml.safe_dump({"name": "killed-worker", "seed": 1, "runs": [
        {"id": "a-long", "scenario": long.name},
        {"id": "b-short", "scenario": short.name}]}, sort_keys=False))
    out = tmp_path / "out"
    proc = odosil("campaign", str(camp), "--out", str(out), "--workers", "1")

    def staging() -> list[Path]:
        runs = out / "runs"
        return [p for p in runs.iterdir() if p.name.startswith(".a-long.partial-")] \
            if runs.is_dir() else []
    wait_for("the long run's plant and runner",
             lambda: staging() and running(proc, "odosil-plant", "odosil-fw-runne",
                                           every=True)(), proc)
    (folder,) = staging()
    child = int(folder.name.rsplit("-", 1)[1])
    worker = _stat(child)[0]
    run_group = {pid: st for pid, st in descendants(proc.pid).items()
                 if pid == child or st[0] == child}
    assert len(run_group) == 3, run_group      # the run's child, its plant and runner
    os.kill(worker, signal.SIGKILL)

    stdout, err = proc.communicate(timeout=120)
    assert proc.returncode == 3, err.decode()[-2000:]  # a run in error: a bench error
    assert _stored(out) == {"a-long": "error", "b-short": "passed"}
    assert "a-long: error: the warm worker running it died" in stdout.decode()
    left = [p.name for p in (out / "runs").iterdir() if p.name.startswith(".")]
    assert left == [], f"left behind by the killed worker's run: {left}"
    assert survivors(run_group, {child}) == []


def test_a_stop_removes_the_staging_folders_of_runs_that_have_ended_and_keeps_live_ones(tmp_path):
    """After a stop the engine sweeps `runs/.ID.partial-PID`: a run forked just before the
    stop, its pid not yet told to the caller, has nobody else to remove it (seen once under
    load: SIGTERM to a 2-worker campaign left `.c-long.partial-PID`). A folder whose process
    still lives is not touched, nor one of another run."""
    import subprocess as sp
    from odosil.campaign import engines
    runs = tmp_path / "runs"
    runs.mkdir()
    gone = sp.Popen(["true"])
    gone.wait()
    dead = runs / f".c-long.partial-{gone.pid}"
    live = runs / f".c-long.partial-{os.getpid()}"
    other = runs / f".b-long.partial-{gone.pid}"
    for d in (dead, live, other):
        (d / "logs").mkdir(parents=True)
    engines._sweep_staging([{"id": "c-long", "runs_dir": str(runs)}], wait_s=0.2)
    assert not dead.exists()
    assert live.is_dir() and other.is_dir()


def test_an_interrupted_campaign_says_how_many_runs_it_kept_and_the_command_that_resumes(
        tmp_path, monkeypatch, capsys):
    """Issue #17: Ctrl-C (or SIGTERM) during a campaign prints how many runs its store kept
    and the exact command that goes on from there; the exit code is the signal's."""
    import sqlite3
    from odosil.cli import main
    from odosil.campaign.store import CampaignStore
    camp_file = tmp_path / "camp.yaml"
    nominal = Path(__file__).resolve().parents[2] / "vectors" / "golden" / "nominal" / "scenario.yaml"
    camp_file.write_text(yaml.safe_dump({"name": "c", "seed": 1, "runs": [
        {"id": f"r{i}", "scenario": str(nominal)} for i in range(3)]}), encoding="utf-8")
    out = tmp_path / "out"

    def interrupted(camp, out_dir, **kw):
        out_dir.mkdir(parents=True, exist_ok=True)
        with CampaignStore(out_dir, fresh=True) as store:
            store.commit_run("r0", "sha", 1, {"id": "r0", "status": "passed"}, "", 1.0, 1.0)
        raise KeyboardInterrupt
    monkeypatch.setattr("odosil.commands.campaign.run_campaign", interrupted)  # the command calls it
    code = main(["campaign", str(camp_file), "--out", str(out), "--workers", "2"])
    err = capsys.readouterr().err
    assert code == 128 + 2
    assert f"1 of 3 runs kept in {out / 'campaign.sqlite'}" in err
    assert f"resume with: odosil campaign {camp_file} --out {out} --resume --workers 2" in err
    with sqlite3.connect(out / "campaign.sqlite") as conn:  # the store is left as it was
        assert conn.execute("SELECT COUNT(*) FROM runs").fetchone()[0] == 1
