"""One scored run: plant | firmware runner, then trace, scores and reports.

``odosil run SCENARIO --out DIR`` validates the scenario, then starts two processes
joined by a pipe::

    odosil-plant --input plant_input.json --out - |
        odosil-fw-runner --params firmware.params --in - --out reports.lcmlog --record inputs.lcmlog

and writes, into DIR: scenario.yaml (the file as given), scenario.resolved.json (every
default and the vehicle preset filled in), plant_input.json, firmware.params,
inputs.lcmlog, reports.lcmlog, trace.npz, plant.json (braking figures), result.json,
report.html, junit.xml, kept.json (what was kept: ``--keep-streams all|failed|none`` may
remove the two streams, a campaign may leave out report.html; the SHA-256 of every
stream is kept so that the re-run that re-creates them can be checked) and logs/ (each
process's stderr). Everything is written into a hidden sibling folder that is renamed
to DIR only once complete, so DIR is never half-written and an existing DIR is replaced
only by a complete run.
"""

from __future__ import annotations

import datetime
import getpass
import platform
import shutil
import sys
import time
from pathlib import Path
from typing import Any, Callable, TextIO

from odosil import __version__, paths, scoring
from odosil.errors import (EXIT_BENCH_ERROR, EXIT_FAILED, EXIT_PASSED, InputErrors,
    OutputError, RunError, os_error_text)
from odosil.pipeline.outputs import (check_free_space, check_replaceable, commit_dir,
    disk_full_text, jsonable, keep_outputs, policy_keeps, staging_dir, write_json)
from odosil.pipeline.marks import scenario_marks
from odosil.pipeline.plant_figures import plant_figures
from odosil.pipeline.processes import (binary_sha256, drive_end_s, run_pipeline,
    source_revision, tool_versions)
from odosil.pipeline.trace import read_trace, write_npz
from odosil.pipeline.transport import run_udpm_pipeline
from odosil.report import html as report, junit
from odosil.scenario.model import Scenario, firmware_params, max_stream_bytes, plant_input_json

__all__ = ["repo_path", "run_scenario", "check_expected", "exit_code", "progress_stream",
           "ERROR_FILE", "RECORD_FILE", "run_record", "error_dir"]

# What a run folder holds instead of result.json when the bench could not score it.
ERROR_FILE = "error.json"
# When, where and how a run was made: the one output that depends on the clock and the
# host (result.json, junit.xml and report.html do not: the same inputs, the same bytes).
RECORD_FILE = "record.json"


def run_record() -> dict:
    """``record.json``: the date (UTC, ISO 8601), the host, the user, the command line, the
    odosil and Python versions."""
    try:
        user = getpass.getuser()
    except (KeyError, OSError):
        user = "unknown"
    return {"date_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(
                timespec="seconds"),
            "host": platform.node(), "user": user, "command": sys.argv,
            "odosil_version": __version__, "python": platform.python_version(),
            "platform": platform.platform()}


def repo_path(path: Path) -> str:
    """``path`` relative to the repository when it lies in it (a test record names the
    scenario by its place in the repository), else absolute."""
    try:
        return Path(path).resolve().relative_to(paths.repo_root().resolve()).as_posix()
    except ValueError:
        return str(Path(path).resolve())


