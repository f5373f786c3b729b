"""A small schema language: the scenario's keys declared once, as data.

The same declarations drive the validator (every problem collected with its key path)
and the generated reference (docs/scenario-reference.md). A node is a :class:`Field`;
its ``kind`` is one of ``str``, ``int``, ``float``, ``bool``, ``map`` (declared keys
only), ``list`` (of ``item``), ``vec3`` (three numbers), ``number_or_list`` (one number
or a list of numbers).
"""

from __future__ import annotations

import math
import unicodedata
from dataclasses import dataclass, field
from typing import Any, Callable

from odosil.errors import InputError, describe

__all__ = ["REQUIRED", "ABSENT", "MAX_LIST_ITEMS", "Field", "fpath", "Validator",
           "MAX_STRING", "text_problem", "describe_expected", "walk", "type_text",
           "constraint_text", "default_text", "Check"]


class _Required:
    def __repr__(self) -> str:
        return "REQUIRED"


class _Absent:
    def __repr__(self) -> str:
        return "ABSENT"


REQUIRED = _Required()   # the key must be given
ABSENT = _Absent()       # optional, and left out of the result when not given


# Every list a file may give is bounded (issue #20): a field's own ``max_items``, else
# this. The plant refuses more than 100 000 zones, balises or alignment elements, 10 000
# phases, 256 sensor faults, 64 CAN faults, wheelsets or identifiers and 16 tachometers,
# but only after the harness has spent a minute and gigabytes of memory on them: the
# harness refuses them first, with their key path.
MAX_LIST_ITEMS = 10000


@dataclass(frozen=True)
class Field:
    kind: str
    doc: str
    default: Any = REQUIRED
    minimum: float | None = None
    exclusive_minimum: bool = False
    maximum: float | None = None
    choices: tuple | None = None
    fields: dict[str, "Field"] = field(default_factory=dict)
    item: "Field | None" = None
    min_items: int = 0
    max_items: int | None = None   # None: MAX_LIST_ITEMS
    unique: bool = False
    partial: bool = False   # a map of overrides: no key required, no defaults
    # a number bounded by a shared range (odosil.limits): whose range it is, named with the
    # range when a value is outside it
    range_of: str = ""

    @property
    def required(self) -> bool:
        return self.default is REQUIRED

    @property
    def items_limit(self) -> int:
        """The most entries a list (or ``number_or_list``) of this field may have."""
        return MAX_LIST_ITEMS if self.max_items is None else self.max_items


def fpath(base: str, key: str | int) -> str:
    """Key path text: ``track.adhesion[1].from_m``."""
    if isinstance(key, int):
        return f"{base}[{key}]"
    return f"{base}.{key}" if base else key


class Validator:
    """Checks a value against a Field and collects the problems of one file."""

    def __init__(self, file: str):
        self.file = file
        self.problems: list[InputError] = []

    def problem(self, path: str, expected: str, got: str) -> None:
        self.problems.append(InputError(self.file, path, expected, got))

    # ---- kinds ---------------------------------------------------------------
    def _number(self, f: Field, v: Any, path: str, integer: bool) -> Any:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or (
                integer and not isinstance(v, int)):
            self.problem(path, "an integer" if integer else "a number", describe(v))
            return None
        if isinstance(v, float) and not math.isfinite(v):
            self.problem(path, "a finite number", describe(v))
            return None
        if f.range_of and f.minimum is not None and f.maximum is not None and \
                not f.minimum <= v <= f.maximum:
            self.problem(path, f"{'an integer' if integer else 'a number'} in "
                         f"[{_num(f.minimum)}, {_num(f.maximum)}] ({f.range_of})", describe(v))
            return None
        if f.minimum is not None:
            bad = v <= f.minimum if f.exclusive_minimum else v < f.minimum
            if bad:
                rel = ">" if f.exclusive_minimum else ">="
                self.problem(path, f"a number {rel} {_num(f.minimum)}", describe(v))
                return None
        if f.maximum is not None and v > f.maximum:
            self.problem(path, f"a number <= {_num(f.maximum)}", describe(v))
            return None
        return v if integer else float(v)

    def check(self, f: Field, v: Any, path: str, partial: bool = False) -> Any:
        """The validated value (defaults filled in unless ``partial``), or None."""
        k = f.kind
        if k in ("int", "float"):
            out = self._number(f, v, path, integer=(k == "int"))
        elif k == "bool":
            if not isinstance(v, bool):
                self.problem(path, "true or false", describe(v))
                return None
            out = v
        elif k == "str":
            if not isinstance(v, str) or not v:
                self.problem(path, "a non-empty string", describe(v))
                return None
            bad = text_problem(v)
            if bad:
                self.problem(path, bad, describe(v))
                return None
            out = v
        elif k == "vec3":
            if not isinstance(v, list) or len(v) != 3:
                self.problem(path, "a list of 3 numbers", describe(v))
                return None
            num = Field("float", "")
            items = [self._number(num, x, fpath(path, i), False) for i, x in enumerate(v)]
            return None if any(x is None for x in items) else items
        elif k == "number_or_list":
            num = Field("float", "", minimum=f.minimum, exclusive_minimum=f.exclusive_minimum,
                        maximum=f.maximum, range_of=f.range_of)
            if isinstance(v, list):
                if not v:
                    self.problem(path, "a number or a non-empty list of numbers", "an empty list")
                    return None
                if len(v) > f.items_limit:
                    self.problem(path, f"a number or a list of at most {f.items_limit}",
                                 describe(v))
                    return None
                items = [self._number(num, x, fpath(path, i), False) for i, x in enumerate(v)]
                return None if any(x is None for x in items) else items
            return self._number(num, v, path, False)
        elif k == "list":
            return self._list(f, v, path, partial)
        elif k == "map":
            return self._map(f, v, path, partial)
        else:  # pragma: no cover - a schema bug
            raise ValueError(f"unknown kind {k!r} at {path}")
        if out is not None and f.choices is not None and out not in f.choices:
            self.problem(path, "one of " + ", ".join(map(str, f.choices)), describe(out))
            return None
        return out

    def _list(self, f: Field, v: Any, path: str, partial: bool) -> Any:
        if not isinstance(v, list):
            self.problem(path, "a list", describe(v))
            return None
        if len(v) < f.min_items:
            self.problem(path, f"a list of at least {f.min_items}", describe(v))
            return None
        if len(v) > f.items_limit:  # before looking at any entry
            self.problem(path, f"a list of at most {f.items_limit}", describe(v))
            return None
        assert f.item is not None
        out = [self.check(f.item, x, fpath(path, i), partial) for i, x in enumerate(v)]
        if f.unique:
            seen = set()
            for i, x in enumerate(out):
                if x is not None and x in seen:
                    self.problem(fpath(path, i), "no repeated entries", describe(x))
                seen.add(x)
        return out

    def _map(self, f: Field, v: Any, path: str, partial: bool) -> Any:
        if not isinstance(v, dict):
            self.problem(path, "a mapping", describe(v))
            return None
        out: dict[str, Any] = {}
        for key in v:
            if key not in f.fields:
                self.problem(fpath(path, str(key)),
                             "one of the keys " + ", ".join(f.fields), "an unknown key")
        for key, sub in f.fields.items():
            if key in v:
                out[key] = self.check(sub, v[key], fpath(path, key), partial or sub.partial)
            elif partial or sub.default is ABSENT:
                continue
            elif sub.required:
                self.problem(fpath(path, key), describe_expected(sub), "nothing (required key)")
                out[key] = None
            elif sub.kind == "map":
                out[key] = self.check(sub, {}, fpath(path, key))
            else:
                out[key] = _copy(sub.default)
        return out


