"""The ``odosil`` command line.

Exit status: 0 all passed, 1 a scored criterion failed, 2 bad input or usage (one line
per problem: ``FILE: KEY.PATH: expected ..., got ...``), a bench that is not built, or outputs that cannot be written (a read-only file system, a
parent that is a file, a full disk: one line naming the folder or file and why); 3 (run,
campaign) a bench error: a run the bench could not score (a process failed,
``max_duration_s`` before the driver's last phase, a wall-time limit), its logs kept in
DIR with error.json; a campaign with a run in error; 128 + N
when stopped by signal N: 130 SIGINT (Ctrl-C), 143 SIGTERM, 129 SIGHUP. The three are
handled alike: the command's child processes (plant, runner, warm workers and their runs)
are killed and reaped and its staging folders removed before it exits; a campaign's or a
search's store keeps every run that finished, for ``--resume``.
"""

from __future__ import annotations

import argparse
import shlex
import signal
import sqlite3
import sys
import threading
from pathlib import Path
from typing import Any

from odosil import __version__, falsify as F, paths, scoring
from odosil.bench import run_benchmarks
from odosil.campaign.plan import campaign_exit_code, find_run, load_campaign, run_campaign
from odosil.campaign.store import STORE_NAME
from odosil.errors import (EXIT_BAD_INPUT, EXIT_BENCH_ERROR, EXIT_FAILED, EXIT_SIGNAL_BASE,
    InputError, InputErrors, OdosilError, Terminated, os_error_text, stop_signal)
from odosil.falsify import rerun_scenario
from odosil.pipeline.run import exit_code, progress_stream, run_scenario
from odosil.pipeline.transport import url_problem
from odosil.reference import reference_markdown
from odosil.replay import field as replay_field, importers
from odosil.replay.export import export_run
from odosil.report.pdf import find_chromium, write_pdf
from odosil.replay.lcm_log import is_lcm_log, replay_lcm_log
from odosil.replay.recordings import format_of
from odosil.scenario.model import load_scenario
from odosil.validate import run_validation, write_report
from odosil.vectors import golden as vectors

# The commands whose bench errors (a run that could not be scored) exit EXIT_BENCH_ERROR.
BENCH_ERROR_COMMANDS = ("run", "campaign")

__all__ = ["build_parser", "BENCH_ERROR_COMMANDS", "STOP_SIGNALS", "install_stop_signals", "restore_signals", "main"]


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


def _cmd_run(args: argparse.Namespace) -> int:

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


def _not_an_lcm_log(path: Path, forced: str | None):
    """Without --mapping: what is wrong with a recording that is meant to be an LCM log
    (an ``.lcmlog`` name or ``--format lcmlog``, or no readable file at all), or None
    when it is another format (which needs --mapping)."""

    if not path.is_file():
        return InputError(path, "", "an existing recording", "no such file")
    with open(path, "rb") as fh:
        head = fh.read(4)
    if format_of(str(path), forced) != "lcmlog" and head:
        return None
    with open(path, "rb") as fh:
        zero = not any(fh.read(1 << 20))
    got = "an empty file" if not head else head.hex(" ") + \
        (" (all zero bytes)" if zero else "")
    return InputError(path, "byte 0", "an LCM log (sync word ed a1 da 01; another "
                      "format is replayed with --mapping)", got)


def _cmd_replay(args: argparse.Namespace) -> int:
    if args.list_importers:
        for name, ep in sorted(importers.available().items()):
            print(f"{name}: {getattr(ep.load(), 'description', '')}")
        return 0
    if args.recording and not args.mapping and args.out:
        if is_lcm_log(Path(args.recording)):  # a bench run's LCM log (lcm-logger, inputs.lcmlog)
            info = replay_lcm_log(Path(args.recording), Path(args.out),
                                  params=Path(args.params) if args.params else None,
                                  scenario=Path(args.scenario) if args.scenario else None,
                                  timeout_s=args.timeout)
            print(f"{info['cycles']} cycles replayed from {args.recording}: results in {args.out}")
            return 0
        not_lcm = _not_an_lcm_log(Path(args.recording), args.format)
        if not_lcm is not None:
            raise InputErrors([not_lcm])
    if not args.recording or not args.mapping or not args.out:
        print("odosil replay: RECORDING, --mapping and --out are required", file=sys.stderr)
        return EXIT_BAD_INPUT
    mapping = replay_field.load_mapping(args.mapping)
    info = replay_field.replay(Path(args.recording), mapping, Path(args.out),
                               forced_format=args.format, reference_csv=Path(args.reference) if args.reference else None,
                  timeout_s=args.timeout)
    for p in info["problems"]:
        print(f"{args.recording}: {p['where']}: {p['kind']}: {p['detail']}", file=sys.stderr)
    for g in info["unbridged_gaps"]:
        print(f"{args.recording}: {g['where']}: the firmware could not bridge the gap of "
              f"{g['sensor']} from {g['from_s']:.6f} s to {g['to_s']:.6f} s", file=sys.stderr)
    code = replay_field.exit_code(info)
    verdict = ("PASS" if info.get("pass") else "FAIL") if info["scored"] else \
        ("consistency report" if code == 0 else "FAIL")
    print(f"{verdict}: {info['summary']['cycles']} cycles replayed, results in {args.out}")
    return code


