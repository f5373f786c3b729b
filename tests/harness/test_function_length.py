"""Requirement (issue #18, "Done when"): no function in ``harness/src/odosil`` or
``plant/src`` is longer than 120 lines (plant/README.md states the plant's rule and its
longest function). A long function is split into named steps; a new one fails here, which
the planted functions below show.

Python functions are measured on the AST (from the ``def`` line to the last line of the
body, nested functions counted inside their parent too); C++ function bodies by matching
braces after comments, string literals and preprocessor lines are blanked, from the first
line of the declaration to the closing brace (a brace at namespace or class scope that
follows a parameter list opens a function; lambdas and blocks count inside their
function)."""

from __future__ import annotations

import ast
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
MAX_LINES = 120


def python_functions(text: str) -> list[tuple[str, int, int]]:
    """(name, first line, last line) of every function and method in ``text``."""
    out = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            out.append((node.name, node.lineno, node.end_lineno))
    return out


def _blank_cxx(src: str) -> str:
    """``src`` with comments, string and character literals and preprocessor lines
    replaced by spaces (newlines kept, so that offsets keep their line numbers)."""
    out: list[str] = []
    i, n = 0, len(src)
    line_start = True
    while i < n:
        c = src[i]
        if line_start and c == "#":                  # a preprocessor line, continuations too
            while i < n and src[i] != "\n":
                if src[i] == "\\" and i + 1 < n and src[i + 1] == "\n":
                    out.append("\n")
                    i += 2
                    continue
                out.append(" ")
                i += 1
            continue
        if src.startswith("//", i):
            j = src.find("\n", i)
            j = n if j < 0 else j
        elif src.startswith("/*", i):
            j = src.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif c == "R" and (m := re.match(r'R"([^(\s]*)\(', src[i:i + 20])):
            end = src.find(")" + m.group(1) + '"', i)
            j = n if end < 0 else end + len(m.group(1)) + 2
        elif c == "'" and i > 0 and src[i - 1].isalnum():   # a digit separator: 1'000
            j = i + 1
        elif c in "\"'":
            j = i + 1
            while j < n and src[j] != c and src[j] != "\n":
                j += 2 if src[j] == "\\" else 1
            j = min(j + 1, n)
        else:
            out.append(c)
            line_start = c == "\n" or (line_start and c in " \t")
            i += 1
            continue
        out.append(re.sub(r"[^\n]", " ", src[i:j]))
        i = j
    return "".join(out)


_SCOPE = re.compile(r"\b(namespace|class|struct|union|enum)\b")
_AFTER_PARAMETERS = re.compile(r"\)\s*(const\b\s*)?(noexcept\b\s*)?(override\b\s*)?"
                               r"(final\b\s*)?(->[^{;]*)?$")


def cxx_functions(text: str) -> list[tuple[str, int, int]]:
    """(name, first line, last line) of every function body at namespace or class scope
    of the C++ source ``text``."""
    code = _blank_cxx(text)
    found = []
    stack: list[tuple[str, int, str]] = []   # per open brace: kind, first line, name
    head_start = 0                           # where the declaration before a brace begins
    line = 1
    for i, c in enumerate(code):
        at_scope = not stack or stack[-1][0] == "scope"
        if c == "\n":
            line += 1
        elif c == ";" and at_scope:
            head_start = i + 1
        elif c == "{" and not at_scope:
            stack.append(("block", 0, ""))
        elif c == "{":
            head = code[head_start:i].strip()
            if "(" in head and _AFTER_PARAMETERS.search(head) or \
                    "(" in head and not _SCOPE.search(head) and not head.endswith("="):
                start = code.index(head[0], head_start) if head else i
                name = re.findall(r"([~\w:]+)\s*\(", head)
                stack.append(("function", line - code[start:i].count("\n"),
                              name[0] if name else "?"))
            elif _SCOPE.search(head):
                stack.append(("scope", 0, ""))
            else:
                stack.append(("block", 0, ""))
            head_start = i + 1
        elif c == "}" and stack:
            kind, first, name = stack.pop()
            if kind == "function":
                found.append((name, first, line))
            if not stack or stack[-1][0] == "scope":
                head_start = i + 1
    return found