# Every string of a scenario, vehicle, campaign, space or mapping file may reach a generated
# file: firmware.params (one "key=value" per line), plant_input.json and the plant's stream
# header, report titles (HTML), junit.xml (XML 1.0 allows no control character, even
# escaped), folder names. So a string is one line of printable text, of bounded length.
MAX_STRING = 1024  # a name or a path (PATH_MAX is 4096, but no real one is near)


def text_problem(v: str) -> str:
    """What a string found in a file should be, or "" when it is fine."""
    if len(v) > MAX_STRING:
        return f"a string of at most {MAX_STRING} characters"
    if any(unicodedata.category(c) in ("Cc", "Cs", "Zl", "Zp") or c == "\ufeff" for c in v):
        return ("a string without control characters (newline, tab, other C0/C1 controls, "
                "line or paragraph separators)")
    return ""


def _copy(value: Any) -> Any:
    if isinstance(value, list):
        return [_copy(x) for x in value]
    if isinstance(value, dict):
        return {k: _copy(x) for k, x in value.items()}
    return value


def describe_expected(f: Field) -> str:
    return {
        "int": "an integer", "float": "a number", "bool": "true or false",
        "str": "a non-empty string", "vec3": "a list of 3 numbers", "list": "a list",
        "map": "a mapping", "number_or_list": "a number or a list of numbers",
    }[f.kind]


def walk(f: Field, path: str = "") -> list[tuple[str, Field]]:
    """Every (key path, field) below ``f`` in declaration order, lists as ``[]``."""
    out: list[tuple[str, Field]] = []
    if f.kind == "map":
        for key, sub in f.fields.items():
            p = fpath(path, key)
            out.append((p, sub))
            out.extend(walk(sub, p))
    elif f.kind == "list" and f.item is not None:
        out.extend(walk(f.item, path + "[]"))
    return out


def type_text(f: Field) -> str:
    if f.kind == "list" and f.item is not None:
        return f"list of {type_text(f.item)}"
    return {"int": "integer", "float": "number", "bool": "boolean", "str": "string",
            "vec3": "3 numbers", "map": "mapping",
            "number_or_list": "number or list"}.get(f.kind, f.kind)


def constraint_text(f: Field) -> str:
    parts = []
    if f.minimum is not None:
        parts.append(f"{'>' if f.exclusive_minimum else '>='} {_num(f.minimum)}")
    if f.maximum is not None:
        parts.append(f"<= {_num(f.maximum)}")
    if f.choices is not None:
        parts.append("one of " + ", ".join(f"`{c}`" for c in f.choices))
    if f.min_items:
        parts.append(f"at least {f.min_items}")
    if f.kind in ("list", "number_or_list"):
        parts.append(f"at most {f.items_limit:,}".replace(",", " ") + " entries")
    if f.unique:
        parts.append("no repeats")
    return "; ".join(parts)


def _num(x: float) -> str:
    return str(x) if isinstance(x, int) else f"{x:g}"


def default_text(f: Field) -> str:
    if f.default is REQUIRED:
        return "required"
    if f.default is ABSENT:
        return "—"
    if f.kind == "map":
        return "(defaults below)"
    if isinstance(f.default, bool):
        return "true" if f.default else "false"
    return f"`{f.default!r}`" if not isinstance(f.default, str) else f"`{f.default}`"


Check = Callable[[Validator, dict], None]