def _cmd_campaign(args: argparse.Namespace) -> int:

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


def _cmd_falsify(args: argparse.Namespace) -> int:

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


def _cmd_bench(args: argparse.Namespace) -> int:

    run_benchmarks(args.names or None, Path(args.out))
    return 0


def _cmd_vectors(args: argparse.Namespace) -> int:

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


def _cmd_validate(args: argparse.Namespace) -> int:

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


def _cmd_scenario_reference(args: argparse.Namespace) -> int:

    text = reference_markdown()
    if args.out == "-":
        sys.stdout.write(text)
        return 0
    out = Path(args.out) if args.out else paths.repo_root() / "docs" / "scenario-reference.md"
    if args.check:
        current = out.read_text(encoding="utf-8") if out.is_file() else ""
        if current != text:
            print(f"{out}: out of date; run `odosil scenario-reference`", file=sys.stderr)
            return 1
        return 0
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    print(f"wrote {out}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="odosil", description="Software-in-the-loop bench for railway odometry firmware.",
        epilog="Exit status: 0 passed, 1 a scored criterion failed, 2 bad input or usage.")
    p.add_argument("--version", action="version", version=f"odosil {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    _add_run_parser(sub)
    _add_replay_parser(sub)
    _add_campaign_parser(sub)
    _add_falsify_parser(sub)
    _add_bench_parser(sub)
    _add_vectors_parser(sub)
    _add_validate_parser(sub)
    _add_scenario_reference_parser(sub)
    return p


def _add_run_parser(sub: Any) -> None:
    """``odosil run`` and its arguments."""
    r = sub.add_parser("run", help="run and score one scenario")
    r.add_argument("scenario", metavar="SCENARIO", nargs="?", help="scenario YAML file")
    r.add_argument("--campaign", metavar="FILE",
                   help="re-run one run of this campaign alone (with --run-id)")
    r.add_argument("--falsify", metavar="DIR",
                   help="re-run one run of this odosil falsify folder alone (with --run-id)")
    r.add_argument("--run-id", metavar="ID",
                   help="the run of --campaign or --falsify to re-run")
    r.add_argument("--out", required=True, metavar="DIR", help="result folder (replaced)")
    r.add_argument("--progress", action="store_true",
                   help="show simulated time on stderr (default: when it is a terminal)")
    r.add_argument("--timeout", type=float, metavar="SECONDS",
                   help="wall-clock limit of the run (default: none)")
    r.add_argument("--export-can", choices=("log", "asc", "blf", "trc", "mf4"),
                   metavar="FORMAT", help="also write the run's CAN traffic and tachometer "
                   "edges as a CAN log (log, asc, blf, trc, mf4) in DIR/export/")
    r.add_argument("--pdf", action="store_true",
                   help="also write DIR/record.pdf: the report with the run record (date, "
                   "host, command), printed by headless Chromium, for archiving")
    r.add_argument("--transport", choices=("pipe", "udpm"), default="pipe",
                   help="how the plant reaches the firmware runner: pipe (default) or udpm "
                   "(two processes over LCM multicast on the loopback, in lockstep)")
    r.add_argument("--lcm-url", metavar="URL",
                   help="with --transport udpm: the run's LCM URL (default: a fresh port, "
                   "udpm://239.255.76.67:PORT?ttl=0), so that lcm-spy, lcm-logger or "
                   "python-can (-i odosil --bus-kwargs lcm_url=URL) attach to it")
    r.add_argument("--keep-streams", choices=("all", "failed", "none"), default="all",
                   help="keep inputs.lcmlog and reports.lcmlog in DIR: all (default), only "
                   "if the run fails, or none (DIR/kept.json has their SHA-256)")
    r.set_defaults(func=_cmd_run)


def _add_replay_parser(sub: Any) -> None:
    """``odosil replay`` and its arguments."""
    rp = sub.add_parser("replay", help="replay a recording into the firmware")
    rp.add_argument("recording", nargs="?", metavar="RECORDING",
                    help="CAN log, LCM log or importer format file")
    rp.add_argument("--mapping", metavar="FILE", help="replay mapping YAML")
    rp.add_argument("--out", metavar="DIR", help="result folder (replaced)")
    rp.add_argument("--format", metavar="FORMAT",
                    help="force the reader (default: mapping, then file extension)")
    rp.add_argument("--reference", metavar="CSV",
                    help="reference CSV (t_s,v_mps[,s_m][,path_m]) to score against")
    rp.add_argument("--timeout", type=float, metavar="SECONDS",
                    help="wall-clock limit of the firmware run (default: none)")
    rp.add_argument("--params", metavar="FILE", help="LCM log of a bench run, without "
                    "--mapping: the firmware parameter file to replay with")
    rp.add_argument("--scenario", metavar="FILE", help="LCM log of a bench run, without "
                    "--mapping: the scenario whose firmware parameters to replay with")
    rp.add_argument("--list-importers", action="store_true",
                    help="list the installed importer plugins and exit")
    rp.set_defaults(func=_cmd_replay)


def _add_campaign_parser(sub: Any) -> None:
    """``odosil campaign`` and its arguments."""
    c = sub.add_parser("campaign", help="run a campaign of scenarios")
    c.add_argument("campaign", metavar="CAMPAIGN", help="campaign YAML file")
    c.add_argument("--out", required=True, metavar="DIR", help="campaign folder")
    c.add_argument("--workers", type=int, metavar="N",
                   help="local worker processes (default: one per core)")
    c.add_argument("--timeout", type=float, metavar="SECONDS",
                   help="wall-clock limit of each run (default: none)")
    c.add_argument("--resume", action="store_true",
                   help="keep the runs already in DIR/campaign.sqlite, run only the others")
    c.add_argument("--retry-errors", action="store_true",
                   help="with --resume: also run again the runs recorded as errors "
                   "(crashed, killed, timed out)")
    c.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                   help="run on this Dask distributed scheduler instead of local processes")
    c.add_argument("--keep-streams", choices=("all", "failed", "none"), default="failed",
                   help="which runs keep their streams (inputs.lcmlog, reports.lcmlog): "
                   "all, failed (default) or none; `odosil run --campaign FILE --run-id "
                   "ID` re-creates them")
    c.add_argument("--run-reports", choices=("all", "failed", "none"), default="failed",
                   help="which runs get their own report.html with their plots: all, "
                   "failed (default) or none; DIR/report.html has every run's figures and "
                   "their distributions, and links a run without its own report to its "
                   "result.json, trace.npz and the command that re-creates it")
    c.set_defaults(func=_cmd_campaign)


