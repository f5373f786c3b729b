"""``odosil bench``: the bench's own speed figures (odosil.bench.run_benchmarks)."""

from __future__ import annotations

import argparse
from pathlib import Path

from odosil.bench import run_benchmarks

__all__ = ["command"]


def command(args: argparse.Namespace) -> int:
    run_benchmarks(args.names or None, Path(args.out))
    return 0
