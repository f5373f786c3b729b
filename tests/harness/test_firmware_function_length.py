"""Requirement (issue #18, "long functions that do several jobs"): no function in firmware/src
or firmware/ports is longer than 120 lines, or firmware/README.md names it with the reason
("Functions longer than 120 lines"). A function's length is counted from the line of its
opening brace to the line of its closing brace, comments included, by matching braces in the C
source with comments, string and character literals and preprocessor lines blanked out. The
check fails on a new long function that the README does not name, and on a named one that is no
longer long (the list stays true); the last tests show both on planted sources."""

from __future__ import annotations

import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
ROOTS = ("firmware/src", "firmware/ports")
README = REPO / "firmware" / "README.md"
MAX_LINES = 120
SECTION = "## Functions longer than 120 lines"


def _blank(text: str) -> str:
    """The text with comments, string and character literals and preprocessor lines replaced by
    spaces (newlines kept, so that line numbers stay)."""
    out: list[str] = []
    i, n = 0, len(text)
    while i < n:
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join("\n" if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text[i] in "\"'":
            q, j = text[i], i + 1
            while j < n and text[j] != q and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j, n - 1) - i + 1))
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    lines, kept, continued = "".join(out).split("\n"), [], False
    for line in lines:
        if continued or line.lstrip().startswith("#"):
            continued = line.rstrip().endswith("\\")
            kept.append("")
        else:
            kept.append(line)
    return "\n".join(kept)


def functions(text: str) -> list[tuple[str, int, int]]:
    """(name, line of the opening brace, lines from the opening to the closing brace) of every
    function definition: a brace at file scope right after a closing parenthesis (struct,
    union and enum bodies and initialisers are not preceded by one)."""
    s = _blank(text)
    found: list[tuple[str, int, int]] = []
    depth, start = 0, None
    for i, ch in enumerate(s):
        if ch == "{":
            if depth == 0:
                k = len(s[:i].rstrip()) - 1
                start = None
                if k >= 0 and s[k] == ")":
                    level, m = 0, k
                    while m >= 0:
                        level += {")": 1, "(": -1}.get(s[m], 0)
                        if level == 0:
                            break
                        m -= 1
                    name = re.search(r"([A-Za-z_]\w*)\s*$", s[:m])
                    start = (name.group(1) if name else "?", i)
            depth += 1
        elif ch == "}":
            depth -= 1
            if depth == 0 and start is not None:
                name, b = start
                first, last = s.count("\n", 0, b) + 1, s.count("\n", 0, i) + 1
                found.append((name, first, last - first + 1))
                start = None
    return found


def long_functions(root: Path, roots=ROOTS, limit: int = MAX_LINES) -> dict[tuple[str, str], int]:
    """{(file relative to root, function): lines} of every function longer than `limit` in the
    C sources and headers under `roots`."""
    out = {}
    for sub in roots:
        for path in sorted((root / sub).rglob("*")):
            if path.suffix in (".c", ".h") and path.is_file():
                for name, _, lines in functions(path.read_text(encoding="utf-8")):
                    if lines > limit:
                        out[(path.relative_to(root).as_posix(), name)] = lines
    return out


def listed(readme_text: str) -> set[tuple[str, str]]:
    """(file, function) of each row of the README's table of long functions: rows
    "| `name` | `file` | lines | why |", file relative to firmware/."""
    if SECTION not in readme_text:
        return set()
    section = readme_text.split(SECTION, 1)[1].split("\n## ", 1)[0]
    rows = re.findall(r"^\|\s*`(\w+)`\s*\|\s*`([^`]+)`\s*\|", section, flags=re.M)
    return {(f"firmware/{path}", name) for name, path in rows}


def check(root: Path, readme_text: str) -> list[str]:
    """What is wrong: each long function the README does not name, each named one that is not
    (or no longer) longer than the limit."""
    found, named = long_functions(root), listed(readme_text)
    problems = [f"{path}: {name} is {lines} lines (> {MAX_LINES}) and not named in firmware/README.md "
                f"('{SECTION[3:]}')" for (path, name), lines in sorted(found.items()) if (path, name) not in named]
    problems += [f"{path}: {name} is named in firmware/README.md but is not longer than {MAX_LINES} lines"
                 for path, name in sorted(named - set(found))]
    return problems


def test_no_firmware_function_is_longer_than_120_lines_unless_the_readme_names_it():
    assert check(REPO, README.read_text(encoding="utf-8")) == []


def _plant(tmp_path: Path, body_lines: int) -> Path:
    """A firmware tree with one C file: `fits` (exactly 120 lines), `planted_long` (body_lines
    lines, braces in comments and strings around it) and a one-line function."""
    src = tmp_path / "firmware" / "src"
    src.mkdir(parents=True)
    body = "".join(f"    x += {k}; /* {{ not a brace */\n" for k in range(body_lines - 3))
    (src / "planted.c").write_text(
        "#define BLOCK(x) do { x; } while (0)\n"
        "static const int k_table[] = {1, 2, 3};\n"
        "typedef struct { int a; } s_t;\n"
        f"int fits(int x)\n{{\n{''.join(f'    x++;{chr(10)}' for _ in range(MAX_LINES - 3))}    return x;\n}}\n"
        f"int planted_long(int x)\n{{\n{body}    return x; /* \"}}\" */\n}}\n"
        "const char *s(void) { return \"{{{\"; }\n", encoding="utf-8")
    return tmp_path


def test_a_new_function_longer_than_120_lines_fails_the_check(tmp_path):
    root = _plant(tmp_path, MAX_LINES + 2)
    found = {name: lines for name, _, lines in functions((root / "firmware/src/planted.c").read_text())}
    # braces in comments, strings, macros and initialisers are not counted; 120 lines fit
    assert found == {"fits": MAX_LINES, "planted_long": MAX_LINES + 2, "s": 1}
    assert check(root, "") == [
        f"firmware/src/planted.c: planted_long is {MAX_LINES + 2} lines (> {MAX_LINES}) and not named "
        "in firmware/README.md ('Functions longer than 120 lines')"]
    named = f"{SECTION}\n\n| function | file | lines | why |\n| --- | --- | --- | --- |\n" \
            f"| `planted_long` | `src/planted.c` | {MAX_LINES + 2} | a reason |\n"
    assert check(root, named) == []


def test_a_named_function_that_is_no_longer_long_fails_the_check(tmp_path):
    root = _plant(tmp_path, MAX_LINES)
    named = f"{SECTION}\n\n| `planted_long` | `src/planted.c` | 200 | a reason |\n\n## Next section\n"
    assert check(root, named) == [
        f"firmware/src/planted.c: planted_long is named in firmware/README.md but is not longer than "
        f"{MAX_LINES} lines"]