# ---- one run ------------------------------------------------------------------------
def run_scenario(sc: Scenario, out: Path, progress: TextIO | None = None,
                 timeout_s: float | None = None, label: str | None = None,
                 timings: dict | None = None, export: Callable[[Path], Any] | None = None,
                 transport: str = "pipe", keep_streams: str = "all",
                 run_report: str = "all", rerun: str | None = None,
                 lcm_url: str | None = None) -> dict:
    """Run, score and report one scenario into ``out``; returns result.json's content.

    ``lcm_url`` (with ``transport`` ``udpm``): the LCM URL of the run instead of a fresh
    port, so that tools can attach (``odosil run --lcm-url``).

    ``timings``, if given, receives the wall time [s] of each phase (for the campaign
    store and ``odosil bench campaign``; never written into the results):
    ``prepare_s`` (staging folder, inputs, binaries' versions), ``pipeline_s`` (plant |
    runner), ``trace_s`` (streams read into the trace, trace.npz, plant.json),
    ``score_s`` (scores, result.json), ``report_s`` (the run's report.html, 0 when not
    drawn), ``outputs_s`` (junit.xml, export, kept.json, the folder committed).

    ``export(folder)``, if given, writes more outputs into the run's staging folder once
    its reports are written (``odosil run --export-can``: :func:`odosil.replay.export.export_run`).

    ``keep_streams`` (``all``, ``failed``, ``none``): whether the streams (inputs.lcmlog,
    reports.lcmlog) stay in ``out`` always, only when the run fails, or never;
    ``run_report`` likewise for report.html. What was kept, with the size and SHA-256 of
    every stream (kept or not) and ``rerun`` (the command that re-creates them), is
    written to ``out/kept.json`` and returned as result["kept"] (not in result.json,
    which stays the same whatever the policy).
    """

    out = Path(out).absolute()
    check_expected(sc)
    policy_keeps(keep_streams, False, "keep_streams")  # bad input before anything runs
    policy_keeps(run_report, False, "run_report")
    check_replaceable(out, "result.json", ERROR_FILE)
    paths.binary(paths.PLANT)
    paths.binary(paths.FW_RUNNER)
    paths.lcmtypes_python_dir()
    clock = _PhaseClock(timings)
    tmp = staging_dir(out)  # first: a folder that cannot be written is said as such
    try:
        check_free_space(out, sc)
    except InputErrors:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    try:
        versions = _write_inputs(tmp, sc)
        clock.lap("prepare_s")
        if transport == "udpm":  # plant and runner over LCM multicast (transport.py)
            run_udpm_pipeline(tmp, timeout_s=timeout_s, url=lcm_url)
        else:
            run_pipeline(tmp, progress=progress, label=label or sc.name,
                         max_s=sc.data["max_duration_s"], timeout_s=timeout_s,
                         max_stream_bytes=max_stream_bytes(),
                         end_s=drive_end_s(sc.data["driver"]["phases"]))
        clock.lap("pipeline_s")
        spill = tmp / ".columns"
        trace = read_trace(tmp / "inputs.lcmlog", tmp / "reports.lcmlog", sc.algorithms,
                           sc.tacho_wheelsets, expect_cycle_ns=sc.cycle_ns, spill_dir=spill)
        write_npz(tmp / "trace.npz", trace)
        write_json(tmp / "plant.json", plant_figures(trace))
        clock.lap("trace_s")
        result = _score(tmp, sc, trace, versions)
        results, meta, expected = result["results"], result["meta"], result["expected"]
        clock.lap("score_s")
        failed = not result["pass"]
        with_report = policy_keeps(run_report, failed, "run_report")
        if with_report:
            report.write_run_report(tmp / "report.html", sc.name, results, trace, meta,
                                    expected=expected, marks=scenario_marks(sc.data, trace))
        clock.lap("report_s")
        del trace
        shutil.rmtree(spill, ignore_errors=True)
        junit.write_junit(tmp / "junit.xml", sc.name, properties=junit.record_properties(meta), cases=[
            {"name": f"{sc.name}.{r.get('algorithm', algo)}", "classname": sc.name,
             "result": r, "expected": expected.get(r.get("algorithm", algo))}
            for algo, r in zip(sc.algorithms, results)])
        if export is not None:  # e.g. DIR/export/, the run as a CAN log (odosil.replay.export)
            export(tmp)
        kept = keep_outputs(tmp, keep_streams, failed, with_report,
                            rerun or f"odosil run {sc.file} --out DIR")
        commit_dir(tmp, out)
        clock.lap("outputs_s")
    except OSError as exc:  # writing the outputs: ENOSPC, EROFS, EIO ...
        full = disk_full_text(tmp)
        shutil.rmtree(tmp, ignore_errors=True)
        raise OutputError(out, os_error_text(exc) + (f" ({full})" if full else "")) from exc
    except OutputError as exc:  # from the pipeline: named after the staging folder
        shutil.rmtree(tmp, ignore_errors=True)
        raise OutputError(out, exc.why) from exc
    except RunError as exc:  # a bench error: its logs kept in DIR, marked as an error
        if not exc.keep_logs:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        where = _keep_bench_error(tmp, out, sc, exc)
        if where is None:
            raise
        raise RunError(f"{exc} (bench error, exit {EXIT_BENCH_ERROR}: logs and inputs "
                       f"kept in {where}, see {where / ERROR_FILE})") from exc
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return {**result, "kept": kept}


def _write_inputs(tmp: Path, sc: Scenario) -> dict:
    """The scenario as given and resolved, the run record, the plant input and the
    firmware parameters, into the staging folder; returns the binaries' versions."""
    (tmp / "scenario.yaml").write_bytes(sc.file.read_bytes())
    write_json(tmp / RECORD_FILE, run_record())
    write_json(tmp / "scenario.resolved.json", sc.resolved())
    (tmp / "plant_input.json").write_text(plant_input_json(sc), encoding="utf-8")
    (tmp / "firmware.params").write_text(firmware_params(sc), encoding="utf-8")
    return tool_versions()


