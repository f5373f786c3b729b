"""Fixtures shared by the harness and end-to-end tests.

Tests that run the built binaries take ``built``: they are skipped, saying why, if the
bench is not built. scripts/test builds everything first and sets ODOSIL_REQUIRE_BUILD=1:
there a missing binary is a failure, never a silent skip."""

from __future__ import annotations

import os

import pytest


@pytest.fixture(scope="session")
def built():
    from odosil import paths
    from odosil.errors import NotBuiltError
    try:
        paths.binary(paths.PLANT)
        paths.binary(paths.FW_RUNNER)
        paths.lcmtypes_python_dir()
    except NotBuiltError as exc:
        if os.environ.get("ODOSIL_REQUIRE_BUILD") == "1":
            pytest.fail(f"ODOSIL_REQUIRE_BUILD=1 but the bench is not built: {exc}")
        pytest.skip(f"bench not built: {exc}")
