"""The import graph of the packages: no circle, and dependencies one way only.

Every ``import`` and ``from ... import`` statement of the packages' sources is read with ``ast``
(those inside functions and ``TYPE_CHECKING`` blocks too: a deferred import is still a
dependency), resolved to the deepest module of the repository it names. A module importing its
own package is not an edge (Python runs a package's ``__init__`` before its modules anyway).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# Each package and the packages it may import (custom_model <- softsnake_mj <- compare <- the
# gait search, the learning baseline and the command line).
LAYERS = {
    "custom_model": set(),
    "softsnake_mj": {"custom_model"},
    "compare": {"custom_model", "softsnake_mj"},
    "gaitsearch": {"custom_model", "softsnake_mj", "compare"},
    "training": {"custom_model", "softsnake_mj", "compare"},
    "softsnake_cli": {"custom_model", "softsnake_mj", "compare", "gaitsearch", "training"},
}
MUJOCO = ("mujoco", "dm_control", "mujoco_warp", "warp")  # custom_model never imports them


def _modules() -> dict[str, Path]:
    out = {}
    for pkg in LAYERS:
        for path in (ROOT / pkg).rglob("*.py"):
            parts = list(path.relative_to(ROOT).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            out[".".join(parts)] = path
    return out


def _imports(module: str, path: Path, modules: dict[str, Path]) -> set[str]:
    """The modules ``module`` imports: of the repository (deepest named) and third-party
    top-level names."""
    package = module.split(".") if path.name == "__init__.py" else module.split(".")[:-1]
    names = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module != "__future__":
            if node.level:
                base = package[: len(package) - node.level + 1]
                prefix = ".".join(base + ([node.module] if node.module else []))
            else:
                prefix = node.module
            names += [f"{prefix}.{a.name}" for a in node.names]
    out = set()
    for name in names:
        parts = name.split(".")
        while len(parts) > 1 and ".".join(parts) not in modules:
            parts.pop()
        target = ".".join(parts)
        if target != module and not module.startswith(target + "."):
            out.add(target)
    return out


def _graph() -> dict[str, set[str]]:
    modules = _modules()
    return {m: _imports(m, p, modules) for m, p in modules.items()}


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in graph:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return found


@pytest.mark.slow
def test_the_import_graph_has_no_circle() -> None:
    assert _cycles(_graph()) == []


def test_a_cycle_would_be_found() -> None:
    """The detector itself: two modules importing each other, and a longer loop."""
    assert _cycles({"a": {"b"}, "b": {"a"}, "c": {"a"}}) == [["a", "b"]]
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_dependencies_go_one_way() -> None:
    bad = []
    for module, deps in _graph().items():
        pkg = module.split(".")[0]
        for dep in deps:
            top = dep.split(".")[0]
            if top in LAYERS and top != pkg and top not in LAYERS[pkg]:
                bad.append(f"{module} imports {dep}")
    assert bad == []


def test_the_reference_never_imports_mujoco() -> None:
    bad = [
        f"{m} imports {d}"
        for m, deps in _graph().items()
        if m.split(".")[0] == "custom_model"
        for d in deps
        if d.split(".")[0] in MUJOCO
    ]
    assert bad == []
