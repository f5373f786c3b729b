"""``odosil falsify``: a search of a scenario space for a safe-interval violation
(odosil.falsify.falsify), or a counterexample promoted to a golden vector."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from odosil import falsify as F
from odosil.errors import EXIT_BAD_INPUT

__all__ = ["command"]


def command(args: argparse.Namespace) -> int:
    if args.promote is not None:
        if args.space is not None or args.budget is not None:
            print("odosil falsify --promote ID --out DIR: no SPACE and no --budget",
                  file=sys.stderr)
            return EXIT_BAD_INPUT
        manifest = F.promote(args.out, args.promote, name=args.name, reason=args.reason)
        print(f"promoted {args.promote} to vectors/golden/{manifest['vector']}")
        return 0
    if args.space is None or args.budget is None:
        print("odosil falsify: SPACE and --budget N are required (or --promote ID)",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    for what, value, ok in (("--budget", args.budget, args.budget >= 1),
                            ("--workers", args.workers, args.workers is None or args.workers >= 1),
                            ("--timeout", args.timeout, args.timeout is None or args.timeout > 0),
                            ("--seed", args.seed, args.seed is None or args.seed >= 0)):
        if not ok:
            print(f"odosil falsify: {what}: expected a positive number, got {value}",
                  file=sys.stderr)
            return EXIT_BAD_INPUT
    if args.workers is not None and args.scheduler is not None:
        print("odosil falsify: --workers or --scheduler, not both", file=sys.stderr)
        return EXIT_BAD_INPUT
    summary = F.falsify(args.space, Path(args.out), args.budget, workers=args.workers,
                        scheduler=args.scheduler, timeout_s=args.timeout, resume=args.resume,
                        seed=args.seed, progress=sys.stderr, objective=args.objective)
    c = summary["counts"]
    print(f"{summary['space']}: {c['runs']} runs ({c['random']} random, {c['guided']} "
          f"guided), {c['errors']} errors, {c['violating_runs']} violating runs "
          f"({', '.join(f'{k} {v}' for k, v in c['violations'].items() if v) or 'none'}); "
          f"best robustness {summary['best']['objective'] if summary['best'] else None}: "
          f"results in {args.out}")
    for cx in summary["counterexamples"]:
        fv = cx.get("first_violation") or {}
        print(f"  counterexample {cx['id']} ({cx['property']}, found after "
              f"{cx['found_after_runs']} runs, {cx['shrink_runs']} shrink runs): "
              f"{cx['scenario']}, first violating cycle {fv.get('cycle')} at t = "
              f"{fv.get('t_s')} s")
    return F.exit_code(summary)
