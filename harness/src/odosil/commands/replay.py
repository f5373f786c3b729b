"""``odosil replay``: a field recording (with its mapping) or a bench run's LCM log replayed
into the firmware (odosil.replay.field, odosil.replay.lcm_log)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from odosil.errors import EXIT_BAD_INPUT, InputError, InputErrors
from odosil.replay import field as replay_field, importers
from odosil.replay.lcm_log import is_lcm_log, replay_lcm_log
from odosil.replay.recordings import format_of

__all__ = ["command"]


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


def command(args: argparse.Namespace) -> int:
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
