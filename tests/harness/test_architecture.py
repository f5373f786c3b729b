"""The harness's structure (issue #18, docs/architecture.md), checked so that it cannot rot:

- the import-linter contract (harness/.importlinter: the layers, and which modules may use
  matplotlib, Dask, Optuna, or the replay pipeline) is kept;
- no import cycle among the modules of ``odosil``, from the import graph (every import,
  those inside functions too); the cycle finder is shown to find a planted cycle;
- imports inside functions are of heavy third-party modules only;
- no private name (``_x``) is imported or reached across packages;
- every module says what it exports (``__all__``).
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import grimp
import pytest

REPO = Path(__file__).resolve().parents[2]
SRC = REPO / "harness" / "src"
PACKAGE = SRC / "odosil"
CONTRACT = REPO / "harness" / ".importlinter"


def import_cycles(package: str) -> list[list[str]]:
    """The import cycles among the modules of ``package``: each strongly connected set of
    two or more modules (or a module importing itself), as a sorted list of names."""
    graph = grimp.build_graph(package, cache_dir=None)
    modules = sorted(graph.modules)
    edges = {m: sorted(graph.find_modules_directly_imported_by(m)) for m in modules}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles: list[list[str]] = []
    counter = 0
    # Tarjan's strongly connected components, iteratively (no recursion limit)
    for root in modules:
        if root in index:
            continue
        work = [(root, 0)]
        while work:
            node, i = work.pop()
            if i == 0:
                index[node] = low[node] = counter
                counter += 1
                stack.append(node)
                on_stack.add(node)
            targets = edges.get(node, [])
            if i < len(targets):
                work.append((node, i + 1))
                nxt = targets[i]
                if nxt not in index:
                    work.append((nxt, 0))
                elif nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
                continue
            if low[node] == index[node]:
                component = []
                while True:
                    m = stack.pop()
                    on_stack.discard(m)
                    component.append(m)
                    if m == node:
                        break
                if len(component) > 1 or node in edges.get(node, []):
                    cycles.append(sorted(component))
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[node])
    return sorted(cycles)


def _modules() -> list[tuple[str, Path]]:
    out = []
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out.append((".".join(parts), path))
    return out


def _package_of(module: str, path: Path) -> str:
    return module if path.name == "__init__.py" else module.rpartition(".")[0]


def _absolute(node: ast.ImportFrom, module: str, path: Path) -> str:
    if node.level == 0:
        return node.module or ""
    base = _package_of(module, path).split(".")
    base = base[:len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _top_package(module: str) -> str:
    """The unit a private name must not leave: odosil.X for odosil.X.y, odosil for odosil.y."""
    parts = module.split(".")
    return ".".join(parts[:2])


def test_the_import_linter_contract_is_kept():
    lint = Path(sys.executable).parent / "lint-imports"
    done = subprocess.run([str(lint), "--config", str(CONTRACT), "--no-cache"], cwd=REPO,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "0 broken" in done.stdout


def test_no_import_cycle_among_the_harness_modules():
    assert import_cycles("odosil") == []


def test_the_cycle_finder_finds_a_planted_cycle(tmp_path, monkeypatch):
    """A package whose cycle goes through an import inside a function, and a module that
    imports itself: both found, the acyclic module left out."""
    pkg = tmp_path / "planted_cycle"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from planted_cycle import b\n")
    (pkg / "b.py").write_text("def f():\n    from planted_cycle import c\n    return c\n")
    (pkg / "c.py").write_text("import planted_cycle.a\n")
    (pkg / "d.py").write_text("from planted_cycle import a\n")
    (pkg / "selfish.py").write_text("import planted_cycle.selfish\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    assert import_cycles("planted_cycle") == [
        ["planted_cycle.a", "planted_cycle.b", "planted_cycle.c"], ["planted_cycle.selfish"]]


# The one exception: odosil.cli imports the module of the sub-command that runs
# (odosil.commands.NAME, in command_module), so that `odosil --version` and `--help` load
# none of them. Written out as imports, these stay in the import graph that import-linter
# and the cycle test read; odosil.commands is the layer below odosil.cli.
LAZY_COMMAND_IMPORTS = ("odosil.cli", "odosil.commands")


def test_imports_inside_functions_are_only_of_heavy_third_party_modules():
    """An odosil or standard-library import inside a function hides a dependency (it was
    how the old flat harness hid its import circle); only third-party modules that are
    slow to import (matplotlib, distributed, optuna, ...) may wait until they are needed,
    and odosil.cli the sub-command modules (LAZY_COMMAND_IMPORTS)."""
    found = []
    for module, path in _modules():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for fn in ast.walk(tree):
            if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            for node in ast.walk(fn):
                if isinstance(node, ast.Import):
                    names = [a.name for a in node.names]
                elif isinstance(node, ast.ImportFrom):
                    names = [_absolute(node, module, path)]
                else:
                    continue
                for name in names:
                    root = name.split(".")[0]
                    if (module, name.rpartition(".")[0] or name) == LAZY_COMMAND_IMPORTS or \
                            (module, name) == LAZY_COMMAND_IMPORTS:
                        continue
                    if root == "odosil" or root in sys.stdlib_module_names:
                        found.append(f"{module}:{node.lineno}: {name} inside {fn.name}()")
    assert found == []


def test_no_private_name_crosses_a_package():
    """``from odosil.x import _y`` and ``x._y`` on a module of another package: a shared
    name is public (and in its module's __all__)."""
    found = []
    for module, path in _modules():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        mine = _top_package(module)
        aliases: dict[str, str] = {}   # local name -> odosil module it is bound to
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                source = _absolute(node, module, path)
                if not source.startswith("odosil"):
                    continue
                for a in node.names:
                    target = f"{source}.{a.name}"
                    if (a.name.startswith("_") and not a.name.startswith("__")
                            and _top_package(source) != mine):
                        found.append(f"{module}:{node.lineno}: imports {target}")
                    aliases[a.asname or a.name] = target
            elif isinstance(node, ast.Import):
                for a in node.names:
                    if a.name.startswith("odosil"):
                        aliases[a.asname or a.name] = a.name
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and node.attr.startswith("_")
                    and not node.attr.startswith("__") and isinstance(node.value, ast.Name)
                    and node.value.id in aliases
                    and _top_package(aliases[node.value.id]) != mine):
                found.append(f"{module}:{node.lineno}: {node.value.id}.{node.attr} "
                             f"({aliases[node.value.id]})")
    assert found == []


