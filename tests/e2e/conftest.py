"""End-to-end tests run the built binaries (the ``built`` fixture of tests/conftest.py):
they are skipped, saying why, if not built."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCENARIOS = REPO / "vectors" / "scenarios"


@pytest.fixture(scope="session")
def nominal_runs(built, tmp_path_factory):
    """The nominal scenario run twice into separate folders: (exit codes, folders)."""
    from odosil.cli import main
    base = tmp_path_factory.mktemp("nominal")
    outs = [base / "first", base / "second"]
    codes = [main(["run", str(SCENARIOS / "nominal.yaml"), "--out", str(o)]) for o in outs]
    return codes, outs
