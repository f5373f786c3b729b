"""A damaged campaign.sqlite (issue #20, item 7): garbage, an empty file, a truncated
file or a damaged write-ahead log is found when the store is opened, named with what was
found and how to recover, refused with exit 2 and nothing changed; completed runs are
never discarded in silence: a store that lacks them (moved aside as the message says, or
killed between a run's folder and its row) gets them back from their run folders, and
they do not run again."""

from __future__ import annotations

import json
import os
import shutil
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from test_stop_signals import _scenario

RUN_IDS = ["a", "b", "c"]


def _campaign(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "odosil.cli", "campaign", *args],
                          capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def finished(built, tmp_path_factory) -> tuple[Path, Path]:
    """(campaign file, folder of the campaign run to its end)."""
    tmp = tmp_path_factory.mktemp("store-damage")
    short = _scenario(tmp, "short-hold", 3)
    camp = tmp / "camp.yaml"
    camp.write_text(yaml.safe_dump({"name": "damage", "seed": 4, "runs": [
        {"id": "a", "scenario": short.name},
        {"id": "b", "scenario": short.name, "overrides": {"seed": 11}},
        {"id": "c", "scenario": short.name,
         "overrides": {"driver.phases.0.until.duration_s": 2}}]}, sort_keys=False))
    out = tmp / "done"
    done = _campaign(str(camp), "--out", str(out), "--workers", "2")
    assert done.returncode == 0, done.stderr[-2000:]
    return camp, out


def _copy(finished, tmp_path: Path) -> Path:
    out = tmp_path / "out"
    shutil.copytree(finished[1], out)
    return out


def _results_mtimes(out: Path) -> dict[str, int]:
    return {rid: (out / "runs" / rid / "result.json").stat().st_mtime_ns for rid in RUN_IDS}


def _listing(out: Path) -> dict[str, bytes]:
    return {str(p.relative_to(out)): p.read_bytes() for p in sorted(out.rglob("*"))
            if p.is_file()}


def _wal_store(out: Path) -> None:
    """Replace the store by the same rows as a killed campaign leaves them: every run
    committed in the write-ahead log, none checkpointed into the database file yet."""
    db = out / "campaign.sqlite"
    code = f"""
import os, sqlite3
src = sqlite3.connect({str(db)!r})
tables = [r[0] for r in src.execute("SELECT sql FROM sqlite_master WHERE type = 'table'")]
meta = src.execute("SELECT * FROM meta").fetchall()
rows = src.execute("SELECT * FROM runs ORDER BY finished").fetchall()
src.close()
os.unlink({str(db)!r})
c = sqlite3.connect({str(db)!r}, isolation_level=None)
c.execute("PRAGMA journal_mode=WAL")
c.execute("PRAGMA wal_autocheckpoint=0")
for sql in tables:
    c.execute(sql)
c.executemany("INSERT INTO meta VALUES (?, ?)", meta)
for r in rows:
    c.execute("BEGIN")
    c.execute("INSERT INTO runs VALUES (" + ", ".join("?" * len(r)) + ")", r)
    c.execute("COMMIT")
os._exit(0)
"""
    subprocess.run([sys.executable, "-c", code], check=True, timeout=60)
    assert (out / "campaign.sqlite-wal").stat().st_size > 3 * 4096


def _damage(out: Path, kind: str) -> None:
    db = out / "campaign.sqlite"
    if kind == "garbage":
        db.write_bytes(bytes(range(256)) * 40)
    elif kind == "empty":
        db.write_bytes(b"")
    elif kind == "truncated":
        with open(db, "r+b") as fh:
            fh.truncate(db.stat().st_size // 2)
    elif kind == "wal-damaged":
        _wal_store(out)
        wal = out / "campaign.sqlite-wal"
        data = bytearray(wal.read_bytes())
        data[32 + (24 + 4096) * 2 + 24 + 100] ^= 0xFF   # inside the third frame's page
        wal.write_bytes(bytes(data))
    else:  # pragma: no cover
        raise ValueError(kind)


@pytest.mark.e2e
@pytest.mark.slow
@pytest.mark.parametrize("kind, found", [
    ("garbage", "not an SQLite database"),
    ("empty", "an empty file (0 bytes)"),
    ("truncated", "database disk image is malformed"),
    ("wal-damaged", "write-ahead log campaign.sqlite-wal is damaged"),
])
def test_a_damaged_store_is_refused_saying_what_was_found_and_how_to_recover(
        finished, tmp_path, kind, found):
    camp, _ = finished
    out = _copy(finished, tmp_path)
    _damage(out, kind)
    before, mtimes = _listing(out), _results_mtimes(out)

    done = _campaign(str(camp), "--out", str(out), "--resume", "--workers", "1")
    assert done.returncode == 2, (done.returncode, done.stderr[-2000:])
    line = done.stderr.strip()
    assert "Traceback" not in line
    assert line.startswith(f"{out / 'campaign.sqlite'}: expected an intact odosil store"), line
    assert found in line, line
    assert f"3 completed run folders are in {out / 'runs'}" in line, line
    assert f"mv {out / 'campaign.sqlite'} {out / 'campaign.sqlite'}.damaged" in line, line
    assert _listing(out) == before, "the refused campaign changed the folder"

    # recovery as the message says: the store moved aside, then --resume rebuilds it
    # from the run folders; nothing runs again, and the summary is the same
    for name in ("campaign.sqlite", "campaign.sqlite-wal", "campaign.sqlite-shm"):
        if (out / name).exists():
            os.replace(out / name, out / f"{name}.damaged")
    done = _campaign(str(camp), "--out", str(out), "--resume", "--workers", "1")
    assert done.returncode == 0, done.stderr[-2000:]
    assert "lacked 3 completed run(s)" in done.stderr and "a, b, c" in done.stderr, done.stderr
    assert _results_mtimes(out) == mtimes, "a completed run ran again"
    assert (out / "summary.json").read_bytes() == (finished[1] / "summary.json").read_bytes()


@pytest.mark.e2e
@pytest.mark.slow
def test_runs_missing_from_a_sound_store_are_recorded_from_their_folders_not_run_again(
        finished, tmp_path):
    """A campaign killed after a run's folder was committed and before its row was (or
    whose write-ahead log SQLite dropped): --resume does not run those runs again."""
    camp, _ = finished
    out = _copy(finished, tmp_path)
    with sqlite3.connect(out / "campaign.sqlite") as conn:
        conn.execute("DELETE FROM runs WHERE id IN ('a', 'c')")
    mtimes = _results_mtimes(out)
    done = _campaign(str(camp), "--out", str(out), "--resume", "--workers", "1")
    assert done.returncode == 0, done.stderr[-2000:]
    assert "lacked 2 completed run(s)" in done.stderr and ": a, c" in done.stderr, done.stderr
    assert _results_mtimes(out) == mtimes, "a completed run ran again"
    assert (out / "summary.json").read_bytes() == (finished[1] / "summary.json").read_bytes()
    with sqlite3.connect(out / "campaign.sqlite") as conn:
        assert sorted(r for (r,) in conn.execute("SELECT id FROM runs")) == RUN_IDS
    summary = json.loads((out / "summary.json").read_text())
    assert summary["counts"] == {"runs": 3, "passed": 3, "failed": 0, "errors": 0}