def _add_falsify_parser(sub: Any) -> None:
    """``odosil falsify`` and its arguments."""
    f = sub.add_parser("falsify", help="search a scenario space for a safe-interval "
                       "violation (docs/falsification.md)")
    f.add_argument("space", metavar="SPACE", nargs="?", help="scenario space YAML file "
                   "(vectors/spaces/)")
    f.add_argument("--out", required=True, metavar="DIR", help="falsification folder")
    f.add_argument("--budget", type=int, metavar="N", help="runs of the search (random, "
                   "then guided), shrinking not counted")
    f.add_argument("--workers", type=int, metavar="N",
                   help="local worker processes (default: one per core)")
    f.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                   help="run on this Dask distributed scheduler instead of local processes")
    f.add_argument("--timeout", type=float, metavar="SECONDS",
                   help="wall-clock limit of each run (default: 600)")
    f.add_argument("--resume", action="store_true",
                   help="continue the search stored in DIR (same space and seed)")
    f.add_argument("--seed", type=int, metavar="N", help="search seed (default: the space's)")
    f.add_argument("--objective", metavar="NAME",
                   help="robustness minimised by the guided search, replacing the space's "
                   "search.objective: min, distance, speed, distance.scmt, distance.ins_git, "
                   "speed.scmt or speed.ins_git (--resume needs the same)")
    f.add_argument("--promote", metavar="ID", help="turn counterexample ID of DIR into a "
                   "golden vector (vectors/golden/NAME/)")
    f.add_argument("--name", metavar="NAME", help="--promote: the vector's name "
                   "(default falsify-ID)")
    f.add_argument("--reason", metavar="TEXT", help="--promote: the blessing's reason")
    f.set_defaults(func=_cmd_falsify)


def _add_bench_parser(sub: Any) -> None:
    """``odosil bench`` and its arguments."""
    b = sub.add_parser("bench", help="measure the bench's speed")
    b.add_argument("names", nargs="*", metavar="NAME", help="benchmarks (default: all)")
    b.add_argument("--out", default="out/bench.json", metavar="FILE",
                   help="JSON file of the figures (default: out/bench.json)")
    b.set_defaults(func=_cmd_bench)


