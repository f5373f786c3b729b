"""``odosil validate``: the plant's validation suite and its report (odosil.validate)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from odosil.errors import EXIT_BAD_INPUT
from odosil.validate import run_validation, write_report

__all__ = ["command"]


def command(args: argparse.Namespace) -> int:
    try:
        checks = run_validation(args.checks)
    except FileNotFoundError as exc:
        print(f"odosil validate: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    report = write_report(checks, Path(args.out))
    for c in checks:
        print(f"{'PASS' if c.passed else 'FAIL'}  {c.name}: {c.measured}")
    failed = [c for c in checks if not c.passed]
    print(f"{len(checks) - len(failed)} of {len(checks)} checks passed; report: {report}")
    return 1 if failed else 0
