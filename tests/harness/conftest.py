"""Shared helpers of the harness tests: a small valid scenario to mutate."""

from __future__ import annotations

import copy
import os
from pathlib import Path

import pytest
import yaml

# A complete, valid scenario: each malformed-scenario test breaks one thing in it.
BASE_SCENARIO = {
    "name": "unit",
    "seed": 7,
    "max_duration_s": 120,
    "vehicle": {"preset": "hs-bobo"},
    "train": {"trailing_mass_kg": 100000},
    "track": {"length_m": 3000,
              "gradient": [{"from_m": 0, "permille": 0}, {"from_m": 1000, "permille": 5}],
              "adhesion": [{"from_m": 0, "mu": 0.3}, {"from_m": 1500, "mu": 0.08}]},
    "driver": {"initial_speed_kmh": 0,
               "phases": [{"mode": "traction", "effort": 0.5, "until": {"speed_kmh": 80}},
                          {"mode": "brake", "demand": 0.5, "until": {"standstill": True}}]},
    "sensors": {"tachometers": [{"wheelset": 0, "pulses_per_rev": 100},
                                {"wheelset": 3, "pulses_per_rev": 100}]},
    "firmware": {"algorithms": ["scmt"]},
}

DATA = Path(__file__).parent / "data"


@pytest.fixture
def base_scenario() -> dict:
    return copy.deepcopy(BASE_SCENARIO)


@pytest.fixture
def write_scenario(tmp_path: Path):
    """write_scenario(data or text, name) -> path of a scenario file in tmp_path."""
    def write(data, name: str = "scenario.yaml") -> Path:
        path = tmp_path / name
        text = data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False)
        path.write_text(text, encoding="utf-8")
        return path
    return write


@pytest.fixture(scope="module")
def runner():
    """Path of the built odosil-fw-runner (a failure under ODOSIL_REQUIRE_BUILD=1, else a skip)."""
    from odosil import paths
    from odosil.errors import NotBuiltError
    try:
        return str(paths.binary(paths.FW_RUNNER))
    except NotBuiltError as exc:
        if os.environ.get("ODOSIL_REQUIRE_BUILD") == "1":
            pytest.fail(f"ODOSIL_REQUIRE_BUILD=1 but the runner is not built: {exc}")
        pytest.skip(f"runner not built: {exc}")