def _add_vectors_parser(sub: Any) -> None:
    """``odosil vectors`` and its arguments."""
    v = sub.add_parser("vectors", help="check or re-record the golden vectors")
    v.add_argument("action", choices=("check", "bless"),
                   help="check: replay every vector into the current firmware and compare "
                   "bit for bit (exit 1 on a difference); bless: re-record")
    v.add_argument("names", nargs="*", metavar="NAME",
                   help="vectors of vectors/golden (check: default all)")
    v.add_argument("--target", choices=("host", "m4f"), default="host",
                   help="check: host (default) replays into the host runner; m4f also "
                   "replays each vector's HAL trace in the Cortex-M4F image under QEMU "
                   "(mps2-an386) and compares every output field with the host build's")
    v.add_argument("--reason", metavar="TEXT", help="bless: why (kept in the manifest)")
    v.add_argument("--date", metavar="YYYY-MM-DD",
                   help="bless: date of the blessing (default: today)")
    v.set_defaults(func=_cmd_vectors)


def _add_validate_parser(sub: Any) -> None:
    """``odosil validate`` and its arguments."""
    va = sub.add_parser("validate", help="run the plant's validation suite and write its report "
                        "(tool-qualification evidence, EN 50128 6.7, class T3)")
    va.add_argument("--out", required=True, metavar="DIR",
                    help="folder for validation.html and validation.json")
    va.add_argument("--checks", default="*", metavar="PATTERN",
                    help="only the checks whose name matches (comma-separated fnmatch patterns: "
                         "gtest names, Velim, curve-1800; default all)")
    va.set_defaults(func=_cmd_validate)


def _add_scenario_reference_parser(sub: Any) -> None:
    """``odosil scenario-reference`` and its arguments."""
    s = sub.add_parser("scenario-reference",
                       help="write docs/scenario-reference.md from the scenario schema")
    s.add_argument("--out", metavar="FILE", help="output file, - for stdout "
                   "(default: docs/scenario-reference.md)")
    s.add_argument("--check", action="store_true",
                   help="exit 1 if the file differs from what would be written")
    s.set_defaults(func=_cmd_scenario_reference)


STOP_SIGNALS = (signal.SIGTERM, signal.SIGHUP)


def _on_stop_signal(signum: int, frame: object) -> None:
    """SIGTERM, SIGHUP: raise :class:`Terminated` in the main thread (SIGINT:
    KeyboardInterrupt), once; a second stop signal while the first is being cleaned up
    is ignored, so that the clean-up itself is not interrupted. While child processes
    are being started (errors.defer_stop_signals) it is raised once they are known."""
    stop_signal(signum)


def install_stop_signals() -> dict:
    """SIGTERM and SIGHUP end the command as SIGINT does; returns the handlers they
    replace (with SIGINT's), for :func:`restore_signals`. Nothing outside the main
    thread (signal handlers can be set there only)."""
    if threading.current_thread() is not threading.main_thread():
        return {}
    old = {sig: signal.getsignal(sig) for sig in STOP_SIGNALS + (signal.SIGINT,)}
    for sig in STOP_SIGNALS + (signal.SIGINT,):
        signal.signal(sig, _on_stop_signal)
    return old


def restore_signals(old: dict) -> None:
    for sig, handler in old.items():
        signal.signal(sig, handler if handler is not None else signal.SIG_DFL)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra and getattr(args, "command", None) == "vectors" and \
            not any(x.startswith("-") for x in extra):
        # `vectors check --target m4f NAME...`: argparse gives the names after an option to
        # no positional (the names were matched, empty, before it)
        args.names = list(args.names or []) + extra
    elif extra:
        parser.error("unrecognized arguments: " + " ".join(extra))
    old = install_stop_signals()
    try:
        return _main(args)
    finally:
        restore_signals(old)


def _main(args: argparse.Namespace) -> int:
    try:
        return int(args.func(args))
    except InputErrors as exc:
        for problem in exc.problems:
            print(problem, file=sys.stderr)
        return EXIT_BAD_INPUT
    except OdosilError as exc:
        print(f"odosil {args.command}: {exc}", file=sys.stderr)
        if exc.exit_code == EXIT_BENCH_ERROR and args.command not in BENCH_ERROR_COMMANDS:
            return EXIT_FAILED  # replay, vectors, bench, falsify: their contract (0, 1, 2)
        return exc.exit_code
    except Terminated as exc:
        name = signal.Signals(exc.signum).name
        print(f"odosil {args.command}: stopped by {name}", file=sys.stderr)
        return EXIT_SIGNAL_BASE + exc.signum
    except OSError as exc:  # a file or folder that cannot be read or written: one line
        print(f"odosil {args.command}: {os_error_text(exc)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print(f"odosil {args.command}: interrupted", file=sys.stderr)
        return EXIT_SIGNAL_BASE + signal.SIGINT


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