def too_long(files: list[Path], measure) -> list[str]:
    """'file:line: name is N lines' for every function longer than MAX_LINES."""
    out = []
    for path in files:
        for name, first, last in measure(path.read_text(encoding="utf-8")):
            if last - first + 1 > MAX_LINES:
                rel = path.relative_to(REPO) if path.is_relative_to(REPO) else path
                out.append(f"{rel}:{first}: {name} is {last - first + 1} lines")
    return out


def test_no_harness_function_is_longer_than_120_lines():
    files = sorted((REPO / "harness" / "src" / "odosil").rglob("*.py"))
    assert len(files) > 50
    assert too_long(files, python_functions) == []


def test_no_plant_function_is_longer_than_120_lines():
    files = sorted((REPO / "plant" / "src").glob("*.cpp"))
    assert len(files) > 20
    measured = {p.name: cxx_functions(p.read_text(encoding="utf-8")) for p in files}
    assert sum(len(f) for f in measured.values()) > 300   # the counter sees the functions
    assert too_long(files, cxx_functions) == []


def test_plant_readme_names_the_longest_plant_function():
    """plant/README.md says which function is the longest and how long: kept true."""
    longest = max(((last - first + 1, name, p.name)
                   for p in (REPO / "plant" / "src").glob("*.cpp")
                   for name, first, last in cxx_functions(p.read_text(encoding="utf-8"))))
    readme = (REPO / "plant" / "README.md").read_text(encoding="utf-8")
    n, name, file = longest
    assert f"the longest, `{file}`'s `{name}`, {n})" in readme, longest


def test_a_planted_long_python_function_is_reported(tmp_path):
    body = "\n".join(f"    x{i} = {i}" for i in range(MAX_LINES))
    planted = tmp_path / "planted.py"
    planted.write_text(f"def short():\n    return 1\n\n\ndef planted_long():\n{body}\n"
                       f"    return x0\n", encoding="utf-8")
    assert too_long([planted], python_functions) == \
        [f"{planted}:5: planted_long is {MAX_LINES + 2} lines"]
    just = tmp_path / "just.py"
    just.write_text("def at_the_limit():\n" + "\n".join(
        f"    x{i} = {i}" for i in range(MAX_LINES - 1)) + "\n", encoding="utf-8")
    assert too_long([just], python_functions) == []


def test_a_planted_long_cxx_function_is_reported(tmp_path):
    """A long member function among a namespace, a class, comments and strings holding
    braces, a lambda and an array initialiser: only it is reported, from its first
    declaration line."""
    body = "\n".join(f"  total += {i};  // {{ not a brace" for i in range(MAX_LINES))
    planted = tmp_path / "planted.cpp"
    planted.write_text(
        "#include <array>\n"
        "namespace odosil::plant {\n"
        "struct Model {\n"
        "  int small() const { return 1; }\n"
        "};\n"
        "constexpr std::array<int, 3> kTable = {1, 2, 3};\n"
        "/* { an open brace in a comment */\n"
        "int Model::long_one(int a,\n"
        "                    int b) const {\n"
        "  int total = 0;\n"
        "  const auto f = [&](int x) { return x + a; };\n"
        '  const char* s = "}}}";\n'
        f"{body}\n"
        "  return total + f(b) + s[0];\n"
        "}\n"
        "}  // namespace odosil::plant\n", encoding="utf-8")
    names = [n for n, _, _ in cxx_functions(planted.read_text())]
    assert names == ["small", "Model::long_one"]
    assert too_long([planted], cxx_functions) == \
        [f"{planted}:8: Model::long_one is {MAX_LINES + 7} lines"]
