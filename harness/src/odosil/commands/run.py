"""``odosil run``: one scenario (or one run of a campaign or a search) run, scored and
reported (odosil.pipeline.run.run_scenario); the verdict per algorithm printed."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from odosil import scoring
from odosil.campaign.plan import find_run, load_campaign
from odosil.errors import EXIT_BAD_INPUT
from odosil.falsify import rerun_scenario
from odosil.pipeline.run import exit_code, progress_stream, run_scenario
from odosil.pipeline.transport import url_problem
from odosil.replay.export import export_run
from odosil.report.pdf import find_chromium, write_pdf
from odosil.scenario.model import load_scenario

__all__ = ["command"]


def _exporter(fmt: str | None, pdf: bool = False):
    """``odosil run --export-can FORMAT``: what writes DIR/export/ (the run as a CAN log);
    ``--pdf``: DIR/record.pdf (the report with the run record, printed by Chromium)."""
    if fmt is None and not pdf:
        return None
    if pdf:
        find_chromium()  # missing: exit 2 before the run

    def export(folder: Path) -> None:
        if fmt is not None:
            export_run(folder, fmt)
        if pdf:
            write_pdf(folder / "report.html", folder / "record.pdf")
    return export


def command(args: argparse.Namespace) -> int:
    rerun = None
    if args.falsify is not None:
        if args.run_id is None or args.scenario is not None or args.campaign is not None:
            print("odosil run: give either SCENARIO, --campaign FILE with --run-id ID, or "
                  "--falsify DIR with --run-id ID", file=sys.stderr)
            return EXIT_BAD_INPUT
        sc = load_scenario(rerun_scenario(args.falsify, args.run_id))
        rerun = f"odosil run --falsify {args.falsify} --run-id {args.run_id} --out DIR"
    elif args.campaign is not None or args.run_id is not None:
        if args.campaign is None or args.run_id is None or args.scenario is not None:
            print("odosil run: give either SCENARIO, or --campaign FILE with --run-id ID",
                  file=sys.stderr)
            return EXIT_BAD_INPUT
        sc = find_run(load_campaign(args.campaign), args.run_id).load()
    elif args.scenario is None:
        print("odosil run: SCENARIO (or --campaign FILE --run-id ID) is required",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    else:
        sc = load_scenario(args.scenario)
    if args.lcm_url is not None:
        why = url_problem(args.lcm_url)
        if why is None and args.transport != "udpm":
            why = "expected together with --transport udpm"
        if why is not None:
            print(f"odosil run: --lcm-url: {why}, got {args.lcm_url!r}", file=sys.stderr)
            return EXIT_BAD_INPUT
    result = run_scenario(sc, Path(args.out), progress=progress_stream(args.progress),
                          timeout_s=args.timeout, export=_exporter(args.export_can, args.pdf),
                          transport=args.transport, keep_streams=args.keep_streams,
                          lcm_url=args.lcm_url,
                          rerun=rerun or (f"odosil run --campaign {args.campaign} --run-id "
                                          f"{args.run_id} --out DIR" if args.campaign is not None
                                          else f"odosil run {args.scenario} --out DIR"))
    expected = result.get("expected") or {}
    for r in result["results"]:
        algo = r.get("algorithm", "?")
        exp = expected.get(algo) or {}
        note = f" ({scoring.expectation_text(exp)})" if exp.get("declared") or \
            (exp and not exp["as_expected"]) else ""
        print(f"{sc.name}.{algo}: {'PASS' if r.get('pass') else 'FAIL'}{note}")
        if not r.get("pass") and "speed" in r:
            # each failing figure with its value, its limit and its clause
            for fid in scoring.failed_figures(r):
                print(f"  {scoring.failure_message(fid, scoring.figure_value(r, fid))}")
    verdict = "PASS" if result["pass"] else "FAIL"
    if any(e.get("declared") for e in expected.values()):
        verdict += (", as expected" if result.get("as_expected") else
                    ", DIFFERS from the expected verdict")
    print(f"{verdict}: results in {args.out}")
    return exit_code(result)