@pytest.mark.parametrize("module,path", _modules(), ids=[m for m, _ in _modules()])
def test_every_module_declares_what_it_exports(module, path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    declared = [n for n in tree.body if isinstance(n, ast.Assign)
                and any(isinstance(t, ast.Name) and t.id == "__all__" for t in n.targets)]
    assert declared, f"{path.relative_to(REPO)} has no __all__"
    names = ast.literal_eval(declared[0].value)
    bound = set()
    for n in tree.body:
        if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            bound.add(n.name)
        elif isinstance(n, (ast.Assign, ast.AnnAssign)):
            for t in (n.targets if isinstance(n, ast.Assign) else [n.target]):
                bound.update(x.id for x in ast.walk(t) if isinstance(x, ast.Name))
        elif isinstance(n, (ast.Import, ast.ImportFrom)):
            bound.update((a.asname or a.name).split(".")[0] for a in n.names)
    submodules = {p.stem for p in path.parent.glob("*.py")} | \
        {p.name for p in path.parent.iterdir() if (p / "__init__.py").is_file()} \
        if path.name == "__init__.py" else set()
    assert not [n for n in names if n not in bound | submodules], "names in __all__ not defined"
    assert not [n for n in names if n.startswith("_") and not n.startswith("__")], \
        "a private name in __all__"


def test_the_cli_loads_a_sub_command_s_module_only_when_it_runs():
    """`odosil --version` and `odosil run --help` import no odosil.commands module and none
    of the heavy dependencies below them (they took 0.6 s when cli imported every command
    at the top)."""
    probe = ("import sys, runpy\n"
             "sys.argv = ['odosil'] + sys.argv[1:]\n"
             "try:\n    runpy.run_module('odosil.cli', run_name='__main__')\n"
             "except SystemExit:\n    pass\n"
             "loaded = sorted(m for m in sys.modules if m.startswith('odosil.commands.') or "
             "m.split('.')[0] in ('numpy', 'yaml', 'cantools', 'matplotlib'))\n"
             "print('LOADED', loaded, file=sys.stderr)\n")
    for argv in (["--version"], ["run", "--help"]):
        done = subprocess.run([sys.executable, "-c", probe, *argv], capture_output=True,
                              text=True, timeout=60, cwd=REPO)
        assert "LOADED []" in done.stderr, (argv, done.stderr)


def test_every_sub_command_has_its_module():
    from odosil import cli
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    assert sorted(sub.choices) == sorted(cli.COMMANDS)
    for name in cli.COMMANDS:
        module = cli.command_module(name)
        assert module.__name__ == "odosil.commands." + name.replace("-", "_")
        assert callable(module.command)