def _run_meta(sc: Scenario, versions: dict) -> dict:
    """result.json's ``meta``: the software that ran, the standard, the scenario."""
    return {
        "odosil_version": __version__,
        "plant_version": versions["plant"],
        "fw_runner_version": versions["fw_runner"],
        "fw_compiler": versions["fw_runner"].get("compiler", "unknown"),
        "fw_flags": versions["fw_runner"].get("flags", "unknown"),
        "fw_source_revision": source_revision(),
        "standard": scoring.STANDARD,
        "standard_issue": scoring.STANDARD_ISSUE,
        "scenario_file": str(sc.file),
        "scenario_path": repo_path(sc.file),
        "scenario_sha256": sc.file_sha256,
        "plant_sha256": binary_sha256(paths.binary(paths.PLANT)),
        "fw_runner_sha256": binary_sha256(paths.binary(paths.FW_RUNNER)),
        "resolved_scenario_sha256": sc.resolved_sha256(),
        "seed": sc.seed,
        "cycle_ns": sc.cycle_ns,
        "algorithms": sc.algorithms,
    }


def _score(tmp: Path, sc: Scenario, trace: dict, versions: dict) -> dict:
    """Every algorithm scored, against the expected verdicts: result.json, written."""
    results = [jsonable(scoring.score_run(trace, algo, sc.name)) for algo in sc.algorithms]
    meta = _run_meta(sc, versions)
    expected = scoring.compare_expected(results, sc.data.get("expected"))
    result = {"scenario": sc.name, "pass": all(bool(r.get("pass")) for r in results),
              "as_expected": scoring.all_as_expected(expected), "expected": expected,
              "results": results, "meta": meta}
    write_json(tmp / "result.json", result)
    return result


def error_dir(out: Path) -> Path:
    """Where a bench error's folder goes: ``out``, unless ``out`` holds a complete run
    (result.json), which only a complete run replaces: then ``out.error`` beside it."""
    return out.with_name(out.name + ".error") if (out / "result.json").is_file() else out


def _keep_bench_error(tmp: Path, out: Path, sc: Scenario, exc: RunError) -> Path | None:
    """The staging folder of a run the bench could not score committed to
    :func:`error_dir` (``out``, or ``out.error`` beside a previous complete run): its
    inputs, logs/ and whatever streams it wrote stay for the diagnosis, with
    ``error.json`` (the error, its exit code, the scenario) and a junit.xml whose one test
    case is that error; no result.json, report.html or trace.npz (nothing was scored).
    Returns the folder (None if it could not be written: then nothing is left)."""
    try:
        shutil.rmtree(tmp / ".columns", ignore_errors=True)
        for name in ("trace.npz", "plant.json", "result.json", "report.html"):
            (tmp / name).unlink(missing_ok=True)
        write_json(tmp / ERROR_FILE, {
            "scenario": sc.name, "status": "error", "exit_code": EXIT_BENCH_ERROR,
            "error": str(exc), "scenario_path": repo_path(sc.file),
            "scenario_sha256": sc.file_sha256, "seed": sc.seed,
            "odosil_version": __version__,
            "kept": sorted(p.relative_to(tmp).as_posix() for p in tmp.rglob("*")
                           if p.is_file())})
        junit.write_junit(tmp / "junit.xml", sc.name, cases=[
            {"name": sc.name, "classname": sc.name, "error": f"bench error: {exc}"}])
        where = error_dir(out)
        commit_dir(tmp, where)
        return where
    except OSError:
        shutil.rmtree(tmp, ignore_errors=True)
        return None


class _PhaseClock:
    """Wall time of consecutive phases into ``timings`` (nothing if it is None)."""

    def __init__(self, timings: dict | None):
        self.timings, self.last = timings, time.monotonic()

    def lap(self, name: str) -> None:
        now = time.monotonic()
        if self.timings is not None:
            self.timings[name] = now - self.last
        self.last = now


def check_expected(sc: Scenario) -> None:
    """InputErrors (exit 2, before anything runs) for a scenario's ``expected`` that names
    an algorithm it does not score or a figure that is not pass-gating."""
    problems = scoring.expectation_problems(str(sc.file), sc.data.get("expected"),
                                            sc.algorithms)
    if problems:
        raise InputErrors(problems)


def exit_code(result: dict) -> int:
    """0 when every algorithm's verdict is the expected one (without a declaration: pass),
    else 1: a difference from what was expected (a regression, or a pass where a failure
    was expected: the expectation is out of date)."""
    ok = result.get("as_expected", result["pass"])
    return EXIT_PASSED if ok else EXIT_FAILED


def progress_stream(flag: bool) -> TextIO | None:
    """stderr when asked (``--progress``) or when it is a terminal."""
    return sys.stderr if flag or sys.stderr.isatty() else None
