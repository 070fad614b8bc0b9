"""The package's import graph: no circles, one-way layers, and light configs and CLI parsing.

The graph is read from the source (``ast``), every import counted: module-level ones and the
function-local ones the CLI and a few drivers use to stay light (a lazy import that closes a circle
is still a circle), ``if TYPE_CHECKING:`` blocks left out. Importing ``a.b.c`` also runs the
packages ``a`` and ``a.b``, so those count as imported too (except by a module inside them).
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("urbandrive", "experts", "scripts")
# README's layout, lowest first: a module imports only its own layer and those before it. "base" is
# urbandrive's top-level modules (errors, config, files, paths); scripts are probes above everything
LAYERS = ("base", "sim", "env", "experts", "rollouts", "data", "policy", "benchmark", "algorithms", "reports",
          "bench", "cli", "scripts")
HEAVY = ("libsumo", "torch")  # what the configs, flag parsing and study --list must not load
DRAWING = "cv2"  # what flag parsing needs no more than the simulator (the camera draws with it)


def modules() -> dict[str, Path]:
    """Every module of ``PACKAGES`` by dotted name (a package by its folder's name)."""
    found = {}
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            parts = list(path.relative_to(ROOT).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            found[".".join(parts)] = path
    return found


def _type_checking(node: ast.AST) -> bool:
    return isinstance(node, ast.If) and ast.unparse(node.test) in ("TYPE_CHECKING", "typing.TYPE_CHECKING")


def _imports(tree: ast.AST):
    """Every import statement of ``tree`` outside ``if TYPE_CHECKING:`` blocks."""
    for node in ast.iter_child_nodes(tree):
        if _type_checking(node):
            continue
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
        yield from _imports(node)


def imported(name: str, path: Path, known: dict[str, Path]) -> set[str]:
    """The modules of ``known`` that module ``name`` (at ``path``) imports, with their parent packages."""
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    targets = set()
    for node in _imports(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            targets.update(alias.name for alias in node.names)
            continue
        base = ".".join(package[:len(package) - node.level + 1] + [node.module or ""]).strip(".") if node.level \
            else node.module
        for alias in node.names:  # ``from pkg import sub`` imports the module pkg.sub
            targets.add(f"{base}.{alias.name}" if f"{base}.{alias.name}" in known else base)
    own = {".".join(name.split(".")[:i]) for i in range(1, name.count(".") + 2)}  # itself and its packages,
    # which Python has begun importing before this module: a package whose __init__ imports its modules
    # is no circle
    out = set()
    for target in targets:
        parts = target.split(".")
        out.update(".".join(parts[:i]) for i in range(1, len(parts) + 1) if ".".join(parts[:i]) in known)
    return out - own


def graph() -> dict[str, set[str]]:
    known = modules()
    return {name: imported(name, path, known) for name, path in known.items()}


def circles(edges: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in sorted(edges[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return found


def layer(name: str) -> str:
    parts = name.split(".")
    if parts[0] in ("experts", "scripts"):
        return parts[0]
    if len(parts) > 1 and parts[1] in LAYERS:
        return parts[1]
    return "base"


def test_the_graph_sees_the_imports_it_must():
    """The reader finds a relative import, a ``from pkg import module``, a function-local import and
    the parent packages (so the checks below are not vacuous)."""
    edges = graph()
    assert "urbandrive.env.infractions" in edges["urbandrive.env.driving_env"]  # from urbandrive.env import infractions
    assert "urbandrive.policy.batched" in edges["urbandrive.policy.driver"]  # function-local
    assert {"urbandrive", "urbandrive.env"} <= edges["experts.rule_based"]  # the packages of urbandrive.env.vehicle
    assert circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_no_import_circles():
    assert circles(graph()) == []


def test_layers_import_only_downwards():
    """sim -> env -> experts -> rollouts -> data -> policy -> benchmark -> algorithms -> reports: a
    module knows only its own layer and those below it (README, Layout)."""
    upward = [f"{name} ({layer(name)}) imports {target} ({layer(target)})" for name, targets in graph().items()
              for target in targets if LAYERS.index(layer(target)) > LAYERS.index(layer(name))]
    assert upward == []


def _loaded(code: str, watched: tuple = HEAVY) -> tuple[list[str], str]:
    """Run ``code`` in a fresh interpreter; the ``watched`` modules it loaded and what it printed."""
    probe = f"{code}\nimport sys\nprint('LOADED', [m for m in {watched!r} if m in sys.modules])"
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=120, cwd=ROOT,
                          check=False)
    assert done.returncode == 0, done.stderr
    last = done.stdout.strip().splitlines()[-1]
    assert last.startswith("LOADED ")
    return ast.literal_eval(last.removeprefix("LOADED ")), done.stdout


def test_the_probe_sees_a_heavy_import():
    """The subprocess check below reports libsumo, torch and cv2 when they are loaded."""
    loaded, _ = _loaded("import urbandrive.env.driving_env, urbandrive.policy.model", (*HEAVY, DRAWING))
    assert loaded == [*HEAVY, DRAWING]


def test_configs_import_no_simulator():
    """Every typed config (and the presets made of them) loads without libsumo and torch."""
    configs = sorted(n for n in modules() if n.endswith(".config")) + ["urbandrive.algorithms.preset"]
    assert {"urbandrive.env.config", "urbandrive.data.config", "urbandrive.policy.config"} <= set(configs)
    loaded, _ = _loaded("\n".join(f"import {name}" for name in configs))
    assert loaded == []


@pytest.mark.parametrize("argv", [["--help"], ["train", "--help"], ["study", "--list"]])
def test_cli_parsing_and_listing_load_no_simulator(argv):
    """``urbandrive --help`` builds every command's flags and ``study --list`` reads every preset;
    neither loads libsumo or torch, and parsing flags not even cv2."""
    listing = argv == ["study", "--list"]
    loaded, out = _loaded(f"from urbandrive.cli import main\ntry:\n    main({argv!r})\nexcept SystemExit as exc:\n"
                          "    assert exc.code == 0, exc.code", HEAVY if listing else (*HEAVY, DRAWING))
    assert loaded == []
    assert ("quick" in out and "da-rb" in out) if listing else "usage: urbandrive" in out
