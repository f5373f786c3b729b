"""``odosil vectors check|bless``: the golden vectors replayed bit for bit, or re-recorded
(odosil.vectors.golden)."""

from __future__ import annotations

import argparse
import sys

from odosil.errors import EXIT_BAD_INPUT
from odosil.vectors import golden as vectors

__all__ = ["command"]


def command(args: argparse.Namespace) -> int:
    if args.action == "check":
        return vectors.check(args.names or None, target=args.target)
    if not args.names:
        print("odosil vectors bless: name the vectors to re-record", file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.reason is None:
        print("odosil vectors bless: --reason TEXT is required", file=sys.stderr)
        return EXIT_BAD_INPUT
    for name in args.names:
        vectors.bless(name, args.reason, args.date)
    return 0
