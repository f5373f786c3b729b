"""``odosil campaign``: a campaign run on local workers or a Dask cluster
(odosil.campaign.plan.run_campaign); counts, errors and unexpected verdicts printed; how to
resume an interrupted one."""

from __future__ import annotations

import argparse
import shlex
import sqlite3
import sys
from pathlib import Path

from odosil import scoring
from odosil.campaign.plan import campaign_exit_code, load_campaign, run_campaign
from odosil.campaign.store import STORE_NAME
from odosil.errors import EXIT_BAD_INPUT, Terminated

__all__ = ["command"]


def command(args: argparse.Namespace) -> int:
    if args.workers is not None and args.workers < 1:
        print(f"odosil campaign: --workers: expected an integer >= 1, got {args.workers}",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.timeout is not None and not args.timeout > 0:
        print(f"odosil campaign: --timeout: expected a number of seconds > 0, got "
              f"{args.timeout}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.retry_errors and not args.resume:
        print("odosil campaign: --retry-errors: expected together with --resume",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    camp = load_campaign(args.campaign)
    try:
        summary = run_campaign(camp, Path(args.out), workers=args.workers, progress=sys.stderr,
                               timeout_s=args.timeout, resume=args.resume,
                               scheduler=args.scheduler, retry_errors=args.retry_errors,
                               keep_streams=args.keep_streams, run_report=args.run_reports)
    except (KeyboardInterrupt, Terminated):
        _say_how_to_resume(args, len(camp.runs))
        raise
    c = summary["counts"]
    print(f"{camp.name}: {c['runs']} runs, {c['passed']} passed, {c['failed']} failed, "
          f"{c['errors']} errors: results in {args.out}")
    declared = False
    for rec in summary["runs"]:
        if rec["status"] == "error":
            first = (rec["error"] or "").splitlines()[0] if rec["error"] else ""
            print(f"  {rec['id']}: error: {first}")
            continue
        for algo, exp in (rec.get("expected") or {}).items():
            declared = declared or exp.get("declared", False)
            if exp.get("declared") or not exp.get("as_expected", True):
                print(f"  {rec['id']}.{algo}: {exp['actual'].upper()} "
                      f"({scoring.expectation_text(exp)})")
    unexpected = summary.get("unexpected") or []
    if unexpected:
        print(f"{camp.name}: {len(unexpected)} run(s) DIFFER from the expected verdict: "
              + ", ".join(unexpected[:10]) + (" ..." if len(unexpected) > 10 else ""))
    elif declared and not c["errors"]:
        print(f"{camp.name}: every verdict as expected")
    return campaign_exit_code(summary)


def _say_how_to_resume(args: argparse.Namespace, n_runs: int) -> None:
    """An interrupted campaign: how many runs its store kept, and the command that goes on
    from there (issue #17)."""
    store = Path(args.out) / STORE_NAME
    if not store.is_file():
        print(f"odosil campaign: no run was kept (no {store} yet)", file=sys.stderr)
        return
    try:
        with sqlite3.connect(f"file:{store}?mode=ro", uri=True) as conn:
            kept = f"{conn.execute('SELECT COUNT(*) FROM runs').fetchone()[0]} of {n_runs}"
    except sqlite3.Error:
        kept = f"? of {n_runs}"
    cmd = ["odosil", "campaign", str(args.campaign), "--out", str(args.out), "--resume"]
    for flag, value in (("--workers", args.workers), ("--scheduler", args.scheduler),
                        ("--timeout", args.timeout)):
        if value is not None:
            cmd += [flag, str(value)]
    for flag, value in (("--keep-streams", args.keep_streams), ("--run-reports", args.run_reports)):
        if value != "failed":
            cmd += [flag, str(value)]
    print(f"odosil campaign: {kept} runs kept in {store}; resume with: {shlex.join(cmd)}",
          file=sys.stderr)
