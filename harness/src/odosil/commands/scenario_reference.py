"""``odosil scenario-reference``: docs/scenario-reference.md written (or checked) from the
scenario schema (odosil.reference)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from odosil import paths
from odosil.reference import reference_markdown

__all__ = ["command"]


def command(args: argparse.Namespace) -> int:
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
